"""`igp2-sumo gui`: sumo-gui on a network or a config (offline), or the replay of a finished run.

A run is replayed from its fcd.xml through traci: sumo-gui loads only the network, every
vehicle of the fcd is added once and placed each step with `moveToXY(keepRoute=2)` at its
recorded front-bumper position and angle, and removed when the fcd no longer lists it. This
shows exactly what happened, the ego included (it was driven by the planner with moveToXY;
re-simulating routes built from the fcd would let SUMO's car following drive it instead).
At each planning step recorded in explanations.jsonl the goal probabilities, predicted
trajectories, the ego's planned path and its decision are drawn as in a live `run --gui`, and
the vehicles' names are kept beside them every step; `screenshots` saves a PNG per planning step.
"""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
from pathlib import Path

from igp2_sumo.map.sumo_config import read_sumocfg
from igp2_sumo.sumo import gui_overlays as overlays
from igp2_sumo.sumo.session import SumoError, _gui_binary

NET_SUFFIXES = (".net.xml", ".net.xml.gz")


class GuiError(Exception):
    """sumo-gui cannot be opened on the target (message is one line)."""


def gui_binary() -> str:
    """Path of sumo-gui (eclipse-sumo package, next to the Python executable, or PATH)."""
    try:
        return _gui_binary()
    except SumoError as exc:
        raise GuiError(str(exc)) from None


def _check_display() -> None:
    if sys.platform.startswith("linux") and not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        raise GuiError("no display (DISPLAY is not set); run headless under xvfb-run")


def open_gui(target, delay: float | None = None, screenshots=None, quit_on_end: bool = False) -> int:
    """Open sumo-gui on a .net.xml/.sumocfg, or replay a run folder; returns the exit status."""
    path = Path(target)
    if not path.exists():
        raise GuiError(f"{path}: not found")
    if path.is_dir():
        return replay_run(path, delay=delay, screenshots=screenshots, quit_on_end=quit_on_end)
    name = path.name.lower()
    if name.endswith(NET_SUFFIXES):
        args = ["-n", str(path)]
    elif name.endswith(".sumocfg"):
        args = ["-c", str(path)]
    else:
        raise GuiError(f"{path}: expected a .net.xml, a .sumocfg or a run folder")
    if screenshots:
        raise GuiError("--screenshots needs a run folder (or use run --gui --screenshots)")
    _check_display()
    binary = gui_binary()
    if delay is not None:
        args += ["--delay", f"{float(delay):g}"]
    if quit_on_end:
        args += ["--start", "--quit-on-end"]
    return _wait(subprocess.Popen([binary, *args]))


def _wait(process: subprocess.Popen) -> int:
    """Wait for sumo-gui; SIGTERM/SIGINT close it and count as a normal end (exit 0)."""
    stopping = []

    def stop(signum, _frame):
        stopping.append(signum)
        if process.poll() is None:
            process.terminate()

    previous = {s: signal.signal(s, stop) for s in (signal.SIGTERM, signal.SIGINT)}
    try:
        while True:
            try:
                code = process.wait(timeout=0.2)
                break
            except subprocess.TimeoutExpired:
                continue
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        if process.poll() is None:
            process.kill()
    return 0 if stopping else int(code)


# -- replay ------------------------------------------------------------------------------------
def read_fcd(path: Path) -> list[tuple[float, dict]]:
    """[(time [s], {vehicle id: (x, y, angle [deg], speed [m/s], type)})] from an fcd-output file."""
    from lxml import etree

    steps = []
    current = None
    try:
        for _, elem in etree.iterparse(str(path), events=("end",), tag=("vehicle", "timestep")):
            if elem.tag == "vehicle":
                if current is None:
                    current = {}
                current[elem.get("id")] = (float(elem.get("x")), float(elem.get("y")), float(elem.get("angle", 0.0)),
                                           float(elem.get("speed", 0.0)), elem.get("type") or "")
            else:
                steps.append((float(elem.get("time")), current or {}))
                current = None
                elem.clear()
    except (etree.XMLSyntaxError, OSError) as exc:
        if not steps:
            raise GuiError(f"{path}: not readable fcd output ({str(exc).splitlines()[0] if str(exc) else exc})") \
                from None
    return steps


