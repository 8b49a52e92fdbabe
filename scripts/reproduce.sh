#!/usr/bin/env bash
# Reproduces docs/results.md: trains every variant (navigate: maddpg, improved with the
# paper's reward, improved with the `alloc` reading and a 0.2 m or 0.3 m margin; roundup:
# maddpg, improved; navigate with 6 UAVs: maddpg, improved, seed 1) for several seeds, evaluates every run (with and without the collision shield; roundup also against
# the scripted fleeing target and every run's trained target), the random, no-op and
# oracle baselines on the same episodes, and writes the report with its plots. Long: run it
# in the background. The full grid's 21 runs took 411 min of training wall time in all
# (docs/results.md sums the times their train.log files logged; one run took 5 to 45 min,
# with other work sharing the machine), so about 3.5 hours with 2 jobs on 2 cores, plus
# the evaluations.
#
#   scripts/reproduce.sh [--episodes N] [--seeds "1 2 3"] [--eval-episodes N] [--jobs J] [--no-train] [--restore]
#
# Each run trains for its config's `episodes` (60,000; navigate6: 30,000) unless --episodes.
# --no-train: train nothing; evaluate and report the runs that are finished (the report
# lists the missing ones).
# --restore: first copy the committed runs (docs/results/runs/) that out/reproduce/ lacks
# back into it, as finished runs of the current configs, so that --no-train on a fresh
# clone reports them (and evaluates again those whose actors are kept).
# --run VARIANT SEED: train (unless finished) and evaluate that one run of the grid, then stop
# (no report): to fill the grid one run at a time.
#
# With the full settings (the defaults) runs go to out/reproduce/, are copied (results,
# logs, actors) to docs/results/runs/, and the report goes to docs/results.md and
# docs/results/. Any shorter trial goes to out/reproduce-trial/ with its report there, so it
# never overwrites the tracked results; the figures of docs/results-notes.md that a trial
# lacks (e.g. seed 2's with --seeds 1) print there as missing (swarm-report --trial), while
# the full report fails on any. A finished run (same training config, episode count
# and evaluation) is not trained again.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

episodes=""  # "": each config's own
seeds="1 2 3"
eval_episodes=1000
eval_seed=100000  # evaluation episodes differ from every training episode
jobs=$(nproc)
no_train=0
restore=0
only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --episodes) episodes=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --eval-episodes) eval_episodes=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --no-train) no_train=1; shift ;;
    --restore) restore=1; shift ;;
    --run) only="$2 $3"; shift 3 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0"; exit 0 ;;
    *) swarm_log "unknown option $1 (see --help)"; exit 2 ;;
  esac
done
# <mission>_<variant>, or <mission>_<variant>:SEEDS for a variant with its own seeds (comma-separated).
variants="navigate_maddpg navigate_improved navigate_alloc navigate_alloc30 roundup_maddpg roundup_improved \
navigate6_maddpg:1 navigate6_improved:1 navigate6_alloc:1"

swarm_install_deps
swarm_build >/dev/null
bin="$SWARM_BUILD/bin"
# Relative paths from the project's root, so logs and reports name no machine's folders.
cd "$SWARM_ROOT"
if [ -z "$episodes" ] && [ "$seeds" = "1 2 3" ] && [ "$eval_episodes" = 1000 ]; then
  runs="out/reproduce"
  report_dir="docs"
else
  runs="out/reproduce-trial"
  report_dir="$runs"
  swarm_log "a trial (not the full settings): runs and report in $runs/, docs/results.md untouched"
fi
mkdir -p "$runs"
# The shield's evaluation, once swarm-trainer has it (eval --shield on|off).
shield=0
if "$bin/swarm-trainer" eval --help 2>&1 | grep -q -- '--shield'; then shield=1; fi

evaluate() {  # dir json-name [extra eval options...]
  local dir=$1 name=$2
  shift 2
  # The committed mission file, not the one stored in the models (which carries the world
  # only): its shield settings (roundup's differ from the defaults) and success rule.
  local mission
  mission=$(basename "$dir"); mission=${mission%%_*}
  "$bin/swarm-trainer" eval --models "$dir" --mission "config/missions/$mission.yaml" \
    --episodes "$eval_episodes" --seed "$eval_seed" \
    --json "$dir/$name.json.tmp" "$@" >>"$dir/eval.log" 2>&1
  mv "$dir/$name.json.tmp" "$dir/$name.json"
}

config_episodes() {  # variant: its config's train.episodes
  awk '/^  episodes:/ {print $2; exit}' "config/train/$1.yaml"
}

run_key() {  # variant: what a finished run was made with
  local ep=${episodes:-$(config_episodes "$1")}
  echo "config $(sha256sum "config/train/$1.yaml" | cut -c1-16) episodes $ep eval $eval_episodes seed $eval_seed"
}

