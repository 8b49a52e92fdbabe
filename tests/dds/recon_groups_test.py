#!/usr/bin/env python3
"""Loopback DDS tests of reconnaissance in groups of three (docs/missions.md, docs/world.md
"Navigate and reconnaissance in groups"; functional: fresh processes). `fly`:
config/missions/reconnaissance6_groups.yaml (6 UAVs, two groups) refuses 6-UAV models (ground
station and --require-models), then flies lockstep with the shipped 3-UAV navigate actors and
--require-models, equal to `swarm-trainer eval` on the same seed, in the groups this test
computes itself from the reset state (least-distance matching, compact triples). `lost`: an
onboard process is killed mid-flight; the others fly a re-plan in the same groups (members
kept, landmarks matched again) to the end of the mission. `assigned`:
config/missions/reconnaissance6_assigned.yaml (groups of one, UAVs spawned 0.45 m apart)
refuses the 3-UAV actors, then flies lockstep with models/navigate1, each UAV on the point of
the least-distance matching, equal to `swarm-trainer eval`, with no collision.
Each test has its own DDS domain (SWARM_TEST_DOMAIN_BASE plus a slot) and topic prefix.
Usage: recon_groups_test.py BIN_DIR SOURCE_DIR TEST_NAME
"""
import csv
import itertools
import json
import math
import os
import pathlib
import signal
import subprocess
import sys

from case_runner import Case, domain_base  # noqa: E402  (tests/dds/case_runner.py)

BIN, SRC, NAME = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[3]
MODELS = SRC / "models" / "navigate"
MISSION = SRC / "config" / "missions" / "reconnaissance6_groups.yaml"
OFFSETS = {"fly": 0, "lost": 1, "assigned": 20}
DOMAIN = (domain_base() + 30 + (os.getpid() % 10) * 2 + OFFSETS[NAME]) % 233
PREFIX = f"recon_groups_{NAME}_{os.getpid()}"
CASE = Case(f"recon_groups_{NAME}", SRC, DOMAIN, PREFIX, f"swarm_recon_groups_{NAME}_")
TMP = CASE.tmp
fail, dds_args, spawn, wait_for_line = CASE.fail, CASE.dds_args, CASE.spawn, CASE.wait_for_line
finish, summary = CASE.finish, CASE.summary


def dist(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1])


def expected_groups(uavs, points):
    """The assignment of docs/world.md by brute force: the least-distance matching (ties:
    the first permutation), then the partition of the points into triples with the least
    within-triple sum; each UAV in its point's triple."""
    n = len(uavs)
    match = min(itertools.permutations(range(n)),
                key=lambda perm: sum(dist(uavs[i], points[perm[i]]) for i in range(n)))
    best, best_cost = None, math.inf
    for rest in itertools.combinations(range(1, n), 2):  # 6 points: the triple of point 0
        a = (0,) + rest
        b = tuple(x for x in range(n) if x not in a)
        cost = sum(dist(points[i], points[j]) for t in (a, b) for i, j in itertools.combinations(t, 2))
        if cost < best_cost - 1e-12:
            best, best_cost = (a, b), cost
    groups = []
    for triple in best:
        groups.append({"uavs": [i for i in range(n) if match[i] in triple], "landmarks": list(triple)})
    return groups


def offline(seed, models=MODELS, mission=MISSION):
    out = TMP / "eval.json"
    subprocess.run([str(BIN / "swarm-trainer"), "eval", "--models", str(models), "--mission", str(mission),
                    "--episodes", "1", "--seed", str(seed), "--json", str(out)],
                   check=True, stdout=subprocess.DEVNULL, timeout=60)
    return json.loads(out.read_text())


def reset_positions():
    rows = [r for r in csv.DictReader(open(TMP / "out" / "trajectory.csv")) if r["step"] == "0"]
    return [(float(r["x"]), float(r["y"])) for r in sorted(rows, key=lambda r: int(r["uav"]))]


