"""One explanation record per planning step (paper, IV-C): for each observed vehicle its goal
distribution, behaviours and what moved it; for the ego its choice against the alternatives;
a one-line summary per vehicle whose belief changed and one for the ego."""

from __future__ import annotations

from typing import Any

from igp2_sumo.core.ego import PlanningReport
from igp2_sumo.experiments.explanations.behaviours import BehaviourDetector, BehaviourParams
from igp2_sumo.experiments.explanations.ego_text import alternative_text, ego_summary, ego_text
from igp2_sumo.experiments.explanations.records import goal_numbers, path_points, searched_rows
from igp2_sumo.experiments.explanations.vehicle_text import VehicleNarrator
from igp2_sumo.experiments.explanations.wording import rounded
from igp2_sumo.planning.report import RecognisingReport


class Explainer:
    """Builds one explanation record per planning step; remembers earlier steps for the changes."""

    def __init__(self, road_map=None, reward_weights=None, params: BehaviourParams = BehaviourParams()):
        self.road_map = road_map
        self.weights = reward_weights
        self.params = params
        self.detector = BehaviourDetector(road_map, params)
        self.narrator = VehicleNarrator(road_map, params)
        # agent id -> [(time, {goal: {"posterior":..., "llr":...}})]
        self.past: dict[str, list[tuple[float, dict]]] = {}

    # -- vehicles ------------------------------------------------------------------------------
    def vehicle(self, agent_id: str, result, agent, now: float) -> dict:
        """The record of one observed vehicle (result: RecognitionResult or None; agent: ObservedAgent)."""
        behaviours = self.detector.detect(agent, now) if agent is not None else []
        lane = self.road_map.lanes.get(agent.lane_id) if (agent is not None and self.road_map is not None
                                                          and agent.lane_id) else None
        record: dict[str, Any] = {"lane": agent.lane_id if agent is not None else None,
                                  "speed": rounded(agent.state.speed, 3) if agent is not None else None,
                                  "x": rounded(agent.state.x, 3) if agent is not None else None,
                                  "y": rounded(agent.state.y, 3) if agent is not None else None,
                                  "behaviours": [b.to_json() for b in behaviours]}
        if result is None:
            text = self.narrator.no_recognition(agent_id, behaviours)
            record.update({"feasible": None, "goals": [], "belief_changed": False, "text": text, "summary": text})
            return record
        goals = goal_numbers(result, self.weights)
        history = self.past.setdefault(agent_id, [])
        previous = history[-1] if history else None
        for g in goals:
            before = previous[1].get(g["goal"]) if previous else None
            g["previous_posterior"] = before["posterior"] if before else None
            g["change"] = rounded(g["posterior"] - before["posterior"]) if before and g["posterior"] is not None else None
        record["feasible"] = bool(result.feasible)
        record["maneuvers"] = [{"maneuver": m.maneuver.value, "detector_probability": rounded(m.detector_probability),
                                "probability": rounded(m.probability), "feasible": bool(m.feasible)}
                               for m in result.maneuvers]
        record["goals"] = goals
        record["previous_time"] = rounded(previous[0]) if previous else None
        gone = [name for name in (previous[1] if previous else {}) if name not in {g["goal"] for g in goals}]
        record["goals_dropped"] = gone
        record["goals_added"] = [g["goal"] for g in goals if previous and g["goal"] not in previous[1]]
        if result.feasible and goals:
            best = max(goals, key=lambda g: g["posterior"] or 0.0)
            record["most_probable"] = best["goal"]
            record["most_probable_probability"] = best["posterior"]
        record["text"] = self.narrator.text(agent_id, result, goals, behaviours, lane, previous, history, now, record)
        record["belief_changed"] = self.narrator.changed(goals, previous, record)
        record["summary"] = self.narrator.summary(agent_id, result, goals, behaviours, lane, previous, record)
        history.append((now, {g["goal"]: {"posterior": g["posterior"], "llr": g["r_bar_minus_r_hat"]}
                              for g in goals}))
        return record

    # -- the ego -------------------------------------------------------------------------------
    def ego(self, report: PlanningReport) -> dict:
        """The ego's decision: chosen macro action, its statistics against the alternatives, and why."""
        chosen = report.chosen_macro_action or ""
        plan = list(report.plan)
        rows = searched_rows(report.searched)
        total = report.simulations
        mine = next((r for r in rows if r["action"] == chosen), None)
        alternatives = sorted([r for r in rows if r is not mine], key=lambda r: -(r["q"] if r["q"] is not None else -9))
        for alt in alternatives:
            alt["text"] = alternative_text(alt, mine)
        record = {"chosen": chosen, "plan": plan, "simulations": total,
                  **{key: mine[key] if mine else 0 for key in ("visits", "goals_reached", "collisions",
                                                              "depth_limits", "stuck")},
                  "q": mine["q"] if mine else None,
                  "colliding_with": mine["colliding_with"] if mine else {},
                  "sampled_goals": mine["sampled_goals"] if mine else {},
                  "alternatives": alternatives,
                  "planning_time": rounded(report.planning_time, 4),
                  "path": path_points(report.ego_trajectory) if report.ego_trajectory is not None else []}
        record["text"] = ego_text(chosen, mine, alternatives, plan, total)
        record["summary"] = ego_summary(record)
        return record

    # -- one planning step ---------------------------------------------------------------------
    def step(self, now: float, frame, report: PlanningReport) -> dict:
        """The full record of one planning step."""
        recognition = dict(report.recognition) if isinstance(report, RecognisingReport) else {}
        others = dict(frame.others) if frame is not None else {}
        vehicles = {}
        ids = list(dict.fromkeys([*recognition.keys(), *report.goal_beliefs.keys()]))
        for vid in ids:
            vehicles[str(vid)] = self.vehicle(str(vid), recognition.get(vid), others.get(vid), now)
        ego = self.ego(report)
        text = "\n".join([*(v["text"] for v in vehicles.values()), ego["text"]])
        summary = " ".join([*(v["summary"] for v in vehicles.values() if v.get("belief_changed")), ego["summary"]])
        return {"time": rounded(now, 3), "vehicles": vehicles, "ego": ego, "summary": summary, "text": text}


__all__ = ["Explainer"]
