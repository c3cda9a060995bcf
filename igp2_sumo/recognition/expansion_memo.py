"""Macro-action trajectories kept across A* searches and calls (the expansion memo).

Macro-action expansions do not depend on the goal (except Stop, which needs a stopping goal),
and, since inverse planning follows no leaders, not on the other vehicles either except through
give-way decisions: an `ExpansionMemo` keeps each macro action's trajectory from a node state
(times relative to the node) with the give-way decisions it took, for every later search of
any goal, vehicle or call; a kept trajectory is used again while those decisions still hold at
the new time (else the macro action is built in the real context for this call,
`ExpansionCache`). `Expander` gives a search node's children either way.
"""

from __future__ import annotations

import math
import time
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from igp2_sumo.core.goals import Goal, StoppingGoal
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.lane import Lane
from igp2_sumo.planlibrary.give_way import arrival_time, conflict_zone
from igp2_sumo.planlibrary.macro_actions import MacroAction, MacroKind, applicable_macro_actions
from igp2_sumo.planlibrary.maneuvers import DrivingContext, ManeuverNotApplicable, turn
from igp2_sumo.recognition.completion import lane_at_end

if TYPE_CHECKING:
    from igp2_sumo.recognition.astar import AStarParams, SearchNode


class MacroTemplate:
    """A macro action's open-loop trajectory from one node state, with times relative to the
    node (t[0] = 0), and the give-way decisions it took ("go") that must hold again whenever it
    is used at another time. Without leaders (inverse planning follows none) the other vehicles
    only enter a macro action through those decisions, so the same template serves every time
    and every call for which they still say "go"."""

    __slots__ = ("macro", "traj", "lane", "blocked", "checks", "length", "end", "hits", "xy", "bounds")

    def __init__(self, macro: MacroAction, traj: Trajectory, lane: Lane, blocked: bool, checks: tuple,
                 bounds: tuple = ()):
        self.macro = macro
        self.bounds = bounds          # times [s, relative] where a give-way or stop maneuver ends
        self.traj = traj
        self.lane = lane
        self.blocked = blocked
        self.checks = checks          # ((connection, end time rel. [s], end speed [m/s]), ...)
        self.length = traj.path_length
        self.end = (float(traj.x[-1]), float(traj.y[-1]), float(traj.heading[-1]), float(traj.speed[-1]),
                    float(traj.acceleration[-1]), float(traj.t[-1]))
        self.hits: dict = {}
        self.xy = None

    def goal_index(self, goal: Goal, gkey) -> int:
        """First sample inside the goal region, -1 if none (cached per goal)."""
        found = self.hits.get(gkey)
        if found is None:
            if self.xy is None:
                self.xy = np.column_stack([self.traj.x, self.traj.y])
            mask = goal.reached_mask(self.xy, self.traj.speed)
            found = int(np.argmax(mask)) if mask.any() else -1
            self.hits[gkey] = found
        return found


_INAPPLICABLE = object()


class _Entry:
    """What is known about one node state: its applicable macro actions and their templates."""

    __slots__ = ("macros", "templates", "stops")

    def __init__(self):
        self.macros = None            # applicable macro actions (goal-free), in applicability order
        self.templates: dict = {}     # macro key -> MacroTemplate or _INAPPLICABLE
        self.stops: dict = {}         # stopping-goal key -> its Stop macro actions


class ExpansionMemo:
    """Time-invariant macro-action templates by node state (position, heading, speed, lane,
    vehicle size), shared by every search of a recogniser: different goals, maneuver
    hypotheses, vehicles and planning steps. One memo per (map, maneuver params). The least
    recently used node states are dropped beyond `max_nodes`."""

    def __init__(self, max_nodes: int = 6000):
        self.max_nodes = max_nodes
        self.nodes: OrderedDict = OrderedDict()
        self.maneuver_caches: dict = {}    # vehicle dims -> DrivingContext.maneuver_cache
        self.builds = 0                    # templates built
        self.reused = 0                    # templates taken from the memo

    def entry(self, key) -> _Entry:
        nodes = self.nodes
        found = nodes.get(key)
        if found is None:
            found = nodes[key] = _Entry()
            while len(nodes) > self.max_nodes:
                nodes.popitem(last=False)
        else:
            nodes.move_to_end(key)
        return found

    def maneuver_cache(self, dims) -> dict:
        cache = self.maneuver_caches.get(dims)
        if cache is None:
            cache = self.maneuver_caches[dims] = {}
        return cache

    def clear(self) -> None:
        self.nodes.clear()
        self.maneuver_caches.clear()


