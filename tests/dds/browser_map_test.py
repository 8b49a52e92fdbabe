#!/usr/bin/env python3
"""The live map in a real browser: a realtime mission with `--http`, headless Chromium
(Debian `chromium` + `chromium-driver`, driven by python3-selenium) asserts on what the
page shows: one marker per UAV, the step counter advancing, a UAV marked "shield active"
while the collision shield changes its actions, a killed UAV turning "lost",
a refused and an accepted replace from the page, and an abort from the page ending the
mission; the finished mission's replay. Also: the axes in m and the scale bar, the legend,
the header's warning while a UAV is lost, the event log (start, lost, replace, abort, end),
the updates' badge ending "aborted", the live UAVs "aborted" after the abort, and that the
page finishes loading while updates go on (document.readyState, and a headless
`chromium --screenshot --virtual-time-budget` that returns). Screenshots are saved in the
build tree.
With the fourth argument `recon`: a reconnaissance mission (config/missions/reconnaissance.yaml, the
shipped navigate actors, lockstep) whose page must draw the area polygon, one detection
footprint of the mission's radius around each UAV (also in the replay) and the covered /
planned fractions of summary.json.

Skipped (exit 77) only when Chromium or its driver is not installed; scripts/test.sh
installs them. Usage: browser_map_test.py BIN_DIR SOURCE_DIR ARTEFACT_DIR [recon]
"""
import json
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import time

from case_runner import Case, domain_base, random_models  # noqa: E402  (tests/dds/case_runner.py)
import urllib.error
import urllib.request

BIN, SRC, ART = (pathlib.Path(a) for a in sys.argv[1:4])
WHICH = sys.argv[4] if len(sys.argv) > 4 else "navigate"
CHROMIUM = shutil.which("chromium")
DRIVER = shutil.which("chromedriver")
if not CHROMIUM or not DRIVER:
    print("SKIP browser_live_map: Chromium is not installed (apt-get install chromium "
          "chromium-driver python3-selenium; scripts/test.sh installs them)")
    sys.exit(77)

from selenium import webdriver  # noqa: E402  (python3-selenium; needed only with Chromium)
from selenium.webdriver.chrome.service import Service  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

# The loopback tests' domains: SWARM_TEST_DOMAIN_BASE (default 0) + a per-PID slot.
DOMAIN = (domain_base() + (os.getpid() % 19) * 12 + 11) % 233
PREFIX = f"browser_map_{os.getpid()}"
CASE = Case("browser_live_map", SRC, DOMAIN, PREFIX, "swarm_browser_")
TMP = CASE.tmp
fail, dds_args, spawn = CASE.fail, CASE.dds_args, CASE.spawn


def wait_for(predicate, timeout, what):
    until = time.monotonic() + timeout
    while time.monotonic() < until:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    fail(f"timed out after {timeout} s waiting for {what}; gs log:\n" + (TMP / "gs.log").read_text())


def make_models():
    return random_models(BIN / "swarm-model", TMP / "models", "navigate", [("uav", 18)] * 3, 200)


def browser():
    o = webdriver.ChromeOptions()
    o.binary_location = CHROMIUM
    # As root Chromium needs --no-sandbox; the rest keeps it off the network and quiet.
    for a in ["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--disable-background-networking", "--disable-component-update", "--disable-sync",
              "--no-first-run", "--window-size=1200,1000", f"--user-data-dir={TMP / 'chromium'}"]:
        o.add_argument(a)
    return webdriver.Chrome(service=Service(executable_path=DRIVER, log_path=str(TMP / "driver.log")),
                            options=o)


def text(d, id_):
    # Read in one script call: the page rebuilds its tables on every update.
    return d.execute_script("const e = document.getElementById(arguments[0]);"
                            "return e ? e.textContent.trim() : null;", id_)


def click_and_confirm(d, id_):
    d.find_element(By.ID, id_).click()
    WebDriverWait(d, 5).until(lambda x: x.switch_to.alert).accept()


def events(d):
    return d.execute_script("return [...document.querySelectorAll('#events li')].map((e) => e.dataset.event);")


