#!/usr/bin/env bash
# Runs training experiments: each NAME is config/train/experiments/NAME.yaml, trained with
# its own seed and episode count (seed 1, 60,000 episodes as committed) and evaluated on the
# same 1,000 episodes as docs/results.md (eval seed 100000). Results go to
# out/experiments/NAME/ and are copied (config, eval.json, train.log, train.csv.gz, actors)
# to docs/results/experiments/NAME/, where scripts/reproduce.sh's report finds them.
#
#   scripts/experiments.sh [--jobs J] NAME [NAME...]
#
# A finished experiment (same config) is not trained again. Long: run it in the background.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

jobs=1
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs=$2; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    -*) swarm_log "unknown option $1 (see --help)"; exit 2 ;;
    *) names+=("$1"); shift ;;
  esac
done
[ ${#names[@]} -gt 0 ] || { swarm_log "give at least one experiment NAME (see --help)"; exit 2; }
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
    rm -f "$dir/eval.json"
    cp "$cfg" "$dir/config.yaml"
    swarm_log "training $1 -> $dir"
    "$bin/swarm-trainer" train --config "$cfg" --out "$dir" >"$dir/train.log" 2>&1
    "$bin/swarm-trainer" eval --models "$dir" --episodes 1000 --seed 100000 \
      --json "$dir/eval.json.tmp" >"$dir/eval.log" 2>&1
    mv "$dir/eval.json.tmp" "$dir/eval.json"
  fi
  mkdir -p "$dest"
  cp "$dir/config.yaml" "$dir/eval.json" "$dir/train.log" "$dir"/agent*.actor "$dest/"
  gzip -9 -c "$dir/train.csv" >"$dest/train.csv.gz"
  swarm_log "finished $1: $dest"
}
export -f run_one swarm_log
export bin
printf '%s\n' "${names[@]}" | xargs -P "$jobs" -L 1 bash -c 'run_one "$0"'
