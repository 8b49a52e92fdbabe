#!/usr/bin/env python3
"""Loopback DDS tests of swarm-onboard and swarm-groundstation (functional: fresh processes).

Each test gets its own DDS domain (SWARM_TEST_DOMAIN_BASE, default 0, plus a slot from the
PID and a per-test offset; set the base to keep the tests off domains in use) and its own topic
prefix, generates small random-weight models with `swarm-model random` (valid files with
the right dims; no dependence on shipped models), and bounds every wait with a timeout.
Usage: loopback_test.py BIN_DIR SOURCE_DIR TEST_NAME
"""
import csv
import json
import os
import pathlib
import re
import signal
import subprocess
import sys
import time

from case_runner import Case, domain_base, random_models  # noqa: E402  (tests/dds/case_runner.py)

BIN, SRC, NAME = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[3]
OFFSETS = {"navigate3": 0, "roundup4": 1, "late_onboard": 2, "killed_onboard": 3,
           "corrupt_model": 4, "bad_actions": 5, "replace": 6, "interrupt": 7,
           "bad_mission": 8, "ctl_answers": 9, "no_onboard": 10,  # browser_map_test.py: 11
           "two_targets": 12, "two_targets_trained": 13, "bad_out": 14, "second_gs": 15, "settings": 16}
DOMAIN = (domain_base() + (os.getpid() % 17) * 13 + OFFSETS[NAME]) % 233  # distinct per PID
PREFIX = f"loopback_{NAME}_{os.getpid()}"
CASE = Case(NAME, SRC, DOMAIN, PREFIX, f"swarm_{NAME}_")
TMP = CASE.tmp
fail, dds_args, spawn, wait_for_line = CASE.fail, CASE.dds_args, CASE.spawn, CASE.wait_for_line
finish, summary = CASE.finish, CASE.summary
# roundup_2targets, --target flee: a seed whose episode strikes a target at step 4 and the
# other, after the reassignment, at step 37 (swarm-trainer eval --episodes 1 --seed 4).
TWO_TARGETS_SEED = 4


def make_models(mission):
    if mission == "navigate":
        spec = [("uav", 18)] * 3
    else:
        spec = [("pursuer", 16)] * 3 + [("target", 14)]
    return random_models(BIN / "swarm-model", TMP / "models", mission, spec, 100)


def groundstation(mission_file, extra, log="gs.log"):
    return spawn([str(BIN / "swarm-groundstation"), "--mission", str(mission_file),
                  "--out", str(TMP / "out")] + extra + dds_args(), log)


def onboard(uav, models, log=None):
    return spawn([str(BIN / "swarm-onboard"), "--uav", str(uav), "--model",
                  str(models / f"agent{uav}.actor")] + dds_args(), log or f"onboard{uav}.log")


def offline_matches(mission_file, models, seed, shield=None, eval_extra=()):
    """The lockstep trajectory equals `swarm-trainer eval --dump` byte for byte (with the
    same shield setting: the mission file's, or --shield on|off)."""
    dump = TMP / "eval"
    extra = ["--shield", shield] if shield else []
    subprocess.run([str(BIN / "swarm-trainer"), "eval", "--models", str(models), "--mission",
                    str(mission_file), "--episodes", "1", "--seed", str(seed), "--dump", str(dump),
                    "--json", str(TMP / "eval.json")] + extra + list(eval_extra),
                   check=True, stdout=subprocess.DEVNULL, timeout=60)
    offline = (dump / "trajectories.csv").read_bytes()
    online = (TMP / "out" / "trajectory.csv").read_bytes()
    if offline != online:
        fail("trajectory over DDS differs from the offline rollout")
    # The shield changed the same actions on board as offline.
    interventions = json.loads((TMP / "eval.json").read_text())["shield_interventions"]["mean"]
    if summary()["shield_interventions"] != interventions:
        fail(f"shield interventions: {summary()['shield_interventions']} over DDS, "
             f"{interventions} offline")


