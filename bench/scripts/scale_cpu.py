#!/usr/bin/env python3
"""One realtime navigate mission flown by swarm-groundstation --launch-onboard, with the CPU
of the ground station and of its onboard processes from "every UAV ready" to the end, read
from /proc/PID/stat (docs/scale.md, "Where the time goes"). Prints one line: the mission's
missed deadlines and step times, the ground station's phases (its own key=value output), the
CPU seconds and shares of one core, and the load average.
Usage: scale_cpu.py BIN_DIR QOS_XML MODELS_DIR N RATE_HZ UAVS_PER_PROCESS DOMAIN [STEPS [RT]]
MODELS_DIR holds agent<i>.actor for i < N (swarm-model random, as swarm-bench makes them).
RT > 0 flies with swarm-groundstation --rt-priority RT (SCHED_FIFO; 0 or none: not)."""
import os
import pathlib
import subprocess
import sys
import tempfile
import time

BIN, QOS, MODELS = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3]
N, RATE, PER, DOMAIN = int(sys.argv[4]), float(sys.argv[5]), int(sys.argv[6]), int(sys.argv[7])
STEPS = int(sys.argv[8]) if len(sys.argv) > 8 else 1000
RT = int(sys.argv[9]) if len(sys.argv) > 9 else 0
TMP = pathlib.Path(tempfile.mkdtemp(prefix="swarm_scale_cpu_"))
TICK = os.sysconf("SC_CLK_TCK")


def cpu(pid):
    """utime + stime of `pid` in s, or None when it is gone."""
    try:
        fields = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / TICK
    except (OSError, IndexError, ValueError):
        return None


def children(parent):
    out = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                if int(open(f"/proc/{d}/stat").read().rsplit(")", 1)[1].split()[1]) == parent:
                    out.append(int(d))
            except (OSError, IndexError, ValueError):
                pass
    return out


def main():
    mission = TMP / "mission.yaml"
    mission.write_text(f"mission: navigate\nworld:\n  uavs: {N}\n  landmarks: {N}\nrun:\n"
                       f"  mode: realtime\n  rate_hz: {RATE}\n  steps: {STEPS}\n"
                       "  ready_timeout: 120\n")
    log = TMP / "gs.log"
    args = [str(BIN / "swarm-groundstation"), "--mission", str(mission), "--launch-onboard",
            "--models", MODELS, "--domain", str(DOMAIN), "--qos", QOS,
            "--uavs-per-process", str(PER)] + (["--rt-priority", str(RT)] if RT > 0 else [])
    with open(log, "w") as err:
        p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=err, text=True)
        first, last, t_ready = {}, {}, None
        while p.poll() is None:
            time.sleep(0.1)
            if t_ready is None and "every UAV ready" in log.read_text():
                t_ready = time.monotonic()
                first = {pid: cpu(pid) for pid in [p.pid] + children(p.pid)}
            if t_ready is not None:
                for pid in [p.pid] + children(p.pid):
                    c = cpu(pid)
                    if c is not None:
                        last[pid] = (c, time.monotonic())
        out = p.stdout.read()
    kv = dict(line.split("=", 1) for line in out.splitlines() if "=" in line)
    if t_ready is None or not last:
        print(f"error: the mission did not fly ({kv.get('error', 'no result')}); log {log}")
        return 1
    wall = max(t for _, t in last.values()) - t_ready
    gs = last[p.pid][0] - (first.get(p.pid) or 0.0)
    onboard = sum(c - (first.get(pid) or 0.0) for pid, (c, _) in last.items() if pid != p.pid)
    keys = ["missed_deadlines", "gs_overruns", "step_median_us", "step_p99_us", "ready_s",
            "phase_publish_us_median", "phase_advance_us_median", "phase_status_us_median",
            "phase_hooks_us_median", "polls_per_step_median", "loop_cpu_s", "flight_cpu_s"]
    print(f"n={N} rate={RATE:g} per_process={PER} rt_priority={RT} " +
          " ".join(f"{k}={kv.get(k)}" for k in keys) +
          f" wall_s={wall:.1f} gs_cpu_s={gs:.2f} ({100 * gs / wall:.0f}% of a core)"
          f" onboard_cpu_s={onboard:.2f} ({100 * onboard / wall:.0f}%)"
          f" load1={os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
