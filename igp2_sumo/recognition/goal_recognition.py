"""Goal recognition by rational inverse planning (paper, Section III-D, Algorithm 1).

For an observed vehicle i with observed states s_1..s_t, every possible current maneuver w
with p(w) > 0 and every goal g:

- r_hat = R(optimal smoothed trajectory from s_1 to g) (A* from the first observed state);
- r_bar = R([s_1..s_t] + optimal continuation from s_t after completing w), smoothing
  applied only after t;
- L(s_1:t | g, w) = exp(beta (r_bar - r_hat)), p(g | s_1:t, w) ~ L p(g);
- p(g | s_1:t) = sum_w p(w) p(g | s_1:t, w), over the maneuvers that leave a feasible goal.

R is `core.reward.reward(...).total` (<= 0). Its elements are integrals, so the observed part
is common to every goal's r_bar and cancels in the posterior. Up to K plans per goal and
maneuver give the predicted trajectories (the part from now on), distributed
p(k) ~ exp(gamma r_k). Infeasible goals (no lane path, no plan) get probability 0; a vehicle
with no feasible goal gets a result that says so.

Occlusion (paper IV-C): gaps in the history are filled with A* from the state before each
gap to the state after it, velocity-smoothed (`fill_gaps`), before recognition runs.

`GoalRecogniser` holds parameters and caches: r_hat per (vehicle, first-state time, goal),
the static goal set per (vehicle, lane), filled gaps per (vehicle, gap).

Work shared between vehicles and planning steps (benchmarks/README.md, "Goal recognition
speed"); each of these can be switched off in RecognitionParams, which gives the plain
algorithm above:
- One A* pass per (vehicle, maneuver) finds the plans to every goal (`multi_goal`).
- Macro-action trajectories are kept across calls by node state (`reuse_expansions`): with no
  leaders to follow (inverse planning), the other vehicles enter them only through give-way
  decisions, which are checked again each time one is used.
- The plans found for a (vehicle, maneuver, goal) are re-evaluated from the new state at the
  next calls; A* runs again when one no longer applies or reaches the goal, the best got more
  costly, a goal is new, the vehicle's speed changed by `replan_speed_change` (the plans'
  ranking depends on the start speed: a vehicle speeding up makes lane changes cheaper than
  keeping its lane) or `replan_interval` has passed (`reuse_plans`); and when the search
  found no plan, or fewer than K because it ran out of budget: those are no answer for a new
  start (a budget-cut search from a few metres on reaches other plans; a give-way that waited
  beyond the horizon may go now). A maneuver hypothesis whose completion ends where an earlier
  one's does (lane-follow and give-way before a junction, lane-follow and turn inside one)
  takes that one's plans when they all start as allowed and that search was not cut by its
  budget with fewer than K plans (then the restricted search finds exactly those).
- Smoothed plans are kept (`reuse_smoothing`): a plan is smoothed piece by piece between the
  junction lines it crosses, and every piece is kept, so a piece that comes back (the same plan
  at the next call, another goal's plan through the same junctions, another vehicle on the
  same roads) is not smoothed again (`PiecewiseSmoother`); when the vehicle keeps to last
  call's smoothed plan, that plan is carried on from where the vehicle is (`reanchor`). Pieces
  also end where a standstill ends (a wait at a line): the departure from the line comes back
  whatever the wait lasted. A piece within 5 cm of a solved one (every relative arc length;
  speed targets and relative times to the key's 0.01 rounding) takes that solve: a vehicle
  creeping in a queue and rounding flips of sub-millimetre noise (`PiecewiseSmoother.near_arc`).
- Goals whose weight cannot matter are not smoothed (`negligible_weight`): a maneuver
  hypothesis' goals are smoothed in the order of their most optimistic weight (open-loop
  time, no jerk or curvature cost), and the rest is left when, together, they could not reach
  p(goal, maneuver) = 1e-3 however they smoothed; they get posterior 0 and no predictions.
- The other vehicles' predictions and the give-way monitors are built once per frame for all
  vehicles (each vehicle's context takes its rows).
"""

from __future__ import annotations

import math
import time
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import Callable, Mapping

import numpy as np

from igp2_sumo.core.goals import Goal, PointGoal
from igp2_sumo.core.observation import Frame, ManeuverKind, ObservedAgent
from igp2_sumo.core.reward import RewardResult, RewardWeights, reward
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.lane import Lane
from igp2_sumo.map.road_map import RoadMap
from igp2_sumo.planlibrary.maneuvers import DrivingContext, ManeuverParams
from igp2_sumo.planlibrary.velocity_smoother import SmootherParams, VelocitySmoother
from igp2_sumo.recognition.astar import (EXPANSION_BUDGET, TIME_BUDGET, AStarParams, Completion, ExpansionCache,
                                         ExpansionMemo, Plan, SearchResult, astar_search, completion, follow_plan,
                                         goal_cache_key, multi_goal_search)
from igp2_sumo.recognition.goal_generation import (GoalGenerationParams, generate_goals, goal_edge_id,
                                                   goal_lane_ids)
from igp2_sumo.recognition.maneuver_detection import (DetectionParams, ManeuverDetector,
                                                      SimulatedManeuverDetector, agent_lane)
from igp2_sumo.recognition.prediction import FrameMonitors, FramePredictions, SharedMonitorContext, others_for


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


# -- results ---------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class PredictedTrajectory:
    """One predicted trajectory to a goal: the plan's macro actions, the trajectory from now on
    (completed maneuver + plan, smoothed), its reward and its probability given the goal."""

    macro_actions: tuple[str, ...]
    trajectory: Trajectory
    reward: float                     # R of the trajectory from now on [s-equivalent]
    reward_elements: dict
    probability: float                # p(trajectory | goal, maneuver), Boltzmann
    smoothing: str = ""               # "converged", "fallback: ...", "off", "reused (...)"


@dataclass(frozen=True, eq=False)
class GoalHypothesis:
    """A goal under one maneuver hypothesis, with everything an explanation needs."""

    goal: Goal
    feasible: bool
    prior: float
    log_likelihood: float             # beta (r_bar - r_hat); -inf when infeasible
    posterior: float                  # p(goal | observations, maneuver)
    r_hat: float | None               # reward of the optimal trajectory from the first state
    r_hat_elements: dict
    r_hat_plan: tuple[str, ...]       # its macro actions
    r_bar: float | None               # reward of observed + optimal continuation
    r_bar_elements: dict
    predictions: tuple[PredictedTrajectory, ...] = ()
    reason: str = ""                  # why infeasible

    @property
    def likelihood(self) -> float:
        return math.exp(self.log_likelihood) if math.isfinite(self.log_likelihood) else 0.0


@dataclass(frozen=True, eq=False)
class ManeuverHypothesis:
    """One possible current maneuver: its probabilities, the completed maneuver and the goals."""

    maneuver: ManeuverKind
    detector_probability: float       # p(maneuver) from the detector
    probability: float                # renormalised over the hypotheses that leave a feasible goal
    completion: Trajectory | None     # the completed maneuver from now (None: not applicable)
    goals: tuple[GoalHypothesis, ...]  # in RecognitionResult.goals order
    feasible: bool
    reason: str = ""


@dataclass(frozen=True)
class RecognitionTimings:
    """Wall time [s] of one recognition call, split by activity, and the same in CPU time."""

    total: float = 0.0
    astar: float = 0.0                # searches and plan re-evaluations, macro-action trajectories included
    smoothing: float = 0.0
    r_hat: float = 0.0                # part of the total spent on (uncached) r_hat
    searches: int = 0
    expansions: int = 0
    smoothings: int = 0               # velocity smoother (IPOPT) runs
    r_hat_cached: int = 0             # goals whose r_hat came from the cache
    total_cpu: float = 0.0            # [s] process time of the call
    astar_cpu: float = 0.0
    smoothing_cpu: float = 0.0
    plans_reused: int = 0             # (maneuver, goal) pairs whose plans were re-evaluated, not searched
    smoothings_reused: int = 0        # smoothed plans taken from the cache or re-anchored


