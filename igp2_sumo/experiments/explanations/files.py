"""explanations.jsonl and explanations.md: the run hook that writes them, their markdown and
terminal renderings, and reading them back (`igp2-sumo explain`, replays)."""

from __future__ import annotations

import json
from pathlib import Path

from igp2_sumo.core.reward import RewardWeights
from igp2_sumo.experiments.explanations.behaviours import BehaviourParams
from igp2_sumo.experiments.explanations.explainer import Explainer
from igp2_sumo.experiments.explanations.wording import number, signed
from igp2_sumo.experiments.parameters import RunParameters
from igp2_sumo.planning.ego_agent import PlannerParams

JSONL_NAME = "explanations.jsonl"
MD_NAME = "explanations.md"


class ExplanationError(Exception):
    """A run folder without readable explanations (message is one line)."""


#: What the markdown says once about the numbers in its tables and texts.
LEGEND = ("r\u0302 is the reward of the best plan the search found to a goal from where the vehicle was "
          "first seen, r\u0304 that of the motion seen since plus the best continuation from where it is "
          "now (s-equivalent, higher is better). r\u0304 \u2212 r\u0302 = 0: the vehicle drove as that plan; "
          "below 0: its motion so far cost that much more, which makes the goal less likely. A positive "
          "value means it drove better than the plan found from its first position (r\u0302 comes from a "
          "bounded search, not the exact optimum), not better than optimal. Goals whose probabilities lie "
          "within {margin} of the most probable one are called about equally likely. Every simulation of a "
          "macro action ends in one of: reached the goal, collided, hit the depth limit, or found no "
          "applicable macro action (stuck).")


def render_markdown(record: dict) -> str:
    """One planning step as a markdown detail section (text, then the numbers as tables)."""
    lines = [f"### t = {record['time']:.1f} s", ""]
    for vid, v in record.get("vehicles", {}).items():
        lines += [f"#### {vid}", "", v.get("text", ""), ""]
        goals = v.get("goals") or []
        if goals:
            lines += ["| goal | prior | r\u0302 | r\u0304 | r\u0304 \u2212 r\u0302 | posterior | change |",
                      "|---|---|---|---|---|---|---|"]
            for g in goals:
                lines.append(f"| {g['goal']} | {number(g['prior'])} | {number(g['r_hat'])} | {number(g['r_bar'])} | "
                             f"{signed(g['r_bar_minus_r_hat'])} | {number(g['posterior'], 3)} | "
                             f"{signed(g.get('change'), 3) if g.get('change') is not None else ''} |")
            lines.append("")
    ego = record.get("ego") or {}
    lines += ["#### Ego", "", ego.get("text", ""), ""]
    rows = [r for r in [ego if ego.get("chosen") else None, *(ego.get("alternatives") or [])] if r]
    if rows:
        lines += ["| macro action | Q | visits | reached | collisions | depth limit | stuck |",
                  "|---|---|---|---|---|---|---|"]
        for r in rows:
            name = r.get("action") or f"**{r.get('chosen')}** (chosen)"
            lines.append(f"| {name} | {number(r.get('q'), 3)} | {r.get('visits', 0)} | {r.get('goals_reached', 0)} | "
                         f"{r.get('collisions', 0)} | {r.get('depth_limits', 0)} | {r.get('stuck', 0)} |")
        lines.append("")
    return "\n".join(lines)


def render_summary_line(record: dict) -> str:
    """One planning step as a line of the summary: the vehicles whose belief changed and the ego."""
    return f"- **t = {record['time']:.1f} s** {record.get('summary', '')}"


def render_document(title: str, records: list[dict], margin: float) -> str:
    """The whole explanations.md: title, legend, the summary per step, then the details."""
    return _document(title, [render_summary_line(r) for r in records], [render_markdown(r) for r in records], margin)


def _document(title: str, summary_lines: list[str], sections: list[str], margin: float) -> str:
    parts = [title, "", LEGEND.format(margin=number(margin)), "", "## Summary", "", *summary_lines, "",
             "## Details", "", *sections]
    return "\n".join(parts) + "\n"


def render_text(record: dict) -> str:
    """One planning step as plain text for the terminal: the summary, then every text."""
    lines = [f"t = {record['time']:.1f} s"]
    if record.get("summary"):
        lines.append(f"  Summary: {record['summary']}")
    for vid, v in record.get("vehicles", {}).items():
        lines.append(f"  {v.get('text', '')}")
    lines.append(f"  {record.get('ego', {}).get('text', '')}")
    return "\n".join(lines)


# -- the run hook ------------------------------------------------------------------------------
# json.dumps(record, allow_nan=False) without the check for circular references (a record is a tree).
_ENCODER = json.JSONEncoder(allow_nan=False, check_circular=False)


class ExplanationWriter:
    """Run hook: writes explanations.jsonl (appended per step) and explanations.md (rewritten per
    step, so that its summary stays on top) into the run folder."""

    def __init__(self, out_dir):
        self.out_dir = Path(out_dir)
        self.explainer: Explainer | None = None
        self.records = 0
        self._summary: list[str] = []       # the markdown's summary lines and detail sections so far
        self._sections: list[str] = []
        self.title = "# Explanations"
        self._started = False

    def on_start(self, context) -> None:
        planner = context.params.planner if isinstance(context.params, RunParameters) else None
        # the reward weights the recogniser scored r_hat and r_bar with
        weights = planner.recognition.reward if isinstance(planner, PlannerParams) else RewardWeights()
        self.explainer = Explainer(context.road_map, weights)
        self.title = f"# Explanations: {Path(context.config).name}, planner {context.planner}, seed {context.seed}"
        self._open()

    def _open(self) -> None:
        self.out_dir.mkdir(parents=True, exist_ok=True)
        (self.out_dir / JSONL_NAME).write_text("")
        self._write_markdown()
        self._started = True

    def _write_markdown(self) -> None:
        margin = self.explainer.params.likely_margin if self.explainer is not None else BehaviourParams().likely_margin
        (self.out_dir / MD_NAME).write_text(_document(self.title, self._summary, self._sections, margin))

    def on_plan(self, now: float, frame, report) -> None:
        if self.explainer is None:
            self.explainer = Explainer(None)
        if not self._started:
            self._open()
        record = self.explainer.step(now, frame, report)
        with open(self.out_dir / JSONL_NAME, "a") as handle:
            handle.write(_ENCODER.encode(record) + "\n")
        self._summary.append(render_summary_line(record))
        self._sections.append(render_markdown(record))
        self.records += 1
        self._write_markdown()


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


__all__ = ["ExplanationError", "ExplanationWriter", "JSONL_NAME", "LEGEND", "MD_NAME", "load_explanations",
           "nearest_record", "render_document", "render_markdown", "render_summary_line", "render_text"]
