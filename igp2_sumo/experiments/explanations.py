"""Explanations of every prediction and decision, one record per planning step (paper, IV-C).

For each observed vehicle: its goal distribution, the observed behaviours of the last seconds
(lane changes, slowing, speeding up, standing still, entering a junction, a road or a
roundabout) and which goals they made more or less likely, backed by the recognition numbers
(prior, r_hat, r_bar, r_bar - r_hat, posterior and its change). For the ego: the chosen macro
action, its Q and visits against the alternatives, and the sampled predictions that made it
safe or ruled the others out (MCTS root statistics).

`ExplanationWriter` is a run hook (igp2_sumo.experiments.run_hooks) writing
explanations.jsonl (one JSON object per planning step) and explanations.md into the run
folder. Every number in a text is formatted from the recognition/MCTS values of that step.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

import numpy as np

JSONL_NAME = "explanations.jsonl"
MD_NAME = "explanations.md"


class ExplanationError(Exception):
    """A run folder without readable explanations (message is one line)."""


@dataclass(frozen=True)
class BehaviourParams:
    """Thresholds of behaviour detection from an observed history."""

    window: float = 5.0               # [s] behaviours are looked for over this much history
    sample_dt: float = 0.2            # [s] lane look-ups along the history at this spacing
    speed_change: float = 1.0         # [m/s] at least this change counts as slowing / speeding up
    relative_change: float = 0.15     # ... and at least this fraction of the higher speed
    standstill_speed: float = 0.3     # [m/s] below this the vehicle stands still
    probability_shift: float = 0.03   # a goal "moved" when its posterior changed by at least this
    near_junction: float = 40.0       # [m] "before the junction" when the lane ends this close
    max_groups: int = 2               # behaviour sentences per vehicle (the most recent groups)


@dataclass
class Behaviour:
    """One observed behaviour over [start, end] [s] with its numbers."""

    kind: str          # slowing, speeding_up, standstill, lane_change_left/right, entered_junction,
    #                    entered_roundabout, exiting_roundabout, entered_road
    start: float
    end: float
    text: str
    numbers: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        return {"kind": self.kind, "start": _r(self.start), "end": _r(self.end), "text": self.text,
                **{k: _r(v) if isinstance(v, float) else v for k, v in self.numbers.items()}}


# -- small formatting helpers -----------------------------------------------------------------
def _r(value, digits: int = 6):
    """A float for JSON: rounded, None when not finite."""
    if value is None:
        return None
    value = float(value)
    return round(value, digits) if math.isfinite(value) else None


def _signed(value: float | None, digits: int = 2) -> str:
    if value is None or not math.isfinite(value):
        return "n/a"
    text = f"{value:+.{digits}f}"
    return text.replace("-", "\u2212")


def _num(value: float | None, digits: int = 2) -> str:
    if value is None or not math.isfinite(float(value)):
        return "n/a"
    return f"{float(value):.{digits}f}".replace("-", "\u2212")


def _join(parts: list[str], last: str = "and") -> str:
    parts = [p for p in parts if p]
    if len(parts) <= 1:
        return "".join(parts)
    return ", ".join(parts[:-1]) + f" {last} " + parts[-1]


def _plural(n: int, word: str) -> str:
    return f"{n} {word}" + ("" if n == 1 else "s")


# -- goals in words ----------------------------------------------------------------------------
def goal_action_phrase(goal_name: str, macro_actions: Iterable[str], in_roundabout: bool = False,
                       is_stopping: bool = False, turning: str = "") -> str:
    """How a vehicle would reach a goal, in words, from the names of its plan's macro actions
    (`turning`: the direction of the junction connection it is on now, if any)."""
    if is_stopping or goal_name.startswith("stop@"):
        return f"stop where it stands ({goal_name})"
    exits = [m for m in macro_actions if m.startswith("Exit ")]
    if in_roundabout:
        return f"take the exit to {goal_name}"
    if exits:
        direction = exits[-1].split()[1]
        verb = {"left": "turn left", "partial_left": "turn left", "right": "turn right",
                "partial_right": "turn right", "straight": "go straight", "turnaround": "turn around"}
        return f"{verb.get(direction, 'go')} to {goal_name}"
    if turning in ("left", "right"):
        return f"turn {turning} to {goal_name}"
    return f"continue to {goal_name}"


def _lane_words(lane, road_map) -> str:
    """'the inner lane of the roundabout', 'the right lane of W_in', 'W_in' (one lane)."""
    if lane is None:
        return "no lane"
    if lane.is_internal:
        return f"junction {lane.junction_id}"
    lanes = road_map.edge_lanes(lane.edge_id) if road_map is not None else [lane]
    n = len(lanes)
    if n <= 1:
        return lane.edge_id
    if lane.in_roundabout:
        side = "outer" if lane.index == 0 else ("inner" if lane.index == n - 1 else f"middle ({lane.index})")
        return f"the {side} lane of the roundabout ({lane.edge_id})"
    side = "right" if lane.index == 0 else ("left" if lane.index == n - 1 else f"middle ({lane.index})")
    return f"the {side} lane of {lane.edge_id}"


def _in_roundabout(lane, road_map) -> bool:
    if lane is None:
        return False
    if lane.in_roundabout:
        return True
    if lane.is_internal and road_map is not None:
        return any(lane.junction_id in r.junction_ids for r in road_map.roundabouts) and \
            lane.connection is not None and lane.connection.to_lane.in_roundabout
    return False


def _roundabout_junction(junction_id, road_map) -> bool:
    return road_map is not None and any(junction_id in r.junction_ids for r in road_map.roundabouts)


# -- behaviours --------------------------------------------------------------------------------
class BehaviourDetector:
    """Behaviours of observed vehicles from their histories; lane look-ups are cached per sample."""

    def __init__(self, road_map, params: BehaviourParams = BehaviourParams()):
        self.road_map = road_map
        self.params = params
        self._lanes: dict[str, dict[float, str | None]] = {}

    def _lane_at(self, agent_id: str, t: float, x: float, y: float, heading: float):
        cache = self._lanes.setdefault(agent_id, {})
        key = round(float(t), 3)
        if key not in cache:
            lane = self.road_map.best_lane_at((x, y), heading) if self.road_map is not None else None
            cache[key] = lane.id if lane is not None else None
        lane_id = cache[key]
        return self.road_map.lanes.get(lane_id) if lane_id is not None else None

    def detect(self, agent, now: float) -> list[Behaviour]:
        """Behaviours of `agent` (ObservedAgent) seen over the last `window` seconds, oldest first."""
        traj = agent.history.trajectory()
        if len(traj) == 0:
            return []
        # The history object grows with the run: only what was observed by `now` counts.
        upto = int(np.searchsorted(np.asarray(traj.t, dtype=float), now + 1e-6))
        if upto < len(traj):
            traj = traj._subset(slice(0, upto))
        if len(traj) == 0:
            return []
        t = np.asarray(traj.t, dtype=float)
        v = np.asarray(traj.speed, dtype=float)
        keep = t >= now - self.params.window - 1e-9
        out = self._speed_behaviours(t[keep], v[keep], agent, now, t, v)
        if self.road_map is not None:
            out += self._lane_behaviours(agent, traj, now)
        out.sort(key=lambda b: (b.end, b.start))
        return out

    def _speed_behaviours(self, t, v, agent, now, t_all, v_all) -> list[Behaviour]:
        p = self.params
        out: list[Behaviour] = []
        if len(t) < 2:
            return out
        where = self._where(agent)
        # Plain floats: the same comparisons and texts as with the arrays' numpy scalars, faster.
        t, v, t_all, v_all = t.tolist(), v.tolist(), t_all.tolist(), v_all.tolist()
        # Largest drop v_i - v_j with i < j, and largest rise.
        best_drop, drop = 0.0, None
        best_rise, rise = 0.0, None
        i_max = i_min = 0
        for j in range(1, len(v)):
            if v[j - 1] >= v[i_max]:
                i_max = j - 1
            if v[j - 1] <= v[i_min]:
                i_min = j - 1
            if v[i_max] - v[j] > best_drop:
                best_drop, drop = v[i_max] - v[j], (i_max, j)
            if v[j] - v[i_min] > best_rise:
                best_rise, rise = v[j] - v[i_min], (i_min, j)
        if drop is not None:
            i, j = drop
            # Extend to where the slowing bottoms out.
            while j + 1 < len(v) and v[j + 1] < v[j] - 1e-3:
                j += 1
            change = v[i] - v[j]
            if change >= p.speed_change and change >= p.relative_change * max(v[i], 1e-6):
                ago = now - t[j]
                when = f"over the last {t[j] - t[i]:.1f} s" if ago < 0.5 else \
                    f"between t = {t[i]:.1f} and {t[j]:.1f} s"
                out.append(Behaviour("slowing", float(t[i]), float(t[j]),
                                     f"slowed from {v[i]:.1f} to {v[j]:.1f} m/s {when}{where}",
                                     {"from_speed": float(v[i]), "to_speed": float(v[j])}))
        if rise is not None:
            i, j = rise
            while j + 1 < len(v) and v[j + 1] > v[j] + 1e-3:
                j += 1
            change = v[j] - v[i]
            if change >= p.speed_change and change >= p.relative_change * max(v[j], 1e-6):
                ago = now - t[j]
                when = f"over the last {t[j] - t[i]:.1f} s" if ago < 0.5 else \
                    f"between t = {t[i]:.1f} and {t[j]:.1f} s"
                out.append(Behaviour("speeding_up", float(t[i]), float(t[j]),
                                     f"sped up from {v[i]:.1f} to {v[j]:.1f} m/s {when}",
                                     {"from_speed": float(v[i]), "to_speed": float(v[j])}))
        if v[-1] < p.standstill_speed:
            k = len(v_all) - 1
            while k > 0 and v_all[k - 1] < p.standstill_speed:
                k -= 1
            since = float(t_all[k])
            out.append(Behaviour("standstill", since, float(now),
                                 f"has stood still ({v[-1]:.1f} m/s) for {now - since:.1f} s{where}",
                                 {"speed": float(v[-1]), "duration": float(now - since)}))
        return out

    def _where(self, agent) -> str:
        """' on W_in, 12 m before junction J' and the like (empty when unknown)."""
        rm = self.road_map
        if rm is None or agent.lane_id is None or agent.lane_id not in rm.lanes:
            return ""
        lane = rm.lanes[agent.lane_id]
        if lane.is_internal:
            return f" inside junction {lane.junction_id}"
        s, _ = lane.local_coordinates(agent.state.position)[:2]
        to_go = float(lane.length - float(s))
        connections = lane.outgoing_connections
        if connections and to_go <= self.params.near_junction:
            junction = connections[0].junction
            name = junction.id if junction is not None else "the junction"
            if lane.in_roundabout:
                exits = [c.to_lane.edge_id for c in connections if not c.to_lane.in_roundabout]
                if exits:
                    return f" on {_lane_words(lane, rm)}, {to_go:.0f} m before the exit to {exits[0]}"
                return f" on {_lane_words(lane, rm)}"
            return f" on {lane.edge_id}, {to_go:.0f} m before junction {name}"
        return f" on {_lane_words(lane, rm)}"

    def _lane_behaviours(self, agent, traj, now) -> list[Behaviour]:
        p = self.params
        rm = self.road_map
        t_array = np.asarray(traj.t, dtype=float)
        if len(t_array) == 0:
            return []
        t = t_array.tolist()          # plain floats: the same arithmetic, no numpy scalars per sample
        n = len(t)
        # Samples every sample_dt along the history (plus the newest), with the lane each is on.
        chosen, last = [], -math.inf
        step = p.sample_dt - 1e-9
        for k in range(n):
            if t[k] - last >= step or k == n - 1:
                chosen.append(k)
                last = t[k]
        cache = self._lanes.setdefault(agent.agent_id, {})
        rm_lanes = rm.lanes

        def lane_of(k):
            if k == n - 1 and agent.lane_id in rm_lanes:
                lane = rm_lanes[agent.lane_id]      # the observed lane beats the geometric guess
                cache[round(t[k], 3)] = lane.id
                return lane
            lane_id = cache.get(round(t[k], 3), _MISSING)
            if lane_id is _MISSING:
                return self._lane_at(agent.agent_id, t_array[k], traj.x[k], traj.y[k], traj.heading[k])
            return rm_lanes.get(lane_id) if lane_id is not None else None

        # Only samples in the window can be events; before it, only the last sample on a lane
        # matters (what the first one in the window is compared with).
        first = len(chosen)
        while first > 0 and t[chosen[first - 1]] >= now - p.window - 1e-9:
            first -= 1
        out: list[Behaviour] = []
        previous = None       # (time, lane) of the last sample on a lane
        for j in range(first - 1, -1, -1):
            lane = lane_of(chosen[j])
            if lane is not None:
                previous = (t[chosen[j]], lane)
                break
        for k in chosen[first:]:
            time_k, lane = t[k], lane_of(k)
            if lane is None:
                continue
            if previous is not None and previous[1] is not lane and time_k >= now - p.window - 1e-9:
                event = self._transition(previous[1], lane, previous[0], time_k)
                if event is not None:
                    out.append(event)
            previous = (time_k, lane)
        return out

    def _transition(self, a, b, ta: float, tb: float) -> Behaviour | None:
        rm = self.road_map
        if not a.is_internal and not b.is_internal and a.edge_id == b.edge_id and a.index != b.index:
            kind = "lane_change_left" if b.index > a.index else "lane_change_right"
            if a.in_roundabout:
                text = (f"changed from the {_side(a, rm)} to the {_side(b, rm)} lane of the roundabout "
                        f"({a.edge_id})")
            else:
                text = f"changed from the {_side(a, rm)} to the {_side(b, rm)} lane of {a.edge_id}"
            return Behaviour(kind, ta, tb, text + f" at t = {tb:.1f} s",
                             {"from_lane": a.id, "to_lane": b.id})
        if b.is_internal and not a.is_internal:
            c = b.connection
            to_edge = c.to_lane.edge_id if c is not None else "?"
            if _roundabout_junction(b.junction_id, rm):
                if a.in_roundabout and c is not None and not c.to_lane.in_roundabout:
                    return Behaviour("exiting_roundabout", ta, tb, f"took the exit to {to_edge} at t = {tb:.1f} s",
                                     {"junction": b.junction_id, "to_edge": to_edge})
                if not a.in_roundabout:
                    return Behaviour("entered_roundabout", ta, tb, f"entered the roundabout at t = {tb:.1f} s",
                                     {"junction": b.junction_id, "to_edge": to_edge})
                return None
            direction = c.direction.name.lower().replace("partial_", "") if c is not None else ""
            how = {"left": "to turn left", "right": "to turn right", "straight": "to go straight",
                   "turnaround": "to turn around"}.get(direction, "")
            return Behaviour("entered_junction", ta, tb,
                             f"entered junction {b.junction_id} from {a.edge_id} {how} towards {to_edge} "
                             f"at t = {tb:.1f} s".replace("  ", " "),
                             {"junction": b.junction_id, "from_edge": a.edge_id, "to_edge": to_edge,
                              "direction": direction})
        if not b.is_internal and (a.is_internal or a.edge_id != b.edge_id):
            if b.in_roundabout:
                return None
            return Behaviour("entered_road", ta, tb, f"entered {b.edge_id} at t = {tb:.1f} s", {"edge": b.edge_id})
        return None


_MISSING = object()


def _side(lane, road_map) -> str:
    n = len(road_map.edge_lanes(lane.edge_id))
    if lane.in_roundabout:
        return "outer" if lane.index == 0 else ("inner" if lane.index == n - 1 else f"middle ({lane.index})")
    return "right" if lane.index == 0 else ("left" if lane.index == n - 1 else f"middle ({lane.index})")


# -- goal numbers from a RecognitionResult -----------------------------------------------------
def _best_hypothesis(result, gi: int):
    """The most probable feasible maneuver hypothesis in which goal `gi` is feasible, and its goal entry."""
    best = None
    for m in result.maneuvers:
        if not m.feasible or gi >= len(m.goals):
            continue
        g = m.goals[gi]
        if not g.feasible:
            continue
        if best is None or m.probability > best[0].probability:
            best = (m, g)
    return best


def goal_numbers(result, weights=None) -> list[dict]:
    """Per goal: prior (normalised), r_hat, r_bar, r_bar - r_hat, posterior, the plan and predictions."""
    priors = []
    for gi in range(len(result.goals)):
        w = None
        for m in result.maneuvers:
            if gi < len(m.goals):
                w = m.goals[gi].prior
                break
        priors.append(1.0 if w is None else float(w))
    total_prior = sum(priors) or 1.0
    rows = []
    for gi, goal in enumerate(result.goals):
        best = _best_hypothesis(result, gi)
        entry = {"goal": goal.name, "x": _r(goal.point[0], 3), "y": _r(goal.point[1], 3),
                 "is_stopping": bool(goal.is_stopping), "prior": _r(priors[gi] / total_prior),
                 "prior_weight": _r(priors[gi]), "posterior": _r(result.probabilities[gi]),
                 "feasible": bool(result.feasible_goals[gi]) if gi < len(result.feasible_goals) else False}
        any_g = next((m.goals[gi] for m in result.maneuvers if gi < len(m.goals)), None)
        if best is not None:
            m, g = best
            entry.update({"maneuver": m.maneuver.value, "maneuver_probability": _r(m.probability),
                          "r_hat": _r(g.r_hat), "r_bar": _r(g.r_bar), "r_bar_minus_r_hat": _r(g.log_likelihood),
                          "likelihood": _r(g.likelihood), "r_hat_plan": list(g.r_hat_plan),
                          "element_differences": _element_differences(g, weights),
                          "predictions": [{"macro_actions": list(k.macro_actions), "probability": _r(k.probability),
                                           "reward": _r(k.reward)} for k in g.predictions]})
        else:
            entry.update({"maneuver": None, "r_hat": _r(any_g.r_hat) if any_g else None, "r_bar": None,
                          "r_bar_minus_r_hat": None, "likelihood": 0.0,
                          "r_hat_plan": list(any_g.r_hat_plan) if any_g else [], "predictions": [],
                          "element_differences": {},
                          "reason": next((m.goals[gi].reason for m in result.maneuvers
                                          if gi < len(m.goals) and m.goals[gi].reason), "infeasible")})
        entry["trajectories"] = _top_trajectories(result, gi)
        entry["per_maneuver"] = [{"maneuver": m.maneuver.value, "probability": _r(m.probability),
                                  "feasible": bool(m.goals[gi].feasible),
                                  "r_bar_minus_r_hat": _r(m.goals[gi].log_likelihood)
                                  if m.goals[gi].feasible else None,
                                  "posterior": _r(m.goals[gi].posterior)}
                                 for m in result.maneuvers if gi < len(m.goals)]
        rows.append(entry)
    return rows


def _top_trajectories(result, gi: int, n: int = 2, spacing: float = 0.5) -> list[dict]:
    """The n most probable predicted trajectories to goal gi over all maneuver hypotheses: joint
    weight p(maneuver) p(goal | maneuver) p(trajectory | goal, maneuver), macro actions and the path [m]
    every `spacing` seconds (what a replay draws)."""
    out = []
    for weight, k in result.top_predictions(gi, n):
        t = np.asarray(k.trajectory.t, dtype=float)
        last = len(t) - 1
        # The sample indices, clipped to the last one, sorted and without repeats, then the last.
        idx, previous = [], -1
        for i in np.searchsorted(t, np.arange(t[0], t[-1], spacing)).tolist():
            i = last if i > last else i
            if i != previous:
                idx.append(i)
                previous = i
        if previous != last:
            idx.append(last)
        m = len(idx)
        both = _round2(np.concatenate((np.asarray(k.trajectory.x, dtype=float)[idx],
                                       np.asarray(k.trajectory.y, dtype=float)[idx])))
        out.append({"weight": _r(weight), "macro_actions": list(k.macro_actions),
                    "xy": [[x, y] for x, y in zip(both[:m], both[m:])]})
    return out


def _round2(values: np.ndarray) -> list[float]:
    """[round(float(v), 2) for v in values], vectorised. rint(100 v) / 100 is Python's round except
    where 100 v, rounded to a double, lies at a half (Python rounds the exact v) or is not finite;
    those few take Python's round. The division gives the double nearest k / 100, as round does."""
    scaled = values * 100.0
    out = (np.rint(scaled) / 100.0).tolist()
    frac = scaled - np.floor(scaled)
    doubtful = ~(np.abs(frac - 0.5) > 1e-6) | ~(np.abs(scaled) < 1e12)
    if doubtful.any():
        plain = values.tolist()
        for i in np.flatnonzero(doubtful).tolist():
            out[i] = round(plain[i], 2)
    return out


