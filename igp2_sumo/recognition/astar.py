"""Inverse planning by A* over macro actions (paper, Section III-D, Inverse Planning).

The search starts after the vehicle's current maneuver is completed (`complete_maneuver`).
A node is the state reached after a sequence of macro actions (open loop, the other vehicles
following their predictions in the DrivingContext) together with the trajectory so far;
its cost l is the driving time [s] since the search start and the heuristic h the straight-line
distance to the goal region divided by the map's highest speed limit (admissible). A goal is
reached when a trajectory passes through its region (a StoppingGoal also asks for standstill,
which the Stop macro action produces); the plan's trajectory is cut there. Every goal node
popped from the open list is a plan, so the search returns the K cheapest plans it finds
within its expansion and time budgets.

`multi_goal_search` finds the plans to several goals in one pass (ordered by cost plus the
smallest heuristic over the goals still searched for, which keeps each goal's plans in cost
order); `astar_search` is the one-goal case. `follow_plan` re-evaluates a plan found earlier
from a new start.

Macro-action expansions do not depend on the goal (except Stop, which needs a stopping goal),
and, since inverse planning follows no leaders, not on the other vehicles either except through
give-way decisions: an `ExpansionMemo` keeps each macro action's trajectory from a node state
(times relative to the node) with the give-way decisions it took, for every later search of
any goal, vehicle or call; a kept trajectory is used again while those decisions still hold at
the new time (else the macro action is built in the real context for this call,
`ExpansionCache`). A node's trajectory is the chain of its pieces, assembled once per plan.
"""

from __future__ import annotations

import heapq
import itertools
import math
import time
from collections import OrderedDict
from dataclasses import dataclass, field, replace

import numpy as np

from igp2_sumo.core.goals import Goal, StoppingGoal
from igp2_sumo.core.observation import ManeuverKind
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.lane import Lane
from igp2_sumo.map.road_map import RoadMap, wrap_angle
from igp2_sumo.planlibrary.give_way import arrival_time, conflict_zone
from igp2_sumo.planlibrary.macro_actions import MacroAction, MacroKind, applicable_macro_actions
from igp2_sumo.planlibrary.maneuvers import (DrivingContext, Maneuver, ManeuverNotApplicable, follow_lane,
                                             lane_change, turn)
from igp2_sumo.planlibrary.paths import LaneSequence
from igp2_sumo.planlibrary.speed_profile import stationary


@dataclass(frozen=True)
class AStarParams:
    """Search budgets and pruning."""

    plans: int = 2                   #: K: plans returned per goal (paper: 2)
    max_expansions: int = 60         #: nodes expanded at most per search
    time_budget: float | None = None  #: [s] CPU time per search, off by default: a time cutoff makes
                                      #: results depend on the machine; the expansion counts bound a search
    max_depth: int = 6               #: macro actions per plan at most
    min_progress: float = 0.5        #: [m] a macro action moving less than this is not a step
    revisit_distance: float = 3.0    #: [m] a node ending this close to an ancestor's end is a loop
    stuck_gap: float = 5.0           #: [s] a sample gap this long at ~0 m/s means blocked for good
    plan_cost_window: float = 4.0    #: [s] alternative plans costlier than the best by more than this
                                     #: are not searched for (Boltzmann weight < e^-4 at gamma 1)
    max_total_expansions: int = 600  #: multi-goal search: nodes expanded at most for all goals together


# -- completing the current maneuver ---------------------------------------------------------
@dataclass(frozen=True, eq=False)
class Completion:
    """The completed current maneuver: its trajectory (from the vehicle's state; one sample
    when there is nothing to complete), the lane the vehicle is on afterwards, and the macro
    actions the search may start with (None: any)."""

    maneuver: ManeuverKind
    trajectory: Trajectory
    lane: Lane
    first_kinds: frozenset | None = None


def _single(state: AgentState) -> Trajectory:
    return Trajectory.from_states([state])


