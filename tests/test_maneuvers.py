"""The motion layer on the real scenario maps S1-S4: maneuvers, macro actions and their
closed-loop execution (paper, Sections III-A and III-B).

Every test starts from hand-placed states on the scenario networks; other vehicles are
hand-made `PredictedAgents` (constant velocity along their lanes, or a scripted motion),
so the expected behaviour can be worked out from the geometry.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import scenario_network

from igp2_sumo.core import AgentState, PointGoal, StoppingGoal
from igp2_sumo.core.observation import ManeuverKind
from igp2_sumo.core.predicted import PredictedAgents
from igp2_sumo.core.vehicle_model import bicycle_step
from igp2_sumo.map.road_map import wrap_angle
from igp2_sumo.planlibrary import (ControlParams, DrivingContext, MacroAction, MacroActionExecutor, MacroKind,
                                   applicable_macro_actions, simulate_macro)
from igp2_sumo.planlibrary.constant_velocity import constant_velocity_prediction
from igp2_sumo.planlibrary.give_way import CONSERVATIVE, PREDICTED, conflict_zone
from igp2_sumo.planlibrary.maneuvers import ManeuverNotApplicable, ManeuverParams, lane_change, stop
from igp2_sumo.planlibrary.paths import LaneSequence

DT = 0.1
STEPS = 301                     # 30 s of predictions
HALF = 2.25                     # half a car length [m]


@pytest.fixture(scope="module")
def maps(load_map):
    return {name: load_map(scenario_network(name)) for name in ("s1", "s2", "s3", "s4")}


def on_lane(road_map, lane_id: str, s: float, speed: float, t: float = 0.0) -> AgentState:
    """A car centred on a lane's centre line at distance s [m], aligned with it."""
    lane = road_map.lane(lane_id)
    return AgentState(t, lane.position(s), float(lane.heading_at(s)), speed)


def heading_error(state: AgentState, lane) -> float:
    s, _ = lane.local_coordinates(state.position)
    return abs(float(wrap_angle(state.heading - lane.heading_at(min(max(s, 0.0), lane.length - 1e-6)))))


def front(traj) -> np.ndarray:
    """Front-bumper positions (N, 2) [m] along a trajectory."""
    return traj.xy + HALF * np.column_stack([np.cos(traj.heading), np.sin(traj.heading)])


def drive(macro: MacroAction, state: AgentState, context: DrivingContext, max_time: float = 30.0):
    """Closed-loop execution step by step: (trajectory states, maneuver name at each step)."""
    executor = MacroActionExecutor(macro, state, context)
    states, names = [state], []
    while state.time < max_time:
        acc, steer = executor.control(state, DT)
        if executor.done:
            break
        names.append(executor.maneuver_name)
        x, y, h, v, a = bicycle_step(state.x, state.y, state.heading, state.speed, acc, steer, DT,
                                     state.dims.wheelbase)
        state = AgentState(state.time + DT, (x, y), h, v, a, state.dims)
        states.append(state)
    return states, names


def named(actions, name: str) -> MacroAction:
    found = [a for a in actions if a.name == name]
    assert found, f"{name!r} not among {actions}"
    return found[0]


def lane_path_rows(road_map, lane_ids, s0: float, s_of_t: np.ndarray):
    """Positions, headings and speeds of a vehicle driving distance s_of_t [m] (per grid step)
    along a chain of lanes from chain distance s0."""
    chain = LaneSequence(tuple(road_map.lane(i) for i in lane_ids))
    s = np.clip(s0 + s_of_t, 0.0, chain.length - 1e-3)
    xy, heading = [], []
    for si in s:
        lane, ls = chain.locate(si)
        xy.append(lane.position(ls))
        heading.append(lane.heading_at(min(ls, lane.length - 1e-6)))
    return np.array(xy), np.array(heading), np.gradient(s, DT)


def predicted(ids, rows, lane_ids) -> PredictedAgents:
    xy = np.stack([r[0] for r in rows])
    return PredictedAgents(tuple(ids), 0.0, DT, xy, np.stack([r[1] for r in rows]), np.stack([r[2] for r in rows]),
                           np.full(len(ids), 4.5), np.full(len(ids), 1.8), tuple(lane_ids))


def cv_vehicle(road_map, lane_id: str, xy, heading: float, speed: float) -> PredictedAgents:
    state = AgentState(0.0, xy, heading, speed)
    return constant_velocity_prediction(["V"], [state], [road_map.lane(lane_id)], 0.0, DT, STEPS)


# -- lane change ------------------------------------------------------------------------------
@pytest.mark.parametrize("speed", [3.0, 6.0, 8.0, 10.0])
@pytest.mark.parametrize("s", [15.0, 60.0])
def test_lane_change_open_loop_ends_aligned_in_the_target_lane_and_back(maps, speed, s):
    m = maps["s1"]
    ctx = DrivingContext(m)
    lane0, lane1 = m.lane("E_west_0"), m.lane("E_west_1")
    start = on_lane(m, "E_west_0", s, speed)
    there = lane_change(start, lane0, True, ctx.params)
    assert there.kind is ManeuverKind.LANE_CHANGE_LEFT
    end = there.open_loop(start, ctx).final_state
    assert m.best_lane_at(end.position, end.heading) is lane1
    assert abs(lane1.local_coordinates(end.position)[1]) < 0.2
    assert heading_error(end, lane1) < 0.05
    back = lane_change(end, lane1, False, ctx.params)
    assert back.kind is ManeuverKind.LANE_CHANGE_RIGHT
    home = back.open_loop(end, ctx).final_state
    assert m.best_lane_at(home.position, home.heading) is lane0
    assert abs(lane0.local_coordinates(home.position)[1]) < 0.2
    assert heading_error(home, lane0) < 0.05
    # the lateral move is monotone: no overshoot beyond the target centre line
    traj = there.open_loop(start, ctx)
    d = np.array([lane1.local_coordinates(p)[1] for p in traj.xy])
    assert d.max() < 0.1


