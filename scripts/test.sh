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
[ "$status" = 0 ] || swarm_ctest_digest .
if [ "$status" != 0 ] && [ -s Testing/Temporary/LastTestsFailed.log ]; then
  # Known flake (docs/checks.md, "One UAV never discovered"): with DDS Security and
  # multicast discovery, Fast DDS 2.9.1 sometimes never authenticates one of several
  # participants started at once. The loopback profile now discovers by unicast only; the
  # netns cases (multihost profile, multicast) can still meet it. The failed tests run once
  # more, one at a time, and the output above keeps the first failure. A test that fails
  # again fails the suite.
  swarm_log "rerunning the failed tests once, one at a time: $(cut -d: -f2 Testing/Temporary/LastTestsFailed.log | tr '\n' ' ')"
  status=0
  ctest --output-on-failure --rerun-failed --timeout 300 || status=$?
  [ "$status" = 0 ] || swarm_ctest_digest .
fi
swarm_log "== build: $build_time s, tests: $((SECONDS - t0)) s"
exit $status