def _lane_change_target(state: AgentState, lane: Lane, left: bool, offset: float = 0.3) -> tuple[Lane, bool] | None:
    """(target lane, already in it) of a lane change in progress, or None when impossible.

    SUMO switches the lane id half-way: a vehicle already on the far side of the new lane's
    centre (left of it when moving right) is in its target lane and only aligns."""
    if lane.is_internal:
        return None
    _, d = lane.local_coordinates(state.position)
    coming_from_other_side = d < -offset if left else d > offset
    neighbour = lane.left if left else lane.right
    if coming_from_other_side or neighbour is None:
        return (lane, True) if (coming_from_other_side or abs(d) > 0.05) else None
    return neighbour, False


def _align(state: AgentState, lane: Lane, context: DrivingContext, kind: ManeuverKind) -> Trajectory:
    """Blend onto the centre line of `lane` (the end of a lane change)."""
    p = context.params
    s0, _ = lane.local_coordinates(state.position)
    # Stay on this lane: driving on into the junction ahead would pass its exits.
    end = min(lane.length - 0.5, s0 + min(max(3.0, state.speed), 8.0) + 2.0)
    try:
        m = follow_lane(state, [lane], p, end_s=end, kind=kind)
    except ManeuverNotApplicable:
        return _single(state)
    return m.open_loop(state, context)


def _wait_in_junction(state: AgentState, lane: Lane, context: DrivingContext) -> Trajectory:
    """Give-way inside a junction (a left turn at its internal stop line): stand until the
    predictions say the conflict zone is clear, then drive out along the internal lanes."""
    p = context.params
    connection = lane.connection
    others = context.others
    traj = _single(state)
    start = state
    if others is not None and others.count:
        mon = context.monitor(connection)
        zone = conflict_zone(connection, p.give_way)
        s_in, _ = LaneSequence(tuple(connection.via)).local_coordinates(state.position)
        arrival = arrival_time(max(zone.zone_start_s - s_in, 0.0), 0.0, p.acceleration)
        k = others.index(state.time)
        k0 = k
        while k < context.horizon_steps - 1 and mon.must_wait(k, arrival):
            k += 1
        if k > k0:
            t_go = others.t0 + k * others.dt
            traj = stationary(state.position, state.heading, state.time, max(t_go - state.time, 0.1), 0.5,
                              state.dims)
            start = traj.final_state
    try:
        rest = turn(start, connection, p).open_loop(start, context)
    except ManeuverNotApplicable:
        return traj
    return traj.concat(rest) if len(traj) > 1 else rest


def complete_maneuver(kind: ManeuverKind, state: AgentState, lane: Lane, context: DrivingContext
                      ) -> Trajectory | None:
    """The trajectory that completes maneuver `kind` from `state` on `lane` (one sample when
    there is nothing to complete), or None when the maneuver does not apply there."""
    done = completion(kind, state, lane, context)
    return None if done is None else done.trajectory


