"""One call of `GoalRecogniser.recognise` for one vehicle: the steps of the paper's Algorithm 1
(r_hat per goal, per maneuver hypothesis r_bar, the likelihoods and posteriors, and the
combination over maneuvers) with their per-call state, working on the recogniser's caches."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Mapping

import numpy as np

from igp2_sumo.core.goals import Goal
from igp2_sumo.core.observation import Frame, ManeuverKind, ObservedAgent
from igp2_sumo.core.reward import RewardResult, reward
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.planlibrary.maneuvers import DrivingContext
from igp2_sumo.recognition.astar import AStarResult, Plan, astar_search, goal_cache_key, multi_goal_search
from igp2_sumo.recognition.clock import ActivityClock
from igp2_sumo.recognition.completion import Completion, completion
from igp2_sumo.recognition.expansion_memo import ExpansionCache
from igp2_sumo.recognition.maneuver_detection import agent_lane
from igp2_sumo.recognition.occlusion import fill_gaps
from igp2_sumo.recognition.piecewise_smoothing import reanchor, smooth_from
from igp2_sumo.recognition.plan_reuse import PlanReuse
from igp2_sumo.recognition.results import GoalHypothesis, ManeuverHypothesis, PredictedTrajectory, RecognitionResult

if TYPE_CHECKING:
    from igp2_sumo.recognition.goal_recognition import ContextFactory, GoalRecogniser


@dataclass(frozen=True, eq=False)
class OptimalReward:
    """r_hat of one goal (kept by the recogniser): the smoothed optimal plan's reward from the
    first observed state, its macro actions, or why there is none."""

    feasible: bool
    reward: RewardResult | None
    plan: tuple[str, ...]
    reason: str = ""


class RecognitionCall:
    """The state of one `recognise(agent, frame)`: the vehicle's lane and DrivingContext now,
    its observed trajectory, the goals with their priors, the call's clock and expansion cache.
    `GoalRecogniser.recognise` calls its steps in the paper's order."""

    def __init__(self, recogniser: "GoalRecogniser", agent: ObservedAgent, frame: Frame,
                 context_factory: "ContextFactory | None", signals: Mapping[str, str] | None):
        self.started = time.perf_counter()
        self.started_cpu = time.process_time()
        self.recogniser = recogniser
        self.params = recogniser.params
        self.agent = agent
        self.frame = frame
        self.context_factory = context_factory
        self.signals = signals
        self.clock = ActivityClock()
        self.now = agent.state.time
        self.lane = agent_lane(agent, recogniser.road_map)
        self.context = self.make_context(self.now, (agent.state, self.lane) if self.lane is not None else None)
        self.r_hat_time = 0.0             # [s] spent on uncached r_hat
        self.r_hat_cached = 0             # goals whose r_hat came from the cache
        # set by the steps, in recognise's order
        self.observed = self.first = None                                # observe()
        self.goals = self.priors = self.reachable = self.carried = None  # set_goals()
        self.optima = None                                               # optimal_rewards(): per goal
        self.cache = self.rewarded = self.plans = None                   # maneuver_hypotheses()

    def make_context(self, t0: float, ahead_of) -> DrivingContext:
        """The DrivingContext from t0 [s] over the prediction horizon past now."""
        p = self.params
        steps = int(math.ceil((self.now - t0 + p.prediction_horizon) / p.prediction_dt)) + 1
        if self.context_factory is not None:
            return self.context_factory(self.agent, self.frame, t0, steps)
        return self.recogniser.default_context(self.agent, self.frame, t0, steps, self.signals, ahead_of)

    # -- observations --------------------------------------------------------------------------
    def observe(self) -> None:
        """s_1..s_t: the observed history up to now, occlusion gaps filled (`fill_gaps`)."""
        agent = self.agent
        history = agent.history.trajectory() if len(agent.history) else Trajectory.from_states([agent.state])
        if agent.gaps:
            history = self._filled_history(history)
        self.observed = history.slice(None, self.now)
        self.first = self.observed.initial_state

    def _filled_history(self, history: Trajectory) -> Trajectory:
        agent = self.agent
        key = tuple((round(float(history.t[i - 1]), 3), round(float(history.t[i]), 3))
                    for i in agent.gaps if 0 < i < len(history))
        per_agent = self.recogniser.filled_cache.get_or_create(agent.agent_id, dict)
        # The filled part only depends on the samples around the gaps: reuse it and append
        # what was observed since.
        filled = per_agent.get(key)
        if filled is None:
            last_gap = max(i for i in agent.gaps if 0 < i < len(history)) if key else 0
            upto = history._subset(slice(0, last_gap + 1)) if key else history
            filled = fill_gaps(upto, agent.gaps, self.context, self.recogniser.smoother,
                               self.params.astar(plans=1), self.params.gap_goal_radius, self.clock)
            per_agent.clear()
            per_agent[key] = filled
        if history.end_time > filled.end_time:
            return filled.concat(history.slice(filled.end_time + 1e-6, None))
        return filled

    def set_goals(self, goals: list[Goal], priors: np.ndarray) -> None:
        """The goal set and p(goal); goals with no lane path from the vehicle's lane are infeasible."""
        self.goals = goals
        self.priors = priors
        self.reachable = [self.recogniser.reachable(self.lane, g) for g in goals]
        smoothed = self.recogniser.smoothed_cache
        self.carried = (smoothed.get(self.agent.agent_id) or {}, {})    # last call's smoothed plans, this call's
        smoothed.put(self.agent.agent_id, self.carried[1])

    # -- r_hat (Algorithm 1, lines 4-6) --------------------------------------------------------
    def optimal_rewards(self) -> None:
        """r_hat per goal: A* from the first observed state, smoothed, its reward; kept per
        (vehicle, first-state time, goal) by the recogniser."""
        goals, reachable, first = self.goals, self.reachable, self.first
        started = time.perf_counter()
        per_agent = self.recogniser.r_hat_cache.get_or_create(self.agent.agent_id, dict)
        first_key = round(first.time, 3)
        missing = [i for i, g in enumerate(goals) if reachable[i] and (first_key, g.key()) not in per_agent]
        self.r_hat_cached = sum(1 for i, g in enumerate(goals) if reachable[i]) - len(missing)
        if missing:
            # The search from the first state keeps its context and expansions: goals that
            # appear later (a stopping goal) are planned in the same world as the others.
            search = per_agent.get((first_key, "search"))
            if search is None:
                search = per_agent[(first_key, "search")] = self._first_state_search()
            start, first_context, cache = search
            expanded = cache.expansions
            if start is None:
                results = [None] * len(missing)
            else:
                results = self.search(start, [goals[i] for i in missing], first_context, cache, plans=1)
            for i, result in zip(missing, results):
                per_agent[(first_key, goals[i].key())] = self._optimum(goals[i], result)
            self.clock.expansions += cache.expansions - expanded
        self.r_hat_time = time.perf_counter() - started if missing else 0.0
        self.optima = [per_agent.get((first_key, g.key())) if reachable[i] else None for i, g in enumerate(goals)]

    def _first_state_search(self) -> tuple:
        """(start, context, expansion cache) of the searches from the first observed state."""
        first, lane, recogniser = self.first, self.lane, self.recogniser
        first_lane = (recogniser.road_map.best_lane_at(first.position, first.heading)
                      if first.time < self.now - 1e-9 else lane)
        first_context = (self.make_context(first.time, (first, first_lane) if first_lane else None)
                         if first.time < self.now - 1e-9 else self.context)
        start = (completion(ManeuverKind.LANE_FOLLOW, first, first_lane, first_context)
                 if first_lane else None)
        return start, first_context, ExpansionCache(memo=recogniser.memo(first_context.params))

    def search(self, start: Completion, goals: list[Goal], context: DrivingContext, cache: ExpansionCache,
               plans: int | None = None) -> list[AStarResult]:
        """The plans to each goal: one multi-goal A* pass, or one search per goal."""
        params = self.params.astar(plans)
        clock = self.clock
        token = clock.start("astar")
        if self.params.multi_goal:
            results = multi_goal_search(start, goals, context, params, cache)
            clock.searches += 1
        else:
            results = [astar_search(start, goal, context, params, cache) for goal in goals]
            clock.searches += len(goals)
        clock.stop(token)
        return results

    def _optimum(self, goal: Goal, result: AStarResult | None) -> OptimalReward:
        if result is None:
            return OptimalReward(False, None, (), "the first observed state is on no lane")
        if not result.plans:
            return OptimalReward(False, None, (), f"no plan from the first observed state ({result.message})")
        plan = result.plans[0]
        pieces = self.recogniser.pieces
        if pieces is not None:
            traj, _ = pieces.smooth(plan.trajectory, plan.boundaries, self.clock)
            # the plans from now may carry this one on (the first call of a vehicle)
            self.carried[1][(None, goal_cache_key(goal), plan.keys)] = (plan.trajectory, traj, None)
        else:
            traj, _ = smooth_from(self.recogniser.smoother, plan.trajectory, 0, self.clock)
        return OptimalReward(True, reward(traj, self.params.reward), plan.names)

    # -- per maneuver hypothesis (Algorithm 1 for each current maneuver) ------------------------
    def maneuver_hypotheses(self) -> list[ManeuverHypothesis]:
        """One hypothesis per current maneuver with p(maneuver) > 0 from the detector."""
        detected = self.recogniser.detector.probabilities(self.agent, self.context)
        self.cache = ExpansionCache(memo=self.recogniser.memo(self.context.params))
        self.rewarded: dict = {}          # plan fingerprint -> (r_bar, continuation, its reward, status)
        self.plans = PlanReuse(self.params, self.recogniser.plan_cache.get_or_create(self.agent.agent_id, dict),
                               self.context, self.cache, self.clock, self.lane)
        hypotheses = []
        for kind, p_maneuver in sorted(detected.items(), key=lambda kv: list(ManeuverKind).index(kv[0])):
            if p_maneuver <= 0:
                continue
            hypotheses.append(self.maneuver_hypothesis(kind, p_maneuver))
        self.plans.keep()
        self.clock.expansions += self.cache.expansions
        return hypotheses

    def maneuver_hypothesis(self, kind: ManeuverKind, p_maneuver: float) -> ManeuverHypothesis:
        """Complete the maneuver, plan on to every goal (A*, lines 7-9), r_bar and the
        likelihood exp(beta (r_bar - r_hat)) per goal (line 10), the posterior (line 12)."""
        goals, priors, optima = self.goals, self.priors, self.optima
        done = completion(kind, self.agent.state, self.lane, self.context)
        if done is None:
            return ManeuverHypothesis(kind, p_maneuver, 0.0, None, tuple(
                _infeasible_goal(g, priors[i], f"{kind.value} does not apply here") for i, g in enumerate(goals)),
                False, f"{kind.value} does not apply here")
        wanted = [i for i in range(len(goals)) if self.reachable[i] and optima[i] is not None and optima[i].feasible]
        found = self.plans.plans_for(kind, done, goals, wanted, self.now,
                                     lambda start, targets: self.search(start, targets, self.context, self.cache))
        entries: dict[int, GoalHypothesis] = {}
        feasible = []
        for i, goal in enumerate(goals):
            optimum = optima[i]
            if not self.reachable[i]:
                entries[i] = _infeasible_goal(goal, priors[i], "no lane path to the goal")
            elif optimum is None or not optimum.feasible:
                entries[i] = _infeasible_goal(goal, priors[i], optimum.reason if optimum else "no plan")
            elif not found[i].plans:
                entries[i] = _infeasible_goal(goal, priors[i], f"no plan from now ({found[i].message})", optimum)
            else:
                feasible.append(i)
        entries.update(self._goal_entries(kind, p_maneuver, feasible, found))
        ordered = [entries[i] for i in range(len(goals))]
        # Posterior over the feasible goals (log-sum-exp).
        logs = np.array([e.log_likelihood + math.log(e.prior) if e.feasible and e.prior > 0 else -math.inf
                         for e in ordered])
        if not np.isfinite(logs).any():
            return ManeuverHypothesis(kind, p_maneuver, 0.0, done.trajectory, tuple(ordered), False,
                                      f"no feasible goal if {kind.value}")
        post = np.exp(logs - logs[np.isfinite(logs)].max())
        post = post / post.sum()
        ordered = [_with_posterior(e, float(q)) for e, q in zip(ordered, post)]
        return ManeuverHypothesis(kind, p_maneuver, 0.0, done.trajectory, tuple(ordered), True)

    def _goal_entries(self, kind: ManeuverKind, p_maneuver: float, feasible: list[int],
                      found: dict[int, AStarResult]) -> dict[int, GoalHypothesis]:
        """The feasible goals' hypotheses, smoothed in the order of their most optimistic weight;
        those whose weight cannot matter are not smoothed (`_negligible_tail`)."""
        goals, priors, optima = self.goals, self.priors, self.optima
        entries: dict[int, GoalHypothesis] = {}
        bound = {i: self._optimistic_key(found[i].plans, optima[i], priors[i]) for i in feasible}
        order = sorted(feasible, key=lambda i: -bound[i])
        logs_done: list[float] = []
        offset = -math.inf
        for pos, i in enumerate(order):
            tail = order[pos:]
            if pos > 0 and self._negligible_tail([bound[j] for j in tail], logs_done, offset, p_maneuver):
                for j in tail:
                    entries[j] = _negligible_goal(goals[j], priors[j], optima[j], self.params.negligible_weight)
                break
            entry, shift = self._goal_entry(kind, goals[i], found[i].plans, optima[i], priors[i])
            entries[i] = entry
            offset = max(offset, shift)
            if priors[i] > 0:
                logs_done.append(entry.log_likelihood + math.log(priors[i]))
        return entries

    def _goal_entry(self, kind: ManeuverKind, goal: Goal, plans, optimum: OptimalReward, prior: float
                    ) -> tuple[GoalHypothesis, float]:
        """The goal's hypothesis from its plans, each smoothed (r_bar: the best of them; the
        predictions Boltzmann-weighted), and the largest r_bar - R(continuation) of its plans
        (what the observed part adds to a plan's reward, for `_negligible_tail`)."""
        p = self.params
        bars, preds = [], []
        shift = -math.inf
        for plan in plans:
            key = _fingerprint(plan.trajectory)
            done_before = self.rewarded.get(key)
            if done_before is None:
                cont, status = self._smoothed_plan(kind, goal, plan, self.agent.state)
                full = self.observed.concat(cont) if len(cont) > 1 else self.observed
                done_before = (reward(full, p.reward), cont, reward(cont, p.reward), status)
                self.rewarded[key] = done_before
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

    def _smoothed_plan(self, kind: ManeuverKind, goal: Goal, plan: Plan, start: AgentState) -> tuple[Trajectory, str]:
        """The plan's trajectory from now (the vehicle's state, then the plan), velocity-smoothed
        after now. With `reuse_smoothing`: last call's smoothing of the same plan carried on
        (`reanchor`) when the vehicle kept to it, else smoothed piece by piece from the pieces
        kept (`PiecewiseSmoother`)."""
        smoother, pieces, clock = self.recogniser.smoother, self.recogniser.pieces, self.clock
        traj = Trajectory.from_states([start]).concat(plan.trajectory) if len(plan.trajectory) > 1 else \
            Trajectory.from_states([start])
        if smoother is None or len(traj) < 2:
            return traj, "off"
        if pieces is None:
            return smooth_from(smoother, traj, 1, clock)
        before, now_ = self.carried
        key = (kind, goal_cache_key(goal), plan.keys)
        previous = before.get(key) or now_.get(key) or now_.get((None,) + key[1:])
        if previous is not None:
            open_loop, smoothed, given = previous
            if given is not None and _identical(traj, given):
                now_[key] = previous          # the same plan at the same time: the same result
                clock.smoothings_reused += 1
                return smoothed, "carried on"
            token = clock.start("smoothing")
            found = reanchor(traj, open_loop, smoothed, pieces.decay, smoother.params.a_max)
            clock.stop(token)
            if found is not None:
                out, open_loop = found
                clock.smoothings_reused += 1
                now_[key] = (open_loop, out, traj)
                return out, "carried on"
        out, status = pieces.smooth(traj, plan.boundaries, clock)
        now_[key] = (traj, out, traj)
        return out, status

    def _optimistic_key(self, plans, optimum: OptimalReward, prior: float) -> float:
        """beta (-T - r_hat) + log prior, T [s] the shortest open-loop duration of the goal's
        plans from now: the goal's log weight if its smoothed continuation cost nothing but its
        open-loop driving time, up to what the observed part adds (`_negligible_tail`)."""
        if prior <= 0:
            return -math.inf
        duration = min(float(plan.trajectory.end_time) - self.now for plan in plans)
        return self.params.beta * (-duration - optimum.reward.total) + math.log(prior)

    def _negligible_tail(self, keys: list[float], logs_done: list[float], offset: float, p_maneuver: float) -> bool:
        """Whether the goals not smoothed yet (their `_optimistic_key`s) together cannot weigh
        `negligible_weight` in p(goal, maneuver), however they would smooth.

        A smoothed continuation takes at least its open-loop time (it drives below the same
        targets), less `negligible_margin` [s] (what smoothing was seen to gain at most, ~1.2 s,
        plus the jerk where it joins the observed part); jerk, curvature and time only add cost.
        So r_bar <= offset - T + margin, with offset the largest r_bar - R(continuation) of the
        goals smoothed so far (the observed part's reward), and goal j's posterior is at most
        w_j / (w_j + sum of the smoothed goals' weights). p(maneuver) is taken as the
        detector's `p_maneuver` (renormalised over the feasible maneuvers it is larger by the
        share of the infeasible ones)."""
        p = self.params
        if p.negligible_weight <= 0 or not logs_done or not math.isfinite(offset):
            return False
        top = max(logs_done)
        z = top + math.log(sum(math.exp(v - top) for v in logs_done))
        lift = p.beta * (offset + p.negligible_margin)
        mass = 0.0
        for key in keys:
            if math.isfinite(key):
                mass += p_maneuver / (1.0 + math.exp(min(z - key - lift, 700.0)))
        return mass < p.negligible_weight

    # -- combining over maneuvers -----------------------------------------------------------------
    def result(self, hypotheses: list[ManeuverHypothesis]) -> RecognitionResult:
        """p(goal | s_1:t) = sum_w p(w) p(goal | s_1:t, w) over the maneuvers w that leave a
        feasible goal, p(w) renormalised over those."""
        agent, goals = self.agent, self.goals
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
        timings = self.clock.timings(self.started, self.started_cpu, r_hat=self.r_hat_time,
                                     r_hat_cached=self.r_hat_cached)
        return RecognitionResult(agent.agent_id, self.now, tuple(goals), tuple(float(x) for x in combined),
                                 feasible_goals, tuple(final), feasible, message, timings)

    def infeasible(self, goals: list[Goal], reason: str) -> RecognitionResult:
        """The result for a vehicle on no lane or with no goals."""
        agent = self.agent
        return RecognitionResult(agent.agent_id, agent.state.time, tuple(goals), tuple(0.0 for _ in goals),
                                 tuple(False for _ in goals), (), False,
                                 f"vehicle {agent.agent_id} has no feasible goal ({reason})",
                                 self.clock.timings(self.started, self.started_cpu))


