"""What MCTS assumes the other vehicles will do: one planner, different prediction inputs.

A `Prediction` holds, per observed vehicle, weighted hypotheses of its future motion on the
rollout time grid. MCTS samples one hypothesis per vehicle at the start of each simulation
(the paper: maneuver, then goal, then trajectory — equivalent to sampling their joint
probability); the ego's own execution between replans uses every hypothesis above a small
weight. The predictors differ only in the hypotheses and the give-way policy:

- igp2: goal recognition's full goal and trajectory distributions
- igp2-map: only the most probable goal and trajectory per vehicle
- cvel: constant-velocity lane following at the current speed
- cvel-avg: the same at the speed averaged over the past 2 s
- cons: cvel, with the conservative give-way (wait until every priority vehicle has passed)
- sh-cvel: cvel, used by the short-horizon planner
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from igp2_sumo.core.observation import Frame
from igp2_sumo.core.predicted import PredictedAgents
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.road_map import RoadMap
from igp2_sumo.planlibrary.constant_velocity import constant_velocity_prediction
from igp2_sumo.planlibrary.give_way import PREDICTED

#: The planner registry. PLANNERS: the agents make_ego_agent builds (IGP2 and its baselines).
PLANNERS = ("igp2", "igp2-map", "cvel", "cvel-avg", "cons", "sh-cvel")
#: The run's reference driver: no agent, the ego is left to SUMO's own car following and lane changing.
SUMO_DRIVER = "sumo"
#: Every planner a run (and a sweep) accepts, in the order reports list them.
RUN_PLANNERS = (*PLANNERS, SUMO_DRIVER)


def is_plugin_planner(name: str) -> bool:
    """A planner named by its factory: 'package.module:function' or 'path/to/file.py:function'."""
    return ":" in name


def planner_label(name: str) -> str:
    """The planner's name as a file-name part: a plugin's '/', ':' and other signs become '-'."""
    return "".join(ch if ch.isalnum() or ch in "-_." else "-" for ch in name)


@dataclass(frozen=True, eq=False)
class Hypothesis:
    """One possible future of one vehicle, sampled on the grid: weight, goal and maneuver names."""

    agent_id: str
    weight: float
    xy: np.ndarray            # (T, 2)
    heading: np.ndarray       # (T,)
    speed: np.ndarray         # (T,)
    goal: str = ""
    maneuver: str = ""


@dataclass(frozen=True, eq=False)
class SampledAgents(PredictedAgents):
    """One sampled hypothesis per vehicle (MCTS), each row named by (vehicle, hypothesis).

    Work that depends on one row only (a row projected onto a maneuver's path, its relevance
    to a junction's give-way) is the same in every simulation that samples that hypothesis:
    `row_keys` and `memo` (one dict per Prediction), declared on `PredictedAgents`, keep it
    across the simulations of a search."""


@dataclass(frozen=True, eq=False)
class Prediction:
    """Weighted hypotheses per vehicle on the grid t0 + k dt, and the give-way policy to use."""

    t0: float
    dt: float
    steps: int
    ids: tuple[str, ...]
    hypotheses: tuple[tuple[Hypothesis, ...], ...]       # per vehicle
    lengths: np.ndarray
    widths: np.ndarray
    lane_ids: tuple = ()
    give_way_policy: str = PREDICTED
    recognition: dict = field(default_factory=dict)       # agent id -> RecognitionResult (igp2)
    memo: dict = field(default_factory=dict, repr=False)  # per-row work shared by the samples (SampledAgents)

    @property
    def deterministic(self) -> bool:
        return all(len(h) == 1 for h in self.hypotheses)

    def sample(self, rng: np.random.Generator) -> tuple[PredictedAgents, tuple[int, ...]]:
        """One hypothesis per vehicle drawn by weight; the indices identify the sample."""
        choice = []
        for hyps, p in zip(self.hypotheses, self._probabilities()):
            if p is None:
                choice.append(0)
                continue
            choice.append(int(rng.choice(len(hyps), p=p)))
        return self.agents_for(tuple(choice)), tuple(choice)

    def _probabilities(self) -> list:
        """Per vehicle, its hypotheses' normalised weights (None for a single hypothesis), kept in `memo`."""
        probabilities = self.memo.get("probabilities")
        if probabilities is None:
            probabilities = []
            for hyps in self.hypotheses:
                if len(hyps) == 1:
                    probabilities.append(None)
                    continue
                w = np.array([h.weight for h in hyps], dtype=float)
                probabilities.append(w / w.sum())
            self.memo["probabilities"] = probabilities
        return probabilities

    def agents_for(self, choice: tuple[int, ...]) -> PredictedAgents:
        """The sampled agents of one hypothesis per vehicle (`choice`), built once per choice."""
        if not self.ids:
            return PredictedAgents.empty(self.t0, self.dt)
        key = ("agents", choice)
        agents = self.memo.get(key)
        if agents is None:
            agents = self.memo[key] = self._agents_for(choice)
        return agents

    def _agents_for(self, choice: tuple[int, ...]) -> PredictedAgents:
        rows = [self.hypotheses[i][c] for i, c in enumerate(choice)]
        return SampledAgents(self.ids, self.t0, self.dt, np.stack([h.xy for h in rows]),
                             np.stack([h.heading for h in rows]), np.stack([h.speed for h in rows]),
                             self.lengths, self.widths, self.lane_ids, None, tuple(enumerate(choice)), self.memo)

    def execution(self, min_weight: float = 0.02) -> PredictedAgents:
        """Every hypothesis with weight >= min_weight (renormalised per vehicle), as weighted rows."""
        if not self.ids:
            return PredictedAgents.empty(self.t0, self.dt)
        ids, xy, heading, speed, lengths, widths, lanes, weights = [], [], [], [], [], [], [], []
        for i, hyps in enumerate(self.hypotheses):
            kept = [h for h in hyps if h.weight >= min_weight] or [max(hyps, key=lambda h: h.weight)]
            total = sum(h.weight for h in kept)
            for h in kept:
                ids.append(self.ids[i])
                xy.append(h.xy), heading.append(h.heading), speed.append(h.speed)
                lengths.append(self.lengths[i]), widths.append(self.widths[i])
                lanes.append(self.lane_ids[i] if self.lane_ids else None)
                weights.append(h.weight / total)
        return PredictedAgents(tuple(ids), self.t0, self.dt, np.stack(xy), np.stack(heading), np.stack(speed),
                               np.array(lengths), np.array(widths), tuple(lanes), np.array(weights))


def _grid_rows(trajectory: Trajectory, t0: float, dt: float, steps: int):
    agents = PredictedAgents.from_trajectories(["x"], [trajectory], t0, dt, steps)
    return agents.xy[0], agents.heading[0], agents.speed[0]


def _observed_lanes(frame: Frame, road_map: RoadMap):
    lanes = []
    for agent in frame.others.values():
        lane = road_map.lanes.get(agent.lane_id) if agent.lane_id else None
        if lane is None:
            lane = road_map.best_lane_at(agent.state.position, agent.state.heading)
        lanes.append(lane)
    return lanes


def average_speed(agent, window: float) -> float:
    """Mean observed speed [m/s] over the last `window` seconds of an agent's history."""
    traj = agent.history.trajectory()
    recent = traj.speed[traj.t >= traj.t[-1] - window - 1e-9]
    return float(np.mean(recent)) if len(recent) else agent.state.speed


def constant_velocity(frame: Frame, road_map: RoadMap, dt: float, steps: int, average_window: float = 0.0,
                      policy: str = PREDICTED) -> Prediction:
    """CVel (average_window 0) or CVel-Avg predictions for every observed vehicle."""
    agents = list(frame.others.values())
    lanes = _observed_lanes(frame, road_map)
    speeds = [average_speed(a, average_window) if average_window > 0 else a.state.speed for a in agents]
    pred = constant_velocity_prediction([a.agent_id for a in agents], [a.state for a in agents], lanes,
                                        frame.time, dt, steps, speeds)
    hyps = tuple((Hypothesis(a.agent_id, 1.0, pred.xy[i], pred.heading[i], pred.speed[i], goal="lane-follow",
                             maneuver="cvel"),) for i, a in enumerate(agents))
    return Prediction(frame.time, dt, steps, tuple(a.agent_id for a in agents), hyps,
                      np.array([a.state.dims.length for a in agents]), np.array([a.state.dims.width for a in agents]),
                      tuple(lane.id if lane is not None else None for lane in lanes), policy)


def from_goal_recognition(frame: Frame, road_map: RoadMap, results: dict, dt: float, steps: int,
                          map_only: bool = False, fallback_average_window: float = 0.0) -> Prediction:
    """Hypotheses from goal recognition: every (maneuver, goal, trajectory) with its joint
    probability, or only the most probable goal's most probable trajectory (IGP2-MAP).
    Vehicles without a feasible goal fall back to constant-velocity lane following."""
    agents = list(frame.others.values())
    lanes = _observed_lanes(frame, road_map)
    cvel = constant_velocity(frame, road_map, dt, steps, fallback_average_window)
    hypotheses = []
    for i, agent in enumerate(agents):
        result = results.get(agent.agent_id)
        rows = []
        if result is not None:
            # map_hypothesis() is None when no goal is feasible: fall back like an empty distribution
            options = [h for h in (result.map_hypothesis(),) if h is not None] if map_only \
                else list(result.hypotheses())
            for weight, maneuver, goal, trajectory in options:
                if trajectory is None or weight <= 0.0:
                    continue
                xy, heading, speed = _grid_rows(trajectory, frame.time, dt, steps)
                # (not getattr(goal, "name", str(goal)): that formats the goal's repr every time)
                name = goal.name if hasattr(goal, "name") else str(goal)
                rows.append(Hypothesis(agent.agent_id, 1.0 if map_only else float(weight), xy, heading, speed,
                                       goal=name, maneuver=str(maneuver)))
        if not rows:
            rows = list(cvel.hypotheses[i])
        hypotheses.append(tuple(rows))
    return Prediction(frame.time, dt, steps, tuple(a.agent_id for a in agents), tuple(hypotheses),
                      np.array([a.state.dims.length for a in agents]), np.array([a.state.dims.width for a in agents]),
                      tuple(lane.id if lane is not None else None for lane in lanes), PREDICTED, dict(results))
