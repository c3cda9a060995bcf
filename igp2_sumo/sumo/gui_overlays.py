"""What IGP2 believes, drawn into sumo-gui each planning step (polygons and POIs over traci).

Per planning step: the ego's goal (blue disc), each observed vehicle's goals as dark discs
labelled with their probabilities ("N_out: V1 0.86, V2 0.02"), the two most probable predicted
trajectories per vehicle and goal as lines in that vehicle's colour whose width follows their
probability, the ego's planned path (blue line), a caption with the simulation time and the
ego's decision, a legend, and each vehicle's name beside it (kept there every step). The
previous step's shapes are removed first. Optionally a PNG per planning step
(`gui.screenshot`, written by SUMO at the next simulation step).

`GuiOverlays` is a run hook (igp2_sumo.experiments.run_hooks). `Scene` is what gets drawn; it is
built from a live PlanningReport (`scene_from_report`) or from an explanations.jsonl record
(`scene_from_record`, for replays).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from igp2_sumo.core.ego import PlanningReport
from igp2_sumo.core.goals import BoxGoal, Goal, PointGoal, StoppingGoal
from igp2_sumo.planning.report import RecognisingReport

log = logging.getLogger(__name__)

VIEW = "View #0"
#: Largest sumo-gui view [px] (screenshots are the view); the window adds CHROME around it and
#: must fit xvfb-run's default 1280x1024 screen.
MAX_VIEW = (1190, 780)
CHROME = (10, 215)
SCREENSHOT_SIZE = MAX_VIEW
VIEW_PAD = 10.0            # [m] around a small net's bounding box (room for the labels)
#: Road colour in our gui scheme (RGB); the tests look for it in screenshots.
ROAD_COLOUR = (96, 96, 96)
#: Vehicles within the observation radius that the ego cannot see (occlusion), RGBA.
UNSEEN_COLOUR = (220, 220, 220, 255)
EGO_COLOUR = (0, 70, 255)
#: Colours of the observed vehicles' predictions, assigned to vehicle ids in order of
#: appearance (none is grey, yellow or blue).
VEHICLE_COLOURS = ((230, 0, 200), (255, 130, 0), (0, 170, 60), (0, 190, 210), (210, 20, 20), (130, 60, 220))
GOAL_COLOUR = (40, 40, 40)     # the observed vehicles' goal discs
TEXT_PX = 16.0                  # [px] height of a text line in the view (poiText_size below, with margin)
CHAR_PX = 5.3                   # [px] width of a character of that text (measured on screenshots)
SCHEME = "igp2"
#: Nets whose bounding box diagonal is below this [m] are shown whole; larger ones follow the ego.
SMALL_NET = 400.0
FOLLOW_HALF_SIZE = 60.0     # [m] half the view's height when following the ego
LAYER_LINES, LAYER_MARKERS, LAYER_LABELS = 10, 11, 12   # above roads and junctions, below vehicles


def gui_settings_xml(delay_ms: float = 0.0) -> str:
    """sumo-gui view settings: white background, grey roads, named vehicles, POI labels from 'label'."""
    r, g, b = ROAD_COLOUR
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- written by igp2_sumo.sumo.gui_overlays -->
<viewsettings>
    <scheme name="{SCHEME}">
        <opengl antialiase="1" dither="0"/>
        <background backgroundColor="white" showGrid="0"/>
        <edges laneEdgeMode="0" laneShowBorders="1" showLinkDecals="0" showLinkRules="0" showRails="0">
            <colorScheme name="uniform">
                <entry color="{r},{g},{b}" name="road"/>
            </colorScheme>
        </edges>
        <junctions junctionMode="0" drawLinkTLIndex="0" drawLinkJunctionIndex="0" showLane2Lane="0">
            <colorScheme name="uniform">
                <entry color="{r},{g},{b}"/>
            </colorScheme>
        </junctions>
        <vehicles vehicleQuality="2" showBlinker="1" vehicleName_show="0" vehicleName_size="50"
                  vehicleName_color="black" vehicleName_bgColor="255,255,255,210" vehicleName_constantSize="1"
                  vehicleName_onlySelected="0"/>
        <pois poiTextParam="label" poi_minSize="0" poi_exaggeration="1" poi_constantSize="0" poiDetail="16"
              poiName_show="0" poiType_show="0" poiText_show="1" poiText_size="46" poiText_color="black"
              poiText_bgColor="255,255,255,220" poiText_constantSize="1" poiText_onlySelected="0"/>
        <polys polyName_show="0" polyType_show="0"/>
    </scheme>
    <delay value="{float(delay_ms):g}"/>
</viewsettings>
"""


