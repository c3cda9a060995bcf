"""Velocity smoother (paper eq. smooth) with real IPOPT solves: constraints, stops, fallbacks."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.map.geometry import time_derivative
from igp2_sumo.planlibrary import velocity_smoother as vsm
from igp2_sumo.planlibrary.velocity_smoother import (SmootherParams, VelocitySmoother,
                                                     feasible_profile, profile_times)

PARAMS = SmootherParams()
SMOOTHER = VelocitySmoother(PARAMS)
TOL = 1e-3  # [m/s, m] accepted constraint violation: well above IPOPT's, far below anything visible


# -- helpers ----------------------------------------------------------------------------------
def kappa_fn(s, target, stop_idx=(), v_max=PARAMS.v_max):
    """The target function the smoother promises to respect: kappa, 0 at stops; leaving a stop the
    first interval may use the next point's target (a target of 0 marks the arrival only)."""
    s = np.asarray(s, float)
    tgt = np.clip(np.asarray(target, float), 0.0, v_max)
    tgt = tgt.copy()
    for i in stop_idx:
        tgt[i] = 0.0

    def kappa(x):
        x = np.asarray(x, float)
        k = np.interp(x, s, tgt)
        for i in stop_idx:
            nxt = np.searchsorted(s, s[i] + PARAMS.same_point_tol, side="right")
            if nxt < len(s):
                inside = (x > s[i] - 1e-9) & (x <= s[nxt] + 1e-9)
                k = np.where(inside, np.maximum(k, tgt[nxt]), k)
        return k

    return kappa


def assert_constraints(res, kappa, p=PARAMS, v1=None):
    """Every constraint of eq. (smooth) at the optimiser's own solution points."""
    xs, vs, ts = res.grid_s, res.grid_speeds, res.grid_times
    assert len(xs) >= 1
    assert vs.min() >= -TOL and vs[1:].max() <= p.v_max + TOL
    assert np.all(np.diff(ts) >= -1e-12), "grid times must not decrease"
    step = np.isclose(np.diff(ts), p.dt, atol=1e-9)  # stop durations are the other gaps
    dv = np.diff(vs)
    assert np.all(np.abs(dv[step]) <= p.a_max * p.dt + TOL), np.abs(dv[step]).max()
    dyn = np.abs(xs[1:] - xs[:-1] - p.dt * vs[:-1])[step]
    snapped = (vs[1:][step] == 0.0)  # arrival at a stop is snapped onto the stop point
    assert np.all(dyn[~snapped] <= TOL), dyn[~snapped].max()
    assert np.all(dyn[snapped] <= p.stop_tol + TOL)
    over = vs[1:] - kappa(xs[1:])
    # only a braking ramp (full deceleration since the previous point) may exceed kappa
    braking = np.concatenate([[False], step]) & np.concatenate([[False], dv <= -p.a_max * p.dt + TOL])
    bad = (over > TOL) & ~braking[1:]
    assert not bad.any(), f"speed above kappa by {over[bad].max():.4f} at s={xs[1:][bad][:5]}"


def assert_output(res, s, same_tol=PARAMS.same_point_tol):
    assert len(res.speeds) == len(s) and len(res.times) == len(s)
    assert np.all(np.isfinite(res.speeds)) and np.all(np.isfinite(res.times))
    assert res.speeds.min() >= 0.0
    dt = np.diff(res.times)
    assert np.all(dt >= -1e-12), "times must not decrease"
    moving = np.diff(s) > same_tol
    assert np.all(dt[moving] > 0), "times must increase where the vehicle moves"


def time_objective(speeds, times, s, kappa, dt=PARAMS.dt, lam=PARAMS.lambda_step):
    """Eq. (smooth)'s objective of a profile given at points (s, times), sampled every dt [s]."""
    tk = np.arange(times[0], times[-1] + 1e-9, dt)
    v = np.interp(tk, times, speeds)
    x = np.interp(tk, times, s)
    return float(np.sum((v[1:] - kappa(x[1:])) ** 2) + lam * np.sum(np.diff(v) ** 2))


def curve_case(n=101, length=100.0, v_cruise=10.0, v_curve=5.0):
    """A ~10 s, ~100 m drive at ~10 m/s that slows to 5 m/s for a curve around 45..65 m."""
    s = np.linspace(0.0, length, n)
    v = np.full(n, v_cruise)
    c = (s > 45) & (s < 65)
    v[c] = v_cruise - (v_cruise - v_curve) * np.sin(np.pi * (s[c] - 45) / 20)
    return s, v


