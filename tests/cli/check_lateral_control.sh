#!/usr/bin/env bash
# check_lateral_control.sh LOG: a run under Explicit/Stage control = lateral
# strain switched to it, and every lateral stage that settled ended on its
# target lateral strain to 1 % of the stage's increment (the end test of
# such a stage), and the run then stopped post-peak.
set -euo pipefail
grep -q "from the next stage on under lateral strain control" "$1" ||
  { echo "no switch to lateral strain control"; exit 1; }
grep -q "Stopped post-peak" "$1" || { echo "did not stop post-peak"; exit 1; }
grep -E "^stage .*lateral strain [-0-9.e+]+ \(target" "$1" | awk '
  { match($0, /lateral strain [-0-9.e+]+ \(target [-0-9.e+]+\)/)
    split(substr($0, RSTART, RLENGTH), f, /[ ()]+/)
    strain = f[3]; target = f[5]
    if (n > 0 && $0 !~ /cycle limit/) {
      increment = target - previous
      if (!(increment > 0) || (strain - target) ^ 2 > (0.0101 * increment) ^ 2) {
        printf "stage %s: lateral strain %s, target %s, increment %g\n", $2, strain, target, increment
        bad = 1 } }
    previous = target; n++ }
  END { printf "%d lateral stages\n", n; if (n < 3 || bad) exit 1 }'