@dataclass
class ExpansionCache:
    """One call's (one DrivingContext's) share of the work: templates that depend on the time
    (a give-way that waits at this time), and counters. Also carries the persistent memo."""

    children: dict = field(default_factory=dict)    # (node key, time, macro key) -> MacroTemplate
    expansions: int = 0          # nodes expanded
    hits: int = 0                # templates reused from the memo
    builds: int = 0              # templates built
    macro_time: float = 0.0      # [s] spent building macro-action trajectories
    memo: ExpansionMemo | None = None
    _free: dict = field(default_factory=dict)

    def get(self, key):
        return self.children.get(key)

    def free_context(self, context: DrivingContext, dims) -> DrivingContext:
        """The context without other vehicles and signals (its give-way monitors never wait),
        sharing the memo's maneuver cache for the vehicle size."""
        key = (context, dims)            # contexts compare by identity
        found = self._free.get(key)
        if found is None:
            memo = self.memo if self.memo is not None else ExpansionMemo()
            self.memo = memo
            found = DrivingContext(context.road_map, context.params, None, context.give_way_policy, {}, None,
                                   context.horizon_steps, maneuver_cache=memo.maneuver_cache(dims))
            self._free[key] = found
        return found


def _sanitise(traj: Trajectory, stuck_gap: float) -> tuple[Trajectory, bool]:
    """Cut a trajectory where it gets stuck: open-loop speed profiles that run into a standing
    leader creep on at ~0 m/s with huge time steps. Returns (trajectory, blocked)."""
    if len(traj) < 2:
        return traj, False
    gaps = np.diff(traj.t)
    slow = (traj.speed[:-1] < 0.05) & (traj.speed[1:] < 0.05) & (gaps > stuck_gap)
    if not slow.any():
        return traj, False
    i = int(np.argmax(slow))
    return traj.slice(None, float(traj.t[i])), True


def _leaders_ignored(params) -> bool:
    """Inverse planning's maneuvers follow no leaders (leader_min_speed = inf): the other
    vehicles only matter for give-way decisions."""
    return math.isinf(params.leader_min_speed) and params.leader_min_speed > 0


def must_wait(context: DrivingContext, connection, end_time: float, end_speed: float) -> bool:
    """The open-loop give-way decision of `Maneuver._wait_at_line`: would a vehicle arriving at
    the line at `end_time` [s] with `end_speed` [m/s] have to wait?"""
    p = context.params
    mon = context.monitor(connection)
    zone_start = conflict_zone(connection, p.give_way).zone_start_s
    k = context.others.index(end_time) if context.others is not None else 0
    return mon.must_wait(k, arrival_time(zone_start, end_speed, p.acceleration))


def _recorded_open_loop(macro: MacroAction, state: AgentState, context: DrivingContext, record: bool):
    """`MacroAction.open_loop`, also returning each give-way maneuver's arrival (end time, end
    speed) when `record`, and the times where its give-way and stop maneuvers end (at a line or
    a stopping point, where the speed is set by the targets: turn speed or standstill)."""
    checks = []
    ends = []

    def on_maneuver(maneuver, piece: Trajectory, so_far: Trajectory) -> None:
        if record and maneuver.yields and maneuver.connection is not None:
            checks.append((maneuver.connection, float(piece.t[-1]), float(piece.speed[-1])))
        if maneuver.yields or maneuver.stops:
            ends.append(float(so_far.t[-1]))

    traj, maneuvers = macro.open_loop(state, context, on_maneuver)
    return traj, maneuvers, checks, ends


def _finish_child(macro, traj, maneuvers, state, context, params) -> tuple[Trajectory, Lane, bool] | None:
    traj, blocked = _sanitise(traj, params.stuck_gap)
    if traj.path_length < params.min_progress and macro.kind is not MacroKind.STOP:
        return None
    lane = lane_at_end(maneuvers[-1], traj.final_state, context.road_map) if maneuvers else None
    if lane is None:
        return None
    if lane.is_internal and lane.connection is not None and not blocked:
        # A macro action that ends inside a junction (a lane change in a roundabout) leaves
        # only a long Continue that passes every exit: drive out of the junction first.
        try:
            out = turn(traj.final_state, lane.connection, context.params).open_loop(traj.final_state, context)
        except ManeuverNotApplicable:
            return None
        traj, blocked = _sanitise(traj.concat(out), params.stuck_gap)
        lane = lane.connection.to_lane
    return traj, lane, blocked


