#!/bin/bash
# check_coulomb.sh <grainczm> <gmsh> <source folder>: a model-level strength
# check (issue 23). Two grains of one rock with one straight boundary
# through the specimen, inclined at theta = 30 and 45 degrees to the load,
# between frictionless platens, uniaxial and at sigma_3 = 10 MPa. The stress
# stays uniform up to the boundary's peak, so the specimen must fail where
# Coulomb's criterion tau = c + sigma_n tan(phi) is met on the boundary:
# with beta = 90 - theta the angle of its normal to the load,
#   sigma_1 = [c + sigma_3 (sin b cos b + sin^2 b tan phi)] /
#             (sin b cos b - cos^2 b tan phi),
# c = 20 MPa, phi = 30 degrees (coulomb_rock.prm; sigma_n is compressive
# throughout, so the tension cut-off does not govern). Within 1 %.
set -uo pipefail
grainczm=$1 gmsh=$2 source=$3
d=output/test_coulomb
fail() { echo "check_coulomb: $*"; exit 1; }
mkdir -p "$d"
for theta in 30 45; do
  "$gmsh" -2 -format msh41 -setnumber theta "$theta" "$source/meshes/examples/inclined_boundary.geo" \
    -o "$d/inclined_$theta.msh" > /dev/null 2>&1 || fail "gmsh could not mesh theta = $theta"
  for s3 in 0 10; do
    run="$d/theta_${theta}_s3_$s3"
    cat > "$run.prm" << EOF_PRM
include $source/tests/cli/run_coulomb.prm
subsection Model
  set Confining stress (MPa) = $s3
end
subsection Run
  set Mesh file        = $PWD/$d/inclined_$theta.msh
  set Output directory = $PWD/$run
end
EOF_PRM
    "$grainczm" run "$run.prm" > "$run.out" 2>&1 || fail "the run theta = $theta, sigma_3 = $s3 failed: $(tail -3 "$run.out")"
    peak=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "axial_stress_Pa") c = i; next }
                    { if ($c > m) m = $c } END { print m / 1e6 }' "$run/statistics.csv")
    awk -v t="$theta" -v s3="$s3" -v p="$peak" 'BEGIN {
      pi = atan2(0, -1); b = (90 - t) * pi / 180; tf = sin(30 * pi / 180) / cos(30 * pi / 180); c = 20
      sb = sin(b); cb = cos(b)
      s1 = (c + s3 * (sb * cb + sb * sb * tf)) / (sb * cb - cb * cb * tf)
      e = (p - s1) / s1
      printf "theta %s, sigma_3 %s MPa: peak %.3f MPa, Coulomb %.3f MPa (%+.2f %%)\n", t, s3, p, s1, 100 * e
      exit !(e < 0.01 && e > -0.01) }' || fail "the peak is off the closed form by more than 1 %"
  done
done
echo "single-boundary peaks at the Coulomb stress within 1 %"