def completion(kind: ManeuverKind, state: AgentState, lane: Lane, context: DrivingContext) -> Completion | None:
    """`complete_maneuver` with the lane afterwards and the allowed first macro actions.

    lane-follow: nothing to complete (inside a junction: drive out of it). lane-change-left/right: finish the change into the
    neighbour lane (align when already in it). turn-left/right (inside a junction): follow
    the internal lanes out. give-way: nothing to complete before a junction, but the first
    macro action must be an Exit; inside a junction, wait for the conflict zone to clear,
    then drive out. stop: stand still where it is for the stop duration."""
    p = context.params
    try:
        if kind is ManeuverKind.LANE_FOLLOW:
            if lane.is_internal and lane.connection is not None:
                # Inside a junction the only macro action is a long Continue that would drive
                # past every exit (in a roundabout): finish the junction first.
                m = turn(state, lane.connection, p)
                return Completion(kind, m.open_loop(state, context), lane.connection.to_lane)
            return Completion(kind, _single(state), lane)
        if kind in (ManeuverKind.LANE_CHANGE_LEFT, ManeuverKind.LANE_CHANGE_RIGHT):
            left = kind is ManeuverKind.LANE_CHANGE_LEFT
            target = _lane_change_target(state, lane, left)
            if target is None:
                return None
            target_lane, aligned = target
            if aligned:
                return Completion(kind, _align(state, target_lane, context, kind), target_lane)
            # Mid-change, only the rest of the lateral move remains: shorten the maneuver.
            _, d_target = target_lane.local_coordinates(state.position)
            frac = min(max(abs(d_target) / max(target_lane.width, 0.1), 0.2), 1.0)
            pc = replace(p, lane_change_time=p.lane_change_time * frac,
                         min_lane_change_length=p.min_lane_change_length * frac)
            m = lane_change(state, lane, left, pc)
            traj = m.open_loop(state, context)
            return Completion(kind, traj, _lane_at_end(m, traj.final_state, context.road_map))
        if kind in (ManeuverKind.TURN_LEFT, ManeuverKind.TURN_RIGHT):
            connection = lane.connection if lane.is_internal else None
            if connection is None:
                return None
            m = turn(state, connection, p)
            return Completion(kind, m.open_loop(state, context), connection.to_lane)
        if kind is ManeuverKind.GIVE_WAY:
            if lane.is_internal:
                if lane.connection is None:
                    return None
                return Completion(kind, _wait_in_junction(state, lane, context), lane.connection.to_lane)
            if not lane.outgoing_connections:
                return None
            return Completion(kind, _single(state), lane, frozenset({MacroKind.EXIT}))
        if kind is ManeuverKind.STOP:
            traj = stationary(state.position, state.heading, state.time, p.stop_duration, 0.5, state.dims)
            return Completion(kind, traj, lane)
    except ManeuverNotApplicable:
        return None
    return None


def _lane_at_end(maneuver: Maneuver, state: AgentState, road_map: RoadMap) -> Lane:
    """The lane (of those a maneuver drives) the vehicle is on at `state`."""
    best, best_score = None, math.inf
    x, y = float(state.position[0]), float(state.position[1])
    for lane in maneuver.lanes:
        s, d, dist = lane.centre.project_xy(x, y)
        if s < -1.0 or s > lane.length + 1.0:
            continue
        dh = abs(wrap_angle(state.heading - lane.heading_at(min(max(s, 0.0), lane.length))))
        score = float(dist) + 2.0 * dh
        if score < best_score - 1e-9 or (abs(score - best_score) < 0.05 and best is not None):
            best, best_score = lane, score
    if best is None:
        best = road_map.best_lane_at(state.position, state.heading) or maneuver.lanes[-1]
    return best


# -- search ----------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class Child:
    """One macro action applied at a node: its open-loop trajectory and where it ends."""

    macro: MacroAction
    trajectory: Trajectory
    lane: Lane
    blocked: bool = False       # ended standing behind something that never moves


@dataclass(frozen=True, eq=False)
class Plan:
    """A plan to a goal: the macro actions after the completed maneuver and the trajectory
    (completion + macro actions, from the search start) cut where the goal is reached."""

    macro_actions: tuple[MacroAction, ...]
    trajectory: Trajectory
    cost: float                 # [s] driving time from the search start to the goal
    boundaries: tuple[int, ...] = ()   # trajectory indices where a give-way or stop maneuver ends

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(m.name for m in self.macro_actions)

    @property
    def keys(self) -> tuple[tuple, ...]:
        """The macro actions' identities (`MacroAction.key`), to re-evaluate the plan later."""
        return tuple(m.key for m in self.macro_actions)


@dataclass(frozen=True, eq=False)
class SearchResult:
    """The plans found (cheapest first) and what the search did."""

    plans: tuple[Plan, ...]
    expansions: int
    exhausted: bool             # the open list ran empty (no budget limit was hit)
    elapsed: float              # [s] wall time
    message: str = ""


# -- macro-action trajectories, cached across searches and calls --------------------------------
class _Template:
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

#: SearchResult.message of a search that stopped at its expansion or CPU-time budget (its plans
#: are not all a search of the same tree with a larger budget would find)
EXPANSION_BUDGET = "expansion budget"
TIME_BUDGET = "time budget"