# -- feasible_profile --------------------------------------------------------------------------
def reference_profile(s, target, v0, a, vmax):
    """Plain sequential clipped forward-backward pass (the definition feasible_profile vectorises)."""
    cap = [min(max(t, 0.0), vmax) for t in target]
    for k in range(len(s) - 2, 0, -1):
        cap[k] = min(cap[k], math.sqrt(cap[k + 1] ** 2 + 2 * a * (s[k + 1] - s[k])))
    v = [v0]
    for k in range(len(s) - 1):
        ds = s[k + 1] - s[k]
        up = math.sqrt(v[k] ** 2 + 2 * a * ds)
        lo = math.sqrt(max(v[k] ** 2 - 2 * a * ds, 0.0))
        v.append(max(min(cap[k + 1], up), lo))
    return np.array(v)


@settings(max_examples=60)
@given(st.lists(st.floats(0.0, 5.0), min_size=1, max_size=40),
       st.lists(st.floats(-1.0, 20.0), min_size=41, max_size=41),
       st.floats(0.0, 16.0))
def test_feasible_profile_is_the_forward_backward_pass(steps, speeds, v0):
    s = np.concatenate([[0.0], np.cumsum(steps)])
    target = np.array(speeds[:len(s)])
    got = feasible_profile(s, target, v0, a_max=3.0, v_max=15.0)
    ref = reference_profile(s, target, v0, 3.0, 15.0)
    np.testing.assert_allclose(got, ref, atol=1e-6)
    # feasible: |v_{k+1}^2 - v_k^2| <= 2 a ds, and within the clipped targets except a braking ramp
    assert np.all(np.abs(np.diff(got ** 2)) <= 2 * 3.0 * np.diff(s) + 1e-6)


def test_feasible_profile_degenerate_inputs():
    assert feasible_profile([0.0], [5.0], None).tolist() == [5.0]
    assert feasible_profile([0.0, 10.0], [5.0, 20.0], None, 3.0, 15.0)[1] == pytest.approx(math.sqrt(25 + 60))
    np.testing.assert_allclose(feasible_profile([0.0, 0.0, 0.0], [9.0, 1.0, 1.0], 9.0), [9.0, 9.0, 9.0])
    t = profile_times([0.0, 10.0, 10.0, 20.0], [10.0, 10.0, 10.0, 0.0])
    np.testing.assert_allclose(t, [0.0, 1.0, 1.0, 3.0])


# -- property-based: random profiles obey the constraints and beat the clipped profile ----------
@st.composite
def profiles(draw, run_out: float = 0.0, with_stop: bool = True):
    """(s, targets, initial speed, input times, stop index): piecewise-constant or random-walk
    targets in [0.5, 12] m/s on a 20..200 m path, sometimes with a stop (with a duration), and
    run_out [m] more at the last target (to compare objectives without end-of-path effects)."""
    length = draw(st.floats(20.0, 200.0 - run_out))
    n = draw(st.integers(3, 60))
    gaps = np.array(draw(st.lists(st.floats(0.2, 1.0), min_size=n - 1, max_size=n - 1)))
    s = np.concatenate([[0.0], np.cumsum(gaps / gaps.sum() * length)])
    if draw(st.booleans()):  # piecewise constant
        k = draw(st.integers(1, 5))
        levels = draw(st.lists(st.floats(0.5, 12.0), min_size=k, max_size=k))
        cuts = sorted(draw(st.lists(st.integers(1, n - 1), min_size=k - 1, max_size=k - 1)))
        v = np.empty(n)
        for level, a, b in zip(levels, [0, *cuts], [*cuts, n]):
            v[a:b] = level
    else:  # random walk
        v0 = draw(st.floats(0.5, 12.0))
        steps = draw(st.lists(st.floats(-1.5, 1.5), min_size=n - 1, max_size=n - 1))
        v = np.clip(v0 + np.concatenate([[0.0], np.cumsum(steps)]), 0.5, 12.0)
    if run_out > 0:
        s = np.concatenate([s, s[-1] + np.linspace(0, run_out, 9)[1:]])
        v = np.concatenate([v, np.full(8, v[-1])])
        n = len(s)
    initial = draw(st.one_of(st.none(), st.floats(0.0 if with_stop else 0.5, 12.0)))
    v1 = v[0] if initial is None else initial
    times = None
    stop = None
    if with_stop and n >= 5 and draw(st.booleans()):  # a stop with a duration: repeated samples in the middle
        stop = draw(st.integers(2, n - 3))
        # only stops the start speed can brake for (an impossible stop falls back, tested below)
        if s[stop] >= v1 ** 2 / (2 * PARAMS.a_max) + 2 * v1 * PARAMS.dt + 0.5:
            reps = draw(st.integers(0, 4))
            s = np.concatenate([s[:stop + 1], np.full(reps, s[stop]), s[stop + 1:]])
            v = np.concatenate([v[:stop], np.zeros(reps + 1), v[stop + 1:]])
            times = profile_times(s, np.maximum(v, 0.5))
            times[stop + 1:] += np.concatenate([0.4 * np.arange(1, reps + 1),
                                                np.full(len(s) - stop - 1 - reps, 0.4 * reps)])
        else:
            stop = None
    return s, v, initial, times, stop