def _element_differences(g, weights) -> dict:
    """Per reward element: w (r_bar element - r_hat element) [s-equivalent], > 0 means r_bar pays more."""
    out = {}
    for name, value in (g.r_bar_elements or {}).items():
        base = (g.r_hat_elements or {}).get(name)
        if base is None:
            continue
        w = float(getattr(weights, name, 1.0)) if weights is not None else 1.0
        out[name] = _r(w * (float(value) - float(base)))
    return out


_ELEMENT_WORDS = {"time": "time", "jerk_lon": "longitudinal jerk", "jerk_lat": "lateral jerk",
                  "curvature": "curvature", "safety": "headway"}


# -- the per-step explanation ------------------------------------------------------------------
class Explainer:
    """Builds one explanation record per planning step; remembers earlier steps for the changes."""

    def __init__(self, road_map=None, reward_weights=None, params: BehaviourParams = BehaviourParams()):
        self.road_map = road_map
        self.weights = reward_weights
        self.params = params
        self.detector = BehaviourDetector(road_map, params)
        # agent id -> [(time, {goal: {"posterior":..., "llr":...}})]
        self.past: dict[str, list[tuple[float, dict]]] = {}

    # -- vehicles ------------------------------------------------------------------------------
    def vehicle(self, agent_id: str, result, agent, now: float) -> dict:
        """The record of one observed vehicle (result: RecognitionResult or None; agent: ObservedAgent)."""
        behaviours = self.detector.detect(agent, now) if agent is not None else []
        lane = self.road_map.lanes.get(agent.lane_id) if (agent is not None and self.road_map is not None
                                                          and agent.lane_id) else None
        record: dict[str, Any] = {"lane": agent.lane_id if agent is not None else None,
                                  "speed": _r(agent.state.speed, 3) if agent is not None else None,
                                  "x": _r(agent.state.x, 3) if agent is not None else None,
                                  "y": _r(agent.state.y, 3) if agent is not None else None,
                                  "behaviours": [b.to_json() for b in behaviours]}
        if result is None:
            record.update({"feasible": None, "goals": [], "text": self._no_recognition(agent_id, behaviours)})
            return record
        goals = goal_numbers(result, self.weights)
        history = self.past.setdefault(agent_id, [])
        previous = history[-1] if history else None
        for g in goals:
            before = previous[1].get(g["goal"]) if previous else None
            g["previous_posterior"] = before["posterior"] if before else None
            g["change"] = _r(g["posterior"] - before["posterior"]) if before and g["posterior"] is not None else None
        record["feasible"] = bool(result.feasible)
        record["maneuvers"] = [{"maneuver": m.maneuver.value, "detector_probability": _r(m.detector_probability),
                                "probability": _r(m.probability), "feasible": bool(m.feasible)}
                               for m in result.maneuvers]
        record["goals"] = goals
        record["previous_time"] = _r(previous[0]) if previous else None
        gone = [name for name in (previous[1] if previous else {}) if name not in {g["goal"] for g in goals}]
        record["goals_dropped"] = gone
        record["goals_added"] = [g["goal"] for g in goals if previous and g["goal"] not in previous[1]]
        if result.feasible and goals:
            best = max(goals, key=lambda g: g["posterior"] or 0.0)
            record["most_probable"] = best["goal"]
            record["most_probable_probability"] = best["posterior"]
        record["text"] = self._vehicle_text(agent_id, result, goals, behaviours, lane, previous, history, now,
                                            record)
        history.append((now, {g["goal"]: {"posterior": g["posterior"], "llr": g["r_bar_minus_r_hat"]}
                              for g in goals}))
        return record

    def _no_recognition(self, agent_id, behaviours) -> str:
        seen = _join([b.text for b in behaviours])
        return f"{agent_id}: no goal recognition at this step" + (f"; it {seen}." if seen else ".")

    def _phrase(self, g: dict, lane) -> str:
        plan = g.get("r_hat_plan", [])
        if g.get("predictions"):
            plan = max(g["predictions"], key=lambda k: k["probability"] or 0.0)["macro_actions"]
        turning = ""
        if lane is not None and lane.is_internal and lane.connection is not None:
            turning = lane.connection.direction.name.lower().replace("partial_", "")
            if self.road_map is not None and lane.connection.to_lane.edge_id != g["goal"] and \
                    not g["goal"].startswith(lane.connection.to_lane.edge_id):
                turning = ""
        return goal_action_phrase(g["goal"], plan, _in_roundabout(lane, self.road_map), g.get("is_stopping", False),
                                  turning)

    def _baseline(self, history, start: float):
        """The last stored step before `start` [s], else the first stored one, else None (the prior)."""
        before = [h for h in history if h[0] <= start - 1e-6]
        if before:
            return before[-1]
        return history[0] if history else None

    def _vehicle_text(self, vid, result, goals, behaviours, lane, previous, history, now, record) -> str:
        if not result.feasible:
            return f"{vid}: {result.message or 'no feasible goal'}."
        feasible = [g for g in goals if g["feasible"]]
        best = max(goals, key=lambda g: g["posterior"] or 0.0)
        sentences = []
        head = f"{vid} will most likely {self._phrase(best, lane)} (p = {_num(best['posterior'])}"
        if best.get("previous_posterior") is not None:
            head += f", {_num(best['previous_posterior'])} at t = {previous[0]:.1f} s"
        head += ")"
        others = [g for g in sorted(feasible, key=lambda g: -(g["posterior"] or 0.0)) if g is not best]
        if others:
            head += "; " + _join([f"{g['goal']} p = {_num(g['posterior'])}" for g in others[:3]])
        sentences.append(head + ".")
        # Behaviours, grouped by the planning step they are compared against.
        groups: dict = {}
        # Narrate what happened since the previous planning step (or is still going on).
        recent = [b for b in behaviours if previous is None or b.end >= previous[0] - 1e-6]
        for b in recent:
            base = self._baseline(history, b.start)
            key = base[0] if base is not None else None
            groups.setdefault(key, (base, []))[1].append(b)
        ordered = sorted(groups.items(), key=lambda kv: (kv[0] is not None, kv[0] or 0.0))
        for key, (base, items) in ordered[-self.params.max_groups:]:
            sentences.append(self._behaviour_sentence(vid, items, base, goals, lane))
        if not recent and previous is not None:
            shifted = []
            for g in feasible:
                before = previous[1].get(g["goal"])
                if before and before["posterior"] is not None and abs(g["posterior"] - before["posterior"]) >= 0.1:
                    shifted.append(f"{g['goal']} p {_num(before['posterior'])} \u2192 {_num(g['posterior'])} "
                                   f"(r\u0304 \u2212 r\u0302 {_signed(before['llr'])} \u2192 "
                                   f"{_signed(g['r_bar_minus_r_hat'])})")
            if shifted:
                sentences.append(f"With no new behaviour since t = {previous[0]:.1f} s, its continuing motion "
                                 f"re-scored the goals: {'; '.join(shifted)}.")
        else:
            shifted = []
        if not recent and not shifted:
            if feasible:
                llrs = [g["r_bar_minus_r_hat"] for g in feasible if g["r_bar_minus_r_hat"] is not None]
                speed = record.get("speed")
                kept = f"kept its lane at {_num(speed, 1)} m/s" if speed is not None else "behaved steadily"
                if len(feasible) == 1:
                    sentences.append(f"It {kept}; {feasible[0]['goal']} is its only possible goal.")
                elif llrs and max(llrs) - min(llrs) < 0.5:
                    sentences.append(f"It {kept}, which fits every goal about equally "
                                     f"(r\u0304 \u2212 r\u0302 between {_signed(min(llrs))} and {_signed(max(llrs))}).")
                else:
                    since = f"since t = {previous[0]:.1f} s" if previous else \
                        f"in the last {self.params.window:.0f} s"
                    sentences.append(f"It {kept}, with no new behaviour {since}.")
        # The numbers behind the distribution.
        numbers = [f"{g['goal']} {_signed(g['r_bar_minus_r_hat'])}" for g in
                   sorted(feasible, key=lambda g: -(g["r_bar_minus_r_hat"] or -math.inf))]
        if numbers:
            priors = {round(g["prior"], 2) for g in goals}
            prior_text = (f"uniform prior {_num(goals[0]['prior'])}" if len(priors) == 1 else
                          "priors " + ", ".join(f"{g['goal']} {_num(g['prior'])}" for g in goals))
            sentences.append(f"r\u0304 \u2212 r\u0302: {', '.join(numbers)} ({prior_text}).")
        if record.get("goals_added"):
            added = record["goals_added"]
            why = " as it stands still" if any(name.startswith("stop@") for name in added) else ""
            sentences.append(f"New goal{'s' if len(added) > 1 else ''} {_join(added)}{why}.")
        if record.get("goals_dropped"):
            where = f" from {_lane_words(lane, self.road_map)}" if lane is not None else ""
            sentences.append(f"{_join(record['goals_dropped'])} "
                             f"{'is' if len(record['goals_dropped']) == 1 else 'are'} no longer possible{where}.")
        infeasible = [g for g in goals if not g["feasible"]]
        if infeasible:
            sentences.append("Ruled out: " + "; ".join(f"{g['goal']} ({g.get('reason', 'infeasible')})"
                                                       for g in infeasible) + ".")
        return " ".join(sentences)

    def _behaviour_sentence(self, vid, items, base, goals, lane) -> str:
        what = _join([b.text for b in items])
        if base is not None:
            since = f"since t = {base[0]:.1f} s"
            before = base[1]
        else:
            since = "against the prior, since it was first seen"
            before = {}
        moves = []
        stops = any(b.kind in ("standstill", "slowing") for b in items)
        for g in goals:
            if g["posterior"] is None:
                continue
            b = before.get(g["goal"]) if base is not None else None
            if base is not None and b is None:
                if stops and g.get("is_stopping") and g["posterior"] >= self.params.probability_shift:
                    moves.append((g["posterior"], g, None, None))    # a stopping goal added since
                continue          # otherwise the goal did not exist then: this behaviour did not move it
            p0 = b["posterior"] if b is not None else g["prior"]
            l0 = (b["llr"] if b is not None else 0.0)
            if p0 is None:
                continue
            moves.append((g["posterior"] - p0, g, p0, l0))
        up = [m for m in moves if m[0] >= self.params.probability_shift]
        down = [m for m in moves if m[0] <= -self.params.probability_shift]
        if not up and not down:
            return f"It {what}; that did not move its goal distribution ({since})."
        parts = []
        down.sort(key=lambda m: m[0])
        up.sort(key=lambda m: -m[0])
        irrational = [m for m in down[:3] if m[1]["r_bar_minus_r_hat"] is not None
                      and m[1]["r_bar_minus_r_hat"] < -0.5 and m[1]["r_bar_minus_r_hat"] < m[3] - 0.3]
        unlikely = [m for m in down[:3] if m not in irrational]
        if irrational:
            parts.append(f"which would be irrational if it were to {self._phrases(irrational, lane)} "
                         f"({self._moves_text(irrational, True)})")
        if unlikely:
            parts.append(f"{'and ' if irrational else 'which '}made {_join([m[1]['goal'] for m in unlikely])} "
                         f"less likely "
                         f"({self._moves_text(unlikely, True)})")
        if up:
            parts.append(f"{'but ' if down else 'which '}fits {self._phrases(up[:2], lane)} "
                         f"({self._moves_text(up[:2], False)})")
        return f"It {what}, {', '.join(parts)} ({since})."

    def _phrases(self, moves, lane) -> str:
        """'take the exit to E_out or W_out': the goals' phrases with a shared verb said once."""
        phrases = [self._phrase(m[1], lane) for m in moves]
        heads = {p.rsplit(" ", 1)[0] for p in phrases}
        if len(heads) == 1 and len(phrases) > 1 and all(p.endswith(m[1]["goal"]) for p, m in zip(phrases, moves)):
            return f"{heads.pop()} " + _join([m[1]["goal"] for m in moves], "or")
        return _join(phrases, "or")

    def _moves_text(self, moves, falling: bool) -> str:
        out = []
        for _, g, p0, l0 in moves:
            if p0 is None:
                out.append(f"{g['goal']}: new, p = {_num(g['posterior'])}, r\u0304 \u2212 r\u0302 "
                           f"{_signed(g['r_bar_minus_r_hat'])}")
                continue
            text = f"{g['goal']}: p {_num(p0)} \u2192 {_num(g['posterior'])}"
            if g["r_bar_minus_r_hat"] is not None:
                text += f", r\u0304 \u2212 r\u0302 {_signed(l0)} \u2192 {_signed(g['r_bar_minus_r_hat'])}"
                if falling:
                    text += self._element_reason(g)
            out.append(text)
        return "; ".join(out)

    def _element_reason(self, g: dict) -> str:
        diffs = {k: v for k, v in (g.get("element_differences") or {}).items() if v is not None}
        if not diffs:
            return ""
        name, value = max(diffs.items(), key=lambda kv: kv[1])
        if value <= 0.05:
            return ""
        unit = " s" if name in ("time", "safety") else ""
        return f", mostly {_ELEMENT_WORDS.get(name, name)} +{value:.2f}{unit}"

    # -- the ego -------------------------------------------------------------------------------
    def ego(self, report, tree=None) -> dict:
        """The ego's decision: chosen macro action, its statistics against the alternatives, and why."""
        root = list((report.details or {}).get("root") or [])
        chosen = report.chosen_macro_action or ""
        plan = list((report.details or {}).get("plan") or [])
        collisions_by = _collisions_in_subtrees(tree, root)
        total = sum(int(r.get("visits", 0)) for r in root)
        rows = []
        for r in root:
            name = r["action"]
            rows.append({"action": name, "q": _r(r.get("q")), "visits": int(r.get("visits", 0)),
                         "collisions": int(r.get("collisions", 0)), "depth_limits": int(r.get("depth_limits", 0)),
                         "goals_reached": int(r.get("goals_reached", 0)),
                         "colliding_with": collisions_by.get(name, dict(r.get("colliding_with") or {})),
                         "sampled_goals": dict(r.get("sampled_goals") or {})})
        mine = next((r for r in rows if r["action"] == chosen), None)
        alternatives = sorted([r for r in rows if r is not mine], key=lambda r: -(r["q"] if r["q"] is not None else -9))
        for alt in alternatives:
            alt["text"] = self._alternative_text(alt, mine)
        record = {"chosen": chosen, "plan": plan, "simulations": total,
                  "q": mine["q"] if mine else None, "visits": mine["visits"] if mine else 0,
                  "collisions": mine["collisions"] if mine else 0,
                  "goals_reached": mine["goals_reached"] if mine else 0,
                  "depth_limits": mine["depth_limits"] if mine else 0,
                  "colliding_with": mine["colliding_with"] if mine else {},
                  "sampled_goals": mine["sampled_goals"] if mine else {},
                  "alternatives": alternatives,
                  "planning_time": _r(report.planning_time, 4)}
        record["text"] = self._ego_text(chosen, mine, alternatives, plan, total)
        return record

    def _ego_text(self, chosen, mine, alternatives, plan, total) -> str:
        if not chosen:
            return "Ego: no macro action was chosen (nothing applicable); it brakes."
        if mine is None:
            return f"Ego chose {chosen} (no search statistics at this step)."
        s = [f"Ego chose {chosen} (Q = {_num(mine['q'], 3)}, {mine['visits']} of {total} simulations: "
             f"{mine['goals_reached']} reached the goal, {mine['collisions']} collided, "
             f"{mine['depth_limits']} hit the depth limit)."]
        if len(plan) > 1:
            s.append("Plan: " + " \u2192 ".join(plan) + ".")
        # Which predictions made it possible.
        per_vehicle = _sampled_by_vehicle(mine["sampled_goals"])
        safe, risky = [], []
        for vid, counts in per_vehicle.items():
            hits = int(mine["colliding_with"].get(vid, 0))
            ranked = sorted(counts.items(), key=lambda kv: -kv[1])
            goals_text = _join([f"{n} where {vid} went to {g}" for g, n in ranked[:3]])
            if hits == 0:
                safe.append(f"in the {goals_text}, the ego never collided with {vid}")
            else:
                risky.append(f"it collided with {vid} in {hits} of {mine['visits']} simulations "
                             f"({vid} was sampled to go to {ranked[0][0]} in {ranked[0][1]} of the {mine['visits']})")
        unattributed = mine["collisions"] - sum(int(v) for v in mine["colliding_with"].values())
        if safe:
            verb = "is safe under the predictions" if not risky and mine["collisions"] == 0 else "was judged by"
            if verb == "was judged by":
                s.append(f"Under the predictions: {'; '.join(safe)}.")
            else:
                s.append(f"Taking {chosen} now {verb}: {'; '.join(safe)}.")
        if risky:
            s.append("Still, " + "; ".join(risky) + ".")
        if unattributed > 0:
            s.append(f"{_plural(unattributed, 'collision')} later in the plan (vehicle not recorded).")
        if not alternatives:
            s.append(f"{chosen} was the only applicable macro action.")
        else:
            s.append(" ".join(a["text"] for a in alternatives))
        return " ".join(s)

    def _alternative_text(self, alt, mine) -> str:
        name = alt["action"]
        if alt["visits"] == 0:
            return f"{name} was not tried."
        q_mine = mine["q"] if mine else None
        compare = f"Q = {_num(alt['q'], 3)} vs {_num(q_mine, 3)}" if q_mine is not None else f"Q = {_num(alt['q'], 3)}"
        if alt["collisions"] > 0:
            parts = []
            per_vehicle = _sampled_by_vehicle(alt["sampled_goals"])
            for vid, hits in sorted(alt["colliding_with"].items(), key=lambda kv: -kv[1]):
                ranked = sorted(per_vehicle.get(vid, {}).items(), key=lambda kv: -kv[1])
                sampled = (f" ({vid} was sampled to go to {ranked[0][0]} in {ranked[0][1]} of the {alt['visits']})"
                           if ranked else "")
                parts.append(f"{hits} of {alt['visits']} simulations collided with {vid}{sampled}")
            attributed = sum(alt["colliding_with"].values())
            if alt["collisions"] > attributed:
                rest = alt["collisions"] - attributed
                parts.append(f"{rest} more collided later in the plan" if attributed else
                             f"{rest} of {alt['visits']} simulations collided later in the plan")
            verdict = "was ruled out" if alt["collisions"] * 2 >= alt["visits"] else "was riskier"
            return f"{name} {verdict}: {_join(parts)} ({compare})."
        if alt["goals_reached"] == 0:
            return (f"{name} never reached the goal within the search depth "
                    f"({alt['depth_limits']} of {alt['visits']} simulations hit the limit; {compare}).")
        if q_mine is not None and alt["q"] is not None and abs(alt["q"] - q_mine) < 1e-9:
            return f"{name} tied ({compare}); the chosen action ends closer to the goal."
        if alt["depth_limits"] > 0:
            return (f"{name} reached the goal in {alt['goals_reached']} of {alt['visits']} simulations and hit "
                    f"the depth limit in {alt['depth_limits']} ({compare}).")
        return (f"{name} reached the goal in all {alt['visits']} simulations, but more slowly or less smoothly "
                f"({compare}).")

    # -- one planning step ---------------------------------------------------------------------
    def step(self, now: float, frame, report, tree=None) -> dict:
        """The full record of one planning step."""
        recognition = dict((report.details or {}).get("recognition") or {})
        others = dict(getattr(frame, "others", {}) or {}) if frame is not None else {}
        vehicles = {}
        ids = list(dict.fromkeys([*recognition.keys(), *(report.goal_beliefs or {}).keys()]))
        for vid in ids:
            vehicles[str(vid)] = self.vehicle(str(vid), recognition.get(vid), others.get(vid), now)
        ego = self.ego(report, tree)
        text = "\n".join([*(v["text"] for v in vehicles.values()), ego["text"]])
        return {"time": _r(now, 3), "vehicles": vehicles, "ego": ego, "text": text}


