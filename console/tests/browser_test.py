#!/usr/bin/python3
"""The console in a real browser (Debian's chromium and chromium-driver, python3-selenium).

Starts `vtr console` on the simulator on a free loopback port, checks the page's obstacle
status line on hand-made states, teaches about 10 m with the page's buttons, ends the teach,
resets the rover to the start with an offset, starts a repeat, watches the robot marker move
and the lateral plot grow, presses STOP and checks through the API that the command is zero
within 0.2 s. Screenshots go to ARTIFACTS (teaching.png, repeating.png, stopped.png).
Everything it starts it stops, by process id.

Usage: browser_test.py VTR ARTIFACTS
"""
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select

TEACH_M = 10.0

# The status line of the obstacle check (state.repeat.obstacle) the page shows.
OBSTACLE = {"state": "clear", "distance_m": None, "points": 0, "speed_limit_mps": None,
            "stopped_s": 0.0, "stops": 0, "detour_offset_m": 0.0, "detour_peak_m": 0.0,
            "detours": 0, "no_room": False, "check_ms": 1.0}
OBSTACLE_TEXTS = [
    ({"state": "detouring", "detour_offset_m": -0.812, "detour_peak_m": -0.9, "stops": 1,
      "detours": 2}, "detouring 0.8 m right (1 stop, 2 detours)"),
    ({"state": "detouring", "detour_offset_m": 0.48, "detours": 1}, "detouring 0.5 m left (1 detour)"),
    ({"state": "stopped", "distance_m": 1.234, "stopped_s": 3.4, "stops": 1, "no_room": True},
     "stopped, 1.23 m ahead, waiting 3 s, no room to go around (1 stop)"),
    ({"state": "slowing", "distance_m": 4.5}, "slowing, 4.50 m ahead"),
    ({"state": "off"}, "not checked"),
]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def state(port):
    with urllib.request.urlopen(f"http://127.0.0.1:{port}/api/state", timeout=5) as r:
        return json.load(r)


def wait_for(what, condition, timeout_s, step_s=0.1):
    until = time.monotonic() + timeout_s
    while time.monotonic() < until:
        try:
            value = condition()
            if value:
                return value
        except Exception:  # not there yet (page loading, console starting)
            pass
        time.sleep(step_s)
    raise AssertionError(f"timed out after {timeout_s:.0f} s waiting for {what}")


def number(text):
    return float(text.split()[0])


def browser(user_dir):
    options = webdriver.ChromeOptions()
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--window-size=1600,1000", f"--user-data-dir={user_dir}"):
        options.add_argument(flag)
    options.binary_location = "/usr/bin/chromium"
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)


def run(vtr, artifacts, work):
    port = free_port()
    log = open(os.path.join(artifacts, "console.log"), "w")
    console = subprocess.Popen([vtr, "console", "--port", str(port), "--maps",
                                os.path.join(work, "maps"), "--pace", "0"],
                               stdout=log, stderr=subprocess.STDOUT, cwd=work)
    driver = None
    try:
        wait_for("the console to answer", lambda: state(port), 60)
        driver = browser(os.path.join(work, "chrome"))
        driver.get(f"http://127.0.0.1:{port}/")
        el = lambda name: driver.find_element(By.ID, name)
        wait_for("the live stream", lambda: el("link").text == "live", 30)
        wait_for("the camera", lambda: int(el("camera").get_attribute("data-frames") or 0) > 2, 60)
        for fields, want in OBSTACLE_TEXTS:
            got = driver.execute_script("return obstacleText({obstacle: arguments[0]})",
                                        dict(OBSTACLE, **fields))
            assert got == want, f"obstacle status {fields}: {got!r}, not {want!r}"

        name = el("teach-name")
        name.clear()
        name.send_keys("browser-test")
        el("btn-teach").click()
        wait_for("mode teaching", lambda: el("mode").text == "teaching", 30)
        first = wait_for("a taught distance",
                         lambda: el("distance").text if el("distance").text != "-" else None, 30)
        wait_for(f"{TEACH_M} m taught", lambda: number(el("distance").text) >= TEACH_M, 300, 0.5)
        assert number(el("distance").text) > number(first), "the distance grew"
        driver.save_screenshot(os.path.join(artifacts, "teaching.png"))
        el("btn-end-teach").click()
        wait_for("mode idle", lambda: el("mode").text == "idle", 30)
        wait_for("the route in the list",
                 lambda: "browser-test" in [o.text for o in Select(el("route-select")).options], 30)
        print(f"taught: {el('outcome').text}")

        lateral, heading = el("reset-lateral"), el("reset-heading")
        lateral.clear()
        lateral.send_keys("0.3")
        heading.clear()
        heading.send_keys("5")
        el("btn-reset").click()
        wait_for("the reset", lambda: "reset to the start" in el("message").text, 60)
        Select(el("route-select")).select_by_visible_text("browser-test")
        el("btn-repeat").click()
        wait_for("mode repeating", lambda: el("mode").text == "repeating", 30)
        plot = el("plot-lateral")
        x0 = wait_for("the robot on the map", lambda: el("map").get_attribute("data-robot-x"), 60)
        points0 = int(plot.get_attribute("data-points") or 0)
        wait_for("the robot marker to move 1.5 m",
                 lambda: abs(float(el("map").get_attribute("data-robot-x")) - float(x0)) > 1.5, 240, 0.5)
        wait_for("the lateral plot to grow",
                 lambda: int(plot.get_attribute("data-points") or 0) > points0 + 20, 60)
        print(f"repeat: marker from x {float(x0):.2f} to {float(el('map').get_attribute('data-robot-x')):.2f} m, "
              f"lateral plot {points0} -> {plot.get_attribute('data-points')} points")
        driver.save_screenshot(os.path.join(artifacts, "repeating.png"))

        before = state(port)
        assert before["mode"] == "repeating", before["mode"]
        asked = time.time()
        el("btn-stop").click()
        wait_for("a zero command", lambda: (lambda s: s["mode"] == "stopped" and
                                            s["command"]["v"] == 0.0 and
                                            s["command"]["omega"] == 0.0)(state(port)), 5, 0.002)
        zero = time.time()
        pressed = driver.execute_script("return window.stopPressedAt") / 1000.0
        elapsed = zero - pressed
        print(f"stop: command zero {elapsed * 1000:.0f} ms after the button was pressed "
              f"({(zero - asked) * 1000:.0f} ms after WebDriver was asked to click)")
        assert elapsed <= 0.2, f"the command was zero only {elapsed:.3f} s after the press"
        wait_for("the outcome on the page", lambda: "operator" in el("outcome").text, 10)
        driver.save_screenshot(os.path.join(artifacts, "stopped.png"))
        print("browser test: passed")
    finally:
        if driver is not None:
            driver.quit()
        console.send_signal(signal.SIGTERM)
        try:
            console.wait(timeout=15)
        except subprocess.TimeoutExpired:
            console.kill()
            console.wait()
        log.close()


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    vtr, artifacts = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    os.makedirs(artifacts, exist_ok=True)
    work = tempfile.mkdtemp(prefix="vtr-browser-")
    try:
        run(vtr, artifacts, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
