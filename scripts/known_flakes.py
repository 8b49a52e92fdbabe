#!/usr/bin/env python3
"""Splits failed test names into known flakes and the rest (scripts/test.sh).

known_flakes.py FLAKES_FILE NAME...  prints two lines: `flaky NAME...` and `others NAME...`.
FLAKES_FILE (tests/known_flakes.txt): one test a line, an extended regular expression that
must match the whole name, whitespace, then the reason with its evidence (required); `#`
lines and blank lines are comments. A line without a reason, or a regex that does not
compile, is an error naming the file and line (exit 2).
"""
import re
import sys


def read_flakes(path):
    flakes = []
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            text = line.strip()
            if not text or text.startswith("#"):
                continue
            parts = text.split(None, 1)
            if len(parts) < 2 or len(parts[1]) < 20:
                raise ValueError(f"{path}:{n}: a known flake needs its reason and evidence")
            try:
                flakes.append(re.compile(parts[0]))
            except re.error as e:
                raise ValueError(f"{path}:{n}: bad regular expression: {e}") from e
    return flakes


def split(flakes, names):
    flaky = [t for t in names if any(r.fullmatch(t) for r in flakes)]
    return flaky, [t for t in names if t not in flaky]


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    try:
        flakes = read_flakes(sys.argv[1])
    except (OSError, ValueError) as e:
        print(f"known_flakes.py: {e}", file=sys.stderr)
        return 2
    flaky, others = split(flakes, sys.argv[2:])
    print(" ".join(["flaky"] + flaky))
    print(" ".join(["others"] + others))
    return 0


if __name__ == "__main__":
    sys.exit(main())