def _sampled_by_vehicle(sampled: dict) -> dict[str, dict[str, int]]:
    out: dict[str, dict[str, int]] = {}
    for key, n in sampled.items():
        vid, _, goal = str(key).partition(":")
        out.setdefault(vid, {})[goal] = out.setdefault(vid, {}).get(goal, 0) + int(n)
    return out


def _collisions_in_subtrees(tree, root_rows) -> dict[str, dict[str, int]]:
    """Per root action name: collisions per vehicle anywhere below it in the MCTS tree (the root
    summary only records the vehicle for collisions during the root action itself)."""
    if tree is None or getattr(tree, "stats", None) is None:
        return {}
    visits = {r["action"]: int(r.get("visits", 0)) for r in root_rows}
    if {s.action.name: s.visits for s in tree.stats.values()} != visits:
        return {}          # not the tree of this report

    def collect(node, into):
        for stats in node.stats.values():
            for vid, n in stats.colliding_with.items():
                into[vid] = into.get(vid, 0) + int(n)
            child = node.children.get(stats.action.key)
            if child is not None:
                collect(child, into)

    out = {}
    for stats in tree.stats.values():
        counts = {vid: int(n) for vid, n in stats.colliding_with.items()}
        child = tree.children.get(stats.action.key)
        if child is not None:
            collect(child, counts)
        out[stats.action.name] = counts
    return out