def window_size(boundary, max_view: tuple = MAX_VIEW) -> tuple[int, int]:
    """sumo-gui window size [px] whose view has the aspect of `boundary` (xmin, ymin, xmax, ymax) [m]."""
    x0, y0, x1, y1 = boundary
    w, h = max(x1 - x0, 1.0) + 2 * VIEW_PAD, max(y1 - y0, 1.0) + 2 * VIEW_PAD
    vw, vh = max_view
    if w / h >= vw / vh:
        vh = max(int(vw * h / w), 360)
    else:
        vw = max(int(vh * w / h), 480)
    return vw + CHROME[0], vh + CHROME[1]


def net_boundary(net_file) -> tuple | None:
    """The network's convBoundary (xmin, ymin, xmax, ymax) [m] from its header, or None."""
    import gzip
    import re

    path = Path(net_file)
    try:
        opener = gzip.open if path.suffix == ".gz" else open
        with opener(path, "rt", errors="replace") as handle:
            head = handle.read(8192)
    except OSError:
        return None
    found = re.search(r'convBoundary="([-\d.eE+]+),([-\d.eE+]+),([-\d.eE+]+),([-\d.eE+]+)"', head)
    return tuple(float(v) for v in found.groups()) if found else None


def write_gui_settings(path, delay_ms: float = 0.0) -> Path:
    """Write the view settings to `path` (a file) and return it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(gui_settings_xml(delay_ms))
    return path


# -- what gets drawn ---------------------------------------------------------------------------
@dataclass
class Marker:
    """A filled disc of `radius` [m] at (x, y) [m] with a text label above it."""

    key: str
    x: float
    y: float
    radius: float
    colour: tuple
    label: str = ""


@dataclass
class Line:
    """A polyline [m] of `width` [m]."""

    key: str
    points: list
    colour: tuple
    width: float


@dataclass
class Scene:
    """One planning step's overlays: goal discs, lines, the caption (time and the ego's decision)
    and the legend (colour, text)."""

    markers: list = field(default_factory=list)
    lines: list = field(default_factory=list)
    caption: list = field(default_factory=list)      # lines of text
    legend: list = field(default_factory=list)


class VehicleColours:
    """A stable colour per observed vehicle over a run."""

    def __init__(self):
        self._colours: dict[str, tuple] = {}

    def __call__(self, vehicle_id: str) -> tuple:
        if vehicle_id not in self._colours:
            self._colours[vehicle_id] = VEHICLE_COLOURS[len(self._colours) % len(VEHICLE_COLOURS)]
        return self._colours[vehicle_id]


def decision_caption(time_s: float, chosen: str, plan, q=None, reached: int = 0, visits: int = 0) -> list[str]:
    """Short lines: 't = 3.0 s', 'ego: Exit left', 'then: Continue', 'Q = -0.52, 18 of 30
    simulations reached the goal' (the plan and the numbers when there are any)."""
    lines = [f"t = {time_s:.1f} s", f"ego: {chosen}" if chosen else "ego: no applicable macro action (brakes)"]
    rest = list(plan)[1:] if chosen else []
    if rest:
        lines.append("then: " + ", ".join(rest))
    if chosen and visits and q is not None:
        lines.append(f"Q = {q:.2f}; {reached} of {visits} simulations reached the goal")
    return lines


def _legend(vehicles) -> list:
    entries = [(EGO_COLOUR, "ego and its planned path"), (GOAL_COLOUR, "goals: p per vehicle")]
    return entries + [(colour, f"{vid}: predicted paths (width = p)") for vid, colour in vehicles]


def line_width(probability: float) -> float:
    """Line width [m] for a predicted trajectory of this probability."""
    return 0.2 + 2.0 * max(0.0, min(1.0, float(probability)))


def _polyline(xs, ys, ts=None, spacing: float = 0.5, max_points: int = 150) -> list:
    """Points [m] every `spacing` seconds (or samples when times are missing), first and last kept."""
    xs, ys = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
    if len(xs) == 0:
        return []
    if ts is not None and len(ts) == len(xs):
        ts = np.asarray(ts, dtype=float)
        idx = np.unique(np.searchsorted(ts, np.arange(ts[0], ts[-1], spacing)).clip(0, len(xs) - 1))
        idx = np.append(idx, len(xs) - 1)
    else:
        idx = np.arange(len(xs))
    if len(idx) > max_points:
        idx = idx[np.linspace(0, len(idx) - 1, max_points).astype(int)]
    pts = [(round(float(xs[i]), 2), round(float(ys[i]), 2)) for i in dict.fromkeys(idx.tolist())]
    out = [pts[0]]
    for p in pts[1:]:
        if math.hypot(p[0] - out[-1][0], p[1] - out[-1][1]) > 0.05:
            out.append(p)
    return out


