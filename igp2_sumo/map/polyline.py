"""A 2-D polyline with arc-length (Frenet) coordinates, the geometry under every lane and path.

`s` is the distance along the line [m] from its first point, `d` the signed lateral offset
[m], positive to the left of the direction of travel. Points before the start or past the end
are handled by extending the first and last segments, so `position(*local_coordinates(p)) == p`
holds for every point that lies beside the line.
"""

from __future__ import annotations

import math
from bisect import bisect_right

import numpy as np

from igp2_sumo.map.memo import DerivedValueMemo


def point_xy(xy) -> tuple[float, float]:
    """A point given as a 2-sequence or a (2,) array, as two Python floats."""
    if isinstance(xy, np.ndarray):
        x, y = (xy if xy.shape == (2,) else np.asarray(xy, dtype=float).reshape(2)).tolist()
    else:
        x, y = xy
    return float(x), float(y)


class Polyline(DerivedValueMemo):
    """An immutable polyline of (N, 2) points [m] with vectorised projection; `cached(key, build)`
    keeps values derived from the line with it (e.g. the speed-independent samples of a
    trajectory along it)."""

    __slots__ = ("points", "s", "length", "_seg_start", "_seg_vec", "_seg_len", "_seg_dir",
                 "_seg_heading", "_box", "_plain", "_memo")

    def __init__(self, points: np.ndarray):
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        if len(pts) >= 2:
            step = np.diff(pts, axis=0)
            moved = np.hypot(step[:, 0], step[:, 1]) > 1e-9
            if not moved.all():                       # drop repeated points
                pts = pts[np.concatenate([[True], moved])]
        if len(pts) < 2:
            # A degenerate lane (a single point): give it a tiny length so that
            # heading and projection stay defined.
            base = pts[0] if len(pts) else np.zeros(2)
            pts = np.vstack([base, base + np.array([1e-3, 0.0])])
        pts.setflags(write=False)
        self.points = pts
        vec = np.diff(pts, axis=0)
        seg_len = np.hypot(vec[:, 0], vec[:, 1])
        s = np.concatenate([[0.0], np.cumsum(seg_len)])
        s.setflags(write=False)
        self.s = s
        self.length = float(s[-1])
        self._seg_start = pts[:-1]
        self._seg_vec = vec
        self._seg_len = seg_len
        self._seg_dir = vec / seg_len[:, None]
        self._seg_heading = np.arctan2(vec[:, 1], vec[:, 0])
        self._box = None
        self._plain = None
        self._memo = None

    def __len__(self) -> int:
        return len(self.points)

    # -- projection -------------------------------------------------------------------------
    def project(self, xy) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Closest segment for each point: (s [m], d [m], distance [m]), each shaped like xy[..., 0]."""
        p = np.asarray(xy, dtype=float)
        flat = p.reshape(-1, 2)
        rel = flat[:, None, :] - self._seg_start[None, :, :]          # (M, S, 2)
        t = np.einsum("msk,sk->ms", rel, self._seg_dir)               # along each segment
        lo = np.zeros_like(self._seg_len)
        hi = self._seg_len.copy()
        lo[0] = -np.inf                                               # extend the first segment back
        hi[-1] = np.inf                                               # and the last one forward
        tc = np.clip(t, lo, hi)
        foot = self._seg_start[None] + tc[..., None] * self._seg_dir[None]
        dist2 = np.sum((flat[:, None, :] - foot) ** 2, axis=2)
        best = np.argmin(dist2, axis=1)
        rows = np.arange(len(flat))
        tb = tc[rows, best]
        relb = rel[rows, best]
        dirb = self._seg_dir[best]
        d = dirb[:, 0] * relb[:, 1] - dirb[:, 1] * relb[:, 0]
        s = self.s[best] + tb
        dist = np.sqrt(dist2[rows, best])
        shape = p.shape[:-1]
        return s.reshape(shape), d.reshape(shape), dist.reshape(shape)

    def locate(self, xy) -> tuple[float, float, float, float]:
        """One point in one pass: (s [m], d [m]) as `project` gives them, the distance [m] to the
        line with ends not extended (as `distance`), and the heading [rad] at s clamped to the line."""
        x, y = point_xy(xy)
        return self.locate_xy(x, y)

    def locate_xy(self, x: float, y: float) -> tuple[float, float, float, float]:
        """`locate` of the point (x, y) given as Python floats.

        Lanes have a handful of segments, so this loops over them in plain floats (numpy's
        per-call cost was most of the time) with the same operations in the same order as the
        array version had: the same floats come out."""
        plain = self._plain
        if plain is None:
            plain = self._plain_geometry()
        segments, s_at, headings = plain
        last = len(segments) - 1
        dist2 = math.inf          # nearest segment, ends not extended
        best_gap2 = math.inf      # nearest segment, first and last extended (first index wins ties)
        best = -1
        best_t = best_rx = best_ry = best_ux = best_uy = 0.0
        for i, (sx, sy, ux, uy, length) in enumerate(segments):
            rx = x - sx
            ry = y - sy
            t = rx * ux + ry * uy
            tc = t if t > 0.0 else 0.0
            if tc > length:
                tc = length
            ex = rx - tc * ux
            ey = ry - tc * uy
            gap2 = ex * ex + ey * ey
            if gap2 < dist2:
                dist2 = gap2
            if (i == 0 and t < 0.0) or (i == last and t > length):
                tc = t
                ex = rx - t * ux
                ey = ry - t * uy
                gap2 = ex * ex + ey * ey
            if gap2 < best_gap2 or best < 0:
                best_gap2, best, best_t = gap2, i, tc
                best_rx, best_ry, best_ux, best_uy = rx, ry, ux, uy
        s = s_at[best] + best_t
        d = best_ux * best_ry - best_uy * best_rx
        segment = bisect_right(s_at, min(max(s, 0.0), self.length)) - 1
        heading = headings[min(max(segment, 0), last)]
        return s, d, math.sqrt(dist2), heading

    def _plain_geometry(self):
        """Per-segment (start x, start y, unit x, unit y, length), the s of every point and the
        segment headings, as Python floats (built on the first plain-float query)."""
        start, direction = self._seg_start, self._seg_dir
        segments = tuple(zip(start[:, 0].tolist(), start[:, 1].tolist(), direction[:, 0].tolist(),
                             direction[:, 1].tolist(), self._seg_len.tolist()))
        plain = self._plain = (segments, self.s.tolist(), self._seg_heading.tolist())
        return plain

    def project_xy(self, x: float, y: float) -> tuple[float, float, float]:
        """`project` of one point (x, y) given as Python floats: (s [m], d [m], distance [m]), with
        the first and last segments extended and the first nearest segment, by the same float
        operations on the segments (the same floats come out)."""
        plain = self._plain
        if plain is None:
            plain = self._plain_geometry()
        segments, s_at, _ = plain
        last = len(segments) - 1
        best_gap2 = math.inf
        best = -1
        best_t = best_rx = best_ry = best_ux = best_uy = 0.0
        for i, (sx, sy, ux, uy, length) in enumerate(segments):
            rx = x - sx
            ry = y - sy
            t = rx * ux + ry * uy
            tc = t
            if i > 0 and tc < 0.0:
                tc = 0.0
            if i < last and tc > length:
                tc = length
            ex = x - (sx + tc * ux)
            ey = y - (sy + tc * uy)
            gap2 = ex * ex + ey * ey
            if gap2 < best_gap2 or best < 0:
                best_gap2, best, best_t = gap2, i, tc
                best_rx, best_ry, best_ux, best_uy = rx, ry, ux, uy
        return s_at[best] + best_t, best_ux * best_ry - best_uy * best_rx, math.sqrt(best_gap2)

    def position_xy(self, s: float) -> tuple[float, float]:
        """`position(s)` of one arc length [m] (d = 0) as Python floats: the same segment (the
        last one starting at or before s, clamped) and the same operations."""
        plain = self._plain
        if plain is None:
            plain = self._plain_geometry()
        segments, s_at, _ = plain
        i = min(max(bisect_right(s_at, s) - 1, 0), len(segments) - 1)
        sx, sy, ux, uy, _ = segments[i]
        along = s - s_at[i]
        return (sx + along * ux) + 0.0 * -uy, (sy + along * uy) + 0.0 * ux

    def box(self) -> tuple[float, float, float, float]:
        """(min x, min y, max x, max y) [m] of the line's points."""
        box = self._box
        if box is None:
            lo, hi = self.points.min(axis=0), self.points.max(axis=0)
            box = self._box = (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))
        return box

    def box_distance(self, xy) -> float:
        """Distance [m] from a point to the bounding box of the line's points: a lower bound of
        its distance to the line (cheap, for skipping lines that cannot be the nearest)."""
        box = self._box or self.box()
        x, y = float(xy[0]), float(xy[1])
        dx = box[0] - x if x < box[0] else (x - box[2] if x > box[2] else 0.0)
        dy = box[1] - y if y < box[1] else (y - box[3] if y > box[3] else 0.0)
        return (dx * dx + dy * dy) ** 0.5

    def local_coordinates(self, xy) -> tuple[np.ndarray | float, np.ndarray | float]:
        """(s, d) of a point or an (M, 2) array of points [m]."""
        if isinstance(xy, tuple) and len(xy) == 2 or isinstance(xy, np.ndarray) and xy.shape == (2,):
            s, d, _ = self.project_xy(*point_xy(xy))
            return s, d
        s, d, _ = self.project(xy)
        if np.ndim(s) == 0:
            return float(s), float(d)
        return s, d

    def distance(self, xy) -> np.ndarray | float:
        """Unsigned distance [m] from the point(s) to the line (ends not extended)."""
        p = np.asarray(xy, dtype=float)
        flat = p.reshape(-1, 2)
        rel = flat[:, None, :] - self._seg_start[None, :, :]
        t = np.clip(np.einsum("msk,sk->ms", rel, self._seg_dir), 0.0, self._seg_len)
        foot = self._seg_start[None] + t[..., None] * self._seg_dir[None]
        dist = np.sqrt(np.min(np.sum((flat[:, None, :] - foot) ** 2, axis=2), axis=1))
        return float(dist[0]) if p.ndim == 1 else dist.reshape(p.shape[:-1])

    # -- evaluation -------------------------------------------------------------------------
    def _segment_of(self, s) -> np.ndarray:
        return np.clip(np.searchsorted(self.s, s, side="right") - 1, 0, len(self._seg_len) - 1)

    def position(self, s, d=0.0) -> np.ndarray:
        """World point(s) [m] at arc length s and lateral offset d (left positive)."""
        s_arr = np.asarray(s, dtype=float)
        i = self._segment_of(s_arr)
        along = s_arr - self.s[i]
        direction = self._seg_dir[i]
        normal = np.stack([-direction[..., 1], direction[..., 0]], axis=-1)
        d_arr = np.asarray(d, dtype=float)
        return self._seg_start[i] + along[..., None] * direction + d_arr[..., None] * normal

    def heading_at(self, s) -> np.ndarray | float:
        """Heading [rad] of the segment at arc length s."""
        h = self._seg_heading[self._segment_of(np.asarray(s, dtype=float))]
        return float(h) if np.ndim(h) == 0 else h

    def slice(self, s_start: float, s_end: float) -> "Polyline":
        """The part of the line between two arc lengths [m] (clamped to the line)."""
        s0 = max(0.0, min(s_start, self.length))
        s1 = max(s0, min(s_end, self.length))
        inner = self.points[(self.s > s0) & (self.s < s1)]
        return Polyline(np.vstack([self.position(s0), inner, self.position(s1)]))

    def resampled(self, spacing: float) -> np.ndarray:
        """Points every `spacing` metres along the line, both ends included."""
        n = max(2, int(np.ceil(self.length / spacing)) + 1)
        return self.position(np.linspace(0.0, self.length, n))
