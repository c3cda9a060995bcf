"""Goal recognition by rational inverse planning (paper, Section III-D, Algorithm 1).

For an observed vehicle i with observed states s_1..s_t, every possible current maneuver w
with p(w) > 0 and every goal g:

- r_hat = R(optimal smoothed trajectory from s_1 to g) (A* from the first observed state);
- r_bar = R([s_1..s_t] + optimal continuation from s_t after completing w), smoothing
  applied only after t;
- L(s_1:t | g, w) = exp(beta (r_bar - r_hat)), p(g | s_1:t, w) ~ L p(g);
- p(g | s_1:t) = sum_w p(w) p(g | s_1:t, w), over the maneuvers that leave a feasible goal.

R is `core.reward.reward(...).total` (<= 0). Up to K plans per goal and maneuver give the
predicted trajectories (from now on), p(k) ~ exp(gamma r_k). Infeasible goals (no lane path,
no plan) get probability 0; a vehicle with no feasible goal gets a result that says so.

`GoalRecogniser` holds the parameters and what is kept between calls; `recognise` runs the
steps of one call (`RecognitionCall`). The work shared between vehicles and calls (multi-goal
A*, the expansion memo, plan reuse, piecewise smoothing, skipping negligible goals) is one
call each and can be switched off in `RecognitionParams` (`reference()`: the plain algorithm);
docs/design-notes.md, "Goal recognition speed-ups", says what each does.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Mapping

import numpy as np

from igp2_sumo.core.goals import Goal
from igp2_sumo.core.observation import Frame, ObservedAgent
from igp2_sumo.core.reward import RewardWeights
from igp2_sumo.core.state import AgentState
from igp2_sumo.map.lane import Lane
from igp2_sumo.map.road_map import RoadMap
from igp2_sumo.planlibrary.maneuvers import DrivingContext, ManeuverParams
from igp2_sumo.planlibrary.velocity_smoother import SmootherParams, VelocitySmoother
from igp2_sumo.recognition.astar import AStarParams
from igp2_sumo.recognition.expansion_memo import ExpansionMemo
from igp2_sumo.recognition.goal_generation import (GoalGenerationParams, generate_goals, goal_edge_id,
                                                   goal_lane_ids)
from igp2_sumo.recognition.lru import LRU
from igp2_sumo.recognition.maneuver_detection import DetectionParams, ManeuverDetector, SimulatedManeuverDetector
from igp2_sumo.recognition.occlusion import fill_gaps   # re-exported (defined here before the split)
from igp2_sumo.recognition.piecewise_smoothing import PiecewiseSmoother
from igp2_sumo.recognition.prediction import FrameMonitors, FramePredictions, SharedMonitorContext, others_for
from igp2_sumo.recognition.recognition_call import RecognitionCall
# The result types were defined here before the split into modules; re-exported so that
# `from igp2_sumo.recognition.goal_recognition import RecognitionResult` (and the others) keeps working.
from igp2_sumo.recognition.results import (GoalHypothesis, ManeuverHypothesis, PredictedTrajectory,
                                           RecognitionResult, RecognitionTimings)


# -- parameters ------------------------------------------------------------------------------
@dataclass(frozen=True)
class RecognitionParams:
    """Goal recognition settings; defaults are the paper's (Section IV-B)."""

    beta: float = 1.0                    #: likelihood scale (paper: 1)
    gamma: float = 1.0                   #: trajectory Boltzmann scale (paper: 1)
    plans_per_goal: int = 2              #: K: predicted trajectories per goal and maneuver (paper: 2)
    max_expansions: int = 60             #: A* nodes expanded at most per search (multi-goal: per goal)
    max_total_expansions: int = 600      #: multi-goal A*: nodes expanded at most for all goals together
    time_budget: float | None = None     #: [s] A* CPU time per search; off: the same seed gives the same
                                         #: run on any machine (the expansion counts bound a search)
    max_depth: int = 6                   #: macro actions per plan at most
    prior: tuple[tuple[str, float], ...] = ()   #: (goal name, prior weight); unnamed goals weigh 1
    smooth: bool = True                  #: velocity-smooth every plan
    prediction_dt: float = 0.1           #: [s] grid of the other vehicles' predictions
    prediction_horizon: float = 40.0     #: [s] how far ahead the other vehicles are predicted
    gap_goal_radius: float = 1.5         #: [m] occlusion filling: reach the re-appearance point this close
    max_cached_vehicles: int = 256       #: vehicles whose caches are kept (least recently seen dropped)
    multi_goal: bool = True              #: one A* pass per (vehicle, maneuver) for all goals
    reuse_expansions: bool = True        #: keep macro-action trajectories across calls
    reuse_plans: bool = True             #: re-evaluate last call's plans before searching again
    replan_interval: float = 3.0         #: [s] search again at least this often per (vehicle, maneuver, goal)
    replan_on_new_lane: bool = True      #: search again when the vehicle is on another lane than at the last search
    replan_below_k: bool = False         #: search again while fewer than K plans were found (an alternative may appear)
    replan_speed_change: float = 2.0     #: [m/s] search again when the vehicle's speed differs this much from
                                         #: that at the last search (the plans' ranking depends on it)
    replan_cost_increase: float = 1.0    #: [s] search again when a re-evaluated plan costs this much more than
                                         #: last time's minus the time since (the situation changed)
    reuse_smoothing: bool = True         #: keep smoothed plans; re-anchor a plan that changed near its start
    negligible_weight: float = 1e-3      #: goals of a maneuver hypothesis whose p(goal, maneuver) together stays
                                         #: below this however their plans smooth are not smoothed (posterior 0); 0: off
    negligible_margin: float = 2.0       #: [s] what smoothing may gain over a plan's open-loop time in that bound
    reward: RewardWeights = field(default_factory=RewardWeights)
    smoother: SmootherParams = field(default_factory=SmootherParams)
    detection: DetectionParams = field(default_factory=DetectionParams)
    goal_generation: GoalGenerationParams = field(default_factory=GoalGenerationParams)
    # the other vehicles' maneuvers in inverse planning (see recognition_maneuver_params)
    lane_change_time: float = 2.0        #: [s] SUMO's --lanechange.duration in the shipped configs
    follow_horizon: float = 200.0        #: [m] lane-follow look-ahead
    max_lateral_acceleration: float = 5.5   #: [m/s^2] netconvert's turn-speed limit

    RANGES = {"beta": "> 0", "gamma": "> 0", "plans_per_goal": ">= 1", "max_expansions": ">= 1",
              "max_total_expansions": ">= 1", "time_budget": "> 0", "max_depth": ">= 1", "prior": ">= 0",
              "prediction_dt": "> 0", "prediction_horizon": "> 0", "gap_goal_radius": "> 0",
              "max_cached_vehicles": ">= 1", "replan_interval": ">= 0", "replan_speed_change": ">= 0",
              "replan_cost_increase": ">= 0", "negligible_weight": "[0, 1)", "negligible_margin": ">= 0",
              "lane_change_time": "> 0", "follow_horizon": "> 0", "max_lateral_acceleration": "> 0"}

    def astar(self, plans: int | None = None) -> AStarParams:
        return AStarParams(plans=self.plans_per_goal if plans is None else plans,
                           max_expansions=self.max_expansions, time_budget=self.time_budget,
                           max_depth=self.max_depth, max_total_expansions=self.max_total_expansions)

    @classmethod
    def reference(cls, **changes) -> "RecognitionParams":
        """The plain algorithm: one A* per goal, nothing kept between calls but r_hat, goal sets
        and filled gaps (what the recogniser did before the work sharing; for comparisons)."""
        base = dict(multi_goal=False, reuse_expansions=False, reuse_plans=False, reuse_smoothing=False,
                    negligible_weight=0.0)
        base.update(changes)
        return cls(**base)

    def goal_params(self) -> GoalGenerationParams:
        return self.goal_generation

    def maneuver_params(self) -> ManeuverParams:
        """The maneuver library of inverse planning with these settings."""
        return recognition_maneuver_params(self.lane_change_time, self.follow_horizon, self.max_lateral_acceleration)