class _Entry:
    """What is known about one node state: its applicable macro actions and their templates."""

    __slots__ = ("macros", "templates", "stops")

    def __init__(self):
        self.macros = None            # applicable macro actions (goal-free), in applicability order
        self.templates: dict = {}     # macro key -> _Template or _INAPPLICABLE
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

    children: dict = field(default_factory=dict)    # (node key, time, macro key) -> _Template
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
        key = (id(context), dims)
        found = self._free.get(key)
        if found is None:
            memo = self.memo if self.memo is not None else ExpansionMemo()
            self.memo = memo
            found = DrivingContext(context.road_map, context.params, None, context.give_way_policy, {}, None,
                                   context.horizon_steps, maneuver_cache=memo.maneuver_cache(dims))
            self._free[key] = found
        return found


def _state_key(state: AgentState) -> tuple:
    return (round(state.time, 3), round(state.x, 2), round(state.y, 2), round(state.heading, 3),
            round(state.speed, 2))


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


def _goal_index(traj: Trajectory, goal: Goal) -> int | None:
    mask = goal.reached_mask(traj.xy, traj.speed)
    if not mask.any():
        return None
    return int(np.argmax(mask))


def _cut(traj: Trajectory, index: int) -> Trajectory:
    return traj.slice(None, float(traj.t[index]))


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


def _macro_open_loop(macro: MacroAction, state: AgentState, context: DrivingContext, record: bool):
    """`MacroAction.open_loop`, also returning each give-way maneuver's arrival (end time, end
    speed) when `record`, and the times where its give-way and stop maneuvers end (at a line or
    a stopping point, where the speed is set by the targets: turn speed or standstill)."""
    traj = None
    maneuvers = []
    checks = []
    ends = []
    current = state
    for index in range(macro.steps):
        maneuver = macro.maneuver(index, current, context)
        if maneuver is None:
            continue
        piece = maneuver.open_loop(current, context)
        if record and maneuver.yields and maneuver.connection is not None:
            checks.append((maneuver.connection, float(piece.t[-1]), float(piece.speed[-1])))
        maneuvers.append(maneuver)
        traj = piece if traj is None else traj.concat(piece)
        if maneuver.yields or maneuver.stops:
            ends.append(float(traj.t[-1]))
        current = traj.final_state
    if traj is None:
        raise ManeuverNotApplicable(f"{macro.name}: nothing to do from here")
    return traj, maneuvers, checks, ends


def _finish_child(macro, traj, maneuvers, state, context, params) -> tuple[Trajectory, Lane, bool] | None:
    traj, blocked = _sanitise(traj, params.stuck_gap)
    if traj.path_length < params.min_progress and macro.kind is not MacroKind.STOP:
        return None
    lane = _lane_at_end(maneuvers[-1], traj.final_state, context.road_map) if maneuvers else None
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


def _build_child(macro: MacroAction, state: AgentState, context: DrivingContext, params: AStarParams) -> Child | None:
    """The macro action from `state` in `context` (others, signals and all), as A* uses it."""
    try:
        traj, maneuvers, _, _ = _macro_open_loop(macro, state, context, False)
    except ManeuverNotApplicable:
        return None
    done = _finish_child(macro, traj, maneuvers, state, context, params)
    if done is None:
        return None
    traj, lane, blocked = done
    return Child(macro, traj, lane, blocked)


def _relative(traj: Trajectory, t0: float) -> Trajectory:
    return Trajectory._own(traj.t - t0, traj.x, traj.y, traj.heading, traj.speed, traj.acceleration, traj.dims)


def _template(macro, state, context, params, record: bool) -> _Template | None:
    try:
        traj, maneuvers, checks, ends = _macro_open_loop(macro, state, context, record)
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
    return _Template(macro, _relative(traj, t0), lane, blocked, checks, bounds)


def _free_template(macro, state, free, params) -> _Template | None:
    """The template of `macro` from `state` with no other vehicles (no give-way ever waits)."""
    return _template(macro, state, free, params, True)


def _dynamic_template(macro, state, context, params) -> _Template | None:
    """The template of `macro` from `state` in the real context (a give-way may wait)."""
    t = _template(macro, state, context, params, False)
    if t is not None:
        t.checks = ()
    return t


