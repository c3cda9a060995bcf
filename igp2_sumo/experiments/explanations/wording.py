"""Words and numbers of the explanations: number formatting, goals and lanes in words."""

from __future__ import annotations

import math
from typing import Iterable


# -- small formatting helpers -----------------------------------------------------------------
def rounded(value, digits: int = 6):
    """A float for JSON: rounded, None when not finite."""
    if value is None:
        return None
    value = float(value)
    return round(value, digits) if math.isfinite(value) else None


def signed(value: float | None, digits: int = 2) -> str:
    if value is None or not math.isfinite(value):
        return "n/a"
    text = f"{value:+.{digits}f}"
    return text.replace("-", "\u2212")


def number(value: float | None, digits: int = 2) -> str:
    if value is None or not math.isfinite(float(value)):
        return "n/a"
    return f"{float(value):.{digits}f}".replace("-", "\u2212")


def join_words(parts: list[str], last: str = "and") -> str:
    parts = [p for p in parts if p]
    if len(parts) <= 1:
        return "".join(parts)
    return ", ".join(parts[:-1]) + f" {last} " + parts[-1]


def plural(n: int, word: str) -> str:
    return f"{n} {word}" + ("" if n == 1 else "s")


# -- goals in words ----------------------------------------------------------------------------
def goal_action_phrase(goal_name: str, macro_actions: Iterable[str], in_roundabout: bool = False,
                       is_stopping: bool = False, turning: str = "") -> str:
    """How a vehicle would reach a goal, in words, from the names of its plan's macro actions
    (`turning`: the direction of the junction connection it is on now, if any)."""
    if is_stopping or goal_name.startswith("stop@"):
        return f"stop where it stands ({goal_name})"
    exits = [m for m in macro_actions if m.startswith("Exit ")]
    if in_roundabout:
        return f"take the exit to {goal_name}"
    if exits:
        direction = exits[-1].split()[1]
        verb = {"left": "turn left", "partial_left": "turn left", "right": "turn right",
                "partial_right": "turn right", "straight": "go straight", "turnaround": "turn around"}
        return f"{verb.get(direction, 'go')} to {goal_name}"
    if turning in ("left", "right"):
        return f"turn {turning} to {goal_name}"
    return f"continue to {goal_name}"


def lane_words(lane, road_map) -> str:
    """'the inner lane of the roundabout', 'the right lane of W_in', 'W_in' (one lane)."""
    if lane is None:
        return "no lane"
    if lane.is_internal:
        return f"junction {lane.junction_id}"
    lanes = road_map.edge_lanes(lane.edge_id) if road_map is not None else [lane]
    n = len(lanes)
    if n <= 1:
        return lane.edge_id
    if lane.in_roundabout:
        side = "outer" if lane.index == 0 else ("inner" if lane.index == n - 1 else f"middle ({lane.index})")
        return f"the {side} lane of the roundabout ({lane.edge_id})"
    side = "right" if lane.index == 0 else ("left" if lane.index == n - 1 else f"middle ({lane.index})")
    return f"the {side} lane of {lane.edge_id}"


def in_roundabout(lane, road_map) -> bool:
    if lane is None:
        return False
    if lane.in_roundabout:
        return True
    if lane.is_internal and road_map is not None:
        return any(lane.junction_id in r.junction_ids for r in road_map.roundabouts) and \
            lane.connection is not None and lane.connection.to_lane.in_roundabout
    return False


def is_roundabout_junction(junction_id, road_map) -> bool:
    return road_map is not None and any(junction_id in r.junction_ids for r in road_map.roundabouts)



def lane_side(lane, road_map) -> str:
    n = len(road_map.edge_lanes(lane.edge_id))
    if lane.in_roundabout:
        return "outer" if lane.index == 0 else ("inner" if lane.index == n - 1 else f"middle ({lane.index})")
    return "right" if lane.index == 0 else ("left" if lane.index == n - 1 else f"middle ({lane.index})")