# -- markdown ----------------------------------------------------------------------------------
def render_markdown(record: dict) -> str:
    """One planning step as a markdown section (text, then the numbers as tables)."""
    lines = [f"## t = {record['time']:.1f} s", ""]
    for vid, v in record.get("vehicles", {}).items():
        lines += [f"### {vid}", "", v.get("text", ""), ""]
        goals = v.get("goals") or []
        if goals:
            lines += ["| goal | prior | r\u0302 | r\u0304 | r\u0304 \u2212 r\u0302 | posterior | change |",
                      "|---|---|---|---|---|---|---|"]
            for g in goals:
                lines.append(f"| {g['goal']} | {_num(g['prior'])} | {_num(g['r_hat'])} | {_num(g['r_bar'])} | "
                             f"{_signed(g['r_bar_minus_r_hat'])} | {_num(g['posterior'], 3)} | "
                             f"{_signed(g.get('change'), 3) if g.get('change') is not None else ''} |")
            lines.append("")
    ego = record.get("ego") or {}
    lines += ["### Ego", "", ego.get("text", ""), ""]
    rows = [r for r in [ego if ego.get("chosen") else None, *(ego.get("alternatives") or [])] if r]
    if rows:
        lines += ["| macro action | Q | visits | reached | collisions | depth limit |", "|---|---|---|---|---|---|"]
        for r in rows:
            name = r.get("action") or f"**{r.get('chosen')}** (chosen)"
            lines.append(f"| {name} | {_num(r.get('q'), 3)} | {r.get('visits', 0)} | {r.get('goals_reached', 0)} | "
                         f"{r.get('collisions', 0)} | {r.get('depth_limits', 0)} |")
        lines.append("")
    return "\n".join(lines)


