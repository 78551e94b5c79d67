#!/usr/bin/env bash
# Builds (Release) and runs the benchmarks, printing the figures recorded in
# doc/performance.md together with the machine they ran on.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/{print $2}') GiB"
echo "date: $(date -u +%Y-%m-%d)  commit: $(git rev-parse --short HEAD 2> /dev/null || echo none)"
echo

# The seed's full-size specimens through failure (issue 22):
#   bash scripts/benchmark.sh full-size
# runs only these, one after the other on 2 processes, and prints each
# one's time step, peak, stages and wall time.
if [ "${1:-}" = full-size ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  peak() {
    awk -F, 'NR > 1 { if ($3 > p) { p = $3; s = $1 } n++ }
      END { printf "  peak %.4g MPa at stage %d of %d\n", p / 1e6, s, n }' "$1"
  }
  echo "full-size 50 mm disc (recalibrated), to its splitting drop"
  start=$(date +%s)
  mpirun -np 2 ./build/grainczm suite prm/benchmarks/suite_full_brazilian.prm > /dev/null
  grep -E "^Explicit|^Done" output/benchmarks/suite_full_brazilian/brazilian/log.txt | cut -c1-400
  peak output/benchmarks/suite_full_brazilian/brazilian/statistics.csv
  echo "  whole command: $(( $(date +%s) - start )) s"
  for prm in explicit_ucs_post_peak_factor_2 explicit_ucs_post_peak; do
    echo
    echo "$prm (recalibrated), to 50 % post-peak"
    start=$(date +%s)
    mpirun -np 2 ./build/grainczm run prm/benchmarks/$prm.prm > /dev/null
    grep -E "^Model|^Explicit|^Done" output/benchmarks/$prm/log.txt | cut -c1-400
    peak output/benchmarks/$prm/statistics.csv
    echo "  whole command: $(( $(date +%s) - start )) s"
  done
  exit 0
fi

# The cross-check modes' helpers: a run's peak and its platen travel, a
# command's wall time in s, and the two solvers' peaks side by side.
peak_at() {
  awk -F, 'NR > 1 && $3 > p { p = $3; d = $2 } END { printf "%.6g %.4g", p / 1e6, d * 1e6 }' "$1"
}
timed() {
  local start
  start=$(date +%s)
  "$@" > /dev/null
  echo $(( $(date +%s) - start ))
}
compare() {
  read -r pe de <<< "$(peak_at "$2")"
  read -r pi di <<< "$(peak_at "$4")"
  echo "$1: explicit peak $pe MPa at $de um ($3 s), implicit $pi MPa at $di um ($5 s):" \
    "$(awk -v e="$pe" -v i="$pi" 'BEGIN { printf "%+.2f %%", 100 * (i / e - 1) }')"
}

# The implicit solver against the explicit one on the factor-2 UCS and the
# full-size disc (issue 22), one process each, side by side:
#   bash scripts/benchmark.sh cross-check
# prints both peaks, how far apart they are, and each run's wall time.
if [ "${1:-}" = cross-check ]; then
  echo "factor-2 UCS on triangles, side by side on one process each"
  timed ./build/grainczm run prm/studies/ucs_factor_2_triangles_peak.prm > /tmp/grainczm_explicit_s &
  timed ./build/grainczm run prm/benchmarks/implicit_ucs_factor_2_triangles.prm > /tmp/grainczm_implicit_s
  wait
  compare "factor-2 UCS (axial stress)" output/studies/ucs_factor_2_triangles_peak/statistics.csv \
    "$(cat /tmp/grainczm_explicit_s)" output/benchmarks/implicit_ucs_factor_2_triangles/statistics.csv \
    "$(cat /tmp/grainczm_implicit_s)"
  echo "full-size disc, side by side on one process each"
  timed ./build/grainczm suite prm/benchmarks/suite_full_brazilian.prm > /tmp/grainczm_explicit_s &
  timed ./build/grainczm suite prm/benchmarks/suite_full_brazilian_implicit.prm > /tmp/grainczm_implicit_s
  wait
  compare "full-size disc (P/D; the BTS is 2/pi of it)" \
    output/benchmarks/suite_full_brazilian/brazilian/statistics.csv "$(cat /tmp/grainczm_explicit_s)" \
    output/benchmarks/suite_full_brazilian_implicit/brazilian/statistics.csv "$(cat /tmp/grainczm_implicit_s)"
  exit 0
fi

# The two solvers on the seed's full-size UCS (issue 22), one after the
# other on 2 processes (about 15 and 16 minutes):
#   bash scripts/benchmark.sh cross-check-full-size
# prints both peaks, how far apart they are, and each run's wall time.
if [ "${1:-}" = cross-check-full-size ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  te=$(timed mpirun -np 2 ./build/grainczm run prm/benchmarks/explicit_ucs_full_size_peak.prm)
  ti=$(timed mpirun -np 2 ./build/grainczm run prm/benchmarks/implicit_ucs_full_size.prm)
  compare "full-size UCS (axial stress)" output/benchmarks/explicit_ucs_full_size_peak/statistics.csv \
    "$te" output/benchmarks/implicit_ucs_full_size/statistics.csv "$ti"
  exit 0
fi

./build/benchmark_law prm/benchmarks/law.prm

echo
echo "grain meshes: tessellate + mesh with gmsh + duplicate + read into deal.II"
for f in 2 1.4 1; do
  /usr/bin/time -f "  wall %e s, peak memory %M KB" ./build/grainczm mesh \
    prm/benchmarks/mesh_ucs_factor_$f.prm 2>&1 | grep -E "^Grain structure|^Mesh:|quality|^Time|wall"
done

# The rest runs on 1 and 2 processes (Open MPI wants to be told when it runs
# as root, as in containers).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for np in 1 2; do
  echo
  echo "implicit, default UCS, 3 elastic steps, GMRES + AMG, $np process(es)"
  mpirun --oversubscribe -np $np ./build/grainczm run prm/benchmarks/run_ucs_elastic_amg.prm |
    grep -E "^Model|^step|^Done|assembly|linear solve"
done
echo
echo "implicit, default UCS, MUMPS, 1 process"
./build/grainczm run prm/benchmarks/run_ucs_elastic.prm | grep -E "^step|^Done|assembly|linear solve"
for f in 2 1.4 1; do
  for np in 1 2; do
    echo
    echo "explicit, UCS grain size factor $f, $np process(es)"
    mpirun --oversubscribe -np $np ./build/grainczm run prm/benchmarks/explicit_ucs_factor_$f.prm |
      grep -E "^Model|^Explicit|^Done"
  done
done

# Path following (issue 6) against the explicit solver on the same small
# Brazilian disc: steps, Newton iterations and wall time, peak.
echo
echo "small Brazilian disc (44 grains), implicit with automatic path following, to 50 % post-peak"
./build/grainczm run tests/cli/run_brazilian_small.prm > /dev/null
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { n++; it += $c["newton_iterations"]; if ($c["constraint"] == 1) d++; if ($3 > p) p = $3 }
  END { printf "  %d steps (%d under dissipation control), %d Newton iterations, peak P/D %.4g MPa\n", n, d, it, p / 1e6 }' \
  output/test_brazilian_implicit/statistics.csv
grep "^Done" output/test_brazilian_implicit/log.txt
echo "the same disc, implicit with IMPL-EX damage integration (target damage increment 0.01), to 50 % post-peak"
./build/grainczm run tests/cli/run_brazilian_small_impl_ex.prm > /dev/null
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { n++; it += $c["newton_iterations"]; if ($3 > p) p = $3 }
  END { printf "  %d steps, %d Newton iterations, peak P/D %.4g MPa\n", n, it, p / 1e6 }' \
  output/test_brazilian_impl_ex/statistics.csv
grep "^Done" output/test_brazilian_impl_ex/log.txt
echo "the same disc, explicit, to just past the peak"
./build/grainczm run tests/cli/run_brazilian_small_explicit.prm | grep -E "^Explicit|^Done"
awk -F, 'NR > 1 { if ($3 > p) p = $3 } END { printf "  peak P/D %.4g MPa\n", p / 1e6 }' \
  output/test_brazilian_explicit/statistics.csv

# The suite (issue 7): the main job's wall time, per test (target: the
# whole quick suite under 15 minutes on 2 cores).
echo
echo "suite, quick resolution, explicit, 2 processes"
start=$(date +%s)
mpirun --oversubscribe -np 2 ./build/grainczm suite prm/lac_du_bonnet.prm > /dev/null
echo "  whole suite: $(( $(date +%s) - start )) s"
for log in output/suite/*/log.txt; do
  echo "  $(basename "$(dirname "$log")"): $(grep '^Done' "$log" | sed 's/;.*//')"
done
