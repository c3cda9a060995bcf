"""The pieces goal recognition is built from, on the S2 network: the trajectory comparison
that tells two found plans apart, the macro-action recording the expansion memo relies on,
and the per-context cache of the memo's context without other vehicles."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import scenario_network

from igp2_sumo.core import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.planlibrary.macro_actions import applicable_macro_actions
from igp2_sumo.planlibrary.maneuvers import DrivingContext
from igp2_sumo.recognition.expansion_memo import ExpansionCache
from igp2_sumo.recognition.goal_recognition import recognition_maneuver_params


@pytest.fixture(scope="module")
def s2_map(load_map):
    path = scenario_network("s2")
    if not path.exists():
        pytest.skip("networks/s2 not built (make networks)")
    return load_map(path)


def _start_before_junction(road_map) -> tuple[AgentState, object]:
    """A vehicle at 10 m/s, 40 m before the end of the longest lane that leads into a junction."""
    lane = max((lane for lane in road_map.lanes.values() if not lane.is_internal and lane.outgoing_connections),
               key=lambda lane: lane.length)
    s = max(lane.length - 40.0, 0.0)
    return AgentState(0.0, lane.position(s), float(lane.heading_at(s)), 10.0), lane


def test_same_course_tells_a_plan_from_a_different_one():
    t = np.linspace(0.0, 5.0, 51)
    x = 10.0 * t
    y = np.zeros_like(t)
    plan = Trajectory(t, x, y, np.zeros_like(t), np.full_like(t, 10.0), np.zeros_like(t))
    again = Trajectory(t, x + 1e-4, y, np.zeros_like(t), np.full_like(t, 10.0), np.zeros_like(t))
    later = plan.shifted(0.2)
    shorter = Trajectory(t[:-5], x[:-5], y[:-5], np.zeros(46), np.full(46, 10.0), np.zeros(46))
    assert plan.same_course(again) and again.same_course(plan)
    assert not plan.same_course(later)
    assert not plan.same_course(shorter)


def test_open_loop_reports_every_maneuver_it_drives(s2_map):
    state, lane = _start_before_junction(s2_map)
    context = DrivingContext(s2_map, recognition_maneuver_params())
    macros = applicable_macro_actions(state, context, lane)
    assert macros, "no macro action applies before a junction of S2"
    for macro in macros:
        seen = []
        traj, maneuvers = macro.open_loop(state, context, lambda m, piece, so_far: seen.append((m, piece, so_far)))
        plain, _ = macro.open_loop(state, context)
        assert [m for m, _, _ in seen] == maneuvers
        # each report comes after its maneuver: the trajectory so far ends where its piece does
        for _, piece, so_far in seen:
            assert so_far.end_time == pytest.approx(piece.end_time)
        assert seen[-1][2] is traj
        # recording changes nothing in the result
        assert np.array_equal(traj.t, plain.t) and np.array_equal(traj.x, plain.x)


def test_free_context_is_never_handed_to_another_context(s2_map):
    """The memo's context without other vehicles is kept per context; a context freed during
    the call must not pass its copy on to a new one (as an id()-keyed cache could)."""
    cache = ExpansionCache()
    state, _ = _start_before_junction(s2_map)
    params = recognition_maneuver_params()
    for steps in range(50, 90):
        # a context dropped each round: CPython tends to put the next one at the same address
        context = DrivingContext(s2_map, params, horizon_steps=steps)
        free = cache.free_context(context, state.dims)
        assert free.horizon_steps == steps and free.others is None
        assert cache.free_context(context, state.dims) is free
        del context, free
