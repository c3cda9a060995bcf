"""The ego driver: predicts the others, plans with MCTS at 1 Hz, and executes the chosen
macro action in closed loop in between (paper, Section III-E and IV-B).

`PlanningAgent.step(frame, dt)` is the `EgoAgent` contract the SUMO bridge calls every
simulation step. It replans when the replanning period has passed or the current macro
action has finished; between replans the executor steers and accelerates the kinematic
bicycle, reacting to the latest predictions.
"""

from __future__ import annotations

import math
import time as wallclock
import dataclasses
from dataclasses import dataclass, field

import numpy as np

from igp2_sumo.core.ego import EgoCommand, GoalBelief
from igp2_sumo.core.goals import Goal
from igp2_sumo.core.observation import Frame
from igp2_sumo.core.predicted import PredictedAgents
from igp2_sumo.core.reward import RewardWeights
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.vehicle_model import bicycle_step
from igp2_sumo.map.geometry import wrap_angle_from_minus_pi
from igp2_sumo.map.road_map import RoadMap
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.planlibrary.closed_loop import ControlParams, MacroActionExecutor, simulate_macro
from igp2_sumo.planlibrary.constant_velocity import constant_velocity_prediction
from igp2_sumo.planlibrary.macro_actions import MacroAction, MacroKind, applicable_macro_actions
from igp2_sumo.planlibrary.maneuvers import DrivingContext, ManeuverNotApplicable, ManeuverParams
from igp2_sumo.planning.mcts import MCTS, MCTSParams, SearchResult
from igp2_sumo.recognition.goal_recognition import RecognitionParams
from igp2_sumo.planning.predictors import PLANNERS, Prediction, constant_velocity, from_goal_recognition
from igp2_sumo.planning.report import RecognisingReport, searched_actions
from igp2_sumo.planlibrary.give_way import CONSERVATIVE


@dataclass(frozen=True)
class AgentParams:
    """How the ego plans and executes."""

    replan_period: float = 1.0            # [s] MCTS at 1 Hz
    prediction_horizon: float = 30.0      # [s] of predicted motion for rollouts and execution
    cvel_average_window: float = 2.0      # [s] CVel-Avg speed averaging
    execution_min_weight: float = 0.02    # hypotheses below this weight are ignored while executing
    # Goal recognition only for the vehicles that can matter: with at least `prune_min_vehicles`
    # in view, one farther than `prune_distance` [m] whose distance to the ego grows (it drives
    # away, or the ego cannot catch up with it) is predicted at constant velocity along its lane
    # instead. None (default): recognise every vehicle (why: benchmarks/README.md, "Planning step").
    prune_distance: float | None = None
    prune_min_vehicles: int = 5

    RANGES = {"replan_period": "> 0", "prediction_horizon": "> 0", "cvel_average_window": "> 0",
              "execution_min_weight": "[0, 1]", "prune_distance": ">= 0", "prune_min_vehicles": ">= 0"}


@dataclass(frozen=True)
class PlannerParams:
    """Every parameter of the planner, by section (the keys of `--set section.key=value`)."""

    agent: AgentParams = field(default_factory=AgentParams)
    mcts: MCTSParams = field(default_factory=MCTSParams)
    maneuvers: ManeuverParams = field(default_factory=ManeuverParams)
    control: ControlParams = field(default_factory=ControlParams)
    reward: RewardWeights = field(default_factory=RewardWeights)
    recognition: RecognitionParams = field(default_factory=RecognitionParams)   # igp2 and igp2-map


