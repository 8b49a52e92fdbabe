#!/usr/bin/env python3
"""Loopback tests of the secure runtime and of deploying models over the air.

Fresh processes on this host only, each test on its own DDS domain and topic prefix, every
wait bounded by a timeout. The keystore is made at test time in the build tree (fixture
secure_keys). Models are small random-weight actors made with `swarm-model random`.
Usage: secure_test.py BIN_DIR SOURCE_DIR KEYSTORE TEST_NAME
"""
import json
import os
import pathlib
import signal
import subprocess
import sys
import time

from case_runner import Case, domain_base, random_models  # noqa: E402  (tests/dds/case_runner.py)

BIN, SRC, KEYS, NAME = (pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]),
                        pathlib.Path(sys.argv[3]), sys.argv[4])
OFFSETS = {"lockstep": 0, "deploy_fly": 1, "deploy_refused": 2, "idle_stop": 3,
           "unicast_discovery": 4}
# SWARM_TEST_DOMAIN_BASE (default 0) plus a per-PID slot, as in loopback_test.py.
DOMAIN = (domain_base() + (os.getpid() % 19) * 12 + OFFSETS[NAME]) % 233
PREFIX = f"secure_{NAME}_{os.getpid()}"
CASE = Case(NAME, SRC, DOMAIN, PREFIX, f"swarm_secure_{NAME}_", keys=KEYS)
TMP = CASE.tmp
fail, dds_args, spawn, wait_for_line = CASE.fail, CASE.dds_args, CASE.spawn, CASE.wait_for_line
log_text = CASE.text


def make_models(name, seed):
    return random_models(BIN / "swarm-model", TMP / name, "navigate", [("uav", 18)] * 3, seed)


def groundstation(out, extra, secure=True, log="gs.log"):
    mf = SRC / "config" / "missions" / "navigate.yaml"
    p = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mf), "--seed", "7",
               "--out", str(TMP / out), "--timeout", "30"] + extra + dds_args(secure), log)
    try:
        rc = p.wait(timeout=90)
    except subprocess.TimeoutExpired:
        fail(f"ground station timed out; log:\n{log_text(log)}")
    return rc, json.loads((TMP / out / "summary.json").read_text()) if (TMP / out).exists() else None


def check_clean(s, what):
    if s is None or s["steps"] != 25 or s["outcome"] not in ("succeeded", "failed"):
        fail(f"{what}: mission did not complete: {s}")
    if any(not u["alive"] or u["failsafe_steps"] or u["rejected_actions"] for u in s["uavs"]):
        fail(f"{what}: a UAV was lost, flown with failsafe or rejected: {s['uavs']}")


def test_lockstep():
    """A secure lockstep mission equals the insecure one bit for bit."""
    models = make_models("models", 100)
    t0 = time.monotonic()
    _, secure = groundstation("secure", ["--launch-onboard", "--models", str(models)])
    t_secure = time.monotonic() - t0
    check_clean(secure, "secure")
    if "rejected_unauthorised=0" not in log_text("gs.log"):
        fail("secure run refused samples of its own UAVs:\n" + log_text("gs.log"))
    t0 = time.monotonic()
    _, plain = groundstation("plain", ["--launch-onboard", "--models", str(models)], secure=False,
                             log="gs_plain.log")
    t_plain = time.monotonic() - t0
    check_clean(plain, "plain")
    a = (TMP / "secure" / "trajectory.csv").read_bytes()
    b = (TMP / "plain" / "trajectory.csv").read_bytes()
    if a != b or len(a) < 1000:
        fail("the secure trajectory differs from the insecure one")
    print(f"secure and plain trajectory.csv identical ({len(a)} bytes); mission wall time "
          f"secure {t_secure:.2f} s, plain {t_plain:.2f} s")


def keygen():
    prefix = TMP / "operator"
    subprocess.run([str(BIN / "swarm-ctl"), "keygen", "--out", str(prefix)], check=True,
                   stdout=subprocess.DEVNULL, timeout=30)
    return prefix


def start_onboards(models, key_prefix):
    store = TMP / "store"
    store.mkdir(exist_ok=True)
    for i in range(3):
        spawn([str(BIN / "swarm-onboard"), "--uav", str(i), "--model",
               str(models / f"agent{i}.actor"), "--operator-key", f"{key_prefix}.pub",
               "--model-store", str(store)] + dds_args(), f"onboard{i}.log")
    for i in range(3):
        if not wait_for_line(f"onboard{i}.log", "ready", 30):
            fail(f"UAV {i} not ready:\n{log_text(f'onboard{i}.log')}")
    return store


