"""The five macro actions of the paper's table (Section III-B): Continue, Continue next exit,
Change left/right, Exit left/right (any direction), and Stop.

A macro action is a sequence of maneuvers whose parameters come from the road layout. Its
applicability is that of its first maneuver plus the table's extra condition; it
terminates when its last maneuver does. Maneuvers after the first are built when the
previous one ends, from the state reached then (open loop here, closed loop in
`closed_loop.py`).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from igp2_sumo.core.goals import Goal, StoppingGoal
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.lane import Connection, Lane
from igp2_sumo.planlibrary.maneuvers import (DrivingContext, Maneuver, ManeuverNotApplicable, connection_speed,
                                             follow_lane, give_way, lane_change, stop, turn, visible_lanes)
from igp2_sumo.planlibrary.paths import LaneSequence, continuation


_MISSING = object()


class MacroKind(enum.Enum):
    CONTINUE = "Continue"
    CONTINUE_NEXT_EXIT = "ContinueNextExit"
    CHANGE_LEFT = "ChangeLeft"
    CHANGE_RIGHT = "ChangeRight"
    EXIT = "Exit"
    STOP = "Stop"


@dataclass(frozen=True, eq=False)
class MacroAction:
    """A macro action with its parameters fixed by the road layout."""

    kind: MacroKind
    lanes: tuple[Lane, ...] = ()            # the lane chain the first lane-follow drives
    connection: Connection | None = None    # Exit: the junction link taken
    stop_point: tuple[float, float] | None = None   # Stop: where [m]
    end_s: float | None = None              # Continue: where along `lanes` it ends [m] (default: see continue_end)

    @property
    def key(self) -> tuple:
        """Identity for search trees and caches."""
        return (self.kind.value, self.connection.to_lane.id if self.connection else None,
                self.connection.from_lane.id if self.connection else None, self.stop_point)

    @property
    def name(self) -> str:
        if self.kind is MacroKind.EXIT and self.connection is not None:
            return f"Exit {self.connection.direction.name.lower()} to {self.connection.to_lane.edge_id}"
        if self.kind is MacroKind.STOP:
            return "Stop"
        return self.kind.value

    def __repr__(self) -> str:
        return f"MacroAction({self.name})"

    # -- maneuver sequence ------------------------------------------------------------------
    @property
    def steps(self) -> int:
        return {MacroKind.CONTINUE: 1, MacroKind.CONTINUE_NEXT_EXIT: 1, MacroKind.CHANGE_LEFT: 1,
                MacroKind.CHANGE_RIGHT: 1, MacroKind.EXIT: 3, MacroKind.STOP: 2}[self.kind]

    def maneuver(self, index: int, state: AgentState, context: DrivingContext) -> Maneuver | None:
        """The index-th maneuver built from `state`, or None when it is empty (already there).

        Memoised in the context by the start state rounded to 0.1 m / 0.01 rad / 0.1 m/s: MCTS
        starts the same macro actions from the same (or nearly the same) states many times."""
        cache = context.maneuver_cache
        key = (self.key, index, round(state.x, 1), round(state.y, 1), round(state.heading, 2),
               round(state.speed, 1))
        hit = cache.get(key, _MISSING)
        if hit is _MISSING:
            try:
                hit = self._build_maneuver(index, state, context)
            except ManeuverNotApplicable as exc:
                hit = exc
            if len(cache) > 20000:
                cache.clear()
            cache[key] = hit
        if isinstance(hit, ManeuverNotApplicable):
            raise hit
        return hit

    def _build_maneuver(self, index: int, state: AgentState, context: DrivingContext) -> Maneuver | None:
        p = context.params
        try:
            if self.kind in (MacroKind.CONTINUE, MacroKind.CONTINUE_NEXT_EXIT):
                end_s = self.end_s if self.end_s is not None else continue_end(self.lanes, state, p)
                return follow_lane(state, self.lanes, p, end_s=end_s)
            if self.kind in (MacroKind.CHANGE_LEFT, MacroKind.CHANGE_RIGHT):
                return lane_change(state, self.lanes[0], self.kind is MacroKind.CHANGE_LEFT, p)
            if self.kind is MacroKind.EXIT:
                if index == 0:
                    # lane-follow up to where the give-way takes over, `give_way_distance` before the line
                    chain = LaneSequence(self.lanes)
                    end_s = chain.length - 0.5 * state.dims.length - p.give_way_distance
                    # arrive no faster than what still allows braking to the turn's speed
                    v_turn = connection_speed(self.connection, p)
                    reach = math.sqrt(v_turn * v_turn + 2.0 * p.deceleration * p.give_way_distance)
                    return follow_lane(state, self.lanes, p, end_s=end_s, end_speed=reach)
                if index == 1:
                    return give_way(state, self.connection, p)
                return turn(state, self.connection, p)
            if self.kind is MacroKind.STOP:
                chain = LaneSequence(self.lanes)
                stop_s, _ = chain.local_coordinates(np.array(self.stop_point))
                if index == 0:
                    # arrive no faster than what still stops comfortably over the approach
                    reach = math.sqrt(2.0 * p.deceleration * p.stop_approach)
                    return follow_lane(state, self.lanes, p, end_s=stop_s - p.stop_approach, end_speed=reach)
                return stop(state, list(self.lanes), stop_s, p)
        except ManeuverNotApplicable:
            if index == self.steps - 1 and self.kind is not MacroKind.EXIT:
                raise
            return None
        raise ValueError(f"unknown macro action {self.kind}")

    def open_loop(self, state: AgentState, context: DrivingContext,
                  on_maneuver: Callable[[Maneuver, Trajectory, Trajectory], None] | None = None
                  ) -> tuple[Trajectory, list[Maneuver]]:
        """The planned trajectory of the whole macro action (others follow their predictions).

        `on_maneuver(maneuver, piece, so_far)`, if given, is called after each maneuver with its
        own trajectory and the macro action's trajectory up to its end (to record what it did)."""
        traj: Trajectory | None = None
        maneuvers = []
        current = state
        for index in range(self.steps):
            maneuver = self.maneuver(index, current, context)
            if maneuver is None:
                continue
            piece = maneuver.open_loop(current, context)
            maneuvers.append(maneuver)
            traj = piece if traj is None else traj.concat(piece)
            if on_maneuver is not None:
                on_maneuver(maneuver, piece, traj)
            current = traj.final_state
        if traj is None:
            raise ManeuverNotApplicable(f"{self.name}: nothing to do from here")
        return traj, maneuvers

    def committed_lanes(self) -> tuple[Lane, ...]:
        """Lanes the macro action will drive, known up front (for the ego's SUMO route)."""
        lanes = tuple(self.lanes)
        if self.kind is MacroKind.EXIT and self.connection is not None:
            lanes = lanes + tuple(self.connection.via) + (self.connection.to_lane,)
        if self.kind in (MacroKind.CHANGE_LEFT, MacroKind.CHANGE_RIGHT) and self.lanes:
            target = self.lanes[0].left if self.kind is MacroKind.CHANGE_LEFT else self.lanes[0].right
            if target is not None:
                lanes = lanes + (target,)
        return lanes


