#!/usr/bin/env bash
# How often does swarm-groundstation abort at the end of a mission whose launched UAVs all
# leave at once? (docs/scale.md, "The ground station aborted at the end".) Flies RUNS
# realtime navigate missions of N UAVs (one process per UAV, random actors, STEPS steps at
# 100 Hz) and counts the runs whose output holds a failed assertion, whose exit status is a
# signal's, or that wrote no summary.json. Prints each run's exit status, then one line:
#   end_abort n=N runs=RUNS steps=STEPS aborted=A no_outputs=B
# Usage: bench/scripts/end_abort.sh [BUILD_DIR] [N] [RUNS] [DOMAIN] [STEPS]
#   (default build 30 20 100 100). BUILD_DIR may be the build of another commit (a worktree):
#   the source commit printed is the build's.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
. "$root/bench/scripts/common.sh"
build="${1:-$root/build}"
n="${2:-30}"
runs="${3:-20}"
domain="${4:-100}"
steps="${5:-100}"
bin="$build/bin"
[ -x "$bin/swarm-groundstation" ] || { echo "end_abort.sh: no $bin/swarm-groundstation (build first)" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# N random-weight navigate actors, as swarm-bench makes them.
random_navigate_models "$bin" "$tmp/models" "$n"
cat > "$tmp/mission.yaml" <<EOF
mission: navigate
world:
  uavs: $n
  landmarks: $n
run:
  mode: realtime
  rate_hz: 100
  steps: $steps
  ready_timeout: 120
EOF
src="$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt" 2>/dev/null || true)"
echo "$(date -u) end_abort.sh: $n UAVs, $runs runs of $steps steps, built from $(git -C "${src:-$root}" rev-parse --short HEAD 2>/dev/null || echo '?'); $(uptime)"
aborted=0
missing=0
for r in $(seq 1 "$runs"); do
  rm -rf "$tmp/out"
  rc=0
  "$bin/swarm-groundstation" --mission "$tmp/mission.yaml" --launch-onboard --models "$tmp/models" \
    --domain "$domain" --qos "$root/config/qos/swarm_profiles.xml" --out "$tmp/out" \
    >"$tmp/gs.out" 2>"$tmp/gs.err" || rc=$?
  if grep -q "Assertion" "$tmp/gs.err" || [ "$rc" -ge 128 ]; then
    aborted=$((aborted + 1))
    grep -m 1 "Assertion" "$tmp/gs.err" >&2 || true
  fi
  [ -s "$tmp/out/summary.json" ] || missing=$((missing + 1))
  printf '%s ' "$rc"
  domain=$(( domain >= 232 ? 0 : domain + 1 ))
done
echo
echo "end_abort n=$n runs=$runs steps=$steps aborted=$aborted no_outputs=$missing"
