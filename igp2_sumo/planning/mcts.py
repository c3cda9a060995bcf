"""Monte Carlo Tree Search over ego macro actions (paper, Algorithm 2 and Eq. backprop).

K simulations from the current state. Each draws one predicted future per non-ego vehicle,
then descends choosing applicable macro actions with UCB1, forward-simulating each in
closed loop until it terminates, and checking collisions over the simulated segment.
The reward is r_coll on collision, the ego's normalised trajectory reward on reaching its
goal, and r_term at the depth limit; it is back-propagated with the paper's 1-step
off-policy update, Q(q, mu) += (target - Q) / N(q, mu), where target is r at the leaf and
max over mu' of Q(q', mu') above it.

Simulated segments are reused across samples that could not have changed them
(`segment_reuse`); which collisions count against the ego is `collision.ego_collision`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from igp2_sumo.core.goals import Goal
from igp2_sumo.core.reward import RewardWeights, reward
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.planlibrary.closed_loop import ControlParams, RolloutSegment, simulate_macro
from igp2_sumo.planlibrary.macro_actions import MacroAction, MacroKind, applicable_macro_actions
from igp2_sumo.planlibrary.maneuvers import DrivingContext, ManeuverNotApplicable
from igp2_sumo.planning.collision import ego_collision
from igp2_sumo.planning.predictors import Prediction
from igp2_sumo.planning.segment_reuse import SegmentCache, SegmentEntry


@dataclass(frozen=True)
class MCTSParams:
    """Search parameters (paper, Section IV-B)."""

    simulations: int = 30             # K
    max_depth: int = 5                # d_max
    r_collision: float = -1.0         # r_coll
    r_term: float = -1.0              # r_term
    exploration: float = math.sqrt(2.0)   # UCB1 constant
    dt: float = 0.1                   # [s] rollout time step
    max_macro_duration: float = 20.0  # [s] a macro action still running after this ends the simulation
    depth_limit_reward: str = "constant"  # or "heuristic": r from the trajectory so far + straight-line time to go
    prune_unreachable: bool = True    # do not try exits from which the ego's goal cannot be reached
    reuse_segments: bool = True       # reuse a segment across samples that differ only in far vehicles
    influence_radius: float = 15.0    # [m] vehicles that stay farther from a segment cannot have changed it
    influence_lookahead: float = 4.0  # [s] ... also counting where they are this long after it

    RANGES = {"simulations": ">= 1", "max_depth": ">= 1", "r_collision": "<= 0", "r_term": "<= 0",
              "exploration": ">= 0", "dt": "> 0", "max_macro_duration": "> 0",
              "depth_limit_reward": ("constant", "heuristic"), "influence_radius": ">= 0", "influence_lookahead": ">= 0"}


@dataclass
class ActionStats:
    """Statistics of one macro action at one node (what explanations read)."""

    action: MacroAction
    q: float = 0.0
    visits: int = 0
    collisions: int = 0
    depth_limits: int = 0
    goals_reached: int = 0
    sampled_goals: dict = field(default_factory=dict)   # (agent, goal) -> count, over simulations through here
    colliding_with: dict = field(default_factory=dict)  # agent id -> count
    distance_to_goal: float = math.inf                  # [m] at the end of this action, first simulation
    own_collisions: int = 0                             # simulations that collided during this action itself
    # () -> distance_to_goal, kept from the first simulation until a tie needs it (`goal_distance`)
    pending_distance: object = field(default=None, repr=False, compare=False)

    def goal_distance(self) -> float:
        """`distance_to_goal` [m], worked out from the first simulation's end state when first asked."""
        if self.pending_distance is not None:
            self.distance_to_goal = self.pending_distance()
            self.pending_distance = None
        return self.distance_to_goal


