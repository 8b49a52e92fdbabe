#!/usr/bin/env python3
"""Loopback DDS tests of the runtime's scale features, small enough for CI: a mission too
large for the limits is refused before anything starts; 12 UAVs flown by 3 onboard
processes (--uavs-per-process 4) equal the offline rollout; one UAV of a process failing
leaves the others flying; the Fast DDS Discovery Server (the ground station serves, the UAVs
are its clients) flies a mission, and swarm-ctl as one more client shows and aborts it;
--rt-priority runs the ground station and every thread of its UAVs under SCHED_FIFO.
Domains: SWARM_TEST_DOMAIN_BASE + 228 + offset (mod 233): past the slots of
loopback_test.py (base + 0..227), one per case (rt_priority shares too_large's, which
creates no participant; the topic prefixes differ). Usage: scale_test.py BIN_DIR SOURCE_DIR NAME
"""
import os
import pathlib
import subprocess
import sys
import time

from case_runner import Case, domain_base, random_models  # noqa: E402

BIN, SRC, NAME = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[3]
OFFSETS = {"too_large": 0, "packed": 1, "uav_failure": 2, "discovery_server": 3,
           "ctl_discovery_server": 4, "rt_priority": 0}
DOMAIN = (domain_base() + 228 + OFFSETS[NAME]) % 233
PREFIX = f"scale_{NAME}_{os.getpid()}"
CASE = Case(NAME, SRC, DOMAIN, PREFIX, f"swarm_scale_{NAME}_")
TMP = CASE.tmp
fail, dds_args, summary = CASE.fail, CASE.dds_args, CASE.summary


def navigate(n, steps, run_yaml):
    """A navigate mission of n UAVs (n landmarks) and `steps` steps (the episode's length)
    with `run_yaml`, and n random actors."""
    path = TMP / f"navigate{n}.yaml"
    path.write_text(f"mission: navigate\nworld:\n  uavs: {n}\n  episode_length: {steps}\n"
                    f"run:\n  steps: {steps}\n{run_yaml}")
    models = random_models(BIN / "swarm-model", TMP / "models", "navigate",
                           [("uav", 4 + 2 * n + 4 * (n - 1))] * n, 300)
    return path, models


def groundstation(mission, extra, timeout):
    p = CASE.spawn([str(BIN / "swarm-groundstation"), "--mission", str(mission), "--out",
                    str(TMP / "out")] + extra + dds_args(), "gs.log")
    rc = CASE.finish(p, timeout)
    return rc, CASE.text("gs.log")


def all_flown(s, n, steps):
    if s["steps"] != steps or s["outcome"] not in ("succeeded", "failed"):
        fail(f"mission not completed: {s['outcome']}, {s['steps']} steps")
    if len(s["uavs"]) != n:
        fail(f"{len(s['uavs'])} UAVs in the summary, expected {n}")
    bad = [u for u in s["uavs"] if not u["alive"] or u["failsafe_steps"] or u["missed_deadlines"]]
    if bad:
        fail(f"UAVs lost or flown with failsafe: {bad}")


def test_too_large():
    """129 UAVs: refused when the file is read, naming the file and the key, before any
    participant or onboard process exists (it returns at once; no 'launched' line)."""
    mission = TMP / "huge.yaml"
    mission.write_text("mission: navigate\nworld:\n  uavs: 129\nrun:\n  steps: 10\n")
    rc, log = groundstation(mission, ["--launch-onboard", "--models", str(TMP)], 20)
    if rc != 2:
        fail(f"exit status {rc}, expected 2; log:\n{log}")
    want = f"{mission}:3: world.uavs: value 129 is out of range [1, 128]"
    if want not in log:
        fail(f"missing {want!r} in:\n{log}")
    if "waiting for UAVs" in log or "swarm-onboard[" in log:
        fail(f"the refused mission started:\n{log}")
    # The onboard side refuses ids beyond the same limit.
    p = subprocess.run([str(BIN / "swarm-onboard"), "--uav", "120-128", "--model", str(TMP)],
                       capture_output=True, text=True, timeout=20)
    if p.returncode != 2 or "id 128 is out of range [0, 127]" not in p.stderr:
        fail(f"swarm-onboard --uav 120-128: status {p.returncode}, {p.stderr!r}")