def mission_copy(name, run_yaml):
    """The shipped mission file with its run: section replaced by `run_yaml`."""
    text = (SRC / "config" / "missions" / f"{name}.yaml").read_text()
    text = text.split("\nrun:")[0].rsplit("\n# `run:`", 1)[0]
    path = TMP / f"{name}.yaml"
    path.write_text(text + "\nrun:\n" + run_yaml)
    return path


def check_completed(s, steps):
    if s["outcome"] not in ("succeeded", "failed") or s["steps"] != steps:
        fail(f"mission did not complete: outcome {s['outcome']}, steps {s['steps']}")


def test_full(mission, seed):
    """The shipped mission (collision shield on), then navigate again with --shield off."""
    models = make_models(mission)
    mf = SRC / "config" / "missions" / f"{mission}.yaml"
    for shield in [None] + (["off"] if mission == "navigate" else []):
        gs = groundstation(mf, ["--seed", str(seed), "--launch-onboard", "--models", str(models),
                                "--timeout", "20"] + (["--shield", shield] if shield else []))
        rc = finish(gs, 60)
        s = summary()
        check_completed(s, 25)
        if rc != (0 if s["success"] else 1):
            fail(f"exit status {rc} does not match outcome {s['outcome']}")
        if s["success"] and (s["collisions"] or s["obstacle_contacts"]):
            fail(f"succeeded with {s['collisions']} collisions: {s['verdict']}")
        if any(not u["alive"] or u["failsafe_steps"] or u["missed_deadlines"] for u in s["uavs"]):
            fail(f"a UAV was lost or flown with failsafe: {s['uavs']}")
        if len(s["uavs"]) != (3 if mission == "navigate" else 4):
            fail("wrong number of UAVs")
        if s["shield"]["enabled"] != (shield is None):
            fail(f"shield setting not applied: {s['shield']}")
        # The random-weight actors fly into each other: with the shield on it must act.
        if shield is None and s["shield_interventions"] == 0:
            fail("the shield never changed an action; the shield-on equality is not tested")
        offline_matches(mf, models, seed, shield)


def test_late_onboard():
    """A UAV that starts after the mission went out gets it from the mission topic's
    history (transient local: the last sample tells a late joiner everything) and flies
    every step of it with its actor, like the UAVs that were there from the start."""
    models = make_models("navigate")
    mf = SRC / "config" / "missions" / "navigate.yaml"
    gs = groundstation(mf, ["--seed", "4", "--timeout", "20"])
    onboard(0, models)
    onboard(1, models)
    if not wait_for_line("gs.log", "(id ", 20):
        fail("the ground station did not start the mission")
    mission_id = (TMP / "gs.log").read_text().split("(id ")[1].split(")")[0]
    accepted = f"mission {mission_id} accepted"
    # The mission is out once UAV 0 accepted it; UAV 2 starts only then.
    if not wait_for_line("onboard0.log", accepted, 20):
        fail(f"UAV 0 never accepted mission {mission_id}")
    late = onboard(2, models)
    finish(gs, 40)
    if not wait_for_line("onboard2.log", accepted, 1):
        fail(f"the late UAV did not get mission {mission_id}:\n" +
             (TMP / "onboard2.log").read_text())
    s = summary()
    check_completed(s, 25)
    u = s["uavs"][2]
    if not u["alive"] or u["failsafe_steps"] or u["missed_deadlines"] or u["rejected_actions"]:
        fail(f"the late UAV did not fly every step with its actor: {u}")
    if late.poll() is not None and late.returncode != 0:
        fail(f"the late UAV exited with status {late.returncode}")
    offline_matches(mf, models, 4)


