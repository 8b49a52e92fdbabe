#!/usr/bin/env bash
# 30 UAVs at 100 Hz, one swarm-onboard process per UAV, flown with the shipped QoS profile
# and with two variants of it that cut the periodic DDS traffic, alternating, then packed 10
# UAVs per process (docs/scale.md, "One process per UAV: what was tried"). Each run is one
# line of bench/scripts/scale_cpu.py (missed deadlines, step times, CPU), after `uptime`.
#   variant announce10s: participant announcements every 10 s (lease 30 s) instead of 1 s
#   variant heartbeat500ms: the state and action writers' heartbeats every 500 ms, not 50 ms
# The variants are written to a temporary folder from config/qos/swarm_profiles.xml; nothing
# in the project is changed. Usage: bench/scripts/scale_variants.sh [BUILD_DIR] [ROUNDS]
# (default build, 2 rounds; about 15 s per run). Needs a quiet machine: the figures move
# with the load.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
. "$root/bench/scripts/common.sh"
build="${1:-$root/build}"
rounds="${2:-2}"
bin="$build/bin"
[ -x "$bin/swarm-groundstation" ] || { echo "scale_variants.sh: no $bin/swarm-groundstation (build first)" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
qos="$root/config/qos/swarm_profiles.xml"

# 30 random-weight navigate actors, as swarm-bench makes them.
random_navigate_models "$bin" "$tmp/models" 30

python3 - "$qos" "$tmp" <<'EOF'
import pathlib, sys
src = pathlib.Path(sys.argv[1]).read_text()
out = pathlib.Path(sys.argv[2])
lease = """            <leaseDuration>
              <sec>3</sec>
            </leaseDuration>
            <!-- Announce three times per lease, so one lost announcement is harmless. -->
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>"""
if lease not in src:
    sys.exit("scale_variants.sh: the default profile's lease block changed; update the script")
slow = lease.replace("<sec>3</sec>", "<sec>30</sec>").replace("<sec>1</sec>", "<sec>10</sec>")
(out / "announce10s.xml").write_text(src.replace(lease, slow))
hb = "<heartbeatPeriod><nanosec>50000000</nanosec></heartbeatPeriod>"
if src.count(hb) != 2:
    sys.exit("scale_variants.sh: expected the two 50 ms heartbeats (state, action writers)")
(out / "heartbeat500ms.xml").write_text(
    src.replace(hb, "<heartbeatPeriod><nanosec>500000000</nanosec></heartbeatPeriod>"))
EOF

echo "$(date -u) scale_variants.sh, main at $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')"
echo "machine=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1), $(nproc) cores"
domain=160
run() {  # label, qos file, uavs per process
  uptime
  echo "variant=$1 $(python3 "$root/bench/scripts/scale_cpu.py" "$bin" "$2" "$tmp/models" 30 100 "$3" "$domain" 1000 | tail -n 1)"
  domain=$((domain + 1))
}
for r in $(seq 1 "$rounds"); do
  run shipped "$qos" 1
  run announce10s "$tmp/announce10s.xml" 1
  run heartbeat500ms "$tmp/heartbeat500ms.xml" 1
done
for r in $(seq 1 "$rounds"); do
  run shipped_10_per_process "$qos" 10
done
uptime