def check_static_parts(d):
    """The axes, the scale bar and the legend, asserted in the DOM."""
    ticks = d.execute_script("return [...document.querySelectorAll('#axes text.tick-x')]"
                             ".map((e) => [e.textContent, +e.getAttribute('x')]);")
    # Evenly spaced, symmetric about 0, each label its position in m, the bar one step long.
    xs = [x for _, x in ticks]
    steps = {round(b - a, 6) for a, b in zip(xs, xs[1:])}
    if len(ticks) < 5 or len(steps) != 1 or any(abs(float(t) - x) > 1e-9 for t, x in ticks) \
            or abs(xs[0] + xs[-1]) > 1e-9:
        fail(f"x axis ticks {ticks}")
    labels = d.execute_script("return [...document.querySelectorAll('#axes text.axis-label')].map((e) => e.textContent);")
    if labels != ["x (m)", "y (m)"]:
        fail(f"axis labels {labels}")
    if text(d, "scale-bar") != f"{steps.pop():g} m":
        fail(f"scale bar says {text(d, 'scale-bar')!r}, the ticks' step is {xs[1] - xs[0]} m")
    legend = d.execute_script("return Object.fromEntries([...document.querySelectorAll('#legend li')]"
                              ".map((e) => [e.dataset.key, e.textContent.trim()]));")
    for key, words in [("uav", "UAV"), ("landmark", "landmark"), ("old-place", "before a replace"),
                       ("lost", "lost"), ("shield", "shield"), ("arena", "axes in m")]:
        if words not in legend.get(key, ""):
            fail(f"legend entry {key!r} is {legend.get(key)!r}, missing {words!r}")


def screenshot_with_budget(url):
    """A headless screenshot with a virtual-time budget returns only once the page has
    finished loading: it must not wait for ever on the open event stream."""
    png = TMP / "budget.png"
    try:
        subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                        "--no-first-run", f"--user-data-dir={TMP / 'chromium-budget'}",
                        "--window-size=1200,1000", "--virtual-time-budget=2000",
                        f"--screenshot={png}", url], capture_output=True, timeout=60)
    except subprocess.TimeoutExpired:
        fail("chromium --screenshot --virtual-time-budget=2000 did not return within 60 s")
    if not png.exists() or png.stat().st_size == 0:
        fail("chromium --screenshot --virtual-time-budget wrote no screenshot")
    shutil.copy(png, ART / "browser_live_map_budget.png")


def post_without_token(url):
    req = urllib.request.Request(url + "api/command", data=b'{"command": "abort"}', method="POST")
    try:
        urllib.request.urlopen(req, timeout=5)
    except urllib.error.HTTPError as e:
        return e.code
    return 200


