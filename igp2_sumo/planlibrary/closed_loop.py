"""Closed-loop execution of macro actions: proportional steering + IDM on a kinematic bicycle.

`MacroActionExecutor` runs one macro action step by step, reacting to the other vehicles'
predicted motion (the leader ahead on the path, give-way clearance) and switching to the
next maneuver when one terminates. MCTS rollouts and the SUMO ego use the same executor;
`simulate_macro` is the rollout loop. The per-step work is plain float arithmetic; what
can be computed for all steps at once (others projected onto the path) is done in numpy
per maneuver.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from igp2_sumo.core.controllers import IDMParams, SteeringParams, idm_acceleration
from igp2_sumo.core.goals import Goal
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.core.vehicle_model import BicycleParams, bicycle_step
from igp2_sumo.map.geometry import wrap_angle, wrap_angle_from_minus_pi
from igp2_sumo.planlibrary.give_way import CONSERVATIVE, arrival_time, conflict_zone
from igp2_sumo.planlibrary.macro_actions import MacroAction
from igp2_sumo.planlibrary.maneuvers import GIVE_WAY_LINE_MARGIN as _LINE_MARGIN
from igp2_sumo.planlibrary.maneuvers import DrivingContext, Maneuver, ManeuverNotApplicable
from igp2_sumo.planlibrary.paths import LaneSequence, follow_lanes
from igp2_sumo.map.polyline import Polyline


@dataclass(frozen=True)
class ControlParams:
    """Controllers and vehicle model of closed-loop execution."""

    steering: SteeringParams = SteeringParams()
    idm: IDMParams = IDMParams()
    bicycle: BicycleParams = BicycleParams()
    leader_lateral: float = 1.6        # [m] others this close to our path count as leaders
    stop_speed: float = 0.15           # [m/s] below this a vehicle counts as standing
    hard_deceleration: float = 6.0     # [m/s^2] give-way: closer than this braking distance, commit
    projection_chunk: int = 60         # grid steps of others projected onto the path at once
    envelope_time: float = 0.5         # [s] time constant for braking back under the speed envelope

    RANGES = {"leader_lateral": ">= 0", "stop_speed": ">= 0", "hard_deceleration": "> 0", "projection_chunk": ">= 1",
              "envelope_time": "> 0"}


class PathTracker:
    """Incremental projection onto a reference path (the vehicle moves forward)."""

    __slots__ = ("xs", "ys", "ss", "hs", "n", "i", "length")

    def __init__(self, maneuver: Maneuver):
        pts = maneuver.path.points
        self.xs = pts[:, 0].tolist()
        self.ys = pts[:, 1].tolist()
        self.ss = maneuver.path.s.tolist()
        seg = np.diff(pts, axis=0)
        self.hs = np.arctan2(seg[:, 1], seg[:, 0]).tolist()
        self.n = len(self.xs)
        self.i = 0
        self.length = maneuver.path.length

    def project(self, x: float, y: float) -> tuple[float, float]:
        """(s, d) [m] of a point, searching forward from the last segment."""
        xs, ys, ss = self.xs, self.ys, self.ss
        i = self.i
        last = self.n - 2
        moved = 0                       # +1 forward, -1 backward: never reverse within one call
        while True:
            ax, ay = xs[i], ys[i]
            dx, dy = xs[i + 1] - ax, ys[i + 1] - ay
            seg = ss[i + 1] - ss[i]
            t = ((x - ax) * dx + (y - ay) * dy) / seg
            if t > seg and i < last and moved >= 0:
                i += 1
                moved = 1
                continue
            if t < -0.5 and i > 0 and moved <= 0:
                i -= 1
                moved = -1
                continue
            break
        self.i = i
        d = (dx * (y - ay) - dy * (x - ax)) / seg
        return ss[i] + t, d

    def point_at(self, s: float) -> tuple[float, float]:
        """World point [m] at arc length s (extrapolated past the end)."""
        xs, ys, ss = self.xs, self.ys, self.ss
        j = self.i
        last = self.n - 2
        while j < last and ss[j + 1] < s:
            j += 1
        seg = ss[j + 1] - ss[j]
        w = (s - ss[j]) / seg
        return xs[j] + w * (xs[j + 1] - xs[j]), ys[j] + w * (ys[j + 1] - ys[j])

    def value_at(self, s: float, values: list) -> float:
        """Linear interpolation of per-point values at arc length s (clamped)."""
        ss = self.ss
        j = self.i
        last = self.n - 2
        while j < last and ss[j + 1] < s:
            j += 1
        if s <= ss[j]:
            return values[j]
        if s >= ss[j + 1]:
            return values[j + 1]
        w = (s - ss[j]) / (ss[j + 1] - ss[j])
        return values[j] + w * (values[j + 1] - values[j])


#: [m] how far past the end of a maneuver's path vehicles ahead still count as leaders
LEADER_LOOKAHEAD = 60.0


def leader_line(maneuver: Maneuver) -> Polyline:
    """The maneuver's path continued along its lanes for `LEADER_LOOKAHEAD` metres, as far as a
    lane-follow would go without a choice (to the stop line where the road ends in a junction
    that needs one). Leaders are looked for along it: a lane-follow that ends 20 m before a
    junction must still see the car standing at the line, or it arrives too fast to stop."""
    line = maneuver.leader_path
    if line is not None:
        return line
    path = maneuver.path
    pts = _leader_tail(tuple(maneuver.lanes), path.points[-1]) if maneuver.lanes else np.zeros((0, 2))
    line = Polyline(np.vstack([path.points, pts])) if len(pts) else path
    maneuver.leader_path = line
    return line


def _leader_tail(lanes: tuple, end: np.ndarray) -> np.ndarray:
    """Centre-line points (M, 2) [m] continuing a path that ends at `end` along `lanes` (and on
    as a lane-follow would) for up to `LEADER_LOOKAHEAD` metres; cached on the exact inputs."""
    # kept on the last lane's centre line: maneuvers built from other start states along the
    # same lanes to the same end point share the continuation of their leader lines
    key = ("leader tail", lanes, float(end[0]), float(end[1]))
    return lanes[-1].centre.cached(key, lambda: _build_leader_tail(lanes, end))


def _build_leader_tail(lanes: tuple, end: np.ndarray) -> np.ndarray:
    last = lanes[-1]
    chain = LaneSequence(lanes[:-1] + tuple(follow_lanes(last, LEADER_LOOKAHEAD)))
    s_end, _ = chain.local_coordinates(end)
    pts = np.zeros((0, 2))
    if chain.length > s_end + 1.0:
        pts = chain.points(s_end + 1.0, min(chain.length, s_end + LEADER_LOOKAHEAD))
        pts = pts[np.linalg.norm(pts - end, axis=1) > 0.5]
    pts.setflags(write=False)
    return pts


def _line_box(maneuver: Maneuver, margin: float) -> tuple[np.ndarray, np.ndarray]:
    """(lower-left, upper-right) [m] of the leader line's vertices, widened by `margin`."""
    box = maneuver.leader_box
    if box is None or box[0] != margin:
        pts = leader_line(maneuver).points
        box = (margin, pts.min(axis=0) - margin, pts.max(axis=0) + margin)
        maneuver.leader_box = box
    return box[1], box[2]


