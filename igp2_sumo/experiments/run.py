"""One run: load the map and scenario, start SUMO, drive the ego's episode, write the outputs.

`run_episode` checks the inputs, starts SUMO and hands the step loop to `sumo.episode.Episode`:
it waits for the ego's insertion, the agent is created with
`agent_factory(planner, road_map, ego_state, goal, params, seed)` (or, for the `sumo` planner,
the ego stays with SUMO's own driver), and the episode runs until its end checks decide the
outcome (goal, collision, off road, stuck, time limit). Bad input raises RunInputError (one
line); anything that goes wrong once the run has started ends it with outcome "error", and
summary.json is written in every case where the output folder exists.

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
from igp2_sumo.experiments.progress_line import ProgressLine
from igp2_sumo.experiments.rolling_goal import RollingGoal
from igp2_sumo.experiments.run_hooks import RunContext, RunHooks, default_hooks
from igp2_sumo.experiments.run_inputs import late_departure, non_negative_integer, route_gap
from igp2_sumo.map import MapLoadError, RoadMap
from igp2_sumo.map.sumo_config import config_instructions, read_sumocfg
from igp2_sumo.planning.predictors import RUN_PLANNERS, SUMO_DRIVER, is_plugin_planner, planner_label
from igp2_sumo.sumo.ego_ring_traffic import EgoRingTraffic, traffic_settings_for_config
from igp2_sumo.sumo.episode import EndRules, Episode, EpisodeError, EpisodeRecord
from igp2_sumo.sumo.scenario import ScenarioError, load_scenario, write_instance
from igp2_sumo.sumo.session import InputFileError, SessionOptions, SumoError, SumoSession, check_inputs

log = logging.getLogger(__name__)

#: The planners a run accepts (the planner registry, igp2_sumo.planning.predictors).
PLANNERS = RUN_PLANNERS
OUTCOMES = ("reached", "collision", "off_route", "stuck", "timeout", "error")
#: Time limit [s] when neither --max-time nor the config's end gives one.
DEFAULT_MAX_TIME = 120.0

AgentFactory = Callable[..., Any]


class RunInputError(Exception):
    """The run cannot start: bad config, files, scenario, parameters or planner (one line)."""


class AgentFactoryError(RunInputError):
    """A planner's factory raised, or returned something that cannot drive (no `step`); one line."""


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
        raise RunInputError(f"a planner factory must be 'module:function' or 'file.py:function', got {spec!r}")
    try:
        if target.endswith(".py"):
            path = Path(target)
            if not path.exists():
                raise RunInputError(f"{path}: planner factory file not found ({spec!r})")
            module_spec = importlib.util.spec_from_file_location(f"_igp2_agent_{path.stem}", path)
            module = importlib.util.module_from_spec(module_spec)
            sys.modules[module_spec.name] = module
            module_spec.loader.exec_module(module)
        else:
            module = importlib.import_module(target)
    except RunInputError:
        raise
    except Exception as exc:
        raise RunInputError(f"cannot import planner factory {spec!r}: {_one_line(exc)}") from None
    factory = getattr(module, name, None)
    if not callable(factory):
        raise RunInputError(f"planner factory {spec!r}: {target} has no function {name!r}")
    return checked_factory(factory, spec)


def checked_factory(factory: AgentFactory, spec: str) -> AgentFactory:
    """`factory`, raising AgentFactoryError (naming `spec`) when it raises or returns no EgoAgent."""

    def make(*args, **kwargs):
        try:
            agent = factory(*args, **kwargs)
        except Exception as exc:
            raise AgentFactoryError(f"{_one_line(exc)}, raised by planner factory {spec!r}; fix the factory "
                                    f"(signature: factory(planner, road_map, ego_state, goal, params, seed))") from None
        if not callable(getattr(agent, "step", None)):
            raise AgentFactoryError(f"planner factory {spec!r} returned {type(agent).__name__}, which has no "
                                    f"step(frame, dt) method; return an EgoAgent (igp2_sumo.core.ego)")
        return agent

    return make


