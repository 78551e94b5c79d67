#!/bin/bash
# check_study_interrupt.sh <grainczm> <tests/cli folder> REFERENCE_DIR: the
# tiny study on one process, stopped by SIGTERM while its second case runs,
# exits with status 143 and says how to go on; resumed with Study/Resume,
# it reads the finished case back, goes on with the stopped one from its
# checkpoint and runs the rest, and its results equal the uninterrupted
# study's (REFERENCE_DIR, from cli.study_tiny) but for the wall times.
set -uo pipefail
grainczm=$1 prm=$2 reference=$3
d=output/test_study_interrupt
fail() { echo "check_study_interrupt: $*"; exit 1; }
rm -rf "$d"
"$grainczm" study "$prm/study_tiny_serial.prm" > "$d.out" 2>&1 &
pid=$!
second="$d/cases/elements_across_a_grain_2__local_damping_coefficient_0.7/brazilian/log.txt"
for _ in $(seq 600); do
  grep -q "^stage *2 " "$second" 2> /dev/null && break
  sleep 0.1
done
grep -q "^stage *2 " "$second" || fail "the second case never reached its second stage"
kill -TERM $pid
wait $pid; status=$?
[ "$status" -eq 143 ] || fail "exit status $status after SIGTERM, expected 143: $(tail -3 "$d.out")"
grep -q "Study/Resume = true in its file goes on" "$d.out" || fail "no line saying how to go on: $(tail -3 "$d.out")"
output=$("$grainczm" study "$prm/study_tiny_serial_resume.prm" 2>&1) || fail "the resumed study failed: $output"
grep -qF "=== brazilian: done before, its results are read back" <<< "$output" || fail "the first case was not read back"
grep -qF "=== brazilian: stopped before, resumed from its checkpoint" <<< "$output" || fail "the stopped case did not resume"
wall=$(head -1 "$d/results.csv" | tr ',' '\n' | grep -nx wall_time_s | cut -d: -f1)
cmp <(cut -d, -f"1-$((wall - 1))" "$d/results.csv") <(cut -d, -f"1-$((wall - 1))" "$reference/results.csv") ||
  fail "the resumed study's results differ from the uninterrupted study's"
echo "interrupted study resumed: a case read back, one resumed, the same results"
