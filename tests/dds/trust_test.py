#!/usr/bin/env python3
"""Loopback tests of who may say what without DDS Security, of a lost ground station and of
a restarted UAV (issue 8; docs/security.md "Binding", docs/runtime.md "Faults").

Fresh processes on this host only, each test on its own DDS domain (SWARM_TEST_DOMAIN_BASE
plus a slot from the PID) and topic prefix; random-weight models from `swarm-model random`;
every wait bounded. The forger is loopback_forge (tests/dds/forge.cpp). Figures (detection
and rejoin times) are printed as `figure ...` lines; docs/runtime.md quotes them.
Usage: trust_test.py BIN_DIR SOURCE_DIR TEST_NAME
"""
import csv
import os
import pathlib
import re
import signal
import subprocess
import sys
import time

from case_runner import Case, domain_base, random_models  # noqa: E402  (tests/dds/case_runner.py)

BIN, SRC, NAME = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[3]
OFFSETS = {"forged_uav": 0, "forged_gs": 1, "gs_lost": 2, "rejoin_realtime": 3,
           "rejoin_lockstep": 4, "gs_paused_ready": 5, "gs_paused_flying": 6,
           "conflict_lockstep": 7, "conflict_realtime": 8, "restart_in_lease": 9}
DOMAIN = (domain_base() + 13 + (os.getpid() % 17) * 10 + OFFSETS[NAME]) % 233
PREFIX = f"trust_{NAME}_{os.getpid()}"
CASE = Case(NAME, SRC, DOMAIN, PREFIX, f"swarm_{NAME}_")
TMP = CASE.tmp
fail, dds_args, spawn, wait_for_line = CASE.fail, CASE.dds_args, CASE.spawn, CASE.wait_for_line
text, summary = CASE.text, CASE.summary
# Each forged action or state is written this many times at once: more than the receiving
# history holds (4 per UAV), so a history that let one writer's samples replace another's
# would lose real samples (config/qos/swarm_profiles.xml, action_reader and state_reader).
BURST = 8


def make_models():
    return random_models(BIN / "swarm-model", TMP / "models", "navigate", [("uav", 18)] * 3, 100)


def need_line(log, line, timeout, why):
    t = wait_for_line(log, line, timeout)
    if t is None:
        fail(f"{why}: no '{line}' in {log} after {timeout} s:\n" + text(log)[-3000:])
    return t


def groundstation(mission_file, seed, out="out", log="gs.log", extra=()):
    return spawn([str(BIN / "swarm-groundstation"), "--mission", str(mission_file), "--seed",
                  str(seed), "--timeout", "30", "--out", str(TMP / out)] + list(extra) +
                 dds_args(), log)


def onboard(uav, models, log=None):
    return spawn([str(BIN / "swarm-onboard"), "--uav", str(uav), "--model",
                  str(models / f"agent{uav}.actor")] + dds_args(), log or f"onboard{uav}.log")


def finish(p, timeout, log="gs.log"):
    try:
        return p.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        fail(f"{log}: timed out after {timeout} s:\n" + text(log)[-3000:])


def mission_copy(name, steps, run_yaml=""):
    """navigate.yaml with `steps` as its episode length (so `swarm-trainer eval` flies the
    same), and its run: section replaced by `run_yaml` when given."""
    src = (SRC / "config" / "missions" / "navigate.yaml").read_text()
    src = src.replace("episode_length: 25 ", f"episode_length: {steps} ")
    if run_yaml:
        src = src.split("\nrun:")[0].rsplit("\n# `run:`", 1)[0] + "\nrun:\n" + run_yaml
    path = TMP / f"{name}.yaml"
    path.write_text(src)
    return path


def offline_matches(mission_file, models, seed, out="out"):
    """The lockstep trajectory equals `swarm-trainer eval --dump` byte for byte: nothing but
    the real UAVs' actions was applied."""
    dump = TMP / f"eval_{out}"
    subprocess.run([str(BIN / "swarm-trainer"), "eval", "--models", str(models), "--mission",
                    str(mission_file), "--episodes", "1", "--seed", str(seed), "--dump", str(dump),
                    "--json", str(TMP / f"eval_{out}.json")],
                   check=True, stdout=subprocess.DEVNULL, timeout=60)
    if (dump / "trajectories.csv").read_bytes() != (TMP / out / "trajectory.csv").read_bytes():
        fail(f"trajectory over DDS ({out}) differs from the offline rollout")


