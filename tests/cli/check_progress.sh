#!/bin/bash
# A run shows where it is between its log lines: as plain lines (stage of
# stages, the phase of the stage, the last stress, the cracks, the time
# and the time left, with its basis), or as one line rewritten in place on
# a terminal; neither goes into log.txt.
#   check_progress.sh <grainczm> <tests/cli folder>
set -uo pipefail
grainczm=$1 prm=$2
fail() { echo "check_progress: $*"; exit 1; }
out=output/test_progress
lines=$("$grainczm" run "$prm/run_progress_lines.prm" 2>&1) || fail "the run failed: $lines"
for expected in "; moving, 1 of " "; cycling, 256 cycles, " "of at most 0.26 ms" "stage 2 of 3; last " \
  "; last " "points softening" "left to the final platen displacement at this session's rate"; do
  grep -qF -- "$expected" <<< "$lines" || fail "no '$expected' in: $lines"
done
grep -q "moving, \|cycling, " "$out/log.txt" && fail "progress lines in log.txt"
terminal=$("$grainczm" run "$prm/run_progress_terminal.prm" 2>&1) || fail "the terminal run failed"
grep -qF $'\r\033[Kstage 2 of 3; ' <<< "$terminal" || fail "no line rewritten in place"
# The step lines start on a clean line: the progress line is erased first.
grep -qF $'\r\033[Kstage    1  displacement' <<< "$terminal" ||
  fail "a step line does not erase the progress line first"
# Adaptive implicit steps outnumber the nominal ones: no "step 5 of 2".
implicit=$("$grainczm" run "$prm/run_progress_implicit.prm" 2>&1) || fail "the implicit run failed: $implicit"
grep -qF "step 3 (2 nominal); last " <<< "$implicit" || fail "no 'step 3 (2 nominal)' in: $implicit"
grep -qE "^step [3-9] of 2;" <<< "$implicit" && fail "a step past the nominal ones shown as 'of 2'"
echo "progress shown as plain lines and as a terminal line"
