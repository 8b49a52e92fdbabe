#!/usr/bin/env python3
"""Missions across two "hosts": network namespaces joined by a veth pair (root only).

The ground station runs in one namespace, the three UAVs in the other, with the multihost
participant profile (Fast DDS's own UDP transports and multicast discovery) and DDS
Security (the keystore of the secure_keys fixture). Every process gets a private /dev/shm,
so no data can bypass the veth through shared memory; nftables counters in the UAVs'
namespace prove the traffic crossed it. Loss and a link cut are nftables rules inside that
namespace (`numgen random mod 100 < N` drops, both directions). The test creates both
namespaces and removes them (which removes the veth and the rules with them); the host's
own interfaces and ruleset are never touched, and no address outside the namespaces is used.
Cases: lockstep (0%, 10% loss: bit-identical to a loopback run), realtime (10%: finishes,
misses counted), lockstep30 / realtime30 (the same at 30% loss), cut_lockstep (2 s without
any packet: finishes, bit-identical) and cut_realtime (finishes, misses counted).
Skipped (exit 77) only when not root or without `ip netns`. SWARM_NETNS_KEEP=1 keeps the
logs of a passed run too.
Usage: netns_test.py BIN_DIR SOURCE_DIR KEYSTORE CASE
"""
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import threading
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "dds"))
from case_runner import Case, domain_base, stop  # noqa: E402  (tests/dds/case_runner.py)

BIN, SRC, KEYS, NAME = (pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]),
                        pathlib.Path(sys.argv[3]), sys.argv[4])
MODELS = SRC / "models" / "navigate"
OFFSETS = {"lockstep": 0, "realtime": 1, "cut_lockstep": 2, "cut_realtime": 3, "lockstep30": 4,
           "realtime30": 5}
DOMAIN = (domain_base() + (os.getpid() % 19) * 12 + OFFSETS[NAME]) % 233
TAG = str(os.getpid() % 100000)
NS_GS, NS_UAV = f"swgs{TAG}", f"swuav{TAG}"
VETH_GS, VETH_UAV = f"vg{TAG}", f"vu{TAG}"
SUBNET = f"10.213.{os.getpid() % 250}"  # only inside the two namespaces
PREFIX = f"netns_{NAME}_{TAG}"
CASE = Case(NAME, SRC, DOMAIN, PREFIX, f"swarm_netns_{NAME}_", keys=KEYS)
TMP = CASE.tmp
fail, dds_args = CASE.fail, CASE.dds_args
ENV = dict(os.environ, SWARM_DDS_PARTICIPANT_PROFILE="swarm_participant_multihost")
# The ground station's ready timeout, s. Secure discovery across the lossy veth is slow: at
# 30% loss every UAV was ready after 12-63 s in 25 runs of realtime30 (2026-12-16, most
# 15-35 s), and in 1 of 6 more runs, under a parallel build, one UAV was not seen within the
# 90 s this used to be. What the cases check is the flight, not how fast discovery is.
READY_TIMEOUT = 240


def sh(args, ns=None, check=True, stdin=None):
    cmd = (["ip", "netns", "exec", ns] if ns else []) + args
    r = subprocess.run(cmd, input=stdin, capture_output=True, text=True, timeout=30)
    if check and r.returncode != 0:
        fail(f"{' '.join(cmd)}: {r.stderr.strip()}")
    return r


def skip_unless_possible():
    if os.geteuid() != 0:
        print("SKIP: the network-namespace tests need root (ip netns, nft, mount)")
        sys.exit(77)
    if shutil.which("ip") is None or subprocess.run(["ip", "netns", "list"],
                                                    capture_output=True).returncode != 0:
        print("SKIP: no `ip netns` on this system (iproute2)")
        sys.exit(77)
    if shutil.which("nft") is None:
        fail("nft not found: install nftables (scripts/common.sh lists it)")


def make_hosts():
    sh(["ip", "netns", "add", NS_GS])
    sh(["ip", "netns", "add", NS_UAV])
    sh(["ip", "link", "add", VETH_GS, "netns", NS_GS, "type", "veth", "peer", "name", VETH_UAV,
        "netns", NS_UAV])
    for ns, dev, host in ((NS_GS, VETH_GS, 1), (NS_UAV, VETH_UAV, 2)):
        sh(["ip", "-n", ns, "addr", "add", f"{SUBNET}.{host}/24", "dev", dev])
        sh(["ip", "-n", ns, "link", "set", dev, "up"])
        sh(["ip", "-n", ns, "link", "set", "lo", "up"])
        # Participant discovery is multicast: route it over the veth.
        sh(["ip", "-n", ns, "route", "add", "224.0.0.0/4", "dev", dev])
    # Counters of everything crossing the veth, then (per mission) the loss rules.
    sh(["nft", "-f", "-"], NS_UAV, stdin=f"""
table inet swarm_net {{
  chain in {{ type filter hook input priority 0; policy accept; iifname "{VETH_UAV}" counter; }}
  chain out {{ type filter hook output priority 0; policy accept; oifname "{VETH_UAV}" counter; }}
}}
""")


