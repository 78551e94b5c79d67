#!/usr/bin/env bash
# Sets everything up and runs grainczm's main job on its default input.
# For now (issue 2) the main job is the interface-law demonstration: the
# traction-separation curves of the seed's Fig. 6, written to output/law_demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh
./build/grainczm law prm/law_demo.prm