def test_killed_onboard():
    models = make_models("navigate")
    # Realtime, 20 Hz, 60 steps (3 s): the kill lands mid-mission.
    mf = mission_copy("navigate", "  mode: realtime\n  rate_hz: 20\n  steps: 60\n")
    gs = groundstation(mf, ["--seed", "5", "--timeout", "20"])
    victim = None
    for i in range(3):
        p = onboard(i, models)
        victim = p if i == 1 else victim
    if not wait_for_line("gs.log", "step 12/60", 30):
        fail("mission did not start")
    victim.send_signal(signal.SIGKILL)
    t_kill = time.monotonic()
    finish(gs, 30)
    s = summary()
    check_completed(s, 60)
    u = s["uavs"][1]
    if u["alive"] or u["lost_at_step"] < 12 or u["failsafe_steps"] < 10:
        fail(f"killed UAV not flagged/flown with failsafe: {u}")
    # Liveliness lease 500 ms: detected within about a second (20 steps at 20 Hz).
    if u["lost_at_step"] > 12 + 25:
        fail(f"loss detected late, at step {u['lost_at_step']}")
    if not s["uavs"][0]["alive"] or not s["uavs"][2]["alive"]:
        fail("a live UAV was flagged")
    print(f"killed UAV 1 detected at step {u['lost_at_step']} (kill near step 12), "
          f"mission ended {time.monotonic() - t_kill:.2f} s after the kill")