def render_text(record: dict) -> str:
    """One planning step as plain text for the terminal."""
    lines = [f"t = {record['time']:.1f} s"]
    for vid, v in record.get("vehicles", {}).items():
        lines.append(f"  {v.get('text', '')}")
    lines.append(f"  {record.get('ego', {}).get('text', '')}")
    return "\n".join(lines)


# -- the run hook ------------------------------------------------------------------------------
# json.dumps(record, allow_nan=False) without the check for circular references (a record is a tree).
_ENCODER = json.JSONEncoder(allow_nan=False, check_circular=False)


class ExplanationWriter:
    """Run hook: writes explanations.jsonl and explanations.md into the run folder, step by step."""

    def __init__(self, out_dir):
        self.out_dir = Path(out_dir)
        self.explainer: Explainer | None = None
        self.agent = None
        self.records = 0
        self._started = False

    def on_start(self, context) -> None:
        params = getattr(context.params, "planner", None)
        recognition = getattr(params, "recognition", None) if params is not None else None
        weights = getattr(recognition, "reward", None)
        if weights is None:
            from igp2_sumo.core.reward import RewardWeights
            weights = RewardWeights()
        self.explainer = Explainer(context.road_map, weights)
        self.agent = context.agent
        self._open(context)

    def _open(self, context=None) -> None:
        self.out_dir.mkdir(parents=True, exist_ok=True)
        (self.out_dir / JSONL_NAME).write_text("")
        title = "# Explanations"
        if context is not None:
            title += f": {Path(context.config).name}, planner {context.planner}, seed {context.seed}"
        (self.out_dir / MD_NAME).write_text(title + "\n\n")
        self._started = True

    def on_plan(self, now: float, frame, report) -> None:
        if self.explainer is None:
            self.explainer = Explainer(None)
        if not self._started:
            self._open()
        result = getattr(self.agent, "last_result", None)
        tree = getattr(result, "root", None)
        record = self.explainer.step(now, frame, report, tree)
        with open(self.out_dir / JSONL_NAME, "a") as handle:
            handle.write(_ENCODER.encode(record) + "\n")
        with open(self.out_dir / MD_NAME, "a") as handle:
            handle.write(render_markdown(record) + "\n")
        self.records += 1


