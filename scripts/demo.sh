#!/usr/bin/env bash
# Installs what is missing, builds, and flies the navigate mission with the shipped models:
# the ground station simulates the world and starts one swarm-onboard process per UAV; they
# talk over Fast DDS on this host only (config/qos/swarm_profiles.xml).
#
#   scripts/demo.sh [--mission navigate|roundup] [--seed S] [--mode realtime|lockstep]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

mission=navigate
seed=1
mode=realtime
while [ $# -gt 0 ]; do
  case "$1" in
    --mission) mission=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --mode) mode=$2; shift 2 ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) swarm_log "unknown option $1 (see --help)"; exit 2 ;;
  esac
done

swarm_install_deps
mkdir -p "$SWARM_BUILD"
swarm_build >"$SWARM_BUILD/build.log" 2>&1 || { tail -40 "$SWARM_BUILD/build.log" >&2; swarm_log "error: build failed (log: $SWARM_BUILD/build.log)"; exit 1; }
swarm_log "built (log: $SWARM_BUILD/build.log)"

models="$SWARM_ROOT/models/$mission"
[ -d "$models" ] || { swarm_log "error: no shipped models in $models"; exit 1; }
"$SWARM_BUILD/bin/swarm-model" verify "$models"/agent*.actor

out="$SWARM_ROOT/out/demo-$mission"
rm -rf "$out"
# A domain of its own per run, so a demo never meets another DDS application.
domain=$(( ($$ % 200) + 20 ))
swarm_log "flying $mission (seed $seed, $mode at 10 Hz) on DDS domain $domain"
set +e
"$SWARM_BUILD/bin/swarm-groundstation" --mission "$SWARM_ROOT/config/missions/$mission.yaml" \
  --launch-onboard --models "$models" --seed "$seed" --mode "$mode" --rate 10 \
  --domain "$domain" --out "$out"
status=$?
set -e
case $status in
  0) swarm_log "mission succeeded" ;;
  1) swarm_log "mission flown, goal not met (every landmark occupied / a capture)" ;;
  *) swarm_log "error: the mission did not run (exit $status)"; exit $status ;;
esac
swarm_log "results in $out:"
swarm_log "  $out/summary.json    metrics, mode, missed deadlines, per-UAV status"
swarm_log "  $out/trajectory.csv  episode,step,uav,x,y,vx,vy,ax,ay"
swarm_log "  $out/trajectory.svg  the arena and each UAV's path"
