#!/usr/bin/env bash
# Measures the collision shield (docs/shield.md) and writes docs/results/shield/: the shipped
# models and the oracle on 1,000 evaluation episodes (seed 100000: the episodes of
# docs/results.md), shield off and on with the shipped missions' settings, a sweep of
# margin x horizon for the shipped models, the swarm-shield benchmark, and tables.md.
# Needs a build (scripts/test.sh or scripts/demo.sh builds one).
#
#   scripts/shield_eval.sh [--episodes N] [--out DIR]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

episodes=1000
seed=100000
out="$SWARM_ROOT/docs/results/shield"
swarm_eval_options "$@"
bin="$SWARM_BUILD/bin"
[ -x "$bin/swarm-trainer" ] && [ -x "$bin/swarm-shield" ] || { swarm_log "error: build first (no $bin/swarm-trainer, swarm-shield)"; exit 1; }
mkdir -p "$out/sweep"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

eval_one() {  # mission policy shield mission_file json
  local args=(eval --models "$SWARM_ROOT/models/$1" --mission "$4" --episodes "$episodes" --seed "$seed" --shield "$3" --json "$5")
  [ "$2" = actor ] || args+=(--policy "$2")
  "$bin/swarm-trainer" "${args[@]}" >/dev/null
}

for mission in navigate roundup; do
  for policy in actor oracle; do
    for shield in off on; do
      eval_one "$mission" "$policy" "$shield" "$SWARM_ROOT/config/missions/$mission.yaml" "$out/${mission}_${policy}_shield_${shield}.json"
    done
  done
  swarm_log "$mission: shipped models and oracle, shield off and on"
  # The sweep: the shipped mission file with another margin and horizon.
  for margin in 0.05 0.1 0.15; do
    for horizon in 4 6 8; do
      f="$tmp/${mission}_m${margin}_h${horizon}.yaml"
      sed -e "s/^  margin: .*/  margin: $margin/" -e "s/^  horizon: .*/  horizon: $horizon/" \
        "$SWARM_ROOT/config/missions/$mission.yaml" >"$f"
      eval_one "$mission" actor on "$f" "$out/sweep/${mission}_m${margin}_h${horizon}.json"
    done
  done
  swarm_log "$mission: margin x horizon sweep"
done
"$bin/swarm-shield" bench >"$out/bench.txt"
swarm_log "benchmark: $out/bench.txt"

python3 - "$out" "$episodes" "$seed" <<'PY'
import glob, json, os, sys
out, episodes, seed = sys.argv[1], sys.argv[2], sys.argv[3]
def load(p): return json.load(open(p))
def m(j, k): return j[k]["mean"]
head = ("| mission | policy | shield | R | collisions | spawn overlaps | avoidable | obstacle contacts "
        "| spawn obstacle overlaps | avoidable contacts | avoidable total | beyond spawn contact (total) | beyond spawn floor (total) "
        "| captures | interventions | goal + safe |")
lines = [f"# Collision shield figures\n\nWritten by `scripts/shield_eval.sh` ({episodes} episodes, "
         f"seed {seed}, the shipped models in models/ and the scripted oracle; per episode). "
         "Avoidable = collisions minus the pairs that overlapped at spawn; beyond spawn contact = "
         "collisions minus every step of the spawn pairs' first contact; beyond spawn floor = collisions minus the fewest steps those pairs must overlap (world::spawn_floor; internal + obstacle).\n",
         head, "|" + "---|" * (head.count("|") - 1)]
for mission in ("navigate", "roundup"):
    for policy in ("actor", "oracle"):
        for shield in ("off", "on"):
            j = load(f"{out}/{mission}_{policy}_shield_{shield}.json")
            tot = m(j, "avoidable_collisions") + m(j, "avoidable_obstacle_contacts")
            beyond = m(j, "collisions_beyond_spawn_contact") + m(j, "obstacle_contacts_beyond_spawn_contact")
            floor = m(j, "collisions_beyond_floor") + m(j, "obstacle_contacts_beyond_floor")
            lines.append(f"| {mission} | {'shipped models' if policy == 'actor' else 'oracle'} | {shield} "
                         f"| {m(j,'R'):.2f} | {m(j,'collisions'):.3f} | {m(j,'spawn_overlaps'):.3f} "
                         f"| {m(j,'avoidable_collisions'):.3f} | {m(j,'obstacle_contacts'):.3f} "
                         f"| {m(j,'spawn_obstacle_overlaps'):.3f} | {m(j,'avoidable_obstacle_contacts'):.3f} "
                         f"| {tot:.3f} | {beyond:.3f} | {floor:.3f} | {m(j,'captures'):.3f} | {m(j,'shield_interventions'):.2f} "
                         f"| {j['safe_success_rate']:.3f} |")
lines.append("\n## Sweep (shipped models, shield on)\n")
lines.append("| mission | margin m | horizon | R | avoidable total | beyond spawn contact (total) | beyond spawn floor (total) | captures | interventions |")
lines.append("|---|---|---|---|---|---|---|---|---|")
for mission in ("navigate", "roundup"):
    for margin in ("0.05", "0.1", "0.15"):
        for horizon in ("4", "6", "8"):
            j = load(f"{out}/sweep/{mission}_m{margin}_h{horizon}.json")
            tot = m(j, "avoidable_collisions") + m(j, "avoidable_obstacle_contacts")
            beyond = m(j, "collisions_beyond_spawn_contact") + m(j, "obstacle_contacts_beyond_spawn_contact")
            floor = m(j, "collisions_beyond_floor") + m(j, "obstacle_contacts_beyond_floor")
            lines.append(f"| {mission} | {margin} | {horizon} | {m(j,'R'):.2f} | {tot:.3f} | {beyond:.3f} | {floor:.3f} "
                         f"| {m(j,'captures'):.3f} | {m(j,'shield_interventions'):.2f} |")
lines.append("\n## Benchmark (`swarm-shield bench`)\n\n```\n" + open(f"{out}/bench.txt").read() + "```\n")
open(f"{out}/tables.md", "w").write("\n".join(lines) + "\n")
PY
swarm_log "tables: $out/tables.md"
