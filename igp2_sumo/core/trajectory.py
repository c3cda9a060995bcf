"""Trajectories: a vehicle's states over time as numpy arrays, with derived kinematics.

All arrays have one entry per time step: t [s], x, y [m], heading [rad], speed [m/s],
acceleration [m/s^2]. Derived quantities (jerk, yaw rate, curvature, lateral jerk) are
finite differences over time or arc length.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from igp2_sumo.core.state import DEFAULT_DIMS, AgentState, VehicleDims
from igp2_sumo.map.geometry import wrap_angle


def _gradient(values: np.ndarray, coords: np.ndarray) -> np.ndarray:
    """d values / d coords, robust to 1 or 2 samples and repeated coordinates."""
    if len(values) < 2:
        return np.zeros_like(values)
    return _gradient_steps(values, _steps(coords))


def _steps(coords: np.ndarray) -> tuple:
    """(np.diff(coords), where it is usable as a divisor, the divisor): `_gradient`'s part that
    only depends on the coordinates, for several gradients over the same ones."""
    dc = coords[1:] - coords[:-1]
    ok = np.abs(dc) > 1e-9
    return dc, ok, np.where(ok, dc, 1.0)


def _gradient_steps(values: np.ndarray, steps: tuple) -> np.ndarray:
    """`_gradient` (len(values) >= 2) with the coordinates' `_steps`."""
    _, ok, divisor = steps
    dv = values[1:] - values[:-1]
    with np.errstate(divide="ignore", invalid="ignore"):
        seg = np.where(ok, dv / divisor, 0.0)
    out = np.empty_like(values)
    out[0] = seg[0]
    out[-1] = seg[-1]
    if len(values) > 2:
        out[1:-1] = 0.5 * (seg[:-1] + seg[1:])
    return out


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A vehicle's motion sampled at increasing times; immutable."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    speed: np.ndarray
    acceleration: np.ndarray
    dims: VehicleDims = field(default=DEFAULT_DIMS)

    def __post_init__(self):
        n = len(np.atleast_1d(self.t))
        for name in ("t", "x", "y", "heading", "speed", "acceleration"):
            arr = np.array(np.atleast_1d(getattr(self, name)), dtype=float)
            if len(arr) != n:
                raise ValueError(f"Trajectory.{name} has {len(arr)} entries, expected {n}")
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @classmethod
    def _own(cls, t, x, y, heading, speed, acceleration, dims) -> "Trajectory":
        """A trajectory of float64 1-D arrays of equal length that nobody else writes to (fresh
        results of numpy operations, or arrays already read-only): they are taken as they are
        and made read-only, instead of copied by `__post_init__`. The same values either way."""
        out = object.__new__(cls)
        setattr_ = object.__setattr__
        for name, arr in (("t", t), ("x", x), ("y", y), ("heading", heading), ("speed", speed),
                          ("acceleration", acceleration)):
            if arr.flags.writeable:
                arr.setflags(write=False)
            setattr_(out, name, arr)
        setattr_(out, "dims", dims)
        return out

    # -- construction -----------------------------------------------------------------------
    @classmethod
    def from_states(cls, states: list[AgentState]) -> "Trajectory":
        if not states:
            raise ValueError("a trajectory needs at least one state")
        return cls(
            t=np.array([s.time for s in states]),
            x=np.array([s.position[0] for s in states]),
            y=np.array([s.position[1] for s in states]),
            heading=np.array([s.heading for s in states]),
            speed=np.array([s.speed for s in states]),
            acceleration=np.array([s.acceleration for s in states]),
            dims=states[0].dims,
        )

    @classmethod
    def from_path(cls, xy: np.ndarray, speed: np.ndarray, t0: float = 0.0,
                  dims: VehicleDims = DEFAULT_DIMS, heading: np.ndarray | None = None) -> "Trajectory":
        """Time-parametrise a path (N, 2) [m] driven at speeds (N,) [m/s] (trapezoidal in time)."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        v = np.maximum(np.asarray(speed, dtype=float), 0.0)
        ds = np.linalg.norm(np.diff(xy, axis=0), axis=1)
        vm = 0.5 * (v[:-1] + v[1:])
        dt = np.where(vm > 1e-3, ds / np.maximum(vm, 1e-3), np.where(ds > 1e-6, ds / 1e-3, 0.0))
        t = t0 + np.concatenate([[0.0], np.cumsum(dt)])
        if heading is None:
            heading = path_heading(xy)
        acc = _gradient(v, t)
        return cls(t=t, x=xy[:, 0], y=xy[:, 1], heading=heading, speed=v, acceleration=acc, dims=dims)

    @classmethod
    def _along(cls, x: np.ndarray, y: np.ndarray, ds: np.ndarray, crawl: np.ndarray, heading: np.ndarray,
               speed: np.ndarray, t0: float, dims: VehicleDims) -> "Trajectory":
        """`from_path` of the points (x, y) with the path's parts precomputed (read-only arrays,
        shared by the trajectories along one path): ds = the distances between the points and
        crawl = np.where(ds > 1e-6, ds / 1e-3, 0.0). The same operations in the same order."""
        v = np.maximum(np.asarray(speed, dtype=float), 0.0)
        vm = 0.5 * (v[:-1] + v[1:])
        dt = np.where(vm > 1e-3, ds / np.maximum(vm, 1e-3), crawl)
        t = t0 + np.concatenate([[0.0], np.cumsum(dt)])
        acc = _gradient(v, t)
        return cls._own(t, x, y, heading, v, acc, dims)

    # -- basic properties -------------------------------------------------------------------
    def __len__(self) -> int:
        return len(self.t)

    @property
    def xy(self) -> np.ndarray:
        return np.column_stack([self.x, self.y])

    @property
    def start_time(self) -> float:
        return float(self.t[0])

    @property
    def end_time(self) -> float:
        return float(self.t[-1])

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0])

    def state(self, index: int) -> AgentState:
        return AgentState(time=float(self.t[index]), position=np.array([self.x[index], self.y[index]]),
                          heading=float(self.heading[index]), speed=float(self.speed[index]),
                          acceleration=float(self.acceleration[index]), dims=self.dims)

    @property
    def initial_state(self) -> AgentState:
        return self.state(0)

    @property
    def final_state(self) -> AgentState:
        return self.state(-1)

    @property
    def arc_length(self) -> np.ndarray:
        """Cumulative distance driven [m] at each sample."""
        return np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(self.x), np.diff(self.y)))])

    @property
    def path_length(self) -> float:
        return float(self.arc_length[-1])

    # -- derived kinematics -----------------------------------------------------------------
    @property
    def jerk(self) -> np.ndarray:
        """Longitudinal jerk [m/s^3]."""
        return _gradient(self.acceleration, self.t)

    @property
    def yaw_rate(self) -> np.ndarray:
        """Yaw rate [rad/s]."""
        return _gradient(np.unwrap(self.heading), self.t)

    @property
    def curvature(self) -> np.ndarray:
        """Path curvature [1/m] (heading change per metre driven)."""
        return _gradient(np.unwrap(self.heading), self.arc_length)

    @property
    def lateral_acceleration(self) -> np.ndarray:
        """Centripetal acceleration [m/s^2] = speed x yaw rate."""
        return self.speed * self.yaw_rate

    @property
    def lateral_jerk(self) -> np.ndarray:
        """Lateral jerk [m/s^3]."""
        return _gradient(self.lateral_acceleration, self.t)

    # -- time operations --------------------------------------------------------------------
    def _subset(self, mask_or_index) -> "Trajectory":
        return Trajectory(self.t[mask_or_index], self.x[mask_or_index], self.y[mask_or_index],
                          self.heading[mask_or_index], self.speed[mask_or_index],
                          self.acceleration[mask_or_index], self.dims)

    def at(self, time: float) -> AgentState:
        """State interpolated at a time [s] (clamped to the trajectory's span)."""
        tq = min(max(float(time), self.start_time), self.end_time)
        i = int(np.clip(np.searchsorted(self.t, tq, side="right") - 1, 0, max(len(self) - 2, 0)))
        if len(self) == 1:
            return self.state(0).replace(time=float(time))
        t0, t1 = self.t[i], self.t[i + 1]
        w = 0.0 if t1 <= t0 else (tq - t0) / (t1 - t0)
        dh = wrap_angle(self.heading[i + 1] - self.heading[i])
        return AgentState(
            time=float(time),
            position=np.array([self.x[i] + w * (self.x[i + 1] - self.x[i]),
                               self.y[i] + w * (self.y[i + 1] - self.y[i])]),
            heading=float(wrap_angle(self.heading[i] + w * dh)),
            speed=float(self.speed[i] + w * (self.speed[i + 1] - self.speed[i])),
            acceleration=float(self.acceleration[i] + w * (self.acceleration[i + 1] - self.acceleration[i])),
            dims=self.dims,
        )

    def resample(self, dt: float, start: float | None = None, end: float | None = None) -> "Trajectory":
        """The trajectory at a fixed time step dt [s] (linear interpolation, heading unwrapped)."""
        t0 = self.start_time if start is None else start
        t1 = self.end_time if end is None else end
        n = max(1, int(np.floor((t1 - t0) / dt + 1e-9)) + 1)
        tq = t0 + dt * np.arange(n)
        return self.sample(tq)

    def sample(self, times: np.ndarray) -> "Trajectory":
        """The trajectory at given times [s] (clamped to its span)."""
        tq = np.clip(np.asarray(times, dtype=float), self.start_time, self.end_time)
        if len(self) == 1:
            rep = lambda a: np.full(len(tq), a[0])  # noqa: E731
            return Trajectory(np.asarray(times, float), rep(self.x), rep(self.y), rep(self.heading),
                              rep(self.speed), rep(self.acceleration), self.dims)
        heading = wrap_angle(np.interp(tq, self.t, np.unwrap(self.heading)))
        if tq.ndim != 1:
            return Trajectory(np.asarray(times, float), np.interp(tq, self.t, self.x), np.interp(tq, self.t, self.y),
                              heading, np.interp(tq, self.t, self.speed),
                              np.interp(tq, self.t, self.acceleration), self.dims)
        return Trajectory._own(np.array(times, dtype=float), np.interp(tq, self.t, self.x),
                               np.interp(tq, self.t, self.y), heading, np.interp(tq, self.t, self.speed),
                               np.interp(tq, self.t, self.acceleration), self.dims)

    def slice(self, start: float | None = None, end: float | None = None) -> "Trajectory":
        """Samples with start <= t <= end [s]; at least one sample is kept."""
        lo = -np.inf if start is None else start
        hi = np.inf if end is None else end
        mask = (self.t >= lo - 1e-9) & (self.t <= hi + 1e-9)
        if not mask.any():
            return Trajectory.from_states([self.at(lo if start is not None else hi)])
        return self._subset(mask)

    def concat(self, other: "Trajectory") -> "Trajectory":
        """This trajectory followed by `other`; other's samples at or before our end are dropped."""
        keep = other.t > self.end_time + 1e-9
        return Trajectory._own(
            np.concatenate([self.t, other.t[keep]]), np.concatenate([self.x, other.x[keep]]),
            np.concatenate([self.y, other.y[keep]]), np.concatenate([self.heading, other.heading[keep]]),
            np.concatenate([self.speed, other.speed[keep]]),
            np.concatenate([self.acceleration, other.acceleration[keep]]), self.dims)

    def shifted(self, dt: float) -> "Trajectory":
        """The same motion with every time shifted by dt [s]."""
        return Trajectory._own(self.t + dt, self.x, self.y, self.heading, self.speed, self.acceleration, self.dims)

    def same_course(self, other: "Trajectory") -> bool:
        """Whether both end at the same time (1 ms) and place (5 cm) after the same path length
        (5 cm): the same plan, e.g. found twice by a search or re-evaluated from two starts."""
        return (abs(self.end_time - other.end_time) < 1e-3 and abs(self.path_length - other.path_length) < 0.05
                and float(np.hypot(self.x[-1] - other.x[-1], self.y[-1] - other.y[-1])) < 0.05)


def path_heading(xy: np.ndarray) -> np.ndarray:
    """Heading [rad] along a path of points (forward differences, last repeated)."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    if len(xy) < 2:
        return np.zeros(len(xy))
    d = np.diff(xy, axis=0)
    h = np.arctan2(d[:, 1], d[:, 0])
    # central directions for interior points keep the heading smooth along curves
    if len(h) > 1:
        mid = np.arctan2(np.sin(h[:-1]) + np.sin(h[1:]), np.cos(h[:-1]) + np.cos(h[1:]))
        return np.concatenate([[h[0]], mid, [h[-1]]])
    return np.array([h[0], h[0]])
