#!/bin/bash
# check_study_resume.sh <grainczm> <tests/cli folder> STUDY_DIR: the tiny
# study run again with Study/Resume reads its finished cases back, runs the
# case whose checkpoint is gone anew, and gives the same results (but for
# the wall times).
set -uo pipefail
grainczm=$1 prm=$2 d=$3
fail() { echo "check_study_resume: $*"; exit 1; }
gone="elements_across_a_grain_3__local_damping_coefficient_0.7"
[ -d "$d/cases/$gone/brazilian/checkpoint" ] || fail "the first study left no checkpoint in $d/cases/$gone"
header=$(head -1 "$d/results.csv")
wall=$(tr ',' '\n' <<< "$header" | grep -nx wall_time_s | cut -d: -f1)
without_wall() { cut -d, -f"1-$((wall - 1))" "$1"; }
without_wall "$d/results.csv" > "$d/results.first.csv"
rm -rf "$d/cases/$gone/brazilian/checkpoint"
output=$(OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 "$grainczm" study "$prm/study_tiny_resume.prm" 2>&1) || fail "the resumed study failed: $output"
done_before=$(grep -c "=== brazilian: done before, its results are read back" <<< "$output")
[ "$done_before" -eq 3 ] || fail "$done_before cases read back, expected 3: $output"
grep -qF "=== brazilian: run anew (no checkpoint)" <<< "$output" || fail "the case without its checkpoint did not run anew: $output"
without_wall "$d/results.csv" | cmp - "$d/results.first.csv" || fail "results.csv differs from the first study's"
echo "resumed study: 3 cases read back, 1 run anew, the same results"