GOAL_MERGE_DISTANCE = 8.0   # [m] goals of one name closer than this share a disc and a label


def _goal_key(name: str, x: float, y: float) -> str:
    return f"{name}@{round(x, 1)},{round(y, 1)}"


def _add_goal_markers(scene: Scene, entries) -> None:
    """entries: (vehicle, goal name, x, y, probability); one disc per goal place (goals of one name
    within GOAL_MERGE_DISTANCE of each other, as different vehicles' goals on one road are),
    labelled by vehicle."""
    places: list[dict] = []
    for vid, name, x, y, p in entries:
        place = next((q for q in places if q["name"] == name
                      and math.hypot(q["x"] - x, q["y"] - y) < GOAL_MERGE_DISTANCE), None)
        if place is None:
            place = {"name": name, "x": x, "y": y, "items": []}
            places.append(place)
        place["items"].append((vid, p))
    for place in places:
        items = sorted(place["items"], key=lambda item: -item[1])
        label = f"{place['name']}: " + ", ".join(f"{vid} {p:.2f}" for vid, p in items)
        key = _goal_key(place["name"], place["x"], place["y"])
        scene.markers.append(Marker(key, place["x"], place["y"], 1.8, GOAL_COLOUR, label))


def scene_from_report(report: PlanningReport, colours: VehicleColours) -> Scene:
    """The overlays of one planning step from its PlanningReport (live run)."""
    scene = Scene()
    entries = []
    recognition = report.recognition if isinstance(report, RecognisingReport) else {}
    for vid, beliefs in report.goal_beliefs.items():
        for b in beliefs:
            entries.append((str(vid), b.name, float(b.x), float(b.y), float(b.probability)))
    _add_goal_markers(scene, entries)
    drawn = {}
    for vid, result in recognition.items():
        if not result.feasible:
            continue
        for gi, goal in enumerate(result.goals):
            for rank, (w, prediction) in enumerate(result.top_predictions(gi)):
                traj = prediction.trajectory
                pts = _polyline(traj.x, traj.y, traj.t)
                if len(pts) >= 2:
                    drawn[vid] = colours(vid)
                    scene.lines.append(Line(f"{vid}.{goal.name}.{rank}", pts, drawn[vid], line_width(w)))
    path = report.ego_trajectory
    ego_plan = _polyline(path.x, path.y, path.t) if path is not None else []
    if len(ego_plan) >= 2:
        scene.lines.append(Line("ego.plan", ego_plan, EGO_COLOUR, 0.6))
    chosen = next((a for a in report.searched if a.name == report.chosen_macro_action), None)
    scene.caption = decision_caption(report.time, report.chosen_macro_action, report.plan,
                                     chosen.q if chosen else None, chosen.goals_reached if chosen else 0,
                                     chosen.visits if chosen else 0)
    scene.legend = _legend(drawn.items())
    return scene


def scene_from_record(record: dict, colours: VehicleColours) -> Scene:
    """The overlays of one planning step from an explanations.jsonl record (replay)."""
    scene = Scene()
    entries = []
    drawn = {}
    for vid, vehicle in (record.get("vehicles") or {}).items():
        for g in vehicle.get("goals") or []:
            if g.get("x") is None or g.get("posterior") is None:
                continue
            entries.append((vid, g["goal"], float(g["x"]), float(g["y"]), float(g["posterior"])))
            for rank, tr in enumerate(g.get("trajectories") or []):
                pts = [tuple(p) for p in tr.get("xy") or []]
                if len(pts) >= 2:
                    drawn[vid] = colours(vid)
                    scene.lines.append(Line(f"{vid}.{g['goal']}.{rank}", pts, drawn[vid],
                                            line_width(tr.get("weight") or 0.0)))
    _add_goal_markers(scene, entries)
    ego = record.get("ego") or {}
    path = [tuple(p) for p in ego.get("path") or []]
    if len(path) >= 2:
        scene.lines.append(Line("ego.plan", path, EGO_COLOUR, 0.6))
    scene.caption = decision_caption(float(record["time"]), ego.get("chosen") or "", ego.get("plan") or [],
                                     ego.get("q"), int(ego.get("goals_reached") or 0), int(ego.get("visits") or 0))
    scene.legend = _legend(drawn.items())
    return scene