# -- reading them back -------------------------------------------------------------------------
def load_explanations(run_dir) -> list[dict]:
    """The records of a run folder's explanations.jsonl; ExplanationError (one line) when missing/invalid."""
    run = Path(run_dir)
    if not run.exists():
        raise ExplanationError(f"{run}: run folder not found")
    if not run.is_dir():
        raise ExplanationError(f"{run}: not a run folder")
    path = run / JSONL_NAME
    if not path.exists():
        raise ExplanationError(f"{run}: no {JSONL_NAME} (not a run folder, or the run was made with --no-explanations)")
    records = []
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as exc:
            raise ExplanationError(f"{path}:{n}: not valid JSON ({exc.msg})") from None
        if not isinstance(record, dict) or "time" not in record:
            raise ExplanationError(f"{path}:{n}: not an explanation record")
        records.append(record)
    if not records:
        raise ExplanationError(f"{path}: no planning steps recorded")
    return records


def nearest_record(records: list[dict], time_s: float) -> dict:
    """The record whose time is nearest `time_s` [s] (the earlier one on a tie)."""
    return min(records, key=lambda r: (abs(float(r["time"]) - time_s), float(r["time"])))


__all__ = ["Behaviour", "BehaviourDetector", "BehaviourParams", "ExplanationError", "ExplanationWriter", "Explainer",
           "goal_action_phrase", "goal_numbers", "load_explanations", "nearest_record", "render_markdown",
           "render_text"]
