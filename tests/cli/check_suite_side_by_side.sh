#!/bin/bash
# check_suite_side_by_side.sh <grainczm> <tests/cli folder> REFERENCE_DIR:
# the miniature suite on 2 processes with Suite/Processes per test = 1
# runs its tests side by side, each on one process, and so must give the
# statistics, results and report of the same suite run on one process
# (REFERENCE_DIR, from cli.suite_tiny) to the last byte; each group shows
# its test's progress.
set -uo pipefail
grainczm=$1 prm=$2 reference=$3
r=output/test_suite_tiny_side_by_side
fail() { echo "check_suite_side_by_side: $*"; exit 1; }
output=$(OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
  mpirun --oversubscribe -np 2 "$grainczm" suite "$prm/suite_tiny_side_by_side.prm" 2>&1) ||
  fail "the suite failed: $output"
# Each group shows its test's progress as plain lines that name the test.
for expected in "(ucs) on process 0" "(biaxial_10MPa) on process 1" "(brazilian) on process 0" \
  "test 1 of 3 (ucs): stage 1 of" "test 2 of 3 (biaxial_10MPa): stage 1 of"; do
  grep -qF "$expected" <<< "$output" || fail "no '$expected' in: $output"
done
for test in ucs biaxial_10MPa brazilian; do
  cmp "$reference/$test/statistics.csv" "$r/$test/statistics.csv" ||
    fail "$test/statistics.csv differs from the one-process suite's"
done
cmp "$reference/results.json" "$r/results.json" || fail "results.json differs"
cmp "$reference/results.csv" "$r/results.csv" || fail "results.csv differs"
cmp "$reference/report.md" "$r/report.md" || fail "report.md differs"
echo "side by side: 3 tests on 2 processes, the one-process suite's report"
