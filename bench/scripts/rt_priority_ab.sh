#!/usr/bin/env bash
# 30 UAVs at 100 Hz, one swarm-onboard process per UAV, 1,000 steps: the default scheduling
# and swarm-groundstation --rt-priority P (SCHED_FIFO for the ground station and its UAVs)
# alternating, ROUNDS times each (docs/scale.md, "Real-time priority"). Each run is one line
# of bench/scripts/scale_cpu.py (missed deadlines, step times, CPU), after `uptime`; the
# last lines sum the missed deadlines of each kind. Needs root or CAP_SYS_NICE and a quiet
# machine. Usage: bench/scripts/rt_priority_ab.sh [BUILD_DIR] [ROUNDS] [P] [DOMAIN]
# (default build, 5 rounds, priority 10, domains 170..; about 13 s per run).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
. "$root/bench/scripts/common.sh"
build="${1:-$root/build}"
rounds="${2:-5}"
prio="${3:-10}"
domain="${4:-170}"
bin="$build/bin"
[ -x "$bin/swarm-groundstation" ] || { echo "rt_priority_ab.sh: no $bin/swarm-groundstation (build first)" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
qos="$root/config/qos/swarm_profiles.xml"

# 30 random-weight navigate actors, as swarm-bench makes them.
random_navigate_models "$bin" "$tmp/models" 30

echo "$(date -u) rt_priority_ab.sh, main at $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?'), priority $prio"
echo "machine=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1), $(nproc) cores, kernel $(uname -r)"
declare -A total=([0]=0 ["$prio"]=0)
for r in $(seq 1 "$rounds"); do
  for p in 0 "$prio"; do
    uptime
    line="$(python3 "$root/bench/scripts/scale_cpu.py" "$bin" "$qos" "$tmp/models" 30 100 1 "$domain" 1000 "$p" | tail -n 1 || true)"
    echo "$line"
    missed="$(sed -n 's/.* missed_deadlines=\([0-9]*\) .*/\1/p' <<<"$line")"
    [ -n "$missed" ] || { echo "rt_priority_ab.sh: run failed: $line" >&2; exit 1; }
    total[$p]=$((total[$p] + missed))
    domain=$((domain + 1))
  done
done
echo "missed_total_default=${total[0]} of $((rounds * 30000))"
echo "missed_total_rt_priority_$prio=${total[$prio]} of $((rounds * 30000))"
