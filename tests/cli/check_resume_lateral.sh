#!/bin/bash
# A run under lateral strain control stopped two stages after its switch
# and resumed from its checkpoint gives the same stages, bit for bit, as
# the run done in one go: the checkpoint holds the target lateral strain,
# the pace and the stage length.
#   check_resume_lateral.sh <grainczm> <tests/cli folder>
set -uo pipefail
grainczm=$1 prm=$2
fail() { echo "check_resume_lateral: $*"; exit 1; }
work=output/test_resume_lateral
rm -rf "$work" && mkdir -p "$work"
cat > "$work/straight.prm" << EOF2
include $prm/run_ucs_recalibrated_lateral.prm
subsection Run
  set Output directory = $work/straight
end
EOF2
cat > "$work/first.prm" << EOF2
include straight.prm
subsection Run
  set Maximum steps    = 7
  set Output directory = $work/stopped
end
EOF2
cat > "$work/rest.prm" << EOF2
include first.prm
subsection Run
  set Maximum steps = 0
  set Resume        = true
end
EOF2
"$grainczm" run "$work/straight.prm" > /dev/null || fail "the straight run failed"
"$grainczm" run "$work/first.prm" > /dev/null || fail "the first part failed"
grep -q "Stopped after Run/Maximum steps = 7 stages" "$work/stopped/log.txt" ||
  fail "the first part did not stop after 7 stages"
grep -q "under lateral strain control" "$work/stopped/log.txt" ||
  fail "the first part did not switch to lateral strain control"
"$grainczm" run "$work/rest.prm" > /dev/null || fail "the resumed part failed"
cmp -s "$work/straight/statistics.csv" "$work/stopped/statistics.csv" ||
  fail "the resumed run differs from the straight one"
echo "resumed lateral run identical to the straight one: $(wc -l < "$work/straight/statistics.csv") lines"
