# Unit tests (GoogleTest): physics checked with numbers, one executable per
# concept. Command-line tests: the executable on prm files, bad input expected
# to fail with a named message.
find_package(GTest REQUIRED)
include(GoogleTest)

foreach(name test_cohesive_law test_materials test_grain_mesh test_model test_explicit test_path_following test_lab test_output test_study)
  add_executable(${name} ${name}.cc gtest_mpi_main.cc)
  target_link_libraries(${name} grainczm_lib GTest::gtest ${GMSH_LIBRARY})
  target_include_directories(${name} PRIVATE ${GMSH_INCLUDE_DIR})
  deal_ii_setup_target(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

# The main job of issue 2 (law demonstration) runs and reproduces f_t.
add_test(NAME cli.law_demo
  COMMAND grainczm law ${CMAKE_SOURCE_DIR}/tests/cli/law_demo_small.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.law_demo PROPERTIES
  PASS_REGULAR_EXPRESSION "opening: +peak 35 MPa \\(f_t = 35\\)")

# The grain mesher end to end on a small specimen: the mesh read back holds
# exactly the tessellation's grain boundaries (checked inside the command).
add_test(NAME cli.mesh_small
  COMMAND grainczm mesh ${CMAKE_SOURCE_DIR}/tests/cli/mesh_small.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.mesh_small PROPERTIES
  PASS_REGULAR_EXPRESSION "Mesh: [0-9]+ cells, [0-9]+ nodes .*interface segments over")

# A disc whose tessellation once left a sliver of its rim to no grain.
add_test(NAME cli.mesh_disc_25mm
  COMMAND grainczm mesh ${CMAKE_SOURCE_DIR}/tests/cli/mesh_disc_25mm.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.mesh_disc_25mm PROPERTIES
  PASS_REGULAR_EXPRESSION "Mesh: [0-9]+ cells, [0-9]+ nodes .*interface segments over")

add_test(NAME cli.run_small
  COMMAND grainczm run ${CMAKE_SOURCE_DIR}/tests/cli/run_small.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.run_small PROPERTIES
  PASS_REGULAR_EXPRESSION "Done: 3 steps" RESOURCE_LOCK output/test_run)

# A user mesh: meshed by the gmsh executable, then run.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/output/test_two_blocks)
add_test(NAME cli.two_blocks_mesh
  COMMAND gmsh -2 -format msh41 ${CMAKE_SOURCE_DIR}/meshes/examples/two_blocks.geo
          -o output/test_two_blocks/two_blocks.msh
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.two_blocks_mesh PROPERTIES FIXTURES_SETUP two_blocks)
add_test(NAME cli.run_two_blocks
  COMMAND grainczm run ${CMAKE_SOURCE_DIR}/tests/cli/run_two_blocks.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.run_two_blocks PROPERTIES
  FIXTURES_REQUIRED two_blocks
  PASS_REGULAR_EXPRESSION "10 interface segments.*Done: 2 steps")

# `materials` reads a suite file (which includes the material file and
# overrides it): the recalibrated K_Ic = 4.18 / 4 of feldspar is printed.
add_test(NAME cli.materials_of_suite
  COMMAND grainczm materials ${CMAKE_SOURCE_DIR}/prm/lac_du_bonnet_recalibrated.prm)
set_tests_properties(cli.materials_of_suite PROPERTIES
  PASS_REGULAR_EXPRESSION "K-feldspar +42 +3 +2560 +69.8 +0.28 +1.045")

add_test(NAME cli.help COMMAND grainczm --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "law +drive")

add_test(NAME cli.print_parameters COMMAND grainczm --print-parameters law)
set_tests_properties(cli.print_parameters PROPERTIES
  PASS_REGULAR_EXPRESSION "Allowed: \\[Double 0...1 \\(inclusive\\)\\]\n  set Closure linearization ratio = 0.95")

# Bad input: exit status 1 and a message naming the cause, never a crash.
function(grainczm_expect_error name regex)
  add_test(NAME cli.${name} COMMAND grainczm ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES
    WILL_FAIL TRUE)
  add_test(NAME cli.${name}.message COMMAND grainczm ${ARGN})
  set_tests_properties(cli.${name}.message PROPERTIES
    PASS_REGULAR_EXPRESSION "grainczm: error: .*${regex}")
endfunction()
grainczm_expect_error(missing_file "does not exist"
  law ${CMAKE_SOURCE_DIR}/tests/cli/no_such_file.prm)
grainczm_expect_error(unknown_command "Unknown command 'mesch'"
  mesch ${CMAKE_SOURCE_DIR}/prm/law_demo.prm)
grainczm_expect_error(bad_interface_type "Interface type = 11 does not exist"
  law ${CMAKE_SOURCE_DIR}/tests/cli/bad_interface_type.prm)
grainczm_expect_error(bad_rule "Softening length rule"
  law ${CMAKE_SOURCE_DIR}/tests/cli/bad_rule.prm)

grainczm_expect_error(mesh_grain_too_large "larger than half the specimen"
  mesh ${CMAKE_SOURCE_DIR}/tests/cli/mesh_grain_too_large.prm)

grainczm_expect_error(run_zero_displacement "must not be 0"
  run ${CMAKE_SOURCE_DIR}/tests/cli/run_zero_displacement.prm)

grainczm_expect_error(run_missing_mesh "Cannot read the mesh file"
  run ${CMAKE_SOURCE_DIR}/tests/cli/run_missing_mesh.prm)

# Bad meshes: elements the model cannot use (second order) and an element
# tag given twice, each a named error before deal.II reads the file.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/output/test_bad_mesh)
add_test(NAME cli.bad_meshes_in_place
  COMMAND ${CMAKE_COMMAND} -E copy
          ${CMAKE_SOURCE_DIR}/tests/cli/duplicate_element_tags.msh
          output/test_bad_mesh/duplicate_element_tags.msh
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME cli.second_order_mesh
  COMMAND gmsh -2 -order 2 -format msh41 ${CMAKE_SOURCE_DIR}/meshes/examples/two_blocks.geo
          -o output/test_bad_mesh/two_blocks_order_2.msh
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.bad_meshes_in_place cli.second_order_mesh PROPERTIES
  FIXTURES_SETUP bad_meshes)
foreach(case duplicate_tags second_order)
  add_test(NAME cli.mesh_${case}
    COMMAND grainczm run ${CMAKE_SOURCE_DIR}/tests/cli/run_mesh_${case}.prm
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
set_tests_properties(cli.mesh_duplicate_tags PROPERTIES FIXTURES_REQUIRED bad_meshes
  PASS_REGULAR_EXPRESSION "grainczm: error: The mesh file 'output/test_bad_mesh/duplicate_element_tags.msh' gives the element tag 1 twice")
set_tests_properties(cli.mesh_second_order PROPERTIES FIXTURES_REQUIRED bad_meshes
  PASS_REGULAR_EXPRESSION "grainczm: error: The mesh file 'output/test_bad_mesh/two_blocks_order_2.msh' has elements of gmsh type 8, which the model cannot use")

add_test(NAME format COMMAND ${CMAKE_SOURCE_DIR}/scripts/check_format.sh)

# MPI: the same run on 1 and 2 processes gives the same statistics table
# (reactions, energies, crack counts) to relative 1e-8; the iterative linear
# solver (GMRES + AMG) gives the direct solver's to 1e-6.
function(grainczm_compare_runs name tolerance prm_a out_a np_a prm_b out_b np_b)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/compare_runs.sh $<TARGET_FILE:grainczm>
            ${tolerance} ${CMAKE_SOURCE_DIR}/tests/cli/${prm_a} ${out_a} ${np_a}
            ${CMAKE_SOURCE_DIR}/tests/cli/${prm_b} ${out_b} ${np_b}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(cli.${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "statistics agree to relative ${tolerance}: [0-9]+ lines"
    PROCESSORS 2 RESOURCE_LOCK ${out_a})
endfunction()
grainczm_compare_runs(mpi_same_statistics 1e-8
  run_mpi.prm output/test_run_np1 1 run_mpi_np2.prm output/test_run_np2 2)
grainczm_compare_runs(iterative_solver_same_statistics 1e-6
  run_mpi.prm output/test_run_np1 1 run_mpi_iterative.prm output/test_run_iterative 2)

# Explicit on 1 and 2 processes: every stage ends in equilibrium to the
# unbalanced-force tolerance, so the states (displacement, stresses, strains,
# reactions, stored energies, crack counts) agree to 1e-3; the paths do not
# (the local damping's sign(v) amplifies round-off), so the external work
# (which includes what the damping took) is left out.
grainczm_compare_runs(explicit_mpi_same_states 1e-3
  run_explicit.prm output/test_explicit_np1 1
  run_explicit_np2.prm output/test_explicit_np2 2)
set_tests_properties(cli.explicit_mpi_same_states PROPERTIES
  ENVIRONMENT "COLUMNS=step,platen_displacement_m,axial_stress_Pa,axial_strain,lateral_strain,volumetric_strain,top_reaction_N_per_m,bottom_reaction_N_per_m,load_N,grain_energy_J_per_m,interface_work_J_per_m,elastic_energy_J_per_m,dissipated_energy_J_per_m,points_intact,points_softening_tensile,points_softening_shear,points_softening_mixed,points_broken_tensile,points_broken_shear,points_broken_mixed")
# Explicit against implicit on the same specimen: the end-of-stage stresses,
# reactions and energies match the implicit steps to 2e-3. The lateral
# strain (and so the volumetric one) is compared to 1e-2: with platen
# friction the equilibrium is not unique, and the dynamic path leaves the
# ends' slip a little different from the proportional static path's (the
# explicit run converged to a ratio of 1e-7 stays 0.6 % off; doc/explicit.md).
grainczm_compare_runs(explicit_matches_implicit 2e-3
  run_small.prm output/test_run 1
  run_explicit.prm output/test_explicit_np1 1)
set_tests_properties(cli.explicit_matches_implicit PROPERTIES
  ENVIRONMENT "COLUMNS=step,platen_displacement_m,axial_stress_Pa,axial_strain,top_reaction_N_per_m,bottom_reaction_N_per_m,load_N,grain_energy_J_per_m,interface_work_J_per_m,elastic_energy_J_per_m,dissipated_energy_J_per_m,points_intact,points_softening_tensile,points_softening_shear,points_softening_mixed,points_broken_tensile,points_broken_shear,points_broken_mixed"
  RESOURCE_LOCK "output/test_run;output/test_explicit_np1")
grainczm_compare_runs(explicit_matches_implicit_lateral_strain 1e-2
  run_small.prm output/test_run 1
  run_explicit.prm output/test_explicit_np1 1)
set_tests_properties(cli.explicit_matches_implicit_lateral_strain PROPERTIES
  ENVIRONMENT "COLUMNS=lateral_strain,volumetric_strain"
  RESOURCE_LOCK "output/test_run;output/test_explicit_np1")

grainczm_expect_error(run_explicit_zero_velocity "Platen velocity \\(m/s\\) must be > 0"
  run ${CMAKE_SOURCE_DIR}/tests/cli/run_explicit_zero_velocity.prm)

# A run whose integration goes unstable stops with a numerical fault (exit
# 3) that names the column and the DoF, and records nothing of the step.
add_test(NAME cli.numerical_fault_stops_the_run
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_numerical_fault.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.numerical_fault_stops_the_run PROPERTIES
  PASS_REGULAR_EXPRESSION "numerical fault stopped the run: exit 3, 0 rows, none of them faulty")

# Triangles (P1 grains) against quadrilaterals on the same grain structure:
# the axial stress of each step within 1 % (different meshes).
grainczm_compare_runs(triangles_match_quadrilaterals 1e-2
  run_small.prm output/test_run 1
  run_triangles.prm output/test_run_triangles 1)
set_tests_properties(cli.triangles_match_quadrilaterals PROPERTIES
  ENVIRONMENT "COLUMNS=step,platen_displacement_m,axial_stress_Pa,top_reaction_N_per_m,bottom_reaction_N_per_m" RESOURCE_LOCK output/test_run)

# Both solvers on a 50-grain specimen into grain-boundary cracking: axial
# stress, both reactions and the interface points in every crack state at
# each of the 30 steps/stages within 2e-3.
grainczm_compare_runs(explicit_matches_implicit_cracking 2e-3
  run_50_grains.prm output/test_50_grains_implicit 1
  run_50_grains_explicit.prm output/test_50_grains_explicit 1)
set_tests_properties(cli.explicit_matches_implicit_cracking PROPERTIES
  ENVIRONMENT "COLUMNS=step,platen_displacement_m,axial_stress_Pa,top_reaction_N_per_m,bottom_reaction_N_per_m,load_N,points_intact,points_softening_tensile,points_softening_shear,points_softening_mixed,points_broken_tensile,points_broken_shear,points_broken_mixed")

# Snap-back under displacement control (issue 6's bar): the run stops just
# at the peak (f_t = 23.4 MPa of the quartz-biotite interface) with a
# message naming the cause, and keeps every accepted step.
add_test(NAME cli.snapback_bar_mesh
  COMMAND gmsh -2 -format msh41 ${CMAKE_SOURCE_DIR}/tests/cli/snapback_bar.geo
          -o output/test_snapback/snapback_bar.msh
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.snapback_bar_mesh PROPERTIES FIXTURES_SETUP snapback_bar)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/output/test_snapback)
add_test(NAME cli.arc_length_through_snap_back
  COMMAND grainczm run ${CMAKE_SOURCE_DIR}/tests/cli/run_snapback_bar_arc_length.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.arc_length_through_snap_back PROPERTIES
  FIXTURES_REQUIRED snapback_bar
  PASS_REGULAR_EXPRESSION "dissipation control, [^\n]* J/m per step\n.*\\[dissipation [^\n]*\n.*displacement control\n.*axial stress +-?[0-9.]+e-[0-9]+ MPa  Newton [0-9]+  \\[[0-9]+ s[^\n]*\\]\nDone: [0-9]+ steps")
add_test(NAME cli.displacement_control_stops_at_snap_back
  COMMAND grainczm run ${CMAKE_SOURCE_DIR}/tests/cli/run_snapback_bar.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.displacement_control_stops_at_snap_back PROPERTIES
  FIXTURES_REQUIRED snapback_bar
  PASS_REGULAR_EXPRESSION "axial stress +-23\\.[1-4][0-9]* MPa  Newton [0-9]+  \\[[0-9]+ s[^\n]*\\]\n(displacement control: Newton fails[^\n]*\n)+Stopped in step [0-9]+ \\(time [^)]*\\): no step from platen displacement -[0-9.e-]+ m converges[^\n]*snap-back[^\n]* largest out-of-balance force [^\n]* at DoF [0-9]+ \\(y at \\([0-9.]+, 50\\) mm\\)\\. Every accepted step is in statistics.csv; the last one, step [0-9]+, is the run's end in the checkpoint in output/test_snapback/checkpoint\\.")

# Issue 6 and 5: a small Brazilian disc (44 grains). The implicit solver
# traces it through the peak to 50 % post-peak (snap-backs under dissipation
# control); the explicit solver loads it past the peak; same peak within 3 %.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/output/test_brazilian_implicit
                    ${CMAKE_BINARY_DIR}/output/test_brazilian_explicit)
add_test(NAME cli.brazilian_implicit_post_peak
  COMMAND grainczm run ${CMAKE_SOURCE_DIR}/tests/cli/run_brazilian_small.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.brazilian_implicit_post_peak PROPERTIES
  FIXTURES_SETUP brazilian_implicit
  PASS_REGULAR_EXPRESSION "\\[dissipation [^\n]*\n.*Stopped post-peak: the axial stress [0-9.]+ MPa is below 0.5 of the peak")
add_test(NAME cli.brazilian_explicit_past_peak
  COMMAND grainczm run ${CMAKE_SOURCE_DIR}/tests/cli/run_brazilian_small_explicit.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.brazilian_explicit_past_peak PROPERTIES
  FIXTURES_SETUP brazilian_explicit
  PASS_REGULAR_EXPRESSION "Stopped post-peak: the axial stress [0-9.]+ MPa is below 0.5 of the peak")
add_test(NAME cli.brazilian_same_peak
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/compare_peaks.sh 0.03
          output/test_brazilian_implicit/statistics.csv
          output/test_brazilian_explicit/statistics.csv
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.brazilian_same_peak PROPERTIES
  FIXTURES_REQUIRED "brazilian_implicit;brazilian_explicit")
# The same disc ended by its splitting drop alone: the stage that splits it
# stops the run, where the stress falls from the peak to below half of it.
# Before, that stage is taken again in halves (Explicit/Peak refinements),
# so the peak is at or above the unrefined stages' 36.49 MPa.
add_test(NAME cli.brazilian_ends_at_split
  COMMAND grainczm run ${CMAKE_SOURCE_DIR}/tests/cli/run_brazilian_small_split.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.brazilian_ends_at_split PROPERTIES
  FIXTURES_SETUP brazilian_split
  PASS_REGULAR_EXPRESSION "stage taken again in halves[^\n]*\n(stage +[0-9]+ [^\n]*\n)+Stopped at the drop: the axial stress fell by [0-9.]+ MPa in this stage, more than 0.2 of the peak 3(6\\.[5-9]|7\\.)[0-9]* MPa")
# Issue 25: the same run stopped while halves of a refined stage are still
# to be taken; resumed, byte for byte the straight run above.
add_test(NAME cli.resume_inside_peak_refinement
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_resume_refinement.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.resume_inside_peak_refinement PROPERTIES
  FIXTURES_REQUIRED brazilian_split
  PASS_REGULAR_EXPRESSION "resumed inside a refinement: identical to the straight run")
# The same disc under IMPL-EX damage integration: to 50 % post-peak under
# displacement control, the explicit solver's peak within 3 %.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/output/test_brazilian_impl_ex)
add_test(NAME cli.brazilian_impl_ex_post_peak
  COMMAND grainczm run ${CMAKE_SOURCE_DIR}/tests/cli/run_brazilian_small_impl_ex.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.brazilian_impl_ex_post_peak PROPERTIES
  FIXTURES_SETUP brazilian_impl_ex
  PASS_REGULAR_EXPRESSION "impl-ex step[^\n]*\n.*Stopped post-peak: the axial stress [0-9.]+ MPa is below 0.5 of the peak")
add_test(NAME cli.brazilian_impl_ex_same_peak
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/compare_peaks.sh 0.03
          output/test_brazilian_impl_ex/statistics.csv
          output/test_brazilian_explicit/statistics.csv
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.brazilian_impl_ex_same_peak PROPERTIES
  FIXTURES_REQUIRED "brazilian_impl_ex;brazilian_explicit")

# Issue 7: the virtual laboratory. A miniature suite end to end, its report
# checked against physical bounds; bad suite input with named messages.
add_test(NAME cli.suite_tiny
  COMMAND grainczm suite ${CMAKE_SOURCE_DIR}/tests/cli/suite_tiny.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.suite_tiny PROPERTIES FIXTURES_SETUP suite_tiny
  PASS_REGULAR_EXPRESSION "Report: output/test_suite_tiny/report.md")
add_test(NAME cli.suite_tiny_report
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_suite.sh output/test_suite_tiny
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.suite_tiny_report PROPERTIES FIXTURES_REQUIRED suite_tiny
  RESOURCE_LOCK output/test_suite_tiny)
# Suite/Resume: the finished tests read back, one without its checkpoint
# run anew, the same report.
add_test(NAME cli.suite_resume_reuses_tests
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_suite_resume.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli output/test_suite_tiny
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.suite_resume_reuses_tests PROPERTIES
  FIXTURES_REQUIRED suite_tiny RESOURCE_LOCK output/test_suite_tiny
  PASS_REGULAR_EXPRESSION "resumed suite: 2 tests read back, 1 run anew, the same report")
# Suite/Processes per test: the tests side by side, one per process, give
# the one-process suite's report; a group size that does not divide the
# process count is refused.
add_test(NAME cli.suite_side_by_side
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_suite_side_by_side.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli output/test_suite_tiny
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.suite_side_by_side PROPERTIES
  FIXTURES_REQUIRED suite_tiny RESOURCE_LOCK output/test_suite_tiny PROCESSORS 2
  PASS_REGULAR_EXPRESSION "side by side: 3 tests on 2 processes, the one-process suite's report")
grainczm_expect_error(suite_bad_group "Processes per test = 2 does not divide the 1 MPI processes of this run; allowed: 0 \\(all\\), 1\\."
  suite ${CMAKE_SOURCE_DIR}/tests/cli/suite_bad_group.prm)
# With grainczm's calibration of the interfaces the quick UCS peaks and
# softens (doc/validation.md): the run stops at half the peak.
add_test(NAME cli.ucs_recalibrated
  COMMAND grainczm run ${CMAKE_SOURCE_DIR}/tests/cli/run_ucs_recalibrated.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.ucs_recalibrated PROPERTIES
  FIXTURES_SETUP ucs_recalibrated PASS_REGULAR_EXPRESSION "Stopped post-peak")
add_test(NAME cli.ucs_recalibrated_post_peak
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_post_peak.sh
          output/test_ucs_recalibrated/statistics.csv
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.ucs_recalibrated_post_peak PROPERTIES
  FIXTURES_REQUIRED ucs_recalibrated)
# A compression test ends once its peak is confirmed (Run/Stop at
# displacement past the peak): at the first stage where the rule holds,
# and alike when resumed (doc/lab.md).
add_test(NAME cli.ucs_stops_past_the_peak
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_past_peak.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.ucs_stops_past_the_peak PROPERTIES
  RESOURCE_LOCK output/test_ucs_past_peak
  PASS_REGULAR_EXPRESSION "stopped past the peak at stage [0-9]+, resumed alike")
# Under lateral strain control the quick UCS switches to stages that hold
# the lateral strain once it dilates, each ending on its target.
add_test(NAME cli.ucs_lateral_control
  COMMAND grainczm run ${CMAKE_SOURCE_DIR}/tests/cli/run_ucs_recalibrated_lateral.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.ucs_lateral_control PROPERTIES
  FIXTURES_SETUP ucs_lateral_control PASS_REGULAR_EXPRESSION "Stopped post-peak")
add_test(NAME cli.ucs_lateral_control_on_target
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_lateral_control.sh
          output/test_ucs_lateral_control/log.txt
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.ucs_lateral_control_on_target PROPERTIES
  FIXTURES_REQUIRED ucs_lateral_control)
add_test(NAME cli.resume_lateral_control
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_resume_lateral.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.resume_lateral_control PROPERTIES
  FIXTURES_REQUIRED ucs_lateral_control
  PASS_REGULAR_EXPRESSION "resumed lateral run identical to the straight one")
# The implicit solver under lateral strain control: lateral steps on
# their prescribed increments, the platen going back, to 50 % post-peak;
# and such a run stopped inside a relaxation at a held lateral strain and
# resumed.
add_test(NAME cli.ucs_implicit_lateral_control
  COMMAND grainczm run ${CMAKE_SOURCE_DIR}/tests/cli/run_ucs_implicit_lateral.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.ucs_implicit_lateral_control PROPERTIES
  FIXTURES_SETUP ucs_implicit_lateral_control PASS_REGULAR_EXPRESSION "Stopped post-peak")
add_test(NAME cli.ucs_implicit_lateral_control_on_target
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_implicit_lateral.sh
          output/test_ucs_implicit_lateral
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.ucs_implicit_lateral_control_on_target PROPERTIES
  FIXTURES_REQUIRED ucs_implicit_lateral_control)
add_test(NAME cli.resume_implicit_lateral
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_resume_implicit.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli resume_implicit_lateral 60 120
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.resume_implicit_lateral PROPERTIES
  PASS_REGULAR_EXPRESSION "resumed implicit run identical to the straight one: 121 lines"
  RESOURCE_LOCK output/test_resume_implicit_lateral)
# A suite of some tests only runs them and marks what it cannot measure.
add_test(NAME cli.suite_full_triangles
  COMMAND bash -c "'$<TARGET_FILE:grainczm>' suite '${CMAKE_SOURCE_DIR}/tests/cli/suite_full_triangles.prm' > /dev/null && grep -E '^ +set Element type += triangle' output/test_suite_full_triangles/brazilian/parameters.prm"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.suite_full_triangles PROPERTIES
  PASS_REGULAR_EXPRESSION "Element type += triangle"
  FIXTURES_SETUP suite_full_triangles)
# The report of a Brazilian-only suite links the disc's figures, not the
# UCS's.
add_test(NAME cli.suite_report_figures
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_report_figures.sh output/test_suite_full_triangles
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.suite_report_figures PROPERTIES
  FIXTURES_REQUIRED suite_full_triangles
  PASS_REGULAR_EXPRESSION "report figures: [0-9]+ linked, each of a test that ran")
add_test(NAME cli.suite_some_tests
  COMMAND grainczm suite ${CMAKE_SOURCE_DIR}/tests/cli/suite_some_tests.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.suite_some_tests PROPERTIES
  FIXTURES_SETUP suite_some_tests)
add_test(NAME cli.suite_some_tests_report
  COMMAND grep -Ec "^[|] (UCS [(]MPa[)] [|] 200 ± 22 [|] 207 [|] ([0-9]|no peak up to [0-9])|Tensile strength [(]MPa[)] [|] 9.3 ± 1.3 [|] 10.8 [|] ([0-9]|no peak up to [0-9])|Friction angle [(]degree[)] [|].*not measured|Cohesion [(]MPa[)] [|].*not measured)"
          output/test_suite_some_tests/report.md
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.suite_some_tests_report PROPERTIES
  FIXTURES_REQUIRED suite_some_tests PASS_REGULAR_EXPRESSION "^4\n")
grainczm_expect_error(suite_no_realization "Number of realizations = 0"
  suite ${CMAKE_SOURCE_DIR}/tests/cli/suite_no_realization.prm)
grainczm_expect_error(suite_bad_past_peak "Suite/Axial strain past the peak \\(%\\) = 'three stages': expected auto or a number >= 0"
  suite ${CMAKE_SOURCE_DIR}/tests/cli/suite_bad_past_peak.prm)

# A long explicit run stopped (Run/Maximum steps, or killed) and resumed
# from its checkpoint (Run/Resume) gives the same stages bit for bit as one
# run on the same processes; a checkpoint of other parameters, another
# process count or a damaged file is refused with a named message.
add_test(NAME cli.resume_same_stages
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_resume.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.resume_same_stages PROPERTIES
  PASS_REGULAR_EXPRESSION "resumed run identical to the straight one: 7 lines"
  PROCESSORS 2 RESOURCE_LOCK output/test_resume)
# SIGTERM and SIGINT stop a run after its stage with a checkpoint; the
# resume gives the straight run's stages; 2 processes stop together.
# Where a run is: plain progress lines, or one line rewritten in place.
add_test(NAME cli.progress_line
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_progress.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.progress_line PROPERTIES
  PASS_REGULAR_EXPRESSION "progress shown as plain lines and as a terminal line"
  RESOURCE_LOCK output/test_progress)
add_test(NAME cli.interrupt_and_resume
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_interrupt.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.interrupt_and_resume PROPERTIES
  PASS_REGULAR_EXPRESSION "interrupted runs stop, say how to go on and resume"
  PROCESSORS 2 RESOURCE_LOCK output/test_interrupt)
# The same for the implicit solver, stopped inside a relaxation.
add_test(NAME cli.resume_implicit_same_steps
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_resume_implicit.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.resume_implicit_same_steps PROPERTIES
  PASS_REGULAR_EXPRESSION "resumed implicit run identical to the straight one: 111 lines"
  RESOURCE_LOCK output/test_resume_implicit)

# Issue 23: `grainczm study`. A tiny study (two mesh levels x two damping
# coefficients) side by side on two processes, its table, mesh sequence and
# plot; a resume that reads finished cases back; bad study files named.
add_test(NAME cli.study_tiny
  COMMAND mpirun --oversubscribe -np 2 $<TARGET_FILE:grainczm> study ${CMAKE_SOURCE_DIR}/tests/cli/study_tiny.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.study_tiny PROPERTIES FIXTURES_SETUP study_tiny PROCESSORS 2
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  PASS_REGULAR_EXPRESSION "Study: .*output/test_study_tiny/study.md")
add_test(NAME cli.study_tiny_results
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_study.sh output/test_study_tiny
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.study_tiny_results PROPERTIES FIXTURES_REQUIRED study_tiny
  RESOURCE_LOCK output/test_study_tiny)
add_test(NAME cli.study_resume
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_study_resume.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli output/test_study_tiny
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.study_resume PROPERTIES FIXTURES_REQUIRED study_tiny
  RESOURCE_LOCK output/test_study_tiny PROCESSORS 2
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  PASS_REGULAR_EXPRESSION "resumed study: 3 cases read back, 1 run anew, the same results")
add_test(NAME cli.study_interrupt_and_resume
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_study_interrupt.sh $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR}/tests/cli output/test_study_tiny
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.study_interrupt_and_resume PROPERTIES FIXTURES_REQUIRED study_tiny
  RESOURCE_LOCK output/test_study_tiny
  PASS_REGULAR_EXPRESSION "interrupted study resumed: a case read back, one resumed, the same results")
