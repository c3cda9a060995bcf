"""sumo-gui: live runs with overlays and screenshots, the offline viewer, and replays of a run.

Everything runs headless on a private Xvfb display (installed with apt-get when missing and
we are root; the tests skip, saying why, only when that is impossible). Screenshots are
checked by their pixels: the road colour of our gui scheme and the overlay colours.
"""

from __future__ import annotations

import json
import os
import select
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from igp2_sumo.map.road_map import RoadMap
from igp2_sumo.sumo.gui_overlays import EGO_COLOUR, GOAL_COLOUR, ROAD_COLOUR, VEHICLE_COLOURS, view_boundary

REPO = Path(__file__).resolve().parents[1]
CLI = [sys.executable, "-m", "igp2_sumo.cli"]
VEHICLE_YELLOW = (255, 255, 0)      # sumo-gui's default vehicle colour (the scenarios' cars)


def _install_xvfb() -> str | None:
    """Why Xvfb is not available, or None once it is (installs it as root with apt-get)."""
    if shutil.which("Xvfb"):
        return None
    if not hasattr(os, "geteuid") or os.geteuid() != 0 or not shutil.which("apt-get"):
        return "Xvfb is not installed and cannot be installed here (needs root and apt-get: apt-get install xvfb)"
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    for cmd in (["apt-get", "update", "-qq"], ["apt-get", "install", "-y", "-qq", "xvfb", "xauth"]):
        done = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
        if done.returncode != 0:
            return f"installing xvfb failed: {' '.join(cmd)}: {done.stderr.strip().splitlines()[-1:]}"
    return None if shutil.which("Xvfb") else "apt-get installed xvfb but Xvfb is not on PATH"


@pytest.fixture(scope="module")
def display():
    """A private Xvfb display (1280x1024x24) for the module; yields the DISPLAY value."""
    why = _install_xvfb()
    if why:
        pytest.skip(why)
    read, write = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                              pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    number = b""
    deadline = time.monotonic() + 20
    while not number.endswith(b"\n") and time.monotonic() < deadline:
        ready, _, _ = select.select([read], [], [], 0.5)
        if ready:
            chunk = os.read(read, 16)
            if not chunk:
                break
            number += chunk
    os.close(read)
    if not number.strip():
        server.terminate()
        pytest.fail("Xvfb did not report a display number")
    try:
        yield f":{number.decode().strip()}"
    finally:
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()


def cli(display: str, *args: str, timeout: float = 300) -> subprocess.CompletedProcess:
    env = {**os.environ, "DISPLAY": display}
    return subprocess.run([*CLI, *args], cwd=REPO, capture_output=True, text=True, timeout=timeout, env=env)


def pixels(path: Path) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGB"), dtype=int)


def share(image: np.ndarray, colour, tolerance: int = 12) -> float:
    """Fraction of the pixels within `tolerance` (per channel) of `colour`."""
    return float(np.mean(np.all(np.abs(image - np.asarray(colour)) <= tolerance, axis=-1)))


def assert_scenario_picture(path: Path) -> None:
    image = pixels(path)
    assert image.shape[0] >= 300 and image.shape[1] >= 300
    assert share(image, ROAD_COLOUR) > 0.03, f"{path.name}: no road in the picture"
    assert share(image, EGO_COLOUR) * image.size / 3 > 30, f"{path.name}: the ego's goal/plan is not drawn"
    assert share(image, GOAL_COLOUR) * image.size / 3 > 30, f"{path.name}: no goal markers"
    drawn = [c for c in VEHICLE_COLOURS if share(image, c) * image.size / 3 > 30]
    assert len(drawn) >= 1, f"{path.name}: no predicted trajectories"


def pixel_of(image: np.ndarray, run: Path):
    """World [m] -> (column, row) of a screenshot of a small net shown whole (sumo-gui fits the
    view's boundary into the picture, keeping the aspect)."""
    info = json.loads((run / "run_info.json").read_text())
    x0, y0, x1, y1 = view_boundary(RoadMap.from_sumo(info["net_file"]))
    h, w = image.shape[:2]
    scale = max((x1 - x0) / w, (y1 - y0) / h)

    def to_pixel(x: float, y: float) -> tuple[int, int]:
        return int(round(w / 2 + (x - 0.5 * (x0 + x1)) / scale)), int(round(h / 2 - (y - 0.5 * (y0 + y1)) / scale))

    return to_pixel