def test_packed():
    """12 UAVs in 3 processes of 4: every UAV flies every step with its own actor, and the
    lockstep trajectory equals the offline rollout byte for byte."""
    mission, models = navigate(12, 30, "  mode: lockstep\n")
    rc, log = groundstation(mission, ["--seed", "3", "--launch-onboard", "--models", str(models),
                                      "--uavs-per-process", "4", "--timeout", "30"], 90)
    if "launched 12 UAVs in 3 swarm-onboard processes" not in log:
        fail(f"not packed 4 per process:\n{log}")
    if rc not in (0, 1):
        fail(f"exit status {rc}:\n{log}")
    all_flown(summary(), 12, 30)
    subprocess.run([str(BIN / "swarm-trainer"), "eval", "--models", str(models), "--mission",
                    str(mission), "--episodes", "1", "--seed", "3", "--dump", str(TMP / "eval")],
                   check=True, stdout=subprocess.DEVNULL, timeout=60)
    if (TMP / "eval" / "trajectories.csv").read_bytes() != \
            (TMP / "out" / "trajectory.csv").read_bytes():
        fail("the trajectory of the packed UAVs differs from the offline rollout")


def test_uav_failure():
    """Three UAVs in one process, UAV 1 fails at step 10 (--inject-failure): the ground
    station loses UAV 1 alone (its writers went with it), the others fly every step."""
    mission, models = navigate(3, 60, "  mode: realtime\n  rate_hz: 20\n")
    CASE.spawn([str(BIN / "swarm-onboard"), "--uav", "0-2", "--model", str(models),
                "--inject-failure", "1@10"] + dds_args(), "onboard.log")
    rc, log = groundstation(mission, ["--seed", "5", "--timeout", "30"], 90)
    onboard_log = (TMP / "onboard.log").read_text()
    if "swarm-onboard[1]: failed: injected failure at step 10" not in onboard_log:
        fail(f"UAV 1 did not fail:\n{onboard_log}")
    s = summary()
    if s["steps"] != 60:
        fail(f"mission not completed after the failure: {s['outcome']}, {s['steps']} steps")
    u = s["uavs"][1]
    if u["alive"] or u["lost_at_step"] < 10 or u["failsafe_steps"] < 10:
        fail(f"the failed UAV is not lost from step 10 on: {u}")
    for i in (0, 2):
        if not s["uavs"][i]["alive"] or s["uavs"][i]["failsafe_steps"]:
            fail(f"UAV {i} of the same process did not fly on: {s['uavs'][i]}")
    print(f"UAV 1 failed at step 10, lost at step {u['lost_at_step']}; UAVs 0 and 2 flew 60 steps")


def test_discovery_server():
    """The ground station is the Discovery Server, its 6 UAVs (2 processes) its clients."""
    mission, models = navigate(6, 20, "  mode: lockstep\n")
    rc, log = groundstation(mission, ["--launch-onboard", "--models", str(models),
                                      "--uavs-per-process", "3", "--discovery", "server",
                                      "--timeout", "30"], 90)
    if rc not in (0, 1):
        fail(f"exit status {rc}:\n{log}")
    all_flown(summary(), 6, 20)
    ready = [line for line in log.splitlines() if line.startswith("ready_s=")]
    if not ready or float(ready[0].split("=")[1]) <= 0:
        fail(f"no ready_s line:\n{log}")
    print(ready[0])


def ctl(args, timeout):
    return subprocess.run([str(BIN / "swarm-ctl")] + dds_args() + ["--timeout", str(timeout)] +
                          args, capture_output=True, text=True, timeout=timeout + 30)


def test_ctl_discovery_server():
    """swarm-ctl --discovery client reaches a mission flown with the Discovery Server: it
    prints the live status and aborts the mission; with simple discovery it finds no
    ground station there (the server answers its clients only)."""
    mission, models = navigate(3, 600, "  mode: realtime\n  rate_hz: 20\n")
    gs = CASE.spawn([str(BIN / "swarm-groundstation"), "--mission", str(mission), "--out",
                     str(TMP / "out"), "--launch-onboard", "--models", str(models),
                     "--uavs-per-process", "3", "--discovery", "server", "--timeout", "30"]
                    + dds_args(), "gs.log")
    # Until the mission flies (the first answer may come while the UAVs are awaited).
    for _ in range(10):
        status = ctl(["--discovery", "client", "status"], 30)
        if status.returncode != 0 or "mission_id=" not in status.stdout:
            fail(f"swarm-ctl --discovery client status: {status.returncode}\n{status.stdout}"
                 f"{status.stderr}\n" + CASE.text("gs.log"))
        if "outcome=running" in status.stdout:
            break
    else:
        fail(f"the mission never showed as running:\n{status.stdout}")
    simple = ctl(["abort"], 2)
    if simple.returncode != 1 or "no ground station" not in simple.stderr:
        fail(f"swarm-ctl with simple discovery reached the server's mission: "
             f"{simple.returncode} {simple.stdout}{simple.stderr}")
    abort = ctl(["--discovery", "client", "abort"], 30)
    if abort.returncode != 0:
        fail(f"swarm-ctl --discovery client abort: {abort.returncode}\n{abort.stdout}"
             f"{abort.stderr}")
    CASE.finish(gs, 30)
    s = summary()
    if s["outcome"] != "aborted" or s["steps"] >= 600:
        fail(f"mission not aborted by swarm-ctl: {s['outcome']}, {s['steps']} steps")
    print(f"swarm-ctl (client) saw the mission and aborted it at step {s['steps']}")


