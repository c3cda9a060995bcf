"""Trajectories, the reward and the collision check: the value layer MCTS and A* build on.

Trajectory operations (slice, concat, at, resample) must keep times ordered and states
consistent; the reward elements must be zero where the paper's reward has nothing to
penalise and grow with what it does penalise; the normalised reward must stay strictly
above r_coll = r_term = -1; the separating-axis test must get oriented boxes right where
cheaper tests do not.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from igp2_sumo.core import AgentState, Trajectory
from igp2_sumo.core.reward import RewardWeights, reward
from igp2_sumo.map.geometry import box_corners, boxes_overlap
from igp2_sumo.planning.collision import first_collision

L, W = 4.5, 1.8      # car length and width [m]


def straight(speed: float, duration: float, dt: float = 0.1, heading: float = 0.0, t0: float = 0.0,
             start=(0.0, 0.0)) -> Trajectory:
    """Constant-speed straight driving sampled every dt."""
    t = t0 + dt * np.arange(int(round(duration / dt)) + 1)
    d = speed * (t - t0)
    return Trajectory(t, start[0] + d * math.cos(heading), start[1] + d * math.sin(heading),
                      np.full(len(t), heading), np.full(len(t), speed), np.zeros(len(t)))


def braking(v0: float, deceleration: float, duration: float, dt: float = 0.05) -> Trajectory:
    """Cruise 1 s at v0, brake at a constant deceleration to a standstill, stand until `duration`."""
    t = dt * np.arange(int(round(duration / dt)) + 1)
    t_brake = v0 / deceleration
    tb = np.clip(t - 1.0, 0.0, t_brake)
    speed = v0 - deceleration * tb
    x = v0 * np.minimum(t, 1.0) + v0 * tb - 0.5 * deceleration * tb ** 2
    acc = np.where((t > 1.0) & (t < 1.0 + t_brake), -deceleration, 0.0)
    return Trajectory(t, x, np.zeros(len(t)), np.zeros(len(t)), speed, acc)


def arc(radius: float, speed: float, duration: float, dt: float = 0.1) -> Trajectory:
    """Counter-clockwise circle of `radius` driven at constant speed, starting at (radius, 0)."""
    t = dt * np.arange(int(round(duration / dt)) + 1)
    phi = speed * t / radius
    heading = np.pi - np.mod(np.pi - (phi + np.pi / 2), 2 * np.pi)
    return Trajectory(t, radius * np.cos(phi), radius * np.sin(phi), heading, np.full(len(t), speed),
                      np.zeros(len(t)))


# -- trajectory operations --------------------------------------------------------------------
def test_slice_keeps_exactly_the_samples_in_the_window():
    traj = straight(5.0, 10.0)
    part = traj.slice(2.0, 4.0)
    assert part.start_time == pytest.approx(2.0) and part.end_time == pytest.approx(4.0)
    assert len(part) == 21
    assert np.allclose(part.x, 5.0 * part.t)
    # open ends and a window between two samples
    assert traj.slice(None, 1.0).start_time == traj.start_time
    assert traj.slice(9.0, None).end_time == traj.end_time
    between = traj.slice(2.03, 2.07)
    assert len(between) == 1 and between.start_time == pytest.approx(2.03)
    assert between.x[0] == pytest.approx(5.0 * 2.03)


def test_concat_continues_in_time_and_drops_the_shared_sample():
    first = straight(5.0, 2.0)
    second = straight(5.0, 3.0, t0=2.0, start=(10.0, 0.0))
    both = first.concat(second)
    assert len(both) == len(first) + len(second) - 1          # the sample at t=2 once
    assert np.all(np.diff(both.t) > 0)
    assert both.end_time == pytest.approx(5.0)
    assert np.allclose(both.x, 5.0 * both.t)
    # slicing the joined trajectory back gives the pieces
    assert np.allclose(both.slice(None, 2.0).x, first.x)
    assert np.allclose(both.slice(2.0, None).x, second.x)
    # a piece entirely in the past adds nothing
    assert len(both.concat(first)) == len(both)


def test_at_interpolates_and_clamps():
    traj = straight(4.0, 5.0, dt=0.5)
    s = traj.at(1.25)
    assert s.time == 1.25 and s.x == pytest.approx(5.0) and s.speed == pytest.approx(4.0)
    before, after = traj.at(-3.0), traj.at(99.0)
    assert before.x == pytest.approx(0.0) and after.x == pytest.approx(20.0)
    assert before.time == -3.0 and after.time == 99.0
    # heading interpolation goes the short way across +-pi
    turn = Trajectory([0.0, 1.0], [0.0, 1.0], [0.0, 0.0], [math.pi - 0.1, -math.pi + 0.1], [1.0, 1.0],
                      [0.0, 0.0])
    assert abs(turn.at(0.5).heading) == pytest.approx(math.pi)
    # a single-sample trajectory answers any time with its one state
    single = Trajectory.from_states([AgentState(3.0, (1.0, 2.0), 0.5, 2.0)])
    assert single.at(7.0).position.tolist() == [1.0, 2.0] and single.at(7.0).time == 7.0


def test_resample_reproduces_a_linear_motion_on_any_grid():
    traj = arc(20.0, 8.0, 6.0, dt=0.1)
    coarse = traj.resample(0.3)
    assert np.allclose(np.diff(coarse.t), 0.3)
    assert coarse.start_time == traj.start_time and coarse.end_time <= traj.end_time + 1e-9
    # every resampled point lies on the circle (chord error of 0.1 s steps is tiny)
    assert np.allclose(np.hypot(coarse.x, coarse.y), 20.0, atol=0.02)
    # headings stay wrapped to (-pi, pi] and match the samples they came from
    assert np.all(coarse.heading <= math.pi) and np.all(coarse.heading > -math.pi)
    back = coarse.resample(0.1, end=coarse.end_time)
    idx = np.searchsorted(traj.t, back.t[::3] - 1e-9)
    assert np.allclose(np.cos(back.heading[::3] - traj.heading[idx]), 1.0, atol=1e-6)
    # resampling onto the original grid is the identity
    same = traj.resample(0.1)
    assert np.allclose(same.x, traj.x) and np.allclose(same.y, traj.y)


@given(st.lists(st.floats(0.01, 1.0), min_size=1, max_size=20), st.floats(0.0, 1.0))
def test_at_stays_between_neighbouring_samples(steps, fraction):
    t = np.concatenate([[0.0], np.cumsum(steps)])
    x = np.cumsum(np.concatenate([[0.0], steps])) * 3.0
    traj = Trajectory(t, x, np.zeros(len(t)), np.zeros(len(t)), np.full(len(t), 3.0), np.zeros(len(t)))
    query = fraction * traj.end_time
    s = traj.at(query)
    i = min(int(np.searchsorted(t, query, side="right")) - 1, len(t) - 2)
    assert x[i] - 1e-9 <= s.x <= x[i + 1] + 1e-9
    assert s.x == pytest.approx(3.0 * query)


# -- reward -----------------------------------------------------------------------------------
def test_constant_speed_straight_has_no_jerk_or_curvature_cost():
    r = reward(straight(8.0, 5.0))
    assert r.elements["time"] == pytest.approx(5.0)
    for element in ("jerk_lon", "jerk_lat", "curvature", "safety"):
        assert r.elements[element] == pytest.approx(0.0, abs=1e-12)
    assert r.total == pytest.approx(-5.0)


def test_curvature_counts_the_total_turning():
    # a quarter circle turns pi/2 whatever the radius; jerk is still zero at constant speed
    for radius in (10.0, 25.0):
        quarter = arc(radius, 5.0, (math.pi / 2) * radius / 5.0, dt=0.05)
        r = reward(quarter)
        assert r.elements["curvature"] == pytest.approx(math.pi / 2, rel=0.02)
        assert r.elements["jerk_lon"] == pytest.approx(0.0, abs=1e-9)


def test_a_harsher_stop_costs_more_than_a_gentle_one():
    gentle, harsh = braking(10.0, 2.0, 8.0), braking(10.0, 6.0, 8.0)
    assert gentle.duration == harsh.duration
    rg, rh = reward(gentle), reward(harsh)
    # integral of |jerk| is the total change of acceleration: 2 x deceleration
    assert rg.elements["jerk_lon"] == pytest.approx(4.0, rel=0.05)
    assert rh.elements["jerk_lon"] == pytest.approx(12.0, rel=0.05)
    assert rh.total < rg.total
    assert rh.normalised < rg.normalised


def smooth_drive(duration: float = 12.0, dt: float = 0.05) -> Trajectory:
    """Weaving and surging: speed 8 + 2 sin t [m/s], heading 0.3 sin(t/2) [rad]."""
    t = dt * np.arange(int(round(duration / dt)) + 1)
    speed = 8.0 + 2.0 * np.sin(t)
    heading = 0.3 * np.sin(0.5 * t)
    x = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] * np.cos(heading[1:]) + speed[:-1] * np.cos(heading[:-1])) * dt)])
    y = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] * np.sin(heading[1:]) + speed[:-1] * np.sin(heading[:-1])) * dt)])
    return Trajectory(t, x, y, heading, speed, 2.0 * np.cos(t))


def test_reward_elements_add_up_over_consecutive_pieces():
    # The observed part of a trajectory must contribute the same amount whatever follows it
    # (goal recognition's r_bar), so the elements are integrals that add up over pieces.
    traj = smooth_drive()
    whole = reward(traj)
    assert all(whole.elements[k] > 0 for k in ("time", "jerk_lon", "jerk_lat", "curvature"))
    # Exactly for time; the derivatives are finite differences on the reward's coarse grid
    # (RewardWeights.resolution), so they differ only near the cut: at most one grid step of
    # the integrand on either side.
    for cut in (3.0, 5.0, 5.25, 7.7):
        a, b = reward(traj.slice(None, cut)), reward(traj.slice(cut, None))
        assert a.elements["time"] + b.elements["time"] == pytest.approx(whole.elements["time"])
        assert a.elements["curvature"] + b.elements["curvature"] == pytest.approx(whole.elements["curvature"],
                                                                                  rel=0.01)
        step = max(getattr(RewardWeights(), "resolution", 0.0), 0.05)
        for element, integrand in (("jerk_lon", traj.jerk), ("jerk_lat", traj.lateral_jerk)):
            gap = abs(a.elements[element] + b.elements[element] - whole.elements[element])
            assert gap <= 2.0 * step * np.abs(integrand).max(), (cut, element)
            assert gap < 0.1 * whole.elements[element], (cut, element)


def test_safety_accrues_only_below_the_safe_headway():
    traj = straight(8.0, 4.0)
    far = reward(traj, headway=np.full(len(traj), 3.0))
    close = reward(traj, headway=np.full(len(traj), 0.5))
    none = reward(traj, headway=np.full(len(traj), np.inf))
    assert far.elements["safety"] == 0.0 and none.elements["safety"] == 0.0
    assert close.elements["safety"] == pytest.approx(0.5 * 4.0)
    assert close.total < far.total


trajectories = st.builds(
    lambda steps, speeds, accs, heads: Trajectory(
        np.concatenate([[0.0], np.cumsum(steps)]), np.cumsum(np.concatenate([[0.0], steps])),
        np.zeros(len(steps) + 1), np.array(heads[: len(steps) + 1]),
        np.array(speeds[: len(steps) + 1]), np.array(accs[: len(steps) + 1])),
    st.lists(st.floats(0.01, 1.0), min_size=1, max_size=40),
    st.lists(st.floats(0.0, 40.0), min_size=41, max_size=41),
    st.lists(st.floats(-10.0, 10.0), min_size=41, max_size=41),
    st.lists(st.floats(-math.pi, math.pi), min_size=41, max_size=41))


@given(trajectories)
def test_normalised_reward_of_any_trajectory_is_above_minus_one(traj):
    r = reward(traj)
    assert all(math.isfinite(v) and v >= 0.0 for v in r.elements.values())
    assert -1.0 < r.normalised <= 0.0
    # monotone in the total: more cost, lower normalised reward
    heavier = RewardWeights(time=2.0)
    if r.elements["time"] > 0:
        assert reward(traj, heavier).normalised < r.normalised


@given(st.floats(1.0, 15.0), st.floats(0.5, 60.0), st.floats(0.5, 30.0))
def test_normalised_reward_decreases_with_duration(speed, duration, extra):
    short, long = reward(straight(speed, duration, dt=0.5)), reward(straight(speed, duration + extra, dt=0.5))
    assert long.normalised < short.normalised
    assert long.normalised > -1.0


# -- collision checks -------------------------------------------------------------------------
def overlap(a, b) -> bool:
    """a, b: (x, y, heading) of two cars."""
    return bool(boxes_overlap(a[0], a[1], a[2], L, W, b[0], b[1], b[2], L, W))


def test_box_corners_are_the_rectangle():
    corners = box_corners(1.0, 2.0, math.pi / 2, L, W)
    assert corners.shape == (4, 2)
    xs, ys = sorted(corners[:, 0]), sorted(corners[:, 1])
    assert xs[0] == pytest.approx(1.0 - W / 2) and xs[-1] == pytest.approx(1.0 + W / 2)
    assert ys[0] == pytest.approx(2.0 - L / 2) and ys[-1] == pytest.approx(2.0 + L / 2)


@pytest.mark.parametrize("a, b, expected, why", [
    ((0, 0, 0), (3.0, 0.5, 0), True, "overlapping, same heading"),
    ((0, 0, 0), (4.5, 0, 0), True, "touching bumpers"),
    ((0, 0, 0), (0, 1.8, 0), True, "touching sides"),
    ((0, 0, 0), (4.6, 0, 0), False, "10 cm apart, one behind the other"),
    ((0, 0, 0), (0, 1.9, 0), False, "10 cm apart, side by side"),
    ((0, 0, 0), (0, 2.0, math.pi), False, "side by side in opposite directions"),
    ((0, 0, 0), (3.0, 0, math.pi / 2), True, "T-bone: nose into the side"),
    ((0, 0, 0), (3.3, 0, math.pi / 2), False, "crossing ahead, 15 cm clear"),
    ((0, 0, math.pi / 4), (1.0, 1.0, -math.pi / 4), True, "rotated, crossing"),
])
def test_boxes_overlap_on_hand_placed_pairs(a, b, expected, why):
    assert overlap(a, b) is expected, why
    assert overlap(b, a) is expected, why + " (swapped)"


def test_separating_axis_test_beats_circles_and_axis_aligned_boxes():
    # Side by side 2 m apart: the bounding circles (radius 2.42 m) overlap, the boxes do not.
    assert math.hypot(0.0, 2.0) < math.hypot(L, W)
    assert not overlap((0, 0, 0), (0, 2.0, 0))
    # Two cars heading north-east, 2.12 m apart across their heading: their axis-aligned
    # bounding boxes (half extent 2.23 m) overlap, the cars do not.
    a, b = (0.0, 0.0, math.pi / 4), (1.5, -1.5, math.pi / 4)
    ca, cb = box_corners(*a, L, W), box_corners(*b, L, W)
    aabb_overlap = (ca[:, 0].max() >= cb[:, 0].min() and cb[:, 0].max() >= ca[:, 0].min()
                    and ca[:, 1].max() >= cb[:, 1].min() and cb[:, 1].max() >= ca[:, 1].min())
    assert aabb_overlap
    assert not overlap(a, b)
    # ...and the same pair shifted 0.5 m closer along the normal does collide
    assert overlap(a, (1.1, -1.1, math.pi / 4))


def test_boxes_overlap_broadcasts_over_arrays():
    xs = np.linspace(-10, 10, 41)
    hit = boxes_overlap(xs, 0.0, 0.0, L, W, 0.0, 0.0, 0.0, L, W)
    assert hit.shape == xs.shape
    assert np.array_equal(hit, np.abs(xs) <= L)


def test_first_collision_finds_the_first_time_step_and_vehicle():
    steps = 40
    ego_xy = np.column_stack([np.arange(steps, dtype=float), np.zeros(steps)])   # 1 m per step east
    ego_h = np.zeros(steps)
    others_xy = np.zeros((3, steps, 2))
    others_h = np.zeros((3, steps))
    others_xy[0] = [30.0, 0.0]                       # parked ahead: hit when ego x >= 25.5
    others_xy[1, :, 0] = 15.0                        # crossing north at x=15, reaching y=0 at step 20
    others_xy[1, :, 1] = np.arange(steps) - 20.0
    others_h[1] = math.pi / 2
    others_xy[2] = [5.0, 3.0]                        # beside the road, never touched
    hit = first_collision(ego_xy, ego_h, L, W, others_xy, others_h, np.full(3, L), np.full(3, W))
    # brute force over every step and vehicle
    brute = [(k, i) for k in range(steps) for i in range(3)
             if overlap((ego_xy[k, 0], ego_xy[k, 1], 0.0), (others_xy[i, k, 0], others_xy[i, k, 1], others_h[i, k]))]
    assert hit == brute[0]
    assert hit[1] == 1 and 15 <= hit[0] <= 20           # the crossing car comes first
    # without the crossing car the parked one is hit at step 26 (front at 28.25 > rear 27.75)
    only = first_collision(ego_xy, ego_h, L, W, others_xy[[0, 2]], others_h[[0, 2]], np.full(2, L), np.full(2, W))
    assert only == (26, 0)
    assert first_collision(ego_xy, ego_h, L, W, others_xy[[2]], others_h[[2]], np.full(1, L), np.full(1, W)) is None
    assert first_collision(ego_xy, ego_h, L, W, np.zeros((0, steps, 2)), np.zeros((0, steps)), np.zeros(0),
                           np.zeros(0)) is None


# -- the cheaper forms give the reference values bit for bit ------------------------------------
def _reference_reward_elements(traj: Trajectory, weights: RewardWeights = RewardWeights()) -> list:
    """The reward's jerk and curvature elements as defined: on `Trajectory.sample` at the
    resolution, through the Trajectory's derived kinematics."""
    coarse = traj
    if traj.duration > 2 * weights.resolution and len(traj) > 2:
        times = np.arange(traj.t[0], traj.t[-1] + 1e-9, weights.resolution)
        if times[-1] < traj.t[-1] - 1e-9:
            times = np.append(times, traj.t[-1])
        coarse = traj.sample(times)

    def integral(values, coords):
        return 0.0 if len(values) < 2 else float(np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(coords)))

    return [("time", traj.duration), ("jerk_lon", integral(np.abs(coarse.jerk), coarse.t)),
            ("jerk_lat", integral(np.abs(coarse.lateral_jerk), coarse.t)),
            ("curvature", integral(np.abs(coarse.curvature), coarse.arc_length)), ("safety", 0.0)]


