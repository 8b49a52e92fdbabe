#!/usr/bin/env python3
"""Stress tool (not a ctest): starts a ground station and three swarm-onboard processes at
once, RUNS times, and counts the runs in which a UAV was never seen (the startup flake of
docs/checks.md, "One UAV never discovered"). Each run is a 25-step lockstep navigate mission
with random actors on domain SWARM_TEST_DOMAIN_BASE (default 200) + run % 16, its own topic
prefix, a 15 s ready timeout. The logs of failed runs are kept and named.
Usage: startup_repro.py BIN_DIR SOURCE_DIR KEYSTORE RUNS secure|plain
         [--launch] [--stagger S] [--qos FILE]
  --launch   the ground station starts the UAVs (--launch-onboard), as secure_lockstep
  --stagger  S seconds between the starts of the processes (default 0)
  --qos      another QoS profile file (default: config/qos/swarm_profiles.xml)
Prints one line per run and a last line "RESULT ...: N failures of M runs".
"""
import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

from case_runner import random_models, stop  # noqa: E402  (tests/dds/case_runner.py)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("bin", type=pathlib.Path)
    ap.add_argument("src", type=pathlib.Path)
    ap.add_argument("keys")
    ap.add_argument("runs", type=int)
    ap.add_argument("mode", choices=["secure", "plain"])
    ap.add_argument("--launch", action="store_true")
    ap.add_argument("--stagger", type=float, default=0.0)
    ap.add_argument("--qos", type=pathlib.Path)
    a = ap.parse_args()
    base = int(os.environ.get("SWARM_TEST_DOMAIN_BASE", "200"))
    qos = a.qos or a.src / "config" / "qos" / "swarm_profiles.xml"
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="swarm_startup_repro_"))
    models = random_models(a.bin / "swarm-model", tmp / "models", "navigate", [("uav", 18)] * 3, 100)
    fails = 0
    for i in range(a.runs):
        d = tmp / f"run{i:04d}"
        d.mkdir()
        domain = base + i % 16
        common = ["--domain", str(domain), "--qos", str(qos), "--topic-prefix",
                  f"startup_repro_{os.getpid()}_{i}"]
        if a.mode == "secure":
            common += ["--security", a.keys]
        gs_args = [str(a.bin / "swarm-groundstation"), "--mission",
                   str(a.src / "config" / "missions" / "navigate.yaml"), "--seed", "7",
                   "--out", str(d / "out"), "--timeout", "15"] + common
        if a.launch:
            gs_args += ["--launch-onboard", "--models", str(models)]
        t0 = time.monotonic()
        gs = subprocess.Popen(gs_args, stdout=open(d / "gs.log", "w"), stderr=subprocess.STDOUT)
        uavs = []
        if not a.launch:
            for u in range(3):
                time.sleep(a.stagger)
                uavs.append(subprocess.Popen(
                    [str(a.bin / "swarm-onboard"), "--uav", str(u), "--model",
                     str(models / f"agent{u}.actor")] + common,
                    stdout=open(d / f"uav{u}.log", "w"), stderr=subprocess.STDOUT))
        try:
            gs.wait(timeout=60)
        except subprocess.TimeoutExpired:
            gs.kill()
            gs.wait()
        took = time.monotonic() - t0
        stop(uavs)
        try:
            s = json.loads((d / "out" / "summary.json").read_text())
            ok, err = s["steps"] == 25, s.get("error", "")
        except (OSError, ValueError, KeyError) as e:
            ok, err = False, f"no summary ({e})"
        if ok:
            shutil.rmtree(d, ignore_errors=True)
        else:
            fails += 1
            err += f" (logs in {d})"
        print(f"run {i} domain {domain} {'ok' if ok else 'FAILED'} {took:.1f} s {err}", flush=True)
    print(f"RESULT {a.mode}{' launch' if a.launch else ''} stagger {a.stagger} qos {qos.name}: "
          f"{fails} failures of {a.runs} runs", flush=True)
    if fails == 0:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