# -- helpers --------------------------------------------------------------------------------
#: Road maps kept between the runs of one process, by (network path, mtime, size); None: not kept.
_road_maps: dict | None = None
#: How many road maps a process keeps (the least recently used goes first).
KEPT_ROAD_MAPS = 8


def keep_road_maps() -> None:
    """Keep each loaded road map for later runs of this process (a sweep worker): a network file
    that changes on disk (another mtime or size) is loaded again."""
    global _road_maps
    if _road_maps is None:
        _road_maps = {}


def load_road_map(net_file) -> RoadMap:
    """The RoadMap of a SUMO network, from the process's cache when keep_road_maps() was called."""
    if _road_maps is None:
        return RoadMap.from_sumo(net_file)
    path = Path(net_file).resolve()
    stat = path.stat()
    key = (str(path), stat.st_mtime_ns, stat.st_size)
    road_map = _road_maps.pop(key, None)
    if road_map is None:
        road_map = RoadMap.from_sumo(net_file)
    _road_maps[key] = road_map              # last: the most recently used
    while len(_road_maps) > KEPT_ROAD_MAPS:
        _road_maps.pop(next(iter(_road_maps)))
    return road_map


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


# -- the episode ----------------------------------------------------------------------------
def run_episode(config_path, planner: str = "igp2", seed: int = 0, instance: int | None = None,
                out_dir=None, max_time: float | None = None, overrides: Mapping[str, str] | None = None,
                agent_factory: AgentFactory | None = None, gui: bool = False, hooks=None,
                explanations: bool = True, sumo_outputs: bool = True) -> RunSummary:
    """Run one episode of `planner` on a SUMO config and write its outputs (see module doc).

    `hooks` watch the run (igp2_sumo.experiments.run_hooks); the explanation writer is added
    unless `explanations` is False; SUMO writes fcd.xml and tripinfo.xml unless `sumo_outputs`
    is False (a sweep that keeps no run files).
    """
    wall_start = time.perf_counter()
    if planner not in PLANNERS and not is_plugin_planner(planner):
        raise RunInputError(f"unknown planner {planner!r} (choose from {', '.join(PLANNERS)}, or your own "
                            f"as 'package.module:factory' or 'path/file.py:factory')")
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
    if bridge.sumo_vtype and planner != SUMO_DRIVER:
        raise RunInputError(f"bridge.sumo_vtype={bridge.sumo_vtype} is the vType of SUMO's driver: it needs "
                            f"--planner {SUMO_DRIVER} (got --planner {planner})")
    try:
        check_inputs(config)
        road_map = load_road_map(config.net_file)
        scenario, trees = load_scenario(config.route_files, road_map, seed=seed, instance=instance,
                                        offset=bridge.instance_offset, speed_range=bridge.instance_speed)
    except (MapLoadError, InputFileError, ScenarioError) as exc:
        raise RunInputError(str(exc)) from None
    if (problem := route_gap(road_map, scenario, trees)) is not None:
        raise RunInputError(problem)
    events = _load_events(config.path)
    if agent_factory is not None:
        factory = agent_factory
    else:
        factory = load_agent_factory(planner) if is_plugin_planner(planner) else default_agent_factory()

    limit = float(max_time) if max_time is not None else (
        config.end - config.begin if config.end is not None else DEFAULT_MAX_TIME)
    if not limit > 0:
        raise RunInputError(f"the time limit must be > 0 s, got {limit:g}")
    end_of_run = config.begin + limit
    limit_source = f"--max-time {max_time:g} s" if max_time is not None else (
        f"the end of {config.path}" if config.end is not None else f"the default limit of {DEFAULT_MAX_TIME:g} s")
    if (problem := late_departure(scenario, end_of_run, limit_source)) is not None:
        raise RunInputError(problem)

    out = Path(out_dir) if out_dir is not None else default_out_dir(config.path, planner_label(planner), seed, instance)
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
                             fcd_output=out / "fcd.xml" if sumo_outputs else None,
                             tripinfo_output=out / "tripinfo.xml" if sumo_outputs else None,
                             log_file=out / "sumo.log", gui=gui)
    session = SumoSession(config, options)
    progress = EpisodeRecord()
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
            rules = EndRules(end_of_run, bridge.off_road_margin, bridge.off_road_time, bridge.stuck_speed,
                             bridge.stuck_time)
            episode = Episode(session, road_map, scenario, rules, bridge.observation_radius, params.truth, events,
                              _line_of_sight(bridge))
            progress = episode.record
            try:
                _drive(episode, params, planner, seed, factory, steps_csv, goals_csv, run_hooks, out,
                       ego_path=explanations or any(not isinstance(h, ProgressLine) for h in hooks or ()))
            except (EpisodeError, AgentFactoryError) as exc:   # bad input SUMO's files reveal, a broken factory
                start_error = RunInputError(str(exc))
                progress.end("error", str(exc))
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