@dataclass(frozen=True, eq=False)
class RecognitionResult:
    """Goal recognition for one vehicle at one time."""

    agent_id: str
    time: float
    goals: tuple[Goal, ...]
    probabilities: tuple[float, ...]  # p(goal | observations), combined over maneuvers
    feasible_goals: tuple[bool, ...]
    maneuvers: tuple[ManeuverHypothesis, ...]
    feasible: bool                    # False: no goal is feasible under any maneuver
    message: str = ""
    timings: RecognitionTimings = field(default_factory=RecognitionTimings)

    def goal_probabilities(self) -> dict[Goal, float]:
        return dict(zip(self.goals, self.probabilities))

    def most_probable_goal(self) -> Goal | None:
        if not self.feasible or not self.goals:
            return None
        return self.goals[int(np.argmax(self.probabilities))]

    def probability_of(self, name: str) -> float:
        """p(goal) of the goal called `name` (0 when there is none)."""
        return float(sum(p for g, p in zip(self.goals, self.probabilities) if g.name == name))

    def hypotheses(self) -> list[tuple[float, ManeuverKind, Goal, Trajectory]]:
        """Every (joint probability, maneuver, goal, predicted trajectory) with p > 0; the
        probabilities sum to 1 (empty when no goal is feasible)."""
        out = []
        for m in self.maneuvers:
            if not m.feasible or m.probability <= 0:
                continue
            for g in m.goals:
                if g.posterior <= 0:
                    continue
                for k in g.predictions:
                    w = m.probability * g.posterior * k.probability
                    if w > 0:
                        out.append((w, m.maneuver, g.goal, k.trajectory))
        return out

    def top_predictions(self, gi: int, n: int = 2) -> list:
        """The n most probable (joint weight, prediction) to goal gi over all maneuver hypotheses.

        The weight is p(maneuver) p(goal | maneuver) p(trajectory | goal, maneuver); predictions of
        different maneuver hypotheses that end at the same place and time are one trajectory, their
        weights added (what explanations and the GUI draw)."""
        found: dict = {}
        for m in self.maneuvers:
            if not m.feasible or m.probability <= 0 or gi >= len(m.goals):
                continue
            g = m.goals[gi]
            for k in g.predictions:
                w = m.probability * g.posterior * k.probability
                traj = k.trajectory
                if w <= 0 or len(traj) == 0:
                    continue
                key = (len(traj), round(float(traj.x[-1]), 1), round(float(traj.y[-1]), 1),
                       round(float(traj.t[-1]), 1))
                found[key] = (found[key][0] + w if key in found else w, k)
        return sorted(found.values(), key=lambda item: -item[0])[:n]

    def map_prediction(self) -> tuple[Goal, Trajectory] | None:
        """The most probable goal and its most probable trajectory (IGP2-MAP), or None."""
        h = self.map_hypothesis()
        return None if h is None else (h[2], h[3])

    def map_hypothesis(self) -> tuple[float, ManeuverKind, Goal, Trajectory] | None:
        """(p(goal), maneuver, goal, trajectory): the most probable goal, its most probable
        maneuver hypothesis and that hypothesis' most probable trajectory; None if infeasible."""
        goal = self.most_probable_goal()
        if goal is None:
            return None
        gi = self.goals.index(goal)
        best = None
        for m in self.maneuvers:
            if not m.feasible:
                continue
            g = m.goals[gi]
            weight = m.probability * g.posterior
            if g.predictions and (best is None or weight > best[0]):
                best = (weight, m, g)
        if best is None:
            return None
        _, m, g = best
        k = max(g.predictions, key=lambda p: p.probability)
        return self.probabilities[gi], m.maneuver, goal, k.trajectory

    def sample(self, rng: np.random.Generator) -> tuple[ManeuverKind, Goal, Trajectory] | None:
        """Sample a maneuver, then a goal given it, then a trajectory given both (paper, MCTS)."""
        ms = [m for m in self.maneuvers if m.feasible and m.probability > 0]
        if not ms:
            return None
        m = ms[_choice(rng, [x.probability for x in ms])]
        gs = [g for g in m.goals if g.posterior > 0 and g.predictions]
        g = gs[_choice(rng, [x.posterior for x in gs])]
        k = g.predictions[_choice(rng, [x.probability for x in g.predictions])]
        return m.maneuver, g.goal, k.trajectory

    def explain(self) -> str:
        """A few lines saying what the vehicle is believed to do and why."""
        if not self.feasible:
            return self.message
        lines = [f"{self.agent_id} at t={self.time:.1f}s: " + ", ".join(
            f"{g.name} {p:.2f}" for g, p in sorted(zip(self.goals, self.probabilities), key=lambda x: -x[1]))]
        for m in self.maneuvers:
            if not m.feasible:
                continue
            parts = []
            for g in m.goals:
                if g.feasible and math.isfinite(g.log_likelihood):
                    parts.append(f"{g.goal.name}: r_bar-r_hat={g.log_likelihood:+.2f} p={g.posterior:.2f}")
                elif g.feasible:
                    parts.append(f"{g.goal.name}: negligible")
            lines.append(f"  if {m.maneuver.value} (p={m.probability:.2f}): " + "; ".join(parts))
        return "\n".join(lines)


def _choice(rng: np.random.Generator, weights) -> int:
    w = np.asarray(weights, dtype=float)
    w = w / w.sum()
    return int(rng.choice(len(w), p=w))


# -- smoothing ---------------------------------------------------------------------------------
class _Clock:
    """Wall and CPU time of one call by activity; sections may nest (the outer one counts)."""

    __slots__ = ("astar", "smoothing", "astar_cpu", "smoothing_cpu", "searches", "expansions", "smoothings",
                 "plans_reused", "smoothings_reused", "_open")

    def __init__(self):
        self.astar = self.smoothing = self.astar_cpu = self.smoothing_cpu = 0.0
        self.searches = self.expansions = self.smoothings = self.plans_reused = self.smoothings_reused = 0
        self._open = None

    def start(self, what: str):
        if self._open is not None:
            return None
        self._open = what
        return (what, time.perf_counter(), time.process_time())

    def stop(self, token) -> None:
        if token is None:
            return
        what, wall, cpu = token
        self._open = None
        setattr(self, what, getattr(self, what) + time.perf_counter() - wall)
        setattr(self, what + "_cpu", getattr(self, what + "_cpu") + time.process_time() - cpu)


def _smooth(smoother: VelocitySmoother | None, traj: Trajectory, from_index: int, clock: _Clock | None,
            tail_margin: float = 2.0) -> tuple[Trajectory, str]:
    """Velocity-smooth `traj` from `from_index` on.

    A plan usually ends in a long stretch at one constant target speed (the road to a goal at
    the end of the visible road). Smoothing cannot change that stretch (the speeds there are
    already at kappa and steady), so only the part up to `tail_margin` [s] after the last speed
    change is smoothed and the constant tail is re-attached, shifted to the new arrival time.
    This keeps the IPOPT problem short (it is most of the cost of goal recognition)."""
    anchor = max(from_index - 1, 0)
    if smoother is None or len(traj) - anchor < 2:
        return traj, "off"
    token = clock.start("smoothing") if clock is not None else None
    v = traj.speed
    changing = np.flatnonzero(np.abs(v[anchor:] - v[-1]) > 0.05)
    last_change = anchor + (int(changing[-1]) + 1 if len(changing) else 0)
    cut = int(np.searchsorted(traj.t, traj.t[min(last_change, len(traj) - 1)] + tail_margin))
    if v[-1] < 0.5 or cut >= len(traj) - 2 or cut - anchor < 2:
        out, res = smoother.smooth_trajectory(traj, from_index=from_index)
    else:
        head, res = smoother.smooth_trajectory(traj._subset(slice(0, cut + 1)), from_index=from_index)
        tail = traj._subset(slice(cut + 1, len(traj))).shifted(float(head.t[-1] - traj.t[cut]))
        out = head.concat(tail)
    if clock is not None:
        clock.stop(token)
        if res.n_solves > 0 or res.fallback:
            clock.smoothings += 1         # a plan that only stands needs no IPOPT run
    return out, ("converged" if res.converged and not res.fallback else f"fallback: {res.message}")


