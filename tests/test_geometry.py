"""The shared geometry: angle wrapping in both conventions and the time derivative."""

import math

import numpy as np
import pytest

from igp2_sumo.map.geometry import time_derivative, wrap_angle, wrap_angle_from_minus_pi


@pytest.mark.parametrize("angle, wrapped", [
    (0.0, 0.0), (math.pi / 2, math.pi / 2), (3 * math.pi / 2, -math.pi / 2),
    (-3 * math.pi / 2, math.pi / 2), (2 * math.pi + 0.25, 0.25), (-7.0, -7.0 + 2 * math.pi),
])
def test_angles_wrap_into_one_turn(angle, wrapped):
    for wrap in (wrap_angle, wrap_angle_from_minus_pi):
        assert wrap(angle) == pytest.approx(wrapped, abs=1e-12)
        assert wrap(np.array([angle, angle]))[1] == pytest.approx(wrapped, abs=1e-12)


def test_the_two_wraps_differ_only_at_the_half_turn():
    # the planner's headings are in (-pi, pi]; the other convention keeps -pi
    assert wrap_angle(-math.pi) == pytest.approx(math.pi)
    assert wrap_angle_from_minus_pi(math.pi) == pytest.approx(-math.pi)
    a = np.random.default_rng(0).uniform(-20.0, 20.0, 10000)
    assert np.all((wrap_angle(a) > -math.pi) & (wrap_angle(a) <= math.pi))
    assert np.all((wrap_angle_from_minus_pi(a) >= -math.pi) & (wrap_angle_from_minus_pi(a) < math.pi))
    assert np.allclose(wrap_angle(a), wrap_angle_from_minus_pi(a), atol=1e-12)


def test_a_scalar_wraps_exactly_like_the_array_it_is_part_of():
    a = np.random.default_rng(1).uniform(-20.0, 20.0, 2000)
    for wrap in (wrap_angle, wrap_angle_from_minus_pi):
        whole = wrap(a)
        assert all(wrap(float(x)) == w for x, w in zip(a, whole))


def test_time_derivative_is_central_inside_one_sided_at_the_ends_and_zero_for_no_time():
    t = np.array([0.0, 1.0, 1.0, 3.0])          # a duplicated sample at t = 1
    v = np.array([0.0, 2.0, 2.0, 6.0])
    # segment slopes 2, 0 (no time), 2
    assert np.allclose(time_derivative(v, t), [2.0, 1.0, 1.0, 2.0])
    assert np.array_equal(time_derivative(np.array([5.0]), np.array([0.0])), [0.0])
    assert np.allclose(time_derivative(np.array([1.0, 4.0]), np.array([0.0, 0.5])), [6.0, 6.0])