def run():
    models = make_models()
    mission = TMP / "navigate.yaml"
    text_ = (SRC / "config" / "missions" / "navigate.yaml").read_text()
    text_ = text_.split("\nrun:")[0].rsplit("\n# `run:`", 1)[0]
    # A shield margin so wide (3 m) that it keeps changing the random actors' actions while
    # they fly near each other: the page must mark those UAVs "shield active".
    text_ = re.sub(r"\n  margin: [^\n]*", "\n  margin: 3.0", text_, count=1)
    text_ = re.sub(r"\n  horizon: [^\n]*", "\n  horizon: 10", text_, count=1)
    if "\n  margin: 3.0" not in text_ or "enabled: true" not in text_:
        fail("navigate.yaml has no shield section with enabled: true and margin to widen")
    # Realtime, 10 Hz, 900 steps (90 s at most): the page's abort ends it long before.
    mission.write_text(text_ + "\nrun:\n  mode: realtime\n  rate_hz: 10\n  steps: 900\n")
    # --timeout 90: the UAVs start only once Chromium shows the page (slow on a loaded host).
    gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mission), "--seed", "3",
                "--timeout", "90", "--out", str(TMP / "out"), "--http", "127.0.0.1:0",
                "--http-linger", "60"] + dds_args(), "gs.log")
    m = wait_for(lambda: re.search(r"live map at (http://\S+/)#token=([0-9a-f]+)",
                                   (TMP / "gs.log").read_text()), 20, "the map's address")
    url, token = m.group(1), m.group(2)
    if post_without_token(url) != 403:
        fail("a command without the token was not refused with 403")

    d = browser()
    try:
        d.get(f"{url}#token={token}")
        wait = WebDriverWait(d, 30)
        wait.until(lambda x: len(x.find_elements(By.CSS_SELECTOR, "#arena g.uav")) == 3)
        # The UAVs start once the page shows the waiting mission (Chromium can take many
        # seconds to start on a loaded machine), so the page sees the mission's first steps.
        onboard = [spawn([str(BIN / "swarm-onboard"), "--uav", str(i), "--model",
                          str(models / f"agent{i}.actor")] + dds_args(), f"onboard{i}.log")
                   for i in range(3)]
        wait.until(lambda x: int(text(x, "step")) >= 3)
        s0 = int(text(d, "step"))
        wait.until(lambda x: int(text(x, "step")) >= s0 + 5)
        print(f"page: 3 UAV markers, step {s0} -> {text(d, 'step')}")
        check_static_parts(d)
        if d.execute_script("return document.readyState;") != "complete" or text(d, "link") != "live":
            fail(f"page {d.execute_script('return document.readyState;')}, updates {text(d, 'link')!r} "
                 "while the mission runs: the page must finish loading with updates live")
        if events(d)[:1] != ["start"]:
            fail(f"event log {events(d)}, expected the mission's start first")
        print(f"page: loaded with updates live; axes, scale bar, legend; events {events(d)}")
        # "shield active": a ringed marker and "active (N)" in the same UAV's table row.
        shielded = wait.until(lambda x: x.execute_script(
            "const g = document.querySelector('#arena g.uav[data-shield=\"active\"]');"
            "if (!g || !g.querySelector('circle.shield-ring')) return null;"
            "const c = document.getElementById('uav-shield-' + g.dataset.uav);"
            "return c && /^active \\([1-9][0-9]*\\)$/.test(c.textContent) ? [g.dataset.uav, c.textContent] : null;"))
        print(f"page: uav {shielded[0]} shield {shielded[1]} at step {text(d, 'step')}")
        d.save_screenshot(str(ART / "browser_live_map_shield.png"))
        if text(d, "uav-state-1") != "active":
            fail(f"uav 1 shows {text(d, 'uav-state-1')!r} before the kill")

        onboard[1].send_signal(signal.SIGKILL)
        wait.until(lambda x: text(x, "uav-state-1") == "lost")
        marker_state = d.execute_script(
            "return document.querySelector('#arena g.uav[data-uav=\"1\"]').dataset.state;")
        if marker_state != "lost":
            fail("uav 1's marker is not drawn as lost")
        if text(d, "uav-state-0") != "active" or text(d, "uav-state-2") != "active":
            fail("a live UAV is not shown active")
        wait.until(lambda x: x.execute_script("return document.querySelector('header').classList.contains('warning');"))
        if text(d, "warning") != "UAV 1 lost":
            fail(f"header warning says {text(d, 'warning')!r}")
        if "lost" not in events(d):
            fail(f"event log {events(d)} has no UAV lost")
        print(f"page: uav 1 lost at step {text(d, 'step')}")

        # A replace with the wrong count: the ground station's reason reaches the page.
        d.find_element(By.ID, "places").send_keys("0.5, 0.5\n-0.5, 0.5")
        click_and_confirm(d, "replace")
        wait.until(lambda x: "2 places given, the mission has 3 landmarks" in text(x, "answer"))
        d.find_element(By.ID, "places").clear()
        d.find_element(By.ID, "places").send_keys("0.5, 0.5\n-0.5, 0.5\n0.0, -0.6")
        click_and_confirm(d, "replace")
        wait.until(lambda x: "places replaced from step" in text(x, "answer"))
        wait.until(lambda x: text(x, "revision") == "1")
        if len(d.find_elements(By.CSS_SELECTOR, "#revisions li")) != 2:
            fail("the revision history does not list the replace")
        d.save_screenshot(str(ART / "browser_live_map.png"))
        # While the mission still runs (the page's updates going on).
        t0 = time.monotonic()
        screenshot_with_budget(url)
        print(f"chromium --screenshot --virtual-time-budget=2000 returned in {time.monotonic() - t0:.1f} s")

        click_and_confirm(d, "abort")
        wait.until(lambda x: text(x, "outcome") == "aborted")
        wait.until(lambda x: "aborted at step" in text(x, "answer"))
        wait.until(lambda x: x.execute_script("return !document.getElementById('replay-box').hidden;"))
        print(f"page: {text(d, 'answer')}; replay {text(d, 'replay-step')}")
        wait.until(lambda x: text(x, "link") == "aborted")
        states = [text(d, f"uav-state-{i}") for i in range(3)]
        if states != ["aborted", "lost", "aborted"]:
            fail(f"UAV states after the abort {states}, expected aborted, lost, aborted")
        log = events(d)
        order = [e for e in log if e in ("start", "lost", "replace", "abort", "end")]
        if order != ["start", "lost", "replace", "abort", "end"]:
            fail(f"event log {log}, expected start, lost, replace, abort, end in order")
        print(f"page: stream badge {text(d, 'link')!r}, states {states}, events {log}")
        d.save_screenshot(str(ART / "browser_live_map_ended.png"))
    finally:
        d.quit()

    s = wait_for(lambda: (TMP / "out" / "summary.json").exists() and
                 json.loads((TMP / "out" / "summary.json").read_text()), 10, "summary.json")
    if s["outcome"] != "aborted" or s["aborted_at_step"] < 8 or len(s["replaces"]) != 1:
        fail(f"summary does not record the page's replace and abort: {s['outcome']}, "
             f"aborted at {s['aborted_at_step']}, replaces {s['replaces']}")
    if s["shield_interventions"] < 1 or not s["shield"]["enabled"]:
        fail(f"summary: shield {s['shield']}, {s['shield_interventions']} interventions")
    if s["uavs"][1]["state"] != "lost":
        fail(f"summary: killed uav state {s['uavs'][1]['state']}")
    gs.send_signal(signal.SIGINT)  # ends the linger
    rc = gs.wait(timeout=20)
    if rc != 3:
        fail(f"exit status {rc} after an abort, expected 3")
    print(f"screenshots in {ART}")


