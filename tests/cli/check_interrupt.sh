#!/bin/bash
# SIGTERM stops a run after its current stage with a checkpoint, a line
# that says how to go on and exit status 143; the resumed run gives the
# straight run's stages byte for byte. On 2 processes both stop, neither
# hangs. A second SIGINT ends the run at once (status 130) and leaves a
# checkpoint that is whole or absent.
#   check_interrupt.sh <grainczm> <tests/cli folder>
set -uo pipefail
grainczm=$1 prm=$2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fail() { echo "check_interrupt: $*"; exit 1; }
# wait_for_stage <log> <n>: until the log has stage n (at most 60 s).
wait_for_stage() {
  for _ in $(seq 600); do
    grep -q "^stage *$2 " "$1" 2> /dev/null && return 0
    sleep 0.1
  done
  fail "stage $2 never reached in $1"
}
straight=output/test_interrupt_straight stopped=output/test_interrupt
parallel=output/test_interrupt_np2
rm -rf "$straight" "$stopped" "$parallel"
"$grainczm" run "$prm/run_interrupt_straight.prm" > /dev/null || fail "the straight run failed"

# One process: SIGTERM during stage 3.
"$grainczm" run "$prm/run_interrupt.prm" > "$stopped.out" 2>&1 &
pid=$!
wait_for_stage "$stopped/log.txt" 2
kill -TERM $pid
wait $pid; status=$?
[ "$status" -eq 143 ] || fail "exit status $status after SIGTERM, expected 143"
grep -q "interrupted by SIGTERM after stage" "$stopped/log.txt" ||
  fail "the log does not say it was interrupted"
grep -q "grainczm resume" "$stopped.out" || fail "no line saying how to go on"
rows=$(($(wc -l < "$stopped/statistics.csv") - 1))
[ "$rows" -ge 3 ] && [ "$rows" -lt 10 ] || fail "$rows stages recorded"
"$grainczm" resume "$prm/run_interrupt.prm" > /dev/null || fail "the resume failed"
cmp "$straight/statistics.csv" "$stopped/statistics.csv" ||
  fail "the resumed run's statistics differ from the straight run's"

# Two processes: SIGTERM to both grainczm processes (mpirun itself kills
# the job on SIGTERM); both stop after the same stage, the run resumes.
timeout 120 mpirun --oversubscribe -np 2 "$grainczm" run "$prm/run_interrupt_np2.prm" > "$parallel.out" 2>&1 &
pid=$!
wait_for_stage "$parallel/log.txt" 2
pkill -TERM -f "^$grainczm run .*run_interrupt_np2.prm" || fail "no grainczm processes to signal"
wait $pid; status=$?
[ "$status" -ne 124 ] || fail "the 2-process run hung after SIGTERM"
[ "$status" -ne 0 ] || fail "the 2-process run ended normally after SIGTERM"
grep -q "interrupted by SIGTERM" "$parallel/log.txt" ||
  fail "the 2-process log does not say it was interrupted"
timeout 120 mpirun --oversubscribe -np 2 "$grainczm" resume "$prm/run_interrupt_np2.prm" > /dev/null ||
  fail "the 2-process resume failed"
[ "$(wc -l < "$parallel/statistics.csv")" -eq 11 ] || fail "the 2-process run did not end"

# A second SIGINT: out at once, the checkpoint whole or absent.
rm -rf "$stopped"
"$grainczm" run "$prm/run_interrupt.prm" > /dev/null 2>&1 &
pid=$!
wait_for_stage "$stopped/log.txt" 2
kill -INT $pid; kill -INT $pid
wait $pid; status=$?
[ "$status" -eq 130 ] || fail "exit status $status after two SIGINTs, expected 130"
if [ -d "$stopped/checkpoint" ]; then
  "$grainczm" resume "$prm/run_interrupt.prm" > /dev/null ||
    fail "the checkpoint left by two SIGINTs cannot be resumed"
  cmp "$straight/statistics.csv" "$stopped/statistics.csv" ||
    fail "the run resumed after two SIGINTs differs from the straight run"
fi
echo "interrupted runs stop, say how to go on and resume to the straight run's stages"