def _line_of_sight(bridge):
    """The line-of-sight sensor of `bridge.occlusion` ("line_of_sight"), else None (no occlusion)."""
    if bridge.occlusion != "line_of_sight":
        return None
    from igp2_sumo.sumo.line_of_sight import LineOfSight, LineOfSightParams

    return LineOfSight(LineOfSightParams(occluders=tuple(bridge.occluders), visible_fraction=bridge.visible_fraction))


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


def _drive(episode: Episode, params: RunParameters, planner: str, seed: int, factory: AgentFactory,
           steps_csv: StepTable, goals_csv: GoalTable, hooks: RunHooks, out: Path, ego_path: bool = True) -> None:
    """Insert the ego, create the agent (or release the ego to SUMO), start the hooks and run the episode
    (`ego_path`: whether anything reads the planned ego path of the reports: explanations, the GUI)."""
    session, road_map, scenario = episode.session, episode.road_map, episode.scenario
    bridge = params.bridge
    released = planner == SUMO_DRIVER
    ego_state = episode.insert_ego(release=released, vtype=bridge.sumo_vtype)
    if ego_state is None:
        return
    ego_id, goal = scenario.ego_id, scenario.goal
    agent = None if released else factory(planner, road_map, ego_state, goal, params, seed)
    if not ego_path:
        from igp2_sumo.experiments.executors import TimedAgent
        from igp2_sumo.planning import PlanningAgent

        planning = agent.wrapped if isinstance(agent, TimedAgent) else agent
        if isinstance(planning, PlanningAgent):
            planning.report_ego_path = False
    hooks.on_start(RunContext(out, session.config.path, planner, seed, road_map, scenario, params, session,
                              session.sim, ego_id, goal, session.step_length, agent))
    traffic = _ego_ring_traffic(session.config.path, road_map, seed, scenario.instance)
    if traffic is not None:
        traffic.prepare(session.sim)
    if released:
        _note_sumo_driver(out, episode.record.sumo_driver)
    rolling = None
    if bridge.rolling_goal:
        route = scenario.vehicles[ego_id].route_edges
        rolling = RollingGoal(road_map, list(route), goal, bridge.observation_radius)
        episode.record.route = {"edges": list(route), "length_m": rolling.length}
    on_step = hooks.on_step if any(callable(getattr(h, "on_step", None)) for h in hooks.hooks) else None
    if released:
        episode.release(ego_state, steps_csv, traffic, rolling, on_step)
    else:
        episode.drive(agent, ego_state, steps_csv, goals_csv, traffic, rolling, hooks.on_plan, on_step)


def _note_sumo_driver(out: Path, driver: dict | None) -> None:
    """explanations.md of a `sumo` run (when written) says who drove: there are no planning steps."""
    from igp2_sumo.experiments.explanations import MD_NAME

    path = out / MD_NAME
    if path.exists():
        vtype = (driver or {}).get("vtype", "")
        with open(path, "a") as handle:
            handle.write(f"The ego was driven by SUMO's own driver (vType {vtype!r}: SUMO's car following and "
                         f"lane changing on the ego's SUMO route). Nothing was planned, so there are no planning "
                         f"steps to explain.\n")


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


def _summarise(config: Path, planner: str, seed: int, scenario, params: RunParameters, progress: EpisodeRecord,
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
        **({"sumo_driver": progress.sumo_driver} if progress.sumo_driver is not None else {}),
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
