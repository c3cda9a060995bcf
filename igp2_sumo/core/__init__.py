"""Core value types and models: states, trajectories, goals, vehicle model, controllers, reward.

Modules:
- state: a vehicle's local state (centre, heading, speed) and its dimensions
- trajectory: states over time as arrays, with derived kinematics
- goals: point, box and stopping goals
- observation: what the planner sees each step (frames, observed vehicles, histories)
- predicted: the other vehicles' future motion on a common time grid (`PredictedAgents`)
- vehicle_model: the kinematic bicycle model
- controllers: proportional steering and the Intelligent Driver Model
- reward: the trajectory reward R and its elements
- ego: the contract between the bridge and whatever drives the ego
"""

from igp2_sumo.core.goals import BoxGoal, Goal, PointGoal, StoppingGoal
from igp2_sumo.core.observation import Frame, History, ManeuverKind, ObservedAgent
from igp2_sumo.core.reward import RewardResult, RewardWeights, reward
from igp2_sumo.core.state import AgentState, VehicleDims
from igp2_sumo.core.trajectory import Trajectory

__all__ = ["AgentState", "BoxGoal", "Frame", "Goal", "History", "ManeuverKind", "ObservedAgent",
           "PointGoal", "RewardResult", "RewardWeights", "StoppingGoal", "Trajectory", "VehicleDims",
           "reward"]
