"""Monte Carlo Tree Search over ego macro actions (paper, Algorithm 2 and Eq. backprop).

K simulations from the current state. Each draws one predicted future per non-ego vehicle,
then descends choosing applicable macro actions with UCB1, forward-simulating each in
closed loop until it terminates, and checking collisions over the simulated segment.
The reward is r_coll on collision, the ego's normalised trajectory reward on reaching its
goal, and r_term at the depth limit; it is back-propagated with the paper's 1-step
off-policy update, Q(q, mu) += (target - Q) / N(q, mu), where target is r at the leaf and
max over mu' of Q(q', mu') above it.

Simulated segments are memoised per (sampled future, path of macro actions): with
deterministic predictions every simulation after the first of a branch is free.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass, field

import numpy as np

from igp2_sumo.core.goals import Goal
from igp2_sumo.core.reward import RewardWeights, reward
from igp2_sumo.core.state import AgentState
from igp2_sumo.core.trajectory import Trajectory
from igp2_sumo.planlibrary.closed_loop import ControlParams, RolloutSegment, simulate_macro
from igp2_sumo.planlibrary.constant_velocity import lane_following_lanes
from igp2_sumo.planlibrary.macro_actions import MacroAction, MacroKind, applicable_macro_actions
from igp2_sumo.planlibrary.maneuvers import DrivingContext, ManeuverNotApplicable
from igp2_sumo.planning.collision import first_collision
from igp2_sumo.planning.predictors import Prediction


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


class _SegmentEntry:
    """A simulated segment with the sample it was simulated under and the vehicles that came near it."""

    __slots__ = ("choice", "segment", "tree", "k0", "k1", "relevant", "_near", "_box", "collisions")

    def __init__(self, choice, segment, tree, k0, k1, relevant, box=None):
        self.choice = choice
        self.segment = segment
        self.tree = tree
        self.k0, self.k1 = k0, k1
        self.relevant = relevant
        self._near: dict = {}
        self._box = box              # (lower-left, upper-right) [m] of the segment, widened by the radius
        self.collisions: dict = {}   # sample -> the collision check's answer under it

    @classmethod
    def build(cls, choice, segment: RolloutSegment, prediction: Prediction, params: "MCTSParams",
              others=None) -> "_SegmentEntry":
        """The entry of a fresh segment; `others` (the sampled agents of `choice`, rows in the
        prediction's vehicle order) lets the vehicles that stay clear of the segment's bounding
        box be told apart in one pass instead of one k-d tree query each."""
        traj = segment.trajectory
        from scipy.spatial import cKDTree

        xy = traj.xy
        tree = cKDTree(xy)
        k0 = max(0, int(round((traj.t[0] - prediction.t0) / prediction.dt)))
        k1 = k0 + len(traj) + int(round(params.influence_lookahead / prediction.dt))
        radius = params.influence_radius
        box = (xy.min(axis=0) - radius, xy.max(axis=0) + radius)
        entry = cls(choice, segment, tree, k0, k1, frozenset(), box)
        if others is not None and others.count == len(choice) and others.steps:
            window = others.xy[:, k0:k1]                      # each row: its hypothesis' xy[k0:k1]
            inside = ((window >= box[0]) & (window <= box[1])).all(axis=-1).any(axis=-1)
            for i, c in enumerate(choice):
                if not inside[i]:
                    entry._near[(i, c)] = False
        entry.relevant = frozenset(i for i, c in enumerate(choice) if entry.near(i, c, prediction, params))
        return entry

    def near(self, vehicle: int, hypothesis: int, prediction: Prediction, params: "MCTSParams") -> bool:
        """Whether a vehicle's hypothesis comes within the influence radius of the segment (points
        outside the segment's box widened by the radius are farther than that from all of it)."""
        key = (vehicle, hypothesis)
        hit = self._near.get(key)
        if hit is None:
            xy = prediction.hypotheses[vehicle][hypothesis].xy[self.k0:self.k1]
            if len(xy) == 0:
                hit = False
            elif self._box is not None and not ((xy >= self._box[0]) & (xy <= self._box[1])).all(axis=-1).any():
                hit = False
            else:
                d, _ = self.tree.query(xy, distance_upper_bound=params.influence_radius)
                hit = bool(np.isfinite(d).any())
            self._near[key] = hit
        return hit

    def matches(self, choice, prediction: Prediction, params: "MCTSParams") -> bool:
        if choice == self.choice:
            return True
        if self.segment is None or not params.reuse_segments:
            return False
        for i, (a, b) in enumerate(zip(choice, self.choice)):
            if a != b and (i in self.relevant or self.near(i, a, prediction, params)) \
                    and not _same_until(prediction, i, a, b, self.k1):
                return False
        return True


_UNCHECKED = object()


def _same_until(prediction: Prediction, vehicle: int, a: int, b: int, k1: int) -> bool:
    """Whether two hypotheses of a vehicle are the same motion on the grid up to step k1 (past the
    end of their rows they go on at constant velocity from the last sample, so equal rows stay
    equal). Goals that part only at a later junction, and the maneuver hypotheses of one plan,
    often share the first seconds exactly: a segment that ends before they part is the same under
    either, so it is reused like one whose vehicles stayed away."""
    if a > b:
        a, b = b, a
    memo = prediction.memo
    key = ("same", vehicle, a, b, k1)
    hit = memo.get(key)
    if hit is None:
        ha, hb = prediction.hypotheses[vehicle][a], prediction.hypotheses[vehicle][b]
        hit = (np.array_equal(ha.xy[:k1], hb.xy[:k1]) and np.array_equal(ha.heading[:k1], hb.heading[:k1])
               and np.array_equal(ha.speed[:k1], hb.speed[:k1]))
        memo[key] = hit
    return hit


def _follows(start, lane, run: float, margin: float = 5.0) -> bool:
    """Whether `lane` is `start` or lies ahead of it along lane successors (junction links, no
    lane changes), entered within `run` + `margin` [m] of driving from the start of `start`
    plus its length: i.e. whether a vehicle on `start` that drove `run` metres can be on `lane`
    without having changed lanes."""
    if lane is start:
        return True
    limit = start.length + run + margin
    best = {start.id: start.length}          # lane id -> least distance [m] to its end
    frontier = [(start.length, start.id, start)]
    while frontier:
        reach, _, current = heapq.heappop(frontier)
        if reach > limit or reach > best.get(current.id, math.inf):
            continue
        for link in current.successors:
            nxt = link.lane
            if nxt is lane:
                return True
            end = reach + nxt.length
            if end < best.get(nxt.id, math.inf):
                best[nxt.id] = end
                heapq.heappush(frontier, (end, nxt.id, nxt))
    return False


def _along(actions: list[MacroAction], connection) -> list[MacroAction]:
    """The actions that keep to a junction link the ego is already entering: its Exit, or a
    Continue through its internal lanes. (Switching to another link in the junction mouth
    would leave SUMO's route, and with it the foes' yielding, on the old one.)"""
    via = set(map(id, connection.via))
    return [a for a in actions if (a.kind is MacroKind.EXIT and a.connection is connection)
            or (a.kind in (MacroKind.CONTINUE, MacroKind.CONTINUE_NEXT_EXIT) and any(id(l) in via for l in a.lanes))]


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
        cache: dict = {}
        self._prediction = prediction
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
                  sampled, cache: dict, forced_followup) -> None:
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
                 sample_key, keys, cache) -> tuple[RolloutSegment | None, str | None]:
        """The closed-loop segment of `action` from `state` under this simulation's sample.

        A segment only depends on the vehicles that came near the ego while it ran (leaders,
        priority traffic at a give-way); the others' sampled futures cannot change it. So a
        segment simulated under one sample is reused for another that differs only in
        vehicles that stay `influence_radius` away from it under both samples (the collision
        check, which is cheap, is always redone with this simulation's others)."""
        key = (keys, round(state.x, 2), round(state.y, 2), round(state.heading, 3), round(state.speed, 2))
        entries = cache.setdefault(key, [])
        for entry in entries:
            if entry.matches(sample_key, self._prediction, self.params):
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
            entries.append(_SegmentEntry(sample_key, None, None, 0, 0, frozenset()))
            return None, None
        entry = _SegmentEntry.build(sample_key, segment, self._prediction, self.params, context.others)
        entries.append(entry)
        return segment, self._entry_collision(entry, sample_key, context)

    def _entry_collision(self, entry: _SegmentEntry, sample_key, context: DrivingContext) -> str | None:
        """`_collision` of a cached segment under a sample, checked once per (segment, sample)."""
        hit = entry.collisions.get(sample_key, _UNCHECKED)
        if hit is _UNCHECKED:
            hit = entry.collisions[sample_key] = self._collision(entry.segment.trajectory, context)
        return hit

    def _collision(self, traj: Trajectory, context: DrivingContext) -> str | None:
        """The id of the first vehicle the ego collides with along `traj`, or None.

        A vehicle that was following the ego in its lane when the segment began and runs into
        it from behind is not counted: predictions do not react to the ego, but a follower
        keeps its distance (SUMO's car-following does, so do people). Counting it would make
        every action that slows down (yielding, stopping) look like a collision."""
        others = context.others
        if others is None or others.count == 0 or len(traj) < 2:
            return None
        k0 = others.index(traj.t[0])
        k1 = k0 + len(traj)
        xy, heading, _ = others.window(k0, k1)
        keep = np.ones(others.count, dtype=bool)
        while keep.any():
            rows = np.nonzero(keep)[0]
            hit = first_collision(traj.xy, traj.heading, traj.dims.length, traj.dims.width,
                                  xy[rows], heading[rows], others.length[rows], others.width[rows])
            if hit is None:
                return None
            t, i = hit[0], int(rows[hit[1]])
            if not (self._rear_ended_by_follower(traj, t, xy[i], heading[i], context)
                    or self._gives_way_to_ego(traj, t, xy[i], heading[i], context)):
                return others.ids[i]
            keep[i] = False
        return None

    def _gives_way_to_ego(self, traj: Trajectory, t: int, xy: np.ndarray, heading: np.ndarray,
                          context: DrivingContext) -> bool:
        """Whether the other vehicle (positions xy (T, 2) and headings over the segment), hitting
        the ego at step t inside a junction, has to give way to the ego there and would not have
        entered the junction more than the give-way time gap before it: it waits in reality
        (SUMO's foes yield to the ego when its route crosses the junction; our own give-way
        waits for a priority vehicle that close), while a constant-velocity prediction drives on
        regardless."""
        road_map = context.road_map

        def link_at(points, headings):
            """The junction link a vehicle drives at the collision (the internal lane it is on then,
            or soon after: where internal lanes overlap, the later one is less ambiguous) and the
            first step it is on an internal lane of that junction."""
            link = None
            for k in range(t, min(len(points), t + 21), 2):
                lane = road_map.best_lane_at(points[k], headings[k])
                if lane is not None and lane.is_internal and lane.connection is not None:
                    link = lane.connection
                    if k > t:
                        break
            if link is None or link.junction is None:
                return None, None
            for k in range(0, t + 1, 3):
                lane = road_map.best_lane_at(points[k], headings[k])
                if lane is not None and lane.is_internal and lane.junction_id == link.junction.id:
                    return link, k
            return link, t

        near = road_map.lanes_at(traj.xy[t]) + road_map.lanes_at(xy[t])
        if not any(lane.is_internal for lane in near):
            return False                       # not a collision inside a junction
        ego_link, k_ego = link_at(traj.xy, traj.heading)
        other_link, k_other = link_at(xy, heading)
        if ego_link is None or other_link is None:
            return False
        junction = ego_link.junction
        if other_link.junction is not junction or other_link is ego_link:
            return False
        if not junction.must_yield(other_link, ego_link) or junction.must_yield(ego_link, other_link):
            return False
        gap = context.params.give_way.time_gap / self.params.dt
        return k_other >= k_ego - gap

    def _rear_ended_by_follower(self, traj: Trajectory, t: int, xy: np.ndarray, heading: np.ndarray,
                                context: DrivingContext) -> bool:
        """Whether the other vehicle (positions xy (T, 2) and headings over the segment) hits the
        ego from behind at step t as a follower that had room to keep its distance: it was behind
        the ego in its lane when the segment began, or it came into the ego's tracks (where the
        ego had driven before) far enough behind to brake comfortably for it, or it changed
        lanes into the ego's tracks behind the ego while the ego kept to its own lanes (it cut in
        behind; a prediction does not see the ego, but a driver only changes into a gap it can
        keep, and SUMO's lane-change model waits for one). A car the ego cuts in front of
        without that room is the ego's collision; so is one that comes across into the ego
        (side by side, before it is behind the ego in its tracks)."""
        def behind_aligned(k: int) -> bool:
            h = traj.heading[k]
            rel = xy[k] - traj.xy[k]
            along = rel[0] * math.cos(h) + rel[1] * math.sin(h)
            dh = abs((heading[k] - h + math.pi) % (2.0 * math.pi) - math.pi)
            return along < 0.0 and dh < math.pi / 4

        if not behind_aligned(t):
            return False
        road_map = context.road_map
        ego_lane = road_map.best_lane_at(traj.xy[0], traj.heading[0])
        other_lane = road_map.best_lane_at(xy[0], heading[0])
        if ego_lane is not None and other_lane is not None:
            if other_lane is ego_lane:
                if float(ego_lane.local_coordinates(xy[0])[0]) < float(ego_lane.local_coordinates(traj.xy[0])[0]):
                    return True
            else:
                gap = float(np.hypot(*(traj.xy[0] - xy[0])))
                if ego_lane in lane_following_lanes(other_lane, gap + ego_lane.length + other_lane.length):
                    return True
        # Came in behind the ego during the segment: the first step its centre is on the ego's
        # own earlier path, heading the same way, and the gap then against its closing speed.
        from scipy.spatial import cKDTree

        tree = cKDTree(traj.xy[: t + 1])
        dist, j = tree.query(xy[: t + 1], distance_upper_bound=1.0)
        dh = np.abs((heading[: t + 1] - traj.heading[np.minimum(j, t)] + np.pi) % (2 * np.pi) - np.pi)
        steps = np.arange(t + 1)
        tracks = np.isfinite(dist) & (j < steps) & (dh < math.pi / 4)
        if not tracks.any():
            return False
        k = int(np.argmax(tracks))
        gap = float(np.hypot(*(traj.xy[k] - xy[k]))) - traj.dims.length
        if gap > 0.0 and ego_lane is not None and other_lane is not None and other_lane is not ego_lane:
            joined = road_map.best_lane_at(traj.xy[j[k]], traj.heading[j[k]])
            ego_run = float(np.sum(np.hypot(*np.diff(traj.xy[: j[k] + 1], axis=0).T))) if j[k] else 0.0
            other_run = float(np.sum(np.hypot(*np.diff(xy[: k + 1], axis=0).T))) if k else 0.0
            if joined is not None and _follows(ego_lane, joined, ego_run) \
                    and not _follows(other_lane, joined, other_run):
                return True
        dt = self.params.dt
        v_other = float(np.hypot(*(xy[min(k + 1, t)] - xy[k]))) / dt if k < t else 0.0
        closing = max(v_other - float(traj.speed[k]), 0.0)
        return gap >= closing * closing / (2.0 * self.control.idm.comfortable_deceleration) + self.control.idm.min_gap

    def _goal_reward(self, pieces: list[Trajectory]) -> float:
        """Normalised reward of the concatenated pieces, once per sequence of (cached) segments."""
        key = tuple(map(id, pieces))
        hit = self._rewards.get(key)
        if hit is not None and all(a is b for a, b in zip(hit[0], pieces)):
            return hit[1]
        traj = pieces[0]
        for piece in pieces[1:]:
            traj = traj.concat(piece)
        value = reward(traj, self.reward_weights).normalised
        self._rewards[key] = (tuple(pieces), value)
        return value

    def _depth_reward(self, pieces: list[Trajectory], goal: Goal, context: DrivingContext) -> float:
        if self.params.depth_limit_reward != "heuristic":
            return self.params.r_term
        traj = pieces[0]
        for piece in pieces[1:]:
            traj = traj.concat(piece)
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