def _smooth_case(case):
    s, v, initial, times, stop = case
    res = SMOOTHER.smooth(s, v, initial_speed=initial, input_times=times)
    assert not res.fallback, res.message
    assert res.converged
    stop_idx = [] if stop is None else list(range(stop, stop + int(np.sum(s == s[stop]))))
    return res, stop_idx, kappa_fn(s, v, stop_idx)


@settings(max_examples=100)
@given(profiles())
def test_random_profiles_obey_every_constraint(case):
    s, v, initial, times, stop = case
    res, stop_idx, kappa = _smooth_case(case)
    assert_output(res, s)
    assert_constraints(res, kappa)
    assert res.speeds[0] == pytest.approx(v[0] if initial is None else initial)
    assert res.times[0] == 0.0
    if stop is not None:
        assert np.all(res.speeds[stop_idx] == 0.0)
        dur = times[stop_idx[-1]] - times[stop_idx[0]]
        assert res.times[stop_idx[-1]] - res.times[stop_idx[0]] == pytest.approx(dur, abs=1e-9)
        assert res.speeds[-1] > 0 and res.times[-1] > res.times[stop_idx[-1]]


FINE = VelocitySmoother(SmootherParams(dt=0.1, n_steps=150))


def objectives(smoother, s, v, initial):
    """(smoothed, clipped) values of eq. (smooth)'s objective sampled every dt, both evaluated as
    speeds over time: the smoother's own solution points, and feasible_profile on a 0.1 m grid
    (so it stays below kappa between its points) timed exactly for speeds linear in distance."""
    p = smoother.params
    res = smoother.smooth(s, v, initial_speed=initial)
    assert res.converged and not res.fallback, res.message
    kappa = kappa_fn(s, v)
    v1 = v[0] if initial is None else initial
    dense = np.union1d(s, np.arange(0.0, s[-1], 0.1))
    fp = feasible_profile(dense, kappa(dense), v1, p.a_max, p.v_max)
    ds, va, vb = np.diff(dense), fp[:-1], fp[1:]
    with np.errstate(divide="ignore", invalid="ignore"):
        step = np.where(np.abs(vb - va) > 1e-9, ds * np.log(vb / va) / (vb - va), ds / va)
    fp_t = np.concatenate([[0.0], np.cumsum(step)])
    return (time_objective(res.grid_speeds, res.grid_times, res.grid_s, kappa, p.dt, p.lambda_step),
            time_objective(fp, fp_t, dense, kappa, p.dt, p.lambda_step))


@pytest.mark.parametrize("smoother, rel, absolute", [(SMOOTHER, 0.15, 1.0), (FINE, 0.05, 0.3)],
                         ids=["dt0.25", "dt0.1"])
