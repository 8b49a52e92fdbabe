#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite. Non-zero on any failure.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
swarm_install_deps
swarm_build
cd "$SWARM_BUILD"
swarm_log "running the test suite"
ctest --output-on-failure -j"$(nproc)" --timeout 300 "$@"
