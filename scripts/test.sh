#!/usr/bin/env bash
# Installs the Debian packages that are missing (scripts/common.sh), configures and builds
# into build/ with every core, and runs the test suite with ctest; non-zero on any failure.
# Prints the wall-clock time of the build and of the tests. Of the failed tests, only the
# known flakes of tests/known_flakes.txt run once more, one at a time.
#
#   scripts/test.sh [CTEST_ARGS...]
# CTEST_ARGS: passed to ctest as they are, e.g. -R '^unit_' (only the unit tests) or -L LABEL.
# -h, --help: print this and exit, building and installing nothing.
# Environment: SWARM_BUILD (the build folder, default build/), SWARM_TEST_DOMAIN_BASE (the
# lowest DDS domain of the loopback tests, default 0).
set -euo pipefail
for arg in "$@"; do
  case "$arg" in
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0"; exit 0 ;;
  esac
done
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
flakes_file="$SWARM_ROOT/tests/known_flakes.txt"
if [ "$status" != 0 ] && [ -s Testing/Temporary/LastTestsFailed.log ]; then
  # Only the tests of tests/known_flakes.txt (each with its reason and evidence) run once
  # more, one at a time; any other failure fails the suite, so an intermittent failure of
  # our own code is never retried into a pass. The output above keeps the first failure.
  failed=$(cut -d: -f2- Testing/Temporary/LastTestsFailed.log)
  # shellcheck disable=SC2086
  split=$(python3 "$SWARM_ROOT/scripts/known_flakes.py" "$flakes_file" $failed) || exit 2
  flaky=$(printf '%s\n' "$split" | sed -n 's/^flaky//p')
  others=$(printf '%s\n' "$split" | sed -n 's/^others//p')
  if [ -n "${others// /}" ]; then
    swarm_log "failed, not known flakes (tests/known_flakes.txt), not rerun:$others"
  else
    swarm_log "rerunning the failed known flakes (tests/known_flakes.txt) once, one at a time:$flaky"
    status=0
    # shellcheck disable=SC2086
    ctest --output-on-failure --timeout 300 -R "^($(echo $flaky | tr ' ' '|'))\$" || status=$?
    [ "$status" = 0 ] || swarm_ctest_digest .
  fi
fi
swarm_log "== build: $build_time s, tests: $((SECONDS - t0)) s"
exit $status
