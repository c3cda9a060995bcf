"""Velocity smoothing of A* plans, kept for reuse (paper, Section III-D: "apply velocity
smoothing"): `smooth_from` smooths one trajectory after a sample; `PiecewiseSmoother` smooths
a plan piece by piece between junction lines and keeps every piece; `reanchor` carries last
call's smoothed plan on from the vehicle's new state."""

from __future__ import annotations

import math

import numpy as np

from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.geometry import time_derivative
from igp2_sumo.planlibrary.velocity_smoother import SmootherParams, VelocitySmoother
from igp2_sumo.recognition.clock import ActivityClock
from igp2_sumo.recognition.lru import LRU


def smooth_from(smoother: VelocitySmoother | None, traj: Trajectory, from_index: int, clock: ActivityClock | None,
            tail_margin: float = 2.0) -> tuple[Trajectory, str]:
    """Velocity-smooth `traj` from `from_index` on.

    A plan usually ends in a long stretch at one constant target speed (the road to a goal at
    the end of the visible road). Smoothing cannot change that stretch (the speeds there are
    already at kappa and steady), so only the part up to `tail_margin` [s] after the last speed
    change is smoothed and the constant tail is re-attached, shifted to the new arrival time.
    This keeps the IPOPT problem short (it is most of the cost of goal recognition)."""
    anchor = max(from_index - 1, 0)
    if smoother is None or len(traj) - anchor < 2:
        return traj, "off"
    token = clock.start("smoothing") if clock is not None else None
    v = traj.speed
    changing = np.flatnonzero(np.abs(v[anchor:] - v[-1]) > 0.05)
    last_change = anchor + (int(changing[-1]) + 1 if len(changing) else 0)
    cut = int(np.searchsorted(traj.t, traj.t[min(last_change, len(traj) - 1)] + tail_margin))
    if v[-1] < 0.5 or cut >= len(traj) - 2 or cut - anchor < 2:
        out, res = smoother.smooth_trajectory(traj, from_index=from_index)
    else:
        head, res = smoother.smooth_trajectory(traj._subset(slice(0, cut + 1)), from_index=from_index)
        tail = traj._subset(slice(cut + 1, len(traj))).shifted(float(head.t[-1] - traj.t[cut]))
        out = head.concat(tail)
    if clock is not None:
        clock.stop(token)
        if res.n_solves > 0 or res.fallback:
            clock.smoothings += 1         # a plan that only stands needs no IPOPT run
    return out, ("converged" if res.converged and not res.fallback else f"fallback: {res.message}")


def smoothing_decay(params: SmootherParams) -> tuple[float, float]:
    """(r, dt): how the smoother lets a small speed offset at the start die out. Away from its
    constraints, argmin sum (v - kappa)^2 + lambda sum (dv)^2 with v_0 fixed answers an offset
    at the start with an offset shrinking by r = the root in (0, 1) of
    lambda r^2 - (1 + 2 lambda) r + lambda = 0 per time step dt."""
    lam = params.lambda_step
    if lam <= 0:
        return 0.0, params.dt
    b = 1.0 + 2.0 * lam
    return (b - math.sqrt(b * b - 4.0 * lam * lam)) / (2.0 * lam), params.dt


