"""Collision checks between oriented boxes: a full separating-axis test, vectorised over
time steps and vehicles.

Two rectangles are disjoint exactly when their projections onto one of the four edge
normals (two per box) do not overlap. A cheap bounding-circle test first discards pairs
that are far apart; only the pairs left go through the separating-axis test.
"""

from __future__ import annotations

import numpy as np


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


def _separating_axis_overlap(a_x, a_y, a_h, a_len, a_wid, b_x, b_y, b_h, b_len, b_wid) -> np.ndarray:
    """Overlap (M,) of M box pairs by the separating-axis test: 1-d arrays of length M (sizes may
    be scalars)."""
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
    """Elementwise overlap of box pairs (all arguments broadcast together); True = collision."""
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
    result[idx] = _separating_axis_overlap(a_x[idx], a_y[idx], a_h[idx], a_len[idx], a_wid[idx],
                                           b_x[idx], b_y[idx], b_h[idx], b_len[idx], b_wid[idx])
    return result.reshape(shape)


def first_collision(ego_xy: np.ndarray, ego_heading: np.ndarray, ego_length: float, ego_width: float,
                    others_xy: np.ndarray, others_heading: np.ndarray, others_length: np.ndarray,
                    others_width: np.ndarray) -> tuple[int, int] | None:
    """(time index, vehicle index) of the first overlap between the ego over T steps and
    N others over the same T steps, or None. Shapes: ego (T, 2)/(T,), others (N, T, 2)/(N, T).

    The bounding-circle test runs on the (N, T) grid directly (no broadcast copies of the
    sizes); the separating-axis test only on the pairs whose circles touch."""
    if others_xy.shape[0] == 0 or len(ego_xy) == 0:
        return None
    ego_x, ego_y = ego_xy[:, 0], ego_xy[:, 1]
    length = np.asarray(others_length, dtype=float)
    width = np.asarray(others_width, dtype=float)
    reach = 0.5 * (np.hypot(float(ego_length), float(ego_width)) + np.hypot(length, width))   # (N,)
    close = (ego_x - others_xy[..., 0]) ** 2 + (ego_y - others_xy[..., 1]) ** 2 <= (reach ** 2)[:, None]
    vehicle, step = np.nonzero(close)                                      # row-major: by vehicle
    if not len(step):
        return None
    ego_h = np.asarray(ego_heading, dtype=float)
    hit = _separating_axis_overlap(ego_x[step], ego_y[step], ego_h[step], float(ego_length), float(ego_width),
                                   others_xy[vehicle, step, 0], others_xy[vehicle, step, 1],
                                   others_heading[vehicle, step], length[vehicle], width[vehicle])
    if not hit.any():
        return None
    vehicle, step = vehicle[hit], step[hit]
    t = int(step.min())
    return t, int(vehicle[step == t].min())