def _project_near(maneuver: Maneuver, points: np.ndarray, corridor: float) -> tuple[np.ndarray, np.ndarray]:
    """(s, d) [m] of points on the maneuver's leader line (its path, continued: `leader_line`) via
    the nearest vertex (a k-d tree kept on the maneuver) and its two segments; points farther
    than `corridor` + spacing get d = inf."""
    path = leader_line(maneuver)
    tree = maneuver.leader_tree
    if tree is None:
        tree = maneuver.leader_tree = cKDTree(path.points)
    pts = path.points
    n_pts = len(pts)
    dist, j = tree.query(points, distance_upper_bound=corridor + 2.0)
    s = np.full(len(points), -np.inf)
    d = np.full(len(points), np.inf)
    ok = np.isfinite(dist)
    if not ok.any():
        return s, d
    j = j[ok]
    q = points[ok]
    best_s = np.empty(len(q))
    best_d = np.empty(len(q))
    best_gap = np.full(len(q), np.inf)
    for seg in (np.clip(j - 1, 0, n_pts - 2), np.clip(j, 0, n_pts - 2)):
        a = pts[seg]
        v = pts[seg + 1] - a
        length = np.linalg.norm(v, axis=1)
        u = v / length[:, None]
        rel = q - a
        t = rel[:, 0] * u[:, 0] + rel[:, 1] * u[:, 1]
        lo = np.where(seg == 0, -np.inf, 0.0)
        hi = np.where(seg == n_pts - 2, np.inf, length)
        tc = np.clip(t, lo, hi)
        gap = np.hypot(rel[:, 0] - tc * u[:, 0], rel[:, 1] - tc * u[:, 1])
        better = gap < best_gap
        best_gap = np.where(better, gap, best_gap)
        best_s = np.where(better, path.s[seg] + tc, best_s)
        best_d = np.where(better, u[:, 0] * rel[:, 1] - u[:, 1] * rel[:, 0], best_d)
    s[ok] = best_s
    d[ok] = best_d
    return s, d


