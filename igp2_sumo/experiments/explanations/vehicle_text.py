"""What an observed vehicle's explanation says: its likely goals, its behaviours and how they
moved the goal distribution, and the numbers behind it (paper, IV-C)."""

from __future__ import annotations

import math

from igp2_sumo.experiments.explanations.behaviours import BehaviourParams
from igp2_sumo.experiments.explanations.records import ELEMENT_WORDS
from igp2_sumo.experiments.explanations.wording import (goal_action_phrase, in_roundabout, join_words, lane_words,
                                                          number, signed)


#: r_bar - r_hat above this counts as positive in the texts.
POSITIVE_LLR = 0.005
POSITIVE_LLR_TEXT = ("A positive r\u0304 \u2212 r\u0302 means the motion seen so far beat the best plan "
                     "the search found from where the vehicle was first seen: r\u0302 comes from a bounded "
                     "search and smoothing, so it is not the exact optimum.")


class VehicleNarrator:
    """Sentences about one observed vehicle from its record and the earlier steps' posteriors."""

    def __init__(self, road_map=None, params: BehaviourParams = BehaviourParams()):
        self.road_map = road_map
        self.params = params
        self._told_positive: set[str] = set()

    def no_recognition(self, agent_id, behaviours) -> str:
        seen = join_words([b.text for b in behaviours])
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
        return goal_action_phrase(g["goal"], plan, in_roundabout(lane, self.road_map), g.get("is_stopping", False),
                                  turning)

    def belief(self, vid, goals, lane, previous, others: bool = True) -> str:
        """'V1 will most likely turn left to N_out (p = 0.71, 0.33 at t = 2.0 s); E_out p = 0.29',
        or, when the top goals lie within `likely_margin` of each other, that they are about equally
        likely (no trailing full stop; `others`: list the less likely goals too)."""
        ranked = sorted([g for g in goals if g["feasible"] and g["posterior"] is not None] or goals,
                        key=lambda g: -(g["posterior"] or 0.0))
        top = ranked[0]["posterior"] or 0.0
        close = [g for g in ranked if top - (g["posterior"] or 0.0) < self.params.likely_margin]

        def was(g):
            if g.get("previous_posterior") is None:
                return ""
            return f", {number(g['previous_posterior'])} at t = {previous[0]:.1f} s"

        if len(close) == 1:
            best = close[0]
            head = f"{vid} will most likely {self._phrase(best, lane)} (p = {number(best['posterior'])}{was(best)})"
        else:
            before = sorted((b["posterior"] for b in (previous[1] if previous else {}).values()
                             if b["posterior"] is not None), reverse=True)
            still = "still " if len(before) > 1 and before[0] - before[1] < self.params.likely_margin else ""
            options = join_words([f"{self._phrase(g, lane)} (p = {number(g['posterior'])}{was(g)})" for g in close],
                                 "or")
            head = (f"{vid}'s goals are {still}about equally likely (within {number(self.params.likely_margin)}): "
                    f"it may {options}")
        rest = [g for g in ranked if g not in close]
        if rest and others:
            head += "; " + ("less likely " if len(close) > 1 else "") + \
                join_words([f"{g['goal']} p = {number(g['posterior'])}" for g in rest])
        return head

    def changed(self, goals, previous, record) -> bool:
        """Whether the vehicle's goal distribution changed since the previous step (or it is new)."""
        if previous is None or record.get("goals_added") or record.get("goals_dropped"):
            return True
        return any(g.get("change") is not None and abs(g["change"]) >= self.params.probability_shift for g in goals)

    def summary(self, vid, result, goals, behaviours, lane, previous, record) -> str:
        """One short sentence for the step's summary: the belief, how the top goal's probability
        moved, and the latest behaviour behind it."""
        if not result.feasible:
            return f"{vid}: {result.message or 'no feasible goal'}."
        ranked = sorted([g for g in goals if g["feasible"] and g["posterior"] is not None] or goals,
                        key=lambda g: -(g["posterior"] or 0.0))
        top = ranked[0]["posterior"] or 0.0
        close = [g for g in ranked if top - (g["posterior"] or 0.0) < self.params.likely_margin]
        if len(close) == 1:
            best = close[0]
            moved = f"{number(best['previous_posterior'])} \u2192 " if best.get("previous_posterior") is not None else ""
            head = f"{vid} will most likely {self._phrase(best, lane)} (p {moved}{number(best['posterior'])})"
        else:
            names = join_words([g["goal"] for g in close])
            head = f"{vid}: {names} about equally likely (p = {', '.join(number(g['posterior']) for g in close)})"
        recent = [b for b in behaviours if previous is None or b.end >= previous[0] - 1e-6]
        if previous is None:
            return head + ", first seen."
        return f"{head}, after it {recent[-1].text}." if recent else head + "."

    def _baseline(self, history, start: float):
        """The last stored step before `start` [s], else the first stored one, else None (the prior)."""
        before = [h for h in history if h[0] <= start - 1e-6]
        if before:
            return before[-1]
        return history[0] if history else None

    def text(self, vid, result, goals, behaviours, lane, previous, history, now, record) -> str:
        if not result.feasible:
            return f"{vid}: {result.message or 'no feasible goal'}."
        feasible = [g for g in goals if g["feasible"]]
        sentences = [self.belief(vid, goals, lane, previous) + "."]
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
                    shifted.append(f"{g['goal']} p {number(before['posterior'])} \u2192 {number(g['posterior'])} "
                                   f"(r\u0304 \u2212 r\u0302 {signed(before['llr'])} \u2192 "
                                   f"{signed(g['r_bar_minus_r_hat'])})")
            if shifted:
                sentences.append(f"With no new behaviour since t = {previous[0]:.1f} s, its continuing motion "
                                 f"re-scored the goals: {'; '.join(shifted)}.")
        else:
            shifted = []
        if not recent and not shifted:
            if feasible:
                llrs = [g["r_bar_minus_r_hat"] for g in feasible if g["r_bar_minus_r_hat"] is not None]
                speed = record.get("speed")
                kept = f"kept its lane at {number(speed, 1)} m/s" if speed is not None else "behaved steadily"
                if len(feasible) == 1:
                    sentences.append(f"It {kept}; {feasible[0]['goal']} is its only possible goal.")
                elif llrs and max(llrs) - min(llrs) < 0.5:
                    sentences.append(f"It {kept}, which fits every goal about equally "
                                     f"(r\u0304 \u2212 r\u0302 between {signed(min(llrs))} and {signed(max(llrs))}).")
                else:
                    since = f"since t = {previous[0]:.1f} s" if previous else \
                        f"in the last {self.params.window:.0f} s"
                    sentences.append(f"It {kept}, with no new behaviour {since}.")
        # The numbers behind the distribution.
        numbers = [f"{g['goal']} {signed(g['r_bar_minus_r_hat'])}" for g in
                   sorted(feasible, key=lambda g: -(g["r_bar_minus_r_hat"] or -math.inf))]
        if numbers:
            priors = {round(g["prior"], 2) for g in goals}
            prior_text = (f"uniform prior {number(goals[0]['prior'])}" if len(priors) == 1 else
                          "priors " + ", ".join(f"{g['goal']} {number(g['prior'])}" for g in goals))
            sentences.append(f"r\u0304 \u2212 r\u0302: {', '.join(numbers)} ({prior_text}).")
            if vid not in self._told_positive and any((g["r_bar_minus_r_hat"] or 0.0) > POSITIVE_LLR
                                                      for g in feasible):
                self._told_positive.add(vid)      # said once per vehicle; the markdown's legend says it too
                sentences.append(POSITIVE_LLR_TEXT)
        if record.get("goals_added"):
            added = record["goals_added"]
            why = " as it stands still" if any(name.startswith("stop@") for name in added) else ""
            sentences.append(f"New goal{'s' if len(added) > 1 else ''} {join_words(added)}{why}.")
        if record.get("goals_dropped"):
            where = f" from {lane_words(lane, self.road_map)}" if lane is not None else ""
            sentences.append(f"{join_words(record['goals_dropped'])} "
                             f"{'is' if len(record['goals_dropped']) == 1 else 'are'} no longer possible{where}.")
        infeasible = [g for g in goals if not g["feasible"]]
        if infeasible:
            sentences.append("Ruled out: " + "; ".join(f"{g['goal']} ({g.get('reason', 'infeasible')})"
                                                       for g in infeasible) + ".")
        return " ".join(sentences)

    def _behaviour_sentence(self, vid, items, base, goals, lane) -> str:
        what = join_words([b.text for b in items])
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
            parts.append(f"{'and ' if irrational else 'which '}made {join_words([m[1]['goal'] for m in unlikely])} "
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
            return f"{heads.pop()} " + join_words([m[1]["goal"] for m in moves], "or")
        return join_words(phrases, "or")

    def _moves_text(self, moves, falling: bool) -> str:
        out = []
        for _, g, p0, l0 in moves:
            if p0 is None:
                out.append(f"{g['goal']}: new, p = {number(g['posterior'])}, r\u0304 \u2212 r\u0302 "
                           f"{signed(g['r_bar_minus_r_hat'])}")
                continue
            text = f"{g['goal']}: p {number(p0)} \u2192 {number(g['posterior'])}"
            if g["r_bar_minus_r_hat"] is not None:
                text += f", r\u0304 \u2212 r\u0302 {signed(l0)} \u2192 {signed(g['r_bar_minus_r_hat'])}"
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
        return f", mostly {ELEMENT_WORDS.get(name, name)} +{value:.2f}{unit}"