@settings(max_examples=30)
@given(case=profiles(run_out=40.0, with_stop=False))
def test_random_profiles_are_no_worse_than_the_clipped_profile(smoother, rel, absolute, case):
    """The smoothed profile is not further from eq. (smooth)'s optimum than the clipped input.

    The smoother's horizon runs past the path end at the final target, so the profiles end with
    a run-out at that target where both settle. (No stops: kappa -> 0 linearly in distance makes
    any arrival time-asymptotic.) Allowance: the NLP's explicit Euler steps (the paper's
    dynamics) react one step late and brake over (v dt / 2) more distance than the exactly-timed
    clipped profile, which costs on abrupt target steps and at a steep start: in 900 random
    profiles the worst were +2.6% (dt = 0.1 s) and +11% (dt = 0.25 s), or < 1 in absolute terms
    on small objectives; the median ratio is ~0.8 (see the aggregate test below). A later draw
    found +4.2% at dt = 0.1 s: starting at 5 m/s with the target down to 1 m/s 1.2 m ahead.
    """
    s, v, initial, _, _ = case
    j_smooth, j_clip = objectives(smoother, s, v, initial)
    assert j_smooth <= j_clip * (1 + rel) + absolute, (j_smooth, j_clip)


def test_smoothing_is_closer_to_the_optimum_than_clipping_on_average():
    """Over 40 random piecewise-constant / random-walk profiles: most improve, clearly."""
    rng = np.random.default_rng(7)
    ratios = []
    for _ in range(40):
        n = int(rng.integers(10, 50))
        s = np.concatenate([[0.0], np.cumsum(rng.uniform(0.5, 4.0, n - 1))])
        if rng.random() < 0.5:
            v = np.repeat(rng.uniform(0.5, 12.0, 4), int(np.ceil(n / 4)))[:n]
        else:
            v = np.clip(rng.uniform(0.5, 12.0) + np.cumsum(rng.uniform(-1.5, 1.5, n)), 0.5, 12.0)
        s = np.concatenate([s, s[-1] + np.arange(1, 9) * 5.0])
        v = np.concatenate([v, np.full(8, v[-1])])
        j_smooth, j_clip = objectives(SMOOTHER, s, v, float(rng.uniform(0.5, 12.0)))
        if j_clip > 1.0:
            ratios.append(j_smooth / j_clip)
    assert len(ratios) >= 20
    assert np.median(ratios) < 0.95 and np.mean(ratios) < 1.0, np.round(ratios, 3)


# -- scenarios --------------------------------------------------------------------------------
def test_curve_slowdown_is_converged_and_smoother_than_the_target():
    s, v = curve_case()
    res = SMOOTHER.smooth(s, v)
    assert res.converged and not res.fallback and res.message == ""
    assert res.iterations > 0 and res.n_solves == 1
    assert_output(res, s)
    assert_constraints(res, kappa_fn(s, v))
    assert np.sum(np.diff(res.speeds) ** 2) < 0.75 * np.sum(np.diff(v) ** 2)
    assert 10.0 < res.times[-1] < 13.0  # ~100 m at up to 10 m/s with a slowdown
    assert res.speeds[np.argmin(np.abs(s - 55))] <= 5.0 + TOL  # the curve's target holds
    assert res.solve_time > 0


def test_stop_in_the_middle_keeps_its_duration_and_resumes():
    s = np.concatenate([np.linspace(0, 50, 51), np.full(10, 50.0), np.linspace(51, 100, 50)])
    v = np.concatenate([np.full(50, 8.0), np.zeros(11), np.full(50, 8.0)])
    tin = profile_times(s, np.maximum(v, 1.0))
    tin[51:] += np.concatenate([0.3 * np.arange(1, 11), np.full(50, 3.0)])  # a 3 s stop
    res = SMOOTHER.smooth(s, v, input_times=tin, t0=5.0)
    assert res.converged and not res.fallback
    assert res.times[0] == 5.0
    assert np.all(res.speeds[50:61] == 0.0)
    assert res.times[60] - res.times[50] == pytest.approx(3.0)
    np.testing.assert_allclose(np.diff(res.times[50:61]), 0.3)
    assert res.speeds[45] > 1.0 and res.speeds[49] < res.speeds[45]  # braking into the stop
    assert np.all(res.speeds[62:] > 0) and res.speeds[-1] > 5.0  # motion resumes
    assert np.all(np.diff(res.times[61:]) > 0)
    assert_constraints(res, kappa_fn(s, v, list(range(50, 61))))


