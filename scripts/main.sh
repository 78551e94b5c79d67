#!/usr/bin/env bash
# Sets everything up and runs grainczm's main job on its default input: the
# seed's virtual laboratory (UCS, biaxial at 5/10/15 MPa, Brazilian) on
# Lac du Bonnet granite at the quick resolution, on 2 MPI processes, twice:
#   1. with Table 3's interfaces unchanged, the cross-check of the DEM
#      formulation: report in output/suite/report.md;
#   2. with grainczm's own calibration of the interface strengths
#      (prm/lac_du_bonnet_recalibrated.prm, doc/validation.md): report in
#      output/suite_recalibrated/report.md.
# Full resolution: set Resolution = full in the suite file (the disc about
# 4 min, the UCS to its peak about 14 min and 6-8 min a post-peak stage
# on 2 cores: doc/performance.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh
# Open MPI wants to be told when it runs as root (containers).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for suite in prm/lac_du_bonnet.prm prm/lac_du_bonnet_recalibrated.prm; do
  mpirun --oversubscribe -np "${GRAINCZM_PROCESSES:-2}" ./build/grainczm suite "$suite"
done
