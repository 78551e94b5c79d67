# grainczm: grain-based cohesive finite-element model of granite (deal.II).
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED
  HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR} /usr/share/cmake/deal.II)
deal_ii_initialize_cached_variables()

project(grainczm CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()

# The library: every concept of the model in its own folder of source/.
file(GLOB_RECURSE GRAINCZM_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM GRAINCZM_SOURCES ${CMAKE_SOURCE_DIR}/source/main.cc)
list(FILTER GRAINCZM_SOURCES EXCLUDE REGEX "/source/benchmarks/")

add_library(grainczm_lib ${GRAINCZM_SOURCES})
target_include_directories(grainczm_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_compile_definitions(grainczm_lib PUBLIC
  GRAINCZM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
deal_ii_setup_target(grainczm_lib)
# Eigen (Debian: libeigen3-dev): the least-squares fits of the lab
# measurements.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(grainczm_lib Eigen3::Eigen)
# gmsh's C++ API (Debian: libgmsh-dev) meshes the grain structures.
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
target_include_directories(grainczm_lib PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(grainczm_lib ${GMSH_LIBRARY})

add_executable(grainczm ${CMAKE_SOURCE_DIR}/source/main.cc)
target_link_libraries(grainczm grainczm_lib)
deal_ii_setup_target(grainczm)

# Benchmarks are programs, never timed tests (doc/performance.md); their
# inputs are in prm/benchmarks/, scripts/benchmark.sh runs them.
add_executable(benchmark_law ${CMAKE_SOURCE_DIR}/source/benchmarks/benchmark_law.cc)
target_link_libraries(benchmark_law grainczm_lib)
deal_ii_setup_target(benchmark_law)
add_executable(benchmark_bandwidth ${CMAKE_SOURCE_DIR}/source/benchmarks/benchmark_bandwidth.cc)
# Optimized whatever the build type: the loop must stream, not compute.
target_compile_options(benchmark_bandwidth PRIVATE -O3)

enable_testing()
add_subdirectory(tests)

# The interface law is the innermost kernel of every assembly and explicit
# step (doc/performance.md): compile it with full optimisation.
set_source_files_properties(${CMAKE_SOURCE_DIR}/source/cohesive_law/cohesive_law.cc
  PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3;-fno-math-errno;-fno-trapping-math>")