class _Node:
    __slots__ = ("x", "y", "heading", "speed", "acc", "time", "lane", "cost", "depth", "ends", "blocked",
                 "parent", "piece", "cut", "macros", "passed", "h", "dims")

    def __init__(self, x, y, heading, speed, acc, time_, lane, cost, depth, ends, blocked, parent, piece, cut,
                 macros, passed, dims):
        self.x, self.y, self.heading, self.speed, self.acc, self.time = x, y, heading, speed, acc, time_
        self.lane = lane
        self.cost = cost
        self.depth = depth
        self.ends = ends
        self.blocked = blocked
        self.parent = parent
        self.piece = piece            # _Template applied at the parent (None: the root)
        self.cut = cut                # last sample of the piece kept (goal reached), None: all
        self.macros = macros
        self.passed = passed          # goal indices reached on the way here (no plans for them below)
        self.h = None
        self.dims = dims

    def state(self) -> AgentState:
        return AgentState(self.time, np.array([self.x, self.y]), self.heading, self.speed, self.acc, self.dims)

    def key(self) -> tuple:
        return (round(self.x, 2), round(self.y, 2), round(self.heading, 3), round(self.speed, 2), self.lane.id,
                self.dims)


class _Expander:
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

    def _entry(self, node: _Node) -> _Entry:
        entry = self.memo.entry(node.key())
        if entry.macros is None:
            entry.macros = applicable_macro_actions(node.state(), self.free, node.lane, goal=None)
        return entry

    def macros(self, node: _Node) -> list[MacroAction]:
        return self._entry(node).macros

    def stop_macros(self, node: _Node, goal: StoppingGoal, gkey) -> list[MacroAction]:
        entry = self._entry(node)
        found = entry.stops.get(gkey)
        if found is None:
            found = [m for m in applicable_macro_actions(node.state(), self.free, node.lane, goal=goal)
                     if m.kind is MacroKind.STOP]
            entry.stops[gkey] = found
        return found

    def template(self, node: _Node, macro: MacroAction) -> _Template | None:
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

    def _dynamic(self, node: _Node, macro: MacroAction) -> _Template | None:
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

    def children(self, node: _Node) -> list[_Template]:
        out = []
        for macro in self.macros(node):
            t = self.template(node, macro)
            if t is not None:
                out.append(t)
        return out


def max_speed_limit(road_map: RoadMap) -> float:
    """The highest lane speed limit of a map [m/s] (cached on the map object)."""
    cached = getattr(road_map, "_igp2_max_speed_limit", None)
    if cached is None:
        cached = max((lane.speed_limit for lane in road_map.lanes.values()), default=15.0)
        try:
            road_map._igp2_max_speed_limit = cached
        except AttributeError:
            pass
    return cached


def goal_cache_key(goal: Goal) -> tuple:
    return (goal.key(), float(getattr(goal, "radius", 0.0)), float(getattr(goal, "max_speed", -1.0)),
            type(goal).__name__)


def _root(start: Completion) -> _Node:
    end = start.trajectory.final_state
    t_start = start.trajectory.start_time
    return _Node(end.x, end.y, end.heading, end.speed, end.acceleration, end.time, start.lane,
                 end.time - t_start, 0, (end.position,), False, None, None, None, (), frozenset(),
                 end.dims)


def _child_node(node: _Node, t: _Template, t_start: float, passed) -> _Node:
    x, y, heading, speed, acc, t_end = t.end
    time_ = node.time + t_end
    return _Node(x, y, heading, speed, acc, time_, t.lane, time_ - t_start, node.depth + 1,
                 node.ends + (np.array([x, y]),), t.blocked, node, t, None, node.macros + (t.macro,), passed,
                 node.dims)


def _reached_node(node: _Node, t: _Template, index: int, t_start: float) -> _Node:
    tr = t.traj
    time_ = node.time + float(tr.t[index])
    return _Node(float(tr.x[index]), float(tr.y[index]), float(tr.heading[index]), float(tr.speed[index]),
                 float(tr.acceleration[index]), time_, t.lane, time_ - t_start, node.depth + 1, node.ends, False,
                 node, t, index, node.macros + (t.macro,), node.passed, node.dims)