def _disc(x: float, y: float, radius: float, n: int = 20) -> list:
    return [(x + radius * math.cos(2 * math.pi * i / n), y + radius * math.sin(2 * math.pi * i / n)) for i in range(n)]


class OverlayDrawer:
    """Draws scenes with traci's polygon/poi commands, replacing the previous scene."""

    PREFIX = "igp2."

    def __init__(self, sim, exceptions=(), view: str = VIEW, view_px: tuple = MAX_VIEW):
        self.sim = sim
        self.exceptions = tuple(exceptions) or (Exception,)
        self.view = view
        self.view_px = view_px          # (width, height) [px] of the view, for text sizes in metres
        self.polygons: list[str] = []
        self.pois: list[str] = []
        self.labels: dict[str, str] = {}    # vehicle id -> its name label's POI

    def clear(self) -> None:
        for pid in self.polygons:
            try:
                self.sim.polygon.remove(pid)
            except self.exceptions:
                pass
        for pid in self.pois:
            try:
                self.sim.poi.remove(pid)
            except self.exceptions:
                pass
        self.polygons, self.pois = [], []

    def metres_per_px(self) -> tuple[tuple, float]:
        """The view's visible boundary (xmin, ymin, xmax, ymax) [m] and its scale [m/px]."""
        x0, y0, x1, y1 = (float(v) for v in _flat(self.sim.gui.getBoundary(self.view)))
        return (x0, y0, x1, y1), max((x1 - x0) / max(self.view_px[0], 1), (y1 - y0) / max(self.view_px[1], 1))

    def _text(self, pid: str, x: float, y: float, text: str, colour=(0, 0, 0, 0), size: float = 1.0) -> None:
        """A POI showing `text` centred above (x, y) [m]; its dot is `colour` (transparent by default)."""
        self.sim.poi.add(pid, x, y, tuple(colour), "igp2.label", LAYER_LABELS, "", size, size)
        self.sim.poi.setParameter(pid, "label", text)
        self.pois.append(pid)

    def draw(self, scene: Scene) -> None:
        self.clear()
        if scene.caption or scene.legend:
            self._caption(scene)
        for line in scene.lines:
            pid = f"{self.PREFIX}line.{line.key}"
            self.sim.polygon.add(pid, [tuple(p) for p in line.points], tuple(line.colour) + (255,), False,
                                 "igp2.prediction", LAYER_LINES, float(line.width))
            self.polygons.append(pid)
        for m in scene.markers:
            self._marker(m, f"{self.PREFIX}goal.{m.key}")

    def _marker(self, m: Marker, pid: str, keep: bool = False) -> None:
        self.sim.polygon.add(pid, _disc(m.x, m.y, m.radius), tuple(m.colour) + (255,), True, "igp2.goal",
                             LAYER_MARKERS)
        label = pid + ".label"
        self.sim.poi.add(label, m.x, m.y + m.radius + 2.0, (0, 0, 0, 0), "igp2.label", LAYER_LABELS)
        if m.label:
            self.sim.poi.setParameter(label, "label", m.label)
        if not keep:
            self.polygons.append(pid)
            self.pois.append(label)

    def static_marker(self, m: Marker) -> None:
        """A marker that stays for the whole run (the ego's goal)."""
        self._marker(m, f"{self.PREFIX}static.{m.key}", keep=True)

    def _caption(self, scene: Scene) -> None:
        """The caption and the legend, one line each, left-aligned in the view's top-left corner."""
        (x0, _, _, y1), m_px = self.metres_per_px()
        line, char = TEXT_PX * m_px, CHAR_PX * m_px
        left = x0 + 10 * m_px
        rows = [((0, 0, 0, 0), text) for text in scene.caption]
        rows += [(tuple(colour) + (255,), text) for colour, text in scene.legend]
        for i, (colour, text) in enumerate(rows):
            y = y1 - (i + 1.2) * line
            start = left + (1.3 * line if colour[3] else 0.0)
            self._text(f"{self.PREFIX}caption.{i}", start + 0.5 * char * len(text), y, text)
            if colour[3]:
                # the legend's swatch: a dot of the entry's colour left of its text
                pid = f"{self.PREFIX}swatch.{i}"
                self.sim.poi.add(pid, left + 0.4 * line, y + 0.35 * line, colour, "igp2.legend", LAYER_LABELS, "",
                                 0.7 * line, 0.7 * line)
                self.pois.append(pid)

    def place_labels(self, vehicles: dict) -> None:
        """Each vehicle's name beside it (not over it): vehicles is id -> (x, y, heading [rad],
        length, width) [m] of its centre; labels of vehicles no longer listed are removed."""
        if not vehicles and not self.labels:
            return
        _, m_px = self.metres_per_px()
        for vid in [v for v in self.labels if v not in vehicles]:
            try:
                self.sim.poi.remove(self.labels.pop(vid))
            except self.exceptions:
                pass
        for vid, (x, y, heading, length, width) in vehicles.items():
            lx, ly = label_position(x, y, heading, length, width, len(vid) * CHAR_PX * m_px, TEXT_PX * m_px)
            pid = self.labels.get(vid)
            if pid is None:
                pid = self.labels[vid] = f"{self.PREFIX}name.{vid}"
                self.sim.poi.add(pid, lx, ly, (0, 0, 0, 0), "igp2.label", LAYER_LABELS)
                self.sim.poi.setParameter(pid, "label", vid)
            else:
                self.sim.poi.setPosition(pid, lx, ly)


