#!/usr/bin/env python3
"""Prints, for each test that did not pass in a ctest run, its name, its result and the end
of its output, read from the run's Testing/Temporary/LastTest.log. scripts/test.sh and
scripts/check.sh print this after a failed run, so the reason of every failure is at the end
of their output, where a CI log cut to its last lines still shows it (ctest prints each
failure's output in the middle of the run, between the other tests).
Usage: scripts/ctest_digest.py LAST_TEST_LOG [LINES]   (LINES of output per test, default 30)
Exit status 0; 2 when the log cannot be read or on a usage error."""
import re
import sys


def digest(text, lines):
    """(name, result, last lines of output) of every test in `text` that did not pass."""
    out = []
    # One section per test: "N/M Testing: NAME", then its output between "Output:" and
    # "<end of output>".
    for block in re.split(r"\n-{58}\n\n", text):
        name = re.search(r"^\d+/\d+ Testing: (.+)$", block, re.M)
        if not name:
            continue
        # After the output: "Test time = T sec", a rule, then "Test Passed." / "Test
        # Failed." / "Test Fail Reason:" and the reason, until the '"NAME" end time' line.
        after = block.split("<end of output>", 1)[-1].split("\n")
        words = [line.strip() for line in after
                 if line.strip() and not line.startswith("-") and not line.startswith('"')]
        if any(w == "Test Passed." for w in words):
            continue
        verdict = " ".join(words) if words else "no result"
        body = block.split("Output:\n", 1)[-1].split("<end of output>", 1)[0]
        body = body.split("\n", 1)[-1] if body.startswith("-") else body  # the ---- rule
        tail = body.rstrip("\n").split("\n")[-lines:] if body.strip() else ["(no output)"]
        out.append((name.group(1).strip(), verdict, tail))
    return out


def main():
    if len(sys.argv) > 1 and sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0
    if len(sys.argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    if len(sys.argv) > 2 and not (sys.argv[2].isdigit() and int(sys.argv[2]) > 0):
        print(f"ctest_digest.py: LINES must be a positive whole number, not '{sys.argv[2]}'",
              file=sys.stderr)
        return 2
    lines = int(sys.argv[2]) if len(sys.argv) > 2 else 30
    try:
        with open(sys.argv[1], encoding="utf-8", errors="replace") as f:
            text = f.read()
    except OSError as e:
        print(f"ctest_digest.py: {e}", file=sys.stderr)
        return 2
    failed = digest(text, lines)
    print(f"== {len(failed)} test(s) did not pass (the end of each one's output):")
    for name, verdict, tail in failed:
        print(f"-- {name}: {verdict}")
        for line in tail:
            print(f"   {line}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
