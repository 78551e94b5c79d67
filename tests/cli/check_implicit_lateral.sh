#!/usr/bin/env bash
# check_implicit_lateral.sh DIR: an implicit run under Path following/Step
# control = lateral strain switched to lateral steps; each of them moved
# the mean lateral strain by its prescribed increment (to 10^-4 of a
# nominal step, the constraint's tolerance being 10^-6 of it) while the
# platen went back at least once (the class II post-peak that platen
# control cannot follow); and the run stopped post-peak.
set -euo pipefail
grep -q "from now on the steps prescribe the lateral strain" "$1/log.txt" ||
  { echo "no switch to lateral strain control"; exit 1; }
grep -q "Stopped post-peak" "$1/log.txt" || { echo "did not stop post-peak"; exit 1; }
nominal=$(sed -n 's/.*prescribe the lateral strain, \([-0-9.e+]*\) a nominal step.*/\1/p' "$1/log.txt")
awk -F, -v nominal="$nominal" '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { lateral = $c["lateral_strain"]; platen = $c["platen_displacement_m"] }
  $c["constraint"] == 5 && previous != "" {
    n++
    error = lateral - previous - $c["path_increment"]
    if (error ^ 2 > (1e-4 * nominal) ^ 2) {
      printf "step %s: lateral strain moved by %g, prescribed %g\n", $1, lateral - previous, $c["path_increment"]
      bad = 1 }
    if (platen > highest) highest = platen
    if (platen < highest - 1e-6) back = 1 }
  { previous = lateral }
  END { printf "%d lateral steps, platen back: %s\n", n, back ? "yes" : "no"
        if (n < 50 || bad || !back) exit 1 }' "$1/statistics.csv"
