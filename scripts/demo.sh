#!/usr/bin/env bash
# Installs what is missing, builds, and flies the navigate mission with the shipped models:
# the ground station simulates the world and starts one swarm-onboard process per UAV; they
# talk over Fast DDS on this host only (config/qos/swarm_profiles.xml). The UAVs fly with
# the collision shield on (the mission file's shield: section), and the result says how
# many collisions there were and how many of them no controller could avoid (UAVs that
# spawned overlapping): a mission with more avoidable ones than its success rule allows
# (success: count: avoidable, at most 0) has failed.
#
#   scripts/demo.sh [--mission NAME] [--seed S] [--mode realtime|lockstep]
#                   [--domain D] [--http HOST:PORT]
# --mission: a file of config/missions/ without .yaml (navigate, roundup, reconnaissance,
#   reconnaissance6_assigned, ...), flown with the shipped models it is made for.
# --domain: the DDS domain id (0-232; default: one derived from this shell's PID).
# --http: also serve the live map there (e.g. 127.0.0.1:8080); it stays up until Ctrl-C.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

mission=navigate
seed=1
mode=realtime
domain=
http=()
while [ $# -gt 0 ]; do
  case "$1" in
    --mission) mission=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --mode) mode=$2; shift 2 ;;
    --domain)
      [[ "${2:-}" =~ ^[0-9]+$ ]] && [ "$2" -le 232 ] ||
        { swarm_log "error: --domain needs an id 0-232"; exit 2; }
      domain=$2; shift 2 ;;
    --http) http=(--http "$2"); shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) swarm_log "unknown option $1 (see --help)"; exit 2 ;;
  esac
done

[ -f "$SWARM_ROOT/config/missions/$mission.yaml" ] ||
  { swarm_log "error: no mission config/missions/$mission.yaml (see --help)"; exit 2; }

swarm_install_deps
mkdir -p "$SWARM_BUILD"
# The build's output goes to build.log; its progress is shown every 10%.
set +e
swarm_build 2>&1 | tee "$SWARM_BUILD/build.log" |
  awk '/^\[ *[0-9]+%\]/ { p = substr($0, 2, index($0, "%") - 2) + 0
         if (p >= next_p) { printf "[swarm] building: %d%%\n", p > "/dev/stderr"; next_p = p - p % 10 + 10 } }'
build_status=${PIPESTATUS[0]}
set -e
[ "$build_status" -eq 0 ] || { tail -40 "$SWARM_BUILD/build.log" >&2; swarm_log "error: build failed (log: $SWARM_BUILD/build.log)"; exit 1; }
swarm_log "built (log: $SWARM_BUILD/build.log)"

# The shipped models each mission file is flown with (models/README.md, docs/missions.md).
case "$mission" in
  roundup_*) models=roundup ;;
  reconnaissance | reconnaissance6_groups) models=navigate ;;
  reconnaissance6) models=navigate6 ;;
  reconnaissance6_assigned) models=navigate1 ;;
  *) models=$mission ;;
esac
models="$SWARM_ROOT/models/$models"
[ -d "$models" ] || { swarm_log "error: no shipped models in $models"; exit 1; }
"$SWARM_BUILD/bin/swarm-model" verify "$models"/agent*.actor

out="$SWARM_ROOT/out/demo-$mission"
rm -rf "$out"
# A domain of its own per run (unless --domain), so a demo never meets another DDS application.
domain=${domain:-$(( ($$ % 200) + 20 ))}
swarm_log "flying $mission (seed $seed, $mode at 10 Hz) on DDS domain $domain"
mkdir -p "$out"
set +e
"$SWARM_BUILD/bin/swarm-groundstation" --mission "$SWARM_ROOT/config/missions/$mission.yaml" \
  --launch-onboard --models "$models" --seed "$seed" --mode "$mode" --rate 10 \
  --domain "$domain" --out "$out" "${http[@]}" | tee "$out/groundstation.txt"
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
swarm_log "  $out/trajectory.csv  episode,step,uav,x,y,vx,vy,ax,ay (ax, ay: normalised action)"
swarm_log "  $out/trajectory.svg  the arena and each UAV's path"
swarm_log "  $out/steps.csv       per step: when it began, its step time, UAVs that missed its deadline"