def healthy(s, steps):
    if s["outcome"] not in ("succeeded", "failed") or s["steps"] != steps:
        fail(f"mission did not complete: outcome {s['outcome']}, steps {s['steps']}")
    for u in s["uavs"]:
        if not u["alive"] or u["failsafe_steps"] or u["missed_deadlines"] or u["rejected_actions"]:
            fail(f"a real UAV was affected: {u}")


def stop_cleanly(p, log):
    if p.poll() is not None:
        fail(f"{log}: exited with status {p.returncode}:\n" + text(log)[-2000:])
    p.send_signal(signal.SIGINT)
    try:
        rc = p.wait(timeout=10)
    except subprocess.TimeoutExpired:
        fail(f"{log}: still running 10 s after SIGINT")
    if rc != 0:
        fail(f"{log}: exit status {rc} after SIGINT:\n" + text(log)[-2000:])


def ignored_count(log):
    m = re.search(r"ignored from other participants (\d+)\)", text(log))
    if not m:
        fail(f"{log}: no stop line:\n" + text(log)[-2000:])
    return int(m.group(1))


def test_forged_uav():
    """A forger speaking for uav 0 after it reported: an error status before the start,
    its writer's liveliness lapsing, an in-range action each step, aborts naming no or a
    wrong mission. None is applied: the lockstep trajectory equals the offline one."""
    models = make_models()
    mf = mission_copy("navigate200", 200)
    gs = groundstation(mf, 11)
    uavs = [onboard(0, models), onboard(1, models)]
    # Once the ground station says it waits only for uav 2, uavs 0 and 1 are active on its
    # mission, so bound: the forger comes second (the first to speak is bound).
    need_line("gs.log", "waiting for UAVs 2 on", 20, "uavs 0 and 1 did not become ready")
    forger = spawn([str(BIN / "loopback_forge"), "--forge", "uav", "--uav", "0", "--burst",
                    str(BURST)] + dds_args(), "forge.log")
    need_line("forge.log", "forged error status", 30, "the forger never saw uav 0")
    need_line("gs.log", "uav 0 is claimed by participant", 10,
              "the forged status was not held as a claim")
    need_line("gs.log", "ignored the liveliness loss of a status writer bound to no UAV", 10,
              "the forged writer's liveliness lapse was not seen")
    uavs.append(onboard(2, models))  # only now can the mission start
    rc = finish(gs, 60)
    forger.send_signal(signal.SIGTERM)
    forger.wait(timeout=10)
    s = summary()
    healthy(s, 200)
    if rc not in (0, 1):
        fail(f"exit status {rc}")
    offline_matches(mf, models, 11)
    forged = re.search(r"forged statuses=(\d+) actions=(\d+) commands=(\d+)", text("forge.log"))
    if not forged or int(forged.group(2)) == 0:
        fail("the forger sent no action:\n" + text("forge.log"))
    r = s["refused_foreign"]
    if r["statuses"] < 1 or r["actions"] < 1 or len(r["sources"]) != 1 or r["sources"][0]["uav"] != 0:
        fail(f"forged samples not refused per source: {r}")
    if s["refused_commands"] < 2 or s["outcome"] == "aborted":
        fail(f"forged aborts: {s['refused_commands']} refused, outcome {s['outcome']}")
    if "it is for mission 0, this is mission" not in text("gs.log"):
        fail("no reason given for the refused abort")
    for i, p in enumerate(uavs):
        stop_cleanly(p, f"onboard{i}.log")
    print(f"figure forged_uav: {forged.group(0)}; ground station refused statuses="
          f"{r['statuses']} actions={r['actions']} commands={s['refused_commands']}; accepted 0 "
          f"(trajectory equals the offline rollout)")


