"""Lanes of the road map and the connections between them, as SUMO defines them.

A `Lane` is one SUMO lane (normal or junction-internal) that passenger cars may use, with
Frenet helpers in the style of highway-env's lane abstraction. A `Connection` is SUMO's
link from a lane entering a junction to a lane leaving it, through zero or more internal
("via") lanes; every lane in that chain knows the connection it belongs to.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from igp2_sumo.map.memo import DerivedValueMemo
from igp2_sumo.map.polyline import Polyline

if TYPE_CHECKING:
    from igp2_sumo.map.junction import Junction


class TurnDirection(enum.Enum):
    """SUMO's connection direction (`dir` attribute)."""

    STRAIGHT = "s"
    LEFT = "l"
    RIGHT = "r"
    PARTIAL_LEFT = "L"
    PARTIAL_RIGHT = "R"
    TURNAROUND = "t"
    TURNAROUND_LEFTHAND = "T"
    INVALID = "invalid"

    @classmethod
    def from_sumo(cls, code: str) -> "TurnDirection":
        try:
            return cls(code)
        except ValueError:
            return cls.INVALID

    @property
    def is_left(self) -> bool:
        return self in (TurnDirection.LEFT, TurnDirection.PARTIAL_LEFT)

    @property
    def is_right(self) -> bool:
        return self in (TurnDirection.RIGHT, TurnDirection.PARTIAL_RIGHT)


class RightOfWay(enum.Enum):
    """SUMO's connection state: who has priority when entering the junction."""

    MAJOR = "M"                 # priority link
    MINOR = "m"                 # must yield to the major links it conflicts with
    EQUAL = "="                 # right-before-left
    STOP = "s"                  # stop sign, then yield
    ALLWAY_STOP = "w"           # all-way stop
    ZIPPER = "Z"
    TRAFFIC_LIGHT_GREEN = "G"   # the states below only appear on controlled links
    TRAFFIC_LIGHT_MINOR_GREEN = "g"
    TRAFFIC_LIGHT_RED = "r"
    TRAFFIC_LIGHT_YELLOW = "y"
    TRAFFIC_LIGHT_OFF_BLINKING = "o"
    TRAFFIC_LIGHT_OFF = "O"
    DEAD_END = "-"

    @classmethod
    def from_sumo(cls, code: str) -> "RightOfWay":
        try:
            return cls(code)
        except ValueError:
            return cls.MAJOR

    @property
    def has_priority(self) -> bool:
        return self in (RightOfWay.MAJOR, RightOfWay.TRAFFIC_LIGHT_GREEN, RightOfWay.TRAFFIC_LIGHT_OFF)


@dataclass(eq=False)
class Connection(DerivedValueMemo):
    """A link through a junction: from an incoming lane, via internal lanes, to an outgoing lane.

    Not changed once the map is loaded: `cached(key, build)` keeps values derived from it (its
    conflict zone, the speed it can be driven at) with it."""

    from_lane: "Lane"
    to_lane: "Lane"
    via: tuple["Lane", ...]
    direction: TurnDirection
    state: RightOfWay
    junction: "Junction | None" = None
    link_index: int = -1            # index in the junction's foe/response tables
    tls_id: str | None = None       # controlling traffic light, if any
    tl_link_index: int = -1

    @property
    def lanes(self) -> tuple["Lane", ...]:
        """The lanes a vehicle drives along through the junction, internal lanes only."""
        return self.via

    @property
    def controlled_by_traffic_light(self) -> bool:
        return self.tls_id is not None

    def __repr__(self) -> str:
        via = ",".join(lane.id for lane in self.via)
        return f"Connection({self.from_lane.id}->{self.to_lane.id} via[{via}] {self.direction.value}{self.state.value})"


@dataclass(frozen=True, eq=False)
class LaneLink:
    """One step in the lane graph: the next (or previous) lane and the connection it is part of."""

    lane: "Lane"
    connection: Connection

    @property
    def direction(self) -> TurnDirection:
        return self.connection.direction

    @property
    def state(self) -> RightOfWay:
        return self.connection.state


@dataclass(eq=False)
class Lane(DerivedValueMemo):
    """A drivable SUMO lane: centre line, Frenet helpers, neighbours and links.

    Not changed once the map is loaded: `cached(key, build)` keeps values derived from it (the
    smoothed centre line of a lane chain starting here) with it."""

    id: str
    edge_id: str
    index: int                      # 0 is the rightmost lane of the edge
    centre: Polyline
    width: float                    # [m]
    speed_limit: float              # [m/s]
    is_internal: bool
    junction_id: str | None         # the junction an internal lane lies in
    edge_priority: int = 0          # SUMO edge priority (higher = priority road)
    sumo_length: float = 0.0        # SUMO's (possibly overridden) lane length [m]
    left: "Lane | None" = None      # same-direction neighbour to the left
    right: "Lane | None" = None     # same-direction neighbour to the right
    successors: list[LaneLink] = field(default_factory=list)
    predecessors: list[LaneLink] = field(default_factory=list)
    in_roundabout: bool = False
    connection: Connection | None = None   # for internal lanes: the connection they belong to

    # -- geometry ---------------------------------------------------------------------------
    @property
    def length(self) -> float:
        """Length of the centre line [m]."""
        return self.centre.length

    @property
    def midline(self) -> np.ndarray:
        """Centre-line points, an (N, 2) array [m]."""
        return self.centre.points

    def local_coordinates(self, xy) -> tuple:
        """(s, d) of point(s) in the lane's Frenet frame [m]; d > 0 is left of the centre line."""
        return self.centre.local_coordinates(xy)

    def position(self, s, d=0.0) -> np.ndarray:
        """World point [m] at longitudinal s and lateral d."""
        return self.centre.position(s, d)

    def heading_at(self, s):
        """Heading of the lane [rad] at s."""
        return self.centre.heading_at(s)

    def width_at(self, s) -> float:
        """Lane width [m] at s (SUMO lanes have one width)."""
        return self.width

    def distance(self, xy):
        """Distance [m] from point(s) to the centre line."""
        return self.centre.distance(xy)

    def contains(self, xy, margin: float = 0.0) -> bool:
        """Whether a point lies on the lane surface (within half its width plus margin) [m]."""
        s, d = self.centre.local_coordinates(xy)
        return bool(-margin <= s <= self.length + margin and abs(d) <= self.width / 2 + margin)

    # -- topology ---------------------------------------------------------------------------
    @property
    def next_lanes(self) -> list["Lane"]:
        return [link.lane for link in self.successors]

    @property
    def previous_lanes(self) -> list["Lane"]:
        return [link.lane for link in self.predecessors]

    @property
    def outgoing_connections(self) -> list[Connection]:
        """Connections that start at the end of this (normal) lane."""
        return [link.connection for link in self.successors if link.connection.from_lane is self]

    @property
    def is_dead_end(self) -> bool:
        return not self.successors

    def __repr__(self) -> str:
        return f"Lane({self.id})"
