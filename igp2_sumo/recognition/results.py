"""What goal recognition returns (paper, Section III-D): per vehicle the goal posterior, per
current-maneuver hypothesis the goals' likelihoods and the predicted trajectories, and how
long the call took."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from igp2_sumo.core.goals import Goal
from igp2_sumo.core.observation import ManeuverKind
from igp2_sumo.core.trajectory import Trajectory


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


__all__ = ["GoalHypothesis", "ManeuverHypothesis", "PredictedTrajectory", "RecognitionResult", "RecognitionTimings"]