def smoothing_decay(params: SmootherParams) -> tuple[float, float]:
    """(r, dt): how the smoother lets a small speed offset at the start die out. Away from its
    constraints, argmin sum (v - kappa)^2 + lambda sum (dv)^2 with v_0 fixed answers an offset
    at the start with an offset shrinking by r = the root in (0, 1) of
    lambda r^2 - (1 + 2 lambda) r + lambda = 0 per time step dt."""
    lam = params.lambda_step
    if lam <= 0:
        return 0.0, params.dt
    b = 1.0 + 2.0 * lam
    return (b - math.sqrt(b * b - 4.0 * lam * lam)) / (2.0 * lam), params.dt


class PiecewiseSmoother:
    """Velocity smoothing of a plan piece by piece, each piece kept for reuse.

    The smoother solves rolling windows and keeps the first part of each; here the parts kept
    end where the plan's give-way and stop maneuvers end (at junction lines and stopping points,
    where the targets set the speed: the turn speed or standstill). Each piece is solved with
    the targets of the next `lookahead` [m] (further when a target ahead needs braking before
    the piece ends), from the speed the previous piece ended with. A piece is identified by its
    samples relative to its start (to 1 cm, 0.01 m/s, 0.01 s) and its start speed rounded to
    `speed_step` [m/s] (the first piece: `first_speed_step`); the rounding offset is let die
    out as the smoother would (`smoothing_decay`). Every piece after the first starts at a
    junction line, a fixed place on the map, at a speed the targets set: the same pieces come
    back for the same plan at the next planning steps, for the plans to other goals that share
    them and for other vehicles on the same roads; mostly only the first piece (from the
    vehicle's current state) is new. A piece whose key misses but whose rounded relative arc
    lengths are within `near_arc` [m] of a solved piece's, and whose rounded speed targets and
    relative times are within `near_value` (one rounding step), with the same start-speed key,
    end flag and number of samples, takes that solve (a vehicle creeping a few cm in a queue;
    noise flipping a rounding). Only real solves are candidates, so matches do not chain."""

    def __init__(self, smoother: VelocitySmoother, lookahead: float = 15.0, speed_step: float = 0.5,
                 first_speed_step: float = 0.01, size: int = 6000, near_arc: float = 0.05,
                 near_value: float = 0.011):
        self.smoother = smoother
        self.lookahead = lookahead
        self.speed_step = speed_step
        self.first_speed_step = first_speed_step
        self.memo = _LRU(size)
        self.decay = smoothing_decay(smoother.params)
        # a piece within near_arc [m] of a solved one in every relative arc length, and within
        # near_value (one rounding step: 0.01 m/s, 0.01 s) in every speed target and relative
        # time, with the same start speed key, is taken from that solve (0: exact keys only)
        self.near_arc = near_arc
        self.near_value = near_value
        self._solved: dict = {}           # (v key, last, samples) -> [(key, arc, speeds, times)] of real solves

    def clear(self) -> None:
        self.memo.clear()
        self._solved.clear()

    def _near(self, shape, arc: np.ndarray, speeds: np.ndarray, times: np.ndarray):
        """A solved piece's memo entry close to this one (see `near_arc`), else None. Only
        pieces that were solved are candidates, so near matches do not chain into a drift."""
        found = self._solved.get(shape)
        if not found:
            return None
        alive = []
        hit = None
        for entry in found:
            value = self.memo.get(entry[0])
            if value is None:
                continue                  # evicted from the memo
            alive.append(entry)
            if (hit is None and np.max(np.abs(entry[1] - arc)) <= self.near_arc
                    and (len(speeds) == 0 or np.max(np.abs(entry[2] - speeds)) <= self.near_value)
                    and np.max(np.abs(entry[3] - times)) <= self.near_value):
                hit = value
        found[:] = alive
        return hit

    def _piece_end(self, arc: np.ndarray, kappa2: np.ndarray, cut: int, a_max: float) -> int:
        """Last sample a piece ending at `cut` is solved with: `lookahead` [m] beyond it, and
        further if a target ahead cannot be met braking at a_max from the target at `cut`."""
        n = len(arc)
        end = int(min(n - 1, np.searchsorted(arc, arc[cut] + self.lookahead)))
        ahead = kappa2[cut + 1:] + 2.0 * a_max * (arc[cut + 1:] - arc[cut])
        if len(ahead):
            j = int(np.argmin(ahead))
            if ahead[j] < kappa2[cut] - 1e-6:
                end = max(end, int(min(n - 1, np.searchsorted(arc, arc[cut + 1 + j] + self.lookahead))))
        return max(end, cut)

    def _standstills(self, traj: Trajectory, arc: np.ndarray) -> np.ndarray:
        """Per sample: whether the plan stands there (as the smoother sees a stop: a target
        speed at or below its stop speed, or a sample at the position of the next one, later)."""
        p = self.smoother.params
        still = np.asarray(traj.speed) <= p.stop_speed
        step = (np.diff(arc) <= p.same_point_tol) & (np.diff(traj.t) > 1e-9)
        still[:-1] |= step
        still[1:] |= step
        return still

    def _stop_ends(self, traj: Trajectory, arc: np.ndarray) -> list[int]:
        """Sample indices where a standstill (a wait at a line, a stop) ends and the plan
        drives on. The smoother solves the driving before and after a stop separately (a
        stop splits its segments), so ending a piece there changes nothing in the result; but
        the piece that ends standing needs no look-ahead, and the piece that departs starts
        at a fixed place at rest whatever the wait lasted, so it comes back from the memo."""
        still = self._standstills(traj, arc)
        return [int(j) for j in np.flatnonzero(still[:-1] & ~still[1:])]

    def smooth(self, traj: Trajectory, bounds, clock: _Clock | None = None) -> tuple[Trajectory, str]:
        """`traj` smoothed from its second sample on (the first is the vehicle's state); `bounds`
        are the sample indices where pieces end (`Plan.boundaries`); pieces also end where a
        standstill ends (`_stop_ends`)."""
        n = len(traj)
        if n < 2:
            return traj, "off"
        token = clock.start("smoothing") if clock is not None else None
        arc = traj.arc_length
        stops = self._stop_ends(traj, arc)
        standing = set(stops)
        cuts = [b for b in sorted(set(int(b) for b in bounds) | standing) if 0 < b < n - 1] + [n - 1]
        t_out = np.array(traj.t, dtype=float)
        v_out = np.array(traj.speed, dtype=float)
        a_out = np.array(traj.acceleration, dtype=float)
        r, step = self.decay
        fallback = ""
        start = 0
        kappa2 = np.square(np.asarray(traj.speed, dtype=float))
        a_max = self.smoother.params.a_max
        for cut in cuts:
            if cut == n - 1 or cut in standing:
                end = cut                 # the plan's end, or standing still: nothing ahead matters
            else:
                end = self._piece_end(arc, kappa2, cut, a_max)
            v0 = float(v_out[start])
            # the first piece starts at the vehicle's own speed (to 0.01 m/s: a creeping vehicle
            # repeats it), later ones at a coarser rounded one
            step_ = self.first_speed_step if start == 0 else self.speed_step
            v_key = round(v0 / step_) * step_
            piece = slice(start, end + 1)
            t_rel = traj.t[piece] - traj.t[start]
            r_arc = np.round(arc[piece] - arc[start], 2)
            r_speed = np.round(traj.speed[start + 1:end + 1], 2)
            r_t = np.round(t_rel, 2)
            key = (round(v_key, 6), cut == n - 1, r_arc.tobytes(), r_speed.tobytes(), r_t.tobytes())
            hit = self.memo.get(key)
            shape = (key[0], key[1], len(r_arc))
            if hit is None and self.near_arc > 0:
                hit = self._near(shape, r_arc, r_speed, r_t)
                if hit is not None:
                    self.memo.put(key, hit)   # an alias: the next exact lookup finds it
            elif hit is not None:
                self.memo.move_to_end(key)
            if hit is None:
                speeds = np.array(traj.speed[piece], dtype=float)
                speeds[0] = v_key
                sub = Trajectory(t_rel, traj.x[piece], traj.y[piece], traj.heading[piece], speeds,
                                 traj.acceleration[piece], traj.dims)
                smoothed, status = _smooth(self.smoother, sub, 1, clock)
                hit = (np.array(smoothed.t), np.array(smoothed.speed), np.array(smoothed.acceleration), status)
                self.memo.put(key, hit)
                if self.near_arc > 0:
                    self._solved.setdefault(shape, []).append((key, r_arc, r_speed, r_t))
            else:
                if clock is not None:
                    clock.smoothings_reused += 1
            ht, hv, ha, status = hit
            if status != "converged" and not fallback:
                fallback = status
            m = cut - start
            rel = ht[1:m + 1]
            offset = (v0 - v_key) * np.power(r, rel / step) if r > 0 else 0.0
            keep = slice(start + 1, cut + 1)
            v_out[keep] = np.maximum(np.minimum(hv[1:m + 1] + offset, np.maximum(traj.speed[keep], hv[1:m + 1])), 0.0)
            t_out[keep] = t_out[start] + rel
            a_out[keep] = ha[1:m + 1]
            start = cut
        if clock is not None:
            clock.stop(token)
        out = Trajectory(t_out, traj.x, traj.y, traj.heading, v_out, a_out, traj.dims)
        return out, fallback or "converged"