def _flat(boundary) -> list:
    """((xmin, ymin), (xmax, ymax)) or (xmin, ymin, xmax, ymax) as [xmin, ymin, xmax, ymax]."""
    out = []
    for v in boundary:
        out += list(v) if isinstance(v, (tuple, list)) else [v]
    return out


def label_position(x: float, y: float, heading: float, length: float, width: float, text_w: float,
                   text_h: float, gap: float = 1.2) -> tuple[float, float]:
    """Where a label's POI goes so that its text (drawn centred above the point) lies beside the
    vehicle at (x, y) [m] heading `heading` [rad]: off its side, above it when it drives across
    the view, right of it when it drives up or down."""
    nx, ny = -math.sin(heading), math.cos(heading)       # the vehicle's left
    if ny < 0 or (abs(ny) < 1e-9 and nx < 0):
        nx, ny = -nx, -ny
    if abs(ny) >= 0.5:
        return x + nx * (0.5 * width + gap), y + ny * (0.5 * width + gap)
    side = 0.5 * width + gap + 0.5 * text_w
    return x + side, y - 0.5 * text_h


def ego_goal_marker(goal: Goal, label: str = "ego goal") -> Marker:
    """The ego's goal as a blue disc of the goal's size (at least 1.5 m), labelled with its name."""
    if isinstance(goal, (PointGoal, StoppingGoal)):
        radius = float(goal.radius)
    elif isinstance(goal, BoxGoal):
        radius = 0.5 * float(goal.width)
    else:
        radius = 0.0
    name = goal.name or ""
    named = name and not name.startswith("goal (")
    return Marker("ego_goal", float(goal.point[0]), float(goal.point[1]), max(radius, 1.5), EGO_COLOUR,
                  f"{label} ({name})" if named else label)


def view_boundary(road_map, centre=None, aspect: float = MAX_VIEW[0] / MAX_VIEW[1]) -> tuple:
    """(xmin, ymin, xmax, ymax) [m]: the whole of a small net, else a window around `centre`."""
    x0, y0, x1, y1 = road_map.bounding_box
    if math.hypot(x1 - x0, y1 - y0) < SMALL_NET or centre is None:
        pad = VIEW_PAD
        return x0 - pad, y0 - pad, x1 + pad, y1 + pad
    cx, cy = float(centre[0]), float(centre[1])
    h = FOLLOW_HALF_SIZE
    return cx - h * aspect, cy - h, cx + h * aspect, cy + h


