#!/usr/bin/env bash
# check_suite.sh REPORT_DIR: the miniature suite's report is complete and
# its numbers are physical. The bounds are physics, not a previous output:
# the apparent (plane-strain) modulus lies between the Reuss and Voigt
# bounds of Table 1's minerals made plane strain (about 55 and 90 GPa), less
# the interfaces' compliance (k_n a / E about 5: a few %); nu' between 0.1
# and 0.45; the Brazilian disc is loaded and cracks (at 9.6 mm and Table
# 1's toughness it may have no peak: doc/lab.md).
set -euo pipefail
r=$1
# The figures too (Figs. 10 and 11 of the seed, the envelope, the cracks),
# where the machine has matplotlib.
figures=""
/usr/bin/python3 -c "import matplotlib" 2> /dev/null &&
  figures="ucs_stress_strain.png ucs_volumetric.png brazilian.png envelope.png fracture_ucs.png"
for f in report.md results.csv results.json ucs/run.prm ucs/statistics.csv \
         brazilian/statistics.csv $figures; do
  [ -s "$r/$f" ] || { echo "missing $r/$f" >&2; exit 1; }
done
grep -q "^| UCS (MPa) | 200 ± 22 | 207 |" "$r/report.md"
grep -q "^| Young's modulus (GPa) | 69 ± 5.8 | 67.9 |" "$r/report.md"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["kind"] == "ucs" {
    E = $c["apparent_modulus_Pa"] / 1e9; nu = $c["apparent_poisson"]
    printf "UCS: E %.4g GPa, nu %.4g\n", E, nu
    if (E < 45 || E > 90 || nu < 0.1 || nu > 0.45) bad = 1 }
  $c["kind"] == "brazilian" {
    printf "Brazilian: peak found %s, largest %.4g MPa, %d tensile cracked points\n", $c["peak_found"], $c["largest_stress_Pa"] / 1e6, $c["tensile_cracks"]
    if ($c["largest_stress_Pa"] <= 0 || $c["tensile_cracks"] < 1) bad = 1 }
  END { n = NR - 1; printf "%d tests\n", n; if (n != 3) bad = 1; exit bad }' "$r/results.csv"