class PlanningAgent:
    """IGP2 or one of its baselines driving the ego."""

    def __init__(self, planner: str, road_map: RoadMap, goal: Goal, params: PlannerParams | None = None,
                 seed: int = 0, recogniser=None):
        if planner not in PLANNERS:
            raise ValueError(f"unknown planner {planner!r}; choose one of {', '.join(PLANNERS)}")
        self.planner = planner
        self.road_map = road_map
        self.goal = goal
        self.params = params or PlannerParams()
        self.rng = np.random.default_rng(seed)
        mcts_params = self.params.mcts
        if planner == "sh-cvel":
            mcts_params = MCTSParams(**{**mcts_params.__dict__, "depth_limit_reward": "heuristic"})
        self.mcts = MCTS(mcts_params, self.params.control, self.params.reward)
        self.recogniser = recogniser
        # Whether each report carries the ego's path along its plan (`ego_trajectory`), for the
        # GUI and the explanations; a run that keeps neither turns it off (it costs a closed-loop
        # simulation of the plan per planning step).
        self.report_ego_path = True
        self.executor: MacroActionExecutor | None = None
        self.plan: tuple[MacroAction, ...] = ()
        self.last_plan_time: float | None = None
        self.last_result: SearchResult | None = None
        self.last_prediction: Prediction | None = None
        self.signals: dict = {}

    # -- planning -------------------------------------------------------------------------
    def _context(self, prediction: Prediction | None) -> DrivingContext:
        steps = int(self.params.agent.prediction_horizon / self.params.mcts.dt) + 1
        ctx = DrivingContext(self.road_map, self.params.maneuvers, None,
                             prediction.give_way_policy if prediction else "predicted", self.signals, self.goal,
                             horizon_steps=steps)
        return ctx

    def predict(self, frame: Frame) -> Prediction:
        """Predictions of every observed vehicle for this planning step."""
        dt = self.params.mcts.dt
        steps = int(self.params.agent.prediction_horizon / dt) + 1
        if self.planner in ("igp2", "igp2-map"):
            results = {}
            if self.recogniser is not None:
                ids = self.relevant_ids(frame)
                if len(ids) == len(frame.others):
                    results = self.recogniser.recognise_all(frame, self.road_map)
                else:
                    results = self.recogniser.recognise_all(frame, self.road_map, agent_ids=ids)
            return from_goal_recognition(frame, self.road_map, results, dt, steps, map_only=self.planner == "igp2-map")
        window = self.params.agent.cvel_average_window if self.planner == "cvel-avg" else 0.0
        policy = CONSERVATIVE if self.planner == "cons" else "predicted"
        return constant_velocity(frame, self.road_map, dt, steps, window, policy)

    def relevant_ids(self, frame: Frame) -> list[str]:
        """The observed vehicles goal recognition runs for (see `AgentParams.prune_distance`)."""
        ids = list(frame.others)
        p = self.params.agent
        if p.prune_distance is None or len(ids) < p.prune_min_vehicles:
            return ids
        ego = frame.ego
        ve = ego.speed * np.array([math.cos(ego.heading), math.sin(ego.heading)])
        kept = []
        for agent_id in ids:
            st = frame.others[agent_id].state
            rel = np.asarray(st.position, dtype=float) - np.asarray(ego.position, dtype=float)
            dist = float(np.hypot(rel[0], rel[1]))
            vo = st.speed * np.array([math.cos(st.heading), math.sin(st.heading)])
            if dist > p.prune_distance and float(rel @ (vo - ve)) >= 0.0:
                continue                      # far, and the gap is not closing
            kept.append(agent_id)
        return kept

    def replan(self, frame: Frame) -> RecognisingReport:
        started = wallclock.perf_counter()
        self.signals = dict(frame.signals)
        prediction = self.predict(frame)
        recognition_time = wallclock.perf_counter() - started
        context = self._context(prediction)
        followup = MacroKind.CONTINUE if self.planner == "sh-cvel" else None
        lane = self._current_lane(frame)
        resume = self._resumable()
        result = self.mcts.search(frame.ego, self.goal, context, prediction, self.rng, forced_followup=followup,
                                  root_lane=lane, root_connection=self._committed_connection(), resume=resume)
        self.last_result = result
        self.last_prediction = prediction
        self.plan = result.plan
        self.last_plan_time = frame.time
        self._start_execution(frame, prediction, lane, resume)
        elapsed = wallclock.perf_counter() - started
        return RecognisingReport(time=frame.time, goal_beliefs=self._beliefs(prediction),
                                 chosen_macro_action=result.action.name if result.action else "",
                                 planning_time=elapsed, plan=tuple(a.name for a in result.plan),
                                 ego_trajectory=self._planned_trajectory(frame.ego) if self.report_ego_path else None,
                                 searched=searched_actions(result), recognition_time=recognition_time,
                                 search_time=elapsed - recognition_time, recognition=dict(prediction.recognition))

    def _planned_trajectory(self, state: AgentState, max_duration: float = 20.0) -> Trajectory | None:
        """The ego's motion [m, s] along the macro action being executed and the rest of the plan,
        simulated in closed loop with the predictions the executor uses (None: nothing to execute)."""
        if self.executor is None:
            return None
        trajectory = None
        resume = self._resumable()       # a lane change under way carries on, as in the search
        # A private maneuver cache: maneuvers built from simulated states must not reach the
        # executor's (keyed by rounded start states). The give-way monitors are shared: a monitor
        # is fixed once built and depends only on its connection.
        context = dataclasses.replace(self._execution_context, maneuver_cache=dict(self._execution_context.maneuver_cache))
        for action in (self.executor.macro, *self.plan):
            try:
                segment = simulate_macro(action, state, context, self.params.mcts.dt, goal=self.goal,
                                         max_duration=max_duration, params=self.params.control,
                                         resume=resume[1] if resume and trajectory is None else None)
            except ManeuverNotApplicable:
                break
            trajectory = segment.trajectory if trajectory is None else trajectory.concat(segment.trajectory)
            state = segment.trajectory.final_state
            if segment.reached_goal or not segment.terminated:
                break
        return trajectory

    def _current_lane(self, frame: Frame):
        """The lane the ego is on: the one of the macro action being executed that contains it
        (where junction-internal lanes overlap, a fresh guess could pick another connection's),
        else the map's best guess."""
        if self.executor is not None and self.executor.maneuver is not None:
            lanes = list(self.executor.maneuver.lanes) + list(self.executor.macro.committed_lanes())
            xy = frame.ego.position
            best, best_d = None, np.inf
            for lane in dict.fromkeys(lanes):
                if lane.contains(xy, margin=0.3):
                    s, d = lane.local_coordinates(xy)
                    dh = abs(wrap_angle_from_minus_pi(lane.heading_at(min(max(s, 0.0), lane.length))
                                                      - frame.ego.heading))
                    # the nearest centre line: half way through a lane change the ego is on the
                    # new lane (taking the old one made the replan steer back into it)
                    if dh < np.pi / 3 and abs(d) < best_d - 1e-6:
                        best, best_d = lane, abs(d)
            if best is not None:
                return best
        return self.road_map.best_lane_at(frame.ego.position, frame.ego.heading)

    def _committed_connection(self):
        """The junction link the ego is entering: the one of the Exit being executed once its
        give-way has let it go (the turn has begun) or committed it (too close to stop, or over
        the line). Replanning then keeps to that link."""
        ex = self.executor
        if ex is None or ex.done or ex.maneuver is None or ex.macro.kind is not MacroKind.EXIT:
            return None
        m = ex.maneuver
        if m.yields:
            return ex.macro.connection if ex.committed else None
        return ex.macro.connection if m.connection is ex.macro.connection else None

    def _resumable(self):
        """(macro action key, progress) of a lane change under way: chosen again, it carries on
        along its path. Rebuilt from a car already half way across and angled, a lane change
        starts with a path along the lane, so the car first steers back, then crosses again."""
        ex = self.executor
        if ex is None or ex.macro.kind not in (MacroKind.CHANGE_LEFT, MacroKind.CHANGE_RIGHT):
            return None
        progress = ex.progress
        return None if progress is None else (ex.macro.key, progress)

    def _start_execution(self, frame: Frame, prediction: Prediction, lane=None, resume=None) -> None:
        context = self._context(prediction).with_others(prediction.execution(self.params.agent.execution_min_weight))
        context.give_way_policy = prediction.give_way_policy
        previous = self.executor
        self.executor = None
        candidates = list(self.plan)
        if resume is not None and candidates and candidates[0].key == resume[0] and previous is not None:
            previous.set_context(context)
            self.executor = previous
            self.plan = tuple(self.plan[1:])
            self._execution_context = context
            return
        if not candidates:
            # Nothing evaluated better than the limits: fall back to any applicable action,
            # preferring to keep going on the current lane.
            candidates = applicable_macro_actions(frame.ego, context, lane=lane, goal=self.goal)
        self._execution_context = context
        for action in candidates[:1] or candidates:
            try:
                self.executor = MacroActionExecutor(action, frame.ego, context, self.params.control)
                self.plan = tuple(self.plan[1:]) if self.plan and self.plan[0] is action else self.plan
                return
            except ManeuverNotApplicable:
                continue

    def _add_newly_seen(self, frame: Frame) -> None:
        """Vehicles that came into view since the last planning step get a constant-velocity
        prediction for the rest of the execution, so that a give-way holds for them and distance
        is kept to them before the next replan (it would otherwise commit into the junction in
        front of a priority vehicle it has not planned with)."""
        context = getattr(self, "_execution_context", None)
        if context is None or context.others is None:
            return
        known = set(context.others.ids)
        new = [a for agent_id, a in frame.others.items() if agent_id not in known]
        if not new:
            return
        others = context.others
        dt, steps = others.dt, max(others.steps, 1)
        lanes = [self.road_map.lanes.get(a.lane_id) if a.lane_id else None for a in new]
        lanes = [lane if lane is not None else self.road_map.best_lane_at(a.state.position, a.state.heading)
                 for lane, a in zip(lanes, new)]
        shift = min(max(others.index(frame.time), 0), steps - 1)
        fresh = constant_velocity_prediction([a.agent_id for a in new], [a.state for a in new], lanes, frame.time,
                                             dt, steps - shift)
        # onto the execution grid (t0 = last planning step): before now they stand where they are seen
        head = np.repeat(fresh.xy[:, :1], shift, axis=1)
        xy = np.concatenate([head, fresh.xy], axis=1)
        heading = np.concatenate([np.repeat(fresh.heading[:, :1], shift, axis=1), fresh.heading], axis=1)
        speed = np.concatenate([np.repeat(fresh.speed[:, :1], shift, axis=1), fresh.speed], axis=1)
        if others.count:
            base = others.extended(steps)
            weights = np.concatenate([base.weights if base.weights is not None else np.ones(base.count),
                                      np.ones(len(new))])
            lane_ids = tuple(base.lane_ids or (None,) * base.count) + fresh.lane_ids
            merged = PredictedAgents(base.ids + fresh.ids, base.t0, dt,
                                     np.concatenate([base.xy[:, :steps], xy], axis=0),
                                     np.concatenate([base.heading[:, :steps], heading], axis=0),
                                     np.concatenate([base.speed[:, :steps], speed], axis=0),
                                     np.concatenate([base.length, fresh.length]),
                                     np.concatenate([base.width, fresh.width]), lane_ids, weights)
        else:
            merged = PredictedAgents(fresh.ids, others.t0, dt, xy, heading, speed, fresh.length, fresh.width,
                                     fresh.lane_ids)
        updated = context.with_others(merged)
        updated.give_way_policy = context.give_way_policy
        self._execution_context = updated
        if self.executor is not None:
            self.executor.set_context(updated)

    def _beliefs(self, prediction: Prediction) -> dict:
        out = {}
        for agent_id, result in prediction.recognition.items():
            beliefs = []
            for goal, probability in result.goal_probabilities().items():
                beliefs.append(GoalBelief(name=goal.name, x=float(goal.point[0]), y=float(goal.point[1]),
                                          probability=float(probability), edge_id=getattr(goal, "edge_id", None)
                                          or goal.name or None, is_stopping=goal.is_stopping))
            out[agent_id] = tuple(beliefs)
        return out

    def set_goal(self, goal: Goal) -> None:
        """Change the ego's goal (the rolling goal of a route); used from the next planning step."""
        self.goal = goal

    # -- the EgoAgent contract ------------------------------------------------------------
    def _due(self, time: float) -> bool:
        """Whether a replan period [s] has passed since the last planning step at `time` [s]."""
        return self.last_plan_time is None or time - self.last_plan_time >= self.params.agent.replan_period - 1e-6

    def reads_true_maneuvers(self, time: float) -> bool:
        """Whether the step at `time` [s] may read the observed vehicles' true maneuvers: only a
        planning step of a planner that recognises goals does (the simulated maneuver detector);
        the bridge asks SUMO for them only then."""
        return self.recogniser is not None and (self._due(time) or self.executor is None or self.executor.done)

    def step(self, frame: Frame, dt: float) -> EgoCommand:
        report = None
        due = self._due(frame.time)
        if due or self.executor is None or self.executor.done:
            if not due and self.executor is not None and self.executor.done and self.plan:
                self._continue_plan(frame)
            if self.executor is None or self.executor.done or due:
                report = self.replan(frame)
        if report is None:
            self._add_newly_seen(frame)
        state = frame.ego
        if self.executor is None:
            new = self._brake(state, dt)
            return EgoCommand(new, (), "", "", report, stuck_reason="no applicable macro action")
        seen = np.array([(a.state.x, a.state.y, a.state.heading, a.state.speed, a.state.dims.length)
                         for a in frame.others.values()]).reshape(-1, 5)
        acc, steer = self.executor.control(state, dt, observed=seen)
        x, y, h, v, a = bicycle_step(state.x, state.y, state.heading, state.speed, acc, steer, dt,
                                     state.dims.wheelbase, self.params.control.bicycle)
        new = AgentState(state.time + dt, (x, y), h, v, a, state.dims)
        lanes = self.executor.macro.committed_lanes() + tuple(
            lane for action in self.plan for lane in action.committed_lanes())
        return EgoCommand(new, tuple(dict.fromkeys(lane.id for lane in lanes)), self.executor.macro.name,
                          self.executor.maneuver_name, report)

    def _continue_plan(self, frame: Frame) -> None:
        action = self.plan[0]
        try:
            self.executor = MacroActionExecutor(action, frame.ego, self._execution_context, self.params.control)
            self.plan = self.plan[1:]
        except ManeuverNotApplicable:
            self.executor = None

    def _brake(self, state: AgentState, dt: float) -> AgentState:
        x, y, h, v, a = bicycle_step(state.x, state.y, state.heading, state.speed,
                                     -self.params.control.idm.comfortable_deceleration, 0.0, dt,
                                     state.dims.wheelbase, self.params.control.bicycle)
        return AgentState(state.time + dt, (x, y), h, v, a, state.dims)