def _loops(node: _Node, t: _Template, distance: float) -> bool:
    x, y = t.end[0], t.end[1]
    return any(math.hypot(x - e[0], y - e[1]) < distance for e in node.ends)


def _assemble(node: _Node, start: Completion) -> tuple[Trajectory, tuple[int, ...]]:
    """The plan's trajectory: the completion, then every piece shifted to its node's time (a
    piece's samples at or before the previous end dropped, as `Trajectory.concat` does); and
    the indices where a give-way or stop maneuver ends."""
    chain = []
    n = node
    while n.piece is not None:
        chain.append(n)
        n = n.parent
    chain.reverse()
    base = start.trajectory
    cols = [[base.t], [base.x], [base.y], [base.heading], [base.speed], [base.acceleration]]
    end = float(base.t[-1])
    single = len(base) == 1
    marks = []
    for k, child in enumerate(chain):
        tr = child.piece.traj
        t0 = child.parent.time
        t = tr.t + t0
        stop = len(tr) if child.cut is None else int(np.searchsorted(t, t[child.cut] + 1e-9, side="right"))
        if k == 0 and single:
            keep = slice(0, stop)
            cols = [[], [], [], [], [], []]
        else:
            first = int(np.searchsorted(t[:stop], end + 1e-9, side="right"))
            keep = slice(first, stop)
        for col, arr in zip(cols, (t, tr.x, tr.y, tr.heading, tr.speed, tr.acceleration)):
            col.append(arr[keep])
        if stop > 0:
            end = max(end, float(t[stop - 1]))
        marks.extend(t0 + b for b in child.piece.bounds)
    traj = Trajectory._own(*(np.concatenate(c) for c in cols), base.dims)
    n_samples = len(traj)
    idx = sorted({int(np.searchsorted(traj.t, m - 1e-9)) for m in marks})
    return traj, tuple(i for i in idx if 0 < i < n_samples - 1)


def _assembled(node: _Node, start: Completion) -> tuple[Trajectory, float, tuple[int, ...]]:
    traj, bounds = _assemble(node, start)
    return traj, node.cost, bounds


def _same_plan(a: tuple, b: tuple) -> bool:
    return abs(a[0] - b[0]) < 1e-3 and abs(a[1] - b[1]) < 0.05 and math.hypot(a[2] - b[2], a[3] - b[3]) < 0.05


def _signature(node: _Node) -> tuple:
    """(end time, path length, end x, end y) of a reached node's plan, without assembling it."""
    length = 0.0
    n = node
    while n.piece is not None:
        tr = n.piece.traj
        if n.cut is None:
            length += n.piece.length
        else:
            xs, ys = tr.x[: n.cut + 1], tr.y[: n.cut + 1]
            length += float(np.sum(np.hypot(np.diff(xs), np.diff(ys))))
        n = n.parent
    return (node.time, length, node.x, node.y)


