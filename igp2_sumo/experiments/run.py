"""One episode: the ego agent drives in SUMO until it reaches its goal or the run ends otherwise.

`run_episode` loads the map and scenario, starts SUMO, waits for the ego's insertion, creates
the agent with `agent_factory(planner, road_map, ego_state, goal, params, seed)` and then,
every step: scenario events, Frame, `agent.step(frame, dt)`, ego command, `simulationStep`,
end checks (goal, collision, off road, stuck, time limit). Bad input raises RunInputError
(one line); anything that goes wrong once the run has started ends it with outcome "error",
and summary.json is written in every case where the output folder exists.

An ego that leaves the simulation before the run ends (SUMO let it arrive at the end of its
SUMO route, or it was removed through SUMO's API by a run hook or a `remove` scenario event)
ends the run with outcome "error" and a reason naming the vehicle and the time, e.g. "the ego
'ego' left the simulation at t=3.00 s: it was removed through SUMO's API ...": the episode
cannot be judged (neither reached nor failed by the planner), as with any other broken run.
"""

from __future__ import annotations

import importlib
import importlib.util
import logging
import math
import sys
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

from igp2_sumo.experiments.outputs import (GOAL_COLUMNS, STEP_COLUMNS, GoalTable, StepTable, default_out_dir,
                                           timing_stats, write_json)
from igp2_sumo.experiments.parameters import (ParameterError, RunParameters, apply_overrides, as_dict,
                                              default_run_parameters)
from igp2_sumo.experiments.rolling_goal import RollingGoal
from igp2_sumo.experiments.run_hooks import RunContext, RunHooks, default_hooks
from igp2_sumo.experiments.run_inputs import late_departure, non_negative_integer, route_gap
from igp2_sumo.map import MapLoadError, RoadMap
from igp2_sumo.map.sumo_config import config_instructions, read_sumocfg
from igp2_sumo.sumo.ego_control import EgoController
from igp2_sumo.sumo.ego_ring_traffic import EgoRingTraffic, traffic_settings_for_config
from igp2_sumo.sumo.observer import Observer
from igp2_sumo.sumo.scenario import ScenarioError, load_scenario, write_instance
from igp2_sumo.sumo.session import InputFileError, SessionOptions, SumoError, SumoSession, check_inputs

log = logging.getLogger(__name__)

PLANNERS = ("igp2", "igp2-map", "cvel", "cvel-avg", "cons", "sh-cvel")
OUTCOMES = ("reached", "collision", "off_route", "stuck", "timeout", "error")
#: Time limit [s] when neither --max-time nor the config's end gives one.
DEFAULT_MAX_TIME = 120.0

AgentFactory = Callable[..., Any]


class RunInputError(Exception):
    """The run cannot start: bad config, files, scenario, parameters or planner (one line)."""


@dataclass(frozen=True)
class RunSummary:
    """What summary.json holds about one episode."""

    config: str
    planner: str
    seed: int
    instance: int
    outcome: str
    driving_time_s: float
    collision: bool
    failure_reason: str | None
    steps: int
    wall_time_s: float
    planning_time_s: dict
    real_time_factor: float
    out_dir: str
    parameters: dict = field(default_factory=dict)
    details: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        data = {k: getattr(self, k) for k in ("config", "planner", "seed", "instance", "parameters", "outcome",
                                              "driving_time_s", "collision", "failure_reason", "steps",
                                              "wall_time_s", "planning_time_s", "real_time_factor", "out_dir")}
        data.update(self.details)
        return data

    def line(self) -> str:
        """The one line the CLI prints."""
        why = f" ({self.failure_reason})" if self.failure_reason else ""
        return (f"{self.outcome}{why}: driving time {self.driving_time_s:.1f} s, {self.steps} steps, "
                f"wall time {self.wall_time_s:.1f} s -> {self.out_dir}")


# -- agent factories ------------------------------------------------------------------------
def default_agent_factory() -> AgentFactory:
    """`igp2_sumo.planning.make_ego_agent`, imported only when a run needs it."""
    try:
        from igp2_sumo.planning import make_ego_agent
    except Exception as exc:  # ImportError, or a broken module (SyntaxError, ...)
        raise RunInputError(f"the planner is not available: igp2_sumo.planning.make_ego_agent "
                            f"cannot be imported ({_one_line(exc)})") from None
    return make_ego_agent


