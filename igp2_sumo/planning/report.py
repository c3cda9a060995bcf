"""The planning report of `PlanningAgent`: the core report plus the goal recognition results
per observed vehicle (core cannot name recognition's types; the GUI and explanations read them)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

from igp2_sumo.core.ego import PlanningReport, SearchedAction
from igp2_sumo.planning.mcts import ActionStats, Node, SearchResult
from igp2_sumo.recognition import RecognitionResult


@dataclass(frozen=True)
class RecognisingReport(PlanningReport):
    """A planning step of IGP2 (or a baseline): `recognition` is empty for the planners that
    predict at constant velocity."""

    recognition: Mapping[str, RecognitionResult] = field(default_factory=dict)   # agent id -> result


def searched_actions(result: SearchResult) -> tuple[SearchedAction, ...]:
    """The root macro actions of a search, with the vehicles their subtrees collided with."""
    out = []
    for stats in result.root.stats.values():
        colliding = dict(stats.colliding_with)
        child = result.root.children.get(stats.action.key)
        if child is not None:
            _collisions_below(child, colliding)
        ended = stats.goals_reached + stats.collisions + stats.depth_limits
        out.append(SearchedAction(stats.action.name, float(stats.q), int(stats.visits), int(stats.goals_reached),
                                  int(stats.collisions), int(stats.depth_limits), int(stats.visits - ended),
                                  {str(k): int(n) for k, n in colliding.items()},
                                  {(str(a), str(g)): int(n) for (a, g), n in stats.sampled_goals.items()}))
    return tuple(out)


def _collisions_below(node: Node, into: dict) -> None:
    """Add the collisions per vehicle of every action below `node` to `into`."""
    for stats in node.stats.values():
        stats: ActionStats
        for vid, n in stats.colliding_with.items():
            into[vid] = into.get(vid, 0) + int(n)
        child = node.children.get(stats.action.key)
        if child is not None:
            _collisions_below(child, into)


__all__ = ["RecognisingReport", "searched_actions"]
