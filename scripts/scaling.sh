#!/usr/bin/env bash
# The shared actor at every swarm size (issue 19; docs/results.md "Scaling"): trains the
# curriculum of config/train/navigate_shared.yaml (unless --no-train), then evaluates on the
# same 1,000 held-out episodes per N (seed 100000, as scripts/reproduce.sh) the shared actor
# with and without the collision shield, the per-N actors where they were trained
# (models/navigate, models/navigate6: MPE's full observation of the same worlds), the
# oracle, no-op and random, for N = 3, 6, 12, 30 and 100, and writes every summary as JSON.
#
#   scripts/scaling.sh [--no-train] [--models DIR] [--out DIR] [--episodes N]
#
# --no-train: evaluate DIR (default models/navigate_shared) as it is.
# Without --no-train the run goes to out/shared; its shared.actor, train.csv.gz, train.log
# and train.svg are copied to models/navigate_shared and docs/results/scaling/train.
# Output: docs/results/scaling/N<n>_<policy>.json (about 10 minutes on 2 idle cores besides
# the training). swarm-report reads that folder (--scaling) for its Scaling section.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
no_train=0
models=models/navigate_shared
out=docs/results/scaling
episodes=1000
while [ $# -gt 0 ]; do
  case "$1" in
    --no-train) no_train=1; shift ;;
    --models) models=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --episodes) episodes=$2; shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0"; exit 0 ;;
    *) swarm_log "unknown option $1 (see --help)"; exit 2 ;;
  esac
done
swarm_install_deps
swarm_build >/dev/null
bin="$SWARM_BUILD/bin"
cd "$SWARM_ROOT"  # relative paths: logs and JSON name no machine's folders
mkdir -p "$out"
if [ "$no_train" = 0 ]; then
  run=out/shared
  rm -rf "$run"
  "$bin/swarm-trainer" train --config config/train/navigate_shared.yaml --out "$run" 2>&1 | tee "$run.log"
  mkdir -p "$models" "$out/train"
  cp "$run/shared.actor" "$models/"
  cp "$run.log" "$out/train/train.log"
  cp "$run/train.svg" "$out/train/"
  gzip -9 -n -c "$run/train.csv" >"$out/train/train.csv.gz"
fi
seed=100000
ev() {  # ev NAME MISSION ARGS...: one evaluation, its summary to $out/NAME.json
  local name=$1 mission=$2
  shift 2
  swarm_log "eval $name ($mission)"
  "$bin/swarm-trainer" eval --mission "config/missions/$mission" --episodes "$episodes" --seed "$seed" \
    --json "$out/$name.json" "$@" >/dev/null
}
for n in 3 6 12 30 100; do
  case $n in
    3) mission=navigate_local.yaml ;;
    6) mission=navigate6_local.yaml ;;
    *) mission=navigate$n.yaml ;;
  esac
  ev "N${n}_shared" "$mission" --models "$models" --shield off
  ev "N${n}_shared_shield" "$mission" --models "$models" --shield on
  for policy in oracle noop random; do ev "N${n}_$policy" "$mission" --policy "$policy" --shield off; done
done
# The per-N actors of MPE's full observation, on the same worlds and episodes.
ev N3_per_n navigate.yaml --models models/navigate --shield off
ev N3_per_n_shield navigate.yaml --models models/navigate --shield on
ev N6_per_n navigate6.yaml --models models/navigate6 --shield off
ev N6_per_n_shield navigate6.yaml --models models/navigate6 --shield on
swarm_log "scaling: $out"
