"""Behaviours of an observed vehicle read from its history: slowing, speeding up, standing
still, lane changes, entering a junction, a road or a roundabout."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from igp2_sumo.experiments.explanations.wording import (is_roundabout_junction, lane_side, lane_words,
                                                          rounded)


@dataclass(frozen=True)
class BehaviourParams:
    """Thresholds of behaviour detection from an observed history, and of the texts about it."""

    window: float = 5.0               # [s] behaviours are looked for over this much history
    sample_dt: float = 0.2            # [s] lane look-ups along the history at this spacing
    speed_change: float = 1.0         # [m/s] at least this change counts as slowing / speeding up
    relative_change: float = 0.15     # ... and at least this fraction of the higher speed
    standstill_speed: float = 0.3     # [m/s] below this the vehicle stands still
    probability_shift: float = 0.03   # a goal "moved" when its posterior changed by at least this
    near_junction: float = 40.0       # [m] "before the junction" when the lane ends this close
    max_groups: int = 2               # behaviour sentences per vehicle (the most recent groups)
    # A goal is "most likely" only if its posterior exceeds every other's by at least this;
    # goals closer to the top one than this are said to be about equally likely.
    likely_margin: float = 0.1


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
        return {"kind": self.kind, "start": rounded(self.start), "end": rounded(self.end), "text": self.text,
                **{k: rounded(v) if isinstance(v, float) else v for k, v in self.numbers.items()}}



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

    def _speed_change(self, t, v, i, j, sign, now, where) -> list[Behaviour]:
        """The slowing (sign -1) or speeding up (+1) from sample i to j, extended to where it
        levels out, when it is large enough in absolute and relative terms."""
        p = self.params
        while j + 1 < len(v) and sign * v[j + 1] > sign * v[j] + 1e-3:
            j += 1
        change = sign * (v[j] - v[i])
        if not (change >= p.speed_change and change >= p.relative_change * max(v[i], v[j], 1e-6)):
            return []
        ago = now - t[j]
        when = f"over the last {t[j] - t[i]:.1f} s" if ago < 0.5 else f"between t = {t[i]:.1f} and {t[j]:.1f} s"
        kind, verb = ("slowing", "slowed") if sign < 0 else ("speeding_up", "sped up")
        return [Behaviour(kind, float(t[i]), float(t[j]), f"{verb} from {v[i]:.1f} to {v[j]:.1f} m/s {when}{where}",
                          {"from_speed": float(v[i]), "to_speed": float(v[j])})]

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
            out.extend(self._speed_change(t, v, *drop, -1.0, now, where))
        if rise is not None:
            out.extend(self._speed_change(t, v, *rise, 1.0, now, ""))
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
                    return f" on {lane_words(lane, rm)}, {to_go:.0f} m before the exit to {exits[0]}"
                return f" on {lane_words(lane, rm)}"
            return f" on {lane.edge_id}, {to_go:.0f} m before junction {name}"
        return f" on {lane_words(lane, rm)}"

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
                text = (f"changed from the {lane_side(a, rm)} to the {lane_side(b, rm)} lane of the roundabout "
                        f"({a.edge_id})")
            else:
                text = f"changed from the {lane_side(a, rm)} to the {lane_side(b, rm)} lane of {a.edge_id}"
            return Behaviour(kind, ta, tb, text + f" at t = {tb:.1f} s",
                             {"from_lane": a.id, "to_lane": b.id})
        if b.is_internal and not a.is_internal:
            c = b.connection
            to_edge = c.to_lane.edge_id if c is not None else "?"
            if is_roundabout_junction(b.junction_id, rm):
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



__all__ = ["Behaviour", "BehaviourDetector", "BehaviourParams"]
