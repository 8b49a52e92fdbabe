#!/usr/bin/env bash
# The shared actor at every swarm size (issue 19; docs/results.md "Scaling"): trains the
# curriculum of config/train/navigate_shared.yaml into out/shared, chooses the actor to ship
# among the actors at the end of its stages on validation episodes (seed 200000, 300 per N
# for N = 3, 6, 12, 30: the highest mean gain over no-op towards the oracle), copies it to
# models/navigate_shared, then evaluates on the same 1,000 held-out episodes per N (seed
# 100000, as scripts/reproduce.sh) the shared actor with and without the collision shield,
# the per-N actors where they were trained (models/navigate, models/navigate6: MPE's full
# observation of the same worlds), the oracle, no-op and random, for N = 3, 6, 12, 30 and
# 100, and writes every summary as JSON.
#
#   scripts/scaling.sh [--no-train | --eval-only] [--out DIR] [--episodes N]
#
# --no-train: choose from the finished run in out/shared (trained with the same config).
# --eval-only: evaluate models/navigate_shared as it is.
# The run's train.csv.gz, train.log and train.svg and the choice (validation.txt) go to
# docs/results/scaling/train. Output: docs/results/scaling/N<n>_<policy>.json (about 15
# minutes on 2 idle cores besides the training, about 20). swarm-report reads that folder
# (--scaling) for its Scaling section.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
no_train=0
models=models/navigate_shared
out=docs/results/scaling
episodes=1000
while [ $# -gt 0 ]; do
  case "$1" in
    --no-train) no_train=1; shift ;;
    --eval-only) no_train=2; shift ;;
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
run=out/shared
if [ "$no_train" = 0 ]; then
  rm -rf "$run"
  mkdir -p out
  "$bin/swarm-trainer" train --config config/train/navigate_shared.yaml --out "$run" 2>&1 | tee "$run.log"
fi
if [ "$no_train" != 2 ]; then
  [ -f "$run/shared.actor" ] || { swarm_log "error: no finished run in $run (train it: drop --no-train)"; exit 1; }
  val=$run/validation
  mkdir -p "$val" "$out/train"
  for n in 3 6 12 30; do
    case $n in 3) m=navigate_local.yaml ;; 6) m=navigate6_local.yaml ;; *) m=navigate$n.yaml ;; esac
    for policy in oracle noop; do
      "$bin/swarm-trainer" eval --mission "config/missions/$m" --episodes 300 --seed 200000 --policy $policy \
        --shield off --json "$val/N${n}_$policy.json" >/dev/null
    done
    for stage in "$run"/stage*/; do
      k=$(basename "$stage")
      "$bin/swarm-trainer" eval --models "$stage" --mission "config/missions/$m" --episodes 300 --seed 200000 \
        --shield off --json "$val/N${n}_$k.json" >/dev/null
    done
  done
  best=$(python3 - "$val" <<'PY' | tee "$out/train/validation.txt" | awk '/^chosen/ {print $2}'
import json, pathlib, sys
val = pathlib.Path(sys.argv[1])
R = lambda name: json.loads((val / f"{name}.json").read_text())["R"]["mean"]
stages = sorted({p.stem.split("_", 1)[1] for p in val.glob("N3_stage*.json")}, key=lambda s: int(s[5:]))
print("validation: seed 200000, 300 episodes per N; gain = (R - R_noop) / (R_oracle - R_noop)")
scores = {}
for st in stages:
    gains = [(R(f"N{n}_{st}") - R(f"N{n}_noop")) / (R(f"N{n}_oracle") - R(f"N{n}_noop")) for n in (3, 6, 12, 30)]
    scores[st] = sum(gains) / len(gains)
    print(st, " ".join(f"N{n} {g:.3f}" for n, g in zip((3, 6, 12, 30), gains)), f"mean {scores[st]:.3f}")
best = max(stages, key=lambda s: scores[s])
print("chosen", best)
PY
)
  swarm_log "shipping $run/$best/shared.actor (validation: $out/train/validation.txt)"
  mkdir -p "$models"
  cp "$run/$best/shared.actor" "$models/"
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