def test_corrupt_model():
    models = make_models("navigate")
    bad = models / "agent1.actor"
    data = bytearray(bad.read_bytes())
    data[len(data) // 2] ^= 0xFF  # one flipped byte: the checksum must catch it
    bad.write_bytes(bytes(data))
    mf = SRC / "config" / "missions" / "navigate.yaml"
    gs = groundstation(mf, ["--launch-onboard", "--models", str(models), "--timeout", "15"])
    rc = finish(gs, 40)
    log = (TMP / "gs.log").read_text()
    if rc != 2:
        fail(f"exit status {rc}, expected 2")
    if "uav 1" not in log or "error" not in log:
        fail("the ground station did not name UAV 1:\n" + log)
    print([l for l in log.splitlines() if "error" in l])


def test_bad_actions():
    models = make_models("navigate")
    mf = SRC / "config" / "missions" / "navigate.yaml"
    gs = groundstation(mf, ["--seed", "6", "--timeout", "20"])
    onboard(0, models)
    onboard(1, models)
    spawn([str(BIN / "loopback_fault_uav"), "--uav", "2"] + dds_args(), "fault.log")
    finish(gs, 40)
    s = summary()
    check_completed(s, 25)
    u = s["uavs"][2]
    if u["rejected_actions"] < 25 or u["failsafe_steps"] < 25:
        fail(f"invalid actions not rejected/flown with failsafe: {u}")
    if s["rejected_unknown"] < 12:
        fail(f"unknown-id actions not counted: {s['rejected_unknown']}")
    with open(TMP / "out" / "trajectory.csv") as f:
        for row in csv.DictReader(f):
            if row["uav"] == "2" and (float(row["ax"]) != 0.0 or float(row["ay"]) != 0.0):
                fail(f"an invalid action was applied at step {row['step']}")
    if s["uavs"][0]["rejected_actions"] or s["uavs"][1]["rejected_actions"]:
        fail("valid UAVs had actions rejected")


def test_replace():
    """swarm-ctl replace mid-mission: the UAVs continue, and every answer uses the places
    of the revision its step was flown with (the ground station rejects any other)."""
    models = make_models("navigate")
    # Realtime, 50 Hz, 500 steps (10 s): the replace lands mid-mission even on a loaded
    # machine (swarm-ctl needs about a second for discovery, more under load).
    mf = mission_copy("navigate", "  mode: realtime\n  rate_hz: 50\n  steps: 500\n")
    gs = groundstation(mf, ["--seed", "9", "--timeout", "20"])
    for i in range(3):
        onboard(i, models)
    if not wait_for_line("gs.log", "step 100/500", 30):
        fail("mission did not start")
    places = TMP / "places.yaml"
    places.write_text("places: [[0.5, 0.5], [-0.5, 0.5], [0.0, -0.6]]\n")
    ctl = subprocess.run([str(BIN / "swarm-ctl")] + dds_args() + ["--timeout", "15", "replace",
                         str(places)], capture_output=True, text=True, timeout=20)
    if ctl.returncode != 0:
        fail(f"swarm-ctl replace failed: {ctl.stderr}")
    if "done=places replaced from step" not in ctl.stdout or "revision=1" not in ctl.stdout:
        fail(f"swarm-ctl did not confirm the new revision: {ctl.stdout}")
    finish(gs, 40)
    s = summary()
    check_completed(s, 500)
    log = (TMP / "gs.log").read_text()
    if "places replaced from step" not in log:
        fail("the ground station did not apply the replace:\n" + log)
    step = int(log.split("places replaced from step ")[1].split()[0])
    if not 100 <= step < 500:
        fail(f"replace applied at step {step}, not mid-mission")
    if any(u["rejected_actions"] for u in s["uavs"]) or not all(u["alive"] for u in s["uavs"]):
        fail(f"an answer used the wrong revision, or a UAV was lost: {s['uavs']}")
    if not all(wait_for_line(f"onboard{i}.log", "accepted", 1) for i in range(3)):
        fail("a UAV restarted its mission")
    rows = [r for r in csv.DictReader(open(TMP / "out" / "trajectory.csv"))
            if int(r["step"]) > step]
    if not any(float(r["ax"]) != 0.0 for r in rows):
        fail("the UAVs stopped flying after the replace")
    print(f"replaced from step {step}; failsafe steps {[u['failsafe_steps'] for u in s['uavs']]}")


def stopped(p, log, expected, timeout):
    """Sends SIGINT (Ctrl-C) and expects exit status `expected` within `timeout` s."""
    p.send_signal(signal.SIGINT)
    try:
        rc = p.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        fail(f"{log}: still running {timeout} s after SIGINT:\n" + (TMP / log).read_text())
    if rc != expected:
        fail(f"{log}: exit status {rc} after SIGINT, expected {expected}:\n" +
             (TMP / log).read_text())


def test_interrupt():
    """Ctrl-C mid-mission, while step states arrive on the DDS threads: each onboard stops
    cleanly (status 0, its stop line), the ground station ends the mission as aborted (3)."""
    models = make_models("navigate")
    mf = mission_copy("navigate", "  mode: realtime\n  rate_hz: 100\n  steps: 2000\n")
    gs = groundstation(mf, ["--seed", "3", "--timeout", "20"])
    uavs = [onboard(i, models) for i in range(3)]
    if not wait_for_line("gs.log", "step 400/2000", 30):
        fail("mission did not start")
    stopped(uavs[0], "onboard0.log", 0, 10)
    if "stopped (last step" not in (TMP / "onboard0.log").read_text():
        fail("onboard 0 did not say it stopped")
    stopped(gs, "gs.log", 3, 15)
    if summary()["outcome"] != "aborted":
        fail(f"outcome {summary()['outcome']}, expected aborted")
    for i in (1, 2):
        stopped(uavs[i], f"onboard{i}.log", 0, 10)


def test_bad_mission():
    """A mission that is well formed on the wire but not valid (infinite state_timeout;
    assignments that do not match num_uavs) is refused with the reason and counted; the
    onboard process stays up, never flies it, and stops cleanly."""
    models = make_models("navigate")
    for n, (bad, reason) in enumerate([("timeout", "state_timeout inf"), ("counts", "uavs: 3")]):
        log = f"onboard0_{bad}.log"
        uav = onboard(0, models, log)
        if not wait_for_line(log, "ready", 20):
            fail(f"{log}: the onboard did not become ready")
        gs = spawn([str(BIN / "loopback_fault_gs"), "--bad", bad] + dds_args(), f"fault_gs_{bad}.log")
        if not wait_for_line(log, "refused a mission", 20):
            fail(f"{log}: the {bad} mission was not refused:\n" + (TMP / log).read_text())
        text = (TMP / log).read_text()
        if reason not in text or "accepted" in text:
            fail(f"{log}: expected the reason '{reason}' and no acceptance:\n" + text)
        stopped(uav, log, 0, 10)
        if "refused messages 1," not in (TMP / log).read_text():
            fail(f"{log}: the refusal was not counted:\n" + (TMP / log).read_text())
        gs.terminate()
        gs.wait(timeout=10)


def ctl(args, timeout=15):
    return subprocess.run([str(BIN / "swarm-ctl")] + dds_args() + ["--timeout", str(timeout)] +
                          args, capture_output=True, text=True, timeout=timeout + 10)


def test_ctl_answers():
    """swarm-ctl waits for the ground station's answer: a refused replace exits 1 with the
    reason, an abort exits 0 once the mission has ended."""
    models = make_models("navigate")
    mf = mission_copy("navigate", "  mode: realtime\n  rate_hz: 50\n  steps: 2000\n")
    gs = groundstation(mf, ["--seed", "10", "--timeout", "20"])
    for i in range(3):
        onboard(i, models)
    if not wait_for_line("gs.log", "step 400/2000", 30):
        fail("mission did not start")
    places = TMP / "two.yaml"
    places.write_text("places: [[0.5, 0.5], [-0.5, 0.5]]\n")
    r = ctl(["replace", str(places)])
    if r.returncode != 1 or "2 places given, the mission has 3 landmarks" not in r.stderr:
        fail(f"refused replace: exit {r.returncode}, stderr {r.stderr!r}")
    r = ctl(["abort"])
    if r.returncode != 0 or "done=aborted at step" not in r.stdout or "outcome=aborted" not in r.stdout:
        fail(f"abort: exit {r.returncode}, stdout {r.stdout!r}, stderr {r.stderr!r}")
    rc = finish(gs, 30)
    s = summary()
    if rc != 3 or s["outcome"] != "aborted" or s["aborted_at_step"] < 400 or s["replaces"]:
        fail(f"after the abort: exit {rc}, outcome {s['outcome']}, at {s['aborted_at_step']}")
    # Issue 23: the refused replace is in the summary with its reason; no goal verdict.
    refused = s["refused_replaces"]
    if len(refused) != 1 or refused[0]["reason"] != "2 places given, the mission has 3 landmarks":
        fail(f"refused_replaces: {refused}")
    if not s["verdict"].startswith(f"aborted at step {s['aborted_at_step']},") or s["goal_met"]:
        fail(f"aborted mission: verdict {s['verdict']!r}, goal_met {s['goal_met']}")
    if f"swarm-groundstation: mission " not in (TMP / "gs.log").read_text() or \
            "replaces: 0 done, 1 refused" not in (TMP / "gs.log").read_text():
        fail("no operator summary with the refused replace:\n" + (TMP / "gs.log").read_text())
    if not all(wait_for_line(f"onboard{i}.log", "aborted by the operator", 5) for i in range(3)):
        fail("an onboard process did not log the abort")
    print(f"refused replace and abort answered; aborted at step {s['aborted_at_step']}")


def test_no_onboard():
    """No UAV answers: the ground station says what it waits for, with a hint, then an
    error with no metrics."""
    mf = SRC / "config" / "missions" / "navigate.yaml"
    gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mf), "--timeout", "4",
                "--rate", "5"] + dds_args(), "gs.log")
    rc = finish(gs, 30)
    log = (TMP / "gs.log").read_text()
    if rc != 2:
        fail(f"exit status {rc}, expected 2")
    for want in [f"waiting for UAVs 0,1,2 on domain {DOMAIN}", "hint: start swarm-onboard",
                 "--launch-onboard", "warning: --rate does nothing in lockstep", "outcome=error"]:
        if want not in log:
            fail(f"missing {want!r} in:\n{log}")
    if "R=" in log or "collisions=" in log:
        fail("an error printed metrics:\n" + log)