train_one() {  # variant seed
  local mission=${1%%_*}
  local dir="$runs/$1_s$2"
  local ep=${episodes:-$(config_episodes "$1")}
  # What the run was made with: a finished run counts only for the same key.
  local key
  key=$(run_key "$1")
  if [ -f "$dir/eval.json" ] && [ "$(cat "$dir/run.key" 2>/dev/null)" = "$key" ]; then
    swarm_log "done already: $dir"
  elif [ "$no_train" = 1 ]; then
    swarm_log "not trained (--no-train): $dir"
    return 0
  else
    rm -f "$dir"/eval*.json "$dir/run.key" "$dir/eval.key" "$dir/eval.log"
    mkdir -p "$dir"
    swarm_log "training $1 seed $2 ($ep episodes) -> $dir"
    nice -n 19 "$bin/swarm-trainer" train --config "config/train/$1.yaml" --seed "$2" \
      --episodes "$ep" --out "$dir" >"$dir/train.log" 2>&1
    if [ "$shield" = 1 ]; then evaluate "$dir" eval --shield off; else evaluate "$dir" eval; fi
    printf '%s\n' "$key" >"$dir/run.key"
    swarm_log "finished $1 seed $2"
  fi
  # A run kept from before runs kept their actors (docs/results/runs/ without agent*.actor)
  # keeps its evaluations: nothing to evaluate again.
  if [ ! -f "$dir/agent0.actor" ]; then swarm_log "no actors in $dir: its evaluations are kept"; return 0; fi
  # The evaluations again when the mission file or the evaluating binary changed.
  local ekey
  ekey="mission $(sha256sum "config/missions/$mission.yaml" | cut -c1-16) trainer $(sha256sum "$bin/swarm-trainer" | cut -c1-16)"
  if [ "$(cat "$dir/eval.key" 2>/dev/null)" != "$ekey" ]; then
    rm -f "$dir"/eval_*.json
    if [ "$shield" = 1 ]; then evaluate "$dir" eval --shield off; else evaluate "$dir" eval; fi
    printf '%s\n' "$ekey" >"$dir/eval.key"
  fi
  if [ "$shield" = 1 ] && [ ! -f "$dir/eval_shield.json" ]; then evaluate "$dir" eval_shield --shield on; fi
  if [ "$mission" = roundup ] && [ ! -f "$dir/eval_flee.json" ]; then evaluate "$dir" eval_flee --target flee; fi
}
export -f train_one evaluate swarm_log config_episodes run_key
export runs bin episodes eval_episodes eval_seed shield no_train SWARM_ROOT

variant_seeds() {  # entry of $variants: its seeds
  case "$1" in *:*) echo "${1#*:}" | tr ',' ' ' ;; *) echo "$seeds" ;; esac
}

if [ "$restore" = 1 ]; then
  for entry in $variants; do
    variant=${entry%%:*}
    for seed in $(variant_seeds "$entry"); do
      src="docs/results/runs/${variant}_s$seed" dir="$runs/${variant}_s$seed"
      [ -f "$src/eval.json" ] && [ ! -e "$dir" ] || continue
      mkdir -p "$dir"
      cp "$src"/* "$dir/"
      rm -f "$dir/train.csv.gz"
      gzip -dc "$src/train.csv.gz" >"$dir/train.csv"
      run_key "$variant" >"$dir/run.key"
      swarm_log "restored $dir from $src"
    done
  done
  for b in docs/results/runs/baseline_*.json; do [ -e "$runs/$(basename "$b")" ] || cp "$b" "$runs/"; done
fi

if [ -n "$only" ]; then
  train_one $only
  exit 0
fi

jobs_list=()
for entry in $variants; do
  for seed in $(variant_seeds "$entry"); do jobs_list+=("${entry%%:*} $seed"); done
done
printf '%s\n' "${jobs_list[@]}" | xargs -P "$jobs" -L 1 bash -c 'train_one "$0" "$1"'

# Cross-play: every roundup run's pursuers against every roundup run's trained target.
# Finished runs with actors only (a run in training has checkpoints but no run.key).
for p in "$runs"/roundup_*_s*/; do
  [ -f "$p/agent0.actor" ] && [ -f "$p/run.key" ] || continue
  for t in "$runs"/roundup_*_s*/; do
    [ -f "$t/agent0.actor" ] && [ -f "$t/run.key" ] || continue
    name="eval_vs_$(basename "$t")"
    [ -f "$p/$name.json" ] || evaluate "${p%/}" "$name" --target-models "${t%/}"
  done
done

# Baselines on the same evaluation episodes (they need any run's models only for the
# mission description).
first_seed=${seeds%% *}
for mission in navigate roundup navigate6; do
  s=$first_seed
  [ "$mission" = navigate6 ] && s=1  # its only seed
  [ -f "$runs/${mission}_improved_s$s/agent0.actor" ] || { swarm_log "no ${mission}_improved_s$s: no $mission baselines"; continue; }
  for policy in random noop oracle; do
    "$bin/swarm-trainer" eval --models "$runs/${mission}_improved_s$s" \
      --episodes "$eval_episodes" --seed "$eval_seed" --policy "$policy" \
      --json "$runs/baseline_${mission}_${policy}.json" >/dev/null
  done
done

if [ "$report_dir" = docs ]; then  # keep what the report is made of beside it
  for dir in "$runs"/*_s*/; do
    [ -f "$dir/run.key" ] || continue  # not finished: its committed results stay
    dest="docs/results/runs/$(basename "$dir")"
    mkdir -p "$dest"
    cp "$dir"/eval*.json "$dir"/train.log "$dest/"
    if [ -f "$dir/agent0.actor" ]; then cp "$dir"/agent*.actor "$dest/"; fi
    gzip -9 -n -c "$dir/train.csv" >"$dest/train.csv.gz"
  done
  cp "$runs"/baseline_*.json docs/results/runs/
fi

experiments=(--experiment-configs config/train/experiments)
[ -d docs/results/experiments ] && experiments+=(--experiments docs/results/experiments)
[ "$no_train" = 1 ] && experiments+=(--allow-missing)
# A trial lacks figures the notes quote (e.g. seed 2's with --seeds 1): they print as missing.
[ "$report_dir" = docs ] || experiments+=(--trial)
# The shared actor's scaling section (scripts/scaling.sh), when its evaluations are there.
[ -d docs/results/scaling ] && experiments+=(--scaling docs/results/scaling)
"$bin/swarm-report" --runs "$runs" --out "$report_dir" --variants "$variants" --seeds "$seeds" \
  "${experiments[@]}" --notes docs/results-notes.md
swarm_log "report: $report_dir/results.md"
