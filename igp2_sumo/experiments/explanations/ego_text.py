"""What the ego's explanation says: the chosen macro action, how its simulations ended, the
sampled predictions under which it was safe, and why each alternative lost (MCTS root).

Each row is a root macro action's record (records.searched_rows): its simulations ended in
exactly one of reached the goal, collided, hit the depth limit or got stuck, and the texts
say all four counts that are not zero, so that they add up to its visits."""

from __future__ import annotations

from igp2_sumo.experiments.explanations.records import sampled_by_vehicle
from igp2_sumo.experiments.explanations.wording import join_words, number, plural

#: Outcome of a simulation -> its words, in the order the texts list them.
OUTCOME_WORDS = (("goals_reached", "reached the goal"), ("collisions", "collided"),
                 ("depth_limits", "hit the depth limit"), ("stuck", "found no applicable macro action"))


def outcomes_text(row: dict, always: tuple[str, ...] = (), without: tuple[str, ...] = ()) -> str:
    """'11 reached the goal, 0 collided, 5 hit the depth limit and 2 found no applicable macro
    action': the outcome counts of a row that are not zero (and those in `always`)."""
    parts = [f"{int(row.get(key, 0))} {words}" for key, words in OUTCOME_WORDS
             if (int(row.get(key, 0)) or key in always) and key not in without]
    return join_words(parts) or "no simulation ended"


def sampled_goals_text(vid: str, counts: dict[str, int]) -> str:
    """'9 where V1 went to N_out, 5 where V1 went to E_out and 4 where V1 went to W_out': every
    goal sampled for the vehicle with its count, most often sampled first."""
    ranked = sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))
    return join_words([f"{n} where {vid} went to {g}" for g, n in ranked])


def ego_text(chosen: str, mine: dict | None, alternatives: list[dict], plan: list[str], total: int) -> str:
    """The full explanation of the ego's choice."""
    if not chosen:
        return "Ego: no macro action was chosen (nothing applicable); it brakes."
    if mine is None:
        return f"Ego chose {chosen} (no search statistics at this step)."
    s = [f"Ego chose {chosen} (Q = {number(mine['q'], 3)}, {mine['visits']} of {total} simulations: "
         f"{outcomes_text(mine, always=('goals_reached', 'collisions', 'depth_limits'))})."]
    if len(plan) > 1:
        s.append("Plan: " + " \u2192 ".join(plan) + ".")
    # Which predictions made it possible.
    per_vehicle = sampled_by_vehicle(mine["sampled_goals"])
    safe, risky = [], []
    for vid, counts in per_vehicle.items():
        hits = int(mine["colliding_with"].get(vid, 0))
        if hits == 0:
            safe.append(f"in the {sampled_goals_text(vid, counts)}, the ego never collided with {vid}")
        else:
            ranked = sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))
            sampled = join_words([f"{g} in {n}" for g, n in ranked])
            risky.append(f"it collided with {vid} in {hits} of {mine['visits']} simulations "
                         f"({vid} was sampled to go to {sampled} of the {mine['visits']})")
    unattributed = mine["collisions"] - sum(int(v) for v in mine["colliding_with"].values())
    if safe:
        if not risky and mine["collisions"] == 0:
            s.append(f"Taking {chosen} now is safe under the predictions: {'; '.join(safe)}.")
        else:
            s.append(f"Under the predictions: {'; '.join(safe)}.")
    if risky:
        s.append("Still, " + "; ".join(risky) + ".")
    if unattributed > 0:
        s.append(f"{plural(unattributed, 'collision')} later in the plan (vehicle not recorded).")
    if not alternatives:
        s.append(f"{chosen} was the only applicable macro action.")
    else:
        s.append(" ".join(a["text"] for a in alternatives))
    return " ".join(s)


def alternative_text(alt: dict, mine: dict | None) -> str:
    """Why a root macro action that was not chosen lost against the chosen one."""
    name = alt["action"]
    if alt["visits"] == 0:
        return f"{name} was not tried."
    q_mine = mine["q"] if mine else None
    compare = f"Q = {number(alt['q'], 3)} vs {number(q_mine, 3)}" if q_mine is not None else \
        f"Q = {number(alt['q'], 3)}"
    visits = alt["visits"]
    if alt["collisions"] > 0:
        parts = []
        per_vehicle = sampled_by_vehicle(alt["sampled_goals"])
        for vid, hits in sorted(alt["colliding_with"].items(), key=lambda kv: -kv[1]):
            ranked = sorted(per_vehicle.get(vid, {}).items(), key=lambda kv: (-kv[1], kv[0]))
            sampled = (f" ({vid} was sampled to go to {join_words([f'{g} in {n}' for g, n in ranked])} "
                       f"of the {visits})" if ranked else "")
            parts.append(f"{hits} of {visits} simulations collided with {vid}{sampled}")
        attributed = sum(alt["colliding_with"].values())
        if alt["collisions"] > attributed:
            rest = alt["collisions"] - attributed
            parts.append(f"{rest} more collided later in the plan" if attributed else
                         f"{rest} of {visits} simulations collided later in the plan")
        verdict = "was ruled out" if alt["collisions"] * 2 >= visits else "was riskier"
        tail = f"; of the others {outcomes_text(alt, without=('collisions',))}" if alt["collisions"] < visits else ""
        return f"{name} {verdict}: {join_words(parts)}{tail} ({compare})."
    if alt["goals_reached"] == 0:
        return f"{name} never reached the goal within the search depth (of {visits} simulations: " \
               f"{outcomes_text(alt)}; {compare})."
    if q_mine is not None and alt["q"] is not None and abs(alt["q"] - q_mine) < 1e-9:
        return f"{name} tied ({compare}; {outcomes_text(alt)}); the chosen action ends closer to the goal."
    if alt["goals_reached"] < visits:
        return f"{name} reached the goal in only {alt['goals_reached']} of {visits} simulations " \
               f"({outcomes_text(alt, without=('goals_reached',))}; {compare})."
    return (f"{name} reached the goal in all {visits} simulations, but more slowly or less smoothly "
            f"({compare}).")


def ego_summary(ego: dict) -> str:
    """One sentence: the ego's choice and how many of its simulations reached the goal."""
    chosen = ego.get("chosen")
    if not chosen:
        return "Ego: no macro action applicable; it brakes."
    if not ego.get("visits"):
        return f"Ego chose {chosen}."
    runners = [a for a in ego.get("alternatives") or [] if a.get("visits")]
    against = f"over {join_words([a['action'] for a in runners])}" if runners else "the only option"
    return f"Ego chose {chosen} ({against}; {ego['goals_reached']} of {ego['visits']} simulations reached the goal)."


__all__ = ["OUTCOME_WORDS", "alternative_text", "ego_summary", "ego_text", "outcomes_text", "sampled_goals_text"]
