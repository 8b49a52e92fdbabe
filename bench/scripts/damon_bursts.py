#!/usr/bin/env python3
"""Are a realtime mission's missed deadlines the kernel's DAMON at work? (docs/scale.md,
"Missed deadlines in bursts: the kernel's DAMON")

Flies one realtime navigate mission with swarm-groundstation --launch-onboard and random
actors while `perf record` traces when the kernel thread kdamond (DAMON, the kernel's data
access monitor; proactive reclaim on some VMs) runs. Then it lines the ground station's
steps.csv up with those runs (the ground station prints flight_start_monotonic_s; perf records
with CLOCK_MONOTONIC) and prints:
  kdamond_windows=  how often kdamond ran, its period (median gap) and CPU per run
  bursts=           steps where at least half of the UAVs missed the deadline (merged when
                    3 steps or fewer apart), and their period
  coincide=         bursts that began within -5..+40 ms of a kdamond run, against the share
                    expected by chance
Needs `perf` (Debian: linux-perf) and root (a system-wide trace). Without kdamond it still
prints the bursts. Nothing of the project is changed.
--stop-damon (a diagnosis, root): writes "off" to the first kdamond's sysfs state before the
flight and "on" after it (also on an error), so the same mission is flown without DAMON. The
restarted kdamond starts with few regions: for a minute or two it costs less than before.
Usage: damon_bursts.py [--stop-damon] BIN_DIR N RATE_HZ UAVS_PER_PROCESS DOMAIN [STEPS]
  e.g. damon_bursts.py build/bin 30 100 1 150"""
import csv
import os
import pathlib
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def usage(msg):
    print(f"damon_bursts.py: {msg}\n{__doc__.split('Usage: ', 1)[1]}", file=sys.stderr)
    sys.exit(2)


def kdamond_pids():
    out = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                if open(f"/proc/{d}/comm").read().startswith("kdamond"):
                    out.append(int(d))
            except OSError:
                pass
    return out


def kdamond_runs(data):
    """(start_s, end_s) of each time kdamond was on a CPU, from perf's sched_switch trace."""
    text = subprocess.run(["perf", "script", "-i", str(data), "-F", "time,trace"],
                          capture_output=True, text=True, check=True).stdout
    runs, start = [], None
    for line in text.splitlines():
        head, _, trace = line.partition(":")
        try:
            t = float(head.strip())
        except ValueError:
            continue
        if "next_comm=kdamond" in trace:
            start = t
        elif "prev_comm=kdamond" in trace and start is not None:
            runs.append((start, t))
            start = None
    return runs


def windows(runs, gap=0.05):
    """Runs less than `gap` s apart merged (one sampling pass): (start, end, cpu_s)."""
    out = []
    for a, b in runs:
        if out and a - out[-1][1] < gap:
            s, _, c = out[-1]
            out[-1] = (s, b, c + b - a)
        else:
            out.append((a, b, b - a))
    return out


DAMON_STATE = pathlib.Path("/sys/kernel/mm/damon/admin/kdamonds/0/state")


