"""Shared by the loopback, secure and browser test scripts: run one case, then stop every
child process it started (terminate, then kill after 5 s) and remove its temporary folder
only when it passed (kept on failure, for the logs)."""
import shutil
import subprocess


def run_case(label, body, children, tmp):
    passed = False
    try:
        body()
        print(f"PASS {label}")
        passed = True
    finally:
        for p in children:
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        if passed:
            shutil.rmtree(tmp, ignore_errors=True)
        else:
            print(f"files kept in {tmp}")
