#!/usr/bin/env python3
"""Loopback DDS tests of reconnaissance missions (docs/missions.md; functional: fresh
processes). `fly`: the shipped config/missions/reconnaissance.yaml with the shipped
navigate actors, lockstep, equal to `swarm-trainer eval` on the same seed (points,
covered_fraction, collisions), with the fractions, their course and the footprints in the
outputs. `lost`: a UAV's onboard process is killed mid-mission; the ground station plans
points for the two still flying (a new revision), clear of the lost UAV. `six`:
config/missions/reconnaissance6.yaml refuses 3-UAV models with a clear error (ground
station and eval) and flies with whatever models/navigate6 holds, equal to eval.
Each test has its own DDS domain (SWARM_TEST_DOMAIN_BASE plus a slot) and topic prefix.
Usage: recon_test.py BIN_DIR SOURCE_DIR TEST_NAME
"""
import csv
import json
import os
import pathlib
import signal
import subprocess
import sys

from case_runner import Case, domain_base  # noqa: E402  (tests/dds/case_runner.py)

BIN, SRC, NAME = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[3]
MODELS = SRC / "models" / "navigate"
MISSION = SRC / "config" / "missions" / "reconnaissance.yaml"
OFFSETS = {"fly": 0, "lost": 1, "six": 2, "shared": 3}
DOMAIN = (domain_base() + (os.getpid() % 10) * 4 + OFFSETS[NAME]) % 233
PREFIX = f"recon_{NAME}_{os.getpid()}"
CASE = Case(f"recon_{NAME}", SRC, DOMAIN, PREFIX, f"swarm_recon_{NAME}_")
TMP = CASE.tmp
fail, dds_args, spawn, wait_for_line = CASE.fail, CASE.dds_args, CASE.spawn, CASE.wait_for_line
finish, summary = CASE.finish, CASE.summary


def offline(mission_file, seed, policy="actor", models=MODELS):
    """`swarm-trainer eval --json` of episode 0 with this seed."""
    out = TMP / f"eval_{policy}.json"
    subprocess.run([str(BIN / "swarm-trainer"), "eval", "--models", str(models), "--mission",
                    str(mission_file), "--episodes", "1", "--seed", str(seed), "--policy", policy,
                    "--json", str(out)], check=True, stdout=subprocess.DEVNULL, timeout=60)
    return json.loads(out.read_text())


def mission_copy(uavs, run_yaml):
    """The shipped file with `uavs` UAVs and its run: section replaced."""
    text = MISSION.read_text().split("\nrun:")[0]
    if "\n  uavs: 3 " not in text:
        fail("the shipped reconnaissance.yaml no longer says uavs: 3")
    text = text.replace("\n  uavs: 3 ", f"\n  uavs: {uavs} ", 1)
    path = TMP / f"recon_{len(list(TMP.glob('recon_*.yaml')))}.yaml"
    path.write_text(text + "\nrun:\n" + run_yaml)
    return path


def same_points(a, b):
    return len(a) == len(b) and all(abs(p[0] - q[0]) < 1e-12 and abs(p[1] - q[1]) < 1e-12
                                    for p, q in zip(a, b))


def test_fly():
    seed = 3
    gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(MISSION), "--out",
                str(TMP / "out"), "--seed", str(seed), "--launch-onboard", "--models",
                str(MODELS), "--timeout", "20"] + dds_args(), "gs.log")
    rc = finish(gs, 90)
    s = summary()
    steps = s["step_limit"]
    if s["mission"] != "reconnaissance" or s["steps"] != steps or steps != 50:
        fail(f"mission not flown to its end: {s['mission']}, {s['steps']} of {steps} steps")
    if rc != (0 if s["success"] else 1):
        fail(f"exit status {rc} does not match outcome {s['outcome']}")
    r = s["reconnaissance"]
    if len(r["plans"]) != 1 or len(r["plans"][0]["points"]) != 3 or s["replaces"]:
        fail(f"expected one plan of 3 points and no replace: {r['plans']}, {s['replaces']}")
    course = s["covered_fraction_course"]
    if len(course) != steps + 1 or any(c is None or not 0 <= c <= 1 for c in course):
        fail(f"covered_fraction_course has {len(course)} entries for {steps} steps: {course}")
    if course[-1] != s["covered_fraction"]:
        fail("covered_fraction is not the course's last entry")
    if not 0.7 < s["planned_fraction"] <= 1.0:
        fail(f"planned_fraction {s['planned_fraction']}")
    # Lockstep over DDS equals the offline rollout of the same seed.
    e = offline(MISSION, seed)
    if not same_points(e["points"], r["plans"][0]["points"]):
        fail(f"points differ: eval {e['points']}, ground station {r['plans'][0]['points']}")
    if e["planned_fraction"] != s["planned_fraction"]:
        fail(f"planned_fraction: eval {e['planned_fraction']}, gs {s['planned_fraction']}")
    if abs(e["covered_fraction"]["mean"] - s["covered_fraction"]) > 1e-12:
        fail(f"covered_fraction: eval {e['covered_fraction']['mean']}, gs {s['covered_fraction']}")
    if e["collisions"]["mean"] != s["collisions"]:
        fail(f"collisions: eval {e['collisions']['mean']}, gs {s['collisions']}")
    # The goal is the coverage: success says whether covered >= 0.95 x planned.
    goal = s["covered_fraction"] >= 0.95 * s["planned_fraction"]
    if s["goal_met"] != goal:
        fail(f"goal_met {s['goal_met']} but covered {s['covered_fraction']}, "
             f"planned {s['planned_fraction']}")
    svg = (TMP / "out" / "trajectory.svg").read_text()
    if "<polygon" not in svg or "planned footprint" not in svg or svg.count('stroke-dasharray="6 4"') != 3:
        fail("trajectory.svg lacks the area or the footprints")
    print(f"planned {s['planned_fraction']:.4f}, covered {s['covered_fraction']:.4f}, "
          f"collisions {s['collisions']}, {s['verdict']}")


