"""One episode in a running SUMO session: the ego's insertion, the step loop and its end checks.

`Episode.insert_ego` steps SUMO until the ego is in. Then either an agent drives it
(`drive`: every step the Frame, `agent.step(frame, dt)`, moveToXY, `simulationStep`) or SUMO's
own driver does (`release`: its route, vType, speed mode and lane-change mode stay SUMO's).
After every step both check the same end rules in the same order: the ego left the
simulation, a collision involving the ego, the goal, off the route (rolling goals), off the
road, standing still, the time limit. `Episode.record` holds what the run's summary needs.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Protocol

from igp2_sumo.core.ego import EgoCommand
from igp2_sumo.core.state import AgentState
from igp2_sumo.map import RoadMap
from igp2_sumo.sumo.ego_control import EgoController
from igp2_sumo.sumo.observer import Observer, front_from_centre
from igp2_sumo.sumo.session import SumoError, SumoSession

#: The macro_action column of steps.csv while SUMO's own driver has the ego.
SUMO_DRIVER_ACTION = "SUMO"


class EpisodeError(Exception):
    """The episode cannot go on as asked (e.g. an unknown vType for SUMO's driver); one line."""


@dataclass(frozen=True)
class EndRules:
    """When an episode ends other than at its goal: the time limit and the bridge's thresholds."""

    end_of_run: float          # [s] simulation time at which the run times out
    off_road_margin: float     # [m] tolerance beyond the lane edges
    off_road_time: float       # [s] off the road this long -> off_route
    stuck_speed: float         # [m/s] below this the ego counts as standing
    stuck_time: float          # [s] standing this long -> stuck


@dataclass
class EpisodeRecord:
    """How the episode went so far: its outcome once decided, counts, times and what happened."""

    outcome: str | None = None
    reason: str | None = None
    steps: int = 0
    depart_time: float | None = None
    end_time: float | None = None
    collisions: list = field(default_factory=list)
    planning_times: list = field(default_factory=list)
    t_sumo: float = 0.0               # [s] wall time in simulationStep
    t_agent: float = 0.0              # [s] wall time in agent.step
    t_loop: float = 0.0               # [s] wall time of the whole loop
    loop_sim_time: float = 0.0        # [s] simulated time the loop covered
    route_updates: list = field(default_factory=list)
    events_fired: list = field(default_factory=list)
    sumo_version: str = ""
    route: dict | None = None          # rolling-goal runs: the ego's route, its length, completion
    sumo_driver: dict | None = None    # released runs: the ego's vType in SUMO

    def end(self, outcome: str, reason: str | None = None) -> None:
        """Decide the outcome (the first decision stands)."""
        if self.outcome is None:
            self.outcome, self.reason = outcome, reason


class StepRows(Protocol):
    """Where each step's ego row goes (steps.csv)."""

    def add(self, time_s: float, state: AgentState, macro_action: str, maneuver: str, sumo_sample) -> None: ...


class GoalRows(Protocol):
    """Where each planning step's goal beliefs go, labelled with SUMO's truth (goals.csv)."""

    def add(self, time_s: float, vehicle, goal: str, x: float, y: float, probability: float, is_true: bool,
            true_edge: str, goal_edge: str) -> None: ...


class RouteMemory:
    """Each vehicle's remaining SUMO route, remembered after it leaves the simulation."""

    def __init__(self, sim, exceptions):
        self.sim = sim
        self.exceptions = exceptions
        self._last: dict[str, tuple[str, ...]] = {}

    def remaining(self, vehicle_id: str) -> tuple[str, ...]:
        try:
            route = self.sim.vehicle.getRoute(vehicle_id)
            index = max(self.sim.vehicle.getRouteIndex(vehicle_id), 0)
            self._last[vehicle_id] = tuple(route[index:])
        except self.exceptions:
            pass
        return self._last.get(vehicle_id, ())


class GoalEdges:
    """Which edge a goal point lies on (for is_true_goal), cached per point."""

    def __init__(self, road_map: RoadMap):
        self.road_map = road_map
        self._cache: dict[tuple, str | None] = {}

    def __call__(self, belief) -> str | None:
        if getattr(belief, "edge_id", None):
            return belief.edge_id
        key = (round(belief.x, 2), round(belief.y, 2))
        if key not in self._cache:
            lane = self.road_map.best_lane_at((belief.x, belief.y))
            edge = None
            if lane is not None:
                if lane.is_internal and lane.connection is not None:
                    lane = lane.connection.to_lane
                edge = lane.edge_id
            self._cache[key] = edge
        return self._cache[key]


def collisions_with(sim, ego_id: str, time_s: float) -> list[dict]:
    """SUMO's collisions of the last step that involve the ego, as summary records."""
    found = []
    for c in sim.simulation.getCollisions():
        if ego_id in (c.collider, c.victim):
            found.append({"time": time_s, "collider": c.collider, "victim": c.victim, "type": c.type,
                          "lane": c.lane, "collider_speed": c.colliderSpeed, "victim_speed": c.victimSpeed})
    return found


def ego_left(ego_id: str, now: float, how: str) -> str:
    """The failure reason of a run whose ego left the simulation at `now` [s] before the end."""
    return f"the ego {ego_id!r} left the simulation at t={now:.2f} s: {how}"


def goal_nearness(goal) -> Callable[[Any], bool]:
    """A cheap test that is False only while a state surely cannot have reached `goal`: for point
    and box goals, its centre is more than the goal's reach (+1 m) from the goal point. Saves the
    numpy work of goal.reached on every step; any other goal is always asked."""
    from igp2_sumo.core.goals import BoxGoal, PointGoal

    if type(goal) is PointGoal:
        reach = float(goal.radius)
    elif type(goal) is BoxGoal:
        reach = 0.5 * math.hypot(float(goal.length), float(goal.width))
    else:
        return lambda state: True
    gx, gy = float(goal.point[0]), float(goal.point[1])
    limit = (reach + 1.0) ** 2

    def near(state) -> bool:
        x, y = state.position.tolist()      # Python floats: cheaper arithmetic than numpy scalars
        dx, dy = x - gx, y - gy
        return not dx * dx + dy * dy > limit     # NaN: ask the goal

    return near


def _set_goal(agent, goal) -> None:
    """Give the agent its current (rolling) goal through `set_goal`, when it has one."""
    setter = getattr(agent, "set_goal", None)
    if setter is not None:
        setter(goal)


class HeldSince:
    """Since when [s] a condition has held without a break, for end rules that fire once it has
    held for a while (off the road, standing still)."""

    def __init__(self):
        self.since: float | None = None

    def held(self, holds: bool, now: float, duration: float) -> bool:
        """Record whether the condition holds at `now` [s]; True once it has for `duration` [s]."""
        if not holds:
            self.since = None
            return False
        if self.since is None:
            self.since = now
        return now - self.since >= duration - 1e-9


class Episode:
    """The ego's episode in `session` (started): insert it, then `drive` it with an agent or
    `release` it to SUMO; `record` says how it went."""

    def __init__(self, session: SumoSession, road_map: RoadMap, scenario, rules: EndRules,
                 observation_radius: float, truth_params, events=None, line_of_sight=None):
        self.session = session
        self.sim = session.sim
        self.road_map = road_map
        self.scenario = scenario
        self.ego_id = scenario.ego_id
        self.goal = scenario.goal
        self.rules = rules
        self.observation_radius = observation_radius
        self.truth_params = truth_params
        self.events = events
        self.line_of_sight = line_of_sight      # a sumo.line_of_sight.LineOfSight sensor, or None
        self.dt = session.step_length
        self.record = EpisodeRecord()
        self.controller = EgoController(self.sim, road_map, self.ego_id, session.exceptions)
        self.observer: Observer | None = None
        self.now = 0.0
        self._off_road = HeldSince()
        self._standing = HeldSince()

    def _events_step(self) -> None:
        if self.events is not None:
            self.record.events_fired.extend(self.events.step(self.sim))

    def insert_ego(self, release: bool = False, vtype: str = "") -> AgentState | None:
        """Step SUMO until it inserts the ego (its depart time, or later if the lane is blocked)
        and start observing; the ego's state then, or None (outcome error) if it was not
        inserted before the time limit. Unless `release`, the ego is the bridge's to move from
        now on; released, it keeps SUMO's driver, with vType `vtype` when one is named."""
        record = self.record
        record.sumo_version = self.session.version()
        record.route_updates = self.controller.route_updates
        controller = self.controller
        while not controller.inserted():
            if self.session.state_time() >= self.rules.end_of_run - 1e-9:
                record.end("error", f"the ego {self.ego_id!r} was not inserted by t={self.session.state_time():.1f} s")
                return None
            self.session.step()
            self._events_step()
        now = self.now = self.session.state_time()
        record.depart_time = record.end_time = now
        if not release:
            controller.take_control()
        else:
            if vtype:
                self._set_vtype(vtype)
            record.sumo_driver = {"vtype": self.sim.vehicle.getTypeID(self.ego_id)}
        self.observer = Observer(self.sim, self.road_map, self.ego_id, self.observation_radius, self.truth_params,
                                 self.dt, getattr(self.events, "hidden", ()), self.line_of_sight)
        self.observer.subscribe()
        self.observer.read()
        return controller.initial_state(now)

    def _set_vtype(self, vtype: str) -> None:
        known = self.sim.vehicletype.getIDList()
        if vtype not in known:
            raise EpisodeError(f"bridge.sumo_vtype: no vType {vtype!r} in {self.session.config.path} "
                               f"(defined: {', '.join(sorted(known))}); add it to a route or additional file")
        self.sim.vehicle.setType(self.ego_id, vtype)

    def drive(self, agent, ego_state: AgentState, steps: StepRows, goals: GoalRows, traffic=None, rolling=None,
              on_plan: Callable | None = None, on_step: Callable | None = None) -> None:
        """Let `agent` (core.ego.EgoAgent) drive the ego from `ego_state` until the episode ends.

        `traffic` is an ego-ring traffic spawner (prepared), `rolling` the ego's rolling goal;
        `on_plan(now, frame, report)` follows each planning step, `on_step(now, cmd)` each step.
        """
        sim, record, observer, controller = self.sim, self.record, self.observer, self.controller
        session, road_map = self.session, self.road_map
        dt, ego_id, goal = self.dt, self.ego_id, self.goal
        goal_edges = GoalEdges(road_map)
        routes = RouteMemory(sim, session.exceptions)
        goal_near = goal_nearness(goal)
        reads_truth = getattr(agent, "reads_true_maneuvers", None)
        now = self.now
        loop_start = time.perf_counter()
        sim_start = now
        try:
            while True:
                frame = observer.frame(now, ego_state, reads_truth(now) if reads_truth is not None else True)
                if rolling is not None:
                    _set_goal(agent, rolling.update(ego_state))
                t0 = time.perf_counter()
                cmd = agent.step(frame, dt)
                record.t_agent += time.perf_counter() - t0
                if cmd.report is not None:
                    record.planning_times.append(float(cmd.report.planning_time))
                    _write_goals(goals, cmd.report, now, routes, goal_edges)
                    if on_plan is not None:
                        on_plan(now, frame, cmd.report)
                if cmd.stuck_reason:
                    record.end("stuck", f"agent: {cmd.stuck_reason}")
                    return
                try:
                    observer.move_to(*controller.command(cmd, now))
                    t0 = time.perf_counter()
                    session.step()
                except (SumoError, *session.exceptions):
                    if controller.inserted():
                        raise
                    # removed between steps: SUMO then refuses the ego's next command (or step)
                    record.end("error", ego_left(ego_id, now, "it was removed through SUMO's API (a run hook or a "
                                                              "scenario event) before the next step"))
                    return
                record.t_sumo += time.perf_counter() - t0
                record.steps += 1
                now = self.now = session.state_time()
                record.end_time = now
                if self.events is not None:
                    record.events_fired.extend(self.events.step(sim))
                if traffic is not None:
                    traffic.step(sim, ego_id, now)
                ego_state = cmd.state if abs(cmd.state.time - now) < 1e-9 else cmd.state.replace(time=now)
                present = observer.read()
                steps.add(now, ego_state, cmd.macro_action, cmd.maneuver, observer.ego_sample)
                if on_step is not None:
                    on_step(now, cmd)
                if self._ended(present, ego_state, goal_near, rolling, frame.ego_lane_id):
                    return
        finally:
            record.t_loop = time.perf_counter() - loop_start
            record.loop_sim_time = now - sim_start

    def release(self, ego_state: AgentState, steps: StepRows, traffic=None, rolling=None,
                on_step: Callable | None = None) -> None:
        """Leave the ego to SUMO's own driver until the episode ends: the bridge only steps SUMO,
        observes the ego (steps.csv rows from SUMO's state) and checks the end rules."""
        sim, record, observer, session = self.sim, self.record, self.observer, self.session
        dt, ego_id = self.dt, self.ego_id
        goal_near = goal_nearness(self.goal)
        now = self.now
        loop_start = time.perf_counter()
        sim_start = now
        try:
            while True:
                if rolling is not None:
                    rolling.update(ego_state)
                # the observation follows the ego's front to where it will be after the step
                fx, fy = front_from_centre(ego_state.position, ego_state.heading, observer.ego_sample.length)
                ahead = ego_state.speed * dt
                observer.move_to(fx + ahead * math.cos(ego_state.heading), fy + ahead * math.sin(ego_state.heading))
                t0 = time.perf_counter()
                session.step()
                record.t_sumo += time.perf_counter() - t0
                record.steps += 1
                now = self.now = session.state_time()
                record.end_time = now
                self._events_step()
                if traffic is not None:
                    traffic.step(sim, ego_id, now)
                present = observer.read()
                sample = observer.ego_sample
                if present:
                    ego_state = sample.state(now)
                    steps.add(now, ego_state, SUMO_DRIVER_ACTION, "", sample)
                    if on_step is not None:
                        on_step(now, EgoCommand(state=ego_state, macro_action=SUMO_DRIVER_ACTION))
                lane = observer.lane_id(sample.lane_id) if sample is not None else None
                if self._ended(present, ego_state, goal_near, rolling, lane):
                    return
        finally:
            record.t_loop = time.perf_counter() - loop_start
            record.loop_sim_time = now - sim_start

    def _ended(self, present: bool, ego_state: AgentState, goal_near, rolling, ego_lane_id: str | None) -> bool:
        """Check the end rules after a step at self.now; True (and the outcome recorded) if one ends it."""
        record, now, ego_id, rules, road_map = self.record, self.now, self.ego_id, self.rules, self.road_map
        observer = self.observer
        if not present:
            record.end("error", ego_left(ego_id, now, "SUMO let it arrive at the end of its SUMO route"
                                         if observer.ego_arrived else "SUMO removed it"))
            return True
        collisions = collisions_with(self.sim, ego_id, now)
        if collisions:
            record.collisions.extend(collisions)
            c = collisions[0]
            other = c["victim"] if c["collider"] == ego_id else c["collider"]
            record.end("collision", f"collision with {other} at t={now:.2f} s")
            return True
        if goal_near(ego_state) and self.goal.reached(ego_state):
            if rolling is not None:
                record.route["completed"] = True
            record.end("reached")
            return True
        if rolling is not None:
            lane = road_map.lanes.get(ego_lane_id or "")
            if lane is not None and not rolling.on_route(lane.edge_id):
                record.route["completed"] = False
                record.end("off_route", f"the ego left its route onto {lane.edge_id} at t={now:.2f} s "
                                        f"after {rolling.progress_m:.0f} of {rolling.length:.0f} m")
                return True
        # SUMO keeps the ego on a lane while it is within about half a lane width of one, so
        # the map is only asked when SUMO has taken the ego off the network
        sumo_lane = observer.ego_sample.lane_id if observer.ego_sample is not None else ""
        off_road = not sumo_lane and not road_map.on_road(ego_state.position, rules.off_road_margin)
        if self._off_road.held(off_road, now, rules.off_road_time):
            record.end("off_route", f"the ego left the road at t={self._off_road.since:.2f} s "
                                    f"({ego_state.x:.1f}, {ego_state.y:.1f})")
            return True
        if self._standing.held(ego_state.speed < rules.stuck_speed, now, rules.stuck_time):
            record.end("stuck", f"the ego stood still for {rules.stuck_time:g} s "
                                f"from t={self._standing.since:.1f} s")
            return True
        if now >= rules.end_of_run - 1e-9:
            record.end("timeout", f"time limit reached at t={now:.1f} s")
            return True
        return False


def _write_goals(table: GoalRows, report, now: float, routes: RouteMemory, goal_edges: GoalEdges) -> None:
    """One goals.csv row per goal belief of the report, labelled with the vehicle's remaining SUMO route."""
    for vehicle_id, beliefs in (report.goal_beliefs or {}).items():
        remaining = routes.remaining(str(vehicle_id))
        true_edge = remaining[-1] if remaining else ""
        for belief in beliefs:
            edge = goal_edges(belief)
            table.add(now, vehicle_id, belief.name, belief.x, belief.y, belief.probability,
                      bool(edge is not None and edge in remaining), true_edge, edge or "")