class _Leaders:
    """Others projected onto a maneuver's path for a window of grid steps (numpy, chunked)."""

    def __init__(self, maneuver: Maneuver, context: DrivingContext, params: ControlParams):
        self.maneuver = maneuver
        self.others = context.others
        self._nobody = self.others is None or self.others.count == 0
        self.params = params
        self.k0 = -1
        self.k1 = -1
        self.rows: list = []

    def _load(self, k: int) -> None:
        others = self.others
        chunk = self.params.projection_chunk
        xy, heading, speed = others.window(k, k + chunk)
        n, t = xy.shape[0], xy.shape[1]
        rows: list = [[] for _ in range(t)]
        self.rows = rows
        self.k0, self.k1 = k, k + t
        # Rows that are sampled hypotheses (`PredictedAgents.row_keys`, `memo`): a row's
        # projection onto this maneuver's path is the same in every simulation that sampled it.
        keys, memo = others.row_keys, others.memo
        if memo is None or not keys or others.weights is not None:
            per_row = self._project_rows(np.arange(n), xy, heading, speed)
        else:
            store = memo.setdefault(("leaders", self.maneuver), {})
            per_row = [store.get((k, t, keys[i])) for i in range(n)]
            missing = [i for i, found in enumerate(per_row) if found is None]
            if missing:
                fresh = self._project_rows(np.array(missing), xy, heading, speed)
                for i, found in zip(missing, fresh):
                    per_row[i] = store[(k, t, keys[i])] = found
        for found in per_row:
            for j, entry in found:
                rows[j].append(entry)

    def _project_rows(self, which: np.ndarray, xy: np.ndarray, heading: np.ndarray, speed: np.ndarray) -> list:
        """Per row in `which`: [(grid step in the window, (s, speed, half length))] of the steps
        where that vehicle is on the maneuver's leader line, heading along it."""
        others = self.others
        t = xy.shape[1]
        out: list = [[] for _ in range(len(which))]
        path = self.maneuver.path
        line = leader_line(self.maneuver)
        corridor = self.params.leader_lateral + 1.0
        # Only vehicles that come within reach of the line's vertices in this window can be
        # projected onto it (`_project_near` gives the others d = inf): skip the rest before
        # projecting (the same rows as projecting everything).
        lo, hi = _line_box(self.maneuver, corridor + 2.0)
        sub = xy[which]
        inside = ((sub[..., 0] >= lo[0]) & (sub[..., 0] <= hi[0]) & (sub[..., 1] >= lo[1])
                  & (sub[..., 1] <= hi[1])).any(axis=1)
        if others.weights is not None:
            inside &= others.weights[which] >= 0.1
        cand = np.flatnonzero(inside)
        if not len(cand):
            return out
        vehicles_all = which[cand]
        pts = xy[vehicles_all].reshape(-1, 2)
        s, d = _project_near(self.maneuver, pts, corridor)
        lateral = np.abs(d) < self.params.leader_lateral
        s_max = max(line.length, path.length + 30.0)
        idx = np.flatnonzero(lateral & (s > -5.0) & (s < s_max))
        if not len(idx):
            return out
        path_heading = np.asarray(line.heading_at(np.clip(s[idx], 0.0, line.length - 1e-6))).reshape(-1)
        h = heading[vehicles_all].reshape(-1)[idx]
        dh = np.abs(wrap_angle(h - path_heading))
        idx = idx[dh < math.pi / 3]
        if not len(idx):
            return out
        local = cand[idx // t]
        vehicles = which[local]
        steps = idx % t
        half = (0.5 * others.length)[vehicles].tolist()
        for r, j, s_o, v_o, h_o in zip(local.tolist(), steps.tolist(), s[idx].tolist(),
                                       speed[vehicles, steps].tolist(), half):
            out[r].append((j, (s_o, v_o, h_o)))
        return out

    def leader(self, k: int, s_ego: float, half_length: float) -> tuple[float | None, float]:
        """(bumper gap [m], speed [m/s]) of the nearest vehicle ahead on the path at step k."""
        if self._nobody:
            return None, 0.0
        if not (self.k0 <= k < self.k1):
            self._load(k)
        best_gap, best_speed = None, 0.0
        for s_o, v_o, half_o in self.rows[k - self.k0]:
            gap = s_o - s_ego - half_o - half_length
            if s_o > s_ego and (best_gap is None or gap < best_gap):
                best_gap, best_speed = gap, v_o
        return best_gap, best_speed


class MacroActionExecutor:
    """Drives one macro action in closed loop; `control(state)` gives (acceleration, steering)."""

    def __init__(self, macro: MacroAction, state: AgentState, context: DrivingContext,
                 params: ControlParams = ControlParams(), resume: tuple[int, Maneuver] | None = None):
        """`resume` (maneuver index, maneuver) carries on with a maneuver already under way (see
        `progress`) instead of building the macro action afresh from `state`."""
        self.macro = macro
        self.context = context
        self.params = params
        self.index = -1
        self.maneuver: Maneuver | None = None
        self.done = False
        self._stand_time = 0.0
        self._committed = False
        self._observed = None
        self._set_grid(context)
        if resume is not None:
            self.index = resume[0]
            self._start(resume[1])
        else:
            self._advance(state)
        if self.maneuver is None:
            raise ManeuverNotApplicable(f"{macro.name}: nothing to do from here")

    @property
    def progress(self) -> tuple[int, Maneuver] | None:
        """(maneuver index, maneuver) being driven, to resume it elsewhere (a rollout of the same
        macro action from where the car is now)."""
        if self.done or self.maneuver is None:
            return None
        return self.index, self.maneuver

    # -- maneuver switching -------------------------------------------------------------
    def _advance(self, state: AgentState) -> None:
        while True:
            self.index += 1
            if self.index >= self.macro.steps:
                self.done = True
                return
            try:
                maneuver = self.macro.maneuver(self.index, state, self.context)
            except ManeuverNotApplicable:
                self.done = True
                return
            if maneuver is not None:
                self._start(maneuver)
                return

    def _start(self, maneuver: Maneuver) -> None:
        self.maneuver = maneuver
        self._stops, self._yields = maneuver.stops, maneuver.yields
        self.tracker = PathTracker(maneuver)
        self.envelope = maneuver.envelope.tolist()
        self.leaders = _Leaders(maneuver, self.context, self.params)
        self._stand_time = 0.0
        self._committed = maneuver.past_line
        self._monitor = None
        if maneuver.yields and maneuver.connection is not None:
            self._monitor = self.context.monitor(maneuver.connection)
            self._zone_start = conflict_zone(maneuver.connection, self.context.params.give_way).zone_start_s

    def set_context(self, context: DrivingContext) -> None:
        """Carry on with other vehicles' predictions (e.g. vehicles that came into view since the
        last planning step added): the current maneuver's leaders and give-way monitor are
        rebuilt from them, and the maneuvers still to come use them."""
        self.context = context
        self._set_grid(context)
        if self.maneuver is not None:
            self.leaders = _Leaders(self.maneuver, context, self.params)
            if self._monitor is not None:
                self._monitor = context.monitor(self.maneuver.connection)

    @property
    def committed(self) -> bool:
        """A give-way that will not hold any more (over the line, or too close to stop)."""
        return self._committed

    @property
    def maneuver_name(self) -> str:
        return self.maneuver.kind.value if self.maneuver is not None else ""

    # -- one step -------------------------------------------------------------------------
    def control(self, state: AgentState, dt: float, observed: np.ndarray | None = None) -> tuple[float, float]:
        """(acceleration [m/s^2], steering [rad]) for this step; updates termination.

        `observed` (N, 5) rows of x, y, heading, speed, length of the vehicles seen right now:
        when executing for real, the car also keeps its distance to what it actually sees ahead,
        not only to where the predictions (made at the last planning step) put the others."""
        self._observed = observed
        return self._control_pose(state.time, float(state.position[0]), float(state.position[1]), state.heading,
                                  state.speed, state.acceleration, state.dims, dt, state)

    def _control_pose(self, t: float, x: float, y: float, heading: float, speed: float, acceleration: float,
                      dims, dt: float, state: AgentState | None = None) -> tuple[float, float]:
        """`control` for a pose given as floats (time [s], position [m], heading [rad], speed [m/s],
        acceleration [m/s^2]): rollouts build an `AgentState` only when a maneuver ends and the
        next one is built from there (`state`, when given, is that pose already)."""
        if self.done:
            return -self.params.idm.comfortable_deceleration, 0.0
        for _ in range(4):                     # a maneuver may end on this very state
            result = self._control_maneuver(t, x, y, heading, speed, dims.length, dt)
            if result is not None:
                return result
            if state is None:
                state = AgentState(t, (x, y), heading, speed, acceleration, dims)
            self._advance(state)
            if self.done:
                return 0.0, 0.0
        return 0.0, 0.0

    def _control_maneuver(self, time: float, x: float, y: float, heading: float, v: float, length_ego: float,
                          dt: float):
        """(acceleration, steering) of the current maneuver at a pose, or None when it has ended."""
        m = self.maneuver
        tr = self.tracker
        p = self.params
        s, _ = tr.project(x, y)
        half = 0.5 * length_ego
        length = tr.length
        hold_s = None
        if self._stops:
            hold_s = length
            if s >= length - 1.5 and v < p.stop_speed:
                self._stand_time += dt
                if self._stand_time >= m.stop_duration:
                    return None
        elif self._yields:
            # The path ends with the front bumper `_LINE_MARGIN` before the junction entry. Hold
            # there while the junction is not clear, but only while the car can still stop before
            # the entry: one that cannot (or whose front is already over it) is committed. A car
            # braking into the junction and standing there blocks the very vehicles it waits
            # for (SUMO's foes stop for a vehicle on the junction: a deadlock).
            line = length
            if not self._committed and self._must_wait(time, v, line - s):
                braking = v * v / (2.0 * p.hard_deceleration)
                if braking <= line + _LINE_MARGIN - s:
                    hold_s = line
                else:
                    self._committed = True
            if hold_s is None and s >= line - 1.0:
                return None
            # committed or clear: drive on to the line
        elif s >= length - 0.3:
            return None
        # longitudinal: IDM towards the envelope speed (read `envelope_time` ahead, since tracking
        # it with that time constant lags by as much), the leader, and any hold point (stop line,
        # stopping point) as a standing virtual leader
        desired = tr.value_at(s + v * p.envelope_time, self.envelope)
        k = 0 if self._grid_dt is None else _grid_index(time, self._grid_t0, self._grid_dt)
        gap, v_lead = self.leaders.leader(k, s, half)
        if self._observed is not None and len(self._observed):
            seen_gap, seen_speed = self._observed_leader(s, half)
            if seen_gap is not None and (gap is None or seen_gap < gap):
                gap, v_lead = seen_gap, seen_speed
        if hold_s is not None:
            stop_gap = hold_s - s + p.idm.min_gap - 0.3
            if gap is None or stop_gap < gap:
                gap, v_lead = stop_gap, 0.0
        idm = p.idm
        acc = idm_acceleration(v, desired, gap, v_lead, idm)
        if v > desired:
            # The envelope is an upper bound: IDM's free-road term barely brakes above v0, so
            # close the excess within `envelope_time` instead.
            acc = min(acc, max((desired - v) / p.envelope_time, -idm.max_deceleration))
        # lateral: steer to the look-ahead point
        steering = p.steering
        la = steering.lookahead_time * v
        if not la > steering.min_lookahead:        # max(min_lookahead, la), as the builtin picks
            la = steering.min_lookahead
        tx, ty = tr.point_at(s + la)
        desired_heading = math.atan2(ty - y, tx - x)
        err = wrap_angle_from_minus_pi(desired_heading - heading)
        return acc, steering.gain * err

    def _observed_leader(self, s_ego: float, half_length: float) -> tuple[float | None, float]:
        """(bumper gap [m], speed [m/s]) of the nearest observed vehicle ahead on the path."""
        obs = self._observed
        s, d = _project_near(self.maneuver, obs[:, :2], self.params.leader_lateral + 1.0)
        path = leader_line(self.maneuver)
        heading = np.asarray(path.heading_at(np.clip(s, 0.0, path.length - 1e-6)), dtype=float).reshape(-1)
        dh = np.abs(wrap_angle(obs[:, 2] - heading))
        ahead = (np.abs(d) < self.params.leader_lateral) & (dh < math.pi / 3) & (s > s_ego)
        if not ahead.any():
            return None, 0.0
        gaps = np.where(ahead, s - s_ego - 0.5 * obs[:, 4] - half_length, np.inf)
        i = int(np.argmin(gaps))
        return float(gaps[i]), float(obs[i, 3])

    def _set_grid(self, context: DrivingContext) -> None:
        """The others' prediction grid (t0 [s], dt [s]; dt None without predictions)."""
        others = context.others
        self._grid_t0, self._grid_dt = (0.0, None) if others is None else (others.t0, others.dt)

    def _grid(self, time: float) -> int:
        return 0 if self._grid_dt is None else _grid_index(time, self._grid_t0, self._grid_dt)

    def _must_wait(self, time: float, speed: float, distance_to_line: float) -> bool:
        """Whether the give-way must hold at time [s], driving at speed [m/s] this far [m] before the line."""
        if self._monitor is None:
            return False
        if self._observed is not None and self._monitor.policy == CONSERVATIVE:
            # Cons waits until the vehicles it sees have passed: when driving for real, where
            # they are now, not where last planning step's constant-velocity guesses put them.
            obs = self._observed
            return self._monitor.must_wait_observed(obs[:, :2], obs[:, 3])
        t = arrival_time(max(distance_to_line, 0.0) + self._zone_start, speed,
                         self.context.params.acceleration)
        return self._monitor.must_wait(self._grid(time), t)


def _grid_index(time: float, t0: float, dt: float) -> int:
    """The prediction grid step nearest to a time [s] (grid t0 + k dt, k >= 0)."""
    k = int((time - t0) / dt + 0.5)
    return k if k > 0 else 0


@dataclass(frozen=True, eq=False)
class RolloutSegment:
    """The ego's closed-loop motion during one macro action."""

    trajectory: Trajectory
    terminated: bool          # the macro action finished normally
    reached_goal: bool
    steps: int


def simulate_macro(macro: MacroAction, state: AgentState, context: DrivingContext, dt: float,
                   goal: Goal | None = None, max_duration: float = 30.0,
                   params: ControlParams = ControlParams(),
                   resume: tuple[int, Maneuver] | None = None) -> RolloutSegment:
    """Run a macro action from `state` in closed loop until it terminates, the goal is reached
    or `max_duration` [s] passes (`resume`: carry on with a maneuver under way, see
    `MacroActionExecutor.progress`)."""
    executor = MacroActionExecutor(macro, state, context, params, resume=resume)
    wheelbase = state.dims.wheelbase
    bicycle = params.bicycle
    x, y, h, v, a = state.x, state.y, state.heading, state.speed, state.acceleration
    t = state.time
    rows = [(t, x, y, h, v, a)]
    goal_check = goal.reached_mask if goal is not None else None
    gx = gy = gr = None
    if goal is not None and hasattr(goal, "radius") and not goal.is_stopping:
        gx, gy, gr = float(goal.point[0]), float(goal.point[1]), float(goal.radius)
    reached = False
    n = int(max_duration / dt)
    dims = state.dims
    first = state                 # the pose is `state` itself only before the first step
    executor._observed = None
    for _ in range(n):
        acc, steer = executor._control_pose(t, x, y, h, v, a, dims, dt, first)
        first = None
        if executor.done:
            break
        x, y, h, v, a = bicycle_step(x, y, h, v, acc, steer, dt, wheelbase, bicycle)
        t += dt
        rows.append((t, x, y, h, v, a))
        if gx is not None:
            if (x - gx) ** 2 + (y - gy) ** 2 <= gr * gr:
                reached = True
                break
        elif goal_check is not None and goal_check(np.array([[x, y]]), np.array([v]))[0]:
            reached = True
            break
    ts, xs, ys, hs, vs, accs = np.array(rows, dtype=float).T
    traj = Trajectory(ts, xs, ys, hs, vs, accs, state.dims)
    return RolloutSegment(traj, executor.done, reached, len(rows) - 1)