def closed_loop_lane_change_errors(m, speed: float, s: float = 30.0):
    ctx = DrivingContext(m)
    lane0, lane1 = m.lane("E_west_0"), m.lane("E_west_1")
    start = on_lane(m, "E_west_0", s, speed)
    left = simulate_macro(MacroAction(MacroKind.CHANGE_LEFT, (lane0,)), start, ctx, DT)
    end = left.trajectory.final_state
    right = simulate_macro(MacroAction(MacroKind.CHANGE_RIGHT, (lane1,)), end, ctx, DT)
    home = right.trajectory.final_state
    return [(left, end, lane1), (right, home, lane0)]


@pytest.mark.parametrize("speed", [6.0, 8.0, 10.0])
def test_lane_change_closed_loop_ends_aligned_in_the_target_lane_and_back(maps, speed):
    m = maps["s1"]
    for segment, end, target in closed_loop_lane_change_errors(m, speed):
        assert segment.terminated
        assert m.best_lane_at(end.position, end.heading) is target
        assert target.contains(end.position, margin=-0.9)         # the whole car width inside the lane
        assert heading_error(end, target) < 0.05
        assert all(m.on_road(p) for p in segment.trajectory.xy)


def test_lane_change_closed_loop_is_aligned_at_low_speed(maps):
    # The executor ends a lane change at the end of its path: the path's aligned run-out must
    # be long enough for the look-ahead steering to straighten up even when slow.
    m = maps["s1"]
    errors = [heading_error(end, target) for speed in (0.5, 2.0, 3.0, 4.0, 5.0)
              for _, end, target in closed_loop_lane_change_errors(m, speed)]
    assert max(errors) < 0.05


@pytest.mark.parametrize("lane_id, s, left", [("R_SE_0", 3.0, True), ("R_WS_0", 10.0, True),
                                              ("R_SE_1", 3.0, False), ("R_NW_1", 2.0, False)])
def test_lane_change_on_the_roundabout_ring(maps, lane_id, s, left):
    # The target lane's chain runs round the ring; it must not close on itself, or the car
    # near its start projects onto its end ("target lane ends too soon").
    m = maps["s3"]
    ctx = DrivingContext(m)
    start = on_lane(m, lane_id, s, 6.0)
    kind = MacroKind.CHANGE_LEFT if left else MacroKind.CHANGE_RIGHT
    assert kind in {a.kind for a in applicable_macro_actions(start, ctx)}
    lane = m.lane(lane_id)
    target = lane.left if left else lane.right
    man = lane_change(start, lane, left, ctx.params)
    assert man.length < 40.0
    segment = simulate_macro(MacroAction(kind, (lane,)), start, ctx, DT)
    end = segment.trajectory.final_state
    assert segment.terminated and all(m.on_road(p) for p in segment.trajectory.xy)
    reached = m.best_lane_at(end.position, end.heading)
    assert reached.index == target.index and reached.in_roundabout, reached


def test_lane_change_needs_a_lane_there(maps):
    m = maps["s1"]
    p = ManeuverParams()
    start = on_lane(m, "E_west_1", 30.0, 8.0)
    with pytest.raises(ManeuverNotApplicable, match="no lane there"):
        lane_change(start, m.lane("E_west_1"), True, p)
    with pytest.raises(ManeuverNotApplicable, match="no lane there"):
        lane_change(on_lane(m, "E_south_0", 10.0, 8.0), m.lane("E_south_0"), False, p)


# -- turns ------------------------------------------------------------------------------------
@pytest.mark.parametrize("speed", [0.0, 5.0, 10.0])
def test_turns_follow_the_internal_lanes_of_their_direction(maps, speed):
    m = maps["s2"]
    ctx = DrivingContext(m)
    incoming = m.lane("S_in_0")
    start = on_lane(m, "S_in_0", 20.0, speed)
    exits = {a.connection.to_lane.id: a for a in applicable_macro_actions(start, ctx) if a.kind is MacroKind.EXIT}
    assert set(exits) == {"E_out_0", "N_out_0", "W_out_0"}
    expected_kind = {"E_out_0": ManeuverKind.TURN_RIGHT, "N_out_0": ManeuverKind.LANE_FOLLOW,
                     "W_out_0": ManeuverKind.TURN_LEFT}
    for to_id, macro in exits.items():
        conn = macro.connection
        states, names = drive(macro, start, ctx)
        assert names[-1] == expected_kind[to_id].value
        turn = macro.maneuver(2, states[names.index(names[-1])], ctx)
        assert turn.lanes == tuple(conn.via) + (conn.to_lane,)
        others = [c for c in incoming.outgoing_connections if c is not conn]
        end = states[-1]
        for state in states:
            p = state.position
            assert m.on_road(p), f"{macro.name}: off the road at {p}"
            if incoming.contains(p) or conn.to_lane.contains(p):
                continue
            # inside the junction: on this connection's internal lanes, not another's
            own = min(float(lane.distance(p)) for lane in conn.via)
            assert own < 1.25, f"{macro.name}: {own:.2f} m off its internal lanes at {p}"
            assert own <= min(float(lane.distance(p)) for c in others for lane in c.via) + 1e-6
        assert m.best_lane_at(end.position, end.heading) is conn.to_lane
        assert conn.to_lane.contains(end.position)
        assert heading_error(end, conn.to_lane) < 0.2          # still settling 4 m into the lane


def test_turn_macro_open_and_closed_loop_end_on_the_outgoing_lane(maps):
    for name, lane_id, s in (("s1", "E_west_0", 90.0), ("s3", "S_in_0", 50.0), ("s4", "TW_in_0", 50.0),
                             ("s4", "S_in_0", 60.0)):
        m = maps[name]
        ctx = DrivingContext(m)
        start = on_lane(m, lane_id, s, 8.0)
        for macro in applicable_macro_actions(start, ctx):
            if macro.kind is not MacroKind.EXIT:
                continue
            to_lane = macro.connection.to_lane
            planned, maneuvers = macro.open_loop(start, ctx)
            assert maneuvers[-1].connection is macro.connection
            assert to_lane.contains(planned.final_state.position), (name, macro.name)
            assert all(m.on_road(p) for p in planned.xy), (name, macro.name)
            segment = simulate_macro(macro, start, ctx, DT)
            assert segment.terminated
            assert to_lane.contains(segment.trajectory.final_state.position), (name, macro.name)