def _identical(a: Trajectory, b: Trajectory) -> bool:
    return (len(a) == len(b) and np.array_equal(a.t, b.t) and np.array_equal(a.x, b.x) and np.array_equal(a.y, b.y)
            and np.array_equal(a.speed, b.speed))


def _fingerprint(traj: Trajectory) -> tuple:
    """Identity of a planned trajectory (within one recognition call)."""
    return (len(traj), round(float(traj.t[0]), 4), round(float(traj.t[-1]), 4), round(float(traj.x[-1]), 3),
            round(float(traj.y[-1]), 3), round(float(traj.path_length), 3))


def _infeasible_goal(goal: Goal, prior: float, reason: str, optimum: OptimalReward | None = None) -> GoalHypothesis:
    r_hat = optimum.reward if optimum is not None and optimum.reward is not None else None
    return GoalHypothesis(goal, False, float(prior), -math.inf, 0.0, r_hat.total if r_hat else None,
                          dict(r_hat.elements) if r_hat else {}, optimum.plan if optimum else (), None, {}, (),
                          reason)


def _negligible_goal(goal: Goal, prior: float, optimum: OptimalReward, weight: float) -> GoalHypothesis:
    """A feasible goal whose plans were not smoothed: even at its most optimistic its weight
    could not reach `weight` (`RecognitionCall._negligible_tail`); posterior 0, no predictions."""
    r_hat = optimum.reward
    return GoalHypothesis(goal, True, float(prior), -math.inf, 0.0, r_hat.total, dict(r_hat.elements), optimum.plan,
                          None, {}, (), f"negligible (p(goal, maneuver) < {weight:g} at best): not smoothed")


def _with_posterior(e: GoalHypothesis, posterior: float) -> GoalHypothesis:
    return GoalHypothesis(e.goal, e.feasible, e.prior, e.log_likelihood, posterior if e.feasible else 0.0,
                          e.r_hat, e.r_hat_elements, e.r_hat_plan, e.r_bar, e.r_bar_elements, e.predictions,
                          e.reason)


__all__ = ["OptimalReward", "RecognitionCall"]