def load_agent_factory(spec: str) -> AgentFactory:
    """A factory named 'package.module:function' or 'path/to/file.py:function'."""
    target, sep, name = spec.rpartition(":")
    if not sep or not target or not name:
        raise RunInputError(f"agent factory must be 'module:function' or 'file.py:function', got {spec!r}")
    try:
        if target.endswith(".py"):
            path = Path(target)
            if not path.exists():
                raise RunInputError(f"{path}: agent factory file not found")
            module_spec = importlib.util.spec_from_file_location(f"_igp2_agent_{path.stem}", path)
            module = importlib.util.module_from_spec(module_spec)
            sys.modules[module_spec.name] = module
            module_spec.loader.exec_module(module)
        else:
            module = importlib.import_module(target)
    except RunInputError:
        raise
    except Exception as exc:
        raise RunInputError(f"cannot import agent factory {spec!r}: {type(exc).__name__}: {exc}") from None
    factory = getattr(module, name, None)
    if not callable(factory):
        raise RunInputError(f"agent factory {spec!r}: {target} has no function {name!r}")
    return factory


# -- helpers --------------------------------------------------------------------------------
def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


class _GoalEdges:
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


class _RouteCache:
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


def _collisions_with(sim, ego_id: str, time_s: float) -> list[dict]:
    found = []
    for c in sim.simulation.getCollisions():
        if ego_id in (c.collider, c.victim):
            found.append({"time": time_s, "collider": c.collider, "victim": c.victim, "type": c.type,
                          "lane": c.lane, "collider_speed": c.colliderSpeed, "victim_speed": c.victimSpeed})
    return found


# -- the episode ----------------------------------------------------------------------------
@dataclass
class _Progress:
    outcome: str | None = None
    reason: str | None = None
    steps: int = 0
    depart_time: float | None = None
    end_time: float | None = None
    collisions: list = field(default_factory=list)
    planning_times: list = field(default_factory=list)
    t_sumo: float = 0.0
    t_agent: float = 0.0
    t_loop: float = 0.0
    loop_sim_time: float = 0.0
    route_updates: list = field(default_factory=list)
    events_fired: list = field(default_factory=list)
    sumo_version: str = ""
    route: dict | None = None          # rolling-goal runs: the ego's route, its length, completion

    def end(self, outcome: str, reason: str | None = None) -> None:
        if self.outcome is None:
            self.outcome, self.reason = outcome, reason