def test_stop_at_the_end_and_start_from_standstill():
    s = np.linspace(0, 60, 31)
    v = np.full(31, 10.0)
    v[0] = 0.0
    v[-1] = 0.0
    res = SMOOTHER.smooth(s, v)  # starts at rest (target 0 at the start), stops at the end
    assert res.converged and not res.fallback, res.message
    assert res.speeds[0] == 0.0 and res.speeds[-1] == 0.0 and res.speeds[15] > 3.0
    assert_output(res, s)
    assert_constraints(res, kappa_fn(s, v, [0, 30]))


def test_smooth_trajectory_keeps_the_observed_part():
    s, v = curve_case(n=61, length=100.0)
    ang = s / 100.0
    xy = np.column_stack([30 * np.sin(ang) + s * 0.5, 30 * (1 - np.cos(ang))])
    traj = Trajectory.from_path(xy, v, t0=2.0)
    k = 17
    out, res = SMOOTHER.smooth_trajectory(traj, from_index=k)
    assert res.converged and not res.fallback
    for name in ("t", "x", "y", "heading", "speed", "acceleration"):
        np.testing.assert_array_equal(getattr(out, name)[:k], getattr(traj, name)[:k])
    np.testing.assert_array_equal(out.x, traj.x)
    np.testing.assert_array_equal(out.y, traj.y)
    np.testing.assert_array_equal(out.heading, traj.heading)
    assert np.all(np.diff(out.t) > 0)
    assert out.speed[k - 1] == traj.speed[k - 1]
    assert not np.allclose(out.speed[k:], traj.speed[k:])  # smoothed after k
    # accelerations follow the new speeds; within the limit
    np.testing.assert_allclose(out.acceleration[k:], time_derivative(out.speed, out.t)[k:])
    assert np.abs(out.acceleration[k:]).max() <= PARAMS.a_max + 0.05
    # from_index 0 re-times everything from the first state
    out0, res0 = SMOOTHER.smooth_trajectory(traj)
    assert out0.t[0] == traj.t[0] and out0.speed[0] == traj.speed[0] and res0.converged


def test_smooth_trajectory_keeps_a_stop_duration():
    s = np.concatenate([np.linspace(0, 30, 16), np.full(20, 30.0), np.linspace(32, 60, 15)])
    xy = np.column_stack([s, np.zeros_like(s)])
    v = np.where(np.isclose(s, 30.0), 0.0, 7.0)
    traj = Trajectory.from_path(xy, v)
    t = np.array(traj.t)
    t[16:] += np.concatenate([0.1 * np.arange(1, 21), np.full(15, 2.0)])  # 2 s standing
    traj = Trajectory(t, traj.x, traj.y, np.zeros(len(s)), traj.speed, traj.acceleration)
    out, res = SMOOTHER.smooth_trajectory(traj, from_index=3)
    assert res.converged and not res.fallback, res.message
    assert out.t[35] - out.t[15] == pytest.approx(2.0)
    assert np.all(out.speed[15:36] == 0.0)


def test_long_path_is_solved_in_rolling_windows():
    s = np.linspace(0, 600, 601)
    v = 9.0 + 3.0 * np.sin(s / 40.0)
    v[300:320] = 3.0  # a sharp slowdown far beyond the first horizon
    res = SMOOTHER.smooth(s, v)
    assert res.converged and not res.fallback, res.message
    assert res.n_solves > 1
    assert_output(res, s)
    assert_constraints(res, kappa_fn(s, v))
    assert res.grid_s[-1] >= 600.0


def test_dense_knots_beyond_the_grid_capacity():
    s = np.linspace(0, 150, 1501)  # 0.1 m spacing, all knots distinct
    v = 8.0 + 2.0 * np.sin(s / 3.0)
    res = SMOOTHER.smooth(s, v)
    assert res.converged and not res.fallback, res.message
    assert_constraints(res, kappa_fn(s, v))
    assert_output(res, s)


def test_initial_speed_above_the_target_brakes_at_a_max():
    s = np.linspace(0, 80, 41)
    v = np.full(41, 5.0)
    res = SMOOTHER.smooth(s, v, initial_speed=12.0)
    assert res.converged and not res.fallback, res.message
    assert res.speeds[0] == 12.0
    dv = np.diff(res.grid_speeds)
    ramp = int(math.ceil((12.0 - 5.0) / (PARAMS.a_max * PARAMS.dt)))
    np.testing.assert_allclose(dv[:ramp - 1], -PARAMS.a_max * PARAMS.dt, atol=1e-9)
    assert_constraints(res, kappa_fn(s, v))
    assert res.speeds[-1] == pytest.approx(5.0, abs=0.05)