def remove_hosts():
    for ns in (NS_GS, NS_UAV):
        subprocess.run(["ip", "netns", "del", ns], capture_output=True, timeout=30)


def set_loss(percent):
    sh(["nft", "delete", "table", "inet", "swarm_loss"], NS_UAV, check=False)
    if percent == 0:
        return
    sh(["nft", "-f", "-"], NS_UAV, stdin=f"""
table inet swarm_loss {{
  chain in {{ type filter hook input priority 10; policy accept;
    iifname "{VETH_UAV}" numgen random mod 100 < {percent} counter drop; }}
  chain out {{ type filter hook output priority 10; policy accept;
    oifname "{VETH_UAV}" numgen random mod 100 < {percent} counter drop; }}
}}
""")


def cut_link(seconds):
    """Drops every packet on the veth for `seconds`, then restores the link."""
    sh(["nft", "-f", "-"], NS_UAV, stdin=f"""
table inet swarm_cut {{
  chain in {{ type filter hook input priority -10; policy accept; iifname "{VETH_UAV}" drop; }}
  chain out {{ type filter hook output priority -10; policy accept; oifname "{VETH_UAV}" drop; }}
}}
""")
    time.sleep(seconds)  # the fault itself lasts this long (not a synchronisation)
    sh(["nft", "delete", "table", "inet", "swarm_cut"], NS_UAV)


def veth_packets():
    out = sh(["nft", "list", "table", "inet", "swarm_net"], NS_UAV).stdout
    return sum(int(w.split()[0]) for w in out.split("packets ")[1:])


def in_host(ns, args):
    # ip netns exec gives the command its own mount namespace: a private /dev/shm there.
    return ["ip", "netns", "exec", ns, "sh", "-c",
            'mount -t tmpfs -o size=64m tmpfs /dev/shm && exec "$@"', "sh"] + args


def spawn(args, log, env=ENV):
    return CASE.spawn(args, log, env)


def mission_file(steps, action_timeout=None):
    text = (SRC / "config" / "missions" / "navigate.yaml").read_text()
    text = text.replace("  steps: 0 ", f"  steps: {steps} ", 1)
    if action_timeout is not None:
        text = text.replace("  action_timeout: 2 ", f"  action_timeout: {action_timeout} ", 1)
    path = TMP / f"navigate_{steps}_{action_timeout}.yaml"
    path.write_text(text)
    return path


def fly(label, mode, steps=25, during=None, action_timeout=None):
    """One mission across the two hosts; returns its summary and trajectory."""
    uavs = [spawn(in_host(NS_UAV, [str(BIN / "swarm-onboard"), "--uav", str(i), "--model",
                                   str(MODELS / f"agent{i}.actor")] + dds_args()),
                  f"{label}_uav{i}.log") for i in range(3)]
    out = TMP / label
    gs = spawn(in_host(NS_GS, [str(BIN / "swarm-groundstation"), "--mission",
                               str(mission_file(steps, action_timeout)), "--seed", "7",
                               "--mode", mode,
                               "--rate", "10", "--out", str(out), "--timeout",
                               str(READY_TIMEOUT)]
                       + dds_args()), f"{label}_gs.log")
    if during:
        # The fault starts once the mission flies (the ground station says so).
        log = TMP / f"{label}_gs.log"
        until = time.monotonic() + 60
        while "; flying" not in log.read_text() and gs.poll() is None and time.monotonic() < until:
            time.sleep(0.02)
        threading.Thread(target=during, daemon=True).start()
    try:
        gs.wait(timeout=READY_TIMEOUT + 60)
    except subprocess.TimeoutExpired:
        fail(f"{label}: the ground station did not finish; log:\n"
             + (TMP / f"{label}_gs.log").read_text())
    t_stop = time.monotonic()
    if stop(uavs):
        fail(f"{label}: an onboard process ignored SIGTERM for 5 s (killed)")
    print(f"{label}: every onboard exited {time.monotonic() - t_stop:.2f} s after SIGTERM")
    summary = out / "summary.json"
    if not summary.exists():
        fail(f"{label}: no summary; log:\n" + (TMP / f"{label}_gs.log").read_text())
    s = json.loads(summary.read_text())
    if s["steps"] != steps or s["outcome"] not in ("succeeded", "failed"):
        fail(f"{label}: the mission did not finish: outcome {s['outcome']}, {s['steps']} steps")
    missed = sum(u["missed_deadlines"] for u in s["uavs"])
    if missed != s["missed_deadlines"]:
        fail(f"{label}: missed deadlines {s['missed_deadlines']} but the UAVs sum to {missed}")
    gs_log = (TMP / f"{label}_gs.log").read_text()
    ready = re.search(r"every UAV ready after ([0-9.]+) s", gs_log)
    # Ground station lost (and back) as each onboard saw it: a lossy link can lapse the
    # mission writer's liveliness; the onboard must resume when it comes back.
    uav_logs = [(TMP / f"{label}_uav{i}.log").read_text() for i in range(3)]
    held = sum(t.count("ground station of mission") - t.count(" back (") for t in uav_logs)
    back = sum(t.count(" back (") for t in uav_logs)
    print(f"{label}: {s['steps']} steps, missed {missed}, failsafe "
          f"{sum(u['failsafe_steps'] for u in s['uavs'])}, step p99 "
          f"{s['step_time_us']['p99'] / 1000:.1f} ms, alive "
          f"{[u['alive'] for u in s['uavs']]}, ready after {ready.group(1) if ready else '?'} s, "
          f"ground station lost on board {held}x, back {back}x, "
          f"lost/rejoined at the ground station {gs_log.count(' lost (liveliness) at step')}/"
          f"{gs_log.count(' rejoined at step')}")
    return s, (out / "trajectory.csv").read_bytes()