def run_episode(config_path, planner: str = "igp2", seed: int = 0, instance: int | None = None,
                out_dir=None, max_time: float | None = None, overrides: Mapping[str, str] | None = None,
                agent_factory: AgentFactory | None = None, gui: bool = False, hooks=None,
                explanations: bool = True) -> RunSummary:
    """Run one episode of `planner` on a SUMO config and write its outputs (see module doc).

    `hooks` watch the run (igp2_sumo.experiments.run_hooks); the explanation writer is added
    unless `explanations` is False.
    """
    wall_start = time.perf_counter()
    if planner not in PLANNERS:
        raise RunInputError(f"unknown planner {planner!r} (choose from {', '.join(PLANNERS)})")
    for value, what in ((seed, "the seed (--seed)"), (instance or 0, "the instance (--instance)")):
        if (problem := non_negative_integer(value, what)) is not None:
            raise RunInputError(problem)
    config_path = Path(config_path)
    try:
        config = read_sumocfg(config_path)
        # The config's own settings (<?igp2-set key="value"?>), then the caller's on top.
        settings = {k: v for pi in config_instructions(config_path, "igp2-set") for k, v in pi.items()}
        params: RunParameters = apply_overrides(default_run_parameters(), {**settings, **(overrides or {})})
    except MapLoadError as exc:
        raise RunInputError(str(exc)) from None
    except ParameterError as exc:
        raise RunInputError(str(exc)) from None
    bridge = params.bridge
    try:
        check_inputs(config)
        road_map = RoadMap.from_sumo(config.net_file)
        scenario, trees = load_scenario(config.route_files, road_map, seed=seed, instance=instance,
                                        offset=bridge.instance_offset, speed_range=bridge.instance_speed)
    except (MapLoadError, InputFileError, ScenarioError) as exc:
        raise RunInputError(str(exc)) from None
    if (problem := route_gap(road_map, scenario, trees)) is not None:
        raise RunInputError(problem)
    events = _load_events(config.path)
    factory = agent_factory or default_agent_factory()

    limit = float(max_time) if max_time is not None else (
        config.end - config.begin if config.end is not None else DEFAULT_MAX_TIME)
    if not limit > 0:
        raise RunInputError(f"the time limit must be > 0 s, got {limit:g}")
    end_of_run = config.begin + limit
    limit_source = f"--max-time {max_time:g} s" if max_time is not None else (
        f"the end of {config.path}" if config.end is not None else f"the default limit of {DEFAULT_MAX_TIME:g} s")
    if (problem := late_departure(scenario, end_of_run, limit_source)) is not None:
        raise RunInputError(problem)

    out = Path(out_dir) if out_dir is not None else default_out_dir(config.path, planner, seed, instance)
    out.mkdir(parents=True, exist_ok=True)
    run_hooks = RunHooks([*default_hooks(out, explanations), *(hooks or ())])
    handler = logging.FileHandler(out / "run.log", mode="w")
    handler.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
    package_log = logging.getLogger("igp2_sumo")
    package_log.addHandler(handler)
    if package_log.level == logging.NOTSET or package_log.level > logging.INFO:
        package_log.setLevel(logging.INFO)

    route_files = write_instance(trees, scenario.initial, out, scenario.instance) if scenario.instance else None
    options = SessionOptions(seed=seed, step_length=bridge.step_length,
                             lane_change_duration=bridge.lane_change_duration,
                             end=end_of_run + 10.0, route_files=route_files,
                             fcd_output=out / "fcd.xml", tripinfo_output=out / "tripinfo.xml",
                             log_file=out / "sumo.log", gui=gui)
    session = SumoSession(config, options)
    progress = _Progress()
    steps_csv = StepTable(out / "steps.csv", STEP_COLUMNS)
    goals_csv = GoalTable(out / "goals.csv", GOAL_COLUMNS)
    start_error: RunInputError | None = None
    try:
        try:
            session.start()
        except (SumoError, InputFileError) as exc:
            start_error = RunInputError(str(exc))
            progress.end("error", str(exc))
        else:
            _drive(session, road_map, scenario, params, factory, planner, seed, events, end_of_run,
                   steps_csv, goals_csv, progress, run_hooks, out)
    except KeyboardInterrupt:
        progress.end("error", "interrupted")
        raise
    except Exception as exc:  # the run started: any failure is the outcome, not a crash
        log.error("run failed:\n%s", traceback.format_exc())
        progress.end("error", _one_line(exc))
    finally:
        session.close()
        steps_csv.close()
        goals_csv.close()
        summary = _summarise(config.path, planner, seed, scenario, params, progress, out,
                             time.perf_counter() - wall_start, session, limit)
        write_json(out / "summary.json", summary.to_json())
        run_hooks.on_end(summary)
        log.info(summary.line())
        package_log.removeHandler(handler)
        handler.close()
    if start_error is not None:
        raise start_error
    return summary


def _load_events(config_path: Path):
    """The config's scenario events (igp2-events processing instruction), or None."""
    try:
        from igp2_sumo.sumo import scenario_events
    except ImportError:
        return None
    try:
        events = scenario_events.load_events_for_config(config_path)
    except ValueError as exc:
        raise RunInputError(str(exc)) from None
    return scenario_events.ScenarioEventRunner(events) if events else None


