#!/bin/bash
# A run that goes unstable stops with exit status 3 and a message naming
# the fault, and its statistics.csv holds no non-finite value.
#   check_numerical_fault.sh <grainczm> <tests/cli folder>
set -uo pipefail
grainczm=$1 prm=$2
out=output/test_explicit_unstable
fail() { echo "check_numerical_fault: $*"; exit 1; }
rm -rf "$out"
message=$("$grainczm" run "$prm/run_explicit_unstable.prm" 2>&1 > /dev/null)
status=$?
[ "$status" -eq 3 ] || fail "exit status $status, not 3"
grep -Eq "^grainczm: numerical fault: stage 1 .*statistics column [A-Za-z_]+ is -?nan.*not finite.*unstable" <<< "$message" ||
  fail "the message does not name the fault: $message"
grep -q "Numerical fault at stage 1" "$out/log.txt" || fail "log.txt does not say it"
[ -s "$out/statistics.csv" ] || fail "no statistics.csv"
if grep -Eqi "nan|inf" <(tail -n +2 "$out/statistics.csv"); then
  fail "statistics.csv holds a non-finite value"
fi
echo "numerical fault stopped the run: exit 3, $(($(wc -l < "$out/statistics.csv") - 1)) rows, none of them faulty"
