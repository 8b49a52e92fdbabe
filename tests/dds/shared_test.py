#!/usr/bin/env python3
"""Loopback DDS tests of one shared actor for any swarm size (issue 19): DIR/shared.actor, a
random one from `swarm-model random --shared`, flies every UAV of navigate_local.yaml (3
UAVs) and navigate12.yaml (12 UAVs, 4 per onboard process), and the shipped trained one
navigate30.yaml (30 UAVs, 10 per process), in lockstep, with every UAV's
checksum required, and the trajectory equals `swarm-trainer eval --models DIR` byte for
byte; a mission observing otherwise is refused naming both observations, by the ground
station before anything flies and by the onboard processes when nobody checked before.
Domains: SWARM_TEST_DOMAIN_BASE + 40 + a slot from the PID + the case's offset (mod 233);
topic prefixes name the case and the PID. Usage: shared_test.py BIN_DIR SOURCE_DIR NAME
"""
import os
import pathlib
import subprocess
import sys

from case_runner import Case, domain_base, random_models  # noqa: E402

BIN, SRC, NAME = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[3]
OFFSETS = {"navigate3": 0, "navigate12": 1, "refused": 2, "navigate30": 3}
DOMAIN = (domain_base() + 40 + (os.getpid() % 23) * 4 + OFFSETS[NAME]) % 233
PREFIX = f"shared_{NAME}_{os.getpid()}"
CASE = Case(NAME, SRC, DOMAIN, PREFIX, f"swarm_shared_{NAME}_")
TMP = CASE.tmp
fail, dds_args, summary = CASE.fail, CASE.dds_args, CASE.summary
MISSIONS = SRC / "config" / "missions"


def shared_actor(mission, folder="shared", seed=7):
    """DIR/shared.actor for `mission` (a mission file observing locally); returns DIR."""
    d = TMP / folder
    d.mkdir(exist_ok=True)
    subprocess.run([str(BIN / "swarm-model"), "random", "--shared", "--mission", str(mission),
                    "--out", str(d / "shared.actor"), "--hidden", "32,32", "--seed", str(seed)],
                   check=True, stdout=subprocess.DEVNULL, timeout=30)
    return d


def checksum(path):
    out = subprocess.run([str(BIN / "swarm-model"), "verify", str(path)], check=True,
                         capture_output=True, text=True, timeout=30).stdout
    return out.split("checksum ")[1].split(")")[0]


def groundstation(mission, extra, timeout, log="gs.log", out="out"):
    p = CASE.spawn([str(BIN / "swarm-groundstation"), "--mission", str(mission), "--out",
                    str(TMP / out)] + extra + dds_args(), log)
    return CASE.finish(p, timeout, log), CASE.text(log)


def observing(mission, neighbours):
    """`mission` with `neighbours` nearest UAVs observed instead of its own count."""
    text = mission.read_text()
    if "neighbours: 5," not in text:
        fail(f"{mission}: no 'neighbours: 5,' in its observation: line")
    path = TMP / f"{mission.stem}_k{neighbours}.yaml"
    path.write_text(text.replace("neighbours: 5,", f"neighbours: {neighbours},"))
    return path


def fly(mission, n, seed, extra, models=None):
    """Flies `mission` with DIR/shared.actor (default: a random one) launched for every UAV
    and required of each; checks that every UAV flew every step with that file and that the
    lockstep trajectory equals swarm-trainer eval's."""
    models = models or shared_actor(mission)
    rc, log = groundstation(mission, ["--seed", str(seed), "--mode", "lockstep", "--launch-onboard",
                                      "--models", str(models), "--require-models", str(models),
                                      "--timeout", "40"] + extra, 120)
    if rc not in (0, 1):
        fail(f"exit status {rc}:\n{log}")
    s = summary()
    steps = s["step_limit"]
    if s["steps"] != steps or s["outcome"] not in ("succeeded", "failed"):
        fail(f"mission not completed: {s['outcome']}, {s['steps']} of {steps} steps")
    if len(s["uavs"]) != n:
        fail(f"{len(s['uavs'])} UAVs in the summary, expected {n}")
    want = checksum(models / "shared.actor")
    for u in s["uavs"]:
        if not u["alive"] or u["failsafe_steps"] or u["missed_deadlines"]:
            fail(f"UAV lost or flown with failsafe: {u}")
        if u["model_checksum"] != want:
            fail(f"UAV {u['uav_id']} flew checksum {u['model_checksum']}, not shared.actor's {want}")
    dump = TMP / "eval"
    ev = subprocess.run([str(BIN / "swarm-trainer"), "eval", "--models", str(models), "--mission",
                         str(mission), "--episodes", "1", "--seed", str(seed), "--dump", str(dump)],
                        capture_output=True, text=True, timeout=120)
    if ev.returncode != 0:
        fail(f"swarm-trainer eval --models {models} failed ({ev.returncode}):\n{ev.stderr}")
    if (dump / "trajectories.csv").read_bytes() != (TMP / "out" / "trajectory.csv").read_bytes():
        fail("the lockstep trajectory differs from swarm-trainer eval's")
    print(f"{n} UAVs flew {steps} steps with one shared actor ({want}), as offline")


