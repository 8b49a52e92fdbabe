#!/usr/bin/env bash
# Installs what is missing, builds, and flies the navigate mission with the shipped models:
# the ground station simulates the world and starts one swarm-onboard process per UAV; they
# talk over Fast DDS on this host only (config/qos/swarm_profiles.xml). The UAVs fly with
# the collision shield on (the mission file's shield: section), and the result says how
# many collisions there were and how many of them no controller could avoid (UAVs that
# spawned overlapping): a mission with more avoidable ones than its success rule allows
# (success: count: avoidable, at most 0) has failed. Exits 0 only when the mission's
# outcome is succeeded: 1 when it failed (it says so last), 2 on a usage error.
#
#   scripts/demo.sh [--mission NAME] [--seed S] [--mode realtime|lockstep]
#                   [--domain D] [--http HOST:PORT] [--out DIR] [--no-build]
# --mission: a file of config/missions/ without .yaml (navigate, roundup, reconnaissance,
#   reconnaissance6_assigned, ...), flown with the shipped models it is made for.
# --domain: the DDS domain id (0-232; default: one derived from this shell's PID).
# --http: also serve the live map there (e.g. 127.0.0.1:8080); it stays up until Ctrl-C.
# --out: the results folder, new or empty (default out/demo-NAME, emptied first).
# --no-build: fly the programs already in build/bin; install and build nothing.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

mission=navigate
seed=1
mode=realtime
domain=
http=()
build=1
out=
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
    --no-build) build=0; shift ;;
    --out) out=$2; shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0"; exit 0 ;;
    *) swarm_log "unknown option $1 (see --help)"; exit 2 ;;
  esac
done

[ -f "$SWARM_ROOT/config/missions/$mission.yaml" ] ||
  { swarm_log "error: no mission config/missions/$mission.yaml (see --help)"; exit 2; }

if [ "$build" = 1 ]; then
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
else
  for p in swarm-groundstation swarm-onboard swarm-model; do
    [ -x "$SWARM_BUILD/bin/$p" ] || { swarm_log "error: --no-build: no $SWARM_BUILD/bin/$p (build first)"; exit 1; }
  done
fi

# The shipped models each mission file is flown with (models/README.md, docs/missions.md).
case "$mission" in
  roundup_*) models=roundup ;;
  reconnaissance | reconnaissance6_groups) models=navigate ;;
  reconnaissance6) models=navigate6 ;;
  reconnaissance6_assigned) models=navigate1 ;;
  # The one shared actor on the local observation (docs/shared.md), at any N.
  navigate_local | navigate6_local | navigate12 | navigate30 | navigate100 | reconnaissance*_shared)
    models=navigate_shared ;;
  *) models=$mission ;;
esac
models="$SWARM_ROOT/models/$models"
[ -d "$models" ] || { swarm_log "error: no shipped models in $models"; exit 1; }
"$SWARM_BUILD/bin/swarm-model" verify "$models"/*.actor

if [ -z "$out" ]; then
  out="$SWARM_ROOT/out/demo-$mission"
  rm -rf "$out"
elif [ -d "$out" ] && [ -n "$(ls -A "$out")" ]; then
  swarm_log "error: --out $out is not empty"; exit 2
fi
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
outcome=$(sed -n 's/^outcome=//p' "$out/groundstation.txt")
verdict=$(sed -n 's/^verdict=//p' "$out/groundstation.txt")
shielded=$(sed -n 's/^shield_interventions=//p' "$out/groundstation.txt")
# The demo succeeds only when the ground station's outcome is "succeeded" (its exit 0).
case $status in
  0) [ "$outcome" = succeeded ] ||
       { swarm_log "error: the ground station exited 0 with outcome '${outcome:-none}'"; exit 1; }
     swarm_log "mission succeeded: $verdict; the shield changed $shielded actions" ;;
  1) case "$outcome" in
       "" | error) swarm_log "error: the mission did not run (exit 1): $(sed -n 's/^error=//p' "$out/groundstation.txt")"
                   exit 1 ;;
     esac ;;
  *) swarm_log "error: the mission did not run (exit $status, outcome '${outcome:-none}')"; exit $status ;;
esac
swarm_log "results in $out:"
swarm_log "  $out/summary.json    verdict, collisions, shield, metrics, per-UAV status"
swarm_log "  $out/groundstation.txt  the ground station's report"
swarm_log "  $out/trajectory.csv  episode,step,uav,x,y,vx,vy,ax,ay (ax, ay: normalised action)"
swarm_log "  $out/trajectory.svg  the arena and each UAV's path"
swarm_log "  $out/steps.csv       per step: when it began, its step time, UAVs that missed its deadline"
if [ "$outcome" != succeeded ]; then
  # How often each mission succeeds with its shipped models: docs/reference.md.
  swarm_log "mission FAILED (outcome=$outcome, seed $seed): $verdict; the shield changed $shielded actions"
  exit 1
fi
