#!/bin/bash
# check_suite_resume.sh <grainczm> <tests/cli folder> REPORT_DIR: a suite
# run again with Suite/Resume reads its finished tests back instead of
# running them, runs a test whose checkpoint is gone anew, and writes the
# same report and results as the first run.
set -uo pipefail
grainczm=$1 prm=$2 r=$3
fail() { echo "check_suite_resume: $*"; exit 1; }
[ -d "$r/ucs/checkpoint" ] || fail "the first suite left no checkpoint in $r/ucs"
cp "$r/report.md" "$r/report.first.md"
cp "$r/results.json" "$r/results.first.json"
rm -rf "$r/biaxial_10MPa/checkpoint"
output=$("$grainczm" suite "$prm/suite_tiny_resume.prm" 2>&1) || fail "the resumed suite failed: $output"
for expected in "ucs: done before, its results are read back" \
                "brazilian: done before, its results are read back" \
                "biaxial_10MPa: run anew (no checkpoint)"; do
  grep -qF "=== $expected" <<< "$output" || fail "no '$expected' in: $output"
done
cmp "$r/report.first.md" "$r/report.md" || fail "report.md differs"
cmp "$r/results.first.json" "$r/results.json" || fail "results.json differs"
echo "resumed suite: 2 tests read back, 1 run anew, the same report"
