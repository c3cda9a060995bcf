"""Goal recognition (paper, Section III-D), one module per concept. No libsumo here.

- goal_generation: the possible goals of a vehicle (road ends in view, stopping goals).
- maneuver_detection: p(current maneuver) of a vehicle (the simulated detector).
- prediction: how inverse planning sees the other vehicles (history, then constant velocity).
- completion: completing a vehicle's current maneuver before the search.
- expansion_memo: macro-action trajectories kept across searches and calls.
- astar: A* over macro actions to one or several goals; re-evaluating a plan from a new start.
- occlusion: filling gaps in an observed history with A* (paper IV-C).
- piecewise_smoothing: velocity smoothing of plans, piece by piece and carried on between calls.
- plan_reuse: re-evaluating last call's plans and sharing plans between maneuver hypotheses.
- results: the recognition result types (goal posterior, hypotheses, predictions, timings).
- clock: wall and CPU time of one recognition call by activity.
- lru: a dict keeping its most recently used entries.
- recognition_call: the steps of Algorithm 1 for one vehicle at one time.
- goal_recognition: RecognitionParams and GoalRecogniser (Algorithm 1 and what it keeps between calls).
"""

from igp2_sumo.recognition.astar import (AStarParams, AStarResult, Plan, astar_search, follow_plan,
                                         multi_goal_search)
from igp2_sumo.recognition.completion import Completion, complete_maneuver, completion
from igp2_sumo.recognition.expansion_memo import ExpansionCache, ExpansionMemo
from igp2_sumo.recognition.goal_generation import (GoalGenerationParams, RoadGoal, RoadStoppingGoal,
                                                   generate_goals, goal_edge_id)
from igp2_sumo.recognition.goal_recognition import GoalRecogniser, RecognitionParams, recognition_maneuver_params
from igp2_sumo.recognition.maneuver_detection import (DetectionParams, ManeuverDetector,
                                                      SimulatedManeuverDetector, applicable_maneuvers)
from igp2_sumo.recognition.occlusion import fill_gaps
from igp2_sumo.recognition.prediction import constant_velocity_lane_following
from igp2_sumo.recognition.results import (GoalHypothesis, ManeuverHypothesis, PredictedTrajectory,
                                           RecognitionResult, RecognitionTimings)

__all__ = ["AStarParams", "AStarResult", "Completion", "DetectionParams", "ExpansionCache", "ExpansionMemo",
           "GoalGenerationParams", "GoalHypothesis", "GoalRecogniser", "ManeuverDetector", "ManeuverHypothesis",
           "Plan", "PredictedTrajectory", "RecognitionParams", "RecognitionResult", "RecognitionTimings", "RoadGoal",
           "RoadStoppingGoal", "SimulatedManeuverDetector", "applicable_maneuvers", "astar_search",
           "complete_maneuver", "completion", "constant_velocity_lane_following", "fill_gaps", "follow_plan",
           "generate_goals", "goal_edge_id", "multi_goal_search", "recognition_maneuver_params"]