def ctl(args, timeout=30):
    return subprocess.run([str(BIN / "swarm-ctl")] + dds_args() + ["--timeout", "20"] + args,
                          capture_output=True, text=True, timeout=timeout)


def offline_matches(models, out):
    dump = TMP / f"eval_{out}"
    subprocess.run([str(BIN / "swarm-trainer"), "eval", "--models", str(models), "--mission",
                    str(SRC / "config" / "missions" / "navigate.yaml"), "--episodes", "1",
                    "--seed", "7", "--dump", str(dump)],
                   check=True, stdout=subprocess.DEVNULL, timeout=60)
    if (dump / "trajectories.csv").read_bytes() != (TMP / out / "trajectory.csv").read_bytes():
        fail(f"the mission in {out} did not fly the models of {models.name}")


def test_deploy_fly():
    """Deploy new models to 3 UAVs, then a mission requiring them flies them. The new
    models are the shipped ones (about 80 KB each, the size of a trained actor)."""
    old, new = make_models("old", 100), SRC / "models" / "navigate"
    key = keygen()
    store = start_onboards(old, key)
    r = ctl(["deploy", "--version", "1", "--models", str(new), "--key", f"{key}.key"])
    print(r.stdout.strip())
    if r.returncode != 0 or "deployed=3/3" not in r.stdout:
        fail(f"deploy failed ({r.returncode}): {r.stdout}\n{r.stderr}")
    for i in range(3):
        if (store / f"agent{i}.actor").read_bytes() != (new / f"agent{i}.actor").read_bytes():
            fail(f"UAV {i} did not store the deployed model")
    rc, s = groundstation("out", ["--require-models", str(new)])
    check_clean(s, "after deploy")
    offline_matches(new, "out")
    seconds = [l for l in r.stdout.splitlines() if l.startswith("deploy_seconds=")]
    print(f"3 models deployed and active: {seconds[0] if seconds else '?'}")


def test_deploy_refused():
    """Tampered, unsigned, foreign-key and wrong-mission models are refused; the old ones fly."""
    old, new = make_models("old", 100), make_models("new", 200)
    key = keygen()
    store = start_onboards(old, key)
    other = TMP / "other"
    subprocess.run([str(BIN / "swarm-ctl"), "keygen", "--out", str(other)], check=True,
                   stdout=subprocess.DEVNULL, timeout=30)
    forge = [str(BIN / "loopback_deploy_forge")] + dds_args() + ["--run-for", "20"]
    cases = [("tampered", 0, f"{key}.key", "bad signature"),
             ("unsigned", 1, None, "bad signature"),
             ("foreign-key", 2, f"{other}.key", "bad signature")]
    for mode, uav, k, why in cases:
        args = forge + ["--mode", mode, "--uav", str(uav), "--model", str(new / f"agent{uav}.actor")]
        r = subprocess.run(args + (["--key", k] if k else []), capture_output=True, text=True,
                           timeout=40)
        if r.returncode != 0 or why not in r.stdout:
            fail(f"{mode} model to UAV {uav} not refused ({r.returncode}): {r.stdout}{r.stderr}")
        print(f"{mode}: {r.stdout.strip()}")
    # A correctly signed model of another mission (roundup pursuer) does not fit.
    wrong = TMP / "wrong"
    wrong.mkdir()
    subprocess.run([str(BIN / "swarm-model"), "random", "--out", str(wrong / "agent0.actor"),
                    "--mission", "roundup", "--role", "pursuer", "--agent", "0", "--agents", "4",
                    "--obs", "16", "--seed", "5"], check=True, stdout=subprocess.DEVNULL, timeout=30)
    r = ctl(["deploy", "--version", "1", "--models", str(wrong), "--uav", "0", "--key", f"{key}.key"])
    if r.returncode == 0 or "uav0=refused" not in r.stdout or "does not fit" not in r.stdout:
        fail(f"wrong-mission model not refused: {r.stdout}{r.stderr}")
    print(r.stdout.strip())
    for i in range(3):
        if (store / f"agent{i}.actor").exists():
            fail(f"a refused model was stored for UAV {i}")
        if "refused" not in log_text(f"onboard{i}.log"):
            fail(f"UAV {i} did not log why it refused")
    rc, s = groundstation("out", ["--require-models", str(old)])
    check_clean(s, "after refused deploys")
    offline_matches(old, "out")


