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


def spawn_logged(args, log_path, children):
    """Starts `args` with stdout and stderr to `log_path`; remembered in `children`."""
    f = open(log_path, "w")
    p = subprocess.Popen(args, stdout=f, stderr=subprocess.STDOUT)
    children.append(p)
    return p