grainczm_expect_error(study_set_by_suite "the suite sets this entry for each of its tests \\(test brazilian runs with 0.01\\)"
  study ${CMAKE_SOURCE_DIR}/tests/cli/study_set_by_suite.prm)
grainczm_expect_error(study_unknown_entry "Study/Entry 'Mesh/Elements acros a grain' is not an entry of a suite file"
  study ${CMAKE_SOURCE_DIR}/tests/cli/study_unknown_entry.prm)
grainczm_expect_error(study_bad_value "the value 'hexagon' is not allowed"
  study ${CMAKE_SOURCE_DIR}/tests/cli/study_bad_value.prm)
grainczm_expect_error(study_empty_values "Study/Values is empty"
  study ${CMAKE_SOURCE_DIR}/tests/cli/study_empty_values.prm)

# Issue 25: SIGKILL at random moments leaves whole statistics (CSV and
# HDF5, read back) and a checkpoint that resumes to the straight run.
add_executable(dump_statistics_h5 dump_statistics_h5.cc)
deal_ii_setup_target(dump_statistics_h5)
add_test(NAME cli.kill_at_random_moments
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_kill.sh $<TARGET_FILE:grainczm>
          $<TARGET_FILE:dump_statistics_h5> ${CMAKE_SOURCE_DIR}/tests/cli
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.kill_at_random_moments PROPERTIES
  RESOURCE_LOCK output/test_interrupt
  PASS_REGULAR_EXPRESSION "runs killed at random moments left whole statistics and checkpoints")