@dataclass
class Node:
    """A search node: the macro actions applicable where the simulations got to."""

    depth: int
    actions: list[MacroAction] | None = None
    stats: dict = field(default_factory=dict)           # action key -> ActionStats
    children: dict = field(default_factory=dict)        # action key -> Node
    visits: int = 0

    def best_action(self) -> ActionStats | None:
        """argmax Q over visited actions; ties (e.g. every branch hit the depth limit) go to the
        action that left the ego closest to its goal, except that a lane change that collided
        during its own segment comes last: r_coll = r_term, so a Q of -1 does not tell such a
        collision from a depth limit, and unlike a give-way (which checks the junction again on
        arrival) or a lane-follow (which keeps its distance) nothing checks the target lane
        again while a lane change runs."""
        visited = [s for s in self.stats.values() if s.visits > 0]
        if not visited:
            return None
        top = max(s.q for s in visited)
        tied = [s for s in visited if s.q >= top - 1e-9]
        if len(tied) == 1:
            return tied[0]

        def key(s: ActionStats):
            changes_lane = s.action.kind in (MacroKind.CHANGE_LEFT, MacroKind.CHANGE_RIGHT)
            return (s.own_collisions / s.visits if changes_lane else 0.0, s.goal_distance())

        return min(tied, key=key)

    def max_q(self) -> float | None:
        best = self.best_action()
        return best.q if best is not None else None


def _along(actions: list[MacroAction], connection) -> list[MacroAction]:
    """The actions that keep to a junction link the ego is already entering: its Exit, or a
    Continue through its internal lanes. (Switching to another link in the junction mouth
    would leave SUMO's route, and with it the foes' yielding, on the old one.)"""
    via = set(connection.via)
    return [a for a in actions if (a.kind is MacroKind.EXIT and a.connection is connection)
            or (a.kind in (MacroKind.CONTINUE, MacroKind.CONTINUE_NEXT_EXIT) and any(lane in via for lane in a.lanes))]


def _joined(pieces: list[Trajectory]) -> Trajectory:
    """The segments of one simulation as one trajectory."""
    traj = pieces[0]
    for piece in pieces[1:]:
        traj = traj.concat(piece)
    return traj


@dataclass(frozen=True, eq=False)
class SearchResult:
    """The chosen macro action, the plan below it and the tree for inspection."""

    action: MacroAction | None
    plan: tuple[MacroAction, ...]
    root: Node
    simulations: int
    rollout_time: float = 0.0

    def root_summary(self) -> list[dict]:
        """Per root macro action: name, Q, visits, collisions, depth limits, goals reached."""
        out = []
        for s in self.root.stats.values():
            out.append({"action": s.action.name, "q": s.q, "visits": s.visits, "collisions": s.collisions,
                        "depth_limits": s.depth_limits, "goals_reached": s.goals_reached,
                        "sampled_goals": {f"{a}:{g}": n for (a, g), n in s.sampled_goals.items()},
                        "colliding_with": dict(s.colliding_with)})
        return out


