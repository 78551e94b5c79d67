#!/usr/bin/env bash
# Strength of the model against the interfaces' strengths (doc/validation.md):
# the quick suite (UCS, biaxial at 10 MPa, Brazilian) with every interface
# type's tensile strength times a_t, cohesion times a_c and, optionally, every
# friction angle set to phi (degrees), everything else Table 1 and Table 3.
# One case per argument, written name=a_t,a_c[,phi[,s[,a_k]]]; a_c written
# r<x> sets every cohesion to x times its (scaled) tensile strength instead,
# s scales every mineral's K_Ic (Table 1) as scripts/toughness_study.sh does
# and a_k every normal stiffness (empty fields keep Table 1 and Table 3):
#   bash scripts/strength_study.sh table3=1,1 weak=0.2,0.15 phi30=0.5,r1.5,30,0.5,2
# Each case's report is in output/strength/<name>/report/; the last lines
# print one row per case (GRAINCZM_SUMMARY_ONLY=1: only those, from the
# reports of earlier runs).
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
[ $# -eq 0 ] && set -- table3=1,1
processes=${GRAINCZM_PROCESSES:-2}
tests=${GRAINCZM_TESTS:-ucs, biaxial, brazilian}
root=output/strength
# Table 3: tensile strength (MPa), cohesion (MPa), friction angle (degrees).
tension=(35.0 32.0 28.2 11.4 37.0 28.2 22.4 35.0 23.4 25.3)
cohesion=(110 108 76 60 112 80 54 130 57 88)
stiffness=(230000 210000 270000 230000 250000 230000 230000 280000 230000 130000)
# Table 1: K_Ic (MPa m^1/2).
declare -A toughness=([K-feldspar]=4.18 [Plagioclase]=4.18 [Quartz]=8.68 [Biotite]=3.21)
for case in "$@"; do
  name=${case%%=*}
  IFS=, read -r a_t a_c phi s a_k <<< "${case#*=}"
  dir=$root/$name
  mkdir -p "$dir"
  prm=$dir/suite.prm
  {
    echo "# Written by scripts/strength_study.sh: Table 3 with f_t x $a_t, c x $a_c${phi:+, phi = $phi}${s:+, K_Ic x $s}${a_k:+, k_n x $a_k}."
    echo "include $(pwd)/prm/lac_du_bonnet.prm"
    echo "subsection Materials"
    for mineral in "${!toughness[@]}"; do
      [ -n "$s" ] || break
      echo "  subsection Mineral $mineral"
      awk -v k="${toughness[$mineral]}" -v s="$s" 'BEGIN{printf "    set Mode I fracture toughness (MPa m^1/2) = %.6g\n", k*s}'
      echo "  end"
    done
    for i in "${!tension[@]}"; do
      echo "  subsection Interface type $((i + 1))"
      f_t=$(awk -v v="${tension[$i]}" -v a="$a_t" 'BEGIN{printf "%.6g", v*a}')
      echo "    set Tensile strength (MPa) = $f_t"
      if [[ $a_c == r* ]]; then
        awk -v v="$f_t" -v r="${a_c#r}" 'BEGIN{printf "    set Cohesion (MPa) = %.6g\n", v*r}'
      else
        awk -v v="${cohesion[$i]}" -v a="$a_c" 'BEGIN{printf "    set Cohesion (MPa) = %.6g\n", v*a}'
      fi
      [ -n "$phi" ] && echo "    set Friction angle (degrees) = $phi"
      [ -n "$a_k" ] && awk -v v="${stiffness[$i]}" -v a="$a_k" 'BEGIN{printf "    set Normal stiffness (GPa/m) = %.6g\n", v*a}'
      echo "  end"
    done
    echo "end"
    echo "subsection Suite"
    echo "  set Tests                    = $tests"
    echo "  set Confining stresses (MPa) = 10"
    echo "  set Report directory = $(pwd)/$dir/report"
    echo "end"
  } > "$prm"
  [ -n "${GRAINCZM_SUMMARY_ONLY:-}" ] && continue
  mpirun --oversubscribe -np "$processes" ./build/grainczm suite "$prm" > "$dir/log.txt" 2>&1 ||
    { echo "case $name failed: see $dir/log.txt" >&2; tail -3 "$dir/log.txt" >&2; }
done
echo "case | f_t x | c x | phi | K_Ic x | k_n x | UCS (MPa) | biaxial 10 MPa (MPa) | BTS 2P/(pi D t) (MPa) | E (GPa) | CI (MPa) | CD (MPa)"
for case in "$@"; do
  name=${case%%=*}
  IFS=, read -r a_t a_c phi s a_k <<< "${case#*=}"
  csv=$root/$name/report/results.csv
  [ -f "$csv" ] || { echo "$name | $a_t | $a_c | ${phi:-Table 3} | ${s:-1} | ${a_k:-1} | no results"; continue; }
  awk -F, -v n="$name" -v at="$a_t" -v ac="$a_c" -v phi="${phi:-Table 3}" -v s="${s:-1}" -v ak="${a_k:-1}" '
    function peak() { return ($c["peak_found"] == 1 ? "" : "no peak, ") sprintf("%.1f", $c["largest_stress_Pa"] / 1e6) }
    NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    $1 == "ucs" { ucs = peak(); E = sprintf("%.1f", $c["modulus_3d_Pa"] / 1e9);
                  ci = sprintf("%.1f", $c["crack_initiation_Pa"] / 1e6);
                  cd = ($c["crack_damage_Pa"] == "" ? "-" : sprintf("%.1f", $c["crack_damage_Pa"] / 1e6)) }
    $1 == "biaxial_10MPa" { bx = peak() }
    $1 == "brazilian" { bts = peak() }
    END { printf "%s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s\n", n, at, ac, phi, s, ak, ucs, bx, bts, E, ci, cd }' "$csv"
done