def _arc_at(points: np.ndarray, arc: np.ndarray, xy: np.ndarray) -> tuple[float, float]:
    """(arc length [m] along a sampled path of the point nearest to xy, its distance [m])."""
    d = np.hypot(points[:, 0] - xy[0], points[:, 1] - xy[1])
    k = int(np.argmin(d))
    best = (float(arc[k]), float(d[k]))
    for j in (k - 1, k):
        if j < 0 or j + 1 >= len(points):
            continue
        seg = points[j + 1] - points[j]
        length2 = float(seg @ seg)
        if length2 < 1e-12:
            continue
        u = min(max(float((xy - points[j]) @ seg) / length2, 0.0), 1.0)
        foot = points[j] + u * seg
        dist = float(np.hypot(*(xy - foot)))
        if dist < best[1]:
            best = (float(arc[j] + u * (arc[j + 1] - arc[j])), dist)
    return best


def reanchor(new: Trajectory, previous: Trajectory, smoothed: Trajectory, decay: tuple[float, float],
             max_acceleration: float, start_tolerance: float = 1.5, speed_tolerance: float = 0.05,
             path_tolerance: float = 0.3, time_tolerance: float = 0.25, changed_length: float = 15.0
             ) -> tuple[Trajectory, Trajectory] | None:
    """Last call's smoothed plan carried over to the same plan from a new start, or None.

    `previous` is last call's open-loop trajectory of the plan and `smoothed` its smoothed
    version (same samples, new speeds and times); `new` is the plan's open-loop trajectory from
    the new start. When `new` follows `previous` (same path; the same open-loop speeds and the
    same time still to go after the first `changed_length` [m]) and the vehicle's speed is
    within `start_tolerance` [m/s] of what the smoothed plan predicted for where it is now,
    smoothing `new` gives last call's profile again, but for the start offset, which the
    smoother lets die out geometrically (`smoothing_decay`) as long as its acceleration limit
    does not bind. The result is that profile (never above `new`'s speeds, its targets) with
    the offset added, then last call's smoothed samples once the offset is gone. None when the
    plan changed (other path, another first maneuver, a wait that moved), the vehicle is off
    the predicted speed or the limit would bind. Returns (smoothed plan, its open-loop
    counterpart: the same samples with the open-loop speeds and times, to carry it on)."""
    n = len(new)
    if n < 3 or len(previous) < 3 or len(smoothed) != len(previous):
        return None
    arc_n = new.arc_length
    arc_p = previous.arc_length
    if arc_n[-1] < 5.0:
        return None
    # Align the two paths past the start (where the new plan may still be blending in).
    probe = int(min(np.searchsorted(arc_n, min(changed_length, 0.5 * arc_n[-1])), n - 1))
    pts_p = np.column_stack([previous.x, previous.y])
    arc_probe, dist = _arc_at(pts_p, arc_p, np.array([new.x[probe], new.y[probe]]))
    if dist > path_tolerance:
        return None
    delta = arc_probe - float(arc_n[probe])
    q = arc_n + delta
    if delta < -path_tolerance or abs(q[-1] - arc_p[-1]) > 1.5:
        return None
    inside = q <= arc_p[-1]
    tail = np.flatnonzero(inside & (np.arange(n) >= probe))
    if len(tail) < 2:
        return None
    qi = q[tail]
    if np.max(np.hypot(np.interp(qi, arc_p, previous.x) - new.x[tail],
                       np.interp(qi, arc_p, previous.y) - new.y[tail])) > path_tolerance:
        return None
    # The open-loop speeds agree from m0 on, which must be near the start.
    idx_inside = np.flatnonzero(inside)
    v_prev = np.interp(q[inside], arc_p, previous.speed)
    differ = np.flatnonzero(np.abs(new.speed[inside] - v_prev) > speed_tolerance)
    if not len(differ):
        m0 = int(idx_inside[0])
    elif differ[-1] + 1 < len(idx_inside):
        m0 = int(idx_inside[int(differ[-1]) + 1])
    else:
        return None
    if m0 >= n - 1 or arc_n[m0] > changed_length:
        return None
    # ... and so does the time still to go (a wait ahead that moved would show here).
    t_prev_m0 = float(np.interp(q[m0], arc_p, previous.t))
    if abs((new.t[-1] - new.t[m0]) - (previous.t[-1] - t_prev_m0)) > time_tolerance:
        return None
    # Last call's smoothed speeds where the new samples are, plus the decaying start offset.
    c = np.interp(np.minimum(q, arc_p[-1]), arc_p, smoothed.speed)
    offset = float(new.speed[0] - c[0])
    if abs(offset) > start_tolerance:
        return None
    r, step = decay
    v = c.copy()
    t_rel = np.array(new.t - new.t[0])
    for _ in range(2):                    # times depend on the speeds: one fixed-point refinement
        v = np.minimum(new.speed, c + offset * np.power(r, t_rel / step))
        v[0] = new.speed[0]
        vm = np.maximum(0.5 * (v[:-1] + v[1:]), 1e-3)
        t_rel = np.concatenate([[0.0], np.cumsum(np.diff(arc_n) / vm)])
    faded = np.flatnonzero((np.abs(offset) * np.power(r, t_rel / step) < 0.01) & (np.arange(n) >= max(m0, 1)))
    if not len(faded):
        return None
    join = int(faded[0])
    if join >= n - 1 or np.any(np.diff(arc_n[:join + 1]) < 1e-6):
        return None                       # a stop or a wait in the part that changed: smooth it properly
    t_head = new.t[0] + t_rel[:join + 1]
    if np.max(np.abs(np.diff(v[:join + 1]) / np.maximum(np.diff(t_head), 1e-6))) > 0.9 * max_acceleration:
        return None                       # the acceleration limit would bind: the offset would not die out so
    free = c[1:join + 1] + offset * np.power(r, t_rel[1:join + 1] / step)
    if np.any(new.speed[1:join + 1] < free - 1e-6):
        return None                       # the new targets bind (a ramp from another start speed)
    # Tail: last call's smoothed samples from the one at `join` on, shifted to continue in time.
    k = int(np.searchsorted(arc_p, q[join] - 1e-6))
    if k >= len(previous) - 1:
        return None
    ds_join = float(np.hypot(smoothed.x[k] - new.x[join - 1], smoothed.y[k] - new.y[join - 1]))
    v_join = max(0.5 * (v[join - 1] + float(smoothed.speed[k])), 1e-3)
    shift = t_head[join - 1] + ds_join / v_join - float(smoothed.t[k])
    t = np.concatenate([t_head[:join], smoothed.t[k:] + shift])
    if np.any(np.diff(t) < -1e-9):
        return None
    speed = np.concatenate([v[:join], smoothed.speed[k:]])
    head_acc = _time_derivative(v[:join + 1], t_head)[:join]
    head_acc[0] = new.acceleration[0]
    acc = np.concatenate([head_acc, smoothed.acceleration[k:]])
    x = np.concatenate([new.x[:join], smoothed.x[k:]])
    y = np.concatenate([new.y[:join], smoothed.y[k:]])
    heading = np.concatenate([new.heading[:join], smoothed.heading[k:]])
    out = Trajectory(t, x, y, heading, speed, acc, new.dims)
    t_open = np.concatenate([new.t[:join], previous.t[k:] + (float(new.t[join]) - float(previous.t[k]))])
    if np.any(np.diff(t_open) < -1e-9):
        return None
    open_loop = Trajectory(t_open, x, y, heading, np.concatenate([new.speed[:join], previous.speed[k:]]),
                           np.concatenate([new.acceleration[:join], previous.acceleration[k:]]), new.dims)
    return out, open_loop