def test_second_gs():
    """A second ground station on a domain where a mission flies says within 3 s that
    another ground station flies there, naming its mission id, and exits 2 with that reason
    (issue 23: it waited 20 s among "refused a status" lines); the first mission flies on
    and says once that another ground station showed up."""
    models = make_models("navigate")
    mf = mission_copy("navigate", "  mode: realtime\n  rate_hz: 50\n  steps: 2000\n")
    gs = groundstation(mf, ["--seed", "10", "--timeout", "20", "--launch-onboard", "--models",
                            str(models)])
    if not wait_for_line("gs.log", "step 400/2000", 30):
        fail("the first mission did not start:\n" + CASE.text("gs.log"))
    m = re.search(r"mission navigate \(id (\d+)\)", CASE.text("gs.log"))
    if not m:
        fail("the first ground station did not print its mission id:\n" + CASE.text("gs.log"))
    first_id = m.group(1)
    t0 = time.monotonic()
    gs2 = spawn([str(BIN / "swarm-groundstation"), "--mission",
                 str(SRC / "config" / "missions" / "navigate.yaml"), "--timeout", "20",
                 "--out", str(TMP / "out2")] + dds_args(), "gs2.log")
    rc = finish(gs2, 15, "gs2.log")
    took = time.monotonic() - t0
    log2 = CASE.text("gs2.log")
    want = f"flies mission {first_id} on this domain; refusing to start"
    if want not in log2:
        fail(f"the second ground station did not name mission {first_id}:\n{log2}")
    if took > 3.0:
        fail(f"the second ground station took {took:.1f} s to refuse (at most 3 s):\n{log2}")
    if rc != 2 or "outcome=error" not in log2 or "refused a status" in log2:
        fail(f"second ground station: exit {rc}, expected 2 with outcome=error and no refused "
             f"statuses:\n{log2}")
    if gs.poll() is not None:
        fail("the first ground station ended:\n" + CASE.text("gs.log"))
    if CASE.text("gs.log").count("warning: another ground station") != 1:
        fail("the first ground station did not warn once of the second:\n" + CASE.text("gs.log"))
    gs.send_signal(signal.SIGINT)
    finish(gs, 30)
    print(f"second ground station refused in {took:.2f} s naming mission {first_id}")