def _drive(session: SumoSession, road_map: RoadMap, scenario, params: RunParameters, factory: AgentFactory,
           planner: str, seed: int, events, end_of_run: float, steps_csv: StepTable, goals_csv: GoalTable,
           progress: _Progress, hooks: RunHooks | None = None, out: Path | None = None) -> None:
    sim = session.sim
    hooks = hooks if hooks is not None else RunHooks()
    progress.sumo_version = session.version()
    bridge = params.bridge
    dt = session.step_length
    ego_id = scenario.ego_id
    goal = scenario.goal
    controller = EgoController(sim, road_map, ego_id, session.exceptions)
    progress.route_updates = controller.route_updates

    # The ego enters when SUMO inserts it (its depart time, or later if the lane is blocked).
    while not controller.inserted():
        if session.state_time() >= end_of_run - 1e-9:
            progress.end("error", f"the ego {ego_id!r} was not inserted by t={session.state_time():.1f} s")
            return
        session.step()
        if events is not None:
            progress.events_fired.extend(events.step(sim))
    now = session.state_time()
    progress.depart_time = progress.end_time = now
    controller.take_control()
    observer = Observer(sim, road_map, ego_id, bridge.observation_radius, params.truth, dt)
    observer.subscribe()
    observer.read()
    ego_state = controller.initial_state(now)
    agent = factory(planner, road_map, ego_state, goal, params, seed)
    hooks.on_start(RunContext(out, session.config.path, planner, seed, road_map, scenario, params, session, sim,
                              ego_id, goal, dt, agent))

    traffic = _ego_ring_traffic(session.config.path, road_map, seed, scenario.instance)
    if traffic is not None:
        traffic.prepare(sim)
    rolling = None
    if bridge.rolling_goal:
        route = scenario.vehicles[ego_id].route_edges
        rolling = RollingGoal(road_map, list(route), goal, bridge.observation_radius)
        progress.route = {"edges": list(route), "length_m": rolling.length}
    goal_edges = _GoalEdges(road_map)
    routes = _RouteCache(sim, session.exceptions)
    off_road_since: float | None = None
    standing_since: float | None = None
    step_hooks = any(callable(getattr(h, "on_step", None)) for h in hooks.hooks)
    goal_near = _goal_nearness(goal)
    reads_truth = getattr(agent, "reads_true_maneuvers", None)
    loop_start = time.perf_counter()
    sim_start = now
    try:
        while True:
            frame = observer.frame(now, ego_state, reads_truth(now) if reads_truth is not None else True)
            if rolling is not None:
                _set_goal(agent, rolling.update(ego_state))
            t0 = time.perf_counter()
            cmd = agent.step(frame, dt)
            progress.t_agent += time.perf_counter() - t0
            if cmd.report is not None:
                progress.planning_times.append(float(cmd.report.planning_time))
                _write_goals(goals_csv, cmd.report, now, routes, goal_edges)
                hooks.on_plan(now, frame, cmd.report)
            if cmd.stuck_reason:
                progress.end("stuck", f"agent: {cmd.stuck_reason}")
                return
            try:
                observer.move_to(*controller.command(cmd, now))
                t0 = time.perf_counter()
                session.step()
            except (SumoError, *session.exceptions):
                if controller.inserted():
                    raise
                # removed between steps: SUMO then refuses the ego's next command (or step)
                progress.end("error", _ego_left(ego_id, now, "it was removed through SUMO's API (a run hook or a "
                                                            "scenario event) before the next step"))
                return
            progress.t_sumo += time.perf_counter() - t0
            progress.steps += 1
            now = session.state_time()
            progress.end_time = now
            if events is not None:
                progress.events_fired.extend(events.step(sim))
            if traffic is not None:
                traffic.step(sim, ego_id, now)
            ego_state = cmd.state if abs(cmd.state.time - now) < 1e-9 else cmd.state.replace(time=now)
            present = observer.read()
            steps_csv.add(now, ego_state, cmd.macro_action, cmd.maneuver, observer.ego_sample)
            if step_hooks:
                hooks.on_step(now, cmd)
            if not present:
                progress.end("error", _ego_left(ego_id, now, "SUMO let it arrive at the end of its SUMO route"
                                                if observer.ego_arrived else "SUMO removed it"))
                return
            collisions = _collisions_with(sim, ego_id, now)
            if collisions:
                progress.collisions.extend(collisions)
                c = collisions[0]
                other = c["victim"] if c["collider"] == ego_id else c["collider"]
                progress.end("collision", f"collision with {other} at t={now:.2f} s")
                return
            if goal_near(ego_state) and goal.reached(ego_state):
                if rolling is not None:
                    progress.route["completed"] = True
                progress.end("reached")
                return
            if rolling is not None:
                lane = road_map.lanes.get(frame.ego_lane_id or "")
                if lane is not None and not rolling.on_route(lane.edge_id):
                    progress.route["completed"] = False
                    progress.end("off_route", f"the ego left its route onto {lane.edge_id} at t={now:.2f} s "
                                              f"after {rolling.progress_m:.0f} of {rolling.length:.0f} m")
                    return
            # SUMO keeps the ego on a lane while it is within about half a lane width of one, so
            # the map is only asked when SUMO has taken the ego off the network
            sumo_lane = observer.ego_sample.lane_id if observer.ego_sample is not None else ""
            if not sumo_lane and not road_map.on_road(ego_state.position, bridge.off_road_margin):
                off_road_since = now if off_road_since is None else off_road_since
                if now - off_road_since >= bridge.off_road_time - 1e-9:
                    progress.end("off_route", f"the ego left the road at t={off_road_since:.2f} s "
                                              f"({ego_state.x:.1f}, {ego_state.y:.1f})")
                    return
            else:
                off_road_since = None
            if ego_state.speed < bridge.stuck_speed:
                standing_since = now if standing_since is None else standing_since
                if now - standing_since >= bridge.stuck_time - 1e-9:
                    progress.end("stuck", f"the ego stood still for {bridge.stuck_time:g} s "
                                          f"from t={standing_since:.1f} s")
                    return
            else:
                standing_since = None
            if now >= end_of_run - 1e-9:
                progress.end("timeout", f"time limit reached at t={now:.1f} s")
                return
    finally:
        progress.t_loop = time.perf_counter() - loop_start
        progress.loop_sim_time = now - sim_start


