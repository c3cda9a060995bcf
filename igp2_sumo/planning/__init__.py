"""Ego planning: MCTS over macro actions with IGP2's predictions or a baseline's (paper, III-E, IV-B).

Modules:
- predictors: what MCTS assumes the other vehicles do (`Prediction`, one per planner)
- mcts: the search (paper, Algorithm 2): selection, rollouts, backpropagation
- segment_reuse: reusing a simulated segment across samples that could not have changed it
- collision: the first box overlap along a rollout and which collisions are the ego's
- ego_agent: the ego driver: predict, plan at 1 Hz, execute in closed loop in between
- report: a planning step's report with its goal recognition results, for explanations and the GUI
"""

from __future__ import annotations

from igp2_sumo.planning.ego_agent import AgentParams, PlannerParams, PlanningAgent
from igp2_sumo.planning.mcts import MCTS, MCTSParams, SearchResult
from igp2_sumo.planning.predictors import PLANNERS, Prediction


def make_ego_agent(planner_name: str, road_map, ego_state, goal, params=None, seed: int = 0) -> PlanningAgent:
    """The agent that drives the ego for a planner name (igp2, igp2-map, cvel, cvel-avg, cons, sh-cvel).

    `params` is a PlannerParams, or an object with a `planner` attribute holding one.
    """
    planner_params = getattr(params, "planner", params)
    if not isinstance(planner_params, PlannerParams):
        planner_params = PlannerParams()
    recogniser = None
    if planner_name in ("igp2", "igp2-map"):
        from igp2_sumo.recognition import GoalRecogniser   # recognition is only needed by these two

        recogniser = GoalRecogniser(road_map, planner_params.recognition)
    return PlanningAgent(planner_name, road_map, goal, planner_params, seed=seed, recogniser=recogniser)


__all__ = ["AgentParams", "MCTS", "MCTSParams", "PLANNERS", "PlannerParams", "PlanningAgent", "Prediction",
           "SearchResult", "make_ego_agent"]
