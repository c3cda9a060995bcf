"""The trajectory reward R (paper, Section II): a weighted sum of reward elements.

Every element is an integral over the trajectory, so it adds up over consecutive pieces:
the observed part of a trajectory contributes the same amount to every goal's r_bar and
cancels in the goal posterior.

- time: execution time [s]
- jerk_lon: integral of |longitudinal jerk| dt [m/s^2]
- jerk_lat: integral of |lateral jerk| dt [m/s^2]
- curvature: integral of |path curvature| ds [rad] (total turning)
- safety: integral over time of max(0, 1 - headway / safe_headway) [s], the time spent
  closer than the safe time headway to the leading vehicle (0 when no leader is known)

`total` = -sum_i w_i * element_i, in seconds-equivalent (<= 0), used by goal recognition
(beta, gamma scale it). MCTS needs rewards that sit above r_coll = r_term = -1, so it uses
`normalised` = -c / (c + scale) with c = -total >= 0: monotone in the total, 0 for a
free trajectory, and strictly above -1 for any finite cost.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from igp2_sumo.core.trajectory import Trajectory, _gradient_steps, _steps
from igp2_sumo.map.geometry import wrap_angle

ELEMENTS = ("time", "jerk_lon", "jerk_lat", "curvature", "safety")


@dataclass(frozen=True)
class RewardWeights:
    """Weights of the reward elements (units: seconds-equivalent per unit of the element)."""

    time: float = 1.0
    jerk_lon: float = 0.1
    jerk_lat: float = 0.1
    curvature: float = 0.5
    safety: float = 1.0
    safe_headway: float = 1.0        # [s] below this time headway the safety element accrues
    normalisation_scale: float = 20.0  # [s-equivalent] c at which the normalised reward is -0.5
    resolution: float = 0.5          # [s] time step on which jerk and curvature are evaluated

    RANGES = {"time": ">= 0", "jerk_lon": ">= 0", "jerk_lat": ">= 0", "curvature": ">= 0", "safety": ">= 0",
              "safe_headway": ">= 0", "normalisation_scale": "> 0", "resolution": "> 0"}


@dataclass(frozen=True)
class RewardResult:
    """The reward of one trajectory, element by element."""

    elements: dict = field(default_factory=dict)
    weights: RewardWeights = field(default_factory=RewardWeights)

    @property
    def cost(self) -> float:
        return float(sum(getattr(self.weights, k) * v for k, v in self.elements.items()))

    @property
    def total(self) -> float:
        """Weighted sum (<= 0) [s-equivalent]."""
        return -self.cost

    @property
    def normalised(self) -> float:
        """The total mapped into (-1, 0] for MCTS."""
        c = max(self.cost, 0.0)
        return -c / (c + self.weights.normalisation_scale)

    def weighted(self) -> dict:
        """Each element's contribution to the total [s-equivalent] (negative)."""
        return {k: -getattr(self.weights, k) * v for k, v in self.elements.items()}


def _integral(values: np.ndarray, coords: np.ndarray) -> float:
    if len(values) < 2:
        return 0.0
    return float(np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(coords)))


def _smoothness(t, x, y, heading, speed, acc) -> dict:
    """The jerk and curvature elements on (resampled) arrays: `Trajectory.jerk`, `.lateral_jerk`
    and `.curvature` with the heading unwrapped once and the time steps taken once, the same
    operations in the same order."""
    if len(t) < 2:
        return {"jerk_lon": 0.0, "jerk_lat": 0.0, "curvature": 0.0}
    unwrapped = np.unwrap(heading)
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(x[1:] - x[:-1], y[1:] - y[:-1]))])
    by_t = _steps(t)
    by_s = _steps(arc)
    dt, ds = by_t[0], by_s[0]
    lateral = speed * _gradient_steps(unwrapped, by_t)
    return {
        "jerk_lon": _integral_steps(np.abs(_gradient_steps(acc, by_t)), dt),
        "jerk_lat": _integral_steps(np.abs(_gradient_steps(lateral, by_t)), dt),
        "curvature": _integral_steps(np.abs(_gradient_steps(unwrapped, by_s)), ds),
    }


def _integral_steps(values: np.ndarray, steps: np.ndarray) -> float:
    """`_integral` (len(values) >= 2) with np.diff(coords) given."""
    return float(np.sum(0.5 * (values[1:] + values[:-1]) * steps))


def reward(trajectory: Trajectory, weights: RewardWeights = RewardWeights(),
           headway: np.ndarray | None = None) -> RewardResult:
    """Reward elements of a trajectory; `headway` [s] per sample to the leader (inf if none).

    Jerk and curvature are differences of differences, so sampling noise (SUMO's per-step
    accelerations, headings of a 1 m path) would dominate them: they are taken on the
    trajectory resampled every `weights.resolution` seconds, which acts as a low-pass.
    """
    t = trajectory.t
    if trajectory.duration > 2 * weights.resolution and len(trajectory) > 2:
        times = np.arange(t[0], t[-1] + 1e-9, weights.resolution)
        if times[-1] < t[-1] - 1e-9:
            times = np.append(times, t[-1])
        # `trajectory.sample(times)`'s arrays, without building the Trajectory
        tq = np.clip(times, t[0], t[-1])
        ct = times
        cx, cy = np.interp(tq, t, trajectory.x), np.interp(tq, t, trajectory.y)
        cheading = wrap_angle(np.interp(tq, t, np.unwrap(trajectory.heading)))
        cspeed, cacc = np.interp(tq, t, trajectory.speed), np.interp(tq, t, trajectory.acceleration)
    else:
        ct, cx, cy = t, trajectory.x, trajectory.y
        cheading, cspeed, cacc = trajectory.heading, trajectory.speed, trajectory.acceleration
    elements = {"time": trajectory.duration}
    elements.update(_smoothness(ct, cx, cy, cheading, cspeed, cacc))
    elements["safety"] = 0.0
    if headway is not None and len(headway) == len(t):
        short = np.clip(1.0 - np.asarray(headway, dtype=float) / weights.safe_headway, 0.0, 1.0)
        elements["safety"] = _integral(short, t)
    return RewardResult(elements=elements, weights=weights)