def recognition_maneuver_params(lane_change_time: float = 2.0, follow_horizon: float = 200.0,
                                max_lateral_acceleration: float = 5.5) -> ManeuverParams:
    """The maneuver library inverse planning uses for the other vehicles.

    - No leader following (the paper does no collision checks in inverse planning): the
      constant-velocity prediction of a queue standing or creeping at a red light would hold
      every plan behind it for good. Give-way at junctions still uses the predictions.
    - Lane changes take `lane_change_time` [s]: SUMO's vehicles run with
      `--lanechange.duration 2`; with the ego's 3 s a vehicle that changes lanes just before an
      exit could not have taken it, and inverse planning would call the exit irrational.
    - Lane-follow sees `follow_horizon` [m] ahead: Exit macro actions exist for every exit on
      the visible lanes, and with the ego's 100 m a vehicle on the outer lane of a roundabout
      (S3: 149 m round) could not reach the exit just behind it without circling twice.
    - Turns are driven at SUMO's turning speeds: netconvert limits internal lanes to a lateral
      acceleration of 5.5 m/s^2 (`junctions.limit-turn-speed`), so the curvature limit is set
      there; with the ego's more comfortable limit a SUMO car taking an exit at its normal
      speed would look as if it could not be exiting.
    """
    return ManeuverParams(leader_min_speed=math.inf, lane_change_time=lane_change_time,
                          follow_horizon=follow_horizon, max_lateral_acceleration=max_lateral_acceleration)