def continue_end(lanes, state: AgentState, p) -> float:
    """Where a lane-follow along `lanes` ends [m along the chain]: the chain's end, or, when the
    chain ends at a junction that needs a choice or yielding, where a give-way would begin."""
    chain = LaneSequence(tuple(lanes))
    last = lanes[-1]
    if last.is_internal or not last.successors:
        return chain.length
    return chain.length - 0.5 * state.dims.length - p.give_way_distance


# -- applicability ------------------------------------------------------------------------------
def _chain_position(state: AgentState, lanes: list[Lane]) -> tuple[LaneSequence, float]:
    chain = LaneSequence(tuple(lanes))
    s, _ = chain.local_coordinates(state.position)
    return chain, s


def _lanes_to(chain_lanes: list[Lane], lane: Lane) -> tuple[Lane, ...]:
    return tuple(chain_lanes[: chain_lanes.index(lane) + 1])


def _junction_exit_lanes(lane: Lane) -> list[Lane]:
    """From an internal lane: the rest of its connection's internal lanes and the lane it leads into."""
    lanes = [lane]
    while lanes[-1].is_internal and lanes[-1].successors and len(lanes) < 8:
        lanes.append(lanes[-1].successors[0].lane)
    return lanes


def _has_exit(lane: Lane) -> bool:
    """Whether a link leaving the roundabout starts at the end of this ring lane's edge."""
    outer = lane
    while outer.right is not None:
        outer = outer.right
    return any(not c.to_lane.in_roundabout for c in outer.outgoing_connections)