def _time_derivative(values: np.ndarray, times: np.ndarray) -> np.ndarray:
    out = np.zeros_like(values)
    if len(values) < 2:
        return out
    dt = np.diff(times)
    seg = np.where(dt > 1e-9, np.diff(values) / np.where(dt > 1e-9, dt, 1.0), 0.0)
    out[0], out[-1] = seg[0], seg[-1]
    if len(values) > 2:
        out[1:-1] = 0.5 * (seg[:-1] + seg[1:])
    return out


# -- occlusion ---------------------------------------------------------------------------------
def _retime(traj: Trajectory, t0: float, t1: float) -> Trajectory:
    """The same path with times mapped linearly onto [t0, t1] (speeds and accelerations scaled)."""
    span = traj.end_time - traj.start_time
    if span <= 1e-9 or t1 <= t0:
        return traj
    c = (t1 - t0) / span
    t = t0 + (traj.t - traj.start_time) * c
    return Trajectory(t, traj.x, traj.y, traj.heading, traj.speed / c, traj.acceleration / (c * c), traj.dims)


def _interpolate(a: AgentState, b: AgentState, dt: float = 0.1) -> Trajectory:
    n = max(2, int(math.ceil((b.time - a.time) / dt)) + 1)
    w = np.linspace(0.0, 1.0, n)
    dh = (b.heading - a.heading + math.pi) % (2 * math.pi) - math.pi
    return Trajectory(a.time + w * (b.time - a.time), a.x + w * (b.x - a.x), a.y + w * (b.y - a.y),
                      a.heading + w * dh, a.speed + w * (b.speed - a.speed), np.full(n, (b.speed - a.speed)
                                                                              / max(b.time - a.time, 1e-6)),
                      a.dims)


def fill_gaps(history_trajectory: Trajectory, gaps, context: DrivingContext,
              smoother: VelocitySmoother | None = None, params: AStarParams = AStarParams(plans=1),
              goal_radius: float = 1.5, clock: _Clock | None = None) -> Trajectory:
    """The history with each gap filled (paper IV-C): A* from the state before the gap to a
    goal at the state after it, velocity-smoothed and re-timed to fit the gap exactly. A gap
    no plan bridges is filled by linear interpolation. `gaps` are history indices whose sample
    does not follow the previous one in time."""
    traj = history_trajectory
    if not gaps:
        return traj
    road_map = context.road_map
    smoother = smoother if smoother is not None else VelocitySmoother(SmootherParams())
    pieces = []
    prev = 0
    for i in sorted(int(g) for g in gaps if 0 < int(g) < len(traj)):
        before = traj._subset(slice(prev, i))
        a, b = traj.state(i - 1), traj.state(i)
        filled = None
        lane = road_map.best_lane_at(a.position, a.heading)
        if lane is not None:
            start = completion(ManeuverKind.LANE_FOLLOW, a, lane, context)
            goal = PointGoal(point=b.position, name="re-appearance", radius=goal_radius)
            token = clock.start("astar") if clock is not None else None
            result = astar_search(start, goal, context, params)
            if clock is not None:
                clock.stop(token)
                clock.searches += 1
            if result.plans:
                plan_traj, _ = _smooth(smoother, result.plans[0].trajectory, 1, clock)
                filled = _retime(plan_traj, a.time, b.time)
        if filled is None:
            filled = _interpolate(a, b)
        filled = filled.slice(None, b.time - 1e-6)
        pieces.append(before.concat(filled) if len(filled) else before)
        prev = i
    pieces.append(traj._subset(slice(prev, len(traj))))
    out = pieces[0]
    for piece in pieces[1:]:
        out = out.concat(piece)
    return out


# -- the recogniser ----------------------------------------------------------------------------
ContextFactory = Callable[[ObservedAgent, Frame, float, int], DrivingContext]


@dataclass(frozen=True, eq=False)
class _Optimum:
    """Cached r_hat of one goal."""

    feasible: bool
    reward: RewardResult | None
    plan: tuple[str, ...]
    reason: str = ""


class _LRU(OrderedDict):
    def __init__(self, size: int):
        super().__init__()
        self.size = size

    def touch(self, key):
        if key in self:
            self.move_to_end(key)

    def put(self, key, value):
        self[key] = value
        self.move_to_end(key)
        while len(self) > self.size:
            self.popitem(last=False)

    def get_or_create(self, key, factory):
        found = self.get(key)
        if found is None:
            found = factory()
            self.put(key, found)
        else:
            self.move_to_end(key)
        return found