# -- give-way ---------------------------------------------------------------------------------
def exit_on_s2(m, ctx, start, to_edge):
    return named(applicable_macro_actions(start, ctx), f"Exit {to_edge}")


#: Standing at the stop line of S_in_0 (42.5 m long): front bumper 0.35 m before the junction.
AT_LINE = 42.5 - HALF - 0.35


def zone_times(zone, xy: np.ndarray, radius: float) -> np.ndarray:
    """Grid times [s] at which positions xy (T, 2) are within radius of the conflict zone."""
    d = np.min(np.linalg.norm(xy[:, None, :] - zone.zone_points[None], axis=2), axis=1)
    return DT * np.nonzero(d < radius)[0]


@pytest.mark.parametrize("exit_name", ["right to E_out", "left to W_out"])
def test_give_way_stops_before_the_conflict_for_an_approaching_priority_vehicle(maps, exit_name):
    m = maps["s2"]
    # V drives east on the priority road at 10 m/s and reaches the crossing when the ego does
    others = cv_vehicle(m, "W_in_0", (-45.0, -1.75), 0.0, 10.0)
    ctx = DrivingContext(m, others=others, horizon_steps=STEPS)
    start = on_lane(m, "S_in_0", 30.0, 5.0)
    macro = exit_on_s2(m, ctx, start, exit_name)
    zone = conflict_zone(macro.connection, ctx.params.give_way)
    v_in_zone = zone_times(zone, others.xy[0], ctx.params.give_way.zone_radius)
    assert len(v_in_zone)
    traj = simulate_macro(macro, start, ctx, DT).trajectory
    bumper = front(traj)
    standing = traj.speed < ControlParams().stop_speed
    assert standing.any(), "the ego never stopped for the priority vehicle"
    # it stands with the front bumper behind the stop line (the end of S_in_0 at y = -7.5)...
    assert bumper[standing, 1].max() <= -7.5 + 0.05
    # ...so the whole time V is in the conflict zone, the ego is not
    ego_in_zone = zone_times(zone, bumper, 0.5)
    assert len(ego_in_zone)
    assert ego_in_zone.min() > v_in_zone.max()
    # and it goes once V has passed: in the zone within 3 s after V left it
    assert ego_in_zone.min() < v_in_zone.max() + 3.0
    assert traj.speed[-1] > 2.0


def test_give_way_from_the_line_goes_after_the_predicted_passage(maps):
    m = maps["s2"]
    others = cv_vehicle(m, "W_in_0", (-45.0, -1.75), 0.0, 10.0)
    ctx = DrivingContext(m, others=others, horizon_steps=STEPS)
    start = on_lane(m, "S_in_0", AT_LINE, 0.0)
    macro = exit_on_s2(m, ctx, start, "straight to N_out")
    zone = conflict_zone(macro.connection, ctx.params.give_way)
    traj = simulate_macro(macro, start, ctx, DT).trajectory
    # V crosses the ego's path (x = +1.75) at t = 4.675 s and leaves the conflict zone after it
    v_cross = (1.75 + 45.0) / 10.0
    v_in_zone = zone_times(zone, others.xy[0], ctx.params.give_way.zone_radius)
    assert v_in_zone.min() < v_cross < v_in_zone.max()
    moving = np.nonzero(traj.speed > 0.2)[0]
    t_go = traj.t[moving[0]]
    # it waits while V approaches (the predicted policy may roll off just before V is through,
    # timed to reach the zone after it) ...
    assert t_go > v_in_zone.min() - 1.5
    # ...does not cross the line before V has crossed its path...
    crossed_line = traj.t[np.argmax(front(traj)[:, 1] > -7.5)]
    assert crossed_line > v_cross
    # ...and enters the conflict zone only after V has left it, without waiting needlessly
    ego_in_zone = zone_times(zone, front(traj), 0.5)
    assert v_in_zone.max() < ego_in_zone.min() < v_in_zone.max() + 2.5


def test_give_way_does_not_wait_for_a_clear_junction(maps):
    m = maps["s2"]
    ctx = DrivingContext(m, others=PredictedAgents.empty(), horizon_steps=STEPS)
    start = on_lane(m, "S_in_0", AT_LINE, 0.0)
    traj = simulate_macro(exit_on_s2(m, ctx, start, "right to E_out"), start, ctx, DT).trajectory
    assert traj.speed[5] > 0.5                        # moving off at once


def turning_away_vehicle(m, x0: float, speed: float) -> PredictedAgents:
    """V on W_in_0 that turns right into S_out: it never comes near the ego's right turn."""
    t = DT * np.arange(STEPS)
    lane = m.lane("W_in_0")
    s0, _ = lane.local_coordinates(np.array([x0, -1.75]))
    rows = lane_path_rows(m, ["W_in_0", ":C_9_0", "S_out_0"], s0, speed * t)
    return predicted(["V"], [rows], ["W_in_0"])


def test_conservative_give_way_waits_for_a_vehicle_that_turns_away(maps):
    m = maps["s2"]
    others = turning_away_vehicle(m, -40.0, 6.0)
    start = on_lane(m, "S_in_0", AT_LINE, 0.0)
    go = {}
    for policy in (PREDICTED, CONSERVATIVE):
        ctx = DrivingContext(m, others=others, give_way_policy=policy, horizon_steps=STEPS)
        macro = exit_on_s2(m, ctx, start, "right to E_out")
        traj = simulate_macro(macro, start, ctx, DT).trajectory
        moving = np.nonzero(traj.speed > 0.2)[0]
        assert len(moving), policy
        go[policy] = traj.t[moving[0]]
    # V reaches the junction (x = -7.5) at t = 5.4 s and turns off south
    v_at_junction = (40.0 - 7.5) / 6.0
    assert go[PREDICTED] < 1.0                        # its predicted path never meets ours
    assert go[CONSERVATIVE] > v_at_junction           # waits until V has left the priority road
    assert go[CONSERVATIVE] > go[PREDICTED] + 4.0


