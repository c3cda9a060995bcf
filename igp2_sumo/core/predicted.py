"""Other vehicles' future motion on a common time grid, as arrays for fast lookups.

Both open-loop planning (constant-velocity predictions) and MCTS rollouts (sampled goal
trajectories) describe the non-ego vehicles the same way: positions (N, T, 2), headings and
speeds (N, T) at times t0 + k dt. Past the end of a vehicle's trajectory it keeps going
straight at its final speed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.geometry import wrap_angle


@dataclass(frozen=True, eq=False)
class PredictedAgents:
    """N vehicles over T time steps: xy [m], heading [rad], speed [m/s], sizes [m]."""

    ids: tuple[str, ...]
    t0: float
    dt: float
    xy: np.ndarray          # (N, T, 2)
    heading: np.ndarray     # (N, T)
    speed: np.ndarray       # (N, T)
    length: np.ndarray      # (N,)
    width: np.ndarray       # (N,)
    lane_ids: tuple = ()    # lane id of each vehicle now (or None), for give-way relevance
    # Several rows may be alternative hypotheses for one vehicle (same id); `weights` are
    # their probabilities (summing to 1 per vehicle). None means one certain row per vehicle.
    weights: np.ndarray | None = None
    # Rows that are named hypotheses (MCTS samples, `planning.predictors.SampledAgents`): a key
    # per row, and a memo shared by every sample of one prediction, so that work on one row (its
    # projection onto a path, its relevance to a give-way) is done once per hypothesis. Empty
    # keys / None: nothing is shared.
    row_keys: tuple = ()
    memo: dict | None = None

    def weight_of(self, row: int) -> float:
        return 1.0 if self.weights is None else float(self.weights[row])

    @property
    def count(self) -> int:
        return len(self.ids)

    @property
    def steps(self) -> int:
        return self.xy.shape[1] if self.xy.ndim == 3 else 0

    def index(self, time: float) -> int:
        """Grid index of a time [s] (clamped at the start)."""
        return max(0, int(round((time - self.t0) / self.dt)))

    def extended(self, steps: int) -> "PredictedAgents":
        """The same prediction covering at least `steps` grid steps (constant velocity past the end)."""
        if self.steps >= steps or self.count == 0:
            return self
        extra = steps - self.steps
        k = np.arange(1, extra + 1) * self.dt
        h = self.heading[:, -1]
        v = self.speed[:, -1]
        direction = np.stack([np.cos(h), np.sin(h)], axis=-1)                 # (N, 2)
        tail = self.xy[:, -1:, :] + (v[:, None, None] * k[None, :, None]) * direction[:, None, :]
        return PredictedAgents(
            self.ids, self.t0, self.dt,
            np.concatenate([self.xy, tail], axis=1),
            np.concatenate([self.heading, np.repeat(h[:, None], extra, axis=1)], axis=1),
            np.concatenate([self.speed, np.repeat(v[:, None], extra, axis=1)], axis=1),
            self.length, self.width, self.lane_ids, self.weights)

    def window(self, k0: int, k1: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """xy (N, K, 2), heading (N, K), speed (N, K) for grid steps k0 <= k < k1.

        Windows past the end come from one longer extension kept on the object (grown by
        doubling): every step of the constant-velocity tail depends only on its own index, so
        they are the values `extended(k1)` would give, without rebuilding the tail per call."""
        p = self
        if k1 > self.steps and self.count:
            p = getattr(self, "_tail", None)
            if p is None or p.steps < k1:
                p = self.extended(max(k1, 2 * (p.steps if p is not None else self.steps)))
                object.__setattr__(self, "_tail", p)
        return p.xy[:, k0:k1], p.heading[:, k0:k1], p.speed[:, k0:k1]

    def without(self, agent_id: str) -> "PredictedAgents":
        keep = [i for i, a in enumerate(self.ids) if a != agent_id]
        return self.subset(keep)

    def subset(self, indices) -> "PredictedAgents":
        idx = np.asarray(indices, dtype=int)
        lanes = tuple(self.lane_ids[i] for i in idx) if self.lane_ids else ()
        weights = None if self.weights is None else self.weights[idx]
        return PredictedAgents(tuple(self.ids[i] for i in idx), self.t0, self.dt, self.xy[idx],
                               self.heading[idx], self.speed[idx], self.length[idx], self.width[idx], lanes,
                               weights)

    @classmethod
    def empty(cls, t0: float = 0.0, dt: float = 0.1) -> "PredictedAgents":
        return cls((), t0, dt, np.zeros((0, 1, 2)), np.zeros((0, 1)), np.zeros((0, 1)),
                   np.zeros(0), np.zeros(0), ())

    @classmethod
    def from_trajectories(cls, ids, trajectories: list[Trajectory], t0: float, dt: float, steps: int,
                          lane_ids=(), weights=None) -> "PredictedAgents":
        """Sample trajectories on the grid t0 + k dt, k < steps (constant velocity past their end)."""
        if not trajectories:
            return cls.empty(t0, dt)
        times = t0 + dt * np.arange(steps)
        xy = np.empty((len(trajectories), steps, 2))
        heading = np.empty((len(trajectories), steps))
        speed = np.empty((len(trajectories), steps))
        for i, traj in enumerate(trajectories):
            tq = np.clip(times, traj.t[0], traj.t[-1])
            if len(traj) > 1:
                xy[i, :, 0] = np.interp(tq, traj.t, traj.x)
                xy[i, :, 1] = np.interp(tq, traj.t, traj.y)
                heading[i] = np.interp(tq, traj.t, np.unwrap(traj.heading))
                speed[i] = np.interp(tq, traj.t, traj.speed)
            else:
                xy[i] = [traj.x[0], traj.y[0]]
                heading[i] = traj.heading[0]
                speed[i] = traj.speed[0]
            beyond = times > traj.t[-1]
            if beyond.any():
                extra = (times[beyond] - traj.t[-1]) * traj.speed[-1]
                xy[i, beyond, 0] = traj.x[-1] + extra * np.cos(traj.heading[-1])
                xy[i, beyond, 1] = traj.y[-1] + extra * np.sin(traj.heading[-1])
            before = times < traj.t[0]
            if before.any():          # not yet observed: hold its first state
                xy[i, before] = [traj.x[0], traj.y[0]]
        heading = wrap_angle(heading)
        return cls(tuple(ids), t0, dt, xy, heading, speed,
                   np.array([t.dims.length for t in trajectories]),
                   np.array([t.dims.width for t in trajectories]), tuple(lane_ids),
                   None if weights is None else np.asarray(weights, dtype=float))

    @classmethod
    def constant_velocity(cls, ids, states: list[AgentState], t0: float, dt: float, steps: int,
                          lane_ids=()) -> "PredictedAgents":
        """Straight-line constant-velocity extrapolation of current states (a cheap fallback)."""
        if not states:
            return cls.empty(t0, dt)
        k = dt * np.arange(steps)
        pos = np.array([s.position for s in states])
        h = np.array([s.heading for s in states])
        v = np.array([s.speed for s in states])
        direction = np.stack([np.cos(h), np.sin(h)], axis=-1)
        xy = pos[:, None, :] + (v[:, None, None] * k[None, :, None]) * direction[:, None, :]
        return cls(tuple(ids), t0, dt, xy, np.repeat(h[:, None], steps, 1), np.repeat(v[:, None], steps, 1),
                   np.array([s.dims.length for s in states]), np.array([s.dims.width for s in states]),
                   tuple(lane_ids))
