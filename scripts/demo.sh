#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the demo campaign
# (campaigns/demo.yaml, six 2-D impacts, about a minute on 2 cores, results in results/demo/).
#   scripts/demo.sh            the demo campaign; extra arguments go to `campaign run`
#   scripts/demo.sh sod        the 1-D Sod shock tube alone (results/runs/sod-1d/)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
if [ "${1:-}" = sod ]; then
  shift
  exec build/bin/sph run campaigns/scenes/sod_1d.yaml "$@"
fi
exec build/bin/campaign run campaigns/demo.yaml "$@"