def settings_of(text, program, source):
    """The settings line `program` printed for `source` (shield, success rule), or FAIL."""
    head = f"{program}: settings from {source}: "
    lines = [line[len(head):] for line in text.splitlines() if line.startswith(head)]
    if len(lines) != 1:
        fail(f"expected one line starting {head!r}:\n{text}")
    return lines[0]


def test_settings():
    """`swarm-trainer eval --mission F` and `swarm-groundstation --mission F` print the same
    settings (shield with its parameters, success rule) for the shipped mission, with
    --shield off too; eval without --mission says it flies the stored world's (shield off,
    every collision counted), not the ground station's (issue 23, item 2)."""
    models = make_models("navigate")
    mf = SRC / "config" / "missions" / "navigate.yaml"
    for shield, want in ((None, "shield on (margin 0.1 m, horizon 6 steps"), ("off", "shield off;")):
        extra = ["--shield", shield] if shield else []
        ev = subprocess.run([str(BIN / "swarm-trainer"), "eval", "--models", str(models), "--mission",
                             str(mf), "--episodes", "1", "--seed", "3"] + extra,
                            capture_output=True, text=True, timeout=60)
        if ev.returncode != 0:
            fail(f"eval: exit {ev.returncode}: {ev.stderr}")
        offline = settings_of(ev.stderr, "swarm-trainer eval", mf)
        # No UAV: the ground station prints its settings, waits 2 s and exits 2.
        gs = groundstation(mf, ["--seed", "3", "--timeout", "2"] + extra, log=f"gs_{shield}.log")
        finish(gs, 30, f"gs_{shield}.log")
        online = settings_of(CASE.text(f"gs_{shield}.log"), "swarm-groundstation", mf)
        if offline != online or not offline.startswith(want):
            fail(f"settings differ (or lack {want!r}):\n  eval: {offline}\n  gs:   {online}")
        if "(the ground station's rule: at most 0 avoidable collisions)" not in ev.stdout:
            fail(f"eval's summary does not give the ground station's rule:\n{ev.stdout}")
    # The shipped models store the world they were trained in (random ones store none).
    ev = subprocess.run([str(BIN / "swarm-trainer"), "eval", "--models", str(SRC / "models" / "navigate"),
                         "--episodes", "1", "--seed", "3"], capture_output=True, text=True, timeout=60)
    stored = [line for line in ev.stderr.splitlines() if "settings from the world stored in" in line]
    if ev.returncode != 0 or len(stored) != 1 or "shield off; success: the goal with at most 0 collisions" \
            not in stored[0] or "give --mission FILE" not in stored[0]:
        fail(f"eval without --mission: exit {ev.returncode}, stderr:\n{ev.stderr}")
    if "the ground station's rule" in ev.stdout or "the stored world's rule" not in ev.stdout:
        fail(f"eval without --mission calls its rule the ground station's:\n{ev.stdout}")
    print(f"same settings: {online}")