# Issue 23: a model-level strength check. One straight boundary between two
# grains at 30 and 45 degrees to the load, uniaxial and at 10 MPa: the peak
# at Coulomb's closed form within 1 %. (The 45-degree mesh has a node on a
# half step of the reader's coordinate grid, which once left its boundary
# unpaired.)
add_test(NAME cli.single_boundary_coulomb
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_coulomb.sh $<TARGET_FILE:grainczm> gmsh ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.single_boundary_coulomb PROPERTIES
  PASS_REGULAR_EXPRESSION "single-boundary peaks at the Coulomb stress within 1 %")

# Issue 25: a mutation fuzzer over the parameter layer and the MSH reader,
# 30 s from the project's own prm files and meshes (a fixed seed, so that
# CI is repeatable; --seed and --seconds by hand explore further). It must
# find a crash where there is one.
add_test(NAME cli.fuzz_inputs
  COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_inputs.py $<TARGET_FILE:grainczm>
          ${CMAKE_SOURCE_DIR} output/test_fuzz --seconds 30 --seed 1
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.fuzz_inputs PROPERTIES
  PASS_REGULAR_EXPRESSION "no crash, no internal error, no hang")
add_test(NAME cli.fuzz_reports_a_crash
  COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_inputs.py
          ${CMAKE_SOURCE_DIR}/tests/fuzz/crashing_grainczm.sh
          ${CMAKE_SOURCE_DIR} output/test_fuzz_crash --seconds 3 --seed 1
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.fuzz_reports_a_crash PROPERTIES
  PASS_REGULAR_EXPRESSION "finding: .*status -11; input saved")