class PiecewiseSmoother:
    """Velocity smoothing of a plan piece by piece, each piece kept for reuse.

    The smoother solves rolling windows and keeps the first part of each; here the parts kept
    end where the plan's give-way and stop maneuvers end (at junction lines and stopping points,
    where the targets set the speed: the turn speed or standstill). Each piece is solved with
    the targets of the next `lookahead` [m] (further when a target ahead needs braking before
    the piece ends), from the speed the previous piece ended with. A piece is identified by its
    samples relative to its start (to 1 cm, 0.01 m/s, 0.01 s) and its start speed rounded to
    `speed_step` [m/s] (the first piece: `first_speed_step`); the rounding offset is let die
    out as the smoother would (`smoothing_decay`). Every piece after the first starts at a
    junction line, a fixed place on the map, at a speed the targets set: the same pieces come
    back for the same plan at the next planning steps, for the plans to other goals that share
    them and for other vehicles on the same roads; mostly only the first piece (from the
    vehicle's current state) is new. A piece whose key misses but whose rounded relative arc
    lengths are within `near_arc` [m] of a solved piece's, and whose rounded speed targets and
    relative times are within `near_value` (one rounding step), with the same start-speed key,
    end flag and number of samples, takes that solve (a vehicle creeping a few cm in a queue;
    noise flipping a rounding). Only real solves are candidates, so matches do not chain."""

    def __init__(self, smoother: VelocitySmoother, lookahead: float = 15.0, speed_step: float = 0.5,
                 first_speed_step: float = 0.01, size: int = 6000, near_arc: float = 0.05,
                 near_value: float = 0.011):
        self.smoother = smoother
        self.lookahead = lookahead
        self.speed_step = speed_step
        self.first_speed_step = first_speed_step
        self.memo = LRU(size)
        self.decay = smoothing_decay(smoother.params)
        # a piece within near_arc [m] of a solved one in every relative arc length, and within
        # near_value (one rounding step: 0.01 m/s, 0.01 s) in every speed target and relative
        # time, with the same start speed key, is taken from that solve (0: exact keys only)
        self.near_arc = near_arc
        self.near_value = near_value
        self._solved: dict = {}           # (v key, last, samples) -> [(key, arc, speeds, times)] of real solves

    def clear(self) -> None:
        self.memo.clear()
        self._solved.clear()

    def _near(self, shape, arc: np.ndarray, speeds: np.ndarray, times: np.ndarray):
        """A solved piece's memo entry close to this one (see `near_arc`), else None. Only
        pieces that were solved are candidates, so near matches do not chain into a drift."""
        found = self._solved.get(shape)
        if not found:
            return None
        alive = []
        hit = None
        for entry in found:
            value = self.memo.get(entry[0])
            if value is None:
                continue                  # evicted from the memo
            alive.append(entry)
            if (hit is None and np.max(np.abs(entry[1] - arc)) <= self.near_arc
                    and (len(speeds) == 0 or np.max(np.abs(entry[2] - speeds)) <= self.near_value)
                    and np.max(np.abs(entry[3] - times)) <= self.near_value):
                hit = value
        found[:] = alive
        return hit

    def _piece_end(self, arc: np.ndarray, kappa2: np.ndarray, cut: int, a_max: float) -> int:
        """Last sample a piece ending at `cut` is solved with: `lookahead` [m] beyond it, and
        further if a target ahead cannot be met braking at a_max from the target at `cut`."""
        n = len(arc)
        end = int(min(n - 1, np.searchsorted(arc, arc[cut] + self.lookahead)))
        ahead = kappa2[cut + 1:] + 2.0 * a_max * (arc[cut + 1:] - arc[cut])
        if len(ahead):
            j = int(np.argmin(ahead))
            if ahead[j] < kappa2[cut] - 1e-6:
                end = max(end, int(min(n - 1, np.searchsorted(arc, arc[cut + 1 + j] + self.lookahead))))
        return max(end, cut)

    def _standstills(self, traj: Trajectory, arc: np.ndarray) -> np.ndarray:
        """Per sample: whether the plan stands there (as the smoother sees a stop: a target
        speed at or below its stop speed, or a sample at the position of the next one, later)."""
        p = self.smoother.params
        still = np.asarray(traj.speed) <= p.stop_speed
        step = (np.diff(arc) <= p.same_point_tol) & (np.diff(traj.t) > 1e-9)
        still[:-1] |= step
        still[1:] |= step
        return still

    def _stop_ends(self, traj: Trajectory, arc: np.ndarray) -> list[int]:
        """Sample indices where a standstill (a wait at a line, a stop) ends and the plan
        drives on. The smoother solves the driving before and after a stop separately (a
        stop splits its segments), so ending a piece there changes nothing in the result; but
        the piece that ends standing needs no look-ahead, and the piece that departs starts
        at a fixed place at rest whatever the wait lasted, so it comes back from the memo."""
        still = self._standstills(traj, arc)
        return [int(j) for j in np.flatnonzero(still[:-1] & ~still[1:])]

    def smooth(self, traj: Trajectory, bounds, clock: ActivityClock | None = None) -> tuple[Trajectory, str]:
        """`traj` smoothed from its second sample on (the first is the vehicle's state); `bounds`
        are the sample indices where pieces end (`Plan.boundaries`); pieces also end where a
        standstill ends (`_stop_ends`)."""
        n = len(traj)
        if n < 2:
            return traj, "off"
        token = clock.start("smoothing") if clock is not None else None
        arc = traj.arc_length
        stops = self._stop_ends(traj, arc)
        standing = set(stops)
        cuts = [b for b in sorted(set(int(b) for b in bounds) | standing) if 0 < b < n - 1] + [n - 1]
        t_out = np.array(traj.t, dtype=float)
        v_out = np.array(traj.speed, dtype=float)
        a_out = np.array(traj.acceleration, dtype=float)
        r, step = self.decay
        fallback = ""
        start = 0
        kappa2 = np.square(np.asarray(traj.speed, dtype=float))
        a_max = self.smoother.params.a_max
        for cut in cuts:
            if cut == n - 1 or cut in standing:
                end = cut                 # the plan's end, or standing still: nothing ahead matters
            else:
                end = self._piece_end(arc, kappa2, cut, a_max)
            v0 = float(v_out[start])
            # the first piece starts at the vehicle's own speed (to 0.01 m/s: a creeping vehicle
            # repeats it), later ones at a coarser rounded one
            step_ = self.first_speed_step if start == 0 else self.speed_step
            v_key = round(v0 / step_) * step_
            piece = slice(start, end + 1)
            t_rel = traj.t[piece] - traj.t[start]
            r_arc = np.round(arc[piece] - arc[start], 2)
            r_speed = np.round(traj.speed[start + 1:end + 1], 2)
            r_t = np.round(t_rel, 2)
            key = (round(v_key, 6), cut == n - 1, r_arc.tobytes(), r_speed.tobytes(), r_t.tobytes())
            hit = self.memo.get(key)
            shape = (key[0], key[1], len(r_arc))
            if hit is None and self.near_arc > 0:
                hit = self._near(shape, r_arc, r_speed, r_t)
                if hit is not None:
                    self.memo.put(key, hit)   # an alias: the next exact lookup finds it
            elif hit is not None:
                self.memo.move_to_end(key)
            if hit is None:
                speeds = np.array(traj.speed[piece], dtype=float)
                speeds[0] = v_key
                sub = Trajectory(t_rel, traj.x[piece], traj.y[piece], traj.heading[piece], speeds,
                                 traj.acceleration[piece], traj.dims)
                smoothed, status = smooth_from(self.smoother, sub, 1, clock)
                hit = (np.array(smoothed.t), np.array(smoothed.speed), np.array(smoothed.acceleration), status)
                self.memo.put(key, hit)
                if self.near_arc > 0:
                    self._solved.setdefault(shape, []).append((key, r_arc, r_speed, r_t))
            else:
                if clock is not None:
                    clock.smoothings_reused += 1
            ht, hv, ha, status = hit
            if status != "converged" and not fallback:
                fallback = status
            m = cut - start
            rel = ht[1:m + 1]
            offset = (v0 - v_key) * np.power(r, rel / step) if r > 0 else 0.0
            keep = slice(start + 1, cut + 1)
            v_out[keep] = np.maximum(np.minimum(hv[1:m + 1] + offset, np.maximum(traj.speed[keep], hv[1:m + 1])), 0.0)
            t_out[keep] = t_out[start] + rel
            a_out[keep] = ha[1:m + 1]
            start = cut
        if clock is not None:
            clock.stop(token)
        out = Trajectory(t_out, traj.x, traj.y, traj.heading, v_out, a_out, traj.dims)
        return out, fallback or "converged"


