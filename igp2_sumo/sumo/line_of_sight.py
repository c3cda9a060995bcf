"""A sensor with line of sight: the ego observes a vehicle only when enough of its outline is
visible from the ego's centre, other vehicles' boxes and the network's occluder polygons (e.g.
polyconvert's `building`s, read from SUMO's polygon domain) blocking the view.

Per step: sample points on every vehicle's box outline, one sight line from the ego to each,
and one vectorised test of every sight line against every occluder edge near enough to matter
(map.geometry.sight_lines_blocked); a vehicle's own box does not hide it. Vehicles with a
visible fraction of their outline points below `visible_fraction` are unseen.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from igp2_sumo.map.geometry import box_corners, outline_points, sight_lines_blocked

#: TraCI variable ids of the observer's subscription (traci.constants).
_VAR_POSITION = 0x42
_VAR_ANGLE = 0x43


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
        k = 4 * self.params.points_per_side
        corners = box_corners(centres[:, 0], centres[:, 1], headings, lengths, widths)     # (n, 4, 2)
        points = outline_points(corners, self.params.points_per_side).reshape(n * k, 2)
        eye = np.asarray(eye, dtype=float)
        # vehicle edges (owner: the vehicle's index) and the occluder edges in reach (owner -1)
        veh_a = corners.reshape(n * 4, 2)
        veh_b = np.roll(corners, -1, axis=1).reshape(n * 4, 2)
        reach = float(np.max(np.hypot(*(points - eye).T)))
        mask = _segments_near(eye, self.edge_a, self.edge_b, reach)
        edge_a = np.vstack([veh_a, self.edge_a[mask]])
        edge_b = np.vstack([veh_b, self.edge_b[mask]])
        owner = np.concatenate([np.repeat(np.arange(n), 4), np.full(int(mask.sum()), -1)])
        blocked = sight_lines_blocked(eye, points, edge_a, edge_b)
        blocked &= owner[None, :] != np.repeat(np.arange(n), k)[:, None]
        return 1.0 - blocked.any(axis=1).reshape(n, k).mean(axis=1)

    def unseen(self, eye, results: dict[str, dict], size) -> list[str]:
        """Ids of the vehicles in `results` (subscription values by id, ego excluded) that the
        ego at `eye` [m] cannot see; `size(id)` gives a vehicle's (length, width) [m]."""
        if not results:
            return []
        ids = list(results)
        dims = np.array([size(vid) for vid in ids], dtype=float)
        angles = np.array([results[vid][_VAR_ANGLE] for vid in ids], dtype=float)
        headings = np.radians(90.0 - angles)
        fronts = np.array([results[vid][_VAR_POSITION][:2] for vid in ids], dtype=float)
        half = 0.5 * dims[:, 0]
        centres = fronts - half[:, None] * np.stack([np.cos(headings), np.sin(headings)], axis=1)
        fractions = self.visible_fractions(eye, centres, headings, dims[:, 0], dims[:, 1])
        threshold = self.params.visible_fraction
        return [vid for vid, f in zip(ids, fractions) if f < threshold - 1e-12]


def _segments_near(eye: np.ndarray, a: np.ndarray, b: np.ndarray, reach: float) -> np.ndarray:
    """(E,) whether each segment a-b comes within `reach` [m] of `eye`."""
    if len(a) == 0:
        return np.zeros(0, dtype=bool)
    d = b - a
    length2 = np.einsum("ij,ij->i", d, d)
    with np.errstate(divide="ignore", invalid="ignore"):
        w = np.clip(np.einsum("ij,ij->i", eye - a, d) / length2, 0.0, 1.0)
    w = np.where(length2 > 0, w, 0.0)
    closest = a + w[:, None] * d
    return np.hypot(*(closest - eye).T) <= reach + 1e-9 if math.isfinite(reach) else np.ones(len(a), dtype=bool)
