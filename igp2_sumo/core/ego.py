"""The contract between the bridge and whatever drives the ego (IGP2 or a baseline).

The bridge calls `EgoAgent.step(frame, dt)` every simulation step; the agent decides when
to replan (1 Hz for IGP2), integrates the ego's motion in closed loop, and returns where the
ego is at the end of the step plus what it is doing, for SUMO and for the run's outputs.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Protocol

from igp2_sumo.core.observation import Frame
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory


@dataclass(frozen=True)
class GoalBelief:
    """One possible goal of an observed vehicle and its probability, for goals.csv."""

    name: str
    x: float                 # [m]
    y: float                 # [m]
    probability: float
    edge_id: str | None = None     # SUMO edge the goal lies on (matched against the vehicle's route)
    is_stopping: bool = False


@dataclass(frozen=True)
class SearchedAction:
    """One macro action at the root of the ego's search: its value, visits and how its
    simulations ended (the four outcome counts add up to `visits`)."""

    name: str
    q: float
    visits: int
    goals_reached: int = 0
    collisions: int = 0
    depth_limits: int = 0
    stuck: int = 0                   # simulations that ended with no applicable macro action
    colliding_with: Mapping[str, int] = field(default_factory=dict)   # vehicle id -> collisions below it
    sampled_goals: Mapping[tuple[str, str], int] = field(default_factory=dict)  # (vehicle, goal) -> simulations


@dataclass(frozen=True)
class PlanningReport:
    """What one planning step concluded: goal beliefs per observed vehicle, the ego's choice,
    its plan and predicted motion, and the search statistics behind it."""

    time: float                                                      # [s]
    goal_beliefs: Mapping[str, tuple[GoalBelief, ...]] = field(default_factory=dict)   # agent id -> beliefs
    chosen_macro_action: str = ""
    planning_time: float = 0.0                                       # [s] wall time
    plan: tuple[str, ...] = ()                                       # macro actions, the chosen one first
    ego_trajectory: Trajectory | None = None                         # the ego's motion along the plan
    searched: tuple[SearchedAction, ...] = ()                        # root macro actions of the search
    recognition_time: float = 0.0                                    # [s] wall time of the predictions
    search_time: float = 0.0                                         # [s] wall time of the search

    @property
    def simulations(self) -> int:
        """Simulations of the search (the root actions' visits)."""
        return sum(a.visits for a in self.searched)


@dataclass(frozen=True)
class EgoCommand:
    """The ego's state at the end of a step and what it is doing."""

    state: AgentState
    route_lane_ids: tuple[str, ...] = ()    # lanes the ego is committed to, current first
    macro_action: str = ""
    maneuver: str = ""
    report: PlanningReport | None = None    # set on steps where a planning step ran
    stuck_reason: str | None = None         # the agent cannot continue (e.g. no applicable action)


class EgoAgent(Protocol):
    """Anything that drives the ego: IGP2 and its baselines implement this. An agent may also
    offer `set_goal(goal)`, which the bridge calls when the goal moves (rolling goals), and
    `reads_true_maneuvers(time) -> bool`: whether its step at `time` [s] reads
    `ObservedAgent.true_maneuver`; the bridge then leaves it None on the other steps (without
    the method it is read every step)."""

    def step(self, frame: Frame, dt: float) -> EgoCommand: ...
