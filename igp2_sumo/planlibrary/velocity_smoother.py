"""Velocity smoothing (IGP2 paper, Sec. III-C, eq. smooth), solved with IPOPT through casadi.

Given positions along a reference path s_1..s_n [m] and target speeds [m/s], kappa(x) is the
piecewise-linear interpolation of the targets over the path. On a time grid of step dt:

    min  sum_t (v_t - kappa(x_t))^2 + lambda sum_t (v_{t+1} - v_t)^2
    s.t. x_{t+1} = x_t + v_t dt,  0 <= v_t <= v_max,  v_t <= kappa(x_t) (t >= 2),
         |v_{t+1} - v_t| <= a_max dt,  x_1 = s_1, v_1 = initial speed.

The solution is interpolated back to the original points (speeds and times).

Design (figures in benchmarks/README.md):
- One IPOPT solver per (horizon size, params), cached at module level. kappa, the start state
  and all bounds are PARAMETERS of the NLP, so a call never rebuilds symbols. kappa is a padded
  knot grid (positions, values) read with a vectorised MX lookup (`casadi.low`): ~10x cheaper
  to differentiate than casadi's parametric linear interpolant.
- kappa's corners are rounded within corner_radius (C^1, never above kappa): IPOPT cycles on a
  plain piecewise-linear kappa when a solution point sits on a kink.
- dt is 0.25 s; lambda is the paper's weight for 0.1 s steps, scaled to the step used.
- Long paths are solved in rolling windows; stops (targets ~0, or stationary samples) split the
  path into moving segments that end at zero speed; stop durations come from the input times.
- If the start is too fast for kappa (e.g. initial speed above the target), the vehicle first
  brakes at a_max until kappa can be met (a "braking ramp"); only there may v exceed kappa.
- Any solver failure, non-convergence or constraint violation falls back to
  `feasible_profile` with fallback=True and the reason in `message`.
"""

from __future__ import annotations

import math
import time
from bisect import bisect_right
from dataclasses import dataclass, field, replace

import casadi as ca
import numpy as np
from scipy.linalg import solveh_banded

from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.geometry import time_derivative

__all__ = ["SmootherParams", "SmoothingResult", "VelocitySmoother", "feasible_profile",
           "profile_times"]

_ACCEPTED_STATUS = ("Solve_Succeeded", "Solved_To_Acceptable_Level")
_FAR = 1.0e6  # [m] position of the padding knots beyond the known targets


# -- parameters and results ------------------------------------------------------------------
@dataclass(frozen=True)
class SmootherParams:
    """Velocity smoother settings; defaults are the paper's lambda and our vehicle limits.

    dt 0.25 s (not 0.1 s) makes the NLP 2.5 times smaller, with lambda scaled to the step; abrupt
    target steps come out coarser, use dt=0.1 for those (figures: benchmarks/README.md).
    """

    lambda_acc: float = 10.0        #: weight of the squared speed changes per lambda_dt step (paper: 10)
    lambda_dt: float = 0.1          #: time step [s] that lambda_acc refers to (the trajectories' 10 Hz)
    dt: float = 0.25                #: optimisation time step [s]
    v_max: float = 15.0             #: speed limit [m/s]
    a_max: float = 3.0              #: acceleration / deceleration limit [m/s^2]
    n_steps: int = 60               #: time steps of one solve (max horizon n_steps * dt [s])
    n_knots: int = 160              #: capacity of the kappa knot grid of one solve [-]
    stop_speed: float = 0.1         #: a target at or below this [m/s] means "stop here"
    stop_tol: float = 0.05          #: a stop counts as reached this close to its point [m]
    same_point_tol: float = 1e-3    #: points closer than this [m] are the same position
    kappa_tol: float = 1e-6         #: knots within this [m/s] of a straight line are merged
    corner_radius: float = 0.1      #: kappa's corners are rounded (C^1, from below) within this [m]
    max_duration: float = 600.0     #: give up (fall back) if the path takes longer [s]
    check_tol: float = 1e-4         #: accepted constraint violation of a solution [m, m/s]
    tol: float = 1e-5               #: IPOPT convergence tolerance (speeds within ~1e-3 m/s)
    acceptable_tol: float = 1e-4    #: IPOPT acceptable tolerance
    max_iter: int = 100             #: IPOPT iteration limit per solve
    mu_strategy: str = "monotone"   #: IPOPT barrier strategy
    mu_init: float = 1e-4           #: IPOPT initial barrier parameter (small: warm-started)
    hessian_approximation: str = "exact"  #: IPOPT hessian_approximation ("exact"/"limited-memory")
    ipopt_options: tuple[tuple[str, object], ...] = ()  #: extra IPOPT options (name, value)

    RANGES = {"lambda_acc": ">= 0", "lambda_dt": "> 0", "dt": "> 0", "v_max": "> 0", "a_max": "> 0", "n_steps": ">= 2",
              "n_knots": ">= 2", "stop_speed": ">= 0", "stop_tol": ">= 0", "same_point_tol": ">= 0",
              "kappa_tol": ">= 0", "corner_radius": ">= 0", "max_duration": "> 0", "check_tol": ">= 0", "tol": "> 0",
              "acceptable_tol": "> 0", "max_iter": ">= 1", "mu_strategy": ("monotone", "adaptive"), "mu_init": "> 0",
              "hessian_approximation": ("exact", "limited-memory")}

    @property
    def lambda_step(self) -> float:
        """Weight of (v_{t+1} - v_t)^2 per step of dt: lambda_acc (lambda_dt / dt)^2 [-].

        Per step (dv)^2 = (a dt)^2 shrinks like dt^2 while (v - kappa)^2 does not: the scaling
        keeps the paper's tracking / acceleration trade-off when dt differs from lambda_dt.
        """
        return self.lambda_acc * (self.lambda_dt / self.dt) ** 2

    def __post_init__(self):
        if self.dt <= 0 or self.a_max <= 0 or self.v_max <= 0 or self.lambda_acc < 0:
            raise ValueError("SmootherParams: dt, a_max, v_max must be > 0 and lambda_acc >= 0")
        if self.n_steps < 4 or self.n_knots < 4:
            raise ValueError("SmootherParams: n_steps and n_knots must be >= 4")


