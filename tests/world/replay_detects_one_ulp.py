#!/usr/bin/env python3
"""The conformance replay is exact: a golden file changed by one ulp in one position, or by
one float32 ulp in one observation (far below the old 1e-6 tolerance), must fail the check,
and the unchanged file must pass.

usage: replay_detects_one_ulp.py SWARM_SIM GOLDEN.json WORK_DIR
"""
import json
import math
import os
import struct
import subprocess
import sys


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def check(sim, path):
    r = subprocess.run([sim, "replay", "--check", path], stdout=subprocess.DEVNULL,
                       stderr=subprocess.PIPE, text=True, timeout=60)
    return r.returncode, r.stderr.strip()


def main():
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    sim, golden, work = sys.argv[1:]
    os.makedirs(work, exist_ok=True)
    with open(golden) as f:
        doc = json.load(f)
    rc, err = check(sim, golden)
    if rc != 0:
        print("unchanged file fails:", err)
        return 1
    step = doc["steps"][3]
    cases = []
    p = step["p"][0][0]
    cases.append(("p", lambda d: d["steps"][3]["p"][0].__setitem__(0, math.nextafter(p, math.inf))))
    r = step["rew"][1]
    cases.append(("rew", lambda d: d["steps"][3]["rew"].__setitem__(1, math.nextafter(r, math.inf))))
    o = step["obs"][0][2]
    # The next float32 above the cast value: inside 1e-6, outside the exact check.
    bumped = f32(o) + math.ulp(f32(o)) * (2 ** 29)
    cases.append(("obs", lambda d: d["steps"][3]["obs"][0].__setitem__(2, bumped)))
    failures = 0
    for name, change in cases:
        d = json.loads(json.dumps(doc))
        change(d)
        out = os.path.join(work, "changed_" + name + ".json")
        with open(out, "w") as f:
            json.dump(d, f)
        rc, err = check(sim, out)
        os.remove(out)
        ok = rc == 1 and "FAIL" in err and "step 4 agent" in err
        print(("caught" if ok else "MISSED"), name, "change:", err)
        failures += 0 if ok else 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
