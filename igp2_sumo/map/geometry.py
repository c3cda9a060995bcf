"""Plane geometry every layer shares: angle wrapping, oriented-box overlap, time derivatives.

It sits at the bottom layer (no imports from the package) so that the map, the core types,
the planners and the bridge use one copy of each formula.
"""

from __future__ import annotations

import math

import numpy as np

_PI = math.pi
_TWO_PI = 2.0 * math.pi


# -- angles ------------------------------------------------------------------------------------
def wrap_angle(angle):
    """An angle [rad] (scalar or array) wrapped to (-pi, pi], the planner's heading range."""
    if isinstance(angle, (float, int)):
        return _PI - (_PI - angle) % _TWO_PI
    w = np.pi - np.mod(np.pi - np.asarray(angle, dtype=float), _TWO_PI)
    return float(w) if w.ndim == 0 else w


def wrap_angle_from_minus_pi(angle):
    """An angle [rad] (scalar or array) wrapped to [-pi, pi).

    The same wrap as `wrap_angle` but for the end point -pi, and rounded differently in the last
    bit: the vehicle model, the steering error and the heading tests of planning and goal
    recognition use this one, so their results stay those of the runs recorded so far."""
    if isinstance(angle, (float, int)):
        return (angle + _PI) % _TWO_PI - _PI
    w = (np.asarray(angle, dtype=float) + np.pi) % _TWO_PI - np.pi
    return float(w) if w.ndim == 0 else w


# -- oriented boxes (separating-axis test) -----------------------------------------------------
def box_corners(x, y, heading, length, width) -> np.ndarray:
    """Corners (..., 4, 2) [m] of boxes centred at (x, y) with the given heading [rad]."""
    x, y, heading, length, width = np.broadcast_arrays(*(np.asarray(a, dtype=float)
                                                         for a in (x, y, heading, length, width)))
    return _corners(x, y, heading, length, width)


def _corners(x: np.ndarray, y: np.ndarray, heading: np.ndarray, length, width) -> np.ndarray:
    """`box_corners` of arrays of one shape (length and width: that shape, or scalars)."""
    c, s = np.cos(heading), np.sin(heading)
    hl, hw = 0.5 * length, 0.5 * width
    ax = np.stack([c * hl, s * hl], axis=-1)          # half length along heading
    aw = np.stack([-s * hw, c * hw], axis=-1)         # half width across
    centre = np.stack([x, y], axis=-1)
    return np.stack([centre + ax + aw, centre + ax - aw, centre - ax - aw, centre - ax + aw], axis=-2)


def separating_axis_overlap(a_x, a_y, a_h, a_len, a_wid, b_x, b_y, b_h, b_len, b_wid) -> np.ndarray:
    """Overlap (M,) of M box pairs: 1-d arrays of length M (sizes may be scalars).

    Two rectangles are disjoint exactly when their projections onto one of the four edge
    normals (two per box) do not overlap; touching boxes overlap."""
    ca = _corners(a_x, a_y, a_h, a_len, a_wid)                                 # (M, 4, 2)
    cb = _corners(b_x, b_y, b_h, b_len, b_wid)
    cos_a, sin_a, cos_b, sin_b = np.cos(a_h), np.sin(a_h), np.cos(b_h), np.sin(b_h)
    axes = np.stack([
        np.stack([cos_a, sin_a], -1), np.stack([-sin_a, cos_a], -1),
        np.stack([cos_b, sin_b], -1), np.stack([-sin_b, cos_b], -1),
    ], axis=1)                                                                # (M, 4 axes, 2)
    pa = np.einsum("mkd,mcd->mkc", axes, ca)                                   # (M, axes, corners)
    pb = np.einsum("mkd,mcd->mkc", axes, cb)
    separated = (pa.max(-1) < pb.min(-1)) | (pb.max(-1) < pa.min(-1))          # (M, axes)
    return ~separated.any(-1)


def boxes_overlap(a_x, a_y, a_h, a_len, a_wid, b_x, b_y, b_h, b_len, b_wid) -> np.ndarray:
    """Elementwise overlap of box pairs (centres [m], headings [rad], full lengths and widths [m];
    all arguments broadcast together); True = the boxes touch or overlap.

    A bounding-circle test first discards pairs that are far apart; only the pairs left go
    through the separating-axis test."""
    arrays = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in
                                   (a_x, a_y, a_h, a_len, a_wid, b_x, b_y, b_h, b_len, b_wid)))
    shape = arrays[0].shape
    # work on 1-d views so that a single pair of scalars goes through the same code
    a_x, a_y, a_h, a_len, a_wid, b_x, b_y, b_h, b_len, b_wid = (a.reshape(-1) for a in arrays)
    result = np.zeros(a_x.shape, dtype=bool)
    reach = 0.5 * (np.hypot(a_len, a_wid) + np.hypot(b_len, b_wid))
    close = (a_x - b_x) ** 2 + (a_y - b_y) ** 2 <= reach ** 2
    if not close.any():
        return result.reshape(shape)
    idx = np.nonzero(close)
    result[idx] = separating_axis_overlap(a_x[idx], a_y[idx], a_h[idx], a_len[idx], a_wid[idx],
                                          b_x[idx], b_y[idx], b_h[idx], b_len[idx], b_wid[idx])
    return result.reshape(shape)


# -- derivatives -------------------------------------------------------------------------------
def time_derivative(values: np.ndarray, times: np.ndarray) -> np.ndarray:
    """d values / d t [unit/s] of samples at `times` [s] by finite differences (central inside,
    one-sided at the ends); steps with no time (stops, duplicates) count as 0."""
    out = np.zeros(len(values))
    if len(values) < 2:
        return out
    dt = np.diff(times)
    seg = np.where(dt > 1e-9, np.diff(values) / np.where(dt > 1e-9, dt, 1.0), 0.0)
    out[0], out[-1] = seg[0], seg[-1]
    out[1:-1] = 0.5 * (seg[:-1] + seg[1:])
    return out


# -- sight lines -------------------------------------------------------------------------------
def segments_cross(p0: np.ndarray, p1: np.ndarray, q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
    """(N,) whether each segment p0-p1 properly crosses q0-q1 (all (N, 2) [m]): the ends of each
    lie strictly on opposite sides of the other, so touching or collinear segments do not count."""
    r = p1 - p0
    s = q1 - q0
    a0, a1 = q0 - p0, q1 - p0
    side_q0 = r[:, 0] * a0[:, 1] - r[:, 1] * a0[:, 0]        # q0, q1 against the line p0-p1
    side_q1 = r[:, 0] * a1[:, 1] - r[:, 1] * a1[:, 0]
    side_p0 = s[:, 1] * a0[:, 0] - s[:, 0] * a0[:, 1]        # p0, p1 against the line q0-q1
    b1 = p1 - q0
    side_p1 = s[:, 0] * b1[:, 1] - s[:, 1] * b1[:, 0]
    return (side_q0 * side_q1 < 0.0) & (side_p0 * side_p1 < 0.0)
