#!/bin/bash
# A compression test ends once its peak is confirmed: the platen has moved
# Run/Stop at displacement past the peak beyond where the peak was reached,
# no stage since has ended above it, and one has ended 5 % below it. The
# run must stop at the first stage where all three hold, and a run stopped
# before that stage and resumed must stop at the same one with the same
# table.
#   check_past_peak.sh <grainczm> <tests/cli folder>
set -uo pipefail
grainczm=$1 prm=$2
fail() { echo "check_past_peak: $*"; exit 1; }
out=output/test_ucs_past_peak resumed=output/test_ucs_past_peak_resumed
rm -rf "$out"
"$grainczm" run "$prm/run_ucs_past_peak.prm" > /dev/null || fail "the run failed"
grep -q "Stopped past the peak" "$out/log.txt" || fail "the run did not stop past the peak"
# The first row at which the rule holds must be the last row.
first=$(awk -F, -v past=8e-6 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { d = $c["platen_displacement_m"]; s = $c["axial_stress_Pa"]; row = NR - 1
    if (s > peak) { peak = s; at = d; low = s; next }
    if (s < low) low = s
    if (!found && d - at >= past * (1 - 1e-9) && low < 0.95 * peak) { found = row } }
  END { print (found ? found : 0) " " row }' "$out/statistics.csv")
read -r rule_row last_row <<< "$first"
[ "$rule_row" -gt 0 ] || fail "no stage satisfies the rule: $first"
[ "$rule_row" -eq "$last_row" ] || fail "the rule held at stage $rule_row, but the run went on to $last_row"
# Stopped one stage before, then resumed: the same stop and table.
source "$(dirname "$0")/stop_explicit_run.sh"
stop_explicit_run "$grainczm" "$prm/run_ucs_past_peak.prm" "$resumed" $((last_row - 1))
"$grainczm" run "$resumed/rest.prm" > /dev/null || fail "the resumed part failed"
grep -q "Stopped past the peak" "$resumed/log.txt" || fail "the resumed run did not stop past the peak"
cmp -s "$out/statistics.csv" "$resumed/statistics.csv" ||
  fail "the resumed run's table differs from the straight one's"
echo "stopped past the peak at stage $last_row, resumed alike"