def test_a_committed_give_way_never_stands_inside_the_junction(maps):
    # Too fast to stop comfortably when the prediction turns against it, a car that committed
    # to the junction must drive on, not brake hard and stand across the priority road.
    m = maps["s2"]
    for s, speed, x0, exit_name in ((20.0, 8.0, -60.0, "left to W_out"), (25.0, 6.0, -55.0, "right to E_out")):
        others = cv_vehicle(m, "W_in_0", (x0, -1.75), 0.0, 10.0)
        ctx = DrivingContext(m, others=others, horizon_steps=STEPS)
        start = on_lane(m, "S_in_0", s, speed)
        traj = simulate_macro(exit_on_s2(m, ctx, start, exit_name), start, ctx, DT).trajectory
        standing = traj.speed < ControlParams().stop_speed
        assert front(traj)[standing, 1].max(initial=-99.0) <= -7.5 + 0.05, exit_name


@pytest.mark.parametrize("signal, goes", [("r", False), ("y", False), ("u", False), ("G", True), ("g", True),
                                           (None, True)])
def test_traffic_light_holds_the_give_way_on_red_and_yellow(maps, signal, goes):
    # S4: M_n_0 -> E_out_0 is link 6 of traffic light C
    m = maps["s4"]
    signals = {} if signal is None else {f"C:{k}": signal for k in (6, 7, 8)}
    ctx = DrivingContext(m, others=PredictedAgents.empty(), signals=signals, horizon_steps=STEPS)
    start = on_lane(m, "M_n_0", 10.0, 6.0)
    macro = named(applicable_macro_actions(start, ctx), "Exit right to E_out")
    assert (macro.connection.tls_id, macro.connection.tl_link_index) == ("C", 6)
    segment = simulate_macro(macro, start, ctx, DT, max_duration=15.0)
    bumper_y = front(segment.trajectory)[:, 1]
    if goes:
        assert segment.terminated and macro.connection.to_lane.contains(segment.trajectory.final_state.position)
    else:
        assert not segment.terminated                       # still waiting after 15 s
        assert bumper_y.max() <= -7.5 + 0.05                # behind the stop line of C
        assert segment.trajectory.final_state.speed < 0.05


# -- stop -------------------------------------------------------------------------------------
@pytest.mark.parametrize("s, speed", [(2.0, 8.0), (20.0, 10.0), (31.0, 3.0)])
def test_stop_ends_at_the_stopping_point_and_stays(maps, s, speed):
    m = maps["s1"]
    goal = StoppingGoal(np.array([70.0, -1.75]))
    ctx = DrivingContext(m, goal=goal)
    start = on_lane(m, "E_east_0", s, speed)
    macro = named(applicable_macro_actions(start, ctx, goal=goal), "Stop")
    p = ctx.params
    planned, maneuvers = macro.open_loop(start, ctx)
    assert maneuvers[-1].kind is ManeuverKind.STOP
    still = np.nonzero(planned.speed < 1e-6)[0]
    assert np.linalg.norm(planned.xy[still[0]] - goal.point) < 0.3
    assert planned.end_time - planned.t[still[0]] == pytest.approx(p.stop_duration, abs=0.05)
    assert np.ptp(planned.xy[still], axis=0).max() < 1e-6
    segment = simulate_macro(macro, start, ctx, DT, max_duration=40.0)
    traj = segment.trajectory
    assert segment.terminated
    stand_speed = ControlParams().stop_speed
    standing = np.nonzero(traj.speed < stand_speed)[0]
    first = standing[0]
    assert np.all(traj.speed[first:] < stand_speed)           # never moves off again
    assert traj.end_time - traj.t[first] >= p.stop_duration - 1.5 * DT     # to within a step
    assert np.linalg.norm(traj.xy[-1] - traj.xy[first]) < 0.1
    assert traj.speed[-1] < 0.01
    assert goal.reached(traj.final_state)
    assert np.linalg.norm(traj.xy[-1] - goal.point) < 0.5


def cruising_stop(maps):
    # With 68 m to go at 8 m/s a stop needs 0.5 m/s^2; it must not end in an emergency stop.
    m = maps["s1"]
    goal = StoppingGoal(np.array([70.0, -1.75]))
    ctx = DrivingContext(m, goal=goal)
    start = on_lane(m, "E_east_0", 2.0, 8.0)
    return named(applicable_macro_actions(start, ctx, goal=goal), "Stop"), start, ctx


def test_stop_from_cruising_speed_brakes_comfortably_open_loop(maps):
    macro, start, ctx = cruising_stop(maps)
    planned, _ = macro.open_loop(start, ctx)
    assert planned.final_state.speed == 0.0
    assert planned.acceleration.min() >= -ctx.params.deceleration - 1e-6


def test_stop_from_cruising_speed_brakes_comfortably_closed_loop(maps):
    macro, start, ctx = cruising_stop(maps)
    traj = simulate_macro(macro, start, ctx, DT, max_duration=40.0).trajectory
    assert traj.acceleration.min() > -1.5 * ctx.params.deceleration


def test_stop_maneuver_at_the_point_only_stands(maps):
    m = maps["s1"]
    lane = m.lane("E_east_0")
    goal_s = 34.25
    start = on_lane(m, "E_east_0", goal_s - 0.1, 0.0)
    man = stop(start, [lane], goal_s, ManeuverParams(), duration=2.0)
    traj = man.open_loop(start, DrivingContext(m))
    assert traj.duration == pytest.approx(2.0, abs=0.2)
    assert np.ptp(traj.x) < 0.3 and traj.speed.max() < 0.5


# -- applicability (paper, Table I) ------------------------------------------------------------
def kinds(actions) -> set[str]:
    return {a.kind.value for a in actions}