# -- the run hook ------------------------------------------------------------------------------
class GuiOverlays:
    """Run hook for `run --gui`: overlays each planning step, optional screenshots, real-time pacing."""

    def __init__(self, screenshots=None, view: str = VIEW, realtime: bool | None = None):
        self.screenshots = Path(screenshots) if screenshots else None
        self.view = view
        self.realtime = (self.screenshots is None) if realtime is None else realtime
        self.sim = None
        self.colours = VehicleColours()
        self.written: list[Path] = []
        self._clock = None
        self._sizes: dict[str, tuple[float, float]] = {}
        self._greyed: dict[str, tuple] = {}    # vehicles drawn grey (the ego cannot see them) -> own colour

    def on_start(self, context) -> None:
        if not context.session.options.gui:
            log.warning("GUI overlays need a sumo-gui session (run --gui); they are off")
            return
        self.sim = context.sim
        self.agent = context.agent
        self.road_map = context.road_map
        self.ego_id = context.ego_id
        self.radius = float(getattr(getattr(context.params, "bridge", None), "observation_radius", 0.0))
        boundary = net_boundary(context.session.config.net_file)
        width, height = window_size(boundary) if boundary else (MAX_VIEW[0] + CHROME[0], MAX_VIEW[1] + CHROME[1])
        self.drawer = OverlayDrawer(self.sim, context.session.exceptions, self.view,
                                    (width - CHROME[0], height - CHROME[1]))
        try:
            self.sim.vehicle.setColor(self.ego_id, EGO_COLOUR + (255,))
        except Exception:
            pass
        self.drawer.static_marker(ego_goal_marker(context.goal))
        self._set_view(None)
        if self.screenshots is not None:
            self.screenshots.mkdir(parents=True, exist_ok=True)
        self._clock = None

    def _set_view(self, centre) -> None:
        x0, y0, x1, y1 = view_boundary(self.road_map, centre)
        self.sim.gui.setBoundary(self.view, x0, y0, x1, y1)

    def on_plan(self, now: float, frame, report) -> None:
        if self.sim is None:
            return
        self._set_view(frame.ego.position)
        self.drawer.draw(scene_from_report(report, self.colours))
        seen = {vid: (a.state.x, a.state.y, a.state.heading, a.state.dims.length, a.state.dims.width)
                for vid, a in frame.others.items()}
        ego = frame.ego
        seen[self.ego_id] = (ego.x, ego.y, ego.heading, ego.dims.length, ego.dims.width)
        self.drawer.place_labels(seen)
        self._grey_unseen(frame)
        if self.screenshots is not None:
            target = self.screenshots / f"plan_{len(self.written):03d}_t{now:05.1f}s.png"
            # The view's own size: another size stretches the picture.
            self.sim.gui.screenshot(self.view, str(target.resolve()))
            self.written.append(target)

    def _grey_unseen(self, frame) -> None:
        """Draw grey the vehicles within the observation radius that the ego does not observe
        (occluded); give the others their own colour back."""
        vehicle, (ex, ey) = self.sim.vehicle, frame.ego.position.tolist()
        for vid in vehicle.getIDList():
            x, y = vehicle.getPosition(vid)
            hidden = (vid != self.ego_id and vid not in frame.others
                      and math.hypot(x - ex, y - ey) <= self.radius - 5.0)      # inside the radius, not at its rim
            if hidden and vid not in self._greyed:
                self._greyed[vid] = vehicle.getColor(vid)
                vehicle.setColor(vid, UNSEEN_COLOUR)
            elif not hidden and vid in self._greyed:
                vehicle.setColor(vid, self._greyed.pop(vid))

    def _vehicles(self) -> dict:
        """id -> (x, y, heading [rad], length, width) [m] of every vehicle's centre in SUMO now."""
        out = {}
        for vid in self.sim.vehicle.getIDList():
            if vid not in self._sizes:
                self._sizes[vid] = (self.sim.vehicle.getLength(vid), self.sim.vehicle.getWidth(vid))
            length, width = self._sizes[vid]
            x, y = self.sim.vehicle.getPosition(vid)
            heading = math.radians(90.0 - self.sim.vehicle.getAngle(vid))
            out[vid] = (x - 0.5 * length * math.cos(heading), y - 0.5 * length * math.sin(heading), heading,
                        length, width)
        return out

    def on_step(self, now: float, cmd) -> None:
        if self.sim is None:
            return
        if self.realtime:
            self.drawer.place_labels(self._vehicles())     # the names follow the vehicles between plans
        if not self.realtime:
            return
        if self._clock is None:
            self._clock = (time.perf_counter(), now)
            return
        wall0, sim0 = self._clock
        wait = (now - sim0) - (time.perf_counter() - wall0)
        if wait > 0:
            time.sleep(min(wait, 1.0))


__all__ = ["EGO_COLOUR", "GOAL_COLOUR", "GuiOverlays", "Line", "Marker", "OverlayDrawer", "ROAD_COLOUR",
           "SCREENSHOT_SIZE", "Scene", "VEHICLE_COLOURS", "VehicleColours", "decision_caption", "ego_goal_marker",
           "gui_settings_xml", "label_position", "line_width", "scene_from_record", "scene_from_report",
           "view_boundary", "write_gui_settings"]