def multi_goal_search(start: Completion, goals, context: DrivingContext, params: AStarParams = AStarParams(),
                      cache: ExpansionCache | None = None) -> list[SearchResult]:
    """The K cheapest plans to each of `goals` from the end of the completed maneuver, in one
    A* pass: nodes are ordered by cost + the smallest heuristic over the goals still searched
    for (admissible for each of them, so every goal's plans come out in cost order); a goal is
    done when it has K plans, when nothing within `plan_cost_window` of its best plan is left,
    when its own search would have spent `max_expansions` (the expanded nodes with
    cost + its heuristic below the current level: those it would have expanded first), or
    when the open list runs empty. With one goal this is `astar_search`."""
    started = time.perf_counter()
    started_cpu = time.process_time()
    cache = cache if cache is not None else ExpansionCache()
    goals = list(goals)
    n_goals = len(goals)
    if n_goals == 0:
        return []
    v_max = max(max_speed_limit(context.road_map), 1.0)
    dims = start.trajectory.final_state.dims
    expander = _Expander(context, params, cache, dims)
    t_start = start.trajectory.start_time
    gkeys = [goal_cache_key(g) for g in goals]
    points = np.array([g.point for g in goals], dtype=float).reshape(-1, 2)
    radii = np.array([float(getattr(g, "radius", 0.0)) for g in goals])
    stopping = [i for i, g in enumerate(goals) if isinstance(g, StoppingGoal)]
    plans: list[list] = [[] for _ in goals]          # (node, signature)
    open_goals = set(range(n_goals))
    messages = [""] * n_goals
    charged = [0] * n_goals                          # expansions goal j's own search would have made
    pending: list[list] = [[] for _ in goals]        # f_j of the expanded nodes not yet counted for j
    exhausted = [False] * n_goals
    results: list[SearchResult | None] = [None] * n_goals

    def finish(j: int, message: str = "", empty: bool = False) -> None:
        if j in open_goals:
            open_goals.discard(j)
            messages[j] = message
            exhausted[j] = empty

    root = _root(start)
    passed0 = set()
    for j, goal in enumerate(goals):
        first = _goal_index(start.trajectory, goal)
        if first is not None:
            traj = _cut(start.trajectory, first)
            results[j] = SearchResult((Plan((), traj, traj.end_time - t_start),), 0, True,
                                      time.perf_counter() - started, "reached while completing the current maneuver")
            open_goals.discard(j)
            passed0.add(j)
    root.passed = frozenset(passed0)

    def heuristics(node: _Node) -> np.ndarray:
        if node.h is None:
            dist = np.hypot(points[:, 0] - node.x, points[:, 1] - node.y) - radii
            node.h = np.maximum(dist, 0.0) / v_max
        return node.h

    def key_of(node: _Node) -> tuple[float, int]:
        h = heuristics(node)
        best, arg = math.inf, -1
        for j in open_goals:
            if j not in node.passed and h[j] < best:
                best, arg = h[j], j
        return node.cost + best, arg

    counter = itertools.count()
    heap = []
    if open_goals:
        f0, _ = key_of(root)
        heap.append((f0, next(counter), root, -1))
    total = 0
    budget_hit = ""
    while heap and open_goals:
        f, _, node, reached_goal = heapq.heappop(heap)
        # Every node with f_j below the current level has been expanded: goal j's own search
        # would have expanded those, so its budget is spent when they reach max_expansions.
        for j in list(open_goals):
            waiting = pending[j]
            while waiting and waiting[0] < f - 1e-12:
                heapq.heappop(waiting)
                charged[j] += 1
            if charged[j] >= params.max_expansions:
                finish(j, EXPANSION_BUDGET)
            elif plans[j] and f > plans[j][0][0].cost + params.plan_cost_window:
                finish(j)
        if not open_goals:
            break
        if reached_goal >= 0:
            j = reached_goal
            if j not in open_goals:
                continue
            sig = _signature(node)
            if not any(_same_plan(sig, other) for _, other in plans[j]):
                plans[j].append((node, sig))
            if len(plans[j]) >= params.plans:
                finish(j)
            continue
        f_now, arg = key_of(node)
        if arg < 0:
            continue                         # serves no goal that is still searched for
        if f_now > f + 1e-9:
            heapq.heappush(heap, (f_now, next(counter), node, -1))
            continue
        if node.blocked or node.depth >= params.max_depth:
            continue
        if total >= params.max_total_expansions:
            budget_hit = EXPANSION_BUDGET
            break
        if params.time_budget is not None and time.process_time() - started_cpu > params.time_budget:
            budget_hit = TIME_BUDGET
            break
        total += 1
        cache.expansions += 1
        wanted = [j for j in open_goals if j not in node.passed]
        h = node.h
        for j in wanted:
            heapq.heappush(pending[j], node.cost + float(h[j]))
        children = [(t, None) for t in expander.children(node)]
        for j in stopping:
            if j in wanted:
                children += [(t, j) for t in (expander.template(node, m)
                                              for m in expander.stop_macros(node, goals[j], gkeys[j]))
                             if t is not None]
        if node.depth == 0 and start.first_kinds is not None:
            children = [c for c in children if c[0].macro.kind in start.first_kinds]
        for t, only in children:
            newly = []
            for j in ((only,) if only is not None else wanted):
                index = t.goal_index(goals[j], gkeys[j])
                if index >= 0:
                    n = _reached_node(node, t, index, t_start)
                    heapq.heappush(heap, (n.cost, next(counter), n, j))
                    newly.append(j)
            if only is not None:
                continue
            if _loops(node, t, params.revisit_distance):
                continue
            passed = node.passed.union(newly) if newly else node.passed
            if all(j in passed for j in wanted):
                continue
            n = _child_node(node, t, t_start, passed)
            fn, arg = key_of(n)
            if arg >= 0:
                heapq.heappush(heap, (fn, next(counter), n, -1))
    elapsed = time.perf_counter() - started
    for j in list(open_goals):
        finish(j, budget_hit, empty=False) if budget_hit else finish(j, "", empty=not heap)
    out = []
    for j, goal in enumerate(goals):
        if results[j] is not None:
            out.append(results[j])
            continue
        found = tuple(Plan(n.macros, *_assembled(n, start)) for n, _ in plans[j])
        message = messages[j] or ("" if found else "no macro-action sequence reaches the goal")
        out.append(SearchResult(found, charged[j], exhausted[j], elapsed, message))
    return out