def names(actions) -> set[str]:
    return {a.name for a in actions}


def test_continue_next_exit_only_inside_the_ring_and_not_on_its_outer_lane(maps):
    m = maps["s3"]
    ctx = DrivingContext(m)
    for lane_id, s in (("R_SE_1", 5.0), ("R_NW_1", 2.0), ("R_EN_1", 8.0), (":RE_2_1", 5.0)):
        actions = applicable_macro_actions(on_lane(m, lane_id, s, 8.0), ctx)
        assert "ContinueNextExit" in kinds(actions), (lane_id, actions)
    for lane_id, s in (("R_SE_0", 5.0), ("R_WS_0", 10.0), (":RE_2_0", 5.0), ("S_in_0", 20.0), ("E_out_0", 10.0)):
        assert "ContinueNextExit" not in kinds(applicable_macro_actions(on_lane(m, lane_id, s, 8.0), ctx)), lane_id
    for name, lane_id, s in (("s1", "E_west_1", 30.0), ("s2", "W_in_0", 30.0), ("s4", "S_in_0", 44.0)):
        assert "ContinueNextExit" not in kinds(applicable_macro_actions(on_lane(maps[name], lane_id, s, 8.0),
                                                                        DrivingContext(maps[name])))


def test_continue_next_exit_drives_the_inner_lane_to_the_next_exit_point(maps):
    m = maps["s3"]
    ctx = DrivingContext(m)
    start = on_lane(m, "R_SE_1", 5.0, 8.0)
    macro = named(applicable_macro_actions(start, ctx), "ContinueNextExit")
    segment = simulate_macro(macro, start, ctx, DT)
    assert segment.terminated
    traj = segment.trajectory
    assert all(m.on_road(p) for p in traj.xy)
    end = traj.final_state
    # still on the inner lane, at the end of R_SE where the east exit leaves the outer lane
    assert m.best_lane_at(end.position, end.heading).id in ("R_SE_1", ":RE_2_1")
    assert np.linalg.norm(end.position - m.lane("R_SE_1").centre.points[-1]) < 2.0
    # from inside the ring junction the next exit is the north one, at the end of R_EN
    inside = on_lane(m, ":RE_2_1", 3.0, 8.0)
    macro = named(applicable_macro_actions(inside, ctx), "ContinueNextExit")
    end = simulate_macro(macro, inside, ctx, DT).trajectory.final_state
    assert np.linalg.norm(end.position - m.lane("R_EN_1").centre.points[-1]) < 2.0


def test_change_left_right_only_with_a_lane_there(maps):
    cases = [
        ("s1", "E_west_0", 30.0, {"ChangeLeft"}), ("s1", "E_west_1", 30.0, {"ChangeRight"}),
        ("s1", "E_east_0", 10.0, {"ChangeLeft"}), ("s1", "E_south_0", 10.0, set()),
        ("s2", "S_in_0", 10.0, set()), ("s2", "W_in_0", 30.0, set()),
        ("s3", "R_SE_0", 5.0, {"ChangeLeft"}), ("s3", "R_SE_1", 5.0, {"ChangeRight"}), ("s3", "S_in_0", 20.0, set()),
        ("s4", "TW_in_0", 20.0, set()), ("s4", "M_s_0", 5.0, set()),
    ]
    for name, lane_id, s, expected in cases:
        actions = applicable_macro_actions(on_lane(maps[name], lane_id, s, 8.0), DrivingContext(maps[name]))
        assert kinds(actions) & {"ChangeLeft", "ChangeRight"} == expected, (name, lane_id, actions)
        for a in actions:
            if a.kind in (MacroKind.CHANGE_LEFT, MacroKind.CHANGE_RIGHT):
                assert a.lanes[0].id == lane_id


def test_exit_only_where_an_exit_lies_ahead_on_the_same_lane(maps):
    m = maps["s1"]
    ctx = DrivingContext(m)
    # S1's side road is reachable only from lane 0 of E_west
    assert "Exit right to E_south" in names(applicable_macro_actions(on_lane(m, "E_west_0", 30.0, 8.0), ctx))
    lane1 = applicable_macro_actions(on_lane(m, "E_west_1", 30.0, 8.0), ctx)
    assert not any(a.kind is MacroKind.EXIT and a.connection.to_lane.id == "E_south_0" for a in lane1)
    # no exit behind the car: on E_east there is nothing ahead but the road's end
    assert "Exit" not in kinds(applicable_macro_actions(on_lane(m, "E_east_0", 10.0, 8.0), ctx))
    # every exit offered starts from a lane of the car's chain and leaves it for another lane
    for name, lane_id, s in (("s2", "S_in_0", 10.0), ("s3", "R_SE_0", 5.0), ("s4", "S_in_0", 44.0),
                             ("s4", "TW_in_0", 20.0)):
        mm = maps[name]
        start = on_lane(mm, lane_id, s, 8.0)
        for a in applicable_macro_actions(start, DrivingContext(mm)):
            if a.kind is MacroKind.EXIT:
                assert a.connection.from_lane is a.lanes[-1]
                assert a.lanes[0].id == lane_id
    # S2 minor road: the three directions; the priority road: only the turns (straight is Continue)
    s2 = maps["s2"]
    minor = applicable_macro_actions(on_lane(s2, "S_in_0", 10.0, 8.0), DrivingContext(s2))
    assert {a.name for a in minor if a.kind is MacroKind.EXIT} == {
        "Exit right to E_out", "Exit straight to N_out", "Exit left to W_out"}
    major = applicable_macro_actions(on_lane(s2, "W_in_0", 30.0, 8.0), DrivingContext(s2))
    assert {a.name for a in major if a.kind is MacroKind.EXIT} == {"Exit right to S_out", "Exit left to N_out"}
    # in S3 the outer ring lane offers every exit ahead, the inner lane none
    s3 = maps["s3"]
    outer = applicable_macro_actions(on_lane(s3, "R_SE_0", 5.0, 8.0), DrivingContext(s3))
    assert {a.connection.to_lane.id for a in outer if a.kind is MacroKind.EXIT} >= {"E_out_0", "N_out_0"}
    inner = applicable_macro_actions(on_lane(s3, "R_SE_1", 5.0, 8.0), DrivingContext(s3))
    assert "Exit" not in kinds(inner)