def cpu_seconds(pid):
    """User + system CPU time of a process so far (/proc/PID/stat fields 14 and 15)."""
    fields = pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def test_idle_stop():
    """A secure onboard waiting for a mission, next to a participant of a foreign CA whose
    handshakes keep failing: it stays nearly idle and exits 0 within 3 s of SIGTERM. (Seen
    once: an idle secure onboard ignored SIGTERM for more than 10 s at 33% CPU.)"""
    models = make_models("models", 100)
    foreign = KEYS.parent / "foreign"
    rogue = spawn([str(BIN / "swarm-onboard"), "--uav", "0", "--model", str(models / "agent0.actor"),
                   "--security", str(foreign)] + dds_args(secure=False), "rogue.log")
    uav = spawn([str(BIN / "swarm-onboard"), "--uav", "0", "--model", str(models / "agent0.actor")]
                + dds_args(), "onboard0.log")
    if not wait_for_line("onboard0.log", "ready", 30):
        fail(f"the secure onboard did not start:\n{log_text('onboard0.log')}")
    time.sleep(1.0)  # idle on purpose: the CPU it uses while waiting is what is measured
    c0, t0 = cpu_seconds(uav.pid), time.monotonic()
    time.sleep(2.0)
    cpu = (cpu_seconds(uav.pid) - c0) / (time.monotonic() - t0)
    uav.send_signal(signal.SIGTERM)
    t_term = time.monotonic()
    try:
        rc = uav.wait(timeout=3)
    except subprocess.TimeoutExpired:
        fail(f"still running 3 s after SIGTERM (CPU {cpu:.0%} while idle):\n"
             + log_text("onboard0.log"))
    took = time.monotonic() - t_term
    if rc != 0 or "stopped" not in log_text("onboard0.log"):
        fail(f"exit status {rc} after SIGTERM:\n{log_text('onboard0.log')}")
    if cpu > 0.25:
        fail(f"an idle secure onboard used {cpu:.0%} of a CPU")
    rogue.send_signal(signal.SIGTERM)
    print(f"figure idle_stop: idle secure onboard used {cpu:.1%} of a CPU, exited 0 "
          f"{took:.2f} s after SIGTERM")


def udp_ports(pid):
    """Local UDP ports of the sockets process `pid` holds (/proc/PID/fd, /proc/net/udp)."""
    inodes = set()
    for fd in pathlib.Path(f"/proc/{pid}/fd").iterdir():
        try:
            link = os.readlink(fd)
        except OSError:
            continue
        if link.startswith("socket:["):
            inodes.add(link[8:-1])
    ports = set()
    for table in ("/proc/net/udp", "/proc/net/udp6"):
        for line in pathlib.Path(table).read_text().splitlines()[1:]:
            f = line.split()
            if f[9] in inodes:
                ports.add(int(f[1].rsplit(":", 1)[1], 16))
    return ports


def test_unicast_discovery():
    """Participant discovery is unicast only (config/qos/swarm_profiles.xml): no process
    opens the domain's metatraffic multicast port 7400 + 250 D, where each announcement
    also arrived on a second receive thread, the cause of the secure startup flake
    (docs/checks.md, "One UAV never discovered"); each holds a metatraffic unicast port of
    the domain, and three secure UAVs started at once with their ground station fly."""
    models = make_models("models", 100)
    uavs = [spawn([str(BIN / "swarm-onboard"), "--uav", str(i), "--model",
                   str(models / f"agent{i}.actor")] + dds_args(), f"onboard{i}.log")
            for i in range(3)]
    _, s = groundstation("out", [])
    check_clean(s, "unicast discovery")
    multicast, first = 7400 + 250 * DOMAIN, 7410 + 250 * DOMAIN
    for i, p in enumerate(uavs):
        ports = udp_ports(p.pid)
        if multicast in ports:
            fail(f"UAV {i} listens on the metatraffic multicast port {multicast}: {sorted(ports)}")
        if not any(first <= q < first + 200 for q in ports):
            fail(f"UAV {i} holds no metatraffic unicast port of domain {DOMAIN}: {sorted(ports)}")
    print(f"3 secure UAVs and their ground station started at once and flew 25 steps; no "
          f"socket on port {multicast} (metatraffic multicast of domain {DOMAIN})")


def main():
    cases = {"lockstep": test_lockstep, "deploy_fly": test_deploy_fly,
         "deploy_refused": test_deploy_refused, "idle_stop": test_idle_stop,
         "unicast_discovery": test_unicast_discovery}
    CASE.run(f"{NAME} (domain {DOMAIN})", cases[NAME])


if __name__ == "__main__":
    main()