def _vehicle_types(route_files) -> dict[str, dict]:
    """vType id -> {length, width, color} from route files (missing files are skipped)."""
    from lxml import etree

    found = {}
    for path in route_files:
        try:
            for _, elem in etree.iterparse(str(path), events=("end",), tag="vType"):
                found[elem.get("id")] = {k: elem.get(k) for k in ("length", "width", "color") if elem.get(k)}
        except (etree.XMLSyntaxError, OSError):
            continue
    return found


def _run_files(run_dir: Path) -> dict:
    """Network, routes, ego and step length of a run folder (run_info.json, else summary.json)."""
    info_path, summary_path = run_dir / "run_info.json", run_dir / "summary.json"
    info: dict = {}
    if info_path.exists():
        try:
            info = json.loads(info_path.read_text())
        except json.JSONDecodeError as exc:
            raise GuiError(f"{info_path}: not valid JSON ({exc.msg})") from None
    summary: dict = {}
    if summary_path.exists():
        try:
            summary = json.loads(summary_path.read_text())
        except json.JSONDecodeError:
            summary = {}
    if not info and not summary:
        raise GuiError(f"{run_dir}: not a run folder (no run_info.json or summary.json)")
    net = info.get("net_file")
    routes = list(info.get("route_files") or [])
    if not net:
        config = Path(summary.get("config", ""))
        if not config.is_file():
            raise GuiError(f"{run_dir}: cannot find the run's network (config {config} not found from here)")
        cfg = read_sumocfg(config)
        net, routes = str(cfg.net_file), [str(p) for p in cfg.route_files]
        routes += [str(p) for p in run_dir.glob("*.rou.xml")]
    if not Path(net).is_file():
        raise GuiError(f"{run_dir}: the run's network {net} is missing")
    goal = info.get("goal") or summary.get("goal")
    return {"net": net, "routes": routes, "ego_id": info.get("ego_id") or summary.get("ego_id") or "ego",
            "step": float(info.get("step_length") or summary.get("step_length_s") or 0.1), "goal": goal}


def _records(run_dir: Path) -> list[dict]:
    path = run_dir / "explanations.jsonl"
    if not path.exists():
        return []
    out = []
    for line in path.read_text().splitlines():
        try:
            record = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(record, dict) and "time" in record:
            out.append(record)
    return out


def _first_drivable_edge(net: str) -> str:
    import sumolib

    for edge in sumolib.net.readNet(net).getEdges():
        if edge.getFunction() not in ("internal", "crossing", "walkingarea") and edge.allows("passenger"):
            return edge.getID()
    raise GuiError(f"{net}: no drivable edge to place the replayed vehicles on")