def main():
    stop_damon = "--stop-damon" in sys.argv[1:]
    if stop_damon:
        sys.argv.remove("--stop-damon")
        if not DAMON_STATE.exists() or DAMON_STATE.read_text().strip() != "on":
            usage(f"--stop-damon: {DAMON_STATE} is not 'on'")
    if len(sys.argv) < 6 or sys.argv[1] in ("-h", "--help"):
        usage("needs BIN_DIR N RATE_HZ UAVS_PER_PROCESS DOMAIN")
    bindir = pathlib.Path(sys.argv[1])
    try:
        n, rate, per, domain = int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
        steps = int(sys.argv[6]) if len(sys.argv) > 6 else 1000
    except ValueError as e:
        usage(f"bad number: {e}")
    if not (bindir / "swarm-groundstation").is_file():
        usage(f"no {bindir / 'swarm-groundstation'} (build first)")
    if shutil.which("perf") is None:
        usage("needs perf (Debian: apt install linux-perf)")
    root = pathlib.Path(__file__).resolve().parents[2]
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="swarm_damon_"))
    models = tmp / "models"
    models.mkdir()
    for i in range(n):  # random-weight actors, as swarm-bench makes them
        subprocess.run([str(bindir / "swarm-model"), "random", "--out", str(models / f"agent{i}.actor"),
                        "--mission", "navigate", "--role", "uav", "--agent", str(i), "--agents",
                        str(n), "--obs", str(4 + 2 * n + 4 * (n - 1)), "--seed", str(i + 1)],
                       check=True, stdout=subprocess.DEVNULL)
    mission = tmp / "mission.yaml"
    mission.write_text(f"mission: navigate\nworld:\n  uavs: {n}\n  landmarks: {n}\nrun:\n"
                       f"  mode: realtime\n  rate_hz: {rate:g}\n  steps: {steps}\n"
                       "  ready_timeout: 120\n")
    print(f"{time.strftime('%Y-%m-%d %H:%M:%S UTC', time.gmtime())} damon_bursts.py: {n} UAVs at "
          f"{rate:g} Hz, {per} per process, {steps} steps; load {os.getloadavg()[0]:.2f}; "
          f"kdamond pids {kdamond_pids() or 'none'}")
    for f in ("sample_us", "aggr_us"):
        p = pathlib.Path(f"/sys/kernel/mm/damon/admin/kdamonds/0/contexts/0/monitoring_attrs/intervals/{f}")
        if p.exists():
            print(f"damon_{f}={p.read_text().strip()}")
    data = tmp / "sched.data"
    perf = subprocess.Popen(["perf", "record", "-q", "-a", "-k", "CLOCK_MONOTONIC", "-e",
                             "sched:sched_switch", "--filter",
                             'prev_comm ~ "kdamond*" || next_comm ~ "kdamond*"',
                             "-o", str(data)],
                            stdout=subprocess.DEVNULL, stderr=open(tmp / "perf.log", "w"))
    time.sleep(1.0)
    if stop_damon:
        DAMON_STATE.write_text("off\n")
        print(f"damon: stopped for this flight ({DAMON_STATE} off)")
    out_dir = tmp / "out"
    try:
        gs = subprocess.run([str(bindir / "swarm-groundstation"), "--mission", str(mission),
                             "--launch-onboard", "--models", str(models), "--domain", str(domain),
                             "--qos", str(root / "config/qos/swarm_profiles.xml"),
                             "--uavs-per-process", str(per), "--out", str(out_dir)],
                            capture_output=True, text=True)
    finally:
        if stop_damon:
            DAMON_STATE.write_text("on\n")
            print(f"damon: started again ({DAMON_STATE} {DAMON_STATE.read_text().strip()})")
    perf.send_signal(2)  # SIGINT: perf writes its file and exits
    perf.wait(timeout=30)
    kv = dict(line.split("=", 1) for line in gs.stdout.splitlines() if "=" in line)
    if not (out_dir / "steps.csv").exists() or "flight_start_monotonic_s" not in kv:
        (tmp / "gs.log").write_text(gs.stderr)
        print(f"error: the mission did not fly (exit {gs.returncode}); log {tmp / 'gs.log'}")
        return 1
    t0 = float(kv["flight_start_monotonic_s"])
    rows = list(csv.DictReader(open(out_dir / "steps.csv")))
    starts = [t0 + float(r["start_us"]) * 1e-6 for r in rows]
    t_end = starts[-1] + 1.0 / rate
    print(f"missed_deadlines={kv.get('missed_deadlines')} step_median_us={kv.get('step_median_us')} "
          f"step_p99_us={kv.get('step_p99_us')}")

    # Bursts: steps where at least half of the UAVs missed, merged when close.
    groups = []
    for k, r in enumerate(rows):
        if int(r["missed"]) * 2 >= n:
            if groups and k - groups[-1][-1] <= 3:
                groups[-1].append(k)
            else:
                groups.append([k])
    burst_t = [starts[g[0]] for g in groups]
    gaps = [b - a for a, b in zip(burst_t, burst_t[1:])]
    in_bursts = sum(int(rows[k]["missed"]) for g in groups for k in range(g[0], g[-1] + 1))
    print(f"bursts={len(groups)} missed_in_bursts={in_bursts} "
          f"burst_gap_median_ms={1e3 * statistics.median(gaps) if gaps else float('nan'):.0f} "
          f"first_steps={[g[0] for g in groups[:12]]}")

    if data.exists() and kdamond_pids():
        w = [x for x in windows(kdamond_runs(data)) if t0 - 1.0 <= x[0] <= t_end]
        flying = [x for x in w if t0 <= x[0] <= t_end]
        wg = [b[0] - a[0] for a, b in zip(flying, flying[1:])]
        cpu = [1e3 * x[2] for x in flying]
        print(f"kdamond_windows={len(flying)} period_median_ms="
              f"{1e3 * statistics.median(wg) if wg else float('nan'):.0f} cpu_ms_median="
              f"{statistics.median(cpu) if cpu else float('nan'):.1f} cpu_ms_max="
              f"{max(cpu) if cpu else float('nan'):.1f}")
        lo, hi = -0.005, 0.040
        hit = sum(1 for b in burst_t if any(lo <= b - x[0] <= hi for x in w))
        # By chance: the share of the flight's 1 ms instants that lie within lo..hi after
        # the start of some kdamond run.
        near = set()
        for x in w:
            near.update(range(int((x[0] + lo - t0) * 1e3), int((x[0] + hi - t0) * 1e3) + 1))
        span = int((t_end - t0) * 1e3)
        chance = sum(1 for ms in near if 0 <= ms < span) / span if span > 0 else float("nan")
        print(f"coincide={hit} of {len(groups)} bursts began within {1e3 * lo:.0f}..+{1e3 * hi:.0f} ms "
              f"of a kdamond run (by chance: {100 * chance:.0f} % of the flight is that near one)")
    elif kdamond_pids():
        print(f"error: perf wrote no trace (root? {tmp / 'perf.log'}): nothing to line up")
        return 1
    else:
        print("kdamond: not running here (no DAMON): nothing to line up")
    shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