def test_forged_gs():
    """A second ground station: a START of another kind before the real mission (the
    onboards started before it refuse it and stay up), then during it an abort, another
    start, and states a step ahead. The onboards follow only their ground station; none
    exits."""
    models = make_models()
    # 1,000 lockstep steps (a few seconds): the forger's reader matches the ground station's
    # state writer before that writer matches it back, and under load the 200 steps this
    # used to fly could end inside that gap, so the forger saw no step to forge against.
    mf = mission_copy("navigate1000", 1000)
    forger = spawn([str(BIN / "loopback_forge"), "--forge", "gs", "--burst", str(BURST)]
                   + dds_args(), "forge.log")
    need_line("forge.log", "forged mission start 777", 20, "the forger did not start")
    uavs = [onboard(i, models) for i in range(2)]
    for i in range(2):
        need_line(f"onboard{i}.log", "cannot fly mission 777", 20, "the forged start was not refused")
    gs = groundstation(mf, 12)
    # The last UAV only once the forger hears the ground station's steps: the 1,000 lockstep
    # steps take a few seconds, more than a late discovery.
    need_line("forge.log", "matched the ground station's state writer", 20,
              "the forger never matched the ground station")
    uavs.append(onboard(2, models))  # it gets both starts, in either order
    rc = finish(gs, 60)
    forger.send_signal(signal.SIGTERM)
    forger.wait(timeout=10)
    s = summary()
    healthy(s, 1000)
    if rc not in (0, 1):
        fail(f"exit status {rc}")
    offline_matches(mf, models, 12)
    forged = re.search(r"forged statuses=\d+ actions=\d+ commands=\d+ missions=(\d+) states=(\d+)",
                       text("forge.log"))
    if not forged or int(forged.group(1)) < 3 or int(forged.group(2)) == 0:
        fail("the forger did not forge during the mission:\n" + text("forge.log"))
    ignored = []
    for i, p in enumerate(uavs):
        stop_cleanly(p, f"onboard{i}.log")
        ignored.append(ignored_count(f"onboard{i}.log"))
        if "aborted" in text(f"onboard{i}.log"):
            fail(f"onboard {i} followed the forged abort")
    # UAVs 0 and 1 hear the forger from before the mission, so both must count what they
    # ignored. UAV 2 joins once the mission is under way and may match the forger's
    # writers only after its last forged sample (seen on an idle machine: [201, 201, 0]);
    # that it did not follow any is checked above (healthy mission, offline trajectory,
    # no abort).
    if min(ignored[:2]) < 1:
        fail(f"an onboard that heard the forger from the start counted no forged sample: {ignored}")
    print(f"figure forged_gs: forged missions={forged.group(1)} states={forged.group(2)}; "
          f"ignored on board {ignored}; accepted 0 (trajectory equals the offline rollout); "
          f"every onboard exited 0")


def test_gs_lost():
    """SIGKILL the ground station mid-mission: every onboard goes to its failsafe and says
    so within a second or so; a new ground station then flies a mission with the same
    onboard processes and reports what they say about the lost one."""
    models = make_models()
    mf = mission_copy("navigate_rt", 200, "  mode: realtime\n  rate_hz: 20\n")
    uavs = [onboard(i, models) for i in range(3)]
    gs = groundstation(mf, 13)
    need_line("gs.log", "step 40/200", 30, "the first mission did not start")
    gs.send_signal(signal.SIGKILL)
    t_kill = time.monotonic()
    gs.wait(timeout=10)
    seen, own = [], []
    for i in range(3):
        t = need_line(f"onboard{i}.log", "lost (liveliness)", 10, "the loss was not seen on board")
        seen.append(t - t_kill)
        m = re.search(r"lost \(liveliness\) after step \d+, ([0-9.]+) s after its last sample",
                      text(f"onboard{i}.log"))
        own.append(float(m.group(1)))
    if max(seen) > 3.0:
        fail(f"loss seen on board only after {seen} s")
    shipped = SRC / "config" / "missions" / "navigate.yaml"
    gs2 = groundstation(shipped, 14, out="out2", log="gs2.log")
    rc = finish(gs2, 60, "gs2.log")
    s = summary("out2")
    healthy(s, 25)
    if rc not in (0, 1):
        fail(f"second ground station: exit status {rc}")
    offline_matches(shipped, models, 14, "out2")
    reports = [u.get("report", "") for u in s["uavs"]]
    if not all(r.startswith("previous ground station lost during mission") for r in reports):
        fail(f"the new ground station did not get every UAV's report: {reports}")
    for i, p in enumerate(uavs):
        if text(f"onboard{i}.log").count("accepted") != 2:
            fail(f"onboard {i} did not fly both missions in one process")
        stop_cleanly(p, f"onboard{i}.log")
    print("figure gs_lost: SIGKILL -> failsafe line on board "
          + ", ".join(f"{t:.3f}" for t in seen) + " s (test's clock); onboard's own: "
          + ", ".join(f"{t:.3f}" for t in own) + " s after the last sample; "
          "new ground station flew the next mission with the same processes")