def loopback_reference(steps=25):
    """The same mission on this host's loopback (default profile, no namespaces)."""
    out = TMP / "loopback"
    p = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mission_file(steps)), "--seed",
               "7", "--mode", "lockstep", "--out", str(out), "--timeout", "40",
               "--launch-onboard", "--models", str(MODELS)] + dds_args(secure=False),
              "loopback_gs.log", env=dict(os.environ))
    if p.wait(timeout=120) != 0 and not (out / "trajectory.csv").exists():
        fail("loopback reference failed:\n" + (TMP / "loopback_gs.log").read_text())
    return (out / "trajectory.csv").read_bytes()


def clean(s, label):
    if any(not u["alive"] or u["failsafe_steps"] or u["missed_deadlines"] for u in s["uavs"]):
        fail(f"{label}: a UAV was lost or flown with failsafe: {s['uavs']}")


def test_lockstep(losses):
    reference = loopback_reference()
    before = veth_packets()
    for loss in losses:
        set_loss(loss)
        s, traj = fly(f"lockstep_{loss}", "lockstep")
        clean(s, f"lockstep at {loss}% loss")
        if traj != reference or len(traj) < 1000:
            fail(f"lockstep at {loss}% loss: trajectory differs from the loopback run")
        if loss == 0:
            crossed = veth_packets() - before
            if crossed < 200:
                fail(f"only {crossed} packets crossed the veth: the traffic went another way")
            print(f"{crossed} packets crossed the veth")
    print(f"lockstep at {losses}% loss: trajectory.csv identical to the loopback run")


def test_realtime(losses):
    for loss in losses:
        set_loss(loss)
        s, _ = fly(f"realtime_{loss}", "realtime")
        if loss == 30 and s["missed_deadlines"] == 0:
            fail("30% loss in realtime and not one missed deadline counted")


def test_cut(mode):
    """A 2 s cut mid-mission (docs/runtime.md). Both sides see the other's liveliness lapse
    within about 0.5 s. Realtime: the mission goes on at its rate; UAVs flagged lost are
    flown with the failsafe action, the misses are counted, and they are back after the cut.
    Lockstep: each step waits for the UAVs alive when it started, up to action_timeout (5 s
    here, more than the cut), so the step in flight waits across the cut and the trajectory
    equals the loopback run's byte for byte."""
    # Long enough that the cut (from the start of the steps) falls inside the mission:
    # lockstep flies a step in about 3 ms here, realtime in 100.
    steps = 2000 if mode == "lockstep" else 40
    timeout = 5 if mode == "lockstep" else None
    s, traj = fly(f"cut_{mode}", mode, steps=steps, during=lambda: cut_link(2.0),
                  action_timeout=timeout)
    hit = sum(u["failsafe_steps"] + u["missed_deadlines"] for u in s["uavs"])
    lost = [u["uav_id"] for u in s["uavs"] if not u["alive"]]
    stall = s["step_time_us"]["max"] / 1e6
    if lost:
        fail(f"a 2 s cut in {mode} left UAVs {lost} lost at the end: {s['uavs']}")
    if mode == "realtime":
        if hit == 0:
            fail(f"a 2 s cut in realtime left no failsafe or missed step: {s['uavs']}")
        print(f"cut in realtime: {hit} failsafe/missed UAV-steps, every UAV back at the end")
        return
    if stall < 1.5:
        fail(f"lockstep: the longest step took {stall:.2f} s: the cut did not fall in the mission")
    if traj != loopback_reference(steps) or hit:
        fail(f"lockstep across a 2 s cut: trajectory differs from the loopback run "
             f"(failsafe/missed UAV-steps {hit})")
    print(f"cut in lockstep: longest step {stall:.2f} s, 0 failsafe steps, trajectory.csv "
          f"identical to the loopback run")


def main():
    skip_unless_possible()
    cases = {"lockstep": lambda: test_lockstep((0, 10)),
             "realtime": lambda: test_realtime((10,)),
             "lockstep30": lambda: test_lockstep((30,)),
             "realtime30": lambda: test_realtime((30,)),
             "cut_lockstep": lambda: test_cut("lockstep"),
             "cut_realtime": lambda: test_cut("realtime")}

    def body():
        make_hosts()
        cases[NAME]()
    CASE.run(f"{NAME} (domain {DOMAIN}, namespaces {NS_GS} {NS_UAV})", body, after=remove_hosts,
             keep=bool(os.environ.get("SWARM_NETNS_KEEP")))


if __name__ == "__main__":
    main()