def _next_exit_lanes(lane: Lane, horizon: float) -> list[Lane]:
    """Ring lanes from `lane` up to the end of the next ring lane where an exit leaves."""
    lanes = [lane]
    length = lane.length
    while length < horizon:
        current = lanes[-1]
        if not current.is_internal and _has_exit(current):
            break
        link = current.successors[0] if current.is_internal and current.successors else continuation(current)
        if link is None or link.lane in lanes:
            break
        lanes.append(link.lane)
        length += link.lane.length
    return lanes


def _continue_next_exit(state: AgentState, lane: Lane, p) -> list[MacroAction]:
    """Continue next exit (in a roundabout, not on its outer lane): follow the ring lane to the
    end of the ring edge where the next exit leaves. The ring itself needs no yielding, so the
    lane-follow runs right up to that exit point (an inner ring lane can be shorter than the
    give-way distance `continue_end` would keep clear)."""
    if not lane.in_roundabout or lane.right is None:
        return []
    ring = _next_exit_lanes(lane, p.follow_horizon)
    ring_chain, rs = _chain_position(state, ring)
    if ring_chain.length - rs <= 1.0:
        return []
    return [MacroAction(MacroKind.CONTINUE_NEXT_EXIT, tuple(ring), end_s=ring_chain.length)]


def applicable_macro_actions(state: AgentState, context: DrivingContext, lane: Lane | None = None,
                             goal: Goal | None = None) -> list[MacroAction]:
    """Every macro action applicable in `state`, with its parameters (one Exit per exit ahead)."""
    road_map = context.road_map
    p = context.params
    lane = lane or road_map.best_lane_at(state.position, state.heading)
    if lane is None:
        return []
    actions: list[MacroAction] = []
    if lane.is_internal:
        # Inside a junction the only thing to do is to drive out of it along the connection.
        out = _junction_exit_lanes(lane)
        chain, s0 = _chain_position(state, out)
        end_s = chain.length - out[-1].length + min(p.turn_exit_length, out[-1].length)
        if end_s - s0 > 1.0:
            actions.append(MacroAction(MacroKind.CONTINUE, tuple(out), end_s=end_s))
        actions += _continue_next_exit(state, lane, p)
        return actions
    chain_lanes = visible_lanes(lane, p)
    chain, s0 = _chain_position(state, chain_lanes)
    if continue_end(chain_lanes, state, p) - s0 > 1.0:
        actions.append(MacroAction(MacroKind.CONTINUE, tuple(chain_lanes)))
    actions += _continue_next_exit(state, lane, p)
    for kind, neighbour in ((MacroKind.CHANGE_LEFT, lane.left), (MacroKind.CHANGE_RIGHT, lane.right)):
        if neighbour is None:
            continue
        # room on the neighbour lane itself: a lane change finishes before the junction at its end
        ns, _ = neighbour.local_coordinates(state.position)
        if neighbour.length - 0.5 * state.dims.length - 0.5 - ns >= p.min_lane_change_length * 0.6:
            actions.append(MacroAction(kind, (lane,)))
    # Exits: links leaving the lanes of the chain other than the one the chain follows.
    offsets = chain.offsets
    for i, chain_lane in enumerate(chain_lanes):
        if chain_lane.is_internal or offsets[i + 1] < s0:
            continue
        followed = chain_lanes[i + 1] if i + 1 < len(chain_lanes) else None
        for connection in chain_lane.outgoing_connections:
            first = connection.via[0] if connection.via else connection.to_lane
            if first is followed:
                continue
            if chain_lane.in_roundabout and connection.to_lane.in_roundabout:
                continue
            actions.append(MacroAction(MacroKind.EXIT, _lanes_to(chain_lanes, chain_lane), connection))
    goal = goal if goal is not None else context.goal
    if isinstance(goal, StoppingGoal):
        gs, gd, gdist = _project_goal(chain, goal)
        if gs > s0 + 1.0 and gdist < 2.0:
            actions.append(MacroAction(MacroKind.STOP, tuple(chain_lanes), stop_point=(float(goal.point[0]),
                                                                                     float(goal.point[1]))))
    return actions


def _project_goal(chain: LaneSequence, goal: Goal) -> tuple[float, float, float]:
    """(chain distance, lateral offset, distance from the chain) [m] of the goal point. The
    distance is measured to the chain point at that distance: a goal beyond the chain's end
    projects onto its end with a zero offset (the last segment is extended) but lies far from it."""
    s, d = chain.local_coordinates(goal.point)
    lane, ls = chain.locate(s)
    return s, d, float(np.hypot(*(lane.position(ls) - goal.point)))