@dataclass(eq=False)
class _GoalPlans:
    """The plans kept for one (vehicle, maneuver, goal) between calls."""

    keys: tuple                 # each plan's macro-action keys, cheapest first; () when none was found
    cost: float                 # [s] cost of the best plan when last evaluated
    searched_at: float          # [s] time of the last search
    message: str = ""           # why there is no plan
    evaluated_at: float = 0.0   # [s] time of the last evaluation (search or re-evaluation)
    lane: str | None = None     # the vehicle's lane at the last search
    speed: float = math.nan     # [m/s] the vehicle's speed at the last search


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
        self._r_hat: dict[str, dict] = _LRU(n)         # agent -> {(first time, goal key): _Optimum}
        self._goals: dict[str, tuple] = _LRU(n)         # agent -> (lane id, goals)
        self._edges: dict[str, list] = _LRU(n)          # agent -> edges seen, in order
        self._filled: dict[str, dict] = _LRU(n)         # agent -> {gap key: filled history}
        self._routes: dict[tuple, bool] = {}            # (lane id, goal lane ids) -> reachable
        self._plans: dict[str, dict] = _LRU(n)          # agent -> {(maneuver, goal key): _GoalPlans}
        self.pieces = (PiecewiseSmoother(self.smoother) if self.smoother is not None and self.params.reuse_smoothing
                       else None)                       # smoothed plan pieces, kept across calls
        self._smoothed: dict[str, dict] = _LRU(n)       # agent -> {(maneuver, goal, plan keys): (open loop,
                                                        #          smoothed, the input it was smoothed for)}
        self._memos: dict = {}                          # ManeuverParams -> ExpansionMemo
        self._frame: tuple | None = None                # (frame, t0, dt, steps, FramePredictions, FrameMonitors)

    # -- caches ------------------------------------------------------------------------------
    def _caches(self):
        return (self._r_hat, self._goals, self._edges, self._filled, self._plans, self._smoothed)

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

    def _reachable(self, lane: Lane | None, goal: Goal) -> bool:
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
        started = time.perf_counter()
        started_cpu = time.process_time()
        clock = _Clock()
        p = self.params
        now = agent.state.time
        dt = p.prediction_dt

        def make_context(t0: float, ahead_of) -> DrivingContext:
            steps = int(math.ceil((now - t0 + p.prediction_horizon) / dt)) + 1
            if context_factory is not None:
                return context_factory(agent, frame, t0, steps)
            return self.default_context(agent, frame, t0, steps, signals, ahead_of)

        lane = agent_lane(agent, self.road_map)
        context = make_context(now, (agent.state, lane) if lane is not None else None)
        history = agent.history.trajectory() if len(agent.history) else Trajectory.from_states([agent.state])
        if agent.gaps:
            history = self._filled_history(agent, history, context, clock)
        observed = history.slice(None, now)
        first = observed.initial_state

        goals = list(goals) if goals is not None else self.goals_for(agent, lane, frame)
        if lane is None or not goals:
            return self._infeasible(agent, goals, "no lane" if lane is None else "no goals", clock, started,
                                    started_cpu)
        priors = self._prior(goals, prior)
        reachable = [self._reachable(lane, g) for g in goals]
        carried = (self._smoothed.get(agent.agent_id) or {}, {})    # last call's smoothed plans, this call's
        self._smoothed.put(agent.agent_id, carried[1])

        # r_hat: optimal reward from the first observed state, cached.
        r_hat_started = time.perf_counter()
        per_agent = self._r_hat.get_or_create(agent.agent_id, dict)
        first_key = round(first.time, 3)
        missing = [i for i, g in enumerate(goals) if reachable[i] and (first_key, g.key()) not in per_agent]
        cached_before = sum(1 for i, g in enumerate(goals) if reachable[i]) - len(missing)
        if missing:
            # The search from the first state keeps its context and expansions: goals that
            # appear later (a stopping goal) are planned in the same world as the others.
            search = per_agent.get((first_key, "search"))
            if search is None:
                first_lane = (self.road_map.best_lane_at(first.position, first.heading)
                              if first.time < now - 1e-9 else lane)
                first_context = (make_context(first.time, (first, first_lane) if first_lane else None)
                                 if first.time < now - 1e-9 else context)
                start = (completion(ManeuverKind.LANE_FOLLOW, first, first_lane, first_context)
                         if first_lane else None)
                search = (start, first_context, ExpansionCache(memo=self.memo(first_context.params)))
                per_agent[(first_key, "search")] = search
            start, first_context, cache = search
            expanded = cache.expansions
            if start is None:
                results = [None] * len(missing)
            else:
                results = self._search(start, [goals[i] for i in missing], first_context, cache, clock, plans=1)
            for i, result in zip(missing, results):
                per_agent[(first_key, goals[i].key())] = self._optimum(goals[i], result, clock, carried)
            clock.expansions += cache.expansions - expanded
        r_hat_time = time.perf_counter() - r_hat_started if missing else 0.0
        optima = [per_agent.get((first_key, g.key())) if reachable[i] else None for i, g in enumerate(goals)]

        # Maneuver hypotheses.
        detected = self.detector.probabilities(agent, context)
        hypotheses = []
        cache = ExpansionCache(memo=self.memo(context.params))
        memo: dict = {}
        shared: list = []                 # (maneuver, completion, plans) of the hypotheses done
        kept = self._plans.get_or_create(agent.agent_id, dict)
        used_plans: dict = {}
        for kind, pm in sorted(detected.items(), key=lambda kv: list(ManeuverKind).index(kv[0])):
            if pm <= 0:
                continue
            hypotheses.append(self._hypothesis(kind, pm, agent, lane, observed, goals, priors, reachable, optima,
                                               context, cache, clock, memo, kept, used_plans, carried, shared))
        kept.clear()
        kept.update(used_plans)
        clock.expansions += cache.expansions

        # Combine over the maneuvers that leave a feasible goal.
        total = sum(h.detector_probability for h in hypotheses if h.feasible)
        combined = np.zeros(len(goals))
        final = []
        for h in hypotheses:
            pw = h.detector_probability / total if h.feasible and total > 0 else 0.0
            final.append(ManeuverHypothesis(h.maneuver, h.detector_probability, pw, h.completion, h.goals,
                                            h.feasible, h.reason))
            if pw > 0:
                combined += pw * np.array([g.posterior for g in h.goals])
        feasible_goals = tuple(bool(any(h.goals[i].feasible for h in final if h.feasible)) for i in range(len(goals)))
        feasible = total > 0
        message = "" if feasible else f"vehicle {agent.agent_id} has no feasible goal"
        if feasible and combined.sum() > 0:
            combined = combined / combined.sum()
        timings = self._timings(clock, started, started_cpu, r_hat=r_hat_time, r_hat_cached=cached_before)
        return RecognitionResult(agent.agent_id, now, tuple(goals), tuple(float(x) for x in combined),
                                 feasible_goals, tuple(final), feasible, message, timings)

    # -- pieces of recognise --------------------------------------------------------------------
    @staticmethod
    def _timings(clock: _Clock, started: float, started_cpu: float, r_hat: float = 0.0,
                 r_hat_cached: int = 0) -> RecognitionTimings:
        return RecognitionTimings(total=time.perf_counter() - started, astar=clock.astar, smoothing=clock.smoothing,
                                  r_hat=r_hat, searches=clock.searches, expansions=clock.expansions,
                                  smoothings=clock.smoothings, r_hat_cached=r_hat_cached,
                                  total_cpu=time.process_time() - started_cpu, astar_cpu=clock.astar_cpu,
                                  smoothing_cpu=clock.smoothing_cpu, plans_reused=clock.plans_reused,
                                  smoothings_reused=clock.smoothings_reused)

    def _infeasible(self, agent, goals, reason, clock, started, started_cpu) -> RecognitionResult:
        return RecognitionResult(agent.agent_id, agent.state.time, tuple(goals), tuple(0.0 for _ in goals),
                                 tuple(False for _ in goals), (), False,
                                 f"vehicle {agent.agent_id} has no feasible goal ({reason})",
                                 self._timings(clock, started, started_cpu))

    def _filled_history(self, agent: ObservedAgent, history: Trajectory, context: DrivingContext,
                        clock: _Clock) -> Trajectory:
        key = tuple((round(float(history.t[i - 1]), 3), round(float(history.t[i]), 3))
                    for i in agent.gaps if 0 < i < len(history))
        per_agent = self._filled.get_or_create(agent.agent_id, dict)
        # The filled part only depends on the samples around the gaps: reuse it and append
        # what was observed since.
        filled = per_agent.get(key)
        if filled is None:
            last_gap = max(i for i in agent.gaps if 0 < i < len(history)) if key else 0
            upto = history._subset(slice(0, last_gap + 1)) if key else history
            filled = fill_gaps(upto, agent.gaps, context, self.smoother, self.params.astar(plans=1),
                               self.params.gap_goal_radius, clock)
            per_agent.clear()
            per_agent[key] = filled
        return filled.concat(history.slice(filled.end_time + 1e-6, None)) if history.end_time > filled.end_time else filled

    def _search(self, start: Completion, goals: list[Goal], context: DrivingContext, cache: ExpansionCache,
                clock: _Clock, plans: int | None = None) -> list[SearchResult]:
        """The plans to each goal: one multi-goal A* pass, or one search per goal."""
        params = self.params.astar(plans)
        token = clock.start("astar")
        if self.params.multi_goal:
            results = multi_goal_search(start, goals, context, params, cache)
            clock.searches += 1
        else:
            results = [astar_search(start, goal, context, params, cache) for goal in goals]
            clock.searches += len(goals)
        clock.stop(token)
        return results

    def _optimum(self, goal: Goal, result: SearchResult | None, clock: _Clock, carried) -> _Optimum:
        if result is None:
            return _Optimum(False, None, (), "the first observed state is on no lane")
        if not result.plans:
            return _Optimum(False, None, (), f"no plan from the first observed state ({result.message})")
        plan = result.plans[0]
        if self.pieces is not None:
            traj, _ = self.pieces.smooth(plan.trajectory, plan.boundaries, clock)
            # the plans from now may carry this one on (the first call of a vehicle)
            carried[1][(None, goal_cache_key(goal), plan.keys)] = (plan.trajectory, traj, None)
        else:
            traj, _ = _smooth(self.smoother, plan.trajectory, 0, clock)
        return _Optimum(True, reward(traj, self.params.reward), plan.names)

    def _plans_for(self, kind: ManeuverKind, done: Completion, goals: list[Goal], wanted: list[int], now: float,
                   context: DrivingContext, cache: ExpansionCache, clock: _Clock, kept: dict,
                   used: dict, shared: list, lane: Lane | None = None) -> dict[int, SearchResult]:
        """The plans to the goals `wanted` after the completed maneuver: those of an earlier
        hypothesis with the same completion where they are allowed here, last call's plans
        re-evaluated from here where they still apply, A* for the rest."""
        p = self.params
        out: dict[int, SearchResult] = {}
        search = []
        lane_id = lane.id if lane is not None else None
        speed = float(done.trajectory.initial_state.speed)
        twin = (next(((k, found) for k, other, found in shared if _same_start(done, other)), None)
                if p.reuse_plans else None)
        for i in wanted:
            key = (kind, goal_cache_key(goals[i]))
            if twin is not None and i in twin[1]:
                # An earlier maneuver hypothesis ends in the same state with the same or fewer
                # restrictions: its plans are this one's if they all start as allowed here and
                # its search did not stop at its budget (`_final`), since then this search, over
                # a part of the same tree in the same context, finds them and nothing else.
                result = twin[1][i]
                record = used.get((twin[0], goal_cache_key(goals[i])))
                allowed = tuple(q for q in result.plans if done.first_kinds is None or
                                (q.macro_actions and q.macro_actions[0].kind in done.first_kinds))
                if record is not None and len(allowed) == len(result.plans) and _final(record, p.plans_per_goal):
                    out[i] = SearchResult(allowed, result.expansions, result.exhausted, 0.0, result.message)
                    used[key] = _GoalPlans(tuple(q.keys for q in allowed), allowed[0].cost if allowed else math.inf,
                                           record.searched_at, record.message, now, record.lane, record.speed)
                    clock.plans_reused += 1
                    continue
            stored = kept.get(key) if p.reuse_plans else None
            if (stored is None or now - stored.searched_at >= p.replan_interval - 1e-6
                    or (p.replan_on_new_lane and stored.lane != lane_id)
                    or (p.replan_below_k and 0 < len(stored.keys) < p.plans_per_goal)
                    or not _final(stored, p.plans_per_goal) or not stored.keys
                    or abs(speed - stored.speed) >= p.replan_speed_change):
                # A search cut by its budget with fewer than K plans is no answer for a new
                # start (a search from here may find the plans it did not reach), nor is a
                # search that found no plan (no plan is there to re-evaluate; it may have found
                # none because a give-way waited beyond the horizon at that frame).
                search.append(i)
                continue
            token = clock.start("astar")
            plans: list[Plan] = []
            for keys in stored.keys:
                plan = follow_plan(done, goals[i], keys, context, p.astar(), cache)
                if plan is not None and not any(_same_trajectory(plan.trajectory, q.trajectory) for q in plans):
                    plans.append(plan)
            clock.stop(token)
            plans.sort(key=lambda q: q.cost)
            expected = stored.cost - max(now - stored.evaluated_at, 0.0)
            if len(plans) < len(stored.keys) or plans[0].cost > expected + p.replan_cost_increase:
                # one no longer applies (a search from here finds another in its place, or
                # none), or costlier than the time since explains
                search.append(i)
                continue
            used[key] = _GoalPlans(tuple(q.keys for q in plans), plans[0].cost, stored.searched_at, stored.message,
                                   now, stored.lane, stored.speed)
            out[i] = SearchResult(tuple(plans), 0, False, 0.0, "re-evaluated")
            clock.plans_reused += 1
        if search:
            results = self._search(done, [goals[i] for i in search], context, cache, clock)
            for i, result in zip(search, results):
                out[i] = result
                used[(kind, goal_cache_key(goals[i]))] = _GoalPlans(
                    tuple(plan.keys for plan in result.plans), result.plans[0].cost if result.plans else math.inf,
                    now, result.message, now, lane_id, speed)
        shared.append((kind, done, out))
        return out

    def _smoothed_plan(self, kind: ManeuverKind, goal: Goal, plan: Plan, start: AgentState, clock: _Clock,
                       carried) -> tuple[Trajectory, str]:
        """The plan's trajectory from now (the vehicle's state, then the plan), velocity-smoothed
        after now. With `reuse_smoothing`: last call's smoothing of the same plan carried on
        (`reanchor`) when the vehicle kept to it, else smoothed piece by piece from the pieces
        kept (`PiecewiseSmoother`)."""
        traj = Trajectory.from_states([start]).concat(plan.trajectory) if len(plan.trajectory) > 1 else \
            Trajectory.from_states([start])
        if self.smoother is None or len(traj) < 2:
            return traj, "off"
        if self.pieces is None:
            return _smooth(self.smoother, traj, 1, clock)
        before, now_ = carried
        key = (kind, goal_cache_key(goal), plan.keys)
        previous = before.get(key) or now_.get(key) or now_.get((None,) + key[1:])
        if previous is not None:
            open_loop, smoothed, given = previous
            if given is not None and _identical(traj, given):
                now_[key] = previous          # the same plan at the same time: the same result
                clock.smoothings_reused += 1
                return smoothed, "carried on"
            token = clock.start("smoothing")
            found = reanchor(traj, open_loop, smoothed, self.pieces.decay, self.smoother.params.a_max)
            clock.stop(token)
            if found is not None:
                out, open_loop = found
                clock.smoothings_reused += 1
                now_[key] = (open_loop, out, traj)
                return out, "carried on"
        out, status = self.pieces.smooth(traj, plan.boundaries, clock)
        now_[key] = (traj, out, traj)
        return out, status

    def _goal_entry(self, kind, goal, plans, optimum, prior, agent, observed, clock, memo, carried
                    ) -> tuple[GoalHypothesis, float]:
        """The goal's hypothesis from its plans, each smoothed (r_bar: the best of them; the
        predictions Boltzmann-weighted), and the largest r_bar - R(continuation) of its plans
        (what the observed part adds to a plan's reward, for `_negligible_tail`)."""
        p = self.params
        bars, preds = [], []
        shift = -math.inf
        for plan in plans:
            key = _fingerprint(plan.trajectory)
            done_before = memo.get(key)
            if done_before is None:
                cont, status = self._smoothed_plan(kind, goal, plan, agent.state, clock, carried)
                full = observed.concat(cont) if len(cont) > 1 else observed
                done_before = (reward(full, p.reward), cont, reward(cont, p.reward), status)
                memo[key] = done_before
            r_full, cont, r_cont, status = done_before
            bars.append(r_full)
            preds.append((plan, cont, r_cont, status))
            shift = max(shift, r_full.total - r_cont.total)
        best = max(bars, key=lambda r: r.total)
        rk = np.array([r.total for _, _, r, _ in preds]) * p.gamma
        wk = np.exp(rk - rk.max())
        wk = wk / wk.sum()
        predictions = tuple(PredictedTrajectory(plan.names, cont, r.total, dict(r.elements), float(w), status)
                            for (plan, cont, r, status), w in zip(preds, wk))
        log_l = p.beta * (best.total - optimum.reward.total)
        return GoalHypothesis(goal, True, float(prior), float(log_l), 0.0, optimum.reward.total,
                              dict(optimum.reward.elements), optimum.plan, best.total, dict(best.elements),
                              predictions), shift

    def _optimistic_key(self, plans, now: float, optimum: _Optimum, prior: float) -> float:
        """beta (-T - r_hat) + log prior, T [s] the shortest open-loop duration of the goal's
        plans from now: the goal's log weight if its smoothed continuation cost nothing but its
        open-loop driving time, up to what the observed part adds (`_negligible_tail`)."""
        if prior <= 0:
            return -math.inf
        duration = min(float(plan.trajectory.end_time) - now for plan in plans)
        return self.params.beta * (-duration - optimum.reward.total) + math.log(prior)

    def _negligible_tail(self, keys: list[float], logs_done: list[float], offset: float, pm: float) -> bool:
        """Whether the goals not smoothed yet (their `_optimistic_key`s) together cannot weigh
        `negligible_weight` in p(goal, maneuver), however they would smooth.

        A smoothed continuation takes at least its open-loop time (it drives below the same
        targets), less `negligible_margin` [s] (what smoothing was seen to gain at most, ~1.2 s,
        plus the jerk where it joins the observed part); jerk, curvature and time only add cost.
        So r_bar <= offset - T + margin, with offset the largest r_bar - R(continuation) of the
        goals smoothed so far (the observed part's reward), and goal j's posterior is at most
        w_j / (w_j + sum of the smoothed goals' weights). p(maneuver) is taken as the
        detector's `pm` (renormalised over the feasible maneuvers it is larger by the share
        of the infeasible ones)."""
        p = self.params
        if p.negligible_weight <= 0 or not logs_done or not math.isfinite(offset):
            return False
        top = max(logs_done)
        z = top + math.log(sum(math.exp(v - top) for v in logs_done))
        lift = p.beta * (offset + p.negligible_margin)
        mass = 0.0
        for key in keys:
            if math.isfinite(key):
                mass += pm / (1.0 + math.exp(min(z - key - lift, 700.0)))
        return mass < p.negligible_weight

    def _hypothesis(self, kind, pm, agent, lane, observed, goals, priors, reachable, optima, context, cache,
                    clock, memo, kept, used, carried, shared) -> ManeuverHypothesis:
        p = self.params
        done = completion(kind, agent.state, lane, context)
        if done is None:
            return ManeuverHypothesis(kind, pm, 0.0, None, tuple(
                _infeasible_goal(g, priors[i], f"{kind.value} does not apply here") for i, g in enumerate(goals)),
                False, f"{kind.value} does not apply here")
        wanted = [i for i in range(len(goals)) if reachable[i] and optima[i] is not None and optima[i].feasible]
        found = self._plans_for(kind, done, goals, wanted, agent.state.time, context, cache, clock, kept, used,
                                shared, lane)
        entries: dict[int, GoalHypothesis] = {}
        feasible = []
        for i, goal in enumerate(goals):
            optimum = optima[i]
            if not reachable[i]:
                entries[i] = _infeasible_goal(goal, priors[i], "no lane path to the goal")
            elif optimum is None or not optimum.feasible:
                entries[i] = _infeasible_goal(goal, priors[i], optimum.reason if optimum else "no plan")
            elif not found[i].plans:
                entries[i] = _infeasible_goal(goal, priors[i], f"no plan from now ({found[i].message})", optimum)
            else:
                feasible.append(i)
        # The goals in the order of their most optimistic weight (`_negligible_tail`); those
        # whose weight cannot matter are not smoothed.
        bound = {i: self._optimistic_key(found[i].plans, agent.state.time, optima[i], priors[i]) for i in feasible}
        order = sorted(feasible, key=lambda i: -bound[i])
        logs_done: list[float] = []
        offset = -math.inf
        for pos, i in enumerate(order):
            tail = order[pos:]
            if pos > 0 and self._negligible_tail([bound[j] for j in tail], logs_done, offset, pm):
                for j in tail:
                    entries[j] = _negligible_goal(goals[j], priors[j], optima[j], p.negligible_weight)
                break
            entry, shift = self._goal_entry(kind, goals[i], found[i].plans, optima[i], priors[i], agent, observed,
                                            clock, memo, carried)
            entries[i] = entry
            offset = max(offset, shift)
            if priors[i] > 0:
                logs_done.append(entry.log_likelihood + math.log(priors[i]))
        entries = [entries[i] for i in range(len(goals))]
        # Posterior over the feasible goals (log-sum-exp).
        logs = np.array([e.log_likelihood + math.log(e.prior) if e.feasible and e.prior > 0 else -math.inf
                         for e in entries])
        if not np.isfinite(logs).any():
            return ManeuverHypothesis(kind, pm, 0.0, done.trajectory, tuple(entries), False,
                                      f"no feasible goal if {kind.value}")
        post = np.exp(logs - logs[np.isfinite(logs)].max())
        post = post / post.sum()
        entries = [_with_posterior(e, float(q)) for e, q in zip(entries, post)]
        return ManeuverHypothesis(kind, pm, 0.0, done.trajectory, tuple(entries), True)