def fifo_permitted():
    """Whether this user may put a process under SCHED_FIFO (root in CI)."""
    probe = subprocess.run([sys.executable, "-c", "import os; os.sched_setscheduler(0, "
                            "os.SCHED_FIFO, os.sched_param(1))"], capture_output=True)
    return probe.returncode == 0


def thread_policies(pid):
    """(policy, rt_priority) of every thread of `pid`, from /proc/PID/task/*/stat (fields 41
    and 40); {} once it is gone."""
    out = {}
    try:
        for tid in os.listdir(f"/proc/{pid}/task"):
            fields = open(f"/proc/{pid}/task/{tid}/stat").read().rsplit(")", 1)[1].split()
            out[int(tid)] = (int(fields[38]), int(fields[37]))
    except (OSError, IndexError, ValueError):
        return {}
    return out


def children_of(pid):
    try:
        return [int(c) for c in open(f"/proc/{pid}/task/{pid}/children").read().split()]
    except OSError:
        return []


def test_rt_priority():
    """--rt-priority 5: where SCHED_FIFO is permitted, the ground station and its 4 UAVs (2
    processes) say so and every one of their threads, DDS's included, runs under SCHED_FIFO
    (policy 1) at priority 5 while the mission flies, and every UAV flies every step; where
    it is not, the ground station refuses with the reason and starts nothing."""
    mission, models = navigate(4, 60, "  mode: realtime\n  rate_hz: 20\n")
    extra = ["--launch-onboard", "--models", str(models), "--uavs-per-process", "2",
             "--rt-priority", "5", "--timeout", "30"]
    if not fifo_permitted():
        rc, log = groundstation(mission, extra, 30)
        if rc != 2 or "--rt-priority 5: sched_setscheduler(SCHED_FIFO): Operation not " \
                      "permitted" not in log or "swarm-onboard[" in log:
            fail(f"not refused with the reason (status {rc}):\n{log}")
        print("SCHED_FIFO not permitted here: refused with the reason, nothing started")
        return
    gs = CASE.spawn([str(BIN / "swarm-groundstation"), "--mission", str(mission), "--out",
                     str(TMP / "out")] + extra + dds_args(), "gs.log")
    seen = {}
    while gs.poll() is None and len(seen) < 3:
        if "every UAV ready" in CASE.text("gs.log"):
            kids = children_of(gs.pid)
            for pid in [gs.pid] + kids:
                seen.setdefault(pid, thread_policies(pid))
            if len(kids) < 2:
                fail(f"{len(kids)} onboard processes under the ground station, expected 2")
        time.sleep(0.2)
    rc = CASE.finish(gs, 60)
    log = CASE.text("gs.log")
    if rc not in (0, 1):
        fail(f"exit status {rc}:\n{log}")
    for who in ["swarm-groundstation", "swarm-onboard[0-1]", "swarm-onboard[2-3]"]:
        if f"{who}: scheduling: SCHED_FIFO priority 5" not in log:
            fail(f"no 'SCHED_FIFO priority 5' from {who}:\n{log}")
    if len(seen) < 3 or not all(seen.values()):
        fail(f"the threads of 3 processes not read while flying: {seen}")
    other = {pid: t for pid, t in seen.items() if any(p != (1, 5) for p in t.values())}
    if other:
        fail(f"threads not under SCHED_FIFO priority 5: {other}")
    all_flown(summary(), 4, 60)
    print(f"{sum(len(t) for t in seen.values())} threads in 3 processes, all SCHED_FIFO 5; "
          "4 UAVs flew 60 steps")


def main():
    cases = {"too_large": test_too_large, "packed": test_packed, "uav_failure": test_uav_failure,
             "discovery_server": test_discovery_server,
             "ctl_discovery_server": test_ctl_discovery_server, "rt_priority": test_rt_priority}
    CASE.run(f"scale_{NAME} (domain {DOMAIN})", cases[NAME])


if __name__ == "__main__":
    main()