# -- the recogniser ----------------------------------------------------------------------------
ContextFactory = Callable[[ObservedAgent, Frame, float, int], DrivingContext]


class GoalRecogniser:
    """Goal recognition for the observed vehicles of a frame, with its caches.

    `recognise(agent, frame)` -> RecognitionResult; `recognise_all(frame)` -> {id: result}.
    The DrivingContext of inverse planning is built from the map, `maneuver_params`, the
    frame's other vehicles (observed histories, then constant-velocity lane following; the
    ego included) and the traffic-light `signals`; pass `context_factory(agent, frame, t0,
    steps)` to build it differently.
    """

    def __init__(self, road_map: RoadMap, params: RecognitionParams | None = None,
                 maneuver_params: ManeuverParams | None = None, detector: ManeuverDetector | None = None):
        self.road_map = road_map
        self.params = params if params is not None else RecognitionParams()
        self.maneuver_params = maneuver_params if maneuver_params is not None else self.params.maneuver_params()
        self.detector = detector if detector is not None else SimulatedManeuverDetector(self.params.detection)
        self.smoother = VelocitySmoother(self.params.smoother) if self.params.smooth else None
        n = self.params.max_cached_vehicles
        self.r_hat_cache: dict[str, dict] = LRU(n)      # agent -> {(first time, goal key): OptimalReward}
        self._goals: dict[str, tuple] = LRU(n)          # agent -> (lane id, goals)
        self._edges: dict[str, list] = LRU(n)           # agent -> edges seen, in order
        self.filled_cache: dict[str, dict] = LRU(n)     # agent -> {gap key: filled history}
        self._routes: dict[tuple, bool] = {}            # (lane id, goal lane ids) -> reachable
        self.plan_cache: dict[str, dict] = LRU(n)       # agent -> {(maneuver, goal key): KeptPlans}
        self.pieces = (PiecewiseSmoother(self.smoother) if self.smoother is not None and self.params.reuse_smoothing
                       else None)                       # smoothed plan pieces, kept across calls
        self.smoothed_cache: dict[str, dict] = LRU(n)   # agent -> {(maneuver, goal, plan keys): (open loop,
                                                        #          smoothed, the input it was smoothed for)}
        self._memos: dict = {}                          # ManeuverParams -> ExpansionMemo
        self._frame: tuple | None = None                # (frame, t0, dt, steps, FramePredictions, FrameMonitors)

    # -- caches ------------------------------------------------------------------------------
    def _caches(self):
        return (self.r_hat_cache, self._goals, self._edges, self.filled_cache, self.plan_cache, self.smoothed_cache)

    def forget(self, agent_id: str) -> None:
        """Drop everything cached for a vehicle (e.g. when it leaves)."""
        for cache in self._caches():
            cache.pop(agent_id, None)

    def clear(self) -> None:
        for cache in self._caches():
            cache.clear()
        if self.pieces is not None:
            self.pieces.clear()
        self._memos.clear()
        self._frame = None

    def memo(self, params: ManeuverParams | None = None) -> ExpansionMemo | None:
        """The macro-action templates kept across calls for these maneuver params (None when
        `reuse_expansions` is off)."""
        if not self.params.reuse_expansions:
            return None
        params = params if params is not None else self.maneuver_params
        found = self._memos.get(params)
        if found is None:
            found = self._memos[params] = ExpansionMemo()
        return found

    # -- building blocks ----------------------------------------------------------------------
    def _frame_predictions(self, frame: Frame, t0: float, steps: int):
        """The frame's predictions and monitors for all vehicles on the grid (t0, steps), built once."""
        dt = self.params.prediction_dt
        cached = self._frame
        if cached is not None and cached[0] is frame and cached[1] == t0 and cached[2] == dt and cached[3] == steps:
            return cached[4], cached[5]
        predictions = FramePredictions(frame, self.road_map, t0, dt, steps)
        monitors = FrameMonitors(predictions)
        self._frame = (frame, t0, dt, steps, predictions, monitors)
        return predictions, monitors

    def default_context(self, agent: ObservedAgent, frame: Frame, t0: float, steps: int,
                        signals: Mapping[str, str] | None = None,
                        ahead_of: tuple[AgentState, Lane] | None = None) -> DrivingContext:
        """Map, maneuver params, the other vehicles (history then CV lane following) from t0 [s].

        Vehicles ahead of `ahead_of` (the planned vehicle's state and lane at t0) on its lane
        chain are left out: inverse planning follows no leaders, and a leader would otherwise
        still hold the plan at every junction it sits in. At the frame's time the predictions
        and give-way monitors of all vehicles are built once per frame and shared."""
        memo = self.memo()
        extra = {} if memo is None else {"maneuver_cache": memo.maneuver_cache(agent.state.dims)}
        if abs(t0 - frame.time) < 1e-9:
            predictions, monitors = self._frame_predictions(frame, t0, steps)
            rows = predictions.row_indices(agent.agent_id, ahead_of)
            return SharedMonitorContext(self.road_map, self.maneuver_params, predictions.others_for(agent.agent_id,
                                                                                                      ahead_of),
                                        signals=dict(signals or {}), horizon_steps=steps, frame_monitors=monitors,
                                        rows=rows, **extra)
        others = others_for(agent.agent_id, frame, self.road_map, t0, self.params.prediction_dt, steps,
                            ahead_of=ahead_of)
        return DrivingContext(self.road_map, self.maneuver_params, others, signals=dict(signals or {}),
                              horizon_steps=steps, **extra)

    def goals_for(self, agent: ObservedAgent, lane: Lane | None, frame: Frame | None = None) -> list[Goal]:
        """The goal set: static goals cached while the vehicle stays on the same lane, plus a
        stopping goal while it stands."""
        params = self.params.goal_params()
        lane_id = lane.id if lane is not None else None
        seen = self._edges.get(agent.agent_id)
        if seen is None:
            seen = []
            self._edges.put(agent.agent_id, seen)
        else:
            self._edges.touch(agent.agent_id)
        if lane is not None and not lane.is_internal and (not seen or seen[-1] != lane.edge_id):
            seen.append(lane.edge_id)
        cached = self._goals.get(agent.agent_id)
        if cached is not None and cached[0] == lane_id:
            static = list(cached[1])
        else:
            centre = frame.ego.position if frame is not None and frame.ego is not None else None
            came_from = tuple(seen[:-1]) if lane is not None and not lane.is_internal else tuple(seen)
            moving = agent.state.replace(speed=max(agent.state.speed, params.stopping_speed + 1.0))
            static = generate_goals(moving, lane, self.road_map, centre, params.view_radius, params, came_from)
            self._goals.put(agent.agent_id, (lane_id, tuple(static)))
        if agent.state.speed < params.stopping_speed:
            stop = generate_goals(agent.state, lane, self.road_map, agent.state.position, 1.0, params)
            static += [g for g in stop if g.is_stopping]
        return static

    def reachable(self, lane: Lane | None, goal: Goal) -> bool:
        """Whether a lane path leads from `lane` to the goal (kept per lane and goal lanes)."""
        lanes = goal_lane_ids(goal)
        if lane is None or not lanes or goal.is_stopping:
            return lane is not None
        key = (lane.id, lanes)
        found = self._routes.get(key)
        if found is None:
            found = any(self.road_map.route(lane, self.road_map.lanes[g]) is not None
                        for g in lanes if g in self.road_map.lanes)
            self._routes[key] = found
        return found

    def _prior(self, goals, prior) -> np.ndarray:
        table = dict(self.params.prior)
        if prior is not None:
            table.update({(k.name if isinstance(k, Goal) else k): v for k, v in prior.items()})
        return np.array([float(table.get(g.name, 1.0)) for g in goals])

    # -- entry points --------------------------------------------------------------------------
    def recognise_all(self, frame: Frame, road_map: RoadMap | None = None, signals: Mapping[str, str] | None = None,
                      context_factory: ContextFactory | None = None, agent_ids=None) -> dict[str, RecognitionResult]:
        """Recognise every observed vehicle of the frame (or those in agent_ids).

        `road_map`, if given, must be the recogniser's map (accepted for callers that pass it)."""
        if road_map is not None and road_map is not self.road_map:
            raise ValueError("recognise_all: road_map differs from the recogniser's map")
        ids = list(frame.others) if agent_ids is None else [a for a in agent_ids if a in frame.others]
        return {a: self.recognise(frame.others[a], frame, context_factory, signals=signals) for a in ids}

    def recognise(self, agent: ObservedAgent, frame: Frame, context_factory: ContextFactory | None = None,
                  prior: Mapping | None = None, signals: Mapping[str, str] | None = None,
                  goals: list[Goal] | None = None) -> RecognitionResult:
        """Algorithm 1 for one vehicle: p(goal), per-maneuver posteriors and predicted trajectories.

        prior: goal (or goal name) -> prior weight (others weigh 1; params.prior is the default);
        signals: traffic-light states "tls_id:link_index" -> SUMO state char;
        goals: a fixed goal set instead of the generated one."""
        call = RecognitionCall(self, agent, frame, context_factory, signals)
        call.observe()                                  # s_1..s_t, occlusion gaps filled
        goals = list(goals) if goals is not None else self.goals_for(agent, call.lane, frame)   # line 1
        if call.lane is None or not goals:
            return call.infeasible(goals, "no lane" if call.lane is None else "no goals")
        call.set_goals(goals, self._prior(goals, prior))             # line 2: p(g)
        call.optimal_rewards()                          # lines 4-6: r_hat per goal (kept per first state)
        hypotheses = call.maneuver_hypotheses()         # lines 7-12 for each current maneuver w
        return call.result(hypotheses)                  # p(g | s_1:t) = sum_w p(w) p(g | s_1:t, w)


__all__ = ["ContextFactory", "GoalHypothesis", "GoalRecogniser", "ManeuverHypothesis", "PredictedTrajectory",
           "RecognitionParams", "RecognitionResult", "RecognitionTimings", "fill_gaps", "goal_edge_id",
           "recognition_maneuver_params"]