def test_bad_out():
    """An --out that cannot be written (under a regular file) is an error naming it before
    anything flies: exit 2, one outcome=error on stdout, no UAV launched, no step flown
    (issue 21: the mission flew to its end, then every output was lost)."""
    models = make_models("navigate")
    blocker = TMP / "a_file"
    blocker.write_text("not a directory\n")
    bad = blocker / "out"
    mf = SRC / "config" / "missions" / "navigate.yaml"
    gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mf), "--launch-onboard",
                "--models", str(models), "--timeout", "20", "--out", str(bad)] + dds_args(),
               "gs.log")
    rc = finish(gs, 30)
    log = (TMP / "gs.log").read_text()
    if rc != 2:
        fail(f"exit status {rc}, expected 2:\n{log}")
    if f"--out {bad}: cannot create the directory" not in log:
        fail(f"the error does not name the path {bad}:\n{log}")
    if log.count("outcome=") != 1 or "outcome=error" not in log:
        fail(f"expected exactly one outcome=error:\n{log}")
    for flown in ("ready after", "flying", "step 1/", "launched", "outcome=succeeded"):
        if flown in log:
            fail(f"something flew or started ({flown!r}):\n{log}")


def test_two_targets():
    """roundup_2targets (6 pursuers in groups of three, 2 targets, strikes) with the shipped
    3-pursuer actors and the ground station flying the scripted fleeing targets: equal bit
    for bit to `swarm-trainer eval --target flee`, both targets struck, and the first struck
    target's group reassigned to the other target at a step boundary."""
    models = SRC / "models" / "roundup"
    mf = SRC / "config" / "missions" / "roundup_2targets.yaml"
    seed = TWO_TARGETS_SEED
    gs = groundstation(mf, ["--seed", str(seed), "--launch-onboard", "--models", str(models),
                            "--target", "flee", "--timeout", "30"])
    finish(gs, 120)
    s = summary()
    # The mission ends with its last target struck (docs/world.md), before its 100 steps.
    check_completed(s, s["last_strike_step"])
    if len(s["uavs"]) != 8 or [u["state"] for u in s["uavs"]][6:] != ["scripted"] * 2:
        fail(f"expected 6 pursuers and 2 scripted targets: {s['uavs']}")
    if any(u["failsafe_steps"] or u["missed_deadlines"] for u in s["uavs"][:6]):
        fail(f"a pursuer was flown with failsafe: {s['uavs']}")
    if s["targets_struck"] != 2 or not s["all_struck"]:
        fail(f"targets struck {s['targets_struck']}, all_struck {s['all_struck']}")
    if len(s["reassignments"]) != 1:
        fail(f"expected one reassignment (after the first strike): {s['reassignments']}")
    r = s["reassignments"][0]
    first, second = s["groups"][0]["target"], s["groups"][1]["target"]
    if r["target_of_group"] != [first, second] or first != second or r["step"] >= s["last_strike_step"]:
        fail(f"the struck target's group was not moved to the other target: {r}, groups {s['groups']}")
    if "groups reassigned" not in (TMP / "gs.log").read_text():
        fail("the ground station did not report the reassignment")
    offline_matches(mf, models, seed, eval_extra=["--target", "flee"])
    ev = json.loads((TMP / "eval.json").read_text())
    if ev["all_struck"] != 1.0 or ev["targets_struck"]["mean"] != 2.0:
        fail(f"eval disagrees: all_struck {ev['all_struck']}, targets_struck {ev['targets_struck']}")


