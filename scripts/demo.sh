#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
swarm_install_deps
swarm_build
swarm_log "world rollout: one seeded navigate episode with random actions"
"$SWARM_BUILD/bin/swarm-sim" rollout --mission "$SWARM_ROOT/config/missions/navigate.yaml" --seed 1
