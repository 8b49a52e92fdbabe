#!/usr/bin/env python3
"""unit_known_flakes: scripts/test.sh reruns only the tests of tests/known_flakes.txt.

The committed file parses, lists the netns secure-discovery cases and nothing else that is
known to have passed on a retry of our own code; names match whole (no prefix match); a
line without its reason is an error naming the file and line.
"""
import subprocess
import sys
import tempfile
from pathlib import Path

SRC = Path(sys.argv[1])
TOOL = SRC / "scripts/known_flakes.py"
FILE = SRC / "tests/known_flakes.txt"


def run(flakes, *names):
    return subprocess.run([sys.executable, str(TOOL), str(flakes), *names],
                          capture_output=True, text=True)


def fail(why):
    print(f"FAIL {why}")
    sys.exit(1)


r = run(FILE, "netns_cut_realtime", "netns_lockstep30", "secure_lockstep",
        "unit_ModelInbox_.VerificationRunsOffTheFlightLock", "netns_lockstep_extra",
        "xnetns_lockstep", "trust_rejoin_lockstep")
if r.returncode != 0:
    fail(f"known_flakes.py failed on {FILE}: {r.stderr}")
lines = r.stdout.splitlines()
if lines[0].split() != ["flaky", "netns_cut_realtime", "netns_lockstep30"]:
    fail(f"flaky: {lines[0]}")
if lines[1].split() != ["others", "secure_lockstep",
                        "unit_ModelInbox_.VerificationRunsOffTheFlightLock",
                        "netns_lockstep_extra", "xnetns_lockstep", "trust_rejoin_lockstep"]:
    fail(f"others: {lines[1]}")
with tempfile.TemporaryDirectory() as d:
    bad = Path(d) / "flakes.txt"
    bad.write_text("# comment\n\nunit_.*\n")
    r = run(bad, "unit_x")
    if r.returncode != 2 or f"{bad}:3" not in r.stderr:
        fail(f"a line without a reason was accepted: {r.returncode} {r.stderr}")
print("PASS known flakes: only the listed netns cases are rerun")
