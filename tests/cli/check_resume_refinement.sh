#!/bin/bash
# A run stopped while a stage that fell from the peak is being taken again
# in halves (Explicit/Peak refinements) keeps the halves still to be taken
# in its checkpoint: resumed, it gives the straight run's stages byte for
# byte. The straight run is cli.brazilian_ends_at_split's.
#   check_resume_refinement.sh <grainczm> <tests/cli folder>
set -uo pipefail
. "$(dirname "$0")/stop_explicit_run.sh"
grainczm=$1 prm=$2
fail() { echo "check_resume_refinement: $*"; exit 1; }
straight=output/test_brazilian_split out=output/test_resume_refinement
[ -s "$straight/statistics.csv" ] || fail "no straight run in $straight"
# Stage 57 is the second accepted piece of a refined stage: a quarter and
# an eighth of a stage are still pending after it.
stop_explicit_run "$grainczm" "$prm/run_brazilian_small_split.prm" "$out" 57
# The stop must fall inside a refinement: stage 57 ends off the grid of
# whole stages (nominal 0.5 um), else the test would not test the halves.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $1 == 57 { r = $c["platen_displacement_m"] / 5e-7; if (r - int(r + 0.5) > -1e-6 && r - int(r + 0.5) < 1e-6) exit 1 }' \
  "$out/statistics.csv" || fail "stage 57 ends on a whole stage: no halves pending"
"$grainczm" run "$out/rest.prm" > /dev/null || fail "the resumed run failed"
grep -q "Resumed from the checkpoint of stage 57" "$out/log.txt" ||
  fail "the log does not say it resumed from stage 57"
cmp "$straight/statistics.csv" "$out/statistics.csv" ||
  fail "the resumed run's statistics differ from the straight run's"
# The halves pending at the stop are taken as they were: a resumed run that
# lost them would halve a whole stage anew, and reach the same states with
# more undone steps.
done_steps() { grep -o "[0-9]* time steps and [0-9]* of stages taken again" "$1" | tail -1; }
[ "$(done_steps "$straight/log.txt")" = "$(done_steps "$out/log.txt")" ] ||
  fail "time steps differ: '$(done_steps "$straight/log.txt")' straight, '$(done_steps "$out/log.txt")' resumed"
[ "$(grep -c "^stage taken again in halves" "$straight/log.txt")" = "$(grep -c "^stage taken again in halves" "$out/log.txt")" ] ||
  fail "the resumed run took other stages again in halves than the straight run"
echo "resumed inside a refinement: identical to the straight run, $(wc -l < "$out/statistics.csv") lines"
