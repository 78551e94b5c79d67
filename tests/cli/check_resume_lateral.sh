#!/bin/bash
# A run under lateral strain control stopped two stages after its switch
# and resumed from its checkpoint gives the same stages, bit for bit, as
# the run done in one go (cli.ucs_lateral_control's): the checkpoint holds
# the target lateral strain, the pace and the stage length.
#   check_resume_lateral.sh <grainczm> <tests/cli folder>
set -uo pipefail
. "$(dirname "$0")/stop_explicit_run.sh"
grainczm=$1 prm=$2
fail() { echo "check_resume_lateral: $*"; exit 1; }
straight=output/test_ucs_lateral_control out=output/test_resume_lateral
[ -s "$straight/statistics.csv" ] || fail "no straight run in $straight"
stop_explicit_run "$grainczm" "$prm/run_ucs_recalibrated_lateral.prm" "$out" 7
grep -q "under lateral strain control" "$out/log.txt" ||
  fail "the first part did not switch to lateral strain control"
"$grainczm" run "$out/rest.prm" > /dev/null || fail "the resumed part failed"
cmp -s "$straight/statistics.csv" "$out/statistics.csv" ||
  fail "the resumed run differs from the straight one"
echo "resumed lateral run identical to the straight one: $(wc -l < "$out/statistics.csv") lines"