_BUDGET_MESSAGES = (EXPANSION_BUDGET, TIME_BUDGET)


def _final(record: _GoalPlans, plans_per_goal: int) -> bool:
    """Whether a search's plan set is what a search of the same tree finds with any budget:
    it has K plans, or the search stopped for another reason than its budget (nothing left
    within `plan_cost_window` of the best plan, or the open list ran empty)."""
    return len(record.keys) >= plans_per_goal or record.message not in _BUDGET_MESSAGES


def _identical(a: Trajectory, b: Trajectory) -> bool:
    return (len(a) == len(b) and np.array_equal(a.t, b.t) and np.array_equal(a.x, b.x) and np.array_equal(a.y, b.y)
            and np.array_equal(a.speed, b.speed))


def _same_start(a: Completion, b: Completion) -> bool:
    """Whether completion `a` ends where `b` does, with no more freedom than `b` (plans for
    `b`, filtered to `a`'s allowed first macro actions, are plans for `a`)."""
    if a.lane is not b.lane or len(a.trajectory) != len(b.trajectory):
        return False
    if b.first_kinds is not None and (a.first_kinds is None or not a.first_kinds <= b.first_kinds):
        return False
    ta, tb = a.trajectory, b.trajectory
    return bool(np.array_equal(ta.t, tb.t) and np.array_equal(ta.x, tb.x) and np.array_equal(ta.y, tb.y)
                and np.array_equal(ta.speed, tb.speed) and np.array_equal(ta.heading, tb.heading))