def test_stop_only_with_a_stopping_goal_ahead_on_the_lane(maps):
    m = maps["s1"]
    ctx = DrivingContext(m)
    stopping = StoppingGoal(np.array([70.0, -1.75]))            # on E_east_0
    assert "Stop" in kinds(applicable_macro_actions(on_lane(m, "E_east_0", 10.0, 8.0), ctx, goal=stopping))
    # behind the car, on the other lane, or a goal that is not a stopping goal: no Stop
    assert "Stop" not in kinds(applicable_macro_actions(on_lane(m, "E_east_0", 50.0, 8.0), ctx, goal=stopping))
    assert "Stop" not in kinds(applicable_macro_actions(on_lane(m, "E_east_1", 10.0, 8.0), ctx, goal=stopping))
    assert "Stop" not in kinds(applicable_macro_actions(on_lane(m, "E_east_0", 10.0, 8.0), ctx,
                                                        goal=PointGoal((70.0, -1.75), radius=3.5)))
    # on the side road, reached only by an Exit: no Stop from the main road
    side = StoppingGoal(np.array([30.0, -30.0]))
    assert "Stop" not in kinds(applicable_macro_actions(on_lane(m, "E_west_0", 100.0, 8.0), ctx, goal=side))
    # beyond the end of the road the lane chain ends at: its extension is not the lane
    assert "Stop" not in kinds(applicable_macro_actions(on_lane(m, "E_east_0", 10.0, 8.0), ctx,
                                                        goal=StoppingGoal(np.array([110.0, -1.75]))))
    s2 = maps["s2"]
    beyond_junction = StoppingGoal(np.array([1.75, 20.0]))      # on N_out, past S2's minor junction
    assert "Stop" not in kinds(applicable_macro_actions(on_lane(s2, "S_in_0", 10.0, 8.0), DrivingContext(s2),
                                                        goal=beyond_junction))
    # E_west_0 runs straight on through the free junction into E_east_0: the goal there is ahead
    # on the car's lane chain, and the Stop stops at the goal, not where E_west_0 ends
    for start in (on_lane(m, "E_west_0", 100.0, 8.0), on_lane(m, "E_west_0", 60.0, 8.0)):
        stop_action = named(applicable_macro_actions(start, ctx, goal=stopping), "Stop")
        end = simulate_macro(stop_action, start, ctx, DT, max_duration=40.0).trajectory.final_state
        assert np.linalg.norm(end.position - stopping.point) < 0.5 and end.speed < 0.01


def test_lane_chain_coordinates_follow_the_chain_past_its_first_lane(maps):
    m = maps["s1"]
    chain = LaneSequence((m.lane("E_west_0"), m.lane(":J_1_0"), m.lane("E_east_0")))
    start_x = m.lane("E_west_0").centre.points[0][0]
    for x in (-90.0, 0.0, 20.0, 27.0, 40.0, 60.0, 99.0):
        s, d = chain.local_coordinates(np.array([x, -1.75 + 0.4]))
        assert s == pytest.approx(x - start_x, abs=0.05)
        assert d == pytest.approx(0.4, abs=0.01)
        lane, ls = chain.locate(s)
        assert np.allclose(lane.position(ls, d), [x, -1.75 + 0.4], atol=0.05)


def test_continue_is_always_applicable_before_the_lane_end(maps):
    for name, lane_id, s in (("s1", "E_west_0", 20.0), ("s2", "W_in_0", 30.0), ("s3", "R_SE_1", 5.0),
                             ("s4", "M_s_0", 5.0), ("s1", "E_east_1", 5.0)):
        acts = applicable_macro_actions(on_lane(maps[name], lane_id, s, 8.0), DrivingContext(maps[name]))
        assert acts[0].kind is MacroKind.CONTINUE, (name, lane_id, acts)


# -- the closed-loop building blocks -----------------------------------------------------------
def test_bicycle_model_drives_circles_of_the_steering_radius():
    wheelbase, steer, v, dt = 2.7, 0.3, 5.0, 0.01
    beta = math.atan(0.5 * math.tan(steer))
    radius = 0.5 * wheelbase / math.sin(beta)            # the centre's turning radius
    x, y, h = 0.0, 0.0, 0.0
    points = []
    for _ in range(int(2 * math.pi * radius / v / dt)):
        x, y, h, speed, acc = bicycle_step(x, y, h, v, 0.0, steer, dt, wheelbase)
        assert speed == v and acc == 0.0
        points.append((x, y))
    pts = np.array(points)
    centre = pts.mean(axis=0)
    assert np.allclose(np.hypot(*(pts - centre).T), radius, rtol=0.01)
    assert np.hypot(x, y) < 0.05 * radius                 # one lap brings it back
    # straight ahead without steering, and steering is clipped at the limit
    assert bicycle_step(0.0, 0.0, 0.0, 5.0, 0.0, 0.0, 1.0, wheelbase)[:3] == (5.0, 0.0, 0.0)
    assert bicycle_step(0, 0, 0, 5.0, 0, 5.0, 0.1, wheelbase) == bicycle_step(0, 0, 0, 5.0, 0, 0.6, 0.1, wheelbase)


def test_bicycle_model_never_reverses_and_reports_the_applied_acceleration():
    x, y, h, v = 0.0, 0.0, 0.0, 1.0
    for _ in range(20):
        x2, y2, h, v2, acc = bicycle_step(x, y, h, v, -7.0, 0.0, 0.1, 2.7)
        assert v2 >= 0.0 and x2 >= x
        assert v2 == pytest.approx(v + acc * 0.1)
        x, v = x2, v2
    assert v == 0.0
    # acceleration is limited to the model's bounds
    assert bicycle_step(0, 0, 0, 5.0, 50.0, 0.0, 0.1, 2.7)[4] == pytest.approx(3.0)
    assert bicycle_step(0, 0, 0, 5.0, -50.0, 0.0, 0.1, 2.7)[4] == pytest.approx(-7.0)


