#!/usr/bin/env bash
# Strength against the interfaces' characteristic length (doc/validation.md):
# the quick UCS, biaxial (10 MPa) and Brazilian tests of the suite with every mineral's K_Ic
# (Table 1) scaled by a factor s, so that G_Ic = K_Ic^2/E scales by s^2 and
# so does the characteristic length E G / f_t^2. Everything else is Table 1
# and Table 3. Prints one line per factor; each suite's report is in
# output/toughness/s_<factor>/.
#   bash scripts/toughness_study.sh [factors...]   (default: 1 0.5 0.25 0.1)
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
factors=("$@")
[ ${#factors[@]} -eq 0 ] && factors=(1 0.5 0.25 0.1)
processes=${GRAINCZM_PROCESSES:-2}
root=output/toughness
mkdir -p "$root"
# Table 1's K_Ic (MPa m^1/2).
declare -A toughness=([K-feldspar]=4.18 [Plagioclase]=4.18 [Quartz]=8.68 [Biotite]=3.21)
for s in "${factors[@]}"; do
  dir=$root/s_$s
  mkdir -p "$dir"
  prm=$dir/suite.prm
  {
    echo "# Written by scripts/toughness_study.sh: K_Ic of Table 1 times $s."
    echo "include $(pwd)/prm/lac_du_bonnet.prm"
    echo "subsection Materials"
    for mineral in K-feldspar Plagioclase Quartz Biotite; do
      value=$(awk -v k="${toughness[$mineral]}" -v s="$s" 'BEGIN{printf "%.6g", k*s}')
      echo "  subsection Mineral $mineral"
      echo "    set Mode I fracture toughness (MPa m^1/2) = $value"
      echo "  end"
    done
    echo "end"
    echo "subsection Suite"
    echo "  set Tests                    = ucs, biaxial, brazilian"
    echo "  set Confining stresses (MPa) = 10"
    echo "  set Report directory = $(pwd)/$dir/report"
    echo "end"
  } > "$prm"
  mpirun --oversubscribe -np "$processes" ./build/grainczm suite "$prm" > "$dir/log.txt" 2>&1
done
echo "factor s | UCS (MPa) | biaxial 10 MPa (MPa) | BTS 2P/(pi D t) (MPa) | E (GPa) | CI (MPa)"
for s in "${factors[@]}"; do
  csv=$root/s_$s/report/results.csv
  awk -F, -v s="$s" '
    NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    $1 == "ucs" { ucs = ($c["peak_found"] == 1 ? "peak " : "no peak, largest ") sprintf("%.1f", $c["largest_stress_Pa"] / 1e6);
                  E = sprintf("%.1f", $c["modulus_3d_Pa"] / 1e9); ci = sprintf("%.1f", $c["crack_initiation_Pa"] / 1e6) }
    $1 == "biaxial_10MPa" { bx = ($c["peak_found"] == 1 ? "peak " : "no peak, largest ") sprintf("%.1f", $c["largest_stress_Pa"] / 1e6) }
    $1 == "brazilian" { bts = ($c["peak_found"] == 1 ? "" : "no peak, largest ") sprintf("%.1f", $c["peak_found"] == 1 ? $c["peak_stress_Pa"] / 1e6 : $c["largest_stress_Pa"] / 1e6) }
    END { printf "%s | %s | %s | %s | %s | %s\n", s, ucs, bx, bts, E, ci }' "$csv"
done
