"""Declarative scripted events for scenario vehicles that SUMO cannot express itself.

Most scripted behaviour in the scenarios comes from SUMO (routes, stops, lane choice,
right of way, traffic-light programs). The "irrational" variants need a vehicle to slow
down as if turning/stopping and then carry on; that is written as a small XML event file
and executed each simulation step by :class:`ScenarioEventRunner`.

Event file format (``routes/<name>.events.xml``)::

    <events>
        <event vehicle="V1" edge="R_WS" pos="3.0" action="slowDown" speed="3.0" duration="2.0"/>
        <event vehicle="V1" edge="R_WS" pos="3.0" delay="2.5" action="setSpeed" speed="-1"/>
    </events>

Each ``<event>`` fires at most once. Attributes:

``vehicle`` (required)
    SUMO vehicle id. While the vehicle is not in the simulation its events are skipped.
``edge`` / ``pos``
    Position trigger: the vehicle is on edge ``edge`` (a normal or internal edge id, as
    returned by ``vehicle.getRoadID``) at lane position >= ``pos`` metres (default 0).
    Scenario instances are offset randomly, so use positions, not absolute times.
``time``
    Time trigger: simulation time >= ``time`` seconds. With ``edge`` as well, both must
    hold. At least one of ``edge`` and ``time`` is required.
``delay``
    Seconds to wait after the trigger condition first holds before acting (default 0).
``action`` (required), with its parameters:
    ``slowDown``        ``speed`` (m/s), ``duration`` (s) -> ``vehicle.slowDown``
    ``setSpeed``        ``speed`` (m/s; -1 hands control back to SUMO) -> ``vehicle.setSpeed``
    ``changeLane``      ``lane`` (index), ``duration`` (s) -> ``vehicle.changeLane``
    ``setSpeedMode``    ``mode`` (int bit set) -> ``vehicle.setSpeedMode``
    ``setLaneChangeMode`` ``mode`` (int bit set) -> ``vehicle.setLaneChangeMode``
    ``remove``          (no parameters) -> ``vehicle.remove``: the vehicle leaves the
                        simulation (for the ego this ends the run with outcome "error",
                        see igp2_sumo.experiments.run)
    ``hide``            scripted occlusion (paper, Section IV-C): the ego's observer leaves
                        the vehicle out of its frames (SUMO still drives it). With
                        ``duration`` (s): for that long; with ``maneuver="lane_change"``:
                        from the first step of the next lane change (lateral speed not 0)
                        to its last; with neither: until a ``show`` event.
    ``show``            (no parameters) ends the vehicle's hiding.

How a SUMO configuration names its event file: an XML processing instruction before the
root element, ``<?igp2-events href="../routes/s3_irrational.events.xml"?>``, with ``href``
relative to the configuration file. SUMO (sumo, sumo-gui, libsumo) ignores processing
instructions, so the configuration stays valid SUMO input; a ``<param>`` element or an
unknown attribute in a ``.sumocfg`` is rejected or warned about by SUMO 1.28.
:func:`events_path_for_config` reads it.

This module depends only on the standard library and lxml (no other igp2_sumo module,
and no SUMO import: the simulation module is passed in, e.g. ``libsumo``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lxml import etree

__all__ = [
    "ACTIONS",
    "ScenarioEvent",
    "ScenarioEventRunner",
    "events_path_for_config",
    "load_events",
    "load_events_for_config",
]

#: action name -> (required parameters, optional parameters)
ACTIONS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "slowDown": (("speed", "duration"), ()),
    "setSpeed": (("speed",), ()),
    "changeLane": (("lane", "duration"), ()),
    "setSpeedMode": (("mode",), ()),
    "setLaneChangeMode": (("mode",), ()),
    "remove": ((), ()),
    "hide": ((), ("duration", "maneuver")),
    "show": ((), ()),
}

#: Maneuvers a ``hide`` event can cover.
HIDE_MANEUVERS = ("lane_change",)

#: [m/s] |lateral speed| above which a vehicle counts as changing lanes (SUMO's continuous
#: lane change moves at lane width / lanechange.duration, about 1.6 m/s).
LANE_CHANGE_SPEED = 1e-3

_TRIGGER_ATTRS = ("vehicle", "edge", "pos", "time", "delay", "action", "id")
_PARAM_ATTRS = ("speed", "duration", "lane", "mode", "maneuver")
PI_TARGET = "igp2-events"


@dataclass(frozen=True)
class ScenarioEvent:
    """One scripted action for one vehicle, fired once when its trigger holds."""

    vehicle: str
    action: str
    edge: str | None = None
    pos: float = 0.0
    time: float | None = None
    delay: float = 0.0
    speed: float | None = None
    duration: float | None = None
    lane: int | None = None
    mode: int | None = None
    maneuver: str | None = None     # hide: the maneuver whose duration the hiding covers
    name: str = ""  # optional id attribute, for logs

    def describe(self) -> str:
        where = []
        if self.edge is not None:
            where.append(f"{self.edge}@{self.pos:g}")
        if self.time is not None:
            where.append(f"t>={self.time:g}")
        if self.delay:
            where.append(f"+{self.delay:g}s")
        params = ", ".join(
            f"{k}={getattr(self, k)}" for k in _PARAM_ATTRS if getattr(self, k) is not None
        )
        return f"{self.vehicle} {self.action}({params}) at {' '.join(where)}"


def _fail(path: Path, msg: str) -> ValueError:
    return ValueError(f"{path}: {msg}")


def _num(path: Path, where: str, elem: Any, key: str, kind: type) -> Any:
    raw = elem.get(key)
    if raw is None:
        return None
    try:
        value = kind(raw.strip())
    except ValueError:
        raise _fail(path, f"{where}: attribute {key}={raw!r} is not a valid {kind.__name__}") from None
    if kind is float and value != value:  # NaN
        raise _fail(path, f"{where}: attribute {key}={raw!r} is not a number")
    return value


def load_events(path: str | Path) -> list[ScenarioEvent]:
    """Read an event file. Raises ``ValueError`` naming the file and the problem."""
    path = Path(path)
    if not path.is_file():
        raise _fail(path, "event file not found")
    try:
        tree = etree.parse(str(path), etree.XMLParser(resolve_entities=False, no_network=True))
    except etree.XMLSyntaxError as exc:
        msg = str(exc).splitlines()[0] if str(exc) else "syntax error"
        raise _fail(path, f"malformed XML: {msg}") from None
    root = tree.getroot()
    if root.tag != "events":
        raise _fail(path, f"root element must be <events>, not <{root.tag}>")

    events: list[ScenarioEvent] = []
    for n, elem in enumerate(root, start=1):
        if not isinstance(elem.tag, str):  # comments, processing instructions
            continue
        where = f"line {elem.sourceline} (<{elem.tag}> #{n})"
        if elem.tag != "event":
            raise _fail(path, f"{where}: unexpected element, only <event> is allowed")
        unknown = sorted(set(elem.attrib) - set(_TRIGGER_ATTRS) - set(_PARAM_ATTRS))
        if unknown:
            raise _fail(path, f"{where}: unknown attribute(s) {', '.join(unknown)}")
        vehicle = (elem.get("vehicle") or "").strip()
        if not vehicle:
            raise _fail(path, f"{where}: missing attribute 'vehicle'")
        action = (elem.get("action") or "").strip()
        if action not in ACTIONS:
            raise _fail(
                path, f"{where}: action {action!r} is not one of {', '.join(ACTIONS)}"
            )
        edge = elem.get("edge")
        edge = edge.strip() if edge is not None else None
        if edge == "":
            raise _fail(path, f"{where}: empty attribute 'edge'")
        pos = _num(path, where, elem, "pos", float)
        if pos is not None and edge is None:
            raise _fail(path, f"{where}: 'pos' given without 'edge'")
        time = _num(path, where, elem, "time", float)
        if edge is None and time is None:
            raise _fail(path, f"{where}: needs a trigger: 'edge' (+ 'pos') and/or 'time'")
        delay = _num(path, where, elem, "delay", float)
        if (pos is not None and pos < 0) or (delay is not None and delay < 0):
            raise _fail(path, f"{where}: 'pos' and 'delay' must be >= 0")

        params: dict[str, Any] = {
            "speed": _num(path, where, elem, "speed", float),
            "duration": _num(path, where, elem, "duration", float),
            "lane": _num(path, where, elem, "lane", int),
            "mode": _num(path, where, elem, "mode", int),
            "maneuver": (elem.get("maneuver") or "").strip() or None,
        }
        required, optional = ACTIONS[action]
        for key in required:
            if params[key] is None:
                raise _fail(path, f"{where}: action {action!r} needs attribute {key!r}")
        extra = [k for k, v in params.items() if v is not None and k not in required + optional]
        if extra:
            raise _fail(path, f"{where}: action {action!r} does not take {', '.join(extra)}")
        if params["duration"] is not None and params["duration"] < 0:
            raise _fail(path, f"{where}: 'duration' must be >= 0")
        if params["lane"] is not None and params["lane"] < 0:
            raise _fail(path, f"{where}: 'lane' must be >= 0")
        if params["speed"] is not None and params["speed"] < 0 and params["speed"] != -1:
            raise _fail(path, f"{where}: 'speed' must be >= 0 or -1 (hand back to SUMO)")
        if params["maneuver"] is not None and params["maneuver"] not in HIDE_MANEUVERS:
            raise _fail(path, f"{where}: maneuver {params['maneuver']!r} is not one of {', '.join(HIDE_MANEUVERS)}")
        if params["maneuver"] is not None and params["duration"] is not None:
            raise _fail(path, f"{where}: hide takes 'duration' or 'maneuver', not both")
        if action == "slowDown" and params["speed"] is not None and params["speed"] < 0:
            raise _fail(path, f"{where}: slowDown needs a 'speed' >= 0")

        events.append(
            ScenarioEvent(
                vehicle=vehicle,
                action=action,
                edge=edge,
                pos=pos if pos is not None else 0.0,
                time=time,
                delay=delay if delay is not None else 0.0,
                name=(elem.get("id") or "").strip(),
                **params,
            )
        )
    return events


def events_path_for_config(config: str | Path) -> Path | None:
    """The event file a ``.sumocfg`` names via ``<?igp2-events href="..."?>``, or None."""
    config = Path(config)
    try:
        tree = etree.parse(str(config), etree.XMLParser(resolve_entities=False, no_network=True))
    except (OSError, etree.XMLSyntaxError) as exc:
        raise _fail(config, f"cannot read SUMO configuration: {str(exc).splitlines()[0]}") from None
    node = tree.getroot().getprevious()
    while node is not None:
        if isinstance(node, etree._ProcessingInstruction) and node.target == PI_TARGET:
            href = node.get("href")
            if not href:
                raise _fail(config, f"<?{PI_TARGET}?> without href=\"...\"")
            return (config.parent / href).resolve()
        node = node.getprevious()
    return None


def load_events_for_config(config: str | Path) -> list[ScenarioEvent]:
    """Events for a SUMO configuration: those of its ``igp2-events`` file, else none."""
    path = events_path_for_config(config)
    return [] if path is None else load_events(path)


class ScenarioEventRunner:
    """Fires each event once, from ``step(sim)`` called after every simulation step.

    ``sim`` is the ``libsumo`` (or ``traci``) module. Vehicles that are not (yet, or any
    more) in the simulation are skipped. ``fired`` lists ``(time, event)`` in firing order.
    """

    def __init__(self, events: list[ScenarioEvent] | tuple[ScenarioEvent, ...]):
        self.events: tuple[ScenarioEvent, ...] = tuple(events)
        self._pending: list[int] = list(range(len(self.events)))
        self._triggered_at: dict[int, float] = {}
        self.fired: list[tuple[float, ScenarioEvent]] = []
        #: Vehicles the ego cannot see now (hide events); the observer leaves them out.
        self.hidden: set[str] = set()
        self._hide_until: dict[str, float] = {}       # vehicle -> end of a timed hiding [s]
        self._hide_maneuver: dict[str, bool] = {}     # vehicle -> its hidden lane change has begun

    @property
    def done(self) -> bool:
        return not self._pending and not self.hidden and not self._hide_maneuver

    def reset(self) -> None:
        self._pending = list(range(len(self.events)))
        self._triggered_at.clear()
        self.fired.clear()
        self.hidden.clear()
        self._hide_until.clear()
        self._hide_maneuver.clear()

    def step(self, sim: Any) -> list[ScenarioEvent]:
        """Check triggers and apply due actions; return the events fired this call. Then
        update the hiding windows (`hidden`) for this step."""
        if not self._pending:
            if self.hidden or self._hide_maneuver:
                self._update_hidden(sim, float(sim.simulation.getTime()), None)
            return []
        now = float(sim.simulation.getTime())
        present = set(sim.vehicle.getIDList())
        fired_now: list[ScenarioEvent] = []
        still: list[int] = []
        where: dict = {}    # vehicle -> (road id, lane position), read once per step
        for idx in self._pending:
            ev = self.events[idx]
            if ev.vehicle not in present:
                still.append(idx)
                continue
            if idx not in self._triggered_at and self._condition(sim, ev, now, where):
                self._triggered_at[idx] = now
            start = self._triggered_at.get(idx)
            if start is not None and now >= start + ev.delay - 1e-9:
                if ev.action in ("hide", "show"):
                    self._occlude(ev, now)
                else:
                    self._apply(sim, ev)
                self.fired.append((now, ev))
                fired_now.append(ev)
            else:
                still.append(idx)
        self._pending = still
        if self.hidden or self._hide_maneuver:
            self._update_hidden(sim, now, present)
        return fired_now

    def _occlude(self, ev: ScenarioEvent, now: float) -> None:
        """Start or end a vehicle's hiding."""
        vid = ev.vehicle
        self._hide_until.pop(vid, None)
        self._hide_maneuver.pop(vid, None)
        self.hidden.discard(vid)
        if ev.action == "show":
            return
        if ev.maneuver is not None:
            self._hide_maneuver[vid] = False        # hidden once the lane change begins
            return
        self.hidden.add(vid)
        if ev.duration is not None:
            self._hide_until[vid] = now + ev.duration

    def _update_hidden(self, sim: Any, now: float, present: set[str] | None) -> None:
        """This step's hidden set: timed hidings that are over and vehicles that left end;
        a maneuver hiding covers the steps with a lateral speed, from the first to the last."""
        if present is None:
            present = set(sim.vehicle.getIDList())
        for vid, end in list(self._hide_until.items()):
            if now >= end - 1e-9 or vid not in present:
                del self._hide_until[vid]
                self.hidden.discard(vid)
        for vid, begun in list(self._hide_maneuver.items()):
            if vid not in present:
                del self._hide_maneuver[vid]
                self.hidden.discard(vid)
                continue
            moving = abs(sim.vehicle.getLateralSpeed(vid)) > LANE_CHANGE_SPEED
            if moving:
                self._hide_maneuver[vid] = True
                self.hidden.add(vid)
            elif begun:                             # the lane change is over: seen again
                del self._hide_maneuver[vid]
                self.hidden.discard(vid)
        for vid in [v for v in self.hidden if v not in present]:
            self.hidden.discard(vid)

    @staticmethod
    def _condition(sim: Any, ev: ScenarioEvent, now: float, where: dict | None = None) -> bool:
        """Whether the event's trigger holds now; `where` caches each vehicle's (road id, lane
        position) within one step (several events often wait for the same vehicle)."""
        if ev.time is not None and now < ev.time - 1e-9:
            return False
        if ev.edge is not None:
            known = where.get(ev.vehicle) if where is not None else None
            if known is None:
                known = [sim.vehicle.getRoadID(ev.vehicle), None]
                if where is not None:
                    where[ev.vehicle] = known
            if known[0] != ev.edge:
                return False
            if known[1] is None:
                known[1] = sim.vehicle.getLanePosition(ev.vehicle)
            if known[1] < ev.pos:
                return False
        return True

    @staticmethod
    def _apply(sim: Any, ev: ScenarioEvent) -> None:
        veh = sim.vehicle
        if ev.action == "slowDown":
            veh.slowDown(ev.vehicle, ev.speed, ev.duration)
        elif ev.action == "setSpeed":
            veh.setSpeed(ev.vehicle, ev.speed)
        elif ev.action == "changeLane":
            veh.changeLane(ev.vehicle, ev.lane, ev.duration)
        elif ev.action == "setSpeedMode":
            veh.setSpeedMode(ev.vehicle, ev.mode)
        elif ev.action == "setLaneChangeMode":
            veh.setLaneChangeMode(ev.vehicle, ev.mode)
        elif ev.action == "remove":
            veh.remove(ev.vehicle)
        else:  # pragma: no cover - load_events validates actions
            raise ValueError(f"unknown scenario event action {ev.action!r}")
