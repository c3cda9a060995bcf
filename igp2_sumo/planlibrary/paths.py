"""Reference paths: points taken from lane geometry, smoothed with a spline (paper, III-A).

A `LaneSequence` chains lanes end to start so that a distance along the chain maps to a lane
and a point; `smooth_path` fits a cubic smoothing spline (scipy) through points and samples
it evenly, giving the reference path a maneuver hands to the controllers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import splev, splprep

from igp2_sumo.map.lane import Lane, TurnDirection
from igp2_sumo.map.polyline import Polyline

#: Spacing [m] of reference path samples.
PATH_SPACING = 1.0


def _slice_points(line: Polyline, s_start: float, s_end: float) -> np.ndarray:
    """`line.slice(s_start, s_end).points`, without building the Polyline (its segment tables are
    not needed here): the same points, repeated ones dropped the same way."""
    length = line.length
    s0 = max(0.0, min(s_start, length))
    s1 = max(s0, min(s_end, length))
    ss = line.s
    inner = line.points[(ss > s0) & (ss < s1)]
    pts = np.vstack([line.position_xy(s0), inner, line.position_xy(s1)])
    step = np.diff(pts, axis=0)
    moved = np.hypot(step[:, 0], step[:, 1]) > 1e-9
    if not moved.all():
        pts = pts[np.concatenate([[True], moved])]
    if len(pts) < 2:
        pts = np.vstack([pts[0], pts[0] + np.array([1e-3, 0.0])])
    return pts


@dataclass(frozen=True, eq=False)
class LaneSequence:
    """Lanes driven one after another; `offsets[i]` is where lane i starts along the chain [m]."""

    lanes: tuple[Lane, ...]

    @property
    def offsets(self) -> np.ndarray:
        return np.concatenate([[0.0], np.cumsum([lane.length for lane in self.lanes])])

    @property
    def length(self) -> float:
        return float(self.offsets[-1])

    def locate(self, s: float) -> tuple[Lane, float]:
        """The lane and the distance along it [m] at chain distance s (clamped)."""
        offsets = self.offsets
        i = int(np.clip(np.searchsorted(offsets, s, side="right") - 1, 0, len(self.lanes) - 1))
        return self.lanes[i], float(min(max(s - offsets[i], 0.0), self.lanes[i].length))

    def points(self, s_start: float, s_end: float) -> np.ndarray:
        """Centre-line points [m] between two chain distances, joints deduplicated."""
        out = []
        offsets = self.offsets
        for lane, off in zip(self.lanes, offsets[:-1]):
            lo, hi = max(s_start - off, 0.0), min(s_end - off, lane.length)
            if hi < lo:
                continue
            piece = _slice_points(lane.centre, lo, hi)
            if out and len(piece) and np.linalg.norm(out[-1][-1] - piece[0]) < 0.2:
                piece = piece[1:]
            if len(piece):
                out.append(piece)
        if not out:
            lane, s = self.locate(s_start)
            return lane.position(s)[None, :]
        return np.vstack(out)

    def speed_limits(self, s: np.ndarray) -> np.ndarray:
        """Lane speed limit [m/s] at chain distances s."""
        offsets = self.offsets
        idx = np.clip(np.searchsorted(offsets, s, side="right") - 1, 0, len(self.lanes) - 1)
        limits = np.array([lane.speed_limit for lane in self.lanes])
        return limits[idx]

    def local_coordinates(self, xy) -> tuple[float, float]:
        """(chain distance, lateral offset) [m] of a point: the nearest lane of the chain, by the
        distance to its centre line with the ends not extended (an extended line would claim
        every point further along a straight chain for its first lane). Chain distances are
        clamped to the chain."""
        best = None
        for lane, off in zip(self.lanes, self.offsets[:-1]):
            if best is not None and lane.centre.box_distance(xy) > best[2] + 1e-6:
                continue                         # farther than the best even at its bounding box
            s, d, dist, _ = lane.centre.locate(xy)
            if best is None or dist < best[2]:
                best = (off + min(max(s, 0.0), lane.length), d, dist)
        return best[0], best[1]


def smooth_path(points: np.ndarray, spacing: float = PATH_SPACING, smoothing: float = 0.05) -> Polyline:
    """A smoothing cubic spline through points [m], sampled every `spacing` m.

    `smoothing` is the allowed RMS deviation [m] from the points; the first and last points
    are kept exactly so that the path starts where the vehicle is.
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    if len(pts) >= 2:
        kept = [pts[0]]
        for p in pts[1:-1]:
            if np.linalg.norm(p - kept[-1]) > 0.3:
                kept.append(p)
        if np.linalg.norm(pts[-1] - kept[-1]) > 0.3 or len(kept) == 1:
            kept.append(pts[-1])
        else:
            kept[-1] = pts[-1]
        pts = np.array(kept)
    if len(pts) < 2:
        return Polyline(pts)
    # Densify long straight segments so the spline cannot bulge between sparse points.
    dense = [pts[0]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = int(np.ceil(np.linalg.norm(b - a) / 2.0))
        for k in range(1, n + 1):
            dense.append(a + (b - a) * k / n)
    dense = np.array(dense)
    length = float(np.sum(np.linalg.norm(np.diff(dense, axis=0), axis=1)))
    if len(dense) < 4 or length < 2 * spacing:
        return Polyline(dense)
    u = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(dense, axis=0), axis=1))])
    weights = np.ones(len(dense))
    weights[0] = weights[-1] = 100.0
    try:
        tck, _ = splprep([dense[:, 0], dense[:, 1]], u=u, w=weights, k=3,
                         s=len(dense) * smoothing ** 2, quiet=1)
    except Exception:
        return Polyline(dense)
    n = max(2, int(np.ceil(length / spacing)) + 1)
    uq = np.linspace(0.0, u[-1], n)
    x, y = splev(uq, tck)
    out = np.column_stack([x, y])
    out[0], out[-1] = dense[0], dense[-1]
    return Polyline(out)


