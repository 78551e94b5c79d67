#!/bin/bash
# A run under lateral strain control stopped two stages after its switch
# and resumed from its checkpoint gives the same stages, bit for bit, as
# the run done in one go (cli.ucs_lateral_control's): the checkpoint holds
# the target lateral strain, the pace and the stage length.
#   check_resume_lateral.sh <grainczm> <tests/cli folder>
set -uo pipefail
grainczm=$1 prm=$2
fail() { echo "check_resume_lateral: $*"; exit 1; }
straight=output/test_ucs_lateral_control out=output/test_resume_lateral
[ -s "$straight/statistics.csv" ] || fail "no straight run in $straight"
rm -rf "$out" && mkdir -p "$out"
cat > "$out/first.prm" <<PRM
include $(realpath "$prm")/run_ucs_recalibrated_lateral.prm
subsection Run
  set Maximum steps    = 7
  set Output directory = $out
end
PRM
cat > "$out/rest.prm" <<PRM
include first.prm
subsection Run
  set Maximum steps = 0
  set Resume        = true
end
PRM
"$grainczm" run "$out/first.prm" > /dev/null || fail "the first part failed"
grep -q "Stopped after Run/Maximum steps = 7 stages" "$out/log.txt" ||
  fail "the first part did not stop after 7 stages"
grep -q "under lateral strain control" "$out/log.txt" ||
  fail "the first part did not switch to lateral strain control"
"$grainczm" run "$out/rest.prm" > /dev/null || fail "the resumed part failed"
cmp -s "$straight/statistics.csv" "$out/statistics.csv" ||
  fail "the resumed run differs from the straight one"
echo "resumed lateral run identical to the straight one: $(wc -l < "$out/statistics.csv") lines"
