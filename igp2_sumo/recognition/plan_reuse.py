"""Plan reuse between recognition calls and maneuver hypotheses (`RecognitionParams.reuse_plans`).

The plans found for a (vehicle, maneuver, goal) are re-evaluated from the vehicle's new state
at the next calls (`follow_plan`); A* runs again when one no longer applies or reaches the
goal, the best got more costly, a goal is new, the vehicle is on another lane or its speed
changed by `replan_speed_change` (the plans' ranking depends on the start speed),
`replan_interval` has passed, or the search found no plan or fewer than K because it ran out
of budget (no answer for a new start). A maneuver hypothesis whose completion ends where an
earlier one's does takes that one's plans when they all start as allowed and that search was
not cut by its budget with fewer than K plans (then the restricted search finds exactly those).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable

import numpy as np

from igp2_sumo.core.goals import Goal
from igp2_sumo.core.observation import ManeuverKind
from igp2_sumo.map.lane import Lane
from igp2_sumo.planlibrary.maneuvers import DrivingContext
from igp2_sumo.recognition.astar import (EXPANSION_BUDGET, TIME_BUDGET, AStarResult, Plan, follow_plan,
                                         goal_cache_key)
from igp2_sumo.recognition.clock import ActivityClock
from igp2_sumo.recognition.completion import Completion
from igp2_sumo.recognition.expansion_memo import ExpansionCache

if TYPE_CHECKING:
    from igp2_sumo.recognition.goal_recognition import RecognitionParams

#: AStarResult.message of a search cut by its budget
_BUDGET_MESSAGES = (EXPANSION_BUDGET, TIME_BUDGET)


@dataclass(eq=False)
class KeptPlans:
    """The plans kept for one (vehicle, maneuver, goal) between calls."""

    keys: tuple                 # each plan's macro-action keys, cheapest first; () when none was found
    cost: float                 # [s] cost of the best plan when last evaluated
    searched_at: float          # [s] time of the last search
    message: str = ""           # why there is no plan
    evaluated_at: float = 0.0   # [s] time of the last evaluation (search or re-evaluation)
    lane: str | None = None     # the vehicle's lane at the last search
    speed: float = math.nan     # [m/s] the vehicle's speed at the last search


def is_final(record: KeptPlans, plans_per_goal: int) -> bool:
    """Whether a search's plan set is what a search of the same tree finds with any budget:
    it has K plans, or the search stopped for another reason than its budget (nothing left
    within `plan_cost_window` of the best plan, or the open list ran empty)."""
    return len(record.keys) >= plans_per_goal or record.message not in _BUDGET_MESSAGES


def same_start(a: Completion, b: Completion) -> bool:
    """Whether completion `a` ends where `b` does, with no more freedom than `b` (plans for
    `b`, filtered to `a`'s allowed first macro actions, are plans for `a`)."""
    if a.lane is not b.lane or len(a.trajectory) != len(b.trajectory):
        return False
    if b.first_kinds is not None and (a.first_kinds is None or not a.first_kinds <= b.first_kinds):
        return False
    ta, tb = a.trajectory, b.trajectory
    return bool(np.array_equal(ta.t, tb.t) and np.array_equal(ta.x, tb.x) and np.array_equal(ta.y, tb.y)
                and np.array_equal(ta.speed, tb.speed) and np.array_equal(ta.heading, tb.heading))


#: search(start, goals) -> one AStarResult per goal
Search = Callable[[Completion, list[Goal]], list[AStarResult]]


class PlanReuse:
    """One recognition call's plans for one vehicle: last call's records (`kept`, by (maneuver,
    goal key)) in, this call's records out (`keep`), and the hypotheses done so far this call."""

    def __init__(self, params: "RecognitionParams", kept: dict, context: DrivingContext, cache: ExpansionCache,
                 clock: ActivityClock, lane: Lane | None):
        self.params = params
        self.kept = kept
        self.used: dict = {}             # this call's records
        self.done: list = []             # (maneuver, completion, {goal index: AStarResult}) of the hypotheses done
        self.context = context
        self.cache = cache
        self.clock = clock
        self.lane_id = lane.id if lane is not None else None

    def keep(self) -> None:
        """This call's records replace last call's."""
        self.kept.clear()
        self.kept.update(self.used)

    def plans_for(self, kind: ManeuverKind, done: Completion, goals: list[Goal], wanted: list[int], now: float,
                  search: Search) -> dict[int, AStarResult]:
        """The plans to the goals `wanted` after the completed maneuver: those of an earlier
        hypothesis with the same completion where they are allowed here, last call's plans
        re-evaluated from here where they still apply, `search` (A*) for the rest."""
        p = self.params
        used, clock = self.used, self.clock
        out: dict[int, AStarResult] = {}
        to_search = []
        speed = float(done.trajectory.initial_state.speed)
        twin = (next(((k, found) for k, other, found in self.done if same_start(done, other)), None)
                if p.reuse_plans else None)
        for i in wanted:
            key = (kind, goal_cache_key(goals[i]))
            if twin is not None and i in twin[1]:
                # An earlier maneuver hypothesis ends in the same state with the same or fewer
                # restrictions: its plans are this one's if they all start as allowed here and
                # its search did not stop at its budget (`is_final`), since then this search, over
                # a part of the same tree in the same context, finds them and nothing else.
                result = twin[1][i]
                record = used.get((twin[0], goal_cache_key(goals[i])))
                allowed = tuple(q for q in result.plans if done.first_kinds is None or
                                (q.macro_actions and q.macro_actions[0].kind in done.first_kinds))
                if record is not None and len(allowed) == len(result.plans) and is_final(record, p.plans_per_goal):
                    out[i] = AStarResult(allowed, result.expansions, result.exhausted, 0.0, result.message)
                    used[key] = KeptPlans(tuple(q.keys for q in allowed), allowed[0].cost if allowed else math.inf,
                                          record.searched_at, record.message, now, record.lane, record.speed)
                    clock.plans_reused += 1
                    continue
            stored = self.kept.get(key) if p.reuse_plans else None
            if self._must_search(stored, now, speed):
                to_search.append(i)
                continue
            plans = self._reevaluate(stored, done, goals[i])
            expected = stored.cost - max(now - stored.evaluated_at, 0.0)
            if len(plans) < len(stored.keys) or plans[0].cost > expected + p.replan_cost_increase:
                # one no longer applies (a search from here finds another in its place, or
                # none), or costlier than the time since explains
                to_search.append(i)
                continue
            used[key] = KeptPlans(tuple(q.keys for q in plans), plans[0].cost, stored.searched_at, stored.message,
                                  now, stored.lane, stored.speed)
            out[i] = AStarResult(tuple(plans), 0, False, 0.0, "re-evaluated")
            clock.plans_reused += 1
        if to_search:
            results = search(done, [goals[i] for i in to_search])
            for i, result in zip(to_search, results):
                out[i] = result
                used[(kind, goal_cache_key(goals[i]))] = KeptPlans(
                    tuple(plan.keys for plan in result.plans), result.plans[0].cost if result.plans else math.inf,
                    now, result.message, now, self.lane_id, speed)
        self.done.append((kind, done, out))
        return out

    def _must_search(self, stored: KeptPlans | None, now: float, speed: float) -> bool:
        """Whether last call's record is no answer here. A search cut by its budget with fewer
        than K plans is none for a new start (a search from here may find the plans it did not
        reach), nor is a search that found no plan (no plan is there to re-evaluate; it may have
        found none because a give-way waited beyond the horizon at that frame)."""
        p = self.params
        return (stored is None or now - stored.searched_at >= p.replan_interval - 1e-6
                or (p.replan_on_new_lane and stored.lane != self.lane_id)
                or (p.replan_below_k and 0 < len(stored.keys) < p.plans_per_goal)
                or not is_final(stored, p.plans_per_goal) or not stored.keys
                or abs(speed - stored.speed) >= p.replan_speed_change)

    def _reevaluate(self, stored: KeptPlans, done: Completion, goal: Goal) -> list[Plan]:
        """Last call's plans followed from the new start, distinct, cheapest first."""
        token = self.clock.start("astar")
        plans: list[Plan] = []
        for keys in stored.keys:
            plan = follow_plan(done, goal, keys, self.context, self.params.astar(), self.cache)
            if plan is not None and not any(plan.trajectory.same_course(q.trajectory) for q in plans):
                plans.append(plan)
        self.clock.stop(token)
        plans.sort(key=lambda q: q.cost)
        return plans


__all__ = ["KeptPlans", "PlanReuse", "is_final", "same_start"]