def drawn_along(image: np.ndarray, points, colour, to_pixel, skip=()) -> float:
    """Fraction of the points (not within 8 m of a point in `skip`) whose pixel has `colour`."""
    kept = [p for p in points if all(np.hypot(p[0] - q[0], p[1] - q[1]) > 8.0 for q in skip)]
    hits = 0
    for x, y in kept:
        col, row = to_pixel(x, y)
        patch = image[max(row - 1, 0):row + 2, max(col - 1, 0):col + 2].reshape(-1, 3)
        hits += bool(np.any(np.all(np.abs(patch - np.asarray(colour)) <= 12, axis=-1)))
    return hits / max(len(kept), 1)


def assert_frame_annotations(png: Path, step: dict, to_pixel) -> None:
    """The frame names the time and the ego's decision (caption, top left), has a legend swatch
    per vehicle colour drawn, and no vehicle is covered by its name label."""
    image = pixels(png)
    caption = image[:40, :140]
    assert np.mean(caption.sum(axis=-1) < 240) > 0.01, f"{png.name}: no caption (time, ego decision)"
    legend = image[40:150, :30]
    assert share(legend, EGO_COLOUR) * legend.size / 3 > 15, f"{png.name}: no legend"
    for vid, vehicle in step["vehicles"].items():
        if vehicle.get("x") is None:
            continue
        # Within 3.5 m of its centre, at least 30% of a 5 m x 1.8 m car shows SUMO's yellow (a name
        # label over it left 0-17%, beside it 40-69%).
        col, row = to_pixel(vehicle["x"], vehicle["y"])
        k = abs(to_pixel(vehicle["x"] + 3.5, vehicle["y"])[0] - col)
        patch = image[row - k:row + k + 1, col - k:col + k + 1].reshape(-1, 3)
        seen = np.all(np.abs(patch - np.asarray(VEHICLE_YELLOW)) <= 40, axis=-1).sum() * (3.5 / k) ** 2 / (5 * 1.8)
        assert seen > 0.3, f"{png.name}: {vid} is covered by a label ({seen:.2f} of it visible)"


@pytest.fixture(scope="module")
def s3_gui(display, tmp_path_factory):
    """S3 under IGP2 in sumo-gui with a screenshot per planning step."""
    base = tmp_path_factory.mktemp("gui")
    out, shots = base / "run", base / "shots"
    result = cli(display, "run", str(REPO / "experiments" / "s3.sumocfg"), "--planner", "igp2", "--gui",
                 "--screenshots", str(shots), "--out", str(out))
    assert result.returncode in (0, 1), result.stderr
    return out, shots


def test_run_gui_screenshots_show_the_network_and_the_overlays(s3_gui):
    out, shots = s3_gui
    steps = [json.loads(line) for line in (out / "explanations.jsonl").read_text().splitlines()]
    pngs = sorted(shots.glob("plan_*.png"))
    assert len(pngs) == len(steps) >= 5
    for png, step in zip(pngs, steps):
        assert f"t{step['time']:05.1f}s" in png.name
    to_pixel = pixel_of(pixels(pngs[0]), out)
    for png, step in list(zip(pngs, steps))[:6]:
        assert_scenario_picture(png)
        assert_frame_annotations(png, step, to_pixel)
    # The caption changes with the time.
    assert not np.array_equal(pixels(pngs[0])[:20, :100], pixels(pngs[1])[:20, :100])
    # V1 has four goals early on, all its predictions in one colour (one per vehicle, not per goal).
    first = pixels(pngs[0])
    drawn = [c for c in VEHICLE_COLOURS if share(first, c) * first.size / 3 > 30]
    predicted = [vid for vid, v in steps[0]["vehicles"].items() if any(g.get("trajectories") for g in v["goals"])]
    assert len([g for g in steps[0]["vehicles"]["V1"]["goals"] if g.get("trajectories")]) >= 3
    assert drawn == list(VEHICLE_COLOURS[:len(predicted)])
    # The ego's planned path (recorded in the explanations) is drawn in blue.
    goal = json.loads((out / "run_info.json").read_text())["goal"]
    for png, step in list(zip(pngs, steps))[:4]:
        ego = pd.read_csv(out / "steps.csv").set_index("time")
        at = ego.index[np.argmin(np.abs(ego.index - step["time"]))]
        skip = [(ego.loc[at, "x"], ego.loc[at, "y"]), (goal["x"], goal["y"])]
        assert len(step["ego"]["path"]) >= 5
        assert drawn_along(pixels(png), step["ego"]["path"], EGO_COLOUR, to_pixel, skip) > 0.6, png.name
    summary = json.loads((out / "summary.json").read_text())
    assert any(a.endswith("gui-settings.xml") for a in summary["sumo_command"])


def _window_up(display: str) -> bool:
    if not shutil.which("xwininfo"):
        return False
    tree = subprocess.run(["xwininfo", "-root", "-tree"], capture_output=True, text=True,
                          env={**os.environ, "DISPLAY": display}, timeout=10).stdout
    return "SUMO" in tree


