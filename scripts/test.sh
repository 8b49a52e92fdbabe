#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite. Non-zero on any failure.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
swarm_install_deps
swarm_build
cd "$SWARM_BUILD"
swarm_log "running the test suite"
# A failed test is run once more, and the suite fails if it fails again. Known flake this
# guards against (an open defect, not a fix): loopback_killed_onboard, where the ground
# station sometimes dies on a boost::interprocess mutex timeout in Fast DDS's shared-memory
# transport after a UAV is SIGKILLed. ctest prints every failed attempt.
ctest --output-on-failure -j"$(nproc)" --timeout 300 --repeat until-pass:2 "$@"
