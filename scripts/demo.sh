#!/usr/bin/env bash
# Installs what is missing, builds, and flies the navigate mission with the shipped models:
# the ground station simulates the world and starts one swarm-onboard process per UAV; they
# talk over Fast DDS on this host only (config/qos/swarm_profiles.xml). The UAVs fly with
# the collision shield on (the mission file's shield: section), and the result says how
# many collisions there were: a mission with more than its success rule allows has failed.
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
mkdir -p "$out"
set +e
"$SWARM_BUILD/bin/swarm-groundstation" --mission "$SWARM_ROOT/config/missions/$mission.yaml" \
  --launch-onboard --models "$models" --seed "$seed" --mode "$mode" --rate 10 \
  --domain "$domain" --out "$out" | tee "$out/groundstation.txt"
status=${PIPESTATUS[0]}
set -e
verdict=$(sed -n 's/^verdict=//p' "$out/groundstation.txt")
shielded=$(sed -n 's/^shield_interventions=//p' "$out/groundstation.txt")
case $status in
  0) swarm_log "mission succeeded: $verdict; the shield changed $shielded actions" ;;
  1) swarm_log "mission FAILED: $verdict; the shield changed $shielded actions" ;;
  *) swarm_log "error: the mission did not run (exit $status)"; exit $status ;;
esac
swarm_log "results in $out:"
swarm_log "  $out/summary.json    verdict, collisions, shield, metrics, per-UAV status"
swarm_log "  $out/groundstation.txt  the ground station's report"
swarm_log "  $out/trajectory.csv  episode,step,uav,x,y,vx,vy,ax,ay"
swarm_log "  $out/trajectory.svg  the arena and each UAV's path"
