"""The contract between the bridge and whatever drives the ego (IGP2 or a baseline).

The bridge calls `EgoAgent.step(frame, dt)` every simulation step; the agent decides when
to replan (1 Hz for IGP2), integrates the ego's motion in closed loop, and returns where the
ego is at the end of the step plus what it is doing, for SUMO and for the run's outputs.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

from igp2_sumo.core.observation import Frame
from igp2_sumo.core.state import AgentState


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
class PlanningReport:
    """What one planning step concluded: goal beliefs per observed vehicle and the ego's choice."""

    time: float
    goal_beliefs: dict = field(default_factory=dict)    # agent id -> tuple[GoalBelief, ...]
    chosen_macro_action: str = ""
    planning_time: float = 0.0                          # [s] wall time
    details: dict = field(default_factory=dict)         # anything else an explanation needs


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