def test_reward_elements_are_those_of_the_resampled_trajectory_bit_for_bit():
    rng = np.random.default_rng(7)
    for k in range(400):
        n = int(rng.integers(1, 80))
        t = np.cumsum(rng.choice([0.0, 0.1, 0.7], n))          # repeated times included
        traj = Trajectory(t, np.cumsum(rng.normal(0, 1, n)), np.cumsum(rng.normal(0, 1, n)),
                          rng.uniform(-4, 4, n), rng.uniform(0, 15, n), rng.normal(0, 2, n))
        assert list(reward(traj).elements.items()) == _reference_reward_elements(traj), k


def test_trajectory_operations_return_read_only_arrays_they_own():
    a = straight(10.0, 2.0)
    b = straight(10.0, 2.0, t0=2.0, start=(20.0, 0.0))
    for traj in (a.concat(b), a.sample(np.array([0.0, 0.5, 1.0])), a.shifted(1.0), a.slice(0.5, 1.5)):
        for name in ("t", "x", "y", "heading", "speed", "acceleration"):
            arr = getattr(traj, name)
            assert arr.dtype == float and arr.ndim == 1 and not arr.flags.writeable
    times = np.array([0.0, 1.0])
    a.sample(times)
    assert times.flags.writeable                     # the caller's array is left alone


def test_trajectory_along_is_from_path_of_the_path_points():
    from igp2_sumo.map.polyline import Polyline
    from igp2_sumo.planlibrary.speed_profile import trajectory_along

    rng = np.random.default_rng(3)
    for _ in range(50):
        path = Polyline(np.cumsum(rng.uniform(0.2, 1.5, (int(rng.integers(2, 40)), 2)), axis=0))
        for _ in range(3):                              # the same path again: its samples are reused
            speeds = rng.uniform(0.0, 12.0, len(path.s))
            got = trajectory_along(path, speeds, 4.0, Trajectory.from_path(path.points[:2], [1, 1]).dims)
            s = np.concatenate([[0.0], path.s[(path.s > 1e-6) & (path.s < path.length - 1e-6)], [path.length]])
            want = Trajectory.from_path(path.position(s), np.interp(s, path.s, speeds), t0=4.0,
                                        heading=np.array(path.heading_at(np.minimum(s, path.length - 1e-6))))
            for name in ("t", "x", "y", "heading", "speed", "acceleration"):
                assert getattr(got, name).tobytes() == getattr(want, name).tobytes()