# A user's own specimen (issue 26): supports and loads on named curves,
# plane stress and a thickness, checked against exact elastic loads; bad
# boundary conditions, each a named error.
add_test(NAME cli.block_tension
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_block_tension.sh $<TARGET_FILE:grainczm> gmsh ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.block_tension PROPERTIES
  PASS_REGULAR_EXPRESSION "check_block_tension: all passed")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/output/test_block_errors)
add_test(NAME cli.block_errors_mesh
  COMMAND gmsh -2 -format msh41 ${CMAKE_SOURCE_DIR}/meshes/examples/block.geo
          -o output/test_block_errors/block.msh
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.block_errors_mesh PROPERTIES FIXTURES_SETUP block_errors)
foreach(case
    "bc_unknown_curve|names curve 'nowhere', but the mesh has no physical curve or point of that name \\(it has: bottom, left, right, top, right_bottom \\(point\\), right_top \\(point\\)\\)"
    "bc_rigid_body|free to move in y as a rigid body"
    "bc_named_twice|Roller along y and Fixed both prescribe u_x of curve 'left'"
    "bc_corner_conflict|meet at the node at \\(20, 0\\) mm and prescribe different u_x"
    "bc_syntax|Load displacement: the item 'right x 1' has no ':'"
    "bc_confinement|Confining stress \\(MPa\\) acts on the lab's 'left' and 'right' sides"
    "cohesive_unknown_curve|Mesh/Cohesive curves names 'joint', but the mesh file")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  grainczm_expect_error(${name} "${regex}" run ${CMAKE_SOURCE_DIR}/tests/cli/${name}.prm)
  set_tests_properties(cli.${name} cli.${name}.message PROPERTIES
    FIXTURES_REQUIRED block_errors WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()

# The DCB example (issue 26): beam theory with root rotation, 20 mm of growth.
add_test(NAME cli.example_dcb
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_dcb.sh $<TARGET_FILE:grainczm> gmsh ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.example_dcb PROPERTIES
  PASS_REGULAR_EXPRESSION "check_dcb: passed")

# The direct tension example (issue 26): a grain specimen between glued
# ends splits, and its energy balances at every step.
add_test(NAME cli.example_direct_tension
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_direct_tension.sh $<TARGET_FILE:grainczm> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.example_direct_tension PROPERTIES
  PASS_REGULAR_EXPRESSION "check_direct_tension: passed")

# The mixed-mode example (issue 26): a joint at 45 degrees to the pull
# dissipates what the law does along proportional paths that bracket it.
add_test(NAME cli.example_mixed_mode
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_mixed_mode.sh $<TARGET_FILE:grainczm> gmsh ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.example_mixed_mode PROPERTIES
  PASS_REGULAR_EXPRESSION "check_mixed_mode: passed")

# The notched beam (issue 26): crack-mouth-opening control through the peak
# and the tail; below LEFM, and the work of fracture recovers G_c.
add_test(NAME cli.example_notched_beam
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_notched_beam.sh $<TARGET_FILE:grainczm> gmsh ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.example_notched_beam PROPERTIES
  PASS_REGULAR_EXPRESSION "check_notched_beam: passed")
grainczm_expect_error(suite_boundary_conditions "its file must not set Boundary conditions"
  suite ${CMAKE_SOURCE_DIR}/tests/cli/suite_boundary_conditions.prm)

# Issue 25: a disk that fills up (a small tmpfs; skipped where none can be
# mounted) stops the run by name and loses nothing already written.
add_test(NAME cli.disk_full
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/check_disk_full.sh $<TARGET_FILE:grainczm>
          $<TARGET_FILE:dump_statistics_h5> ${CMAKE_SOURCE_DIR}/tests/cli
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cli.disk_full PROPERTIES
  SKIP_RETURN_CODE 77 SKIP_REGULAR_EXPRESSION "no tmpfs: skipped"
  PASS_REGULAR_EXPRESSION "a full disk stopped the run by name")
