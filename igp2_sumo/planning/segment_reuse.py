"""MCTS segment reuse: a simulated macro-action segment serves every sample that could not
have changed it.

A segment only depends on the vehicles that came near the ego while it ran (leaders, priority
traffic at a give-way); the others' sampled futures cannot change it. So a segment simulated
under one sample is reused for another that differs only in vehicles that stay
`MCTSParams.influence_radius` away from it under both samples, or whose differing hypotheses
are the same motion until the segment's end. The collision check is cheap and is always
redone with the sample's own vehicles (once per segment and sample).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from scipy.spatial import cKDTree

from igp2_sumo.core.state import AgentState
from igp2_sumo.planlibrary.closed_loop import RolloutSegment
from igp2_sumo.planning.predictors import Prediction

if TYPE_CHECKING:
    from igp2_sumo.planning.mcts import MCTSParams

_UNCHECKED = object()


class SegmentEntry:
    """A simulated segment (None: the macro action was not applicable) with the sample it was
    simulated under and the vehicles that came near it."""

    __slots__ = ("choice", "segment", "tree", "k0", "k1", "relevant", "_near", "_box", "collisions")

    def __init__(self, choice, segment, tree, k0, k1, relevant, box=None):
        self.choice = choice
        self.segment = segment
        self.tree = tree
        self.k0, self.k1 = k0, k1
        self.relevant = relevant
        self._near: dict = {}
        self._box = box              # (lower-left, upper-right) [m] of the segment, widened by the radius
        self.collisions: dict = {}   # sample -> the collision check's answer under it

    @classmethod
    def not_applicable(cls, choice) -> "SegmentEntry":
        """The entry of a macro action that could not be built under sample `choice`."""
        return cls(choice, None, None, 0, 0, frozenset())

    @classmethod
    def build(cls, choice, segment: RolloutSegment, prediction: Prediction, params: "MCTSParams",
              others=None) -> "SegmentEntry":
        """The entry of a fresh segment; `others` (the sampled agents of `choice`, rows in the
        prediction's vehicle order) lets the vehicles that stay clear of the segment's bounding
        box be told apart in one pass instead of one k-d tree query each."""
        traj = segment.trajectory
        xy = traj.xy
        tree = cKDTree(xy)
        k0 = max(0, int(round((traj.t[0] - prediction.t0) / prediction.dt)))
        k1 = k0 + len(traj) + int(round(params.influence_lookahead / prediction.dt))
        radius = params.influence_radius
        box = (xy.min(axis=0) - radius, xy.max(axis=0) + radius)
        entry = cls(choice, segment, tree, k0, k1, frozenset(), box)
        if others is not None and others.count == len(choice) and others.steps:
            window = others.xy[:, k0:k1]                      # each row: its hypothesis' xy[k0:k1]
            inside = ((window >= box[0]) & (window <= box[1])).all(axis=-1).any(axis=-1)
            for i, c in enumerate(choice):
                if not inside[i]:
                    entry._near[(i, c)] = False
        entry.relevant = frozenset(i for i, c in enumerate(choice) if entry.near(i, c, prediction, params))
        return entry

    def near(self, vehicle: int, hypothesis: int, prediction: Prediction, params: "MCTSParams") -> bool:
        """Whether a vehicle's hypothesis comes within the influence radius of the segment (points
        outside the segment's box widened by the radius are farther than that from all of it)."""
        key = (vehicle, hypothesis)
        hit = self._near.get(key)
        if hit is None:
            xy = prediction.hypotheses[vehicle][hypothesis].xy[self.k0:self.k1]
            if len(xy) == 0:
                hit = False
            elif self._box is not None and not ((xy >= self._box[0]) & (xy <= self._box[1])).all(axis=-1).any():
                hit = False
            else:
                d, _ = self.tree.query(xy, distance_upper_bound=params.influence_radius)
                hit = bool(np.isfinite(d).any())
            self._near[key] = hit
        return hit

    def matches(self, choice, prediction: Prediction, params: "MCTSParams") -> bool:
        """Whether this entry's segment is the one sample `choice` would simulate."""
        if choice == self.choice:
            return True
        if self.segment is None or not params.reuse_segments:
            return False
        for i, (a, b) in enumerate(zip(choice, self.choice)):
            if a != b and (i in self.relevant or self.near(i, a, prediction, params)) \
                    and not same_motion_until(prediction, i, a, b, self.k1):
                return False
        return True

    def collision_under(self, choice, check):
        """`check(segment trajectory)` (the collision check) under sample `choice`, worked out once."""
        hit = self.collisions.get(choice, _UNCHECKED)
        if hit is _UNCHECKED:
            hit = self.collisions[choice] = check(self.segment.trajectory)
        return hit


def same_motion_until(prediction: Prediction, vehicle: int, a: int, b: int, k1: int) -> bool:
    """Whether two hypotheses of a vehicle are the same motion on the grid up to step k1 (past the
    end of their rows they go on at constant velocity from the last sample, so equal rows stay
    equal). Goals that part only at a later junction, and the maneuver hypotheses of one plan,
    often share the first seconds exactly: a segment that ends before they part is the same under
    either, so it is reused like one whose vehicles stayed away."""
    if a > b:
        a, b = b, a
    memo = prediction.memo
    key = ("same", vehicle, a, b, k1)
    hit = memo.get(key)
    if hit is None:
        ha, hb = prediction.hypotheses[vehicle][a], prediction.hypotheses[vehicle][b]
        hit = (np.array_equal(ha.xy[:k1], hb.xy[:k1]) and np.array_equal(ha.heading[:k1], hb.heading[:k1])
               and np.array_equal(ha.speed[:k1], hb.speed[:k1]))
        memo[key] = hit
    return hit


class SegmentCache:
    """The segments of one search, by (path of macro-action keys, rounded start state)."""

    def __init__(self, prediction: Prediction, params: "MCTSParams"):
        self.prediction = prediction
        self.params = params
        self._entries: dict = {}

    def entries(self, keys: tuple, state: AgentState) -> list[SegmentEntry]:
        """The entries simulated so far for this path of macro actions from this start state."""
        key = (keys, round(state.x, 2), round(state.y, 2), round(state.heading, 3), round(state.speed, 2))
        return self._entries.setdefault(key, [])

    def find(self, entries: list[SegmentEntry], choice) -> SegmentEntry | None:
        """The first of `entries` that serves sample `choice`, or None."""
        for entry in entries:
            if entry.matches(choice, self.prediction, self.params):
                return entry
        return None