def test_lost():
    # Realtime at 20 Hz (2.5 s of flight): the kill lands mid-mission (a lockstep flight can
    # end before the kill), and the loss (liveliness lease 500 ms) is noticed about 10
    # steps later, in time for the others to fly to their new points.
    mf = mission_copy(3, "  seed: 4\n  mode: realtime\n  rate_hz: 20\n  ready_timeout: 20\n")
    gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mf), "--out",
                str(TMP / "out")] + dds_args(), "gs.log")
    victim = None
    for i in range(3):
        p = spawn([str(BIN / "swarm-onboard"), "--uav", str(i), "--model",
                   str(MODELS / f"agent{i}.actor")] + dds_args(), f"onboard{i}.log")
        victim = p if i == 1 else victim
    if not wait_for_line("gs.log", "step 10/50", 40):
        fail("mission did not start:\n" + (TMP / "gs.log").read_text())
    victim.send_signal(signal.SIGKILL)
    finish(gs, 90)
    s = summary()
    if s["steps"] != 50:
        fail(f"mission did not complete: {s['steps']} steps, {s['outcome']}")
    lost = s["uavs"][1]
    if lost["alive"] or lost["lost_at_step"] < 10:
        fail(f"killed UAV not flagged lost: {lost}")
    plans = s["reconnaissance"]["plans"]
    if len(plans) != 2:
        fail(f"expected a second plan after the loss: {plans}")
    p0, p1 = plans
    if p1["uavs"] != [0, 2] or len(p1["points"]) != 2 or len(p1["places"]) != 3:
        fail(f"second plan not for UAVs 0 and 2: {p1}")
    if lost["lost_at_step"] > 40:
        fail(f"loss noticed late, at step {lost['lost_at_step']}")
    if p1["revision"] != 1 or p1["step"] < lost["lost_at_step"] or p1["step"] > lost["lost_at_step"] + 1:
        fail(f"re-plan at step {p1['step']} revision {p1['revision']}, loss at {lost['lost_at_step']}")
    rep = s["replaces"]
    if len(rep) != 1 or rep[0]["revision"] != 1 or rep[0]["step"] != p1["step"] or \
            not same_points(rep[0]["places"], p1["places"]):
        fail(f"the re-plan is not the mission's revision 1: {rep}")
    if same_points(p0["points"][:2], p1["points"]):
        fail("the new points are the old ones")
    # The new points keep clear of the lost UAV (where its trajectory is at the re-plan's
    # step) and of each other, and cover about what a free 2-UAV plan of the same area does.
    sep = 0.45  # reconnaissance.separation of the shipped file
    rows = [r for r in csv.DictReader(open(TMP / "out" / "trajectory.csv"))
            if int(r["step"]) == p1["step"] and r["uav"] == "1"]
    parked = [float(rows[0]["x"]), float(rows[0]["y"])]
    if not same_points([p1["places"][2]], [min(p1["points"], key=lambda q: (q[0] - parked[0]) ** 2 + (q[1] - parked[1]) ** 2)]):
        fail(f"the lost UAV's landmark {p1['places'][2]} is not the new point nearest to it")
    a, b = p1["points"]
    for q in (a, b):
        if ((q[0] - parked[0]) ** 2 + (q[1] - parked[1]) ** 2) ** 0.5 < sep - 1e-12:
            fail(f"new point {q} within {sep} m of the lost UAV at {parked}")
        if not (-1 <= q[0] <= 1 and -1 <= q[1] <= 1):
            fail(f"new point {q} outside the area")
    if ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5 < sep:
        fail(f"new points {a}, {b} closer than {sep} m")
    e2 = offline(mission_copy(2, "  seed: 4\n"), 4, policy="noop")
    if not p1["planned_fraction"] >= 0.9 * e2["planned_fraction"]:
        fail(f"re-planned fraction {p1['planned_fraction']} far below the free 2-UAV plan's "
             f"{e2['planned_fraction']}")
    if not p1["planned_fraction"] < p0["planned_fraction"] or s["planned_fraction"] != p1["planned_fraction"]:
        fail(f"planned_fraction: 3 UAVs {p0['planned_fraction']}, 2 UAVs {p1['planned_fraction']}, "
             f"summary {s['planned_fraction']}")
    log = (TMP / "gs.log").read_text()
    if "re-planned for the UAVs still flying" not in log:
        fail("no re-plan line in the log")
    print(f"UAV 1 lost at step {lost['lost_at_step']}, re-planned at step {p1['step']}: "
          f"planned {p0['planned_fraction']:.4f} -> {p1['planned_fraction']:.4f}, "
          f"covered at the end {s['covered_fraction']:.4f}")


