"""The numbers of an explanation record: per goal of an observed vehicle (prior, r_hat, r_bar,
r_bar - r_hat, posterior, predicted paths) and per root macro action of the ego's search."""

from __future__ import annotations

import numpy as np

from igp2_sumo.experiments.explanations.wording import rounded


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
        entry = {"goal": goal.name, "x": rounded(goal.point[0], 3), "y": rounded(goal.point[1], 3),
                 "is_stopping": bool(goal.is_stopping), "prior": rounded(priors[gi] / total_prior),
                 "prior_weight": rounded(priors[gi]), "posterior": rounded(result.probabilities[gi]),
                 "feasible": bool(result.feasible_goals[gi]) if gi < len(result.feasible_goals) else False}
        any_g = next((m.goals[gi] for m in result.maneuvers if gi < len(m.goals)), None)
        if best is not None:
            m, g = best
            entry.update({"maneuver": m.maneuver.value, "maneuver_probability": rounded(m.probability),
                          "r_hat": rounded(g.r_hat), "r_bar": rounded(g.r_bar), "r_bar_minus_r_hat": rounded(g.log_likelihood),
                          "likelihood": rounded(g.likelihood), "r_hat_plan": list(g.r_hat_plan),
                          "element_differences": _element_differences(g, weights),
                          "predictions": [{"macro_actions": list(k.macro_actions), "probability": rounded(k.probability),
                                           "reward": rounded(k.reward)} for k in g.predictions]})
        else:
            entry.update({"maneuver": None, "r_hat": rounded(any_g.r_hat) if any_g else None, "r_bar": None,
                          "r_bar_minus_r_hat": None, "likelihood": 0.0,
                          "r_hat_plan": list(any_g.r_hat_plan) if any_g else [], "predictions": [],
                          "element_differences": {},
                          "reason": next((m.goals[gi].reason for m in result.maneuvers
                                          if gi < len(m.goals) and m.goals[gi].reason), "infeasible")})
        entry["trajectories"] = _top_trajectories(result, gi)
        entry["per_maneuver"] = [{"maneuver": m.maneuver.value, "probability": rounded(m.probability),
                                  "feasible": bool(m.goals[gi].feasible),
                                  "r_bar_minus_r_hat": rounded(m.goals[gi].log_likelihood)
                                  if m.goals[gi].feasible else None,
                                  "posterior": rounded(m.goals[gi].posterior)}
                                 for m in result.maneuvers if gi < len(m.goals)]
        rows.append(entry)
    return rows


def _top_trajectories(result, gi: int, n: int = 2, spacing: float = 0.5) -> list[dict]:
    """The n most probable predicted trajectories to goal gi over all maneuver hypotheses: joint
    weight p(maneuver) p(goal | maneuver) p(trajectory | goal, maneuver), macro actions and the path [m]
    every `spacing` seconds (what a replay draws)."""
    return [{"weight": rounded(weight), "macro_actions": list(k.macro_actions),
             "xy": path_points(k.trajectory, spacing)} for weight, k in result.top_predictions(gi, n)]


def path_points(trajectory, spacing: float = 0.5) -> list[list[float]]:
    """[[x, y], ...] [m] of a trajectory every `spacing` seconds, its last sample included."""
    t = np.asarray(trajectory.t, dtype=float)
    if len(t) == 0:
        return []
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
    both = round2(np.concatenate((np.asarray(trajectory.x, dtype=float)[idx],
                                  np.asarray(trajectory.y, dtype=float)[idx])))
    return [[x, y] for x, y in zip(both[:m], both[m:])]


def round2(values: np.ndarray) -> list[float]:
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
        out[name] = rounded(w * (float(value) - float(base)))
    return out


ELEMENT_WORDS = {"time": "time", "jerk_lon": "longitudinal jerk", "jerk_lat": "lateral jerk",
                  "curvature": "curvature", "safety": "headway"}



def sampled_by_vehicle(sampled: dict) -> dict[str, dict[str, int]]:
    out: dict[str, dict[str, int]] = {}
    for key, n in sampled.items():
        vid, _, goal = str(key).partition(":")
        out.setdefault(vid, {})[goal] = out.setdefault(vid, {}).get(goal, 0) + int(n)
    return out


def searched_rows(searched) -> list[dict]:
    """Per root macro action of the search (core.ego.SearchedAction): the record's row."""
    return [{"action": a.name, "q": rounded(a.q), "visits": a.visits, "goals_reached": a.goals_reached,
             "collisions": a.collisions, "depth_limits": a.depth_limits, "stuck": a.stuck,
             "colliding_with": dict(a.colliding_with),
             "sampled_goals": {f"{vid}:{goal}": n for (vid, goal), n in a.sampled_goals.items()}}
            for a in searched]


__all__ = ["ELEMENT_WORDS", "goal_numbers", "path_points", "round2", "sampled_by_vehicle", "searched_rows"]