def path_curvature(path: Polyline, window: float = 2.0) -> np.ndarray:
    """Curvature [1/m] at each path point: heading change over +-window metres."""
    pts = path.points
    if len(pts) < 3:
        return np.zeros(len(pts))
    seg = np.diff(pts, axis=0)
    h = np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))
    s_mid = 0.5 * (path.s[:-1] + path.s[1:])
    s = path.s
    lo = np.interp(s - window, s_mid, h)
    hi = np.interp(s + window, s_mid, h)
    span = np.clip(np.minimum(s + window, s_mid[-1]) - np.maximum(s - window, s_mid[0]), 1e-3, None)
    return np.abs(hi - lo) / span


def continuation(lane: Lane):
    """The link a vehicle keeps following at the end of `lane` without choosing: the only
    successor, else the one staying in the roundabout, else the single straight one; or None."""
    links = lane.successors
    if len(links) == 1:
        return links[0]
    if not links:
        return None
    if lane.in_roundabout:
        ring = [link for link in links if link.connection.to_lane.in_roundabout]
        if len(ring) == 1:
            return ring[0]
    straight = [link for link in links if link.direction is TurnDirection.STRAIGHT]
    return straight[0] if len(straight) == 1 else None


def flows_freely(connection) -> bool:
    """Whether vehicles drive through this connection without stopping for anyone: a priority
    link that yields to no other link and has no traffic light."""
    if connection.tls_id is not None or not connection.state.has_priority:
        return False
    junction = connection.junction
    return junction is None or not junction.prohibitors(connection)


def free_to_pass(link) -> bool:
    """A lane link a lane-follow may drive through from a normal lane: its connection flows
    freely (`flows_freely`)."""
    return flows_freely(link.connection)


