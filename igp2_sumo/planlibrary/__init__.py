"""Maneuvers, macro actions, closed-loop execution and velocity smoothing (paper, III-A to III-C).

Modules:
- paths: reference paths from lane geometry, smoothed with a spline
- speed_profile: target speeds from domain heuristics and open-loop speed profiles
- velocity_smoother: the paper's velocity smoothing, solved with IPOPT through casadi
- give_way: conflict zones at junctions and the give-way test
- maneuvers: the six maneuvers and the `DrivingContext` they are built in
- macro_actions: the five macro actions as sequences of maneuvers
- closed_loop: executing a macro action step by step (steering, IDM, bicycle model)
- constant_velocity: constant-velocity lane-following predictions (CVel)
"""

from igp2_sumo.planlibrary.closed_loop import ControlParams, MacroActionExecutor, RolloutSegment, simulate_macro
from igp2_sumo.planlibrary.macro_actions import MacroAction, MacroKind, applicable_macro_actions
from igp2_sumo.planlibrary.maneuvers import DrivingContext, Maneuver, ManeuverNotApplicable, ManeuverParams

__all__ = ["ControlParams", "DrivingContext", "MacroAction", "MacroActionExecutor", "MacroKind", "Maneuver",
           "ManeuverNotApplicable", "ManeuverParams", "RolloutSegment", "applicable_macro_actions",
           "simulate_macro"]
