#!/usr/bin/env python3
"""How many training episodes it takes to beat the random policy, from committed data.

For every run folder RUNS/<mission>_<algorithm>_s<seed>/ with a train.csv(.gz), and the
random baseline RUNS/baseline_<mission>_random.json (`swarm-trainer eval --policy random`,
1,000 episodes), prints:
  - first: the number of training episodes after which the moving mean of the literature-scale
    return R over the last WINDOW episodes (with exploration noise) stays above the random
    policy's mean R for the rest of the run ("never" if it does not);
  - last_1000: how many of the run's last 1,000 training episodes have R above it;
  - eval: the run's evaluated mean R (eval.json, deterministic actors) against it.

usage: scripts/beats_random.py [RUNS] [--window N]
  (RUNS default: docs/results/runs; N default 1000, the moving mean of docs/results.md's curves)
"""
import argparse
import csv
import gzip
import json
import pathlib
import re
import sys


def read_returns(run: pathlib.Path):
    for name, opener in (("train.csv", open), ("train.csv.gz", gzip.open)):
        f = run / name
        if f.exists():
            with opener(f, "rt", newline="") as fh:
                return [float(row["R"]) for row in csv.DictReader(fh)]
    return None


def first_beating(returns, random_r, window):
    """First episode index e (0-based) such that every window mean ending at e' >= e is above."""
    means = []
    total = 0.0
    for k, r in enumerate(returns):
        total += r
        if k >= window:
            total -= returns[k - window]
        means.append(total / min(k + 1, window) if k + 1 >= window else None)
    first = None
    for k in range(len(means) - 1, window - 2, -1):
        if means[k] is None or means[k] <= random_r:
            break
        first = k
    return first


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="?", default="docs/results/runs")
    ap.add_argument("--window", type=int, default=1000)
    a = ap.parse_args()
    runs = pathlib.Path(a.runs)
    if not runs.is_dir():
        print(f"beats_random: {runs}: not a folder", file=sys.stderr)
        return 2
    print(f"{'run':24} {'random R':>9} {'first':>7} {'last_1000':>10} {'eval R':>8}  "
          f"(moving mean over {a.window} training episodes)")
    found = 0
    for run in sorted(p for p in runs.iterdir() if re.match(r".+_s\d+$", p.name)):
        mission = run.name.split("_")[0]
        base = runs / f"baseline_{mission}_random.json"
        returns = read_returns(run)
        if returns is None or not base.exists():
            continue
        random_r = json.loads(base.read_text())["R"]["mean"]
        first = first_beating(returns, random_r, a.window)
        tail = returns[-1000:]
        above = sum(1 for r in tail if r > random_r)
        ev = run / "eval.json"
        eval_r = f"{json.loads(ev.read_text())['R']['mean']:.1f}" if ev.exists() else "-"
        # Above from the first full window on: the run beat random within `window` episodes.
        shown = "never" if first is None else f"<={a.window}" if first + 1 == a.window else first + 1
        print(f"{run.name:24} {random_r:9.1f} {shown:>7} "
              f"{above:>5}/{len(tail):<4} {eval_r:>8}")
        found += 1
    if found == 0:
        print(f"beats_random: no run with train.csv and a random baseline in {runs}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