def pause_gs(gs, uavs, lost_line, log_of=lambda i: f"onboard{i}.log"):
    """SIGSTOP the ground station until every onboard in `uavs` logged `lost_line`, then
    SIGCONT it; returns (seconds to the last loss line, seconds from SIGCONT to the last
    'back' line), both on the test's clock. A hung ground station that resumes is the same
    ground station: each onboard must fly its mission again."""
    gs.send_signal(signal.SIGSTOP)
    t_stop = time.monotonic()
    try:
        lost = max(need_line(log_of(i), lost_line, 10, "the pause was not seen on board")
                   for i in uavs) - t_stop
    finally:
        gs.send_signal(signal.SIGCONT)
    t_cont = time.monotonic()
    back = max(need_line(log_of(i), " back (", 10,
                         "the onboard did not resume when its ground station came back")
               for i in uavs) - t_cont
    return lost, back


def test_gs_paused_ready():
    """The ground station hangs (SIGSTOP) while it waits for the last UAV, long enough for
    the two active ones to declare it lost before step 0, then resumes: they must be ready
    for that mission again, and the mission flies exactly as offline (nothing flown by the
    loss). The defect this guards: a UAV that lost its ground station before step 0 stayed
    in failsafe and that mission never started (netns tests at 30% loss)."""
    models = make_models()
    mf = mission_copy("navigate200", 200)
    gs = groundstation(mf, 16)
    uavs = [onboard(0, models), onboard(1, models)]
    need_line("gs.log", "waiting for UAVs 2 on", 20, "uavs 0 and 1 did not become ready")
    lost, back = pause_gs(gs, (0, 1), "lost (liveliness)")
    uavs.append(onboard(2, models))
    rc = finish(gs, 60)
    s = summary()
    healthy(s, 200)
    if rc not in (0, 1):
        fail(f"exit status {rc}")
    offline_matches(mf, models, 16)
    reports = [u.get("report", "") for u in s["uavs"][:2]]
    if not all(r.startswith("previous ground station lost before the first step") for r in reports):
        fail(f"uavs 0 and 1 did not report the loss: {reports}")
    for i, p in enumerate(uavs):
        stop_cleanly(p, f"onboard{i}.log")
    print(f"figure gs_paused_ready: ground station stopped -> loss on board {lost:.3f} s; "
          f"resumed -> back on board {back:.3f} s (test's clock); mission flown, trajectory "
          f"equals the offline rollout")


def test_gs_paused_flying():
    """The ground station hangs mid-mission (realtime 20 Hz) until every onboard went to
    its failsafe, then resumes: they fly the same mission to its end."""
    models = make_models()
    mf = mission_copy("navigate_rt", 120, "  mode: realtime\n  rate_hz: 20\n")
    uavs = [onboard(i, models) for i in range(3)]
    gs = groundstation(mf, 17)
    need_line("gs.log", "step 24/120", 30, "the mission did not start")
    lost, back = pause_gs(gs, (0, 1, 2), "lost (liveliness) after step")
    rc = finish(gs, 60)
    s = summary()
    if rc not in (0, 1) or s["outcome"] not in ("succeeded", "failed") or s["steps"] != 120:
        fail(f"the mission did not complete after the pause: {rc} {s['outcome']} {s['steps']}")
    if not all(u["alive"] for u in s["uavs"]):
        fail(f"a UAV was left lost: {s['uavs']}")
    ended = [text(f"onboard{i}.log").count("ended (120 steps") for i in range(3)]
    if ended != [1, 1, 1]:
        fail(f"not every onboard flew the mission to its end after the pause: {ended}")
    for i, p in enumerate(uavs):
        stop_cleanly(p, f"onboard{i}.log")
    fs = [u["failsafe_steps"] for u in s["uavs"]]
    print(f"figure gs_paused_flying: loss on board {lost:.3f} s after SIGSTOP; back on board "
          f"{back:.3f} s after SIGCONT (test's clock); failsafe steps {fs}; mission flown to "
          f"its end")


def rows_after(step, uav, out="out"):
    with open(TMP / out / "trajectory.csv") as f:
        return [r for r in csv.DictReader(f) if int(r["step"]) > step and r["uav"] == str(uav)]