def test_fly():
    want = "flies 6 UAVs in groups of 3; each group has 3 UAVs: use models trained for 3 UAVs"
    models6 = SRC / "models" / "navigate6"
    for extra in (["--launch-onboard", "--models", str(models6)], ["--require-models", str(models6)]):
        gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(MISSION), "--out", str(TMP / "bad"),
                    "--timeout", "5"] + extra + dds_args(), "bad.log")
        rc = finish(gs, 30, "bad.log")
        if rc != 2 or want not in CASE.text("bad.log"):
            fail(f"6-UAV models for groups of 3 ({extra[0]}): exit {rc}, expected 2 and {want!r}:\n"
                 + CASE.text("bad.log"))
    seed = 6
    gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(MISSION), "--out", str(TMP / "out"),
                "--seed", str(seed), "--launch-onboard", "--models", str(MODELS), "--require-models",
                str(MODELS), "--timeout", "30"] + dds_args(), "gs.log")
    rc = finish(gs, 120)
    s = summary()
    if s["mission"] != "reconnaissance" or s["steps"] != 50 or len(s["uavs"]) != 6:
        fail(f"mission not flown to its end: {s['mission']}, {s['steps']} steps, {len(s['uavs'])} UAVs")
    if rc != (0 if s["success"] else 1):
        fail(f"exit status {rc} does not match outcome {s['outcome']}")
    if any(u["failsafe_steps"] or not u["alive"] for u in s["uavs"]):
        fail(f"a UAV was lost or flown with failsafe: {s['uavs']}")
    plan = s["reconnaissance"]["plans"]
    if len(plan) != 1 or len(plan[0]["points"]) != 6 or s["replaces"]:
        fail(f"expected one plan of 6 points and no replace: {plan}, {s['replaces']}")
    groups = expected_groups(reset_positions(), plan[0]["points"])
    if s.get("groups") != groups:
        fail(f"groups {s.get('groups')}, expected {groups}")
    e = offline(seed)
    if e.get("group_size") != 3 or len(e["points"]) != 6 or \
            any(abs(p[0] - q[0]) > 1e-12 or abs(p[1] - q[1]) > 1e-12 for p, q in zip(e["points"], plan[0]["points"])):
        fail(f"eval flew other points or no groups: {e.get('group_size')}, {e['points']}")
    if abs(e["covered_fraction"]["mean"] - s["covered_fraction"]) > 1e-12 or \
            e["collisions"]["mean"] != s["collisions"]:
        fail(f"over DDS differs from eval: covered {s['covered_fraction']} vs {e['covered_fraction']['mean']}, "
             f"collisions {s['collisions']} vs {e['collisions']['mean']}")
    if not s["covered_fraction"] >= 0.9 * s["planned_fraction"]:
        fail(f"the 3-UAV actors in groups covered {s['covered_fraction']} of {s['planned_fraction']} planned")
    print(f"6 UAVs in groups {[g['uavs'] for g in groups]}: planned {s['planned_fraction']:.4f}, "
          f"covered {s['covered_fraction']:.4f}, collisions {s['collisions']}, as offline")


def test_lost():
    # Realtime at 20 Hz: the kill lands mid-mission and the loss is noticed in flight.
    text = MISSION.read_text().split("\nrun:")[0]
    mf = TMP / "recon6_groups_rt.yaml"
    mf.write_text(text + "\nrun:\n  seed: 4\n  mode: realtime\n  rate_hz: 20\n  ready_timeout: 30\n")
    gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mf), "--out", str(TMP / "out")] + dds_args(),
               "gs.log")
    # The ground station gives UAV i its group slot's model; this test starts the onboard
    # processes itself, so it computes the slots from the groups after the start.
    procs = {}
    if not wait_for_line("gs.log", "swarm-groundstation: groups: ", 30):
        fail("ground station did not print its groups:\n" + CASE.text("gs.log"))
    slots = groups_slots_from_log()
    for i in range(6):
        procs[i] = spawn([str(BIN / "swarm-onboard"), "--uav", str(i), "--model",
                          str(MODELS / f"agent{slots[i]}.actor")] + dds_args(), f"onboard{i}.log")
    victim = procs[1]
    if not wait_for_line("gs.log", "step 10/50", 60):
        fail("mission did not start:\n" + CASE.text("gs.log"))
    victim.send_signal(signal.SIGKILL)
    finish(gs, 90)
    s = summary()
    if s["steps"] != 50:
        fail(f"mission did not complete: {s['steps']} steps, {s['outcome']}")
    lost = s["uavs"][1]
    if lost["alive"] or lost["lost_at_step"] < 10:
        fail(f"killed UAV not flagged lost: {lost}")
    plans = s["reconnaissance"]["plans"]
    if len(plans) != 2 or plans[1]["uavs"] != [0, 2, 3, 4, 5] or len(plans[1]["places"]) != 6:
        fail(f"expected a second plan for UAVs 0, 2-5: {plans}")
    first = expected_groups(reset_positions(), plans[0]["points"])
    g = s["groups"]
    if [x["uavs"] for x in g] != [x["uavs"] for x in first]:
        fail(f"the groups changed members at the re-plan: {g}, at the start {first}")
    if sorted(l for x in g for l in x["landmarks"]) != list(range(6)):
        fail(f"the landmarks of the groups after the re-plan are no partition: {g}")
    for i in range(6):
        if i != 1 and "refus" in CASE.text(f"onboard{i}.log").lower():
            fail(f"UAV {i} refused a revision:\n" + CASE.text(f"onboard{i}.log"))
    print(f"UAV 1 lost at step {lost['lost_at_step']}, re-planned at step {plans[1]['step']} in groups "
          f"{[x['uavs'] for x in g]}: covered {s['covered_fraction']:.4f} of {s['planned_fraction']:.4f}")


