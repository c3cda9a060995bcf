"""Goal recognition on trajectories recorded from the real S1-S4 scenarios (offline).

The recordings come from one SUMO run per scenario (tests/recorded_scenarios.py, cached on
disk for the session); a recogniser per scenario is fed frames in time order, as the planner
would, so r_hat comes from its cache after the first call.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from recorded_scenarios import SCENARIOS, agent_at, default_cache_dir, frame_at, load_recording

from igp2_sumo.core import AgentState
from igp2_sumo.core.observation import ManeuverKind
from igp2_sumo.planlibrary.maneuvers import DrivingContext
from igp2_sumo.recognition import (GoalRecogniser, RecognitionParams, RoadGoal, SimulatedManeuverDetector,
                                   applicable_maneuvers, complete_maneuver, generate_goals)
from igp2_sumo.recognition.goal_recognition import recognition_maneuver_params


@pytest.fixture(scope="session")
def recordings(tmp_path_factory):
    import os

    folder = default_cache_dir() if os.environ.get("IGP2_RECORDINGS") else tmp_path_factory.mktemp("recordings")
    return {name: load_recording(name, folder) for name in SCENARIOS}


class Run:
    """One recogniser per scenario, results memoised by (vehicle, time, occlusion)."""

    def __init__(self, recording):
        self.recording = recording
        self.recogniser = GoalRecogniser(recording.road_map)
        self.occluded = GoalRecogniser(recording.road_map)
        self.results = {}

    def at(self, vid: str, t: float, removed=None):
        key = (vid, round(t, 2), removed)
        if key not in self.results:
            frame = frame_at(self.recording, t, removed=removed)
            rec = self.occluded if removed else self.recogniser
            self.results[key] = rec.recognise(frame.others[vid], frame)
        return self.results[key]


@pytest.fixture(scope="session")
def runs(recordings):
    return {name: Run(rec) for name, rec in recordings.items()}


def _lane_change_span(recording, vid="V1") -> tuple[float, float]:
    times = [s.t for s in recording.samples(vid)
             if s.maneuver in (ManeuverKind.LANE_CHANGE_LEFT, ManeuverKind.LANE_CHANGE_RIGHT)]
    assert times, f"{recording.name}: {vid} never changes lanes"
    return min(times), max(times)


def _check_distribution(result):
    assert result.feasible, result.message
    assert math.isclose(sum(result.probabilities), 1.0, abs_tol=1e-9)
    assert all(p >= 0 for p in result.probabilities)
    total = sum(w for w, *_ in result.hypotheses())
    assert math.isclose(total, 1.0, abs_tol=1e-9)
    for m in result.maneuvers:
        if m.feasible:
            assert math.isclose(sum(g.posterior for g in m.goals), 1.0, abs_tol=1e-9)
            for g in m.goals:
                if g.feasible and not math.isfinite(g.log_likelihood):
                    # negligible: not smoothed, no predictions (RecognitionParams.negligible_weight)
                    assert g.posterior == 0.0 and not g.predictions and "negligible" in g.reason
                elif g.feasible:
                    assert g.predictions, f"{g.goal.name}: feasible goal without a predicted trajectory"
                    assert math.isclose(sum(k.probability for k in g.predictions), 1.0, abs_tol=1e-9)
                    for k in g.predictions:
                        assert k.trajectory.start_time == pytest.approx(result.time, abs=1e-6)


# -- the paper's scenarios ---------------------------------------------------------------------
def test_s1_lane_change_right_makes_the_exit_more_probable_and_more_so_with_evidence(runs):
    run = runs["s1"]
    samples = run.recording.samples("V1")
    t_right_lane = next(s.t for s in samples if s.lane_id == "E_west_0")         # lane id switched
    lc_start, lc_end = _lane_change_span(run.recording)
    t_done = next(s.t for s in samples if s.t > lc_end and s.lane_id == "E_west_0")  # change completed
    early, late = run.at("V1", t_right_lane), run.at("V1", t_done)
    for res in (early, late):
        _check_distribution(res)
        assert res.probability_of("E_south") > res.probability_of("E_east"), res.explain()
    gap_early = early.probability_of("E_south") - early.probability_of("E_east")
    gap_late = late.probability_of("E_south") - late.probability_of("E_east")
    assert gap_late > gap_early, (early.explain(), late.explain())


def test_s2_waiting_at_the_junction_makes_the_left_turn_north_most_probable(runs):
    run = runs["s2"]
    samples = run.recording.samples("V1")
    t_wait = next(s.t for s in samples if s.speed < 1.0 and s.t > 1.0)
    t_still = next(s.t for s in samples if s.speed < 0.05 and s.t > 1.0)
    for t in (t_wait, t_still + 1.0):
        res = run.at("V1", t)
        _check_distribution(res)
        assert res.most_probable_goal().name == "N_out", res.explain()


def test_s3_outer_lane_and_slowing_make_the_south_exit_most_probable(runs):
    run = runs["s3"]
    samples = run.recording.samples("V1")
    _, lc_end = _lane_change_span(run.recording)
    t_slow = next(s.t for s in samples if s.t > lc_end and s.lane_id.startswith("R_") and s.acceleration < -1.0)
    res = run.at("V1", t_slow)
    _check_distribution(res)
    assert res.most_probable_goal().name == "S_out", res.explain()
    assert res.probability_of("S_out") > 0.5


def test_s4_stopping_goal_appears_at_standstill_and_becomes_most_probable(runs):
    run = runs["s4"]
    samples = run.recording.samples("V1")
    t_stop = next(s.t for s in samples if s.speed < 0.05 and s.t > 1.0)
    before = run.at("V1", t_stop - 1.0)
    assert not any(g.is_stopping for g in before.goals)
    res = run.at("V1", t_stop)
    _check_distribution(res)
    stops = [g for g in res.goals if g.is_stopping]
    assert len(stops) == 1
    v1 = res.maneuvers[0].completion.initial_state if res.maneuvers[0].completion is not None else None
    here = samples[run.recording.index_at("V1", t_stop)]
    assert np.hypot(*(stops[0].point - np.array([here.x, here.y]))) < 0.1
    assert res.most_probable_goal() is stops[0], res.explain()
    later = run.at("V1", t_stop + 2.0)
    assert later.most_probable_goal().is_stopping, later.explain()
    assert v1 is None or np.hypot(*(v1.position - stops[0].point)) < 0.1


@pytest.mark.parametrize("name, t_after, true_goal", [("s1", 0.3, "E_south"), ("s3", 0.1, "S_out")])
def test_occluded_lane_change_is_filled_and_the_true_goal_still_wins(runs, name, t_after, true_goal):
    run = runs[name]
    lc_start, lc_end = _lane_change_span(run.recording)
    removed = (lc_start - 0.05, lc_end + 0.05)
    t = lc_end + t_after
    agent = agent_at(run.recording, "V1", t, removed=removed)
    assert agent.gaps, "the occlusion shows as a gap in the history"
    before = agent.history.trajectory()
    assert not np.any((before.t > removed[0] + 1e-6) & (before.t < removed[1] - 1e-6))
    res = run.at("V1", t, removed=removed)
    _check_distribution(res)
    assert res.most_probable_goal().name == true_goal, res.explain()
    # The filled history is continuous: no jump longer than a few metres between samples.
    from igp2_sumo.recognition.occlusion import fill_gaps

    ctx = DrivingContext(run.recording.road_map, recognition_maneuver_params())
    filled = fill_gaps(before, agent.gaps, ctx)
    steps = np.hypot(np.diff(filled.x), np.diff(filled.y))
    assert steps.max() < 3.0
    assert np.all(np.diff(filled.t) > 0)
    assert filled.t[0] == before.t[0] and filled.t[-1] == before.t[-1]


# -- distribution properties, infeasible goals ---------------------------------------------------
def test_every_vehicle_gets_a_distribution_that_sums_to_one(runs):
    for name, run in runs.items():
        frame = frame_at(run.recording, 2.0)
        results = run.recogniser.recognise_all(frame, run.recording.road_map)
        assert set(results) == set(frame.others)
        for vid, res in results.items():
            _check_distribution(res)
            sample = res.sample(np.random.default_rng(0))
            assert sample is not None and sample[1] in res.goals
            goal, traj = res.map_prediction()
            assert goal is res.most_probable_goal() and len(traj) >= 1


def test_unreachable_goal_gets_zero_and_no_feasible_goal_is_a_result(runs):
    run = runs["s1"]
    road_map = run.recording.road_map
    samples = run.recording.samples("V1")
    t_turn = next(s.t for s in samples if s.lane_id.startswith(":J"))      # turning into E_south
    frame = frame_at(run.recording, t_turn)
    agent = frame.others["V1"]
    east = RoadGoal(point=np.array([99.0, 0.0]), name="E_east", radius=4.5, edge_id="E_east",
                    lane_ids=("E_east_0", "E_east_1"))
    south = RoadGoal(point=np.array([30.0, -49.0]), name="E_south", radius=2.75, edge_id="E_south",
                     lane_ids=("E_south_0",))
    rec = GoalRecogniser(road_map)
    res = rec.recognise(agent, frame, goals=[east, south])
    _check_distribution(res)
    assert res.probability_of("E_east") == 0.0
    assert res.feasible_goals == (False, True)
    assert res.probability_of("E_south") == pytest.approx(1.0)
    none = rec.recognise(agent, frame, goals=[east])
    assert not none.feasible
    assert "V1 has no feasible goal" in none.message
    assert none.probabilities == (0.0,)
    assert none.sample(np.random.default_rng(0)) is None and none.map_prediction() is None
    assert none.hypotheses() == []


def test_r_hat_is_cached_after_the_first_call(recordings):
    rec_s2 = recordings["s2"]
    rec = GoalRecogniser(rec_s2.road_map)
    first = rec.recognise(frame_at(rec_s2, 1.0).others["V1"], frame_at(rec_s2, 1.0))
    second = rec.recognise(frame_at(rec_s2, 2.0).others["V1"], frame_at(rec_s2, 2.0))
    assert first.timings.r_hat > 0 and first.timings.r_hat_cached == 0
    assert second.timings.r_hat == 0 and second.timings.r_hat_cached == len(second.goals)
    for a, b in zip(first.maneuvers[0].goals, second.maneuvers[0].goals):
        assert a.r_hat == b.r_hat


# -- goal generation, maneuver detection, maneuver completion ------------------------------------
def test_goals_are_road_ends_one_per_edge_excluding_the_road_back(recordings):
    cases = {"s1": {"E_east", "E_south"}, "s2": {"E_out", "N_out", "S_out"},
             "s3": {"E_out", "N_out", "S_out", "W_out"}, "s4": {"E_out", "N_out", "W_out", "TW_out"}}
    for name, expected in cases.items():
        rec = recordings[name]
        agent = agent_at(rec, "V1", 0.5)
        lane = rec.road_map.lane(agent.lane_id)
        goals = generate_goals(agent.state, lane, rec.road_map)
        assert {g.name for g in goals} == expected
        assert all(g.edge_id == g.name for g in goals)
        for g in goals:
            # The goal covers every lane of its edge at the road's end.
            for lane_id in g.lane_ids:
                end = rec.road_map.lane(lane_id).centre.points[-1]
                assert np.hypot(*(end - g.point)) < g.radius + 1.5
    # A small view circle cuts the roads where they leave it.
    rec = recordings["s2"]
    agent = agent_at(rec, "V1", 0.5)
    goals = generate_goals(agent.state, rec.road_map.lane(agent.lane_id), rec.road_map,
                           view_centre=np.zeros(2), view_radius=45.0)
    assert {g.name for g in goals} == {"E_out", "N_out", "S_out"}
    assert all(np.hypot(*g.point) <= 45.0 + 1e-6 for g in goals)


def test_a_standing_vehicle_gets_a_stopping_goal_on_a_road_but_not_inside_a_junction(recordings):
    """Standing on a road it may stop for good (S4's V1 letting the ego in); standing inside a
    junction it waits to clear it (a left turn held at SUMO's internal waiting position) and goes
    on: a stopping goal there made a town IGP2 run predict a waiting left-turner would stay, and
    turn across its path (town1/route_02)."""
    rec = recordings["s2"]
    m = rec.road_map
    road = m.lane("W_in_0")
    on_road = AgentState(time=0.0, position=road.position(road.length - 5.0), speed=0.0, heading=road.heading_at(road.length - 5.0))
    goals = generate_goals(on_road, road, m)
    assert goals[-1].name == "stop@W_in" and sum(g.name.startswith("stop@") for g in goals) == 1
    inside = next(lane for lane in m.lanes.values() if lane.is_internal and lane.id.startswith(":C_"))
    in_junction = AgentState(time=0.0, position=inside.position(1.0), speed=0.0, heading=inside.heading_at(1.0))
    goals = generate_goals(in_junction, inside, m)
    assert goals and not any(g.name.startswith("stop@") for g in goals)
    moving = AgentState(time=0.0, position=road.position(road.length - 5.0), speed=8.0, heading=road.heading_at(road.length - 5.0))
    assert not any(g.name.startswith("stop@") for g in generate_goals(moving, road, m))


def test_simulated_detector_puts_0_9_on_the_truth_and_the_rest_on_applicable_maneuvers(recordings):
    rec = recordings["s1"]
    detector = SimulatedManeuverDetector()
    ctx = DrivingContext(rec.road_map)
    agent = agent_at(rec, "V1", 0.5)                                   # left lane of a two-lane road
    probs = detector.probabilities(agent, ctx)
    assert probs[ManeuverKind.LANE_FOLLOW] == pytest.approx(0.9)
    assert math.isclose(sum(probs.values()), 1.0)
    assert ManeuverKind.LANE_CHANGE_LEFT not in probs                   # no lane to the left
    assert ManeuverKind.LANE_CHANGE_RIGHT in probs
    assert not {ManeuverKind.TURN_LEFT, ManeuverKind.TURN_RIGHT, ManeuverKind.STOP} & set(probs)
    s4 = recordings["s4"]
    t_stop = next(s.t for s in s4.samples("V1") if s.speed < 0.05 and s.t > 1.0)
    standing = agent_at(s4, "V1", t_stop)
    kinds = applicable_maneuvers(standing, s4.road_map.lane(standing.lane_id))
    assert ManeuverKind.STOP in kinds
    unknown = agent_at(rec, "V1", 0.5)
    object.__setattr__(unknown, "true_maneuver", None)
    uniform = detector.probabilities(unknown, ctx)
    assert len(set(uniform.values())) == 1


def test_complete_maneuver(recordings):
    rec = recordings["s1"]
    ctx = DrivingContext(rec.road_map, recognition_maneuver_params())
    samples = rec.samples("V1")
    t_lc = next(s.t for s in samples if s.maneuver is ManeuverKind.LANE_CHANGE_RIGHT)
    agent = agent_at(rec, "V1", t_lc)
    lane = rec.road_map.lane(agent.lane_id)
    traj = complete_maneuver(ManeuverKind.LANE_CHANGE_RIGHT, agent.state, lane, ctx)
    end = traj.final_state
    assert rec.road_map.best_lane_at(end.position, end.heading).id == "E_west_0"
    assert abs(rec.road_map.lane("E_west_0").local_coordinates(end.position)[1]) < 0.3
    assert complete_maneuver(ManeuverKind.TURN_LEFT, agent.state, lane, ctx) is None   # not in a junction
    assert len(complete_maneuver(ManeuverKind.LANE_FOLLOW, agent.state, lane, ctx)) == 1
    stop = complete_maneuver(ManeuverKind.STOP, agent.state, lane, ctx)
    assert stop.duration == pytest.approx(ctx.params.stop_duration) and np.all(stop.speed == 0)
    t_turn = next(s.t for s in samples if s.lane_id.startswith(":J"))
    turning = agent_at(rec, "V1", t_turn)
    out = complete_maneuver(ManeuverKind.TURN_RIGHT, turning.state, rec.road_map.lane(turning.lane_id), ctx)
    assert rec.road_map.best_lane_at(out.final_state.position, out.final_state.heading).id == "E_south_0"


# -- work shared between vehicles, maneuvers and planning steps -----------------------------------
def _tv(a, b) -> float:
    return 0.5 * float(np.abs(np.array(a.probabilities) - np.array(b.probabilities)).sum())


@pytest.fixture(scope="session")
def side_by_side(recordings):
    """Every scenario's vehicles recognised at 1 Hz by the default recogniser (plans, templates
    and smoothed pieces reused between steps) and by the plain algorithm."""
    out = {}
    for name, rec in recordings.items():
        fast = GoalRecogniser(rec.road_map)
        plain = GoalRecogniser(rec.road_map, RecognitionParams.reference())
        steps = []
        for t in np.arange(0.5, 8.6, 1.0):
            frame = frame_at(rec, float(t))
            steps.append((float(t), fast.recognise_all(frame), plain.recognise_all(frame)))
        out[name] = steps
    return out


def test_reused_plans_and_smoothing_give_the_probabilities_of_a_fresh_search(side_by_side):
    reused = 0
    for name, steps in side_by_side.items():
        for t, fast, plain in steps:
            assert set(fast) == set(plain)
            for vid in fast:
                _check_distribution(fast[vid])
                assert [g.name for g in fast[vid].goals] == [g.name for g in plain[vid].goals]
                assert fast[vid].feasible_goals == plain[vid].feasible_goals, (name, t, vid)
                assert _tv(fast[vid], plain[vid]) < 0.06, (name, t, vid, fast[vid].explain(), plain[vid].explain())
                reused += fast[vid].timings.plans_reused + fast[vid].timings.smoothings_reused
    assert reused > 0, "nothing was reused between steps"


def test_reuse_does_less_work_than_the_plain_algorithm(side_by_side):
    # counted work (CPU time is too noisy here): goals planned by re-evaluating last step's
    # plans rather than searching, and IPOPT runs once the first steps are done
    reused = sum(r.timings.plans_reused for steps in side_by_side.values() for _, f, _ in steps[1:] for r in f.values())
    searched_plain = sum(r.timings.searches for steps in side_by_side.values() for _, _, p in steps[1:]
                         for r in p.values())       # one search per (maneuver, goal) there
    assert reused > 0.3 * searched_plain
    later_fast = sum(r.timings.smoothings for steps in side_by_side.values() for _, f, _ in steps[3:]
                     for r in f.values())
    later_plain = sum(r.timings.smoothings for steps in side_by_side.values() for _, _, p in steps[3:]
                      for r in p.values())
    assert later_fast < later_plain


def test_same_frame_twice_gives_the_same_result(recordings):
    rec = recordings["s4"]
    recogniser = GoalRecogniser(rec.road_map)
    for t in (0.5, 1.5, 2.5):
        frame = frame_at(rec, t)
        first, second = recogniser.recognise_all(frame), recogniser.recognise_all(frame)
        for vid in first:
            assert first[vid].probabilities == second[vid].probabilities
            assert second[vid].timings.searches == 0          # nothing changed: every plan re-evaluated


def test_plans_are_searched_again_when_the_situation_changes(recordings):
    """S3: V1 moves from the ring lane onto the roundabout's internal lane between two steps.
    Last step's plans still apply there (going round once more), but the recogniser searches
    again on a new lane and finds what a fresh search finds."""
    rec = recordings["s3"]
    samples = rec.samples("V1")
    t_in = next(s.t for s in samples if s.lane_id.startswith(":") and s.t > 1.0)    # onto the internal lane
    recogniser = GoalRecogniser(rec.road_map)
    for t in np.arange(0.5, t_in - 0.4, 1.0):
        frame = frame_at(rec, float(t))
        assert not frame.others["V1"].lane_id.startswith(":")
        recogniser.recognise(frame.others["V1"], frame)
    frame = frame_at(rec, float(t) + 1.0)
    assert frame.others["V1"].lane_id.startswith(":")
    after = recogniser.recognise(frame.others["V1"], frame)
    fresh = GoalRecogniser(rec.road_map, RecognitionParams.reference()).recognise(frame.others["V1"], frame)
    assert after.timings.searches > 0
    after_params_weight = recogniser.params.negligible_weight
    for m_after, m_fresh in zip(after.maneuvers, fresh.maneuvers):
        assert m_after.maneuver is m_fresh.maneuver
        for g_after, g_fresh in zip(m_after.goals, m_fresh.goals):
            if g_fresh.feasible and not g_after.predictions:
                # not smoothed: its weight could not matter (RecognitionParams.negligible_weight)
                assert m_fresh.probability * g_fresh.posterior < 4 * after_params_weight, g_fresh.goal.name
            elif g_fresh.feasible:
                # the cheapest plan (driving time) is the fresh search's
                assert g_after.predictions[0].macro_actions == g_fresh.predictions[0].macro_actions, g_fresh.goal.name
    assert _tv(after, fresh) < 0.06


def test_a_plan_that_no_longer_applies_is_searched_again(recordings):
    """follow_plan gives no plan once the exit a plan takes is behind the vehicle (the
    recogniser then searches)."""
    from igp2_sumo.recognition.astar import follow_plan, multi_goal_search
    from igp2_sumo.recognition.completion import completion

    rec = recordings["s1"]
    road_map = rec.road_map
    ctx = DrivingContext(road_map, recognition_maneuver_params())
    early = agent_at(rec, "V1", 0.5)
    south = RoadGoal(point=np.array([30.0, -49.0]), name="E_south", radius=2.75, edge_id="E_south",
                     lane_ids=("E_south_0",))
    start = completion(ManeuverKind.LANE_FOLLOW, early.state, road_map.lane(early.lane_id), ctx)
    plan = multi_goal_search(start, [south], ctx)[0].plans[0]
    assert follow_plan(start, south, plan.keys, ctx) is not None
    samples = rec.samples("V1")
    t_past = next(s.t for s in samples if s.lane_id == "E_south_0") + 1.0      # turned already
    late = agent_at(rec, "V1", t_past)
    east = RoadGoal(point=np.array([99.0, 0.0]), name="E_east", radius=4.5, edge_id="E_east",
                    lane_ids=("E_east_0", "E_east_1"))
    start_east = completion(ManeuverKind.LANE_FOLLOW, early.state, road_map.lane(early.lane_id), ctx)
    to_east = multi_goal_search(start_east, [east], ctx)[0].plans[0]
    late_start = completion(ManeuverKind.LANE_FOLLOW, late.state, road_map.lane(late.lane_id), ctx)
    assert follow_plan(late_start, east, to_east.keys, ctx) is None


@pytest.fixture(scope="session")
def town_recordings(tmp_path_factory):
    """(road map, frames at 1 Hz from 5 to 16 s) of town1 and town2: route_00 with its ego-ring
    traffic, the ego driven by Cons (benchmarks/bench_goal_recognition.py records them, one
    SUMO run per town, a few seconds)."""
    import os
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
    from bench_goal_recognition import town_frames

    folder = default_cache_dir() if os.environ.get("IGP2_RECORDINGS") else tmp_path_factory.mktemp("towns")
    return {town: town_frames(town, 5.0, 16.0, folder) for town in ("town1", "town2")}


@pytest.mark.parametrize("town, vehicles", [("town1", ("ring.21", "ring.24")), ("town2", ("ring.24", "ring.25"))])
def test_reused_plans_give_the_probabilities_of_a_fresh_search_on_town_frames(town_recordings, town, vehicles):
    """Kept plans that are no answer for the new start are searched again. Each of these
    vehicles was once told apart from the plain algorithm by plans kept between steps (total
    variation 0.25-0.54): town1 ring.21, standing at a give-way line, found no plan to any goal
    but stopping at 14 s (the conflict zone looked occupied for the whole horizon), and that "no
    plan" was kept for 3 s; town1 ring.24 kept the one plan to J30_B30S a search cut by its
    expansion budget had found (the other, better once smoothed, came with the next search),
    and its give-way hypothesis took it over from lane-follow; town2 ring.25 kept one of two
    plans to J13_B13N when the other no longer applied; town2 ring.24 kept its plan to
    J03_B03W while speeding up from 9 to 12 m/s, which made changing lanes the cheaper plan.
    What is left is the piecewise smoothing (goals within 0.5 of each other in r_bar - r_hat)."""
    road_map, frames = town_recordings[town]
    fast = GoalRecogniser(road_map)
    plain = GoalRecogniser(road_map, RecognitionParams.reference())
    seen = set()
    for frame in frames:
        a = fast.recognise_all(frame, agent_ids=vehicles)
        b = plain.recognise_all(frame, agent_ids=vehicles)
        for vid in a:
            seen.add(vid)
            assert a[vid].feasible_goals == b[vid].feasible_goals, (town, frame.time, vid)
            assert _tv(a[vid], b[vid]) < 0.1, (town, frame.time, vid, a[vid].explain(), b[vid].explain())
    assert seen == set(vehicles)


def test_multi_goal_search_finds_the_plans_of_one_search_per_goal(recordings):
    from igp2_sumo.recognition.astar import AStarParams, astar_search, multi_goal_search
    from igp2_sumo.recognition.completion import completion

    checked = 0
    for name in SCENARIOS:
        rec = recordings[name]
        recogniser = GoalRecogniser(rec.road_map)
        frame = frame_at(rec, 1.5)
        for vid, agent in frame.others.items():
            lane = rec.road_map.lane(agent.lane_id)
            goals = recogniser.goals_for(agent, lane, frame)
            ctx = DrivingContext(rec.road_map, recognition_maneuver_params(),
                                 recogniser.default_context(agent, frame, agent.state.time, 401).others)
            start = completion(ManeuverKind.LANE_FOLLOW, agent.state, lane, ctx)
            params = AStarParams(time_budget=100.0)
            together = multi_goal_search(start, goals, ctx, params)
            for goal, result in zip(goals, together):
                alone = astar_search(start, goal, ctx, params)
                assert [(p.names, round(p.cost, 3)) for p in result.plans] == \
                       [(p.names, round(p.cost, 3)) for p in alone.plans], (name, vid, goal.name)
                checked += 1
    assert checked >= 10


def test_frame_predictions_and_shared_monitors_answer_as_per_vehicle_ones(recordings):
    from igp2_sumo.planlibrary.give_way import GiveWayMonitor, GiveWayParams, conflict_zone
    from igp2_sumo.recognition.prediction import FrameMonitors, FramePredictions, others_for

    rng = np.random.default_rng(3)
    waits = checks = 0
    for name in ("s2", "s4"):
        rec = recordings[name]
        for t in (1.0, 3.0):
            frame = frame_at(rec, t)
            shared = FramePredictions(frame, rec.road_map, frame.time, 0.1, 401)
            monitors = FrameMonitors(shared)
            connections = [c for lane in rec.road_map.lanes.values() for c in lane.outgoing_connections]
            for vid, agent in frame.others.items():
                lane = rec.road_map.lane(agent.lane_id)
                own = others_for(vid, frame, rec.road_map, frame.time, 0.1, 401, ahead_of=(agent.state, lane))
                rows = shared.row_indices(vid, (agent.state, lane))
                mine = shared.others_for(vid, (agent.state, lane))
                assert own.ids == mine.ids and np.array_equal(own.xy, mine.xy) and np.array_equal(own.speed, mine.speed)
                for connection in connections:
                    for policy in ("predicted", "conservative"):
                        ref = GiveWayMonitor(conflict_zone(connection, GiveWayParams()), own, 401, GiveWayParams(),
                                             policy, None)
                        sub = monitors.monitor(connection, None, policy, GiveWayParams(), 401, rows)
                        for _ in range(4):
                            k, arrival = int(rng.integers(0, 400)), float(rng.uniform(0.0, 6.0))
                            expected = ref.must_wait(k, arrival)
                            assert sub.must_wait(k, arrival) == expected
                            waits += expected
                            checks += 1
    assert checks > 1000 and waits > 20


def test_piecewise_smoothing_is_close_to_smoothing_the_whole_plan_and_its_pieces_come_back(recordings):
    from igp2_sumo.recognition.astar import multi_goal_search
    from igp2_sumo.recognition.completion import completion
    from igp2_sumo.recognition.piecewise_smoothing import PiecewiseSmoother, smooth_from
    from igp2_sumo.core.reward import reward

    rec = recordings["s3"]
    recogniser = GoalRecogniser(rec.road_map)
    pieces = PiecewiseSmoother(recogniser.smoother)
    ctx = DrivingContext(rec.road_map, recognition_maneuver_params())
    agent = agent_at(rec, "V1", 1.5)
    lane = rec.road_map.lane(agent.lane_id)
    goals = recogniser.goals_for(agent, lane)
    start = completion(ManeuverKind.LANE_FOLLOW, agent.state, lane, ctx)
    plans = [r.plans[0] for r in multi_goal_search(start, goals, ctx) if r.plans]
    assert len(plans) >= 3 and any(p.boundaries for p in plans)
    for plan in plans:
        whole, _ = smooth_from(recogniser.smoother, plan.trajectory, 1, None)
        piecewise, status = pieces.smooth(plan.trajectory, plan.boundaries)
        assert status == "converged"
        assert np.allclose(piecewise.x, plan.trajectory.x) and np.all(np.diff(piecewise.t) >= 0)
        assert piecewise.duration == pytest.approx(whole.duration, abs=0.3)
        assert reward(piecewise).total == pytest.approx(reward(whole).total, abs=0.3)
    # the same plans again: every piece is taken from the memo
    from igp2_sumo.recognition.clock import ActivityClock

    clock = ActivityClock()
    for plan in plans:
        pieces.smooth(plan.trajectory, plan.boundaries, clock)
    assert clock.smoothings == 0 and clock.smoothings_reused >= len(plans)


def test_goals_whose_weight_cannot_matter_are_not_smoothed_and_the_posteriors_stay(recordings):
    """Skipping the smoothing of goals whose p(goal, maneuver) stays below negligible_weight
    however they smooth moves no goal probability by more than that weight (S4: a stopping
    goal, queues; S3: a roundabout with four exits), and such goals get posterior 0."""
    import dataclasses

    skipped = 0
    for name in ("s3", "s4"):
        rec = recordings[name]
        default = GoalRecogniser(rec.road_map)
        weight = default.params.negligible_weight
        assert weight > 0
        full = GoalRecogniser(rec.road_map, dataclasses.replace(default.params, negligible_weight=0.0))
        for t in np.arange(0.5, 8.6, 1.0):
            frame = frame_at(rec, float(t))
            lazy, every = default.recognise_all(frame), full.recognise_all(frame)
            for vid in lazy:
                _check_distribution(lazy[vid])
                assert _tv(lazy[vid], every[vid]) < 4 * weight, (name, t, vid)
                for m in lazy[vid].maneuvers:
                    for g in m.goals:
                        if g.feasible and not math.isfinite(g.log_likelihood):
                            skipped += 1
                            assert g.posterior == 0.0 and not g.predictions and "negligible" in g.reason
    assert skipped > 0


def test_a_piece_a_few_centimetres_off_a_solved_one_is_taken_from_that_solve(recordings):
    """A vehicle creeping in a queue starts its plans a few cm closer to the line each call:
    within `near_arc` of a solved piece (and the same rounded speeds and times) the solve is
    reused; with near_arc = 0 only exact keys are and it is solved again."""
    from igp2_sumo.core.trajectory import Trajectory
    from igp2_sumo.recognition.astar import multi_goal_search
    from igp2_sumo.recognition.clock import ActivityClock
    from igp2_sumo.recognition.completion import completion
    from igp2_sumo.recognition.piecewise_smoothing import PiecewiseSmoother

    rec = recordings["s3"]
    recogniser = GoalRecogniser(rec.road_map)
    ctx = DrivingContext(rec.road_map, recognition_maneuver_params())
    agent = agent_at(rec, "V1", 1.5)
    lane = rec.road_map.lane(agent.lane_id)
    start = completion(ManeuverKind.LANE_FOLLOW, agent.state, lane, ctx)
    plans = [r.plans[0] for r in multi_goal_search(start, recogniser.goals_for(agent, lane), ctx) if r.plans]

    def crept(traj, by):
        x, y = np.array(traj.x), np.array(traj.y)
        x[0] -= by * math.cos(traj.heading[0])
        y[0] -= by * math.sin(traj.heading[0])
        return Trajectory(traj.t, x, y, traj.heading, traj.speed, traj.acceleration, traj.dims)

    for near, expect_new in ((0.05, False), (0.0, True)):
        pieces = PiecewiseSmoother(recogniser.smoother, near_arc=near)
        first = [pieces.smooth(plan.trajectory, plan.boundaries)[0] for plan in plans]
        clock = ActivityClock()
        again = [pieces.smooth(crept(plan.trajectory, 0.02), plan.boundaries, clock)[0] for plan in plans]
        assert (clock.smoothings > 0) == expect_new
        if not expect_new:
            for a, b in zip(first, again):
                assert np.array_equal(a.speed, b.speed) and np.array_equal(a.t, b.t)
