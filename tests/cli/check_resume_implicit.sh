#!/bin/bash
# A stopped implicit run resumed from its checkpoint takes the same steps,
# bit for bit, as the run done in one go, also when it stopped in the
# middle of a relaxation. On one process: MUMPS on several schedules its
# work dynamically, so two runs on two processes, resumed or not, can
# differ in the last digits (seen in CI: 36677981.34 against .33 Pa).
#   check_resume_implicit.sh <grainczm> <tests/cli folder> [NAME FIRST TOTAL]
# runs run_NAME_straight.prm (TOTAL steps), run_NAME_first.prm (stops after
# FIRST) and run_NAME_rest.prm (resumes it); default: resume_implicit, the
# small disc, 90 of 110 steps.
set -uo pipefail
grainczm=$1 prm=$2 name=${3:-resume_implicit} first=${4:-90} total=${5:-110}
run() { "$grainczm" run "$@" > /dev/null; }
fail() { echo "check_resume_implicit: $*"; exit 1; }
straight=output/test_${name}_straight stopped=output/test_${name}
rm -rf "$straight" "$stopped"
run "$prm/run_${name}_straight.prm" || fail "the straight run failed"
run "$prm/run_${name}_first.prm" || fail "the first part failed"
grep -q "Stopped after Run/Maximum steps = $first steps" "$stopped/log.txt" ||
  fail "the first part did not stop after $first steps"
# The stop must fall inside a relaxation, with cracks formed: the state
# that has to be carried over.
awk -F, -v row=$((first + 1)) 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  NR == 2 { intact = $c["points_intact"] }
  NR == row { ok = $c["relaxation_factor"] > 0 && $c["points_intact"] < intact }
  END { exit !ok }' "$stopped/statistics.csv" ||
  fail "step $first is not a relaxation step after cracking: the test would not test the state"
run "$prm/run_${name}_rest.prm" || fail "the resumed run failed"
grep -q "Resumed from the checkpoint of step $first" "$stopped/log.txt" ||
  fail "the log does not say it resumed"
[ "$(wc -l < "$stopped/statistics.csv")" -eq $((total + 1)) ] || fail "not $total steps"
cmp "$straight/statistics.csv" "$stopped/statistics.csv" ||
  fail "the resumed run's statistics differ from the straight run's"
echo "resumed implicit run identical to the straight one: $((total + 1)) lines"
