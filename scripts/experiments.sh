#!/usr/bin/env bash
# Runs training experiments: each NAME is config/train/experiments/NAME.yaml, trained with
# its own seed and episode count (seed 1, 60,000 episodes as committed) and evaluated on the
# same 1,000 episodes as docs/results.md (eval seed 100000), with the shield off and on (the
# committed mission file's shield section). Results go to
# out/experiments/NAME/ and are copied (config, eval.json, eval_shield.json, train.log, train.csv.gz, actors)
# to docs/results/experiments/NAME/, where scripts/reproduce.sh's report finds them.
#
#   scripts/experiments.sh [--jobs J] NAME [NAME...]
#   scripts/experiments.sh --shield-evals   # add eval_shield.json to the committed results that lack it
#
# A finished experiment (same config) is not trained again. Long: run it in the background.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

jobs=1
names=()
shield_evals=0
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs=$2; shift 2 ;;
    --shield-evals) shield_evals=1; shift ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    -*) swarm_log "unknown option $1 (see --help)"; exit 2 ;;
    *) names+=("$1"); shift ;;
  esac
done
[ ${#names[@]} -gt 0 ] || [ "$shield_evals" = 1 ] || { swarm_log "give at least one experiment NAME (see --help)"; exit 2; }
cd "$SWARM_ROOT"
for n in "${names[@]}"; do
  [ -f "config/train/experiments/$n.yaml" ] || { swarm_log "no config/train/experiments/$n.yaml"; exit 2; }
done
swarm_install_deps
swarm_build >/dev/null
bin="$SWARM_BUILD/bin"

run_one() {  # name
  local cfg="config/train/experiments/$1.yaml" dir="out/experiments/$1" dest="docs/results/experiments/$1"
  mkdir -p "$dir"
  if [ -f "$dir/eval.json" ] && cmp -s "$cfg" "$dir/config.yaml"; then
    swarm_log "done already: $dir"
  else
    rm -f "$dir/eval.json" "$dir/eval_shield.json"
    cp "$cfg" "$dir/config.yaml"
    swarm_log "training $1 -> $dir"
    "$bin/swarm-trainer" train --config "$cfg" --out "$dir" >"$dir/train.log" 2>&1
    "$bin/swarm-trainer" eval --models "$dir" --episodes 1000 --seed 100000 \
      --json "$dir/eval.json.tmp" >"$dir/eval.log" 2>&1
    mv "$dir/eval.json.tmp" "$dir/eval.json"
  fi
  # With the shield on, flown with the committed mission file (its shield section).
  [ -f "$dir/eval_shield.json" ] || eval_shield "$dir" "$cfg"
  mkdir -p "$dest"
  cp "$dir/config.yaml" "$dir/eval.json" "$dir/eval_shield.json" "$dir/train.log" "$dir"/agent*.actor "$dest/"
  gzip -9 -n -c "$dir/train.csv" >"$dest/train.csv.gz"
  swarm_log "finished $1: $dest"
}
eval_shield() {  # dir config: the shield-on evaluation of dir's actors
  local mission
  mission=$(awk '/^mission:/ {print $2; exit}' "$2")
  "$bin/swarm-trainer" eval --models "$1" --mission "config/missions/$(basename "$mission")" \
    --shield on --episodes 1000 --seed 100000 --json "$1/eval_shield.json.tmp" >/dev/null 2>&1
  mv "$1/eval_shield.json.tmp" "$1/eval_shield.json"
}
if [ "$shield_evals" = 1 ]; then
  for d in docs/results/experiments/*/; do
    d=${d%/}
    [ -f "$d/eval_shield.json" ] || [ ! -f "$d/agent0.actor" ] && continue
    swarm_log "evaluating $d with the shield on"
    eval_shield "$d" "$d/config.yaml"
  done
  [ ${#names[@]} -gt 0 ] || exit 0
fi
export -f run_one swarm_log eval_shield
export bin
printf '%s\n' "${names[@]}" | xargs -P "$jobs" -L 1 bash -c 'run_one "$0"'