@dataclass(frozen=True, eq=False)
class SmoothingResult:
    """Smoothed speeds [m/s] and times [s] at the input points, plus solver diagnostics.

    grid_s / grid_speeds / grid_times are the optimiser's own time-discrete states [m, m/s, s]
    (the solution points the constraints hold at); empty on a fallback.
    """

    speeds: np.ndarray
    times: np.ndarray
    converged: bool
    fallback: bool
    message: str
    solve_time: float               #: wall time of the whole smoothing [s]
    iterations: int                 #: IPOPT iterations summed over all solves
    n_solves: int = 0               #: number of IPOPT solves (windows x segments)
    grid_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    grid_speeds: np.ndarray = field(default_factory=lambda: np.zeros(0))
    grid_times: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def __post_init__(self):
        for name in ("speeds", "times", "grid_s", "grid_speeds", "grid_times"):
            arr = np.array(getattr(self, name), dtype=float)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)


class _Fallback(Exception):
    """Internal: the optimisation cannot give an acceptable answer; the message says why."""

    def __init__(self, message: str, iterations: int = 0, n_solves: int = 0):
        super().__init__(message)
        self.iterations = iterations
        self.n_solves = n_solves


# -- the clipped forward-backward profile -----------------------------------------------------
def feasible_profile(path_s, target_speeds, initial_speed=None, a_max: float = 3.0,
                     v_max: float = 15.0) -> np.ndarray:
    """Fastest speeds [m/s] at the path points [m] within clip(target, 0, v_max) and |a| <= a_max [m/s^2].

    Starts at initial_speed (default: the first clipped target); if that is too fast for the
    targets ahead it brakes at a_max until it can meet them (only there may speeds exceed them).
    """
    s = np.asarray(path_s, dtype=float).ravel()
    cap = np.clip(np.asarray(target_speeds, dtype=float).ravel(), 0.0, v_max)
    if len(s) != len(cap) or len(s) == 0:
        raise ValueError("feasible_profile: path_s and target_speeds need the same, non-zero length")
    v0 = float(cap[0]) if initial_speed is None else max(float(initial_speed), 0.0)
    if len(s) == 1:
        return np.array([v0])
    two_a = 2.0 * a_max
    sq = cap * cap
    # backward pass over k >= 1 (v_1 is fixed): v_k^2 <= min_{j>=k} (v_j^2 + 2a (s_j - s_k))
    back = np.minimum.accumulate((sq + two_a * s)[::-1])[::-1] - two_a * s
    cap_sq = np.minimum(sq, back)
    cap_sq[0] = v0 * v0
    # the braking ramp from v0 (the fastest it can slow down)
    ramp_sq = np.maximum(v0 * v0 - two_a * (s - s[0]), 0.0)
    # forward pass: v_k^2 <= min_{j<=k} (v_j^2 + 2a (s_k - s_j)), the ramp where it is above the caps
    eff_sq = np.maximum(cap_sq, ramp_sq)
    fwd = np.minimum.accumulate(eff_sq - two_a * s) + two_a * s
    v_sq = np.maximum(np.minimum(cap_sq, fwd), ramp_sq)
    out = np.sqrt(np.maximum(v_sq, 0.0))
    out[0] = v0
    return out


def profile_times(path_s, speeds, t0: float = 0.0, min_speed: float = 1e-3) -> np.ndarray:
    """Times [s] at the points of a speed profile along a path [m] (constant acceleration between points).

    Where both ends of a step are ~0 the step is timed at min_speed [m/s]: a stand-still over a
    positive distance has no finite time.
    """
    s = np.asarray(path_s, dtype=float).ravel()
    v = np.maximum(np.asarray(speeds, dtype=float).ravel(), 0.0)
    ds = np.maximum(np.diff(s), 0.0)
    vm = np.maximum(0.5 * (v[:-1] + v[1:]), min_speed)
    return t0 + np.concatenate([[0.0], np.cumsum(ds / vm)])


# -- the casadi problem, built once per (horizon, params) -------------------------------------
_SOLVER_CACHE: dict[tuple, ca.Function] = {}


def _solver_key(n: int, p: SmootherParams) -> tuple:
    return (n, p.n_knots, p.dt, p.lambda_step, p.tol, p.acceptable_tol, p.max_iter,
            p.mu_strategy, p.mu_init, p.hessian_approximation, p.ipopt_options)