def follow_lanes(start: Lane, max_length: float) -> list[Lane]:
    """Lanes ahead of `start` (inclusive) that a lane-follow drives, up to max_length [m] past
    the end of `start` (a vehicle may be anywhere on it).

    Inside a junction the chain follows the internal lanes out; at a lane end it continues
    only along `continuation` and only through links that need no yielding, so a
    lane-follow never crosses a junction where the vehicle might have to give way.
    """
    lanes = [start]
    length = 0.0
    while length < max_length:
        lane = lanes[-1]
        link = lane.successors[0] if lane.is_internal and lane.successors else continuation(lane)
        if link is None:
            break
        if not lane.is_internal and not free_to_pass(link):
            break
        if link.lane in lanes or any(nxt.lane is start for nxt in link.lane.successors):
            # never close a loop (a roundabout ring): a chain ending where it starts makes
            # projections near its start ambiguous
            break
        lanes.append(link.lane)
        length += link.lane.length
    return lanes


@dataclass(frozen=True, eq=False)
class SmoothedChain:
    """A lane chain's centre line fitted with a smoothing spline once, with speed limits along it."""

    lanes: tuple[Lane, ...]
    line: Polyline             # spline-smoothed centre line [m], PATH_SPACING apart
    limits: np.ndarray         # lane speed limit [m/s] at each point of `line`
    chain_length: float        # length of the raw chain [m] (LaneSequence.length)

    def to_line_s(self, chain_s: float) -> float:
        """Map a distance along the raw chain [m] to the smoothed line's arc length [m]."""
        if self.chain_length <= 1e-9:
            return 0.0
        return min(max(chain_s * self.line.length / self.chain_length, 0.0), self.line.length)


def smoothed_chain(lanes) -> SmoothedChain:
    """The spline-smoothed centre line of a chain of (at least one) lanes, built once per chain
    and kept on its first lane with the rest of the chain in the key: lanes compare by identity,
    so a chain's value is never another chain's, and it lives as long as the map's lanes."""
    lanes = tuple(lanes)
    return lanes[0].cached(("smoothed chain", lanes[1:]), lambda: _build_smoothed_chain(lanes))


def _build_smoothed_chain(lanes: tuple[Lane, ...]) -> SmoothedChain:
    seq = LaneSequence(lanes)
    line = smooth_path(seq.points(0.0, seq.length))
    scale = seq.length / line.length if line.length > 1e-9 else 1.0
    limits = seq.speed_limits(line.s * scale)
    return SmoothedChain(lanes, line, limits, seq.length)


def blend_weights(u: np.ndarray) -> np.ndarray:
    """Quintic smoothstep from 1 (u <= 0) to 0 (u >= 1): zero slope and curvature at both ends."""
    u = np.clip(u, 0.0, 1.0)
    return 1.0 - (10 * u ** 3 - 15 * u ** 4 + 6 * u ** 5)


def offset_path(chain: SmoothedChain, start_xy: np.ndarray, s_end: float, blend: float,
                spacing: float = PATH_SPACING, start_sd: tuple[float, float] | None = None
                ) -> tuple[Polyline, np.ndarray]:
    """A path from `start_xy` onto the chain's centre line up to line arc length s_end [m]: the
    start's lateral offset decays to zero over `blend` metres. Returns the path and, at each of
    its points, the lane speed limit [m/s]. `start_sd`: `chain.line.local_coordinates(start_xy)`
    when the caller has it already."""
    line = chain.line
    s0, d0 = line.local_coordinates(start_xy) if start_sd is None else start_sd
    s_end = max(min(s_end, line.length), s0 + 0.05)
    n = max(2, int(np.ceil((s_end - s0) / spacing)) + 1)
    s = np.linspace(s0, s_end, n)
    d = d0 * blend_weights((s - s0) / max(blend, 1e-3))
    pts = line.position(s, d)
    pts[0] = start_xy
    limits = np.interp(s, line.s, chain.limits)
    return Polyline(pts), limits
