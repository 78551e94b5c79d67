#!/usr/bin/env bash
# Sets everything up and runs grainczm's main job on its default input: the
# seed's virtual laboratory (UCS, biaxial at 5/10/15 MPa, Brazilian) on
# Lac du Bonnet granite at the quick resolution, on 2 MPI processes, and the
# report against Table 4 in output/suite/report.md. Full resolution:
#   set Resolution = full in prm/lac_du_bonnet.prm (hours).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh
# Open MPI wants to be told when it runs as root (containers).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun --oversubscribe -np "${GRAINCZM_PROCESSES:-2}" ./build/grainczm suite prm/lac_du_bonnet.prm
