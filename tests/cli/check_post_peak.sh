#!/usr/bin/env bash
# check_post_peak.sh STATISTICS_CSV: a compression test peaked and ran on
# until its stress fell to half the peak, and the peak is physical. The
# bounds are physics, not a previous output: above the single-plane Coulomb
# strength of the weakest boundary type of prm/lac_du_bonnet_recalibrated.prm
# (type 4: c = 9.69 MPa, phi = 40 degrees, 2c cos(phi)/(1 - sin(phi)) =
# 41.6 MPa: the specimen cannot fail before its weakest boundary could slide
# at the best angle) and below the elastic line at the peak's strain (the
# Voigt bound of Table 1's minerals in plane strain, about 90 GPa, times
# that strain).
set -euo pipefail
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { s = $c["axial_stress_Pa"]; if (s > peak) { peak = s; strain = $c["axial_strain"] }; last = s }
  END {
    printf "peak %.4g MPa at strain %.4g, last %.4g MPa\n", peak / 1e6, strain, last / 1e6
    if (peak < 41.6e6 || peak > 90e9 * strain || last > 0.5 * peak) exit 1 }' "$1"