def test_two_targets_trained():
    """roundup_2targets against the trained targets: every target flown by its own
    swarm-onboard with the shipped target actor (models/roundup/agent3.actor, on its group's
    observation), with --require-models models/roundup: each pursuer must fly its group
    slot's file and each target the target file. Equal bit for bit to `swarm-trainer eval`
    (the models' own target). A model set of another size is refused before the start."""
    models = SRC / "models" / "roundup"
    mf = SRC / "config" / "missions" / "roundup_2targets.yaml"
    bad = groundstation(mf, ["--require-models", str(SRC / "models" / "navigate"), "--timeout", "5"],
                        "gs_bad.log")
    rc = finish(bad, 30, "gs_bad.log")
    want = "3 actor files, a mission in groups of 3 needs those of 3 pursuers and a target"
    if rc != 2 or want not in (TMP / "gs_bad.log").read_text():
        fail(f"a 3-file model set: exit {rc}, expected 2 and {want!r}:\n" + (TMP / "gs_bad.log").read_text())
    seed = TWO_TARGETS_SEED
    gs = groundstation(mf, ["--seed", str(seed), "--launch-onboard", "--models", str(models),
                            "--require-models", str(models), "--timeout", "30"])
    finish(gs, 120)
    s = summary()
    check_completed(s, s["steps"])
    if len(s["uavs"]) != 8 or any(u["state"] == "scripted" for u in s["uavs"]):
        fail(f"expected 8 UAV processes (6 pursuers, 2 trained targets): {s['uavs']}")
    if any(u["failsafe_steps"] or u["missed_deadlines"] or not u["alive"] for u in s["uavs"]):
        fail(f"a UAV was lost or flown with failsafe: {s['uavs']}")
    sums = [u["model_checksum"] for u in s["uavs"]]
    if len(set(sums[:6])) != 3 or sums[6] != sums[7] or sums[6] in sums[:6]:
        fail(f"checksums: expected 3 pursuer slots and one target model, got {sums}")
    offline_matches(mf, models, seed)
    ev = json.loads((TMP / "eval.json").read_text())
    if ev["targets_struck"]["mean"] != s["targets_struck"] or ev["all_struck"] != float(s["all_struck"]):
        fail(f"eval disagrees: targets_struck {ev['targets_struck']}, all_struck {ev['all_struck']}; "
             f"mission {s['targets_struck']}, {s['all_struck']}")
    print(f"trained targets: {s['targets_struck']} struck in {s['steps']} steps, as offline")


def main():
    cases = {"navigate3": lambda: test_full("navigate", 6),  # a seed where the shield acts
         "roundup4": lambda: test_full("roundup", 8),
         "late_onboard": test_late_onboard,
         "killed_onboard": test_killed_onboard,
         "corrupt_model": test_corrupt_model,
         "bad_actions": test_bad_actions,
         "replace": test_replace,
         "interrupt": test_interrupt,
         "bad_mission": test_bad_mission,
         "ctl_answers": test_ctl_answers,
         "no_onboard": test_no_onboard,
         "two_targets": test_two_targets,
         "two_targets_trained": test_two_targets_trained,
         "bad_out": test_bad_out,
         "second_gs": test_second_gs,
         "settings": test_settings}
    CASE.run(f"{NAME} (domain {DOMAIN})", cases[NAME])


if __name__ == "__main__":
    main()