def test_gui_on_a_network_starts_and_closes_cleanly(display):
    env = {**os.environ, "DISPLAY": display}
    proc = subprocess.Popen([*CLI, "gui", str(REPO / "networks" / "s2" / "s2.net.xml")], cwd=REPO, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 30
        seen = False
        while time.monotonic() < deadline and proc.poll() is None:
            if _window_up(display):
                seen = True
                break
            time.sleep(0.3)
        if not shutil.which("xwininfo"):
            time.sleep(3)     # cannot look at the window: give it time to come up
            seen = True
        assert proc.poll() is None, f"sumo-gui ended by itself: {proc.communicate()[1]}"
        assert seen, "no sumo-gui window appeared"
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 0, err
    assert "Traceback" not in err


def test_gui_replays_a_run_folder(display, s3_gui, tmp_path):
    out, _ = s3_gui
    shots = tmp_path / "replay"
    result = cli(display, "gui", str(out), "--screenshots", str(shots), timeout=120)
    assert result.returncode == 0, result.stderr
    steps = (out / "explanations.jsonl").read_text().splitlines()
    pngs = sorted(shots.glob("plan_*.png"))
    assert len(pngs) == len(steps)
    image = pixels(pngs[0])
    assert share(image, ROAD_COLOUR) > 0.03
    assert share(image, EGO_COLOUR) * image.size / 3 > 30          # the ego's goal (and the ego itself)
    assert share(image, VEHICLE_COLOURS[0]) * image.size / 3 > 30   # V1's predictions
    records = [json.loads(line) for line in steps]
    to_pixel = pixel_of(image, out)
    goal = json.loads((out / "run_info.json").read_text())["goal"]
    ego = pd.read_csv(out / "steps.csv").set_index("time")
    for png, step in list(zip(pngs, records))[:4]:
        assert_frame_annotations(png, step, to_pixel)
        at = ego.index[np.argmin(np.abs(ego.index - step["time"]))]
        skip = [(ego.loc[at, "x"], ego.loc[at, "y"]), (goal["x"], goal["y"])]
        assert drawn_along(pixels(png), step["ego"]["path"], EGO_COLOUR, to_pixel, skip) > 0.6, \
            f"{png.name}: the replay does not draw the ego's plan"
    # Without screenshots the replay runs to the end and closes (no delay).
    plain = cli(display, "gui", str(out), "--delay", "0", "--quit-on-end", timeout=120)
    assert plain.returncode == 0, plain.stderr


def test_gui_bad_targets_are_one_line_errors(display, tmp_path):
    for target in (tmp_path / "missing.net.xml", REPO / "README.md", tmp_path):
        result = cli(display, "gui", str(target), timeout=60)
        assert result.returncode == 2, (target, result.stderr)
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("igp2-sumo: error:"), result.stderr


# -- occlusion (tests/test_occlusion.py has the rest; here for the module's one Xvfb display) --
def test_gui_draws_the_hidden_vehicle_grey(display, tmp_path):
    """--gui --screenshots on s1_occluded: the planning steps while V1 is hidden show it in the
    unseen colour; those before and after do not."""
    from igp2_sumo.sumo.gui_overlays import UNSEEN_COLOUR

    shots = tmp_path / "shots"
    result = cli(display, "run", str(REPO / "experiments" / "s1_occluded.sumocfg"), "--planner", "igp2", "--gui",
                 "--screenshots", str(shots), "--out", str(tmp_path / "run"))
    assert result.returncode == 0, result.stderr
    grey = {}
    for png in sorted(shots.glob("plan_*.png")):
        image = pixels(png)
        grey[png.name.split("_t")[1][:5]] = share(image, UNSEEN_COLOUR[:3]) * image.shape[0] * image.shape[1]
    assert grey["001.0"] > 30 and grey["002.0"] > 30, grey      # V1 changes lanes, hidden
    assert grey["000.0"] < 5 and grey["004.0"] < 5, grey        # V1 seen


def test_replaying_a_sweep_run_without_sumo_outputs_says_how_to_get_them(tmp_path):
    # A sweep whose experiment leaves "sumo" out of `outputs` keeps summary.json but no fcd.xml.
    (tmp_path / "summary.json").write_text(json.dumps({"outcome": "reached"}))
    result = subprocess.run([sys.executable, "-m", "igp2_sumo.cli", "gui", str(tmp_path)],
                            capture_output=True, text=True, timeout=60, cwd=REPO)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and str(tmp_path) in lines[0] and "outputs" in lines[0], result.stderr
