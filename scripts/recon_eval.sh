#!/usr/bin/env bash
# Measures reconnaissance (docs/missions.md) and writes docs/results/recon/: the planned and
# covered fractions of config/missions/reconnaissance.yaml (3 UAVs) with the shipped
# navigate actors (shield on as shipped, and off, and with UAV 1 lost at step 10 or 20 and
# the others re-planned), and of reconnaissance6.yaml (6 UAVs)
# with models/navigate6 when it is there, of reconnaissance6_groups.yaml (6 UAVs in two
# groups of three with the 3-UAV actors) and of reconnaissance6_assigned.yaml (6 UAVs in
# groups of one with the 1-UAV actor of models/navigate1); the 6-UAV missions also with MPE's
# independent spawns (--spawn-separation 0), each beside the oracle and random policies, on
# held-out episodes (seed 200000; the shield margin was chosen on seed 100000), then
# tables.md. Needs a build (scripts/test.sh or scripts/demo.sh builds one).
#
#   scripts/recon_eval.sh [--episodes N] [--out DIR]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

episodes=1000
seed=200000
out="$SWARM_ROOT/docs/results/recon"
swarm_eval_options "$@"
bin="$SWARM_BUILD/bin"
[ -x "$bin/swarm-trainer" ] || { swarm_log "error: build first (no $bin/swarm-trainer)"; exit 1; }
mkdir -p "$out"

run() {  # name mission_file extra-args...
  local name=$1 file=$2
  shift 2
  "$bin/swarm-trainer" eval --mission "$SWARM_ROOT/config/missions/$file" --episodes "$episodes" \
    --seed "$seed" --json "$out/$name.json" "$@" > "$out/$name.txt"
  swarm_log "$name: $(grep -E 'covered / planned' "$out/$name.txt" | tr -s ' ')"
}

run recon3_actor reconnaissance.yaml --models "$SWARM_ROOT/models/navigate"
run recon3_actor_shield_off reconnaissance.yaml --models "$SWARM_ROOT/models/navigate" --shield off
# A UAV lost at step 10 and at step 20: the others fly a re-plan (docs/missions.md).
run recon3_actor_lose1at10 reconnaissance.yaml --models "$SWARM_ROOT/models/navigate" --lose 1@10
run recon3_actor_lose1at20 reconnaissance.yaml --models "$SWARM_ROOT/models/navigate" --lose 1@20
run recon3_oracle reconnaissance.yaml --policy oracle
run recon3_random reconnaissance.yaml --policy random
if [ -f "$SWARM_ROOT/models/navigate6/agent0.actor" ]; then
  run recon6_actor reconnaissance6.yaml --models "$SWARM_ROOT/models/navigate6"
else
  rm -f "$out/recon6_actor.json" "$out/recon6_actor.txt"
  swarm_log "no models/navigate6: 6 UAVs with the oracle and random policies only"
fi
# Six UAVs in two groups of three (world.group_size: 3), flown by the 3-UAV navigate actors.
run recon6_groups_actor reconnaissance6_groups.yaml --models "$SWARM_ROOT/models/navigate"
run recon6_groups_actor_shield_off reconnaissance6_groups.yaml --models "$SWARM_ROOT/models/navigate" --shield off
run recon6_groups_actor_lose1at10 reconnaissance6_groups.yaml --models "$SWARM_ROOT/models/navigate" --lose 1@10
run recon6_groups_actor_lose1at20 reconnaissance6_groups.yaml --models "$SWARM_ROOT/models/navigate" --lose 1@20
run recon6_groups_actor_mpe_spawns reconnaissance6_groups.yaml --models "$SWARM_ROOT/models/navigate" --spawn-separation 0
# Six UAVs in groups of one: each flies the 1-UAV actor to the point the matching gave it;
# first that actor on its own 1-UAV navigate world (the seed of docs/results.md), and the oracle.
for pol in actor oracle; do
  "$bin/swarm-trainer" eval --models "$SWARM_ROOT/models/navigate1" --policy $pol --episodes "$episodes" \
    --seed 100000 > "$out/navigate1_$pol.txt"
done
swarm_log "navigate1: $(grep -E 'R \(literature' "$out/navigate1_actor.txt" | tr -s ' '), oracle $(grep -E 'R \(literature' "$out/navigate1_oracle.txt" | tr -s ' ')"
run recon6_assigned_actor reconnaissance6_assigned.yaml --models "$SWARM_ROOT/models/navigate1"
run recon6_assigned_actor_shield_off reconnaissance6_assigned.yaml --models "$SWARM_ROOT/models/navigate1" --shield off
run recon6_assigned_actor_mpe_spawns reconnaissance6_assigned.yaml --models "$SWARM_ROOT/models/navigate1" --spawn-separation 0
run recon6_assigned_actor_lose1at10 reconnaissance6_assigned.yaml --models "$SWARM_ROOT/models/navigate1" --lose 1@10
run recon6_assigned_actor_lose1at20 reconnaissance6_assigned.yaml --models "$SWARM_ROOT/models/navigate1" --lose 1@20
run recon6_oracle reconnaissance6.yaml --policy oracle
run recon6_oracle_mpe_spawns reconnaissance6.yaml --policy oracle --spawn-separation 0
run recon6_random reconnaissance6.yaml --policy random

python3 - "$out" "$episodes" "$seed" <<'PY'
import json, pathlib, sys
out, episodes, seed = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3]
rows = []
for f in sorted(out.glob("recon*.json")):
    j = json.loads(f.read_text())
    c, r = j["covered_fraction"], j["covered_over_planned"]
    lost = f", UAV {j['lost_uav']} lost at step {j['lost_at_step']}" if "lost_uav" in j else ""
    planned = (f"{j['replanned_fraction']['mean']:.4f} (re-planned; {j['planned_fraction']:.4f} for all)"
               if lost else f"{j['planned_fraction']:.4f}")
    groups = f" in groups of {j['group_size']}" if "group_size" in j else ""
    if j["uavs"] > 3:  # the 6-UAV missions: pads 0.45 m apart, or MPE's independent spawns
        groups += f", spawned {j['spawn_separation']} m apart" if "spawn_separation" in j else ", MPE spawns"
    sh = j["shield"]
    shield = ("on" + (" (crowd)" if sh.get("crowd") else " (contacts)" if sh.get("contacts") else "")
              if sh["enabled"] else "off")
    rows.append(f"| {f.stem} | {j['uavs']}{groups}{lost} | {j['policy']} | {shield} "
                f"| {planned} | {c['mean']:.4f} ± {c['ci95']:.4f} (min {c['min']:.4f}) "
                f"| {r['mean']:.4f} (min {r['min']:.4f}) | {j['goal_rate']:.3f} "
                f"| {j['collisions_beyond_floor']['mean']:.3f} | {j['collision_free_rate']:.3f} "
                f"| {j['collisions_beyond_crowd_floor']['mean']:.3f} | {j['beyond_crowd_floor_free_rate']:.3f} |")
text = (f"# Reconnaissance results ({episodes} episodes, seed {seed}; scripts/recon_eval.sh)\n\n"
        "| run | UAVs | policy | shield | planned_fraction | covered_fraction at the end | "
        "covered / planned | episodes with covered >= 0.95 x planned | collisions beyond the "
        "spawn floor / episode | episodes without them | collisions beyond the crowd floor / episode | "
        "episodes without them |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n"
        + "\n".join(rows) + "\n")
(out / "tables.md").write_text(text)
print(text)
PY
