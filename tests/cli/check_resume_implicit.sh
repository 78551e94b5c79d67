#!/bin/bash
# A stopped implicit run resumed from its checkpoint takes the same steps,
# bit for bit, as the run done in one go, also when it stopped in the
# middle of a relaxation. On one process: MUMPS on several schedules its
# work dynamically, so two runs on two processes, resumed or not, can
# differ in the last digits (seen in CI: 36677981.34 against .33 Pa).
#   check_resume_implicit.sh <grainczm> <tests/cli folder>
set -uo pipefail
grainczm=$1 prm=$2
run() { "$grainczm" run "$@" > /dev/null; }
fail() { echo "check_resume_implicit: $*"; exit 1; }
straight=output/test_resume_implicit_straight stopped=output/test_resume_implicit
rm -rf "$straight" "$stopped"
run "$prm/run_resume_implicit_straight.prm" || fail "the straight run failed"
run "$prm/run_resume_implicit_first.prm" || fail "the first part failed"
grep -q "Stopped after Run/Maximum steps = 90 steps" "$stopped/log.txt" ||
  fail "the first part did not stop after 90 steps"
# The stop must fall inside a relaxation, with cracks formed: the state
# that has to be carried over.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  NR == 91 { ok = $c["relaxation_factor"] > 0 && $c["points_intact"] < 816 }
  END { exit !ok }' "$stopped/statistics.csv" ||
  fail "step 90 is not a relaxation step after cracking: the test would not test the state"
run "$prm/run_resume_implicit_rest.prm" || fail "the resumed run failed"
grep -q "Resumed from the checkpoint of step 90" "$stopped/log.txt" ||
  fail "the log does not say it resumed"
[ "$(wc -l < "$stopped/statistics.csv")" -eq 111 ] || fail "not 110 steps"
cmp "$straight/statistics.csv" "$stopped/statistics.csv" ||
  fail "the resumed run's statistics differ from the straight run's"
echo "resumed implicit run identical to the straight one: 111 lines"
