#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite. Non-zero on any failure.
# Prints the wall-clock time of the build and of the tests.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
swarm_install_deps
t0=$SECONDS
swarm_build
build_time=$((SECONDS - t0))
swarm_log "== build: $build_time s"
cd "$SWARM_BUILD"
swarm_log "running the test suite"
t0=$SECONDS
status=0
ctest --output-on-failure -j"$(nproc)" --timeout 300 "$@" || status=$?
swarm_log "== build: $build_time s, tests: $((SECONDS - t0)) s"
exit $status