def run_recon():
    mission = SRC / "config" / "missions" / "reconnaissance.yaml"
    gs = spawn([str(BIN / "swarm-groundstation"), "--mission", str(mission), "--seed", "3",
                "--timeout", "60", "--out", str(TMP / "out"), "--http", "127.0.0.1:0",
                "--http-linger", "60", "--launch-onboard", "--models",
                str(SRC / "models" / "navigate")] + dds_args(), "gs.log")
    m = wait_for(lambda: re.search(r"live map at (http://\S+/)#token=([0-9a-f]+)",
                                   (TMP / "gs.log").read_text()), 20, "the map's address")
    s = wait_for(lambda: (TMP / "out" / "summary.json").exists() and
                 json.loads((TMP / "out" / "summary.json").read_text()), 90, "summary.json")
    area, radius = s["reconnaissance"]["area"], s["reconnaissance"]["footprint_radius"]
    d = browser()
    try:
        d.get(m.group(1))
        wait = WebDriverWait(d, 30)
        # The finished mission: its replay draws the last step, with the footprints.
        wait.until(lambda x: x.execute_script("return !document.getElementById('replay-box').hidden;"))
        drawn = d.execute_script(
            "const a = document.querySelector('#arena polygon.recon-area');"
            "const f = [...document.querySelectorAll('#arena circle.footprint')];"
            "return {area: a ? a.getAttribute('points') : null,"
            "        footprints: f.map((c) => [c.dataset.uav, +c.getAttribute('r'),"
            "                                  +c.getAttribute('cx'), -c.getAttribute('cy')])};")
        if drawn["area"] is None:
            fail("no area polygon on the page")
        vertices = [[float(v) for v in p.split(",")] for p in drawn["area"].split()]
        want = [[x, -y] for x, y in area]  # SVG y points down
        if len(vertices) != len(want) or any(abs(a - b) > 1e-9 for p, q in zip(vertices, want)
                                             for a, b in zip(p, q)):
            fail(f"area polygon {vertices}, the mission's (SVG y down) {want}")
        if sorted(f[0] for f in drawn["footprints"]) != ["0", "1", "2"]:
            fail(f"footprints drawn for UAVs {[f[0] for f in drawn['footprints']]}, not 0, 1, 2")
        if any(abs(f[1] - radius) > 1e-9 for f in drawn["footprints"]):
            fail(f"footprint radii {[f[1] for f in drawn['footprints']]}, the mission's {radius}")
        # Each footprint on its UAV's last position (trajectory.csv's last step).
        rows = (TMP / "out" / "trajectory.csv").read_text().strip().split("\n")
        head = rows[0].split(",")
        last = {}
        for r in rows[1:]:
            f = r.split(",")
            last[f[head.index("uav")]] = (float(f[head.index("x")]), float(f[head.index("y")]))
        for uav, _, x, y in drawn["footprints"]:
            if abs(x - last[uav][0]) > 1e-6 or abs(y - last[uav][1]) > 1e-6:
                fail(f"uav {uav}'s footprint at ({x}, {y}), its last position {last[uav]}")
        shown = text(d, "area-covered")
        want_text = f"{s['covered_fraction']:.3f} / {s['planned_fraction']:.3f}"
        if shown != want_text:
            fail(f"page shows covered / planned {shown!r}, summary.json {want_text!r}")
        print(f"page: area of {len(vertices)} vertices, footprints r {radius} m on UAVs 0-2, "
              f"covered / planned {shown}")
        d.save_screenshot(str(ART / "browser_live_map_recon.png"))
    finally:
        d.quit()
    gs.send_signal(signal.SIGINT)  # ends the linger
    gs.wait(timeout=20)


def main():
    CASE.run(f"browser_live_map {WHICH} (domain {DOMAIN})", run_recon if WHICH == "recon" else run)


if __name__ == "__main__":
    main()