def test_six():
    mf = SRC / "config" / "missions" / "reconnaissance6.yaml"
    want = "has 6 UAVs: use models trained for 6 UAVs"
    gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mf), "--out", str(TMP / "bad"),
                "--launch-onboard", "--models", str(MODELS), "--timeout", "5"] + dds_args(), "gs.log")
    rc = finish(gs, 30)
    if rc != 2 or want not in (TMP / "gs.log").read_text():
        fail(f"3-UAV models for 6 UAVs: exit {rc}, expected 2 and {want!r}:\n" + (TMP / "gs.log").read_text())
    r = subprocess.run([str(BIN / "swarm-trainer"), "eval", "--models", str(MODELS), "--mission", str(mf),
                        "--episodes", "1"], capture_output=True, text=True, timeout=60)
    if r.returncode == 0 or want not in r.stderr:
        fail(f"eval with 3-UAV models for 6 UAVs: exit {r.returncode}, stderr {r.stderr!r}")
    models6 = SRC / "models" / "navigate6"
    seed = 5
    gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mf), "--out", str(TMP / "out"),
                "--seed", str(seed), "--launch-onboard", "--models", str(models6), "--timeout", "30"]
               + dds_args(), "gs.log")
    finish(gs, 120)
    s = summary()
    if s["mission"] != "reconnaissance" or s["steps"] != 50 or len(s["uavs"]) != 6:
        fail(f"6-UAV mission not flown to its end: {s['mission']}, {s['steps']} steps, {len(s['uavs'])} UAVs")
    if any(u["failsafe_steps"] or not u["alive"] for u in s["uavs"]):
        fail(f"a UAV was lost or flown with failsafe: {s['uavs']}")
    plan = s["reconnaissance"]["plans"]
    if len(plan) != 1 or len(plan[0]["points"]) != 6:
        fail(f"expected one plan of 6 points: {plan}")
    e = offline(mf, seed, models=models6)
    if not same_points(e["points"], plan[0]["points"]) or \
            abs(e["covered_fraction"]["mean"] - s["covered_fraction"]) > 1e-12 or \
            e["collisions"]["mean"] != s["collisions"]:
        fail(f"6 UAVs over DDS differ from eval: covered {s['covered_fraction']} vs "
             f"{e['covered_fraction']['mean']}, collisions {s['collisions']} vs {e['collisions']['mean']}")
    print(f"6 UAVs (models/navigate6 as it is): planned {s['planned_fraction']:.4f}, "
          f"covered {s['covered_fraction']:.4f}, collisions {s['collisions']}, as offline")


def test_shared():
    """6 and 12 UAVs, every one flying the shipped shared actor to the planned points
    (no groups, no one-UAV actors: issue 19), each mission equal to swarm-trainer eval."""
    shared = SRC / "models" / "navigate_shared"
    for n, seed in ((6, 3), (12, 4)):
        mf = SRC / "config" / "missions" / f"reconnaissance{n}_shared.yaml"
        out = TMP / f"out{n}"
        gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mf), "--out", str(out), "--seed", str(seed),
                    "--launch-onboard", "--models", str(shared), "--uavs-per-process", "6", "--timeout", "40"]
                   + dds_args(), f"gs{n}.log")
        finish(gs, 150, f"gs{n}.log")
        s = summary(f"out{n}")
        if s["mission"] != "reconnaissance" or len(s["uavs"]) != n or s["steps"] != s["step_limit"]:
            fail(f"{n} UAVs not flown to the end: {s['mission']}, {s['steps']} steps, {len(s['uavs'])} UAVs")
        if any(u["failsafe_steps"] or not u["alive"] for u in s["uavs"]):
            fail(f"a UAV was lost or flown with failsafe: {s['uavs']}")
        e = offline(mf, seed, models=shared)
        if abs(e["covered_fraction"]["mean"] - s["covered_fraction"]) > 1e-12 or \
                e["collisions"]["mean"] != s["collisions"]:
            fail(f"{n} UAVs over DDS differ from eval: covered {s['covered_fraction']} vs "
                 f"{e['covered_fraction']['mean']}, collisions {s['collisions']} vs {e['collisions']['mean']}")
        print(f"{n} UAVs (one shared actor): planned {s['planned_fraction']:.4f}, covered "
              f"{s['covered_fraction']:.4f}, collisions {s['collisions']}, as offline")


if __name__ == "__main__":
    CASE.run(f"recon_{NAME}", {"fly": test_fly, "lost": test_lost, "six": test_six, "shared": test_shared}[NAME])