def test_idm_reaches_its_desired_speed_and_stops_behind_a_standing_leader():
    from igp2_sumo.core.controllers import IDMParams, idm_acceleration

    p = IDMParams()
    v = 0.0
    for _ in range(600):
        v = max(0.0, v + idm_acceleration(v, 10.0, None, 0.0, p) * 0.1)
    assert v == pytest.approx(10.0, abs=0.3)
    # approach a standing car 60 m ahead (bumper gap) from 10 m/s
    gap, v, worst = 60.0, 10.0, 0.0
    for _ in range(600):
        a = idm_acceleration(v, 10.0, gap, 0.0, p)
        worst = min(worst, a)
        v_new = max(0.0, v + a * 0.1)
        gap -= 0.5 * (v + v_new) * 0.1
        v = v_new
    assert gap > 0.0 and v < 0.05
    assert gap == pytest.approx(p.min_gap, abs=0.5)
    assert worst >= -p.max_deceleration


# -- every applicable macro action stays on the road --------------------------------------------
START_STATES = {
    "s1": [("E_west_0", 20.0, 8.0), ("E_west_1", 60.0, 10.0), ("E_west_0", 105.0, 6.0), ("E_east_1", 5.0, 8.0)],
    "s2": [("S_in_0", 10.0, 5.0), ("W_in_0", 40.0, 8.0), ("E_in_0", 50.0, 10.0), ("N_in_0", 20.0, 0.0)],
    "s3": [("S_in_0", 20.0, 8.0), ("R_SE_0", 3.0, 6.0), ("R_SE_1", 3.0, 6.0), ("R_WS_0", 10.0, 8.0),
           (":RE_2_1", 4.0, 7.0)],
    "s4": [("TW_in_0", 20.0, 8.0), ("S_in_0", 44.0, 8.0), ("M_s_0", 5.0, 8.0), ("M_n_0", 5.0, 3.0)],
}


@pytest.mark.parametrize("name", sorted(START_STATES))
def test_every_applicable_macro_action_stays_on_the_road(maps, name):
    m = maps[name]
    ctx = DrivingContext(m)
    tried = 0
    for lane_id, s, speed in START_STATES[name]:
        start = on_lane(m, lane_id, s, speed)
        actions = applicable_macro_actions(start, ctx)
        assert actions, (name, lane_id)
        for macro in actions:
            segment = simulate_macro(macro, start, ctx, DT, max_duration=30.0)
            traj = segment.trajectory
            assert segment.terminated, (name, lane_id, macro.name)
            off = [p for p in traj.xy if not m.on_road(p)]
            assert not off, f"{name} {lane_id} {macro.name}: off the road at {off[0]}"
            end = traj.final_state
            lane = m.best_lane_at(end.position, end.heading)
            # aligned with a lane (ring internal lanes are coarse polylines: a few degrees per segment)
            assert lane is not None and heading_error(end, lane) < 0.3, (name, lane_id, macro.name)
            tried += 1
    assert tried >= 10


# -- give-way at the line, commitment, leaders beyond the path -----------------------------------
def test_give_way_in_its_last_metre_commits_rather_than_braking_into_the_junction(maps):
    # 0.8 m before the line at 4.5 m/s the car cannot stop before the junction (1.7 m at 6 m/s^2)
    # when a priority car turns up: it drives on instead of standing with its front on the junction
    m = maps["s2"]
    start = on_lane(m, "S_in_0", AT_LINE - 0.8, 4.5)
    others = cv_vehicle(m, "W_in_0", (-25.0, -1.75), 0.0, 10.0)
    ctx = DrivingContext(m, others=others, give_way_policy=CONSERVATIVE, horizon_steps=STEPS)
    traj = simulate_macro(exit_on_s2(m, ctx, start, "right to E_out"), start, ctx, DT).trajectory
    standing = traj.speed < ControlParams().stop_speed
    assert front(traj)[standing, 1].max(initial=-99.0) <= -7.5 + 0.05
    assert traj.speed.min() > 1.0


def test_give_way_still_holds_when_it_can_stop_before_the_line(maps):
    m = maps["s2"]
    start = on_lane(m, "S_in_0", AT_LINE - 6.0, 4.0)
    others = cv_vehicle(m, "W_in_0", (-25.0, -1.75), 0.0, 10.0)
    ctx = DrivingContext(m, others=others, give_way_policy=CONSERVATIVE, horizon_steps=STEPS)
    traj = simulate_macro(exit_on_s2(m, ctx, start, "right to E_out"), start, ctx, DT).trajectory
    standing = traj.speed < ControlParams().stop_speed
    assert standing.any()
    assert front(traj)[standing, 1].max() <= -7.5 + 0.05


def test_a_give_way_rebuilt_with_the_front_over_the_line_is_committed(maps):
    from igp2_sumo.planlibrary.maneuvers import give_way

    m = maps["s2"]
    ctx = DrivingContext(m)
    connection = exit_on_s2(m, ctx, on_lane(m, "S_in_0", 20.0, 5.0), "right to E_out").connection
    before = give_way(on_lane(m, "S_in_0", AT_LINE, 0.0), connection, ctx.params)
    over = give_way(on_lane(m, "S_in_0", AT_LINE + 0.7, 1.0), connection, ctx.params)   # front 0.35 m over
    assert not before.past_line and over.past_line