class MCTS:
    """The search; one instance per ego, reused across planning steps."""

    def __init__(self, params: MCTSParams = MCTSParams(), control: ControlParams = ControlParams(),
                 reward_weights: RewardWeights = RewardWeights()):
        self.params = params
        self.control = control
        self.reward_weights = reward_weights
        self._goal_lanes: dict = {}
        self._reachable: dict = {}
        self._goal_surface: dict = {}
        self._route_cost: dict = {}
        self._goal_along: dict = {}
        self._rewards: dict = {}

    def search(self, state: AgentState, goal: Goal, base_context: DrivingContext, prediction: Prediction,
               rng: np.random.Generator, forced_followup: MacroKind | None = None,
               root_lane=None, root_connection=None, resume=None) -> SearchResult:
        """Run K simulations from `state` and return argmax_mu Q(root, mu) with its plan.

        `forced_followup` turns the search into the short-horizon baseline: every root
        action is followed by that macro action (Continue) and the tree has depth 1.
        `root_lane` is the lane the ego is known to be on (inside a junction several overlap).
        `root_connection` is a junction link the ego has committed to (it is entering the junction
        along it): the root actions are then those that drive on along it.
        `resume` (macro action key, (maneuver index, maneuver)): the macro action being executed
        and where it is; a root action with that key is simulated carrying on with it.
        """
        p = self.params
        root = Node(depth=0)
        self._prediction = prediction
        cache = SegmentCache(prediction, p)
        self._root_lane = root_lane
        self._root_connection = root_connection
        self._resume = resume
        self._rewards: dict = {}
        contexts: dict = {}
        for _ in range(p.simulations):
            agents, sample_key = prediction.sample(rng)
            context = contexts.get(sample_key)
            if context is None:
                context = base_context.with_others(agents)
                context.give_way_policy = prediction.give_way_policy
                contexts[sample_key] = context
            sampled = [(prediction.ids[i], prediction.hypotheses[i][c].goal) for i, c in enumerate(sample_key)]
            self._simulate(root, state, goal, context, sample_key, sampled, cache, forced_followup)
        best = root.best_action()
        plan = []
        node = root
        while node is not None:
            b = node.best_action()
            if b is None:
                break
            plan.append(b.action)
            node = node.children.get(b.action.key)
        return SearchResult(best.action if best else None, tuple(plan), root, p.simulations)

    # -- one simulation -------------------------------------------------------------------
    def _simulate(self, root: Node, state: AgentState, goal: Goal, context: DrivingContext, sample_key,
                  sampled, cache: SegmentCache, forced_followup) -> None:
        p = self.params
        node = root
        current = state
        path: list[tuple[Node, ActionStats]] = []
        pieces: list[Trajectory] = []
        keys: tuple = ()
        reward_value = p.r_term
        outcome = "depth"
        while True:
            if node.actions is None:
                node.actions = self._applicable(current, context, goal, node.depth, forced_followup)
                for a in node.actions:
                    node.stats.setdefault(a.key, ActionStats(a))
            if not node.actions:
                outcome = "stuck"
                break
            stats = self._select(node)
            path.append((node, stats))
            keys = keys + (stats.action.key,)
            segment, collided_with = self._segment(stats.action, current, context, goal, sample_key, keys, cache)
            if segment is None:
                outcome = "stuck"
                break
            pieces.append(segment.trajectory)
            if stats.distance_to_goal == math.inf and stats.pending_distance is None:
                # road distances only break ties between equal Qs: worked out when one needs them
                stats.pending_distance = self._pending_distance(segment.trajectory, goal, context)
            if collided_with is not None:
                reward_value, outcome = p.r_collision, "collision"
                stats.colliding_with[collided_with] = stats.colliding_with.get(collided_with, 0) + 1
                break
            if segment.reached_goal:
                reward_value, outcome = self._goal_reward(pieces), "goal"
                break
            last_level = node.depth >= p.max_depth - 1 or (forced_followup is not None and node.depth >= 1)
            if last_level or not segment.terminated:
                reward_value = self._depth_reward(pieces, goal, context)
                outcome = "depth"
                break
            current = segment.trajectory.final_state
            child = node.children.get(stats.action.key)
            if child is None:
                child = Node(depth=node.depth + 1)
                node.children[stats.action.key] = child
            node = child
        self._backpropagate(path, reward_value, outcome, sampled)

    def _applicable(self, state, context, goal, depth, forced_followup) -> list[MacroAction]:
        lane = self._root_lane if depth == 0 else None
        actions = applicable_macro_actions(state, context, lane=lane, goal=goal)
        if depth == 0 and self._root_connection is not None:
            actions = _along(actions, self._root_connection) or actions
        if forced_followup is not None and depth >= 1:
            actions = [a for a in actions if a.kind is forced_followup][:1]
        if self.params.prune_unreachable:
            actions = [a for a in actions if self._keeps_goal_reachable(a, goal, context)]
        return actions

    def _keeps_goal_reachable(self, action: MacroAction, goal: Goal, context: DrivingContext) -> bool:
        """Exits into roads from which no lane path leads to the ego's goal are never worth
        trying; nor is a Continue whose lanes run on through a junction onto such a road (a
        straight-on link that needs no yielding) without passing the goal."""
        road_map = context.road_map
        targets = self._goal_lanes.get(goal)
        if targets is None:
            radius = getattr(goal, "radius", 3.5)
            targets = tuple(road_map.lanes_at(goal.point, max_distance=radius))
            self._goal_lanes[goal] = targets
        if not targets:
            return True
        if action.kind is MacroKind.EXIT and action.connection is not None:
            start = action.connection.to_lane
        elif action.kind in (MacroKind.CONTINUE, MacroKind.CONTINUE_NEXT_EXIT) and action.lanes:
            if any(lane in targets for lane in action.lanes):
                return True
            start = action.lanes[-1]
        else:
            return True
        key = (start.id, targets)
        hit = self._reachable.get(key)
        if hit is None:
            hit = any(road_map.route(start, t) is not None for t in targets)
            self._reachable[key] = hit
        return hit

    def _pending_distance(self, traj: Trajectory, goal: Goal, context: DrivingContext):
        """() -> `_road_distance` from the end of `traj`."""
        return lambda: self._road_distance(traj.final_state, goal, context)

    def _road_distance(self, state: AgentState, goal: Goal, context: DrivingContext) -> float:
        """How far [m] the goal is from `state` along the road network (the lane graph, a lane
        change counting 10 m), for breaking ties between actions of equal Q: when no action
        reaches the goal within the search depth, the one that leaves the ego nearest to it along
        the roads, not as the crow flies (a turn away from the route can end nearer the goal in
        a straight line and then need a detour round the block). Straight-line distance when the
        ego or the goal is off the lane graph."""
        road_map = context.road_map
        lane = road_map.best_lane_at(state.position, state.heading)
        targets = self._goal_surface.get(goal)
        if targets is None:
            targets = tuple(road_map.lanes_at(goal.point)) or tuple(
                road_map.lanes_at(goal.point, max_distance=getattr(goal, "radius", 3.5)))
            self._goal_surface[goal] = targets
        if lane is None or not targets:
            return goal.distance(state.position)
        s0 = float(np.clip(lane.local_coordinates(state.position)[0], 0.0, lane.length))
        best = math.inf
        for target in targets:
            key = (lane.id, target.id)
            cost = self._route_cost.get(key)
            if cost is None:
                route = road_map.route(lane, target)
                if route is None:
                    cost = math.inf
                else:
                    cost = 0.0
                    for a, b in zip(route[:-1], route[1:]):
                        cost += 10.0 if b is a.left or b is a.right else a.length
                if len(self._route_cost) > 50000:
                    self._route_cost.clear()
                self._route_cost[key] = cost
            ts = self._goal_s(target, goal)
            if target is lane:
                if ts >= s0:
                    best = min(best, ts - s0)
                continue
            if math.isfinite(cost):
                best = min(best, cost - s0 + float(np.clip(ts, 0.0, target.length)))
        return best if math.isfinite(best) else goal.distance(state.position) + 1e6

    def _goal_s(self, lane, goal: Goal) -> float:
        """Distance [m] along `lane` of the goal point (its projection), once per lane and goal."""
        key = (lane.id, float(goal.point[0]), float(goal.point[1]))
        hit = self._goal_along.get(key)
        if hit is None or hit[0] is not lane:
            hit = self._goal_along[key] = (lane, float(lane.local_coordinates(goal.point)[0]))
        return hit[1]

    def _select(self, node: Node) -> ActionStats:
        """UCB1; unvisited actions first, in order."""
        node.visits += 1
        options = [node.stats[a.key] for a in node.actions]
        for s in options:
            if s.visits == 0:
                return s
        log_n = math.log(max(node.visits, 1))
        c = self.params.exploration
        return max(options, key=lambda s: s.q + c * math.sqrt(log_n / s.visits))

    def _segment(self, action: MacroAction, state: AgentState, context: DrivingContext, goal: Goal,
                 sample_key, keys, cache: SegmentCache) -> tuple[RolloutSegment | None, str | None]:
        """The closed-loop segment of `action` from `state` under this simulation's sample, and
        the vehicle it collides with: a segment simulated under an earlier sample when it
        serves this one (`segment_reuse`), else a fresh simulation."""
        entries = cache.entries(keys, state)
        entry = cache.find(entries, sample_key)
        if entry is not None:
            if entry.segment is None:
                return None, None
            return entry.segment, self._entry_collision(entry, sample_key, context)
        resume = None
        if self._resume is not None and len(keys) == 1 and keys[0] == self._resume[0]:
            resume = self._resume[1]
        try:
            segment = simulate_macro(action, state, context, self.params.dt, goal=goal,
                                     max_duration=self.params.max_macro_duration, params=self.control,
                                     resume=resume)
        except ManeuverNotApplicable:
            entries.append(SegmentEntry.not_applicable(sample_key))
            return None, None
        entry = SegmentEntry.build(sample_key, segment, self._prediction, self.params, context.others)
        entries.append(entry)
        return segment, self._entry_collision(entry, sample_key, context)

    def _entry_collision(self, entry: SegmentEntry, sample_key, context: DrivingContext) -> str | None:
        """`_collision` of a cached segment under a sample, checked once per (segment, sample)."""
        return entry.collision_under(sample_key, lambda traj: self._collision(traj, context))

    def _collision(self, traj: Trajectory, context: DrivingContext) -> str | None:
        """`collision.ego_collision` with this search's time step and IDM parameters."""
        return ego_collision(traj, context, self.params.dt, self.control.idm)

    def _goal_reward(self, pieces: list[Trajectory]) -> float:
        """Normalised reward of the concatenated pieces, once per sequence of (cached) segments."""
        key = tuple(map(id, pieces))
        hit = self._rewards.get(key)
        if hit is not None and all(a is b for a, b in zip(hit[0], pieces)):
            return hit[1]
        traj = _joined(pieces)
        value = reward(traj, self.reward_weights).normalised
        self._rewards[key] = (tuple(pieces), value)
        return value

    def _depth_reward(self, pieces: list[Trajectory], goal: Goal, context: DrivingContext) -> float:
        if self.params.depth_limit_reward != "heuristic":
            return self.params.r_term
        traj = _joined(pieces)
        so_far = reward(traj, self.reward_weights)
        v_max = max(lane.speed_limit for lane in context.road_map.lanes.values())
        remaining = goal.distance(traj.final_state.position) / max(v_max, 1.0)
        cost = so_far.cost + self.reward_weights.time * remaining
        return -cost / (cost + self.reward_weights.normalisation_scale)

    def _backpropagate(self, path, r: float, outcome: str, sampled) -> None:
        for depth in range(len(path) - 1, -1, -1):
            node, stats = path[depth]
            stats.visits += 1
            if depth == len(path) - 1:
                target = r
            else:
                child = node.children.get(stats.action.key)
                best = child.max_q() if child is not None else None
                target = r if best is None else best
            stats.q += (target - stats.q) / stats.visits
            if outcome == "collision":
                stats.collisions += 1
                if depth == len(path) - 1:
                    stats.own_collisions += 1
            elif outcome == "depth":
                stats.depth_limits += 1
            elif outcome == "goal":
                stats.goals_reached += 1
            for agent_goal in sampled:
                stats.sampled_goals[agent_goal] = stats.sampled_goals.get(agent_goal, 0) + 1