def _corner_coeffs(knots: np.ndarray, values: np.ndarray, eps_max: float):
    """Per-knot rounding half-width eps [m] and coefficients (A, B) of the corner rounding.

    kappa_c(x) = PL(x) + sum_j A_j max(eps_j - d_j, 0)^2 - B_j max(1 - (d_j/eps_j)^2, 0)^2,
    d_j = |x - knot_j|, A_j = ds_j / (4 eps_j), B_j = max(ds_j, 0) eps_j / 4 (ds_j: slope change).
    kappa_c is C^1, equals PL(x) outside the knots' +-eps_j and never exceeds it.
    """
    m = len(knots)
    eps = np.full(m, max(eps_max, 1e-9))
    a = np.zeros(m)
    b = np.zeros(m)
    if m >= 3 and eps_max > 0:
        gaps = np.diff(knots)
        slope = np.diff(values) / gaps
        ds = np.diff(slope)
        eps[1:-1] = np.minimum(eps_max, 0.45 * np.minimum(gaps[:-1], gaps[1:]))
        a[1:-1] = ds / (4.0 * eps[1:-1])
        b[1:-1] = np.maximum(ds, 0.0) * eps[1:-1] / 4.0
    return eps, a, b


def _kappa_np(x, knots, values, eps, a, b) -> np.ndarray:
    """kappa_c at x [m] (numpy twin of `_kappa_expr`)."""
    x = np.asarray(x, dtype=float)
    i = np.clip(np.searchsorted(knots, x, side="right") - 1, 0, len(knots) - 2)
    g0, g1 = knots[i], knots[i + 1]
    out = values[i] + (x - g0) * (values[i + 1] - values[i]) / (g1 - g0)
    for j, d in ((i, x - g0), (i + 1, g1 - x)):
        d = np.abs(d)
        out = out + a[j] * np.maximum(eps[j] - d, 0.0) ** 2 \
            - b[j] * np.maximum(1.0 - (d / eps[j]) ** 2, 0.0) ** 2
    return out


def _kappa_expr(x: ca.MX, knots: ca.MX, values: ca.MX, eps: ca.MX, a: ca.MX, b: ca.MX) -> ca.MX:
    """kappa_c at the points x as a vectorised MX lookup (see `_corner_coeffs`).

    The interval index from `low` has zero derivative, the rest is arithmetic: about 10x cheaper
    to evaluate and differentiate than casadi's parametric linear interpolant. The rounding only
    involves the interval's two knots (eps_j is at most 0.45 of the neighbouring gaps).
    """
    i = ca.low(knots, x)
    g0, g1 = knots[i], knots[i + 1]
    c0, c1 = values[i], values[i + 1]
    out = c0 + (x - g0) * (c1 - c0) / (g1 - g0)
    for j, d in ((i, x - g0), (i + 1, g1 - x)):
        e = eps[j]
        out = out + a[j] * ca.fmax(e - d, 0) ** 2 - b[j] * ca.fmax(1 - (d / e) ** 2, 0) ** 2
    return out


def _build_solver(n: int, p: SmootherParams) -> ca.Function:
    """The NLP over w = (x_2..x_n, v_2..v_n); parameters x_1, v_1 and kappa's knots, values, eps, A, B."""
    m = p.n_knots
    w = ca.MX.sym("w", 2 * (n - 1))
    par = ca.MX.sym("p", 2 + 5 * m)
    xv, vv = w[:n - 1], w[n - 1:]
    x1, v1 = par[0], par[1]
    kap = _kappa_expr(xv, *(par[2 + k * m:2 + (k + 1) * m] for k in range(5)))
    xs = ca.vertcat(x1, xv)
    vs = ca.vertcat(v1, vv)
    dv = vs[1:] - vs[:-1]
    objective = ca.sumsqr(vv - kap) + p.lambda_step * ca.sumsqr(dv)
    g = ca.vertcat(xv - xs[:-1] - p.dt * vs[:-1],  # dynamics, = 0
                   dv,                               # acceleration, in [-a dt, a dt]
                   vv - kap)                         # below the target, <= 0
    opts = {"print_time": False, "ipopt.print_level": 0, "ipopt.sb": "yes",
            "ipopt.tol": p.tol, "ipopt.acceptable_tol": p.acceptable_tol,
            "ipopt.max_iter": p.max_iter, "ipopt.mu_strategy": p.mu_strategy,
            "ipopt.mu_init": p.mu_init, "ipopt.hessian_approximation": p.hessian_approximation}
    opts.update({k if k.startswith("ipopt.") or k in ("expand", "print_time")
                 else f"ipopt.{k}": v for k, v in p.ipopt_options})
    return ca.nlpsol("velocity_smoother", "ipopt", {"x": w, "p": par, "f": objective, "g": g}, opts)


def _get_solver(n: int, p: SmootherParams) -> ca.Function:
    key = _solver_key(n, p)
    solver = _SOLVER_CACHE.get(key)
    if solver is None:
        solver = _SOLVER_CACHE[key] = _build_solver(n, p)
    return solver


