#!/usr/bin/env bash
# Reproduces docs/results.md: trains `maddpg` and `improved` on both missions for several
# seeds, evaluates every run and the random, no-op and oracle baselines on the same
# episodes, and writes the report with its plots. Long: run it in the background.
#
#   scripts/reproduce.sh [--episodes N] [--seeds "1 2 3"] [--eval-episodes N] [--jobs J]
#
# Runs go to out/reproduce/ (kept; a finished run is not trained again), the report to
# docs/results.md and docs/results/.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

episodes=60000
seeds="1 2 3"
eval_episodes=1000
eval_seed=100000  # evaluation episodes differ from every training episode
jobs=$(nproc)
while [ $# -gt 0 ]; do
  case "$1" in
    --episodes) episodes=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --eval-episodes) eval_episodes=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) swarm_log "unknown option $1 (see --help)"; exit 2 ;;
  esac
done

swarm_install_deps
swarm_build >/dev/null
bin="$SWARM_BUILD/bin"
# Relative paths from the project's root, so logs and reports name no machine's folders.
cd "$SWARM_ROOT"
runs="out/reproduce"
mkdir -p "$runs"

train_one() {  # mission algorithm seed
  local dir="$runs/$1_$2_s$3"
  if [ -f "$dir/eval.json" ]; then swarm_log "done already: $dir"; return 0; fi
  mkdir -p "$dir"
  swarm_log "training $1 $2 seed $3 ($episodes episodes) -> $dir"
  "$bin/swarm-trainer" train --config "config/train/$1_$2.yaml" --seed "$3" \
    --episodes "$episodes" --out "$dir" >"$dir/train.log" 2>&1
  "$bin/swarm-trainer" eval --models "$dir" --episodes "$eval_episodes" --seed "$eval_seed" \
    --json "$dir/eval.json.tmp" >"$dir/eval.log" 2>&1
  mv "$dir/eval.json.tmp" "$dir/eval.json"
  swarm_log "finished $1 $2 seed $3"
}
export -f train_one swarm_log
export runs bin episodes eval_episodes eval_seed SWARM_ROOT

jobs_list=()
for mission in navigate roundup; do
  for algorithm in maddpg improved; do
    for seed in $seeds; do jobs_list+=("$mission $algorithm $seed"); done
  done
done
printf '%s\n' "${jobs_list[@]}" | xargs -P "$jobs" -L 1 bash -c 'train_one "$0" "$1" "$2"'

# Baselines on the same evaluation episodes (they need any run's models only for the
# mission description).
for mission in navigate roundup; do
  first_seed=${seeds%% *}
  for policy in random noop oracle; do
    "$bin/swarm-trainer" eval --models "$runs/${mission}_improved_s$first_seed" \
      --episodes "$eval_episodes" --seed "$eval_seed" --policy "$policy" \
      --json "$runs/baseline_${mission}_${policy}.json" >/dev/null
  done
done

"$bin/swarm-report" --runs "$runs" --out docs --episodes "$episodes" \
  --notes docs/results-notes.md
swarm_log "report: docs/results.md"