def test_a_continue_keeps_its_distance_to_a_car_standing_beyond_its_end(maps):
    # Continue on W_in_0 ends 20 m before the crossing; a car stands at the stop line. The ego
    # must already be slowing for it then, not only once the next macro action starts.
    m = maps["s2"]
    start = on_lane(m, "W_in_0", 20.0, 10.0)
    standing = cv_vehicle(m, "W_in_0", (-7.5 - HALF - 0.5, -1.75), 0.0, 0.0)
    ctx = DrivingContext(m, others=standing, horizon_steps=STEPS)
    macro = named(applicable_macro_actions(start, ctx), "Exit left to N_out")
    traj = simulate_macro(macro, start, ctx, DT, max_duration=30.0).trajectory
    gap = standing.xy[0, 0, 0] - traj.x - 4.5
    assert gap.min() > 0.5
    # and it brakes comfortably: at most the IDM's comfortable deceleration plus a margin
    assert np.min(np.diff(traj.speed) / DT) > -5.0


# -- constant-velocity predictions on a roundabout ring ---------------------------------------
def test_cvel_on_the_ring_stays_on_the_ring_near_the_start_of_its_lane(maps):
    # The car's SUMO lane is the ring's internal lane :RE_2_0 (its front is on it) while its
    # centre is still at the end of R_SE_0: the prediction must run on round the ring, not
    # project onto the chain's end one lap later and leave the road.
    m = maps["s3"]
    prev = m.lane("R_SE_0")
    state = AgentState(0.0, prev.position(prev.length - 0.3), float(prev.heading_at(prev.length - 0.3)), 8.0)
    pred = constant_velocity_prediction(["V"], [state], [m.lane(":RE_2_0")], 0.0, DT, STEPS)   # 240 m: > a lap
    first = pred.xy[0, :100]                                                                 # the first 10 s
    assert all(m.on_road(p) for p in first)
    travelled = np.sum(np.linalg.norm(np.diff(first, axis=0), axis=1))
    assert abs(travelled - 8.0 * 9.9) < 1.5
    end_lane = m.best_lane_at(first[-1], pred.heading[0, 99])
    assert end_lane is not None and end_lane.in_roundabout


# -- the conservative give-way and standing vehicles ------------------------------------------
def test_conservative_give_way_waits_for_priority_cars_but_not_for_ones_waiting_at_their_own_line(maps):
    """The paper's Cons waits until every vehicle on a priority lane has passed, standing or not
    (S2: it waits for V1 to clear the priority road; S4: for V1 that stopped to let it in); a car
    standing on an approach that must yield itself (the opposite minor road) waits at its own line
    and would block the ego for as long as it stands."""
    from igp2_sumo.planlibrary.give_way import GiveWayMonitor

    m = maps["s2"]
    ctx = DrivingContext(m)
    start = on_lane(m, "S_in_0", 20.0, 5.0)
    straight = conflict_zone(exit_on_s2(m, ctx, start, "straight to N_out").connection, ctx.params.give_way)
    monitor = GiveWayMonitor(straight, PredictedAgents.empty(), STEPS, ctx.params.give_way, CONSERVATIVE)
    on_w = m.lane("W_in_0").position(80.0)                 # 5 m before the crossing on the priority road
    inside = m.lane(":C_11_0").position(1.0)               # W_in's left turn, inside the junction
    assert monitor.must_wait_observed(np.array([on_w]), np.array([8.0]))       # oncoming
    assert monitor.must_wait_observed(np.array([on_w]), np.array([0.0]))       # standing, not yet passed
    assert monitor.must_wait_observed(np.array([inside]), np.array([0.0]))     # in the junction
    assert not monitor.must_wait_observed(np.zeros((0, 2)), np.zeros(0))

    left = conflict_zone(exit_on_s2(m, ctx, start, "left to W_out").connection, ctx.params.give_way)
    monitor = GiveWayMonitor(left, PredictedAgents.empty(), STEPS, ctx.params.give_way, CONSERVATIVE)
    lane_n = m.lane("N_in_0")
    on_n = lane_n.position(lane_n.length - 5.0)            # 5 m before the crossing on the minor road
    assert "N_in_0" in left.priority_lanes                 # the opposite straight goes before our left turn
    assert monitor.must_wait_observed(np.array([on_n]), np.array([8.0]))       # oncoming
    assert not monitor.must_wait_observed(np.array([on_n]), np.array([0.0]))   # waiting at its own line


# -- plain-float geometry gives Polyline's values bit for bit -----------------------------------
def test_plain_float_position_and_projection_are_polylines_own(maps):
    rng = np.random.default_rng(5)
    for road_map in maps.values():
        for lane in list(road_map.lanes.values())[:60]:
            line = lane.centre
            for s in np.concatenate([rng.uniform(-1.0, line.length + 1.0, 8), line.s]):
                want = line.position(float(s))
                assert line.position_xy(float(s)) == (want[0], want[1])
            lo, hi = line.points.min(axis=0) - 10.0, line.points.max(axis=0) + 10.0
            for xy in np.vstack([rng.uniform(lo, hi, (8, 2)), line.points]):
                s, d, dist = line.project(xy)
                assert line.project_xy(float(xy[0]), float(xy[1])) == (float(s), float(d), float(dist))


def test_open_loop_speeds_meet_their_definition_bit_for_bit():
    from igp2_sumo.planlibrary.speed_profile import braking_envelope, open_loop_speeds

    rng = np.random.default_rng(11)
    for _ in range(300):
        n = int(rng.integers(1, 60))
        s = np.cumsum(rng.uniform(0.0, 2.0, n))
        target = rng.uniform(0.0, 20.0, n)
        v0, acc, dec = float(rng.uniform(0, 25)), float(rng.uniform(0.5, 4)), float(rng.uniform(0.5, 5))
        env = list(target)
        for i in range(n - 2, -1, -1):
            env[i] = min(env[i], math.sqrt(env[i + 1] ** 2 + 2.0 * dec * max(s[i + 1] - s[i], 0.0)))
        v = [v0]
        for i in range(1, n):
            ds = max(s[i] - s[i - 1], 0.0)
            up = math.sqrt(v[-1] ** 2 + 2.0 * acc * ds)
            down = math.sqrt(max(v[-1] ** 2 - 4.0 * dec * ds, 0.0))
            v.append(min(up, max(env[i], down)))
        assert braking_envelope(s, target, dec).tolist() == env
        assert open_loop_speeds(s, target, v0, acc, dec).tolist() == v