def _relative(traj: Trajectory, t0: float) -> Trajectory:
    return Trajectory._own(traj.t - t0, traj.x, traj.y, traj.heading, traj.speed, traj.acceleration, traj.dims)


def _template(macro, state, context, params, record: bool) -> MacroTemplate | None:
    try:
        traj, maneuvers, checks, ends = _recorded_open_loop(macro, state, context, record)
    except ManeuverNotApplicable:
        return None
    done = _finish_child(macro, traj, maneuvers, state, context, params)
    if done is None:
        return None
    traj, lane, blocked = done
    t0 = state.time
    end = float(traj.t[-1])
    checks = tuple((c, t - t0, v) for c, t, v in checks if t <= end + 1e-9)
    bounds = tuple(t - t0 for t in ends if t < end - 1e-9)
    return MacroTemplate(macro, _relative(traj, t0), lane, blocked, checks, bounds)


def _free_template(macro, state, free, params) -> MacroTemplate | None:
    """The template of `macro` from `state` with no other vehicles (no give-way ever waits)."""
    return _template(macro, state, free, params, True)


def _dynamic_template(macro, state, context, params) -> MacroTemplate | None:
    """The template of `macro` from `state` in the real context (a give-way may wait)."""
    t = _template(macro, state, context, params, False)
    if t is not None:
        t.checks = ()
    return t


class Expander:
    """Children of search nodes from the memo (valid at the node's time) or built."""

    def __init__(self, context: DrivingContext, params: AStarParams, cache: ExpansionCache, dims):
        self.context = context
        self.params = params
        self.cache = cache
        if cache.memo is None:
            cache.memo = ExpansionMemo()
        self.memo = cache.memo
        self.free = cache.free_context(context, dims)
        self.static = _leaders_ignored(context.params)

    def _entry(self, node: SearchNode) -> _Entry:
        entry = self.memo.entry(node.key())
        if entry.macros is None:
            entry.macros = applicable_macro_actions(node.state(), self.free, node.lane, goal=None)
        return entry

    def macros(self, node: SearchNode) -> list[MacroAction]:
        return self._entry(node).macros

    def stop_macros(self, node: SearchNode, goal: StoppingGoal, gkey) -> list[MacroAction]:
        entry = self._entry(node)
        found = entry.stops.get(gkey)
        if found is None:
            found = [m for m in applicable_macro_actions(node.state(), self.free, node.lane, goal=goal)
                     if m.kind is MacroKind.STOP]
            entry.stops[gkey] = found
        return found

    def template(self, node: SearchNode, macro: MacroAction) -> MacroTemplate | None:
        """The macro action's template at the node, valid at the node's time; None if it does not apply."""
        if not self.static:
            return self._dynamic(node, macro)
        cache = self.cache
        entry = self._entry(node)
        found = entry.templates.get(macro.key)
        if found is None:
            started = time.perf_counter()
            found = _free_template(macro, node.state(), self.free, self.params)
            entry.templates[macro.key] = _INAPPLICABLE if found is None else found
            cache.builds += 1
            self.memo.builds += 1
            cache.macro_time += time.perf_counter() - started
            if found is None:
                return None
        elif found is _INAPPLICABLE:
            return None
        else:
            cache.hits += 1
            self.memo.reused += 1
        for connection, t_end, v_end in found.checks:
            if must_wait(self.context, connection, node.time + t_end, v_end):
                return self._dynamic(node, macro)
        return found

    def _dynamic(self, node: SearchNode, macro: MacroAction) -> MacroTemplate | None:
        """Built in the real context at the node's time (a give-way that waits now), kept for the call."""
        key = (node.key(), round(node.time, 3), macro.key)
        found = self.cache.children.get(key, _INAPPLICABLE)
        if found is _INAPPLICABLE:
            started = time.perf_counter()
            found = _dynamic_template(macro, node.state(), self.context, self.params)
            self.cache.children[key] = found
            self.cache.builds += 1
            self.cache.macro_time += time.perf_counter() - started
        return found

    def children(self, node: SearchNode) -> list[MacroTemplate]:
        out = []
        for macro in self.macros(node):
            t = self.template(node, macro)
            if t is not None:
                out.append(t)
        return out


__all__ = ["ExpansionCache", "ExpansionMemo", "Expander", "MacroTemplate", "must_wait"]