def _arc_at(points: np.ndarray, arc: np.ndarray, xy: np.ndarray) -> tuple[float, float]:
    """(arc length [m] along a sampled path of the point nearest to xy, its distance [m])."""
    d = np.hypot(points[:, 0] - xy[0], points[:, 1] - xy[1])
    k = int(np.argmin(d))
    best = (float(arc[k]), float(d[k]))
    for j in (k - 1, k):
        if j < 0 or j + 1 >= len(points):
            continue
        seg = points[j + 1] - points[j]
        length2 = float(seg @ seg)
        if length2 < 1e-12:
            continue
        u = min(max(float((xy - points[j]) @ seg) / length2, 0.0), 1.0)
        foot = points[j] + u * seg
        dist = float(np.hypot(*(xy - foot)))
        if dist < best[1]:
            best = (float(arc[j] + u * (arc[j + 1] - arc[j])), dist)
    return best


def reanchor(new: Trajectory, previous: Trajectory, smoothed: Trajectory, decay: tuple[float, float],
             max_acceleration: float, start_tolerance: float = 1.5, speed_tolerance: float = 0.05,
             path_tolerance: float = 0.3, time_tolerance: float = 0.25, changed_length: float = 15.0
             ) -> tuple[Trajectory, Trajectory] | None:
    """Last call's smoothed plan carried over to the same plan from a new start, or None.

    `previous` is last call's open-loop trajectory of the plan and `smoothed` its smoothed
    version (same samples, new speeds and times); `new` is the plan's open-loop trajectory from
    the new start. When `new` follows `previous` (same path; the same open-loop speeds and the
    same time still to go after the first `changed_length` [m]) and the vehicle's speed is
    within `start_tolerance` [m/s] of what the smoothed plan predicted for where it is now,
    smoothing `new` gives last call's profile again, but for the start offset, which the
    smoother lets die out geometrically (`smoothing_decay`) as long as its acceleration limit
    does not bind. The result is that profile (never above `new`'s speeds, its targets) with
    the offset added, then last call's smoothed samples once the offset is gone. None when the
    plan changed (other path, another first maneuver, a wait that moved), the vehicle is off
    the predicted speed or the limit would bind. Returns (smoothed plan, its open-loop
    counterpart: the same samples with the open-loop speeds and times, to carry it on)."""
    n = len(new)
    if n < 3 or len(previous) < 3 or len(smoothed) != len(previous):
        return None
    arc_n = new.arc_length
    arc_p = previous.arc_length
    if arc_n[-1] < 5.0:
        return None
    # Align the two paths past the start (where the new plan may still be blending in).
    probe = int(min(np.searchsorted(arc_n, min(changed_length, 0.5 * arc_n[-1])), n - 1))
    pts_p = np.column_stack([previous.x, previous.y])
    arc_probe, dist = _arc_at(pts_p, arc_p, np.array([new.x[probe], new.y[probe]]))
    if dist > path_tolerance:
        return None
    delta = arc_probe - float(arc_n[probe])
    q = arc_n + delta
    if delta < -path_tolerance or abs(q[-1] - arc_p[-1]) > 1.5:
        return None
    inside = q <= arc_p[-1]
    tail = np.flatnonzero(inside & (np.arange(n) >= probe))
    if len(tail) < 2:
        return None
    qi = q[tail]
    if np.max(np.hypot(np.interp(qi, arc_p, previous.x) - new.x[tail],
                       np.interp(qi, arc_p, previous.y) - new.y[tail])) > path_tolerance:
        return None
    # The open-loop speeds agree from m0 on, which must be near the start.
    idx_inside = np.flatnonzero(inside)
    v_prev = np.interp(q[inside], arc_p, previous.speed)
    differ = np.flatnonzero(np.abs(new.speed[inside] - v_prev) > speed_tolerance)
    if not len(differ):
        m0 = int(idx_inside[0])
    elif differ[-1] + 1 < len(idx_inside):
        m0 = int(idx_inside[int(differ[-1]) + 1])
    else:
        return None
    if m0 >= n - 1 or arc_n[m0] > changed_length:
        return None
    # ... and so does the time still to go (a wait ahead that moved would show here).
    t_prev_m0 = float(np.interp(q[m0], arc_p, previous.t))
    if abs((new.t[-1] - new.t[m0]) - (previous.t[-1] - t_prev_m0)) > time_tolerance:
        return None
    # Last call's smoothed speeds where the new samples are, plus the decaying start offset.
    c = np.interp(np.minimum(q, arc_p[-1]), arc_p, smoothed.speed)
    offset = float(new.speed[0] - c[0])
    if abs(offset) > start_tolerance:
        return None
    r, step = decay
    v = c.copy()
    t_rel = np.array(new.t - new.t[0])
    for _ in range(2):                    # times depend on the speeds: one fixed-point refinement
        v = np.minimum(new.speed, c + offset * np.power(r, t_rel / step))
        v[0] = new.speed[0]
        vm = np.maximum(0.5 * (v[:-1] + v[1:]), 1e-3)
        t_rel = np.concatenate([[0.0], np.cumsum(np.diff(arc_n) / vm)])
    faded = np.flatnonzero((np.abs(offset) * np.power(r, t_rel / step) < 0.01) & (np.arange(n) >= max(m0, 1)))
    if not len(faded):
        return None
    join = int(faded[0])
    if join >= n - 1 or np.any(np.diff(arc_n[:join + 1]) < 1e-6):
        return None                       # a stop or a wait in the part that changed: smooth it properly
    t_head = new.t[0] + t_rel[:join + 1]
    if np.max(np.abs(np.diff(v[:join + 1]) / np.maximum(np.diff(t_head), 1e-6))) > 0.9 * max_acceleration:
        return None                       # the acceleration limit would bind: the offset would not die out so
    free = c[1:join + 1] + offset * np.power(r, t_rel[1:join + 1] / step)
    if np.any(new.speed[1:join + 1] < free - 1e-6):
        return None                       # the new targets bind (a ramp from another start speed)
    # Tail: last call's smoothed samples from the one at `join` on, shifted to continue in time.
    k = int(np.searchsorted(arc_p, q[join] - 1e-6))
    if k >= len(previous) - 1:
        return None
    ds_join = float(np.hypot(smoothed.x[k] - new.x[join - 1], smoothed.y[k] - new.y[join - 1]))
    v_join = max(0.5 * (v[join - 1] + float(smoothed.speed[k])), 1e-3)
    shift = t_head[join - 1] + ds_join / v_join - float(smoothed.t[k])
    t = np.concatenate([t_head[:join], smoothed.t[k:] + shift])
    if np.any(np.diff(t) < -1e-9):
        return None
    speed = np.concatenate([v[:join], smoothed.speed[k:]])
    head_acc = time_derivative(v[:join + 1], t_head)[:join]
    head_acc[0] = new.acceleration[0]
    acc = np.concatenate([head_acc, smoothed.acceleration[k:]])
    x = np.concatenate([new.x[:join], smoothed.x[k:]])
    y = np.concatenate([new.y[:join], smoothed.y[k:]])
    heading = np.concatenate([new.heading[:join], smoothed.heading[k:]])
    out = Trajectory(t, x, y, heading, speed, acc, new.dims)
    t_open = np.concatenate([new.t[:join], previous.t[k:] + (float(new.t[join]) - float(previous.t[k]))])
    if np.any(np.diff(t_open) < -1e-9):
        return None
    open_loop = Trajectory(t_open, x, y, heading, np.concatenate([new.speed[:join], previous.speed[k:]]),
                           np.concatenate([new.acceleration[:join], previous.acceleration[k:]]), new.dims)
    return out, open_loop


__all__ = ["PiecewiseSmoother", "reanchor", "smooth_from", "smoothing_decay"]