def test_assigned():
    mission = SRC / "config" / "missions" / "reconnaissance6_assigned.yaml"
    models = SRC / "models" / "navigate1"
    want = "flies 6 UAVs in groups of 1; each group has 1 UAVs: use models trained for 1 UAVs"
    gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mission), "--out", str(TMP / "bad"),
                "--timeout", "5", "--launch-onboard", "--models", str(MODELS)] + dds_args(), "bad.log")
    rc = finish(gs, 30, "bad.log")
    if rc != 2 or want not in CASE.text("bad.log"):
        fail(f"3-UAV models for groups of 1: exit {rc}, expected 2 and {want!r}:\n" + CASE.text("bad.log"))
    seed = 3
    gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mission), "--out", str(TMP / "out"),
                "--seed", str(seed), "--launch-onboard", "--models", str(models), "--timeout", "30"] + dds_args(),
               "gs.log")
    rc = finish(gs, 120)
    s = summary()
    if s["mission"] != "reconnaissance" or s["steps"] != 50 or len(s["uavs"]) != 6 or rc != 0 or not s["success"]:
        fail(f"mission not flown to success: exit {rc}, {s['outcome']}, {s['steps']} steps, {s.get('verdict')}")
    start = reset_positions()
    closest = min(dist(a, b) for a, b in itertools.combinations(start, 2))
    if closest < 0.45:
        fail(f"two UAVs spawned {closest:.3f} m apart, the mission keeps 0.45 m")
    points = s["reconnaissance"]["plans"][0]["points"]
    n = len(start)
    match = min(itertools.permutations(range(n)),
                key=lambda perm: sum(dist(start[i], points[perm[i]]) for i in range(n)))
    want_groups = [{"uavs": [match.index(l)], "landmarks": [l]} for l in range(n)]
    if s.get("groups") != want_groups:
        fail(f"groups {s.get('groups')}, expected the least-distance matching {want_groups}")
    e = offline(seed, models, mission)
    if e.get("group_size") != 1 or e.get("spawn_separation") != 0.45:
        fail(f"eval flew no groups of one or other spawns: {e.get('group_size')}, {e.get('spawn_separation')}")
    if abs(e["covered_fraction"]["mean"] - s["covered_fraction"]) > 1e-12 or e["collisions"]["mean"] != s["collisions"]:
        fail(f"over DDS differs from eval: covered {s['covered_fraction']} vs {e['covered_fraction']['mean']}, "
             f"collisions {s['collisions']} vs {e['collisions']['mean']}")
    if s["collisions"] != 0 or not s["covered_fraction"] >= 0.95 * s["planned_fraction"]:
        fail(f"covered {s['covered_fraction']} of {s['planned_fraction']} planned, {s['collisions']} collisions")
    print(f"6 UAVs each on its matched point {match}: planned {s['planned_fraction']:.4f}, covered "
          f"{s['covered_fraction']:.4f}, no collision, as offline")


def groups_slots_from_log():
    line = [ln for ln in CASE.text("gs.log").splitlines() if "groups: " in ln]
    if not line:
        fail("the ground station did not print its groups:\n" + CASE.text("gs.log"))
    slots = {}
    for grp in line[-1].split("groups: ", 1)[1].split(" (UAV slot")[0].split(";"):
        members = grp.split("uavs", 1)[1].split("landmarks")[0]
        for slot, uav in enumerate(int(x) for x in members.replace(",", " ").split()):
            slots[uav] = slot
    if sorted(slots) != list(range(6)):
        fail(f"groups line unreadable: {line[-1]}")
    return slots


if __name__ == "__main__":
    CASE.run(f"recon_groups_{NAME}", {"fly": test_fly, "lost": test_lost, "assigned": test_assigned}[NAME])
