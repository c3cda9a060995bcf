"""MCTS over macro actions and the baselines (paper, Sections III-E and IV-B) on the real maps.

Predictions are built by hand: `Prediction` objects whose `Hypothesis` rows come from lane
geometry (a vehicle slowing to turn off, one standing in the junction to wait, one parked
across a lane), or `predictors.constant_velocity` on a hand-made `Frame`. Goal recognition
belongs elsewhere: where a planner needs it, a small stand-in exposes the same interface.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import scenario_network

from igp2_sumo.core import AgentState, Frame, History, ObservedAgent, PointGoal
from igp2_sumo.core.predicted import PredictedAgents
from igp2_sumo.core.reward import reward
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.planlibrary import DrivingContext, MacroAction, MacroKind, applicable_macro_actions, simulate_macro
from igp2_sumo.planlibrary.give_way import CONSERVATIVE, PREDICTED
from igp2_sumo.planlibrary.paths import LaneSequence
from igp2_sumo.planning import MCTS, MCTSParams, PlannerParams, PlanningAgent, Prediction, make_ego_agent
from igp2_sumo.planning.collision import first_collision
from igp2_sumo.planning.mcts import ActionStats, Node
from igp2_sumo.planning.predictors import Hypothesis, constant_velocity, from_goal_recognition

DT = 0.1
STEPS = 301
HALF = 2.25


@pytest.fixture(scope="module")
def maps(load_map):
    return {name: load_map(scenario_network(name)) for name in ("s1", "s2", "s3", "s4")}


def on_lane(road_map, lane_id: str, s: float, speed: float, t: float = 0.0) -> AgentState:
    lane = road_map.lane(lane_id)
    return AgentState(t, lane.position(s), float(lane.heading_at(s)), speed)


def rows_of(traj: Trajectory):
    agents = PredictedAgents.from_trajectories(["x"], [traj], 0.0, DT, STEPS)
    return agents.xy[0], agents.heading[0], agents.speed[0]


def rows_along(road_map, lane_ids, s0: float, s_of_t: np.ndarray):
    """A vehicle driving s_of_t [m] (one value per grid step) along a lane chain from s0."""
    chain = LaneSequence(tuple(road_map.lane(i) for i in lane_ids))
    s = np.clip(s0 + s_of_t, 0.0, chain.length - 1e-3)
    xy, heading = [], []
    for si in s:
        lane, ls = chain.locate(si)
        xy.append(lane.position(ls))
        heading.append(lane.heading_at(min(ls, lane.length - 1e-6)))
    return np.array(xy), np.array(heading), np.maximum(np.gradient(s, DT), 0.0)


def hyp(agent_id: str, rows, weight: float = 1.0, goal: str = "") -> Hypothesis:
    return Hypothesis(agent_id, weight, rows[0], rows[1], rows[2], goal=goal)


def prediction(per_vehicle: dict, lane_ids=(), policy: str = PREDICTED) -> Prediction:
    """{agent id: [Hypothesis, ...]} -> Prediction on the test grid."""
    ids = tuple(per_vehicle)
    n = len(ids)
    return Prediction(0.0, DT, STEPS, ids, tuple(tuple(per_vehicle[i]) for i in ids), np.full(n, 4.5),
                      np.full(n, 1.8), tuple(lane_ids) or (None,) * n, policy)


def context_for(road_map, goal, policy: str = PREDICTED) -> DrivingContext:
    return DrivingContext(road_map, goal=goal, give_way_policy=policy, horizon_steps=STEPS)


def execute(plan, ego: AgentState, pred: Prediction, road_map, goal) -> Trajectory:
    """The chosen plan driven in closed loop against the prediction, as the ego agent does."""
    ctx = DrivingContext(road_map, others=pred.execution(), give_way_policy=pred.give_way_policy, goal=goal,
                         horizon_steps=STEPS)
    traj, state = None, ego
    for macro in plan:
        segment = simulate_macro(macro, state, ctx, DT, goal=goal)
        traj = segment.trajectory if traj is None else traj.concat(segment.trajectory)
        state = traj.final_state
        if segment.reached_goal:
            break
    return traj


def collides(traj: Trajectory, pred: Prediction) -> bool:
    others = pred.agents_for((0,) * len(pred.ids))
    k = len(traj)
    xy, heading, _ = others.window(0, k)
    return first_collision(traj.xy, traj.heading, 4.5, 1.8, xy, heading, others.length, others.width) is not None


def summary(result) -> dict:
    return {row["action"]: row for row in result.root_summary()}


# -- S1: change lanes behind a vehicle that slows to exit ---------------------------------------
S1_GOAL = PointGoal((70.0, 0.0), radius=3.5)


def s1_exiting_v1(m) -> Prediction:
    """V1 ahead on E_west_0 at 4 m/s, slowing further to turn right into E_south."""
    v1 = on_lane(m, "E_west_0", 85.0, 4.0)
    ctx = DrivingContext(m)
    exit_south = [a for a in applicable_macro_actions(v1, ctx) if a.name == "Exit right to E_south"][0]
    turn_off = simulate_macro(exit_south, v1, ctx, DT, max_duration=30.0).trajectory
    assert turn_off.final_state.y < -8.0                      # it does turn into E_south
    return prediction({"V1": [hyp("V1", rows_of(turn_off), goal="E_south")]}, ["E_west_0"])


def test_s1_changes_lane_to_pass_a_vehicle_slowing_to_exit(maps):
    m = maps["s1"]
    ego = on_lane(m, "E_west_0", 70.0, 10.0)
    pred = s1_exiting_v1(m)
    result = MCTS().search(ego, S1_GOAL, context_for(m, S1_GOAL), pred, np.random.default_rng(0))
    assert result.action.kind is MacroKind.CHANGE_LEFT, summary(result)
    rows = summary(result)
    assert rows["ChangeLeft"]["collisions"] == 0 and rows["ChangeLeft"]["goals_reached"] > 0
    assert rows["ChangeLeft"]["q"] > max(r["q"] for name, r in rows.items() if name != "ChangeLeft")
    # the plan, driven against the prediction, overtakes V1 without touching it
    traj = execute(result.plan, ego, pred, m, S1_GOAL)
    assert S1_GOAL.reached(traj.final_state)
    assert not collides(traj, pred)
    # with the lane ahead free, there is no reason to change lanes
    free = MCTS().search(ego, S1_GOAL, context_for(m, S1_GOAL), prediction({}), np.random.default_rng(0))
    assert free.action.kind is not MacroKind.CHANGE_LEFT


def test_s1_igp2_agent_changes_lane_when_recognition_says_v1_exits(maps):
    # The same through the ego agent: goal recognition (a stand-in here) gives V1's exit
    # 0.8 and a brisk continuation east 0.2; IGP2 samples both and still changes lanes.
    m = maps["s1"]
    ego = on_lane(m, "E_west_0", 70.0, 10.0)
    v1 = on_lane(m, "E_west_0", 85.0, 4.0)
    exits = s1_exiting_v1(m).hypotheses[0][0]
    t = DT * np.arange(STEPS)
    east = rows_along(m, ["E_west_0", ":J_1_0", "E_east_0"], 85.0, 4.0 * t + 1.0 * t ** 2)
    as_traj = lambda xy, h, v: Trajectory(t, xy[:, 0], xy[:, 1], h, v, np.zeros(len(t)))  # noqa: E731
    south, far_east = PointGoal((30.0, -45.0), "E_south", 3.5), PointGoal((95.0, -1.75), "E_east", 3.5)
    recognition = FakeRecognition([(0.8, "lane-follow", south, as_traj(exits.xy, exits.heading, exits.speed)),
                                   (0.2, "lane-follow", far_east, as_traj(*east))])
    agent = PlanningAgent("igp2", m, S1_GOAL, seed=1, recogniser=FakeRecogniser({"V1": recognition}))
    frame = Frame(0.0, ego, "E_west_0", {"V1": observed("V1", [v1], "E_west_0")})
    report = agent.replan(frame)
    assert report.chosen_macro_action == "ChangeLeft", report.searched
    sampled = set().union(*(action.sampled_goals for action in report.searched))
    assert sampled == {("V1", "E_south"), ("V1", "E_east")}
    command = agent.step(Frame(0.0, ego, "E_west_0", frame.others), DT)
    assert command.macro_action == "ChangeLeft"


# -- S2: enter while V1 waits to turn left --------------------------------------------------------
S2_GOAL = PointGoal((65.0, -1.75), radius=3.5)


def s2_prediction(m, policy: str) -> Prediction:
    """V1 from W_in_0 stops in the junction to turn left (waiting for V2) and goes at t = 8 s;
    V2 drives straight through from E_in_0 at 8 m/s."""
    t = DT * np.arange(STEPS)
    wait_s = 92.5 + m.lane(":C_11_0").length - HALF              # front bumper at the end of the stub
    d = wait_s - 63.0
    a = 8.0 ** 2 / (2 * d)
    s1 = np.where(t < 8.0 / a, 8.0 * t - 0.5 * a * t ** 2, d)
    s1 = np.where(t > 8.0, d + np.minimum(t - 8.0, 3.0) ** 2 + 6.0 * np.maximum(t - 11.0, 0.0), s1)
    v1 = rows_along(m, ["W_in_0", ":C_11_0", ":C_13_0", "N_out_0"], 63.0, s1)
    v2_state = on_lane(m, "E_in_0", 44.0, 8.0)
    frame = Frame(0.0, on_lane(m, "S_in_0", 10.0, 5.0), "S_in_0",
                  {"V2": ObservedAgent("V2", v2_state, "E_in_0", History([v2_state]))})
    v2 = constant_velocity(frame, m, DT, STEPS).hypotheses[0][0]
    return prediction({"V1": [hyp("V1", v1, goal="N_out")], "V2": [v2]}, ["W_in_0", "E_in_0"], policy)


def line_crossing_time(traj: Trajectory) -> float:
    bumper_y = traj.y + HALF * np.sin(traj.heading)
    assert (bumper_y > -7.5).any(), "never entered the junction"
    return float(traj.t[np.argmax(bumper_y > -7.5)])


def test_s2_enters_earlier_when_v1_is_predicted_to_wait_than_with_conservative_give_way(maps):
    m = maps["s2"]
    ego = on_lane(m, "S_in_0", 10.0, 5.0)
    crossing = {}
    for policy in (PREDICTED, CONSERVATIVE):
        pred = s2_prediction(m, policy)
        result = MCTS().search(ego, S2_GOAL, context_for(m, S2_GOAL, policy), pred, np.random.default_rng(0))
        assert any(a.kind is MacroKind.EXIT and a.connection.to_lane.id == "E_out_0" for a in result.plan)
        traj = execute(result.plan, ego, pred, m, S2_GOAL)
        assert S2_GOAL.reached(traj.final_state), policy
        assert not collides(traj, pred), policy
        crossing[policy] = line_crossing_time(traj)
    # V1 stands on the stub of its left turn until t = 8 s; the conservative ego waits for it
    assert crossing[PREDICTED] < 6.0
    assert crossing[CONSERVATIVE] > 8.0
    assert crossing[CONSERVATIVE] - crossing[PREDICTED] > 3.0


# -- safety ---------------------------------------------------------------------------------
def parked_across_lane_0(x: float = 40.0) -> Prediction:
    """A car standing across lane 0 of E_east (heading north), covering y in [-4.5, 0]."""
    xy = np.tile([x, -2.25], (STEPS, 1))
    return prediction({"P": [Hypothesis("P", 1.0, xy, np.full(STEPS, math.pi / 2), np.zeros(STEPS))]})


def test_a_collision_bound_macro_action_is_never_chosen_when_a_safe_one_exists(maps):
    m = maps["s1"]
    ego = on_lane(m, "E_west_0", 80.0, 8.0)
    pred = parked_across_lane_0()
    result = MCTS().search(ego, S1_GOAL, context_for(m, S1_GOAL), pred, np.random.default_rng(0))
    rows = summary(result)
    # the actions that keep the ego on lane 0 (Continue through J, or Exit straight) end in the
    # parked car in every simulation
    bound = {name for name, row in rows.items() if row["visits"] and row["collisions"] == row["visits"]}
    assert bound, rows
    assert all(rows[name]["q"] == pytest.approx(MCTSParams().r_collision) for name in bound)
    assert result.action.name not in bound
    assert rows[result.action.name]["q"] > MCTSParams().r_collision
    traj = execute(result.plan, ego, pred, m, S1_GOAL)
    assert not collides(traj, pred)
    assert S1_GOAL.reached(traj.final_state)
    assert traj.final_state.y > 0.0                                  # it went round, on lane 1


# -- back-propagation -----------------------------------------------------------------------
def test_backpropagation_matches_a_hand_computed_tree():
    """Eq. (backprop): Q += (r - Q)/N at the leaf, Q += (max_mu' Q(q', mu') - Q)/N above it."""
    a, b, c = (MacroAction(MacroKind.CONTINUE), MacroAction(MacroKind.CHANGE_LEFT),
               MacroAction(MacroKind.CHANGE_RIGHT))
    root = Node(depth=0, actions=[a])
    root.stats[a.key] = sa = ActionStats(a)
    child = Node(depth=1, actions=[b, c])
    child.stats[b.key] = sb = ActionStats(b)
    child.stats[c.key] = sc = ActionStats(c)
    root.children[a.key] = child
    mcts = MCTS()
    mcts._backpropagate([(root, sa), (child, sb)], -0.5, "goal", [("V1", "g1")])
    assert (sb.q, sb.visits, sa.q, sa.visits) == (-0.5, 1, -0.5, 1)
    mcts._backpropagate([(root, sa), (child, sc)], -0.2, "goal", [("V1", "g2")])
    assert sc.q == pytest.approx(-0.2)
    assert sa.q == pytest.approx(-0.5 + (-0.2 - -0.5) / 2)            # child max is now c's -0.2
    mcts._backpropagate([(root, sa), (child, sb)], -1.0, "collision", [("V1", "g1")])
    assert sb.q == pytest.approx(-0.5 + (-1.0 - -0.5) / 2)            # -0.75
    assert sa.q == pytest.approx(-0.35 + (-0.2 - -0.35) / 3)          # max stays -0.2: -0.3
    assert (sa.visits, sb.visits, sc.visits) == (3, 2, 1)
    assert (sa.goals_reached, sa.collisions, sb.collisions) == (2, 1, 1)
    assert sa.sampled_goals == {("V1", "g1"): 2, ("V1", "g2"): 1}
    assert child.best_action() is sc and root.best_action() is sa


def test_three_simulations_end_to_end_match_the_hand_computed_q_values(maps):
    m = maps["s1"]
    goal = PointGoal((70.0, -1.75), radius=2.0)          # on lane 0 only
    ego = on_lane(m, "E_east_0", 5.0, 8.0)
    ctx = context_for(m, goal)
    result = MCTS(MCTSParams(simulations=3)).search(ego, goal, ctx, prediction({}), np.random.default_rng(0))
    rows = summary(result)
    assert set(rows) == {"Continue", "ChangeLeft"}
    # sim 1: Continue (first untried) reaches the goal: Q = R normalised
    cont = [a for a in applicable_macro_actions(ego, ctx, goal=goal) if a.kind is MacroKind.CONTINUE][0]
    segment = simulate_macro(cont, ego, ctx, DT, goal=goal, max_duration=MCTSParams().max_macro_duration)
    assert segment.reached_goal
    r1 = reward(segment.trajectory).normalised
    # sim 2: ChangeLeft, then Continue to the end of lane 1, where nothing is applicable any
    # more and the goal was never reached: r = r_term, and Q(root, ChangeLeft) = max Q(child) = -1
    # sim 3: UCB1 with equal visit counts takes the higher Q: Continue again, the same reward
    assert rows["Continue"]["visits"] == 2 and rows["Continue"]["goals_reached"] == 2
    assert rows["Continue"]["q"] == pytest.approx(r1, abs=1e-9)
    assert rows["ChangeLeft"]["visits"] == 1
    assert rows["ChangeLeft"]["q"] == pytest.approx(MCTSParams().r_term)
    child = result.root.children[[a for a in result.root.actions if a.kind is MacroKind.CHANGE_LEFT][0].key]
    assert [s.q for s in child.stats.values() if s.visits] == [pytest.approx(MCTSParams().r_term)]
    assert result.action.kind is MacroKind.CONTINUE and result.plan == (result.action,)
    assert -1.0 < r1 < 0.0


# -- reproducibility ------------------------------------------------------------------------
def two_way_v1(m) -> Prediction:
    """S2: V1 either turns left and waits in the junction (p = 0.6) or drives straight (0.4)."""
    waits = s2_prediction(m, PREDICTED).hypotheses[0][0]
    t = DT * np.arange(STEPS)
    straight = rows_along(m, ["W_in_0", ":C_10_0", "E_out_0"], 63.0, 8.0 * t)
    return prediction({"V1": [Hypothesis("V1", 0.6, waits.xy, waits.heading, waits.speed, goal="N_out"),
                               hyp("V1", straight, 0.4, goal="E_out")]}, ["W_in_0"])


def test_same_state_predictions_and_seed_give_the_same_tree(maps):
    m = maps["s2"]
    ego = on_lane(m, "S_in_0", 10.0, 5.0)
    pred = two_way_v1(m)
    runs = [MCTS().search(ego, S2_GOAL, context_for(m, S2_GOAL), pred, np.random.default_rng(7)) for _ in range(2)]
    assert runs[0].root_summary() == runs[1].root_summary()
    assert [a.name for a in runs[0].plan] == [a.name for a in runs[1].plan]
    # both hypotheses were sampled, in proportion to their weights
    goals = {}
    for row in runs[0].root_summary():
        for key, n in row["sampled_goals"].items():
            goals[key] = goals.get(key, 0) + n
    assert set(goals) == {"V1:N_out", "V1:E_out"}
    assert goals["V1:N_out"] > goals["V1:E_out"]
    # the same MCTS object reused gives the same tree again
    mcts = MCTS()
    again = [mcts.search(ego, S2_GOAL, context_for(m, S2_GOAL), pred, np.random.default_rng(7)).root_summary()
             for _ in range(2)]
    assert again[0] == again[1] == runs[0].root_summary()


def test_same_frame_and_seed_give_the_same_igp2_plan(maps):
    m = maps["s2"]
    v1 = on_lane(m, "W_in_0", 63.0, 8.0)
    frame = Frame(0.0, on_lane(m, "S_in_0", 10.0, 5.0), "S_in_0", {"V1": observed("V1", [v1], "W_in_0")})
    reports = [PlanningAgent("igp2", m, S2_GOAL, seed=5, recogniser=FakeRecogniser({"V1": s2_recognition(m)}))
               .replan(frame) for _ in range(2)]
    assert reports[0].searched == reports[1].searched
    assert reports[0].plan == reports[1].plan


# -- the baselines through the ego agent -----------------------------------------------------
def observed(agent_id, states, lane_id) -> ObservedAgent:
    return ObservedAgent(agent_id, states[-1], lane_id, History(list(states)))


def lane_id(m, state: AgentState):
    lane = m.best_lane_at(state.position, state.heading)
    return lane.id if lane is not None else None


def drive_agent(agent: PlanningAgent, m, ego: AgentState, v1_path, until: float, goal=S2_GOAL):
    """Closed loop as the bridge runs it: the agent steps every 0.1 s until the ego reaches its
    goal; V1 follows v1_path(t) -> AgentState."""
    history, ego_states = [], [ego]
    t = 0.0
    while t < until - 1e-9 and not goal.reached(ego):
        v1 = v1_path(t)
        history.append(v1)
        frame = Frame(t, ego, lane_id(m, ego), {"V1": observed("V1", history, lane_id(m, v1))})
        ego = agent.step(frame, DT).state
        ego_states.append(ego)
        t = round(t + DT, 6)
    return Trajectory.from_states(ego_states)


def v1_eastbound(x0: float, speed: float):
    return lambda t: AgentState(t, (x0 + speed * t, -1.75), 0.0, speed)


def test_cons_never_starts_an_exit_while_a_priority_vehicle_approaches(maps):
    m = maps["s2"]
    ego = on_lane(m, "S_in_0", 42.5 - HALF - 0.35, 0.0)        # at the stop line
    x0, speed = -50.0, 8.0                                      # V1 at the line after 5.3 s
    cons = drive_agent(make_ego_agent("cons", m, ego, S2_GOAL, seed=0), m, ego, v1_eastbound(x0, speed), 14.0)
    v1_clear = (7.5 + HALF - x0) / speed                        # V1's rear leaves the junction at 7.5 + ...
    entered = line_crossing_time(cons)
    assert entered > (-7.5 - x0) / speed                        # not before V1 reached the junction
    v1_x_at_entry = x0 + speed * entered
    assert v1_x_at_entry > 0.0, f"cons entered with V1 still at x={v1_x_at_entry:.1f}"
    assert entered < v1_clear + 4.0                             # and it does go once V1 is through
    # CVel uses the same predictions with the predicted give-way: it merges well ahead of V1
    cvel = drive_agent(make_ego_agent("cvel", m, ego, S2_GOAL, seed=0), m, ego, v1_eastbound(x0, speed), 14.0)
    assert line_crossing_time(cvel) < (-7.5 - x0) / speed - 2.0


def s2_frame(m, t: float = 2.0):
    ego = on_lane(m, "S_in_0", 10.0, 5.0, t)
    history = [AgentState(k * DT, (-57.0 + 0.8 * k, -1.75), 0.0, 8.0) for k in range(int(t / DT) + 1)]
    return Frame(t, ego, "S_in_0", {"V1": observed("V1", history, "W_in_0")})


def test_sh_cvel_searches_one_macro_action_deep_then_continues(maps):
    m = maps["s2"]
    frame = s2_frame(m)
    agent = make_ego_agent("sh-cvel", m, frame.ego, S2_GOAL, seed=0)
    agent.replan(frame)
    root = agent.last_result.root
    assert root.stats and all(s.visits > 0 for s in root.stats.values())
    for child in root.children.values():
        assert all(a.kind is MacroKind.CONTINUE for a in child.actions) and len(child.actions) <= 1
        assert not child.children                            # nothing below the default Continue
    # the full search goes deeper from the same state
    deep = make_ego_agent("cvel", m, frame.ego, S2_GOAL, seed=0)
    deep.replan(frame)
    assert any(grand for child in deep.last_result.root.children.values() for grand in child.children.values())


def test_cvel_avg_predicts_at_the_speed_averaged_over_two_seconds(maps):
    m = maps["s1"]
    t_now = 4.0
    # V1 has been braking from 10 to 2 m/s over the last 4 s
    history = []
    x = -60.0
    for k in range(int(t_now / DT) + 1):
        t = k * DT
        v = 10.0 - 2.0 * t
        history.append(AgentState(t, (x, 1.75), 0.0, v, -2.0))
        x += v * DT
    ego = on_lane(m, "E_west_0", 20.0, 8.0, t_now)
    frame = Frame(t_now, ego, "E_west_0", {"V1": observed("V1", history, "E_west_1")})
    two_s = [s.speed for s in history if s.time >= t_now - 2.0 - 1e-9]
    expected = {"cvel-avg": float(np.mean(two_s)), "cvel": 2.0}
    assert expected["cvel-avg"] == pytest.approx(4.0, abs=0.1)
    for name, speed in expected.items():
        pred = make_ego_agent(name, m, ego, S1_GOAL).predict(frame)
        h = pred.hypotheses[0][0]
        assert np.allclose(h.speed, speed)
        travelled = np.linalg.norm(h.xy[30] - h.xy[0])
        assert travelled == pytest.approx(3.0 * speed, rel=0.01)
        assert pred.give_way_policy == PREDICTED
    assert make_ego_agent("cons", m, ego, S1_GOAL).predict(frame).give_way_policy == CONSERVATIVE


class FakeRecognition:
    """What from_goal_recognition reads from a recognition result."""

    def __init__(self, options):
        self.options = options            # [(probability, maneuver, goal, trajectory)]

    def hypotheses(self):
        return list(self.options)

    def map_hypothesis(self):
        return max(self.options, key=lambda o: o[0])

    def goal_probabilities(self):
        out = {}
        for weight, _, goal, _ in self.options:
            out[goal] = out.get(goal, 0.0) + weight
        return out


class FakeRecogniser:
    def __init__(self, results):
        self.results = results
        self.calls = 0

    def recognise_all(self, frame, road_map):
        self.calls += 1
        return self.results


def s2_recognition(m):
    """V1: turn left into N_out (0.7) or straight to E_out (0.3), as trajectories from t = 0."""
    t = DT * np.arange(120)
    left = rows_along(m, ["W_in_0", ":C_11_0", ":C_13_0", "N_out_0"], 63.0, 8.0 * t)
    straight = rows_along(m, ["W_in_0", ":C_10_0", "E_out_0"], 63.0, 8.0 * t)
    as_traj = lambda r: Trajectory(t, r[0][:, 0], r[0][:, 1], r[1], r[2], np.zeros(len(t)))  # noqa: E731
    north, east = PointGoal((1.75, 45.0), "N_out", 3.5), PointGoal((60.0, -1.75), "E_out", 3.5)
    return FakeRecognition([(0.7, "lane-follow", north, as_traj(left)), (0.3, "lane-follow", east, as_traj(straight))])


def test_igp2_map_uses_only_the_most_probable_hypothesis(maps):
    m = maps["s2"]
    v1 = on_lane(m, "W_in_0", 63.0, 8.0)
    frame = Frame(0.0, on_lane(m, "S_in_0", 10.0, 5.0), "S_in_0", {"V1": observed("V1", [v1], "W_in_0")})
    results = {"V1": s2_recognition(m)}
    full = from_goal_recognition(frame, m, results, DT, STEPS)
    assert [(h.goal, h.weight) for h in full.hypotheses[0]] == [("N_out", 0.7), ("E_out", 0.3)]
    only = from_goal_recognition(frame, m, results, DT, STEPS, map_only=True)
    assert [(h.goal, h.weight) for h in only.hypotheses[0]] == [("N_out", 1.0)]
    assert np.allclose(only.hypotheses[0][0].xy, full.hypotheses[0][0].xy)
    # through the agent: igp2-map plans against the MAP hypothesis alone, igp2 against both
    sampled = {}
    for name in ("igp2-map", "igp2"):
        recogniser = FakeRecogniser(results)
        agent = PlanningAgent(name, m, S2_GOAL, seed=3, recogniser=recogniser)
        report = agent.replan(frame)
        assert recogniser.calls == 1
        assert agent.last_prediction.give_way_policy == PREDICTED
        goals = set()
        for action in report.searched:
            goals |= set(action.sampled_goals)
        sampled[name] = goals
        beliefs = {b.name: b.probability for b in report.goal_beliefs["V1"]}
        assert beliefs == pytest.approx({"N_out": 0.7, "E_out": 0.3})
    assert sampled["igp2-map"] == {("V1", "N_out")}
    assert sampled["igp2"] == {("V1", "N_out"), ("V1", "E_out")}


class InfeasibleRecognition(FakeRecognition):
    """No goal of the vehicle is feasible: as RecognitionResult, map_hypothesis() is None."""

    def __init__(self):
        super().__init__([])

    def map_hypothesis(self):
        return None


@pytest.mark.parametrize("map_only", [False, True])
def test_vehicles_without_recognition_fall_back_to_constant_velocity(maps, map_only):
    m = maps["s2"]
    v1 = on_lane(m, "W_in_0", 63.0, 8.0)
    frame = Frame(0.0, on_lane(m, "S_in_0", 10.0, 5.0), "S_in_0", {"V1": observed("V1", [v1], "W_in_0")})
    cvel = constant_velocity(frame, m, DT, STEPS)
    for results in ({}, {"V1": InfeasibleRecognition()}):
        pred = from_goal_recognition(frame, m, results, DT, STEPS, map_only=map_only)
        assert len(pred.hypotheses[0]) == 1
        assert np.allclose(pred.hypotheses[0][0].xy, cvel.hypotheses[0][0].xy)
    # and the igp2-map agent plans with it
    agent = PlanningAgent("igp2-map", m, S2_GOAL, recogniser=FakeRecogniser({"V1": InfeasibleRecognition()}))
    assert agent.replan(frame).chosen_macro_action


def test_every_planner_name_builds_an_agent_and_unknown_names_are_refused(maps):
    m = maps["s2"]
    frame = s2_frame(m)
    for name in ("cvel", "cvel-avg", "cons", "sh-cvel"):
        agent = make_ego_agent(name, m, frame.ego, S2_GOAL, params=PlannerParams(), seed=0)
        command = agent.step(frame, DT)
        assert command.report is not None and command.report.chosen_macro_action
        assert command.macro_action and command.stuck_reason is None
        assert command.state.time == pytest.approx(frame.time + DT)
    with pytest.raises(ValueError, match="unknown planner"):
        PlanningAgent("igp3", m, S2_GOAL)


# -- execution against vehicles that come into view between planning steps -------------------
def test_a_vehicle_seen_after_the_plan_still_holds_the_give_way(maps):
    # The plan (Exit right to E_out) is made with no one in view; V1 appears on the priority road
    # 0.2 s later. Without a replan before the junction, the executing give-way must hold for it.
    from igp2_sumo.planning import AgentParams

    m = maps["s2"]
    ego = on_lane(m, "S_in_0", 22.0, 7.0)
    params = PlannerParams(agent=AgentParams(replan_period=60.0))
    agent = make_ego_agent("cvel", m, ego, S2_GOAL, params=params, seed=0)
    x0, speed, appears = -40.0, 10.0, 0.2
    history, states, t = [], [ego], 0.0
    while t < 12.0 - 1e-9 and not S2_GOAL.reached(ego):
        others = {}
        if t >= appears - 1e-9:
            history.append(AgentState(t, (x0 + speed * (t - appears), -1.75), 0.0, speed))
            others["V1"] = observed("V1", history, lane_id(m, history[-1]))
        ego = agent.step(Frame(t, ego, lane_id(m, ego), others), DT).state
        states.append(ego)
        t = round(t + DT, 6)
    traj = Trajectory.from_states(states)
    assert agent.last_plan_time == 0.0 or agent.last_plan_time > 2.0    # no replan saw V1 in time
    entered = line_crossing_time(traj)
    v1_passed = appears + (0.0 - x0) / speed                            # V1's centre past the ego's lane
    assert entered > v1_passed - 1.0, f"entered at {entered:.1f} s in front of V1 (past at {v1_passed:.1f} s)"


# -- collisions the predictions make up: followers and vehicles that must give way --------------
def _segment_and_context(m, macro_name, ego, others: PredictedAgents, policy: str = PREDICTED):
    ctx = DrivingContext(m, others=others, give_way_policy=policy, horizon_steps=STEPS)
    macro = named_action(applicable_macro_actions(ego, ctx), macro_name)
    return simulate_macro(macro, ego, ctx, DT, max_duration=12.0).trajectory, ctx


def named_action(actions, name):
    found = [a for a in actions if a.name == name]
    assert found, f"{name!r} not among {actions}"
    return found[0]


def _raw_hit(traj, others) -> bool:
    xy, heading, _ = others.window(others.index(traj.t[0]), others.index(traj.t[0]) + len(traj))
    return first_collision(traj.xy, traj.heading, 4.5, 1.8, xy, heading, others.length, others.width) is not None


def _cv(m, lane_id_, s, speed):
    from igp2_sumo.planlibrary.constant_velocity import constant_velocity_prediction

    state = on_lane(m, lane_id_, s, speed)
    return constant_velocity_prediction(["V"], [state], [m.lane(lane_id_)], 0.0, DT, STEPS)


def test_a_follower_running_into_the_ego_from_behind_is_not_the_egos_collision(maps):
    m = maps["s2"]
    mcts = MCTS()
    # the ego gives way at the S2 stop line; V comes up behind it on S_in_0 at 8 m/s, unaware of it
    ego = on_lane(m, "S_in_0", AT_LINE_S2, 0.0)
    v = _cv(m, "S_in_0", 2.0, 8.0)
    blocker = _cv(m, "W_in_0", 50.0, 3.0)       # on the priority road: Cons holds for it
    both = PredictedAgents(("V", "B"), 0.0, DT, np.concatenate([v.xy, blocker.xy]),
                           np.concatenate([v.heading, blocker.heading]), np.concatenate([v.speed, blocker.speed]),
                           np.full(2, 4.5), np.full(2, 1.8), ("S_in_0", "W_in_0"))
    traj, ctx = _segment_and_context(m, "Exit right to E_out", ego, both, CONSERVATIVE)
    assert _raw_hit(traj, both.subset([0]))
    assert mcts._collision(traj, ctx) is None


def test_a_lane_change_in_front_of_a_close_faster_car_is_the_egos_collision(maps):
    m = maps["s1"]
    mcts = MCTS()
    ego = on_lane(m, "E_west_1", 40.0, 6.0)
    v = _cv(m, "E_west_0", 33.0, 12.0)          # just behind, alongside-ish, much faster
    traj, ctx = _segment_and_context(m, "ChangeRight", ego, v)
    assert _raw_hit(traj, v)
    assert mcts._collision(traj, ctx) == "V"


def test_a_vehicle_that_must_give_way_to_the_ego_is_assumed_to_wait(maps):
    # S2: W_in -> E_out is the priority road, S_in -> N_out must give way to it. A CVel car
    # from S_in drives into the crossing as if the ego were not there: counted when the ego is
    # the one that must give way, not when it has the right of way.
    m = maps["s2"]
    mcts = MCTS()
    major = on_lane(m, "W_in_0", 50.0, 10.0)
    counted = {}
    for role, ego, ego_action, other_lane in (
            ("priority", major, "Continue", "S_in_0"),
            ("yielding", on_lane(m, "S_in_0", 20.0, 8.0), "Exit straight to N_out", "W_in_0")):
        hits = []
        for s0 in np.arange(0.0, m.lane(other_lane).length - 5.0, 2.0):
            other = _cv(m, other_lane, s0, 10.0)
            ctx = DrivingContext(m, others=other, horizon_steps=STEPS)
            actions = applicable_macro_actions(ego, ctx)
            if role == "yielding":
                # the yielding ego does not wait here (an empty prediction for its give-way)
                ctx_free = DrivingContext(m, others=PredictedAgents.empty(), horizon_steps=STEPS)
                traj = simulate_macro(named_action(actions, ego_action), ego, ctx_free, DT, max_duration=8.0).trajectory
            else:
                traj = simulate_macro(named_action(actions, ego_action), ego, ctx, DT, max_duration=8.0).trajectory
            if _raw_hit(traj, other):
                hits.append(mcts._collision(traj, ctx))
        assert hits, role
        counted[role] = hits
    assert all(h is None for h in counted["priority"]), counted
    assert all(h == "V" for h in counted["yielding"]), counted



def _cutting_across(m, s_start: float, speed: float, cross: float) -> PredictedAgents:
    """V on the inner ring lane of town2's roundabout (R11W_R11S_1) from s_start [m], moving
    across into the outer lane (R11W_R11S_0) over `cross` m, then on along the outer lane's
    exit to R11S_J10 at a constant `speed` [m/s], unaware of the ego: a recognition hypothesis
    'V exits at R11S' (the inner lane has no exit link there)."""
    inner, outer = m.lane("R11W_R11S_1"), m.lane("R11W_R11S_0")
    chain = LaneSequence(tuple(m.lane(i) for i in ("R11W_R11S_0", ":R11S_1_0", "R11S_J10_0")))
    xy = []
    for k in range(STEPS):
        s = s_start + speed * k * DT
        lane, ls = chain.locate(min(s, chain.length - 1e-3))
        point = lane.position(ls)
        if s < outer.length:
            w = min(max((s - s_start) / cross, 0.0), 1.0)
            w = w * w * (3.0 - 2.0 * w)
            point = (1.0 - w) * inner.position(s * inner.length / outer.length) + w * point
        xy.append(point)
    xy = np.array(xy)
    d = np.diff(xy, axis=0)
    heading = np.append(np.arctan2(d[:, 1], d[:, 0]), math.atan2(d[-1, 1], d[-1, 0]))
    return PredictedAgents(("V",), 0.0, DT, xy[None], heading[None], np.full((1, STEPS), speed), np.full(1, 4.5),
                           np.full(1, 1.8), ("R11W_R11S_1",))


@pytest.mark.parametrize("v_start, counted", [(4.0, None),      # 8 m behind: cuts in behind the ego
                                               (9.0, "V"),      # 3 m behind, overlapping: into its side
                                               (11.0, "V")])    # alongside
def test_a_car_changing_lanes_into_the_egos_lane_behind_it_is_not_the_egos_collision(load_map, v_start, counted):
    # town2/route_01 at t = 38-39 s: the ego on the roundabout's outer lane takes its exit to
    # R11S_J10; ring.47 on the inner lane, a little behind and faster, was predicted to change
    # into the outer lane behind the ego and exit too, and to run into it as it slowed for the
    # turn. Counted as the ego's collision, every sample of the Exit collided, so the ego drove
    # on round the ring and off its route. A car that comes across into the ego's side still
    # counts.
    m = load_map(scenario_network("town2"))
    mcts = MCTS()
    outer = m.lane("R11W_R11S_0")
    ego = AgentState(0.0, outer.position(12.0), float(outer.heading_at(12.0)), 8.0)
    free = DrivingContext(m, others=PredictedAgents.empty(), horizon_steps=STEPS)
    exit_ = named_action(applicable_macro_actions(ego, free), "Exit right to R11S_J10")
    traj = simulate_macro(exit_, ego, free, DT, max_duration=8.0).trajectory
    v = _cutting_across(m, v_start, 10.0, 6.0)
    assert _raw_hit(traj, v)
    assert mcts._collision(traj, DrivingContext(m, others=v, horizon_steps=STEPS)) == counted

AT_LINE_S2 = 42.5 - HALF - 0.35


def test_the_reported_ego_path_leaves_the_executors_maneuvers_as_they_were(maps):
    # The report's ego path is simulated ahead along the plan; maneuvers built from those
    # simulated states must not enter the cache the executor builds its own maneuvers from
    # (keyed by rounded start states), or the ego drives other paths than without the report.
    m = maps["s2"]
    frame = s2_frame(m)
    with_path = make_ego_agent("cvel", m, frame.ego, S2_GOAL, seed=0)
    report = with_path.replan(frame)
    assert report.ego_trajectory is not None and len(report.plan) >= 1
    without_path = make_ego_agent("cvel", m, frame.ego, S2_GOAL, seed=0)
    without_path._planned_trajectory = lambda state, max_duration=20.0: None
    without_path.replan(frame)
    assert set(with_path._execution_context.maneuver_cache) == set(without_path._execution_context.maneuver_cache)