def rejoin(mode):
    models = make_models()
    if mode == "realtime":
        mf = mission_copy("navigate_rt", 160, "  mode: realtime\n  rate_hz: 20\n")
        start_line = "step 32/160"
    else:
        # The step in which it is lost waits action_timeout for it (then the failsafe): short
        # here, so the restart falls after it and the UAV misses steps before it rejoins.
        mf = mission_copy("navigate_long", 200000, "  mode: lockstep\n  action_timeout: 0.2\n")
        start_line = "s; flying"
    gs = groundstation(mf, 15)
    uavs = [onboard(i, models) for i in range(3)]
    need_line("gs.log", start_line, 30, "the mission did not start")
    uavs[1].send_signal(signal.SIGKILL)
    uavs[1].wait(timeout=10)
    need_line("gs.log", "uav 1 lost (liveliness)", 10, "the kill was not seen")
    if mode == "lockstep":
        # Precondition, not a wait for a result: the restart must come after the lost
        # step's 0.2 s wait for it, else the UAV rejoins inside that step and misses none
        # (correct, but not the case tested here). 1 s is 5 times that wait.
        time.sleep(1.0)
    t_start = time.monotonic()
    uavs[1] = onboard(1, models, "onboard1b.log")
    t_fly = need_line("gs.log", "uav 1 flying again", 20, "the restarted UAV did not fly again")
    if mode == "lockstep":
        r = subprocess.run([str(BIN / "swarm-ctl")] + dds_args() + ["--timeout", "15", "abort"],
                           capture_output=True, text=True, timeout=30)
        if r.returncode != 0:
            fail(f"swarm-ctl abort: {r.returncode} {r.stderr}")
    finish(gs, 60)
    s = summary()
    u = s["uavs"][1]
    log = text("gs.log")
    m = re.search(r"uav 1 rejoined at step (\d+) \(lost at step (\d+), missed (\d+) steps\)", log)
    back = re.search(r"uav 1 flying again at step \d+, ([0-9.]+) s after it came back", log)
    if not m or not back or not u["alive"] or u["rejoins"] != 1 or u["lost_steps"] < 1:
        fail(f"rejoin not reported: {u}\n{log[-3000:]}")
    at = int(m.group(1))
    rows = rows_after(at + 1, 1)
    zero = sum(1 for r in rows if float(r["ax"]) == 0.0 and float(r["ay"]) == 0.0)
    # Lockstep waits for it again at every step; realtime may miss a deadline on a loaded host.
    if not rows or zero > (0 if mode == "lockstep" else len(rows) // 10):
        fail(f"after the rejoin uav 1 was flown with the zero action on {zero} of {len(rows)} steps")
    if s["uavs"][0]["rejoins"] or s["uavs"][2]["rejoins"] or not s["uavs"][0]["alive"]:
        fail("another UAV was affected")
    print(f"figure rejoin_{mode}: lost at step {m.group(2)}, rejoined at step {at} (missed "
          f"{m.group(3)} steps); flying again {float(back.group(1)):.3f} s after its first status "
          f"(ground station's clock), {t_fly - t_start:.3f} s after the restart (test's clock); "
          f"zero actions after the rejoin {zero}/{len(rows)}")


def conflict(mode):
    """Issue 21: a live participant announces uav 0 (its status writer kept alive) before
    the ground station starts, beside the real uav 0: whichever the ground station hears
    first, it refuses to start, naming uav 0 and both participants; nothing flies."""
    models = make_models()
    run = "  mode: realtime\n  rate_hz: 20\n" if mode == "realtime" else ""
    mf = mission_copy(f"navigate_{mode}", 50, run)
    uavs = [onboard(i, models) for i in range(3)]
    for i in range(3):
        need_line(f"onboard{i}.log", "ready", 20, f"onboard {i} did not become ready")
    forger = spawn([str(BIN / "loopback_forge"), "--forge", "uav", "--uav", "0", "--first",
                    "--keep-alive"] + dds_args(), "forge.log")
    need_line("forge.log", "forged error status", 20, "the forger did not announce uav 0")
    m = re.search(r"forger participant ([0-9a-f]{24})", text("forge.log"))
    if not m:
        fail("the forger did not print its participant:\n" + text("forge.log"))
    t0 = time.monotonic()
    gs = groundstation(mf, 16)
    rc = finish(gs, 40)
    waited = time.monotonic() - t0
    forger.send_signal(signal.SIGTERM)
    forger.wait(timeout=10)
    log = text("gs.log")
    if rc != 2:
        fail(f"exit status {rc}, expected 2 (refused to start):\n{log[-3000:]}")
    c = re.search(r"uav 0 is claimed by two live participants: ([0-9a-f]{24}) \(heard first\) "
                  r"and ([0-9a-f]{24})", log)
    if not c or m.group(1) not in (c.group(1), c.group(2)) or c.group(1) == c.group(2):
        fail(f"the refusal does not name uav 0, the forger {m.group(1)} and the real one:\n"
             + log[-3000:])
    if "refusing to start" not in log or "outcome=error" not in log:
        fail("no refusal to start:\n" + log[-3000:])
    if "flying" in log or re.search(r"step \d+/", log):
        fail("something flew:\n" + log[-3000:])
    for i, p in enumerate(uavs):
        stop_cleanly(p, f"onboard{i}.log")
    first = "forger" if c.group(1) == m.group(1) else "real uav"
    print(f"figure conflict_{mode}: refused to start after {waited:.2f} s (test's clock), "
          f"heard first: the {first}; named {c.group(1)} and {c.group(2)}")


def test_restart_in_lease():
    """Issue 21: uav 1 restarted in lockstep, its new process up while the old one's
    writer lease still runs. Its status and its answer to the step in flight are held, not
    refused, and used when the old writer is lost: no step waits for the 5 s action
    timeout, uav 1 never flies the failsafe action, and it flies again."""
    models = make_models()
    mf = mission_copy("navigate_long", 200000, "  mode: lockstep\n  action_timeout: 5.0\n")
    gs = groundstation(mf, 17)
    uavs = [onboard(i, models) for i in range(3)]
    need_line("gs.log", "s; flying", 30, "the mission did not start")
    t_restart = time.monotonic()
    new = onboard(1, models, "onboard1b.log")  # the new process first: its claim must meet
    uavs[1].send_signal(signal.SIGKILL)        # the old writer's lease, as after a fast restart
    uavs[1].wait(timeout=10)
    uavs[1] = new
    t_fly = need_line("gs.log", "uav 1 flying again", 20, "the restarted UAV did not fly again")
    r = subprocess.run([str(BIN / "swarm-ctl")] + dds_args() + ["--timeout", "15", "abort"],
                       capture_output=True, text=True, timeout=30)
    if r.returncode != 0:
        fail(f"swarm-ctl abort: {r.returncode} {r.stderr}")
    finish(gs, 60)
    s = summary()
    log = text("gs.log")
    u = s["uavs"][1]
    held = "uav 1 is claimed by participant" in log
    if "conflict at step" in log or "claimed by two live" in log:
        fail("a restart was taken for a conflict:\n" + log[-3000:])
    if u["failsafe_steps"] or u["missed_deadlines"] or not u["alive"] or u["rejoins"] != 1:
        fail(f"the restart stalled or lost uav 1: {u}\n{log[-3000:]}")
    with open(TMP / "out" / "steps.csv") as f:
        starts = [float(row["start_us"]) for row in csv.DictReader(f)]
    longest = max(b - a for a, b in zip(starts, starts[1:])) / 1e6
    if longest >= 5.0:
        fail(f"a step waited {longest:.2f} s: the action timeout")
    print(f"figure restart_in_lease: new process claimed uav 1 inside the old lease: {held}; "
          f"flying again {t_fly - t_restart:.3f} s after the restart (test's clock); longest "
          f"step {longest:.3f} s; failsafe steps 0")


def main():
    cases = {"forged_uav": test_forged_uav, "forged_gs": test_forged_gs, "gs_lost": test_gs_lost,
             "rejoin_realtime": lambda: rejoin("realtime"),
             "rejoin_lockstep": lambda: rejoin("lockstep"),
             "conflict_lockstep": lambda: conflict("lockstep"),
             "conflict_realtime": lambda: conflict("realtime"),
             "restart_in_lease": test_restart_in_lease,
             "gs_paused_ready": test_gs_paused_ready, "gs_paused_flying": test_gs_paused_flying}
    CASE.run(f"{NAME} (domain {DOMAIN})", cases[NAME])


if __name__ == "__main__":
    main()