def _ego_left(ego_id: str, now: float, how: str) -> str:
    """The failure reason of a run whose ego left the simulation at `now` [s] before the end."""
    return f"the ego {ego_id!r} left the simulation at t={now:.2f} s: {how}"


def _goal_nearness(goal) -> Callable[[Any], bool]:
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


def _ego_ring_traffic(config_path: Path, road_map: RoadMap, seed: int, instance: int):
    """The config's ego-ring traffic spawner (<?igp2-traffic mode="ego-ring" ...?>), or None."""
    try:
        settings = traffic_settings_for_config(config_path)
    except ValueError as exc:
        raise RunInputError(str(exc)) from None
    if settings is None:
        return None
    import numpy as np

    return EgoRingTraffic(settings, road_map, np.random.default_rng((seed, instance)))


def _set_goal(agent, goal) -> None:
    """Give the agent its current (rolling) goal through `set_goal`, when it has one."""
    setter = getattr(agent, "set_goal", None)
    if setter is not None:
        setter(goal)


def _write_goals(table: GoalTable, report, now: float, routes: _RouteCache, goal_edges: _GoalEdges) -> None:
    for vehicle_id, beliefs in (report.goal_beliefs or {}).items():
        remaining = routes.remaining(str(vehicle_id))
        true_edge = remaining[-1] if remaining else ""
        for belief in beliefs:
            edge = goal_edges(belief)
            table.add(now, vehicle_id, belief.name, belief.x, belief.y, belief.probability,
                      bool(edge is not None and edge in remaining), true_edge, edge or "")


def _summarise(config: Path, planner: str, seed: int, scenario, params: RunParameters, progress: _Progress,
               out: Path, wall: float, session: SumoSession, limit: float) -> RunSummary:
    outcome = progress.outcome or "error"
    reason = progress.reason if outcome != "reached" else None
    if progress.outcome is None:
        reason = "the run ended without an outcome"
    driving = 0.0
    if progress.depart_time is not None and progress.end_time is not None:
        driving = progress.end_time - progress.depart_time
    steps = max(progress.steps, 1)
    rtf = progress.loop_sim_time / progress.t_loop if progress.t_loop > 0 else 0.0
    bridge_time = max(progress.t_loop - progress.t_sumo - progress.t_agent, 0.0)
    details = {
        "time_limit_s": limit,
        "step_length_s": session.step_length,
        "ego_id": scenario.ego_id,
        "ego_depart_time_s": progress.depart_time,
        "goal": {"name": scenario.goal.name, "x": float(scenario.goal.point[0]),
                 "y": float(scenario.goal.point[1]), "radius": float(scenario.goal.radius)},
        "collisions": progress.collisions,
        "route": progress.route,
        "timing_ms_per_step": {"sumo": 1000.0 * progress.t_sumo / steps,
                               "agent": 1000.0 * progress.t_agent / steps,
                               "bridge": 1000.0 * bridge_time / steps},
        "route_updates": [{"time": u.time, "edges": list(u.edges), "accepted": u.accepted, "message": u.message}
                          for u in progress.route_updates],
        "events_fired": [e.describe() if hasattr(e, "describe") else str(e) for e in progress.events_fired],
        "initial_conditions": {vid: {"depart_pos": p, "depart_speed": v}
                               for vid, (p, v) in scenario.initial.items()},
        "sumo_command": session.command,
        "sumo_version": progress.sumo_version,
    }
    return RunSummary(config=str(config), planner=planner, seed=int(seed), instance=scenario.instance,
                      outcome=outcome, driving_time_s=round(driving, 6), collision=bool(progress.collisions),
                      failure_reason=reason, steps=progress.steps, wall_time_s=round(wall, 3),
                      planning_time_s=timing_stats(progress.planning_times), real_time_factor=round(rtf, 3),
                      out_dir=str(out), parameters=as_dict(params), details=details)