def replay_run(run_dir, delay: float | None = None, screenshots=None, quit_on_end: bool = False) -> int:
    """Replay a finished run's fcd.xml in sumo-gui with its recorded overlays (see module doc)."""
    run_dir = Path(run_dir)
    fcd = run_dir / "fcd.xml"
    if not fcd.exists():
        if (run_dir / "summary.json").exists():
            raise GuiError(f"{run_dir}: the run was made without SUMO's outputs (no fcd.xml); rerun it with "
                           f"`igp2-sumo run`, or in a sweep with \"sumo\" in the experiment's `outputs`")
        raise GuiError(f"{run_dir}: no fcd.xml (not a run folder, or the run did not start)")
    files = _run_files(run_dir)
    steps = read_fcd(fcd)
    if not steps:
        raise GuiError(f"{fcd}: no time steps recorded")
    _check_display()
    binary = gui_binary()
    records = {round(float(r["time"]), 3): r for r in _records(run_dir)}
    shots = Path(screenshots) if screenshots else None
    if shots is not None:
        shots.mkdir(parents=True, exist_ok=True)
    import tempfile

    import traci

    settings = overlays.write_gui_settings(Path(tempfile.mkdtemp(prefix="igp2-replay-")) / "gui-settings.xml",
                                           delay_ms=0.0)
    boundary = overlays.net_boundary(files["net"])
    width, height = overlays.window_size(boundary) if boundary else (1200, 900)
    dt = files["step"]
    t0 = steps[0][0]
    command = [binary, "-n", files["net"], "--gui-settings-file", str(settings), "--window-size", f"{width},{height}",
               "--step-length", repr(dt), "--begin", repr(t0), "--start", "--no-step-log", "true",
               "--collision.action", "none", "--time-to-teleport", "-1",
               "--delay", f"{_replay_delay(delay, shots is not None):g}"]
    if quit_on_end or shots is not None:
        command.append("--quit-on-end")
    errors = (traci.exceptions.TraCIException, traci.exceptions.FatalTraCIError)
    try:
        traci.start(command)
    except errors as exc:
        raise GuiError(f"sumo-gui did not start: {' '.join(str(exc).split())}") from None
    written = 0
    try:
        edge = _first_drivable_edge(files["net"])
        traci.route.add("igp2.replay", [edge])
        types = _vehicle_types(files["routes"])
        made_types: set[str] = set()
        drawer = overlays.OverlayDrawer(traci, errors, overlays.VIEW,
                                        (width - overlays.CHROME[0], height - overlays.CHROME[1]))
        colours = overlays.VehicleColours()
        goal = files["goal"]
        if goal:
            drawer.static_marker(overlays.Marker("ego_goal", float(goal["x"]), float(goal["y"]),
                                                 max(float(goal.get("radius") or 0.0), 1.5), overlays.EGO_COLOUR,
                                                 "ego goal"))
        x0, y0, x1, y1 = boundary or (-100, -100, 100, 100)
        pad = overlays.VIEW_PAD
        traci.gui.setBoundary(overlays.VIEW, x0 - pad, y0 - pad, x1 + pad, y1 + pad)
        present: set[str] = set()
        for time_s, vehicles in steps:
            for vid in present - set(vehicles):
                try:
                    traci.vehicle.remove(vid)
                except errors[:1]:
                    pass
            for vid, (x, y, angle, speed, vtype) in vehicles.items():
                if vid not in present:
                    type_id = _ensure_type(traci, vtype, types, made_types)
                    traci.vehicle.add(vid, "igp2.replay", typeID=type_id, depart="now")
                    traci.vehicle.setSpeedMode(vid, 0)
                    if vid == files["ego_id"]:
                        traci.vehicle.setColor(vid, overlays.EGO_COLOUR + (255,))
                traci.vehicle.moveToXY(vid, "", -1, x, y, angle, keepRoute=2)
                traci.vehicle.setSpeed(vid, speed)
            present = set(vehicles)
            drawer.place_labels({vid: _centre(x, y, angle, types.get(vtype, {})) for vid, (x, y, angle, _, vtype)
                                 in vehicles.items()})
            record = records.get(round(time_s, 3))
            if record is not None:
                drawer.draw(overlays.scene_from_record(record, colours))
                if shots is not None:
                    target = shots / f"plan_{written:03d}_t{time_s:05.1f}s.png"
                    traci.gui.screenshot(overlays.VIEW, str(target.resolve()))
                    written += 1
            traci.simulationStep()
        if shots is not None:
            traci.simulationStep()      # writes the last screenshot
    except errors[1:]:
        return 0                        # the window was closed
    except errors as exc:
        raise GuiError(f"replay failed: {' '.join(str(exc).split())}") from None
    finally:
        try:
            traci.close()
        except Exception:
            pass
    return 0


def _centre(x: float, y: float, angle: float, spec: dict) -> tuple:
    """(x, y, heading [rad], length, width) [m] of a vehicle's centre from its fcd front bumper and
    SUMO angle [deg]; sizes from its vType (SUMO's defaults when missing)."""
    length, width = float(spec.get("length") or 5.0), float(spec.get("width") or 1.8)
    heading = math.radians(90.0 - angle)
    return x - 0.5 * length * math.cos(heading), y - 0.5 * length * math.sin(heading), heading, length, width


def _replay_delay(delay: float | None, screenshots: bool) -> float:
    """sumo-gui delay per step [ms]: as given, else real time for 0.1 s steps, or none when only
    screenshots are wanted."""
    if delay is not None:
        return max(float(delay), 0.0)
    return 0.0 if screenshots else 100.0


def _ensure_type(traci, vtype: str, types: dict, made: set) -> str:
    """A vType for a replayed vehicle: the run's type (size from its route files) on the default."""
    if not vtype:
        return "DEFAULT_VEHTYPE"
    if vtype in made:
        return vtype
    try:
        traci.vehicletype.copy("DEFAULT_VEHTYPE", vtype)
    except traci.exceptions.TraCIException:
        return vtype        # already known
    spec = types.get(vtype, {})
    if spec.get("length"):
        traci.vehicletype.setLength(vtype, float(spec["length"]))
    if spec.get("width"):
        traci.vehicletype.setWidth(vtype, float(spec["width"]))
    made.add(vtype)
    return vtype


__all__ = ["GuiError", "gui_binary", "open_gui", "read_fcd", "replay_run"]
