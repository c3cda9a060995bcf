"""A sensor with line of sight: the ego observes a vehicle only when enough of its outline is
visible from the ego's centre, other vehicles' boxes and the network's occluder polygons (e.g.
polyconvert's `building`s, read from SUMO's polygon domain) blocking the view.

Per step: sample points on every vehicle's box outline, one sight line from the ego to each,
and one vectorised test (map.geometry.segments_cross) of every sight line against the occluder
edges that meet the box around the ego and that vehicle (other vehicles' box sides, polygon
edges within reach); a vehicle's own box does not hide it. Vehicles with a
visible fraction of their outline points below `visible_fraction` are unseen.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from igp2_sumo.map.geometry import segments_cross
from igp2_sumo.sumo.observer import VAR_ANGLE, VAR_POSITION

#: A box's corners in order front left, front right, rear right, rear left: the sign of the half
#: length along the heading of each.
_ALONG = np.array([1.0, 1.0, -1.0, -1.0])[None, :, None]
#: across = (-sin, cos): the heading (cos, sin) reversed, times (-1, +1) per corner sign
_ACROSS = np.array([[-1.0, 1.0], [1.0, -1.0], [1.0, -1.0], [-1.0, 1.0]])[None, :, :]
_NEXT_CORNER = [1, 2, 3, 0]
_OWNER4 = np.repeat(np.arange(64), 4)       # owner of the 4 box sides of vehicle i, for up to 64


@dataclass(frozen=True)
class LineOfSightParams:
    """What blocks the ego's view and how much of a vehicle it must see."""

    occluders: tuple[str, ...] = ("building",)   # SUMO polygon types that block the view
    visible_fraction: float = 0.25               # share of outline points in sight to observe a vehicle
    points_per_side: int = 3                     # outline sample points per box side