def test_navigate3():
    fly(MISSIONS / "navigate_local.yaml", 3, 5, [])


def test_navigate12():
    fly(MISSIONS / "navigate12.yaml", 12, 3, ["--uavs-per-process", "4"])
    if "launched 12 UAVs in 3 swarm-onboard processes" not in CASE.text("gs.log"):
        fail("not packed 4 per process:\n" + CASE.text("gs.log"))


def test_navigate30():
    """The shipped, trained shared actor: 30 UAVs, 10 per process."""
    fly(MISSIONS / "navigate30.yaml", 30, 1, ["--uavs-per-process", "10"], SRC / "models" / "navigate_shared")
    if "launched 30 UAVs in 3 swarm-onboard processes" not in CASE.text("gs.log"):
        fail("not packed 10 per process:\n" + CASE.text("gs.log"))


def test_refused():
    trained = "local neighbours=5 landmarks=6 range=3"
    other = "local neighbours=4 landmarks=6 range=3"
    models = shared_actor(MISSIONS / "navigate_local.yaml")
    k4 = observing(MISSIONS / "navigate_local.yaml", 4)
    # The ground station: before any participant or onboard process.
    for option in (["--launch-onboard", "--models"], ["--require-models"]):
        rc, log = groundstation(k4, option + [str(models)], 30)
        if rc != 2 or trained not in log or other not in log or "launched" in log:
            fail(f"{option[0]}: exit status {rc}, expected 2 naming both observations:\n{log}")
    # A per-N folder of 3 UAVs for navigate12 stays refused.
    per_n = random_models(BIN / "swarm-model", TMP / "per_n", "navigate", [("uav", 18)] * 3, 50)
    rc, log = groundstation(MISSIONS / "navigate12.yaml", ["--launch-onboard", "--models", str(per_n)], 30)
    if rc != 2 or "3 model files (trained for 3 UAVs)" not in log or "has 12 UAVs" not in log:
        fail(f"per-N models at N=12: exit status {rc}:\n{log}")
    # The onboard processes, when the ground station checked nothing: each UAV refuses.
    CASE.spawn([str(BIN / "swarm-onboard"), "--uav", "0-2", "--model", str(models / "shared.actor")]
               + dds_args(), "onboard.log")
    rc, log = groundstation(k4, ["--timeout", "20"], 60, "gs_onboard.log", "out_onboard")
    s = summary("out_onboard")
    if rc != 2 or s["outcome"] != "error":
        fail(f"exit status {rc}, outcome {s['outcome']}: expected the UAVs' refusal:\n{log}")
    refusal = f"{trained}, but the mission observes {other}"
    if refusal not in s["error"]:
        fail(f"the ground station's error does not name both observations: {s['error']!r}")
    # The ground station ends at the first refusal; every UAV of the process refuses.
    for i in range(3):
        line = f"swarm-onboard[{i}]: uav {i}: cannot fly mission {s['mission_id']}: shared model trained observing " \
               + refusal
        if CASE.wait_for_line("onboard.log", line, 15) is None:
            fail(f"UAV {i} did not refuse naming both observations:\n" + CASE.text("onboard.log"))
    print("refused:", s["error"])


def main():
    cases = {"navigate3": test_navigate3, "navigate12": test_navigate12, "refused": test_refused,
             "navigate30": test_navigate30}
    CASE.run(f"shared {NAME} (domain {DOMAIN})", cases[NAME])


if __name__ == "__main__":
    main()