def _same_trajectory(a: Trajectory, b: Trajectory) -> bool:
    return (abs(a.end_time - b.end_time) < 1e-3 and abs(a.path_length - b.path_length) < 0.05
            and float(np.hypot(a.x[-1] - b.x[-1], a.y[-1] - b.y[-1])) < 0.05)


def _fingerprint(traj: Trajectory) -> tuple:
    """Identity of a planned trajectory (within one recognition call)."""
    return (len(traj), round(float(traj.t[0]), 4), round(float(traj.t[-1]), 4), round(float(traj.x[-1]), 3),
            round(float(traj.y[-1]), 3), round(float(traj.path_length), 3))


def _infeasible_goal(goal: Goal, prior: float, reason: str, optimum: _Optimum | None = None) -> GoalHypothesis:
    r_hat = optimum.reward if optimum is not None and optimum.reward is not None else None
    return GoalHypothesis(goal, False, float(prior), -math.inf, 0.0, r_hat.total if r_hat else None,
                          dict(r_hat.elements) if r_hat else {}, optimum.plan if optimum else (), None, {}, (),
                          reason)


def _negligible_goal(goal: Goal, prior: float, optimum: _Optimum, weight: float) -> GoalHypothesis:
    """A feasible goal whose plans were not smoothed: even at its most optimistic its weight
    could not reach `weight` (`GoalRecogniser._negligible_tail`); posterior 0, no predictions."""
    r_hat = optimum.reward
    return GoalHypothesis(goal, True, float(prior), -math.inf, 0.0, r_hat.total, dict(r_hat.elements), optimum.plan,
                          None, {}, (), f"negligible (p(goal, maneuver) < {weight:g} at best): not smoothed")


def _with_posterior(e: GoalHypothesis, posterior: float) -> GoalHypothesis:
    return GoalHypothesis(e.goal, e.feasible, e.prior, e.log_likelihood, posterior if e.feasible else 0.0,
                          e.r_hat, e.r_hat_elements, e.r_hat_plan, e.r_bar, e.r_bar_elements, e.predictions,
                          e.reason)


__all__ = ["GoalHypothesis", "GoalRecogniser", "ManeuverHypothesis", "PredictedTrajectory", "RecognitionParams",
           "RecognitionResult", "RecognitionTimings", "fill_gaps", "goal_edge_id"]
