"""Shared by the DDS test scripts (tests/dds/*_test.py, tests/netns/netns_test.py): one
test case per process, with its own DDS domain, topic prefix and temporary folder; the
child processes it starts log to files there; every wait for a log line has a timeout.
Case.run runs the case, then stops every child (SIGTERM, then SIGKILL after 5 s) and
removes the temporary folder only when it passed (kept on failure, for the logs)."""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time


def domain_base():
    """SWARM_TEST_DOMAIN_BASE (default 0): each script adds its own slots to it, so that
    tests run beside others stay off the DDS domains those use."""
    return int(os.environ.get("SWARM_TEST_DOMAIN_BASE", "0"))


def stop(procs):
    """SIGTERM to each still running, then SIGKILL after 5 s; how many needed the SIGKILL."""
    for p in procs:
        if p.poll() is None:
            p.terminate()
    killed = 0
    for p in procs:
        try:
            p.wait(timeout=5)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()
            killed += 1
    return killed


def spawn_logged(args, log_path, children, env=None):
    """Starts `args` with stdout and stderr to `log_path`; remembered in `children`."""
    f = open(log_path, "w")
    p = subprocess.Popen(args, stdout=f, stderr=subprocess.STDOUT, env=env)
    children.append(p)
    return p


def random_models(swarm_model, folder, mission, spec, seed):
    """Random actor files agent<i>.actor in `folder` (created), one per (role, obs) of
    `spec`, from `swarm-model random` with seeds seed, seed+1, ...; returns the folder."""
    folder.mkdir(exist_ok=True)
    for i, (role, obs) in enumerate(spec):
        subprocess.run([str(swarm_model), "random", "--out", str(folder / f"agent{i}.actor"),
                        "--mission", mission, "--role", role, "--agent", str(i), "--agents",
                        str(len(spec)), "--obs", str(obs), "--seed", str(seed + i)],
                       check=True, stdout=subprocess.DEVNULL, timeout=30)
    return folder


class Case:
    """The case of this process: `label` names it in FAIL lines; `domain` and `prefix` are
    its DDS domain id and topic prefix; `tmp` is a fresh folder (mkdtemp with `tmp_prefix`)
    for logs and outputs; `keys` is a keystore for `--security` (None: never secure)."""

    def __init__(self, label, src, domain, prefix, tmp_prefix, keys=None):
        self.label, self.domain, self.prefix, self.keys = label, domain, prefix, keys
        self.qos = pathlib.Path(src) / "config" / "qos" / "swarm_profiles.xml"
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix=tmp_prefix))
        self.children = []

    def fail(self, msg):
        print(f"FAIL {self.label}: {msg}")
        sys.exit(1)

    def dds_args(self, secure=True):
        a = ["--domain", str(self.domain), "--qos", str(self.qos), "--topic-prefix", self.prefix]
        return a + (["--security", str(self.keys)] if secure and self.keys else [])

    def spawn(self, args, log, env=None):
        """Starts a child with stdout and stderr to the file `log` in the case's folder."""
        return spawn_logged(args, self.tmp / log, self.children, env)

    def text(self, log):
        return (self.tmp / log).read_text()

    def wait_for_line(self, log, line, timeout):
        """Polls a child's log for `line` (10 ms granularity); the time (time.monotonic())
        it was seen, or None after `timeout` s."""
        until = time.monotonic() + timeout
        while time.monotonic() < until:
            if line in self.text(log):
                return time.monotonic()
            time.sleep(0.01)
        return None

    def summary(self, out="out"):
        """The ground station's summary.json in the folder `out` of the case's folder."""
        return json.loads((self.tmp / out / "summary.json").read_text())

    def finish(self, p, timeout, log="gs.log"):
        """The exit status of `p` within `timeout` s; else FAIL with its whole log."""
        try:
            return p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.fail(f"timed out after {timeout} s; log:\n" + self.text(log))

    def run(self, label, body, after=None, keep=False):
        """Runs `body` and prints PASS `label`; then stops every child, calls `after` and
        removes the folder if it passed (and not `keep`)."""
        passed = False
        try:
            body()
            print(f"PASS {label}")
            passed = True
        finally:
            stop(self.children)
            if after:
                after()
            if passed and not keep:
                shutil.rmtree(self.tmp, ignore_errors=True)
            else:
                print(f"files kept in {self.tmp}")