def test_degenerate_inputs():
    one = SMOOTHER.smooth([3.0], [7.0], t0=1.5)
    assert one.speeds.tolist() == [7.0] and one.times.tolist() == [1.5] and not one.fallback
    two = SMOOTHER.smooth([0.0, 10.0], [6.0, 6.0])
    assert two.converged and two.times[1] == pytest.approx(10.0 / 6.0, rel=0.05)
    zero = SMOOTHER.smooth([5.0, 5.0, 5.0], [4.0, 4.0, 4.0])
    assert not zero.fallback and np.all(zero.times == 0.0) and np.all(zero.speeds == 4.0)
    still = SMOOTHER.smooth([5.0, 5.0, 5.0], [0.0, 0.0, 0.0], input_times=[0.0, 1.0, 2.5])
    assert not still.fallback and still.times.tolist() == [0.0, 1.0, 2.5] and np.all(still.speeds == 0)
    up = SMOOTHER.smooth([0.0, 10.0], [0.0, 20.0])  # target above v_max is clipped
    assert up.converged and up.speeds.max() <= PARAMS.v_max + TOL
    with pytest.raises(ValueError, match="NaN"):
        SMOOTHER.smooth([0.0, np.nan], [1.0, 1.0])
    with pytest.raises(ValueError, match="NaN"):
        SMOOTHER.smooth([0.0, 1.0], [1.0, np.nan])
    with pytest.raises(ValueError, match="non-decreasing"):
        SMOOTHER.smooth([0.0, 2.0, 1.0], [1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match="points"):
        SMOOTHER.smooth([0.0, 1.0], [1.0])
    with pytest.raises(ValueError, match="initial_speed"):
        SMOOTHER.smooth([0.0, 1.0], [1.0, 1.0], initial_speed=float("nan"))


# -- failures fall back loudly, to a feasible profile ------------------------------------------
def assert_feasible_profile(res, s, target, v1, p=PARAMS):
    v = res.speeds
    assert v[0] == pytest.approx(v1)
    assert np.all(np.abs(np.diff(v ** 2)) <= 2 * p.a_max * np.diff(s) + 1e-6)
    assert np.all(v <= np.maximum(np.clip(target, 0, p.v_max), v1) + 1e-9)
    assert_output(res, s)


def test_iteration_limit_falls_back_with_a_message():
    s, v = curve_case()
    res = VelocitySmoother(SmootherParams(max_iter=1)).smooth(s, v)
    assert res.fallback and not res.converged
    assert "IPOPT" in res.message and "Maximum_Iterations" in res.message
    assert res.iterations >= 1
    assert_feasible_profile(res, s, v, v[0])
    np.testing.assert_allclose(res.speeds, feasible_profile(s, v, None, 3.0, 15.0))


def test_impossible_stop_falls_back():
    s = np.array([0.0, 2.0, 30.0])
    v = np.array([12.0, 0.0, 10.0])  # stop 2 m ahead at 12 m/s: needs 24 m
    res = SMOOTHER.smooth(s, v, input_times=[0.0, 1.0, 5.0])
    assert res.fallback and "cannot stop" in res.message
    assert_feasible_profile(res, s, v, 12.0)


def test_untraversable_path_terminates():
    s = np.linspace(0, 100, 11)
    res = SMOOTHER.smooth(s, np.zeros(11), initial_speed=0.0)
    assert res.fallback and res.message
    crawl = SMOOTHER.smooth(s, np.full(11, 0.15), initial_speed=0.0)
    assert crawl.fallback and "max_duration" in crawl.message
    assert crawl.solve_time < 10.0


def test_solvers_are_built_once_and_reused():
    s, v = curve_case()
    SMOOTHER.smooth(s, v)
    before = dict(vsm._SOLVER_CACHE)
    for scale in (0.99, 1.0, 1.01):
        res = SMOOTHER.smooth(s, v * scale)
        assert res.converged
    other = VelocitySmoother(PARAMS)
    other.smooth(s, v)
    assert all(vsm._SOLVER_CACHE[k] is f for k, f in before.items())
    assert len(vsm._SOLVER_CACHE) == len(before)
