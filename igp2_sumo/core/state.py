"""The local state of a vehicle and its dimensions (planner frame: centre of the vehicle)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

import numpy as np


@dataclass(frozen=True)
class VehicleDims:
    """Vehicle size [m]; the wheelbase is used by the kinematic bicycle model."""

    length: float = 4.5
    width: float = 1.8
    wheelbase: float = 2.7


DEFAULT_DIMS = VehicleDims()

_new = object.__new__
_store = object.__setattr__


@dataclass(frozen=True, eq=False)
class AgentState:
    """Pose, speed and acceleration of a vehicle centre at a time.

    position [m] (world x, y), heading [rad] CCW from +x in (-pi, pi], speed [m/s],
    acceleration [m/s^2] (longitudinal), time [s].
    """

    time: float
    position: np.ndarray
    heading: float
    speed: float
    acceleration: float = 0.0
    dims: VehicleDims = field(default=DEFAULT_DIMS)

    def __post_init__(self):
        pos = np.asarray(self.position, dtype=float).reshape(2)
        pos.setflags(write=False)
        object.__setattr__(self, "position", pos)

    @classmethod
    def from_xy(cls, time: float, x: float, y: float, heading: float, speed: float, acceleration: float = 0.0,
                dims: VehicleDims = DEFAULT_DIMS) -> "AgentState":
        """The state AgentState(time, (x, y), heading, speed, acceleration, dims) makes, from plain
        floats and without the frozen dataclass's __init__ (one object.__setattr__ per field plus
        __post_init__): about a third of its cost, for the bridge's one state per vehicle and step."""
        position = np.array((x, y), dtype=float)
        position.setflags(write=False)
        state = _new(cls)
        _store(state, "__dict__", {"time": time, "position": position, "heading": heading, "speed": speed,
                                   "acceleration": acceleration, "dims": dims})
        return state

    @property
    def x(self) -> float:
        return float(self.position[0])

    @property
    def y(self) -> float:
        return float(self.position[1])

    @property
    def velocity(self) -> np.ndarray:
        """Velocity vector [m/s]."""
        return self.speed * np.array([math.cos(self.heading), math.sin(self.heading)])

    def replace(self, **changes) -> "AgentState":
        return replace(self, **changes)

    def __eq__(self, other) -> bool:
        if not isinstance(other, AgentState):
            return NotImplemented
        return (self.time == other.time and np.array_equal(self.position, other.position)
                and self.heading == other.heading and self.speed == other.speed
                and self.acceleration == other.acceleration and self.dims == other.dims)

    def __hash__(self) -> int:
        return hash((self.time, tuple(self.position), self.heading, self.speed, self.acceleration, self.dims))


# AgentState.from_xy fills the instance's __dict__ directly: it must know every field.
assert tuple(f.name for f in fields(AgentState)) == (
    "time", "position", "heading", "speed", "acceleration", "dims"), "update AgentState.from_xy"
