#!/usr/bin/env bash
# compare_peaks.sh TOLERANCE A/statistics.csv B/statistics.csv
# The peak of the axial stress (column 3) of two runs; fails when they
# differ by more than TOLERANCE (relative), or when either run has no peak
# (its largest stress is its last row: still rising).
set -euo pipefail
tolerance=$1
peak() {
  awk -F, 'NR > 1 { if ($3 > max) { max = $3; at = NR } last = NR }
           END { if (at == last) { print "none"; exit } printf "%.9g\n", max }' "$1"
}
a=$(peak "$2")
b=$(peak "$3")
echo "peak axial stress: $a Pa ($2), $b Pa ($3)"
if [ "$a" = none ] || [ "$b" = none ]; then
  echo "compare_peaks: a run ends while its stress still rises: no peak" >&2
  exit 1
fi
awk -v a="$a" -v b="$b" -v t="$tolerance" 'BEGIN {
  d = (a > b ? a - b : b - a) / (a > b ? a : b)
  printf "relative difference %.4g (tolerance %g)\n", d, t
  exit (d <= t ? 0 : 1) }'