def astar_search(start: Completion, goal: Goal, context: DrivingContext,
                 params: AStarParams = AStarParams(), cache: ExpansionCache | None = None) -> SearchResult:
    """The K cheapest plans to `goal` from the end of the completed maneuver `start`."""
    return multi_goal_search(start, [goal], context, params, cache)[0]


def follow_plan(start: Completion, goal: Goal, keys: tuple, context: DrivingContext,
                params: AStarParams = AStarParams(), cache: ExpansionCache | None = None) -> Plan | None:
    """Re-evaluate a plan found earlier (its macro actions' keys) from a new start: the same
    macro actions, applied where they apply now, until the goal is reached. The vehicle may
    have done the first ones already: every suffix of the plan that applies is tried and the
    cheapest plan returned. None when none applies or reaches the goal."""
    cache = cache if cache is not None else ExpansionCache()
    t_start = start.trajectory.start_time
    first = _goal_index(start.trajectory, goal)
    if first is not None:
        traj = _cut(start.trajectory, first)
        return Plan((), traj, traj.end_time - t_start)
    expander = _Expander(context, params, cache, start.trajectory.final_state.dims)
    gkey = goal_cache_key(goal)
    root = _root(start)
    stop_goal = goal if isinstance(goal, StoppingGoal) else None
    allowed = None if start.first_kinds is None else {k.value for k in start.first_kinds}
    best = None
    for skip in range(len(keys)):
        node = root
        for key in keys[skip:]:
            if node.blocked or node.depth >= params.max_depth:
                break
            if node.depth == 0 and allowed is not None and key[0] not in allowed:
                break
            macros = expander.macros(node)
            if stop_goal is not None and key[0] == MacroKind.STOP.value:
                macros = expander.stop_macros(node, stop_goal, gkey)
            macro = next((m for m in macros if m.key == key), None)
            t = expander.template(node, macro) if macro is not None else None
            if t is None:
                break
            cache.expansions += 1
            index = t.goal_index(goal, gkey)
            if index >= 0:
                reached = _reached_node(node, t, index, t_start)
                if best is None or reached.cost < best.cost - 1e-9:
                    best = reached
                break
            if _loops(node, t, params.revisit_distance):
                break
            node = _child_node(node, t, t_start, node.passed)
    return None if best is None else Plan(best.macros, *_assembled(best, start))


def _h(state: AgentState, goal: Goal, v_max: float) -> float:
    radius = float(getattr(goal, "radius", 0.0))
    return max(goal.distance(state.position) - radius, 0.0) / v_max


def _same(a: Trajectory, b: Trajectory) -> bool:
    return (abs(a.end_time - b.end_time) < 1e-3 and abs(a.path_length - b.path_length) < 0.05
            and float(np.hypot(a.x[-1] - b.x[-1], a.y[-1] - b.y[-1])) < 0.05)
