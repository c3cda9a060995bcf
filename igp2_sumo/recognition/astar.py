"""Inverse planning by A* over macro actions (paper, Section III-D, Inverse Planning).

The search starts after the vehicle's current maneuver is completed (completion.py).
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

The search starts from a `Completion` (completion.py) and expands nodes through the
`ExpansionMemo` (expansion_memo.py). A node's trajectory is the chain of its pieces, assembled
once per plan.
"""

from __future__ import annotations

import heapq
import itertools
import math
import time
from dataclasses import dataclass

import numpy as np

from igp2_sumo.core.goals import Goal, StoppingGoal
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.road_map import RoadMap
from igp2_sumo.planlibrary.macro_actions import MacroAction, MacroKind
from igp2_sumo.planlibrary.maneuvers import DrivingContext
from igp2_sumo.recognition.completion import Completion
from igp2_sumo.recognition.expansion_memo import ExpansionCache, Expander, MacroTemplate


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
class AStarResult:
    """The plans found (cheapest first) and what the search did."""

    plans: tuple[Plan, ...]
    expansions: int
    exhausted: bool             # the open list ran empty (no budget limit was hit)
    elapsed: float              # [s] wall time
    message: str = ""


#: AStarResult.message of a search that stopped at its expansion or CPU-time budget (its plans
#: are not all a search of the same tree with a larger budget would find)
EXPANSION_BUDGET = "expansion budget"
TIME_BUDGET = "time budget"


def _goal_index(traj: Trajectory, goal: Goal) -> int | None:
    mask = goal.reached_mask(traj.xy, traj.speed)
    if not mask.any():
        return None
    return int(np.argmax(mask))


def _cut(traj: Trajectory, index: int) -> Trajectory:
    return traj.slice(None, float(traj.t[index]))


class SearchNode:
    """An A* node: the state after its macro actions, its cost [s] and the piece that led here."""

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
        self.piece = piece            # MacroTemplate applied at the parent (None: the root)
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


def _root(start: Completion) -> SearchNode:
    end = start.trajectory.final_state
    t_start = start.trajectory.start_time
    return SearchNode(end.x, end.y, end.heading, end.speed, end.acceleration, end.time, start.lane,
                 end.time - t_start, 0, (end.position,), False, None, None, None, (), frozenset(),
                 end.dims)


def _child_node(node: SearchNode, t: MacroTemplate, t_start: float, passed) -> SearchNode:
    x, y, heading, speed, acc, t_end = t.end
    time_ = node.time + t_end
    return SearchNode(x, y, heading, speed, acc, time_, t.lane, time_ - t_start, node.depth + 1,
                 node.ends + (np.array([x, y]),), t.blocked, node, t, None, node.macros + (t.macro,), passed,
                 node.dims)


def _reached_node(node: SearchNode, t: MacroTemplate, index: int, t_start: float) -> SearchNode:
    tr = t.traj
    time_ = node.time + float(tr.t[index])
    return SearchNode(float(tr.x[index]), float(tr.y[index]), float(tr.heading[index]), float(tr.speed[index]),
                 float(tr.acceleration[index]), time_, t.lane, time_ - t_start, node.depth + 1, node.ends, False,
                 node, t, index, node.macros + (t.macro,), node.passed, node.dims)


def _loops(node: SearchNode, t: MacroTemplate, distance: float) -> bool:
    x, y = t.end[0], t.end[1]
    return any(math.hypot(x - e[0], y - e[1]) < distance for e in node.ends)


def _assemble(node: SearchNode, start: Completion) -> tuple[Trajectory, tuple[int, ...]]:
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


def _assembled(node: SearchNode, start: Completion) -> tuple[Trajectory, float, tuple[int, ...]]:
    traj, bounds = _assemble(node, start)
    return traj, node.cost, bounds


def _same_signature(a: tuple, b: tuple) -> bool:
    """`Trajectory.same_course` on two `_signature`s (the plans not assembled)."""
    return abs(a[0] - b[0]) < 1e-3 and abs(a[1] - b[1]) < 0.05 and math.hypot(a[2] - b[2], a[3] - b[3]) < 0.05


def _signature(node: SearchNode) -> tuple:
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
                      cache: ExpansionCache | None = None) -> list[AStarResult]:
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
    expander = Expander(context, params, cache, dims)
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
    results: list[AStarResult | None] = [None] * n_goals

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
            results[j] = AStarResult((Plan((), traj, traj.end_time - t_start),), 0, True,
                                      time.perf_counter() - started, "reached while completing the current maneuver")
            open_goals.discard(j)
            passed0.add(j)
    root.passed = frozenset(passed0)

    def heuristics(node: SearchNode) -> np.ndarray:
        if node.h is None:
            dist = np.hypot(points[:, 0] - node.x, points[:, 1] - node.y) - radii
            node.h = np.maximum(dist, 0.0) / v_max
        return node.h

    def key_of(node: SearchNode) -> tuple[float, int]:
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
            if not any(_same_signature(sig, other) for _, other in plans[j]):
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
        out.append(AStarResult(found, charged[j], exhausted[j], elapsed, message))
    return out


def astar_search(start: Completion, goal: Goal, context: DrivingContext,
                 params: AStarParams = AStarParams(), cache: ExpansionCache | None = None) -> AStarResult:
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
    expander = Expander(context, params, cache, start.trajectory.final_state.dims)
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



__all__ = ["AStarParams", "AStarResult", "EXPANSION_BUDGET", "Plan", "SearchNode", "TIME_BUDGET", "astar_search",
           "follow_plan", "goal_cache_key", "max_speed_limit", "multi_goal_search"]