class LineOfSight:
    """Which vehicles the ego cannot see; `read_occluders(sim)` once, then `unseen(...)` each step."""

    def __init__(self, params: LineOfSightParams = LineOfSightParams()):
        self.params = params
        self.edge_a = np.zeros((0, 2))     # occluder polygon edges [m]: from
        self.edge_b = np.zeros((0, 2))     # to
        self.polygons: list[str] = []      # ids of the occluder polygons read
        k = params.points_per_side
        # outline points as weights of the 4 corners: side j from corner j to j + 1
        w = np.zeros((4 * k, 4))
        for j in range(4):
            for i in range(k):
                w[j * k + i, j] = 1.0 - i / k
                w[j * k + i, (j + 1) % 4] += i / k
        self._weights = w

    def read_occluders(self, sim) -> None:
        """Read the edges of the SUMO polygons whose type is one of `params.occluders`."""
        types = set(self.params.occluders)
        a, b = [], []
        for pid in sim.polygon.getIDList():
            if sim.polygon.getType(pid) not in types:
                continue
            shape = np.asarray(sim.polygon.getShape(pid), dtype=float)[:, :2]
            if len(shape) < 2:
                continue
            if len(shape) > 2 and not np.allclose(shape[0], shape[-1]):
                shape = np.vstack([shape, shape[:1]])       # closed outline
            a.append(shape[:-1])
            b.append(shape[1:])
            self.polygons.append(pid)
        if a:
            self.edge_a, self.edge_b = np.vstack(a), np.vstack(b)

    def visible_fractions(self, eye, centres: np.ndarray, headings: np.ndarray, lengths: np.ndarray,
                          widths: np.ndarray) -> np.ndarray:
        """(n,) share of each box's outline points [0, 1] in sight from `eye` [m]."""
        n = len(centres)
        if n == 0:
            return np.zeros(0)
        eye = np.asarray(eye, dtype=float)
        # corners (n, 4, 2): centre + (+-half length) along the heading + (+-half width) across it
        cs = np.column_stack([np.cos(headings), np.sin(headings)])          # (n, 2) unit heading
        half_l, half_w = 0.5 * lengths[:, None, None], 0.5 * widths[:, None, None]
        corners = (centres[:, None, :] + half_l * _ALONG * cs[:, None, :]
                   + half_w * _ACROSS * cs[:, None, ::-1])
        points = self._weights @ corners                                     # (n, k, 2)
        k = points.shape[1]
        # candidate edges: every vehicle's box, and the occluder edges within reach of the eye
        near = None
        if len(self.edge_a):
            offsets = corners - eye
            reach = float(np.sqrt(np.max(np.einsum("nki,nki->nk", offsets, offsets))))
            near = _segments_near(eye, self.edge_a, self.edge_b, reach)
        edge_a = corners.reshape(n * 4, 2)
        edge_b = corners[:, _NEXT_CORNER].reshape(n * 4, 2)
        owner = _OWNER4[: 4 * n] if 4 * n <= len(_OWNER4) else np.repeat(np.arange(n), 4)
        if near is not None and near.any():
            edge_a = np.concatenate([edge_a, self.edge_a[near]])
            edge_b = np.concatenate([edge_b, self.edge_b[near]])
            owner = np.concatenate([owner, np.full(len(edge_a) - 4 * n, -1)])
        # an edge can only cross sight lines to a vehicle if it meets the box around the eye and it
        lo = np.minimum(corners.min(axis=1), eye)                            # (n, 2)
        hi = np.maximum(corners.max(axis=1), eye)
        e_lo, e_hi = np.minimum(edge_a, edge_b), np.maximum(edge_a, edge_b)   # (E, 2)
        meets = ((e_lo[None, :, 0] <= hi[:, None, 0]) & (e_hi[None, :, 0] >= lo[:, None, 0])
                 & (e_lo[None, :, 1] <= hi[:, None, 1]) & (e_hi[None, :, 1] >= lo[:, None, 1])
                 & (owner[None, :] != np.arange(n)[:, None]))                 # (n, E); own box excluded
        vehicle, edge = np.nonzero(meets)
        blocked = np.zeros(n * k, dtype=bool)
        if len(vehicle):
            line = (vehicle[:, None] * k + np.arange(k)).ravel()             # every sight line to it
            edge = np.repeat(edge, k)
            flat = points.reshape(n * k, 2)[line]
            hit = segments_cross(np.broadcast_to(eye, flat.shape), flat, edge_a[edge], edge_b[edge])
            blocked[line[hit]] = True
        return 1.0 - blocked.reshape(n, k).sum(axis=1) / k

    def unseen(self, eye, results: dict[str, dict], size) -> list[str]:
        """Ids of the vehicles in `results` (subscription values by id, ego excluded) that the
        ego at `eye` [m] cannot see; `size(id)` gives a vehicle's (length, width) [m]."""
        if not results or (len(results) == 1 and not len(self.edge_a)):
            return []       # nothing that could block the view
        ids = list(results)
        dims = np.array([size(vid) for vid in ids], dtype=float)
        headings = np.radians(90.0 - np.array([results[vid][VAR_ANGLE] for vid in ids], dtype=float))
        fronts = np.array([results[vid][VAR_POSITION][:2] for vid in ids], dtype=float)
        centres = fronts - (0.5 * dims[:, 0])[:, None] * np.stack([np.cos(headings), np.sin(headings)], axis=1)
        fractions = self.visible_fractions(eye, centres, headings, dims[:, 0], dims[:, 1])
        threshold = self.params.visible_fraction
        return [vid for vid, f in zip(ids, fractions.tolist()) if f < threshold - 1e-12]


def _segments_near(eye: np.ndarray, a: np.ndarray, b: np.ndarray, reach: float) -> np.ndarray:
    """(E,) whether each segment a-b may come within `reach` [m] of `eye` (its midpoint is within
    reach plus half its length)."""
    if len(a) == 0:
        return np.zeros(0, dtype=bool)
    mid = 0.5 * (a + b) - eye
    half2 = 0.25 * np.sum((b - a) ** 2, axis=1)
    d2 = np.sum(mid * mid, axis=1)
    # |mid| <= reach + half  <=>  d2 <= reach^2 + 2 reach half + half^2
    return d2 <= reach * reach + 2.0 * reach * np.sqrt(half2) + half2 + 1e-9