# -- helpers ----------------------------------------------------------------------------------
def _simplify(ks: np.ndarray, kv: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Drop knots [m] whose value [m/s] is within tol of the line through the kept neighbours."""
    if len(ks) <= 2:
        return ks, kv
    # one vectorised pass: knots on the chord of their two neighbours (exactly collinear runs)
    w = (ks[1:-1] - ks[:-2]) / (ks[2:] - ks[:-2])
    off = np.abs(kv[:-2] + w * (kv[2:] - kv[:-2]) - kv[1:-1])
    keep = np.concatenate([[True], off > tol, [True]])
    if keep.all():
        return ks, kv
    if np.abs(np.interp(ks, ks[keep], kv[keep]) - kv).max() <= tol:
        return ks[keep], kv[keep]
    # gently curved runs: greedy, each dropped knot checked against the line that replaces it
    idx = [0]
    a = 0
    for j in range(2, len(ks)):
        wj = (ks[a + 1:j] - ks[a]) / (ks[j] - ks[a])
        if np.abs(kv[a] + wj * (kv[j] - kv[a]) - kv[a + 1:j]).max() > tol:
            a = j - 1
            idx.append(a)
    idx.append(len(ks) - 1)
    return ks[idx], kv[idx]


@dataclass
class _Segment:
    """A moving part of the path: kappa's knots [m] (increasing) and values [m/s] with rounding."""

    knots: np.ndarray
    values: np.ndarray
    eps: np.ndarray
    a: np.ndarray
    b: np.ndarray
    ends_in_stop: bool

    @property
    def length_end(self) -> float:
        return float(self.knots[-1])

    def kappa(self, x) -> np.ndarray:
        """kappa with rounded corners [m/s] at x [m]."""
        if len(self.knots) == 1:
            return np.full(np.shape(x), self.values[0])
        return _kappa_np(x, self.knots, self.values, self.eps, self.a, self.b)

    def kappa_linear(self, x) -> np.ndarray:
        """kappa itself (piecewise linear) [m/s] at x [m]."""
        return np.interp(x, self.knots, self.values)


# -- the smoother -----------------------------------------------------------------------------
class VelocitySmoother:
    """Paper eq. (smooth) with IPOPT; reuse one instance (solvers are cached per horizon and params)."""

    def __init__(self, params: SmootherParams | None = None):
        self.params = params or SmootherParams()
        p = self.params
        # horizons to choose from (every 2 s): short segments use a smaller NLP
        step = max(1, int(round(2.0 / p.dt)))
        self._horizons = sorted({*range(min(2 * step, p.n_steps), p.n_steps, step), p.n_steps})

    # -- public API ---------------------------------------------------------------------------
    def smooth(self, path_s, target_speeds, initial_speed: float | None = None, t0: float = 0.0,
               input_times=None) -> SmoothingResult:
        """Smoothed speeds [m/s] and times [s] (from t0) at points path_s [m] with target speeds [m/s].

        input_times [s] (optional) only gives the durations of stops (stationary samples).
        """
        start = time.perf_counter()
        s, target, v1, tin = self._validate(path_s, target_speeds, initial_speed, input_times)
        if len(s) == 1:
            return SmoothingResult(np.array([v1]), np.array([t0]), True, False, "",
                                   time.perf_counter() - start, 0, 0, s, [v1], [t0])
        stop_groups = self._stop_groups(s, target, v1, tin)
        try:
            out = self._solve_all(s, target, v1, float(t0), tin, stop_groups)
        except _Fallback as exc:
            speeds, times = self._fallback_profile(s, target, v1, float(t0), tin, stop_groups)
            return SmoothingResult(speeds, times, False, True, str(exc),
                                   time.perf_counter() - start, exc.iterations, exc.n_solves)
        speeds, times, iters, n_solves, grid = out
        return SmoothingResult(speeds, times, True, False, "", time.perf_counter() - start,
                               iters, n_solves, *grid)

    def smooth_trajectory(self, trajectory: Trajectory, from_index: int = 0
                          ) -> tuple[Trajectory, SmoothingResult]:
        """Re-time trajectory from sample from_index on (earlier samples stay as they are).

        The smoothing starts from the state at from_index - 1 (the last kept sample; sample 0 when
        from_index is 0); positions and headings stay on the path, speeds, times and
        accelerations are new.
        """
        n = len(trajectory)
        if not 0 <= from_index <= n:
            raise ValueError(f"from_index {from_index} outside [0, {n}]")
        anchor = max(from_index - 1, 0)
        if from_index >= n or n - anchor < 2:
            res = SmoothingResult(trajectory.speed[anchor:], trajectory.t[anchor:], True, False,
                                  "nothing to smooth", 0.0, 0)
            return trajectory, res
        s = trajectory.arc_length
        res = self.smooth(s[anchor:] - s[anchor], trajectory.speed[anchor:],
                          initial_speed=float(trajectory.speed[anchor]), t0=float(trajectory.t[anchor]),
                          input_times=trajectory.t[anchor:])
        speed = np.array(trajectory.speed, dtype=float)
        t = np.array(trajectory.t, dtype=float)
        lo = max(from_index, 1)  # with from_index 0 sample 0 keeps its state but gets a new acceleration
        speed[lo:] = res.speeds[lo - anchor:]
        t[lo:] = res.times[lo - anchor:]
        acc = np.array(trajectory.acceleration, dtype=float)
        new_acc = time_derivative(speed, t)
        acc[from_index:] = new_acc[from_index:]
        out = Trajectory(t=t, x=trajectory.x, y=trajectory.y, heading=trajectory.heading,
                         speed=speed, acceleration=acc, dims=trajectory.dims)
        return out, res

    # -- input handling -----------------------------------------------------------------------
    def _validate(self, path_s, target_speeds, initial_speed, input_times):
        s = np.asarray(path_s, dtype=float).ravel()
        target = np.asarray(target_speeds, dtype=float).ravel()
        if len(s) == 0:
            raise ValueError("velocity smoothing needs at least one point")
        if len(s) != len(target):
            raise ValueError(f"path_s has {len(s)} points but target_speeds {len(target)}")
        if not np.all(np.isfinite(s)):
            raise ValueError("path_s contains NaN or infinite values")
        if not np.all(np.isfinite(target)):
            raise ValueError("target_speeds contains NaN or infinite values")
        if np.any(np.diff(s) < -1e-9):
            raise ValueError("path_s must be non-decreasing (arc length along the path)")
        s = np.maximum.accumulate(s)
        tin = None
        if input_times is not None:
            tin = np.asarray(input_times, dtype=float).ravel()
            if len(tin) != len(s):
                raise ValueError(f"input_times has {len(tin)} entries, expected {len(s)}")
            if not np.all(np.isfinite(tin)):
                raise ValueError("input_times contains NaN or infinite values")
        target = np.clip(target, 0.0, self.params.v_max)
        if initial_speed is None:
            v1 = float(target[0])
        else:
            v1 = float(initial_speed)
            if not math.isfinite(v1) or v1 < 0:
                raise ValueError(f"initial_speed must be a finite speed >= 0, got {initial_speed}")
        return s, target, v1, tin

    def _stop_groups(self, s, target, v1, tin) -> list[tuple[int, int]]:
        """Index ranges [i, j] of stops: targets <= stop_speed (or stationary samples) at one position."""
        p = self.params
        n = len(s)
        stopped = target <= p.stop_speed
        if tin is not None:
            still = (np.diff(s) <= p.same_point_tol) & (np.diff(tin) > 1e-9)
            stopped[:-1] |= still
            stopped[1:] |= still
        if v1 > p.stop_speed:
            # a moving vehicle cannot be stopped at its first point; later samples at the
            # same position would then be a stop at zero distance (caught when solving)
            stopped[0] = False
        groups: list[tuple[int, int]] = []
        i = 0
        while i < n:
            if not stopped[i]:
                i += 1
                continue
            j = i
            while j + 1 < n and stopped[j + 1] and s[j + 1] - s[i] <= p.same_point_tol:
                j += 1
            groups.append((i, j))
            i = j + 1
        return groups

    # -- solving ------------------------------------------------------------------------------
    def _segment(self, s, target, a: int, b: int, departs_from_stop: bool, ends_in_stop: bool) -> _Segment:
        """kappa knots over points a..b: duplicates merged (min), collinear knots dropped."""
        ks = s[a:b + 1].copy()
        kv = target[a:b + 1].copy()
        if ends_in_stop:
            kv[-1] = 0.0
        if departs_from_stop:
            # leaving a stop: kappa = 0 at the start would never let the vehicle move off
            later = kv[1:][ks[1:] > ks[0] + self.params.same_point_tol]
            kv[0] = later[0] if len(later) else 0.0
        # strictly increasing knots: merge points at the same position, keep the lower target
        keep = np.concatenate([[True], np.diff(ks) > 1e-9])
        if not keep.all():
            grp = np.cumsum(keep) - 1
            mins = np.full(grp[-1] + 1, np.inf)
            np.minimum.at(mins, grp, kv)
            ks, kv = ks[keep], mins
            if ends_in_stop:
                kv[-1] = 0.0
        ks, kv = _simplify(ks, kv, self.params.kappa_tol)
        return _Segment(ks, kv, *_corner_coeffs(ks, kv, self.params.corner_radius), ends_in_stop)

    def _solve_all(self, s, target, v1, t0, tin, groups):
        """Solve every moving segment in turn; returns speeds, times, iterations, solves, grid."""
        p = self.params
        n = len(s)
        speeds = np.zeros(n)
        times = np.zeros(n)
        grid_s: list[float] = []
        grid_v: list[float] = []
        grid_t: list[float] = []
        iters = 0
        n_solves = 0
        # the path as pieces: ("stop", i, j) for a stop group, ("move", a, b) between them
        pieces = []
        cursor = 0
        for (i, j) in groups:
            if i > cursor:
                pieces.append(("move", cursor, i))
            pieces.append(("stop", i, j))
            cursor = j
        if cursor < n - 1:
            pieces.append(("move", cursor, n - 1))

        x, v, t = float(s[0]), v1, t0
        speeds[0], times[0] = v1, t0
        grid_s.append(x)
        grid_v.append(v)
        grid_t.append(t)
        for kind, a, b in pieces:
            if kind == "stop":
                if abs(x - s[a]) > p.same_point_tol + p.stop_tol or v > p.stop_speed:
                    raise _Fallback(f"cannot stop at s={s[a]:.2f} m: the vehicle is at "
                                    f"s={x:.2f} m with {v:.2f} m/s")
                offs = (tin[a:b + 1] - tin[a]) if tin is not None else np.zeros(b - a + 1)
                speeds[a:b + 1] = 0.0
                times[a:b + 1] = t + offs
                if a == 0:
                    speeds[0] = v1
                t = t + float(offs[-1])
                x, v = float(s[b]), 0.0
                if offs[-1] > 0:
                    grid_s.append(x)
                    grid_v.append(0.0)
                    grid_t.append(t)
                continue
            ends_in_stop = any(g[0] == b for g in groups)
            departs = v <= p.stop_speed and any(g[1] == a for g in groups)
            seg = self._segment(s, target, a, b, departs, ends_in_stop)
            xs, vs, ts, it, ns = self._solve_segment(seg, x, v, t)
            iters += it
            n_solves += ns
            # interpolate the solution back to the original points a..b (first arrival)
            adv = np.concatenate([[True], np.diff(xs) > 1e-12])
            xi, vi, ti = xs[adv], vs[adv], ts[adv]
            q = s[a:b + 1]
            # between solution points the interpolated speed could cut above a V-shaped kappa:
            # keep it at kappa there (plus any braking-ramp excess of the solution)
            excess = np.maximum(vi - seg.kappa_linear(xi), 0.0)
            limit = seg.kappa_linear(q[1:]) + np.interp(q[1:], xi, excess)
            speeds[a + 1:b + 1] = np.minimum(np.interp(q[1:], xi, vi), limit)
            times[a + 1:b + 1] = np.interp(q[1:], xi, ti)
            if ends_in_stop:
                speeds[b] = 0.0
            grid_s.extend(xs[1:])
            grid_v.extend(vs[1:])
            grid_t.extend(ts[1:])
            x, v, t = float(s[b]), float(speeds[b]), float(times[b])
        speeds = np.clip(speeds, 0.0, max(p.v_max, v1))
        speeds[0] = v1
        times = np.maximum.accumulate(times)
        return speeds, times, iters, n_solves, (np.array(grid_s), np.array(grid_v), np.array(grid_t))

    def _solve_segment(self, seg: _Segment, x: float, v: float, t: float):
        """Rolling-window solves from state (x, v, t) to the segment's end; returns the states."""
        p = self.params
        L = seg.length_end
        xs, vs, ts = [x], [v], [t]
        iters = n_solves = 0
        t_start = t
        reach_tol = p.stop_tol if seg.ends_in_stop else 0.0
        fastest = self._fastest(seg, x, v, L)[2][-1]
        if fastest > p.max_duration:
            raise _Fallback(f"the path to s={L:.1f} m cannot be driven within max_duration="
                            f"{p.max_duration:.0f} s (targets too low: even the fastest feasible "
                            f"profile needs {fastest:.3g} s)")
        while True:
            if t - t_start > p.max_duration:
                raise _Fallback(f"segment to s={L:.1f} m not traversed within max_duration="
                                f"{p.max_duration:.0f} s", iters, n_solves)
            # 1) braking ramp if the current state cannot meet kappa otherwise
            bx, bv = self._forced_braking(seg, x, v)
            if len(bx):
                xs.extend(bx)
                vs.extend(bv)
                ts.extend(t + p.dt * np.arange(1, len(bx) + 1))
                x, v, t = float(bx[-1]), float(bv[-1]), t + p.dt * len(bx)
                if seg.ends_in_stop and x > L + p.check_tol:
                    raise _Fallback(f"cannot stop at s={L:.2f} m: braking at a_max ends at "
                                    f"s={x:.2f} m", iters, n_solves)
            if seg.ends_in_stop and x >= L - reach_tol and v <= p.stop_speed:
                if x < L or v > 0:
                    xs.append(L)
                    vs.append(0.0)
                    ts.append(t + p.dt)
                break
            if not seg.ends_in_stop and x >= L:
                break
            # 2) one window
            wx, wv, status, it, truncated_at = self._solve_window(seg, x, v)
            iters += it
            n_solves += 1
            if status not in _ACCEPTED_STATUS:
                raise _Fallback(f"IPOPT did not converge ({status}) on the window from "
                                f"s={x:.1f} m at {v:.2f} m/s", iters, n_solves)
            k = len(wx)
            wt = t + p.dt * np.arange(k)
            if seg.ends_in_stop:  # at the stop point and (nearly) standing
                reached = np.nonzero((wx >= L - reach_tol) & (wv <= p.stop_speed))[0]
            else:
                reached = np.nonzero(wx >= L)[0]
            if len(reached) and truncated_at is None:
                end = int(reached[0])
                xs.extend(wx[1:end + 1])
                vs.extend(wv[1:end + 1])
                ts.extend(wt[1:end + 1])
                if seg.ends_in_stop:  # one more step onto the stop point, at rest
                    xs.append(L)
                    vs.append(0.0)
                    ts.append(ts[-1] + p.dt)
                break
            # keep the tail unplanned for as long as braking from its speed could take
            lookahead = int(math.ceil(float(wv[k // 2:].max()) / p.a_max / p.dt)) + 2
            commit = max(k // 2, k - 1 - lookahead)
            if truncated_at is not None:
                inside = int(np.searchsorted(wx, truncated_at, side="right")) - 1
                commit = max(1, min(commit, inside))
            xs.extend(wx[1:commit + 1])
            vs.extend(wv[1:commit + 1])
            ts.extend(wt[1:commit + 1])
            x, v, t = float(wx[commit]), float(wv[commit]), float(wt[commit])
        return np.array(xs), np.array(vs), np.array(ts), iters, n_solves

    def _fastest(self, seg: _Segment, x: float, v: float, until: float):
        """feasible_profile from (x, v) to `until` [m]: points [m], speeds [m/s], times [s].

        Evaluated on the knots plus points every 0.5 m: the profile is sqrt-shaped between knots.
        """
        p = self.params
        ks = seg.knots
        i0 = int(np.searchsorted(ks, x, side="right"))
        i1 = int(np.searchsorted(ks, until, side="left"))
        pts = np.union1d(ks[i0:i1 + 1], np.arange(x, until, 0.5))
        pts = pts[pts >= x]
        if len(pts) == 0 or pts[0] > x:
            pts = np.concatenate([[x], pts])
        # explicit Euler brakes from u to w over (u^2 - w^2)/(2a) + (u - w) dt/2: the continuous
        # profile of the speeds shifted by a dt/2 brakes early enough for the discrete dynamics
        h = 0.5 * p.a_max * p.dt
        fp = feasible_profile(pts, seg.kappa_linear(pts) + h, v + h, p.a_max, p.v_max + h) - h
        fp = np.maximum(fp, 0.0)
        return pts, fp, profile_times(pts, fp, min_speed=1e-6)

    def _forced_braking(self, seg: _Segment, x: float, v: float):
        """States of braking at a_max from (x, v) until kappa can be met, empty if it can be already."""
        p = self.params
        adt = p.a_max * p.dt
        steps = int(math.ceil(v / adt)) + 1
        k = np.arange(1, steps + 1)
        vb = np.maximum(v - adt * k, 0.0)
        xb = x + p.dt * (np.concatenate([[v], vb[:-1]])).cumsum()
        limit = np.minimum(seg.kappa(xb), p.v_max)
        bad = vb > limit + 1e-9
        if seg.ends_in_stop:
            bad |= xb > seg.length_end + 1e-9
        if not bad.any():
            return np.zeros(0), np.zeros(0)
        last = int(np.nonzero(bad)[0][-1]) + 1
        return xb[:last], vb[:last]

    def _window_knots(self, seg: _Segment, x: float, horizon: float):
        """The padded kappa parameters (knots, values, eps, A, B) for a window from x [m].

        Also returns where the knots stop being exact (None if they reach the segment's end).
        """
        p = self.params
        m = p.n_knots
        ks = seg.knots
        i0 = int(np.searchsorted(ks, x, side="right"))  # first knot strictly after x
        reach = x + p.v_max * horizon + 1.0
        i1 = min(int(np.searchsorted(ks, reach, side="left")) + 1, len(ks))  # one beyond reach
        truncated_at = None
        if i1 - i0 > m - 3:  # keep two knots for the padding
            i1 = i0 + m - 3
            truncated_at = float(ks[i1 - 1])
        cnt = i1 - i0
        grid = np.zeros((5, m))
        gx, gv = grid[0], grid[1]
        gx[0], gv[0] = x, float(seg.kappa_linear(x))
        gx[1:1 + cnt] = ks[i0:i1]
        gv[1:1 + cnt] = seg.values[i0:i1]
        if cnt > 0 and gx[1] - gx[0] < 1e-9:  # the window starts on a knot
            gx[0] -= 1e-6
        npad = m - 1 - cnt
        if truncated_at is None:
            # beyond the end kappa stays at the final target
            gx[1 + cnt:] = gx[cnt] + _FAR * np.arange(1, npad + 1) / npad
            gv[1 + cnt:] = seg.values[-1]
        else:
            # beyond the knots this solve can hold, a lower bound of kappa: down to the lowest
            # target still to come at the next knot, then flat
            gx[1 + cnt:] = ks[i1] + _FAR * np.arange(npad) / (npad - 1)
            gv[1 + cnt:] = float(seg.values[i1:].min())
        grid[2:] = _corner_coeffs(gx, gv, p.corner_radius)
        return grid, truncated_at

    def _solve_window(self, seg: _Segment, x: float, v: float):
        """One IPOPT solve from (x, v); returns positions, speeds, status, iterations, truncation."""
        p = self.params
        L = seg.length_end
        # warm start: the fastest feasible profile, sampled in time, then smoothed
        wk, fp, ft = self._fastest(seg, x, v, min(L, x + p.v_max * p.n_steps * p.dt))
        t_need = float(ft[-1])
        n = next((h for h in self._horizons if h * p.dt >= 1.1 * t_need + 0.5), self._horizons[-1])
        grid, truncated_at = self._window_knots(seg, x, n * p.dt)
        par = np.concatenate([[x, v], grid.ravel()])
        adt = p.a_max * p.dt
        lbx = np.concatenate([np.full(n - 1, x), np.zeros(n - 1)])
        ubx = np.concatenate([np.full(n - 1, L if seg.ends_in_stop else np.inf),
                              np.full(n - 1, p.v_max)])
        lbg = np.concatenate([np.zeros(n - 1), np.full(n - 1, -adt), np.full(n - 1, -np.inf)])
        ubg = np.concatenate([np.zeros(n - 1), np.full(n - 1, adt), np.zeros(n - 1)])
        # first attempt: smoothed warm start, small barrier; if IPOPT fails, once more from the
        # plain fastest profile with a large initial barrier (more iterations, more robust)
        it = 0
        statuses = []
        for smooth, params in ((True, p), (False, replace(p, mu_init=max(p.mu_init, 0.1)))):
            x_ws, v_ws = self._warm_start(seg, x, v, n, wk, fp, smooth=smooth)
            solver = _get_solver(n, params)
            sol = solver(x0=np.concatenate([x_ws[1:], v_ws[1:]]), p=par, lbx=lbx, ubx=ubx,
                         lbg=lbg, ubg=ubg)
            stats = solver.stats()
            status = stats.get("return_status", "unknown")
            it += int(stats.get("iter_count", 0))
            w = np.asarray(sol["x"]).ravel()
            wx = np.concatenate([[x], w[:n - 1]])
            wv = np.concatenate([[v], w[n - 1:]])
            if status in _ACCEPTED_STATUS:
                problem = self._check(wx, wv, grid[0], grid[1], L if seg.ends_in_stop else None)
                if not problem:
                    return wx, wv, status, it, truncated_at
                status = f"{status}, but {problem}"
            statuses.append(status)
        status = " / retry: ".join(statuses)
        return wx, wv, status, it, truncated_at

    def _warm_start(self, seg: _Segment, x: float, v: float, n: int, pts, fp, smooth=True):
        """Initial guess: the fastest profile fp(pts) driven as a speed-over-position law in the
        NLP's own discrete dynamics (so it meets kappa at the solution points); with smooth, then
        again with that law lowered to its smoothed version (~25% fewer IPOPT iterations).
        """
        xs, vs = self._drive(seg, x, v, n, pts.tolist(), fp.tolist())
        if smooth:
            law = np.minimum(vs, self._smoothed(np.asarray(vs)))
            keep = np.concatenate([[True], np.diff(xs) > 1e-9])  # a position law needs moving points
            px, pv = np.asarray(xs)[keep], law[keep]
            if len(px) >= 2:
                lowered = np.minimum(np.interp(pts, px, pv, right=pv[-1]), fp)
                lowered[0] = fp[0]
                xs, vs = self._drive(seg, x, v, n, pts.tolist(), lowered.tolist())
        return np.asarray(xs), np.asarray(vs)

    def _drive(self, seg: _Segment, x: float, v: float, n: int, pts: list, law: list):
        """n discrete states from (x, v) following speed law(pts) within the acceleration bound."""
        p = self.params
        dt, adt = p.dt, p.a_max * p.dt
        cap = seg.length_end if seg.ends_in_stop else math.inf
        last = pts[-1]
        beyond = float(seg.values[-1]) if last >= seg.length_end else law[-1]
        xs = [x]
        vs = [v]
        for _ in range(n - 1):
            xn = min(xs[-1] + vs[-1] * dt, cap)
            if xn >= last:
                u = beyond
            else:
                k = bisect_right(pts, xn) - 1
                u = law[k] + (xn - pts[k]) / (pts[k + 1] - pts[k]) * (law[k + 1] - law[k])
            if vs[-1] < 1e-9 and u < 1e-9:  # standing: move off as kappa allows
                u = min(adt, float(seg.kappa(xn)))
            vs.append(max(min(u, vs[-1] + adt), vs[-1] - adt, 0.0))
            xs.append(xn)
        return xs, vs

    def _smoothed(self, v):
        """argmin_u sum (u - v)^2 + lambda sum (du)^2 with u_1 = v_1 (a tridiagonal solve)."""
        lam = self.params.lambda_step
        n = len(v) - 1
        diag = np.full(n, 1.0 + 2.0 * lam)
        diag[-1] = 1.0 + lam
        ab = np.zeros((2, n))
        ab[0, 1:] = -lam
        ab[1] = diag
        rhs = v[1:].copy()
        rhs[0] += lam * v[0]
        return np.concatenate([[v[0]], solveh_banded(ab, rhs)])

    def _check(self, wx, wv, gx, gv, x_cap) -> str:
        """'' if the window solution meets every constraint within check_tol, else what is violated."""
        p = self.params
        tol = p.check_tol
        dyn = np.abs(wx[1:] - wx[:-1] - p.dt * wv[:-1]).max()
        if dyn > tol:
            return f"dynamics violated by {dyn:.2e} m"
        if wv.min() < -tol or wv[1:].max() > p.v_max + tol:
            return "speed bounds violated"
        over = (wv[1:] - np.interp(wx[1:], gx, gv)).max()
        if over > tol:
            return f"speed above the target by {over:.2e} m/s"
        acc = np.abs(np.diff(wv)).max() - p.a_max * p.dt
        if acc > tol:
            return f"acceleration bound violated by {acc / p.dt:.2e} m/s^2"
        if x_cap is not None and wx.max() > x_cap + tol:
            return "passes the stop point"
        return ""

    def _fallback_profile(self, s, target, v1, t0, tin, groups):
        """feasible_profile with stops at zero speed and their durations from the input times."""
        p = self.params
        tgt = target.copy()
        for i, j in groups:
            tgt[i:j + 1] = 0.0
        speeds = feasible_profile(s, tgt, v1, p.a_max, p.v_max)
        times = profile_times(s, speeds, t0)
        if tin is not None:
            extra = np.zeros(len(s))
            for i, j in groups:
                offs = tin[i:j + 1] - tin[i]
                extra[i:j + 1] += offs
                extra[j + 1:] += offs[-1]
            times = times + extra
        return speeds, times
