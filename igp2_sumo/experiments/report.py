"""`igp2-sumo report`: the paper's tables and figures from a sweep's results.csv (and its artifacts).

Every number comes from the CSV, read by the sweep's own rules (`results.read_results`: a
partial last line dropped with a warning, malformed rows refused, one row per run), then
pandas. Scenario names decide the sections: a name with a '/' is a town route
('town1/route_03'), one containing 'irrational' an irrational variant, one containing
'occluded' an occluded variant (dashed in the goal figure).
Writes summary.md, the tables as CSV, and PNG figures (matplotlib, Agg backend).
"""

from __future__ import annotations

import json
import math
import re
import sys
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from igp2_sumo.experiments.results import OUTCOMES, RESULT_COLUMNS, ResultsError, read_results, run_dir_name
from igp2_sumo.planning.predictors import RUN_PLANNERS

#: Planner order of the tables and figures (the paper's); others follow alphabetically.
PLANNER_ORDER = RUN_PLANNERS      # the planner registry: IGP2, its baselines, then SUMO's driver
PLANNER_LABELS = {"igp2": "IGP2", "igp2-map": "IGP2-MAP", "cvel": "CVel", "cvel-avg": "CVel-Avg", "cons": "Cons",
                  "sh-cvel": "SH-CVel", "sumo": "SUMO driver"}
#: The outcomes counted as failures: every outcome but reached and collision, so the three rates add up.
FAILURES = tuple(o for o in OUTCOMES if o not in ("reached", "collision"))
#: The vehicle whose true-goal probability the goal figure shows (the paper's V1).
GOAL_VEHICLE = "V1"
#: Planners whose goals.csv feed the goal figure, first found wins.
GOAL_PLANNERS = ("igp2", "igp2-map")


class ReportError(Exception):
    """The results file cannot be reported on (missing, not a results CSV, empty); one line."""


# -- reading ---------------------------------------------------------------------------------
def _warn_on_stderr(message: str) -> None:
    print(f"igp2-sumo: warning: {message}", file=sys.stderr)


def load_results(path, warn: Callable[[str], None] = _warn_on_stderr) -> pd.DataFrame:
    """results.csv read by the sweep's rules (`read_results`) as a DataFrame with typed columns.

    Numbers become floats, collision a bool; a dropped partial last line and runs whose row
    was replaced by a later one are passed to `warn` (one line each).
    """
    path = Path(path)
    if not path.is_file():
        raise ReportError(f"{path}: results file not found")
    try:
        table = read_results(path)
    except ResultsError as exc:
        raise ReportError(str(exc)) from None
    for line in table.warnings(path):
        warn(line)
    if not table.rows:
        raise ReportError(f"{path}: holds no runs")
    frame = pd.DataFrame(list(table.rows), columns=list(RESULT_COLUMNS))
    for column in ("driving_time_s", "steps", "wall_time_s", "planning_time_mean_s", "planning_time_max_s"):
        frame[column] = pd.to_numeric(frame[column], errors="coerce")
    frame["collision"] = frame["collision"].str.lower().eq("true")
    frame["instance"] = frame["instance"].astype(int).astype("Int64")
    frame["seed"] = frame["seed"].astype(int).astype("Int64")
    return frame


def _natural(text: str) -> list:
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", str(text))]


def _planner_rank(planner: str) -> tuple:
    base = planner.split(" ")[0]
    return (PLANNER_ORDER.index(base) if base in PLANNER_ORDER else len(PLANNER_ORDER), _natural(planner))


def is_town(scenario: str) -> bool:
    return "/" in scenario


def is_irrational(scenario: str) -> bool:
    return "irrational" in scenario


def is_occluded(scenario: str) -> bool:
    return "occluded" in scenario


def base_scenario(scenario: str) -> str:
    """The scenario an occluded variant belongs to ('s1_occluded' -> 's1')."""
    return re.sub(r"[_-]?occluded[_-]?", "", scenario) or scenario


def with_planner_labels(frame: pd.DataFrame) -> pd.DataFrame:
    """Add a 'label' column: the planner, plus '[param_hash]' where one cell holds several parameter sets."""
    frame = frame.copy()
    hashes = frame.groupby(["scenario", "planner"])["param_hash"].transform("nunique")
    frame["label"] = np.where(hashes > 1, frame["planner"] + " [" + frame["param_hash"] + "]", frame["planner"])
    return frame


# -- tables ----------------------------------------------------------------------------------
def driving_time_table(frame: pd.DataFrame) -> pd.DataFrame:
    """Per scenario and planner label: runs, reached, mean and standard error [s] of reached runs."""
    frame = with_planner_labels(frame)
    rows = []
    for (scenario, label), group in frame.groupby(["scenario", "label"], sort=False):
        reached = group.loc[group["outcome"] == "reached", "driving_time_s"].dropna()
        rows.append({"scenario": scenario, "planner": label, "runs": len(group), "reached": len(reached),
                     "mean_s": float(reached.mean()) if len(reached) else math.nan,
                     "se_s": float(reached.sem()) if len(reached) > 1 else math.nan})
    table = pd.DataFrame(rows, columns=["scenario", "planner", "runs", "reached", "mean_s", "se_s"])
    return _sorted(table)


def outcome_table(frame: pd.DataFrame) -> pd.DataFrame:
    """Per scenario and planner label: counts of each outcome and success / collision / failure rates."""
    frame = with_planner_labels(frame)
    rows = []
    for (scenario, label), group in frame.groupby(["scenario", "label"], sort=False):
        counts = group["outcome"].value_counts()
        n = len(group)
        row = {"scenario": scenario, "planner": label, "runs": n, "reached": int(counts.get("reached", 0)),
               "collision": int(counts.get("collision", 0))}
        row.update({name: int(counts.get(name, 0)) for name in FAILURES})
        row["success_rate"] = row["reached"] / n
        row["collision_rate"] = row["collision"] / n
        row["failure_rate"] = sum(row[name] for name in FAILURES) / n
        rows.append(row)
    return _sorted(pd.DataFrame(rows))


def _sorted(table: pd.DataFrame) -> pd.DataFrame:
    if table.empty:
        return table
    order = sorted(range(len(table)), key=lambda i: (_natural(table["scenario"].iloc[i]),
                                                     _planner_rank(table["planner"].iloc[i])))
    return table.iloc[order].reset_index(drop=True)


def town_table(frame: pd.DataFrame) -> pd.DataFrame:
    """Per town route and planner label: runs, reached, mean and standard error of the driving time [s]."""
    towns = frame[frame["scenario"].map(is_town)]
    if towns.empty:
        return pd.DataFrame(columns=["town", "route", "planner", "runs", "reached", "mean_s", "se_s", "outcomes"])
    table = driving_time_table(towns)
    table.insert(0, "town", table["scenario"].str.rsplit("/", n=1).str[0])
    table.insert(1, "route", table["scenario"].str.rsplit("/", n=1).str[1])
    labelled = with_planner_labels(towns)
    outcomes = labelled.groupby(["scenario", "label"])["outcome"].agg(
        lambda s: ", ".join(f"{k} {v}" for k, v in s.value_counts().sort_index().items()))
    table["outcomes"] = [outcomes[(s, p)] for s, p in zip(table["scenario"], table["planner"])]
    return table.drop(columns=["scenario"])


# -- markdown --------------------------------------------------------------------------------
def _time_cell(mean: float, se: float, reached: int) -> str:
    if reached == 0 or not math.isfinite(mean):
        return "—"
    return f"{mean:.2f} ± {se:.2f}" if math.isfinite(se) else f"{mean:.2f}"


def _pct(value: float) -> str:
    return f"{100.0 * value:.1f}%"


def _pcts_adding_up(counts: list[int]) -> list[str]:
    """Shares of `counts` as percentages to 0.1 % that add up to 100.0 % (largest remainder)."""
    total = sum(counts)
    if total == 0:
        return ["—"] * len(counts)
    exact = [1000 * c / total for c in counts]   # in tenths of a percent
    tenths = [math.floor(e) for e in exact]
    for i in sorted(range(len(counts)), key=lambda i: exact[i] - tenths[i], reverse=True)[:1000 - sum(tenths)]:
        tenths[i] += 1
    return [f"{t / 10:.1f}%" for t in tenths]


def _markdown(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(" --- " for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def _label(planner: str) -> str:
    base, _, rest = planner.partition(" ")
    return PLANNER_LABELS.get(base, base) + (f" {rest}" if rest else "")


def _pivot_markdown(table: pd.DataFrame, cell) -> str:
    scenarios = sorted(table["scenario"].unique(), key=_natural)
    planners = sorted(table["planner"].unique(), key=_planner_rank)
    index = {(r.scenario, r.planner): r for r in table.itertuples(index=False)}
    rows = []
    for planner in planners:
        rows.append([_label(planner)] + [cell(index[(s, planner)]) if (s, planner) in index else ""
                                         for s in scenarios])
    return _markdown(["planner"] + [s.upper() if re.fullmatch(r"s\d+", s) else s for s in scenarios], rows)


def summary_markdown(frame: pd.DataFrame, source: str, figures: list[str]) -> str:
    """The text of summary.md."""
    scenarios = frame[~frame["scenario"].map(is_town)]
    parts = [f"# Results\n\nFrom `{source}`: {len(frame)} runs, experiments: "
             f"{', '.join(sorted(frame['experiment'].unique()))}.\n"]
    if not scenarios.empty:
        times = driving_time_table(scenarios)
        parts.append("## Driving time [s]\n\nMean ± standard error over the runs that reached the goal "
                     "(as the paper's driving-time table).\n")
        parts.append(_pivot_markdown(times, lambda r: _time_cell(r.mean_s, r.se_s, r.reached)) + "\n")
        parts.append("Runs that reached the goal / runs:\n")
        parts.append(_pivot_markdown(times, lambda r: f"{r.reached}/{r.runs}") + "\n")
    outcomes = outcome_table(frame)
    parts.append(f"## Outcomes\n\nSuccess = reached the goal; failure = {', '.join(FAILURES[:-1])} or "
                 f"{FAILURES[-1]}. The three rates add up to 100% (rounded by largest remainder).\n")
    parts.append(_markdown(
        ["scenario", "planner", "runs", "success", "collision", "failure", *FAILURES],
        [[r.scenario, _label(r.planner), r.runs,
          *_pcts_adding_up([r.reached, r.collision, sum(getattr(r, name) for name in FAILURES)]),
          *(getattr(r, name) for name in FAILURES)] for r in outcomes.itertuples(index=False)]) + "\n")
    irrational = outcomes[outcomes["scenario"].map(is_irrational)]
    if not irrational.empty:
        parts.append("## Irrational variants: collision rate\n\nV1 slows down, then accelerates and goes "
                     "straight on.\n")
        parts.append(_markdown(["scenario", "planner", "runs", "collisions", "collision rate"],
                               [[r.scenario, _label(r.planner), r.runs, r.collision, _pct(r.collision_rate)]
                                for r in irrational.itertuples(index=False)]) + "\n")
    towns = town_table(frame)
    if not towns.empty:
        parts.append("## Towns: driving time per route [s]\n\nMean ± standard error over the runs that "
                     "reached the route's end; otherwise the outcomes.\n")
        for town, group in towns.groupby("town", sort=False):
            planners = sorted(group["planner"].unique(), key=_planner_rank)
            index = {(r.route, r.planner): r for r in group.itertuples(index=False)}
            rows = []
            for route in sorted(group["route"].unique(), key=_natural):
                cells = []
                for planner in planners:
                    r = index.get((route, planner))
                    if r is None:
                        cells.append("")
                    elif r.reached:
                        cells.append(_time_cell(r.mean_s, r.se_s, r.reached))
                    else:
                        cells.append(r.outcomes)
                rows.append([route] + cells)
            completed = [f"{_label(p)} {int((group[group['planner'] == p]['reached'] > 0).sum())}/"
                         f"{int((group['planner'] == p).sum())}" for p in planners]
            parts.append(f"### {town}\n\n" + _markdown(["route"] + [_label(p) for p in planners], rows) +
                         f"\n\nRoutes completed: {', '.join(completed)}.\n")
    if figures:
        parts.append("## Figures\n\n" + "\n".join(f"![{Path(f).stem}]({Path(f).name})" for f in figures) + "\n")
    return "\n".join(parts)


# -- goal probabilities ----------------------------------------------------------------------
def _run_folder(artifacts: Path, row) -> Path:
    return artifacts / run_dir_name(row.scenario, row.planner, row.instance, row.seed, row.param_hash)


def true_goal_series(run_dir: Path, vehicle: str = GOAL_VEHICLE) -> pd.DataFrame | None:
    """P(true goal) of `vehicle` per planning step of one run: columns time_s (since the ego's start), probability.

    P(true goal) sums the goals flagged is_true_goal (on the vehicle's remaining route). As in
    the paper's figure, which shows only the initial possible goals, the series ends when a
    goal of the first step is no longer generated (an exit was passed); goals added later
    (stopping goals) do not end it. None when the run has no rows for the vehicle.
    """
    goals_path = run_dir / "goals.csv"
    if not goals_path.is_file():
        return None
    try:
        goals = pd.read_csv(goals_path, dtype={"vehicle": str, "goal": str, "is_true_goal": str})
    except (pd.errors.ParserError, pd.errors.EmptyDataError):
        return None
    goals = goals[goals["vehicle"] == vehicle]
    if goals.empty:
        return None
    start = None
    summary_path = run_dir / "summary.json"
    if summary_path.is_file():
        try:
            start = json.loads(summary_path.read_text()).get("ego_depart_time_s")
        except ValueError:
            start = None
    if start is None:
        start = float(goals["time"].min())
    goals = goals.assign(true=goals["is_true_goal"].str.lower().eq("true"))
    points = []
    initial = None
    for time_s, step in goals.groupby("time", sort=True):
        names = frozenset(step["goal"])
        if initial is None:
            initial = names
        elif not initial <= names:
            break
        points.append((round(float(time_s) - float(start), 3), float(step.loc[step["true"], "probability"].sum())))
    return pd.DataFrame(points, columns=["time_s", "probability"])


def goal_probability_table(frame: pd.DataFrame, artifacts: Path, vehicle: str = GOAL_VEHICLE) -> pd.DataFrame:
    """Mean P(true goal) of `vehicle` over instances per scenario and time since the start [s].

    `runs` is how many runs the mean is over, `of_runs` how many runs of the scenario have a
    series at all; `shown` is false from the first point on where fewer than half of them
    remain (the figure stops the line there).
    """
    scenarios = frame[~frame["scenario"].map(is_town) & ~frame["scenario"].map(is_irrational)]
    rows = []
    for scenario, group in scenarios.groupby("scenario", sort=False):
        for planner in GOAL_PLANNERS:
            series = [s for s in (true_goal_series(_run_folder(artifacts, r), vehicle)
                                  for r in group[group["planner"] == planner].itertuples(index=False))
                      if s is not None and not s.empty]
            if series:
                stacked = pd.concat(series, ignore_index=True)
                stacked["time_s"] = stacked["time_s"].round(1)
                means = stacked.groupby("time_s")["probability"].agg(["mean", "count"]).reset_index()
                # a run remains while its series goes on: an occluded vehicle's hidden steps are
                # gaps inside its series, not its end
                ends = [round(float(s["time_s"].iloc[-1]), 1) for s in series]
                shown = True
                for r in means.itertuples(index=False):
                    shown = shown and 2 * sum(end >= r.time_s for end in ends) >= len(series)
                    rows.append({"scenario": scenario, "planner": planner, "time_s": r.time_s,
                                 "mean_probability": r.mean, "runs": int(r.count), "of_runs": len(series),
                                 "shown": shown})
                break
    return pd.DataFrame(rows, columns=["scenario", "planner", "time_s", "mean_probability", "runs", "of_runs",
                                       "shown"])


# -- figures ---------------------------------------------------------------------------------
def _figure(width: float, height: float):
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), dpi=120, layout="constrained")


def _colour(planner: str, k: int) -> str:
    return f"C{PLANNER_ORDER.index(planner) if planner in PLANNER_ORDER else k}"


def _scenario_tick(scenario: str) -> str:
    return scenario.upper() if re.fullmatch(r"s\d+", scenario) else scenario


def plot_driving_times(table: pd.DataFrame, path: Path, title: str):
    """Grouped bars of mean driving time with standard-error bars, per scenario and planner; the Figure.

    Above each bar: reached / runs (the mean is over the reached runs); x at 0 where none reached.
    """
    scenarios = sorted(table["scenario"].unique(), key=_natural)
    planners = sorted(table["planner"].unique(), key=_planner_rank)
    fig = _figure(max(5.5, 1.3 * len(scenarios) + 3.0), 3.8)
    ax = fig.add_subplot()
    width = 0.8 / max(len(planners), 1)
    index = {(r.scenario, r.planner): r for r in table.itertuples(index=False)}
    top = max([r.mean_s + (r.se_s if math.isfinite(r.se_s) else 0.0) for r in index.values() if r.reached] or [1.0])
    for k, planner in enumerate(planners):
        xs, means, errors, failed = [], [], [], []
        colour = _colour(planner, k)
        for i, scenario in enumerate(scenarios):
            r = index.get((scenario, planner))
            if r is None:
                continue
            x = i - 0.4 + width * (k + 0.5)
            error = r.se_s if r.reached and math.isfinite(r.se_s) else 0.0
            if r.reached:
                xs.append(x)
                means.append(r.mean_s)
                errors.append(error)
            else:
                failed.append(x)
            ax.text(x, (r.mean_s + error if r.reached else 0.0) + 0.015 * top, f"{r.reached}/{r.runs}",
                    ha="center", va="bottom", rotation=90, fontsize="x-small")   # upright ones collide
        ax.bar(xs, means, width, yerr=errors if any(errors) else None, capsize=3, color=colour,
               label=_label(planner))
        if failed:
            ax.plot(failed, [0.0] * len(failed), "x", color=colour, markersize=7, clip_on=False)
    ax.set_xticks(range(len(scenarios)))
    ax.set_xticklabels([_scenario_tick(s) for s in scenarios], rotation=0)
    ax.set_xlabel("scenario (above each bar: runs that reached the goal / runs)")
    ax.set_ylabel("driving time [s]")
    ax.set_ylim(0.0, top * 1.25)
    ax.set_title(title)
    ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    ax.grid(axis="y", alpha=0.3)
    fig.savefig(path)
    return fig


def plot_goal_probability(table: pd.DataFrame, path: Path, vehicle: str = GOAL_VEHICLE):
    """Mean probability of the true goal over time, one line per scenario (occluded variants dashed),
    above the number of runs each point averages; the Figure.

    A line stops where fewer than half of its runs remain (column `shown`); the lower panel
    shows the count of every point.
    """
    fig = _figure(6.5, 4.4)
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=(3, 1))
    bases = sorted({base_scenario(s) for s in table["scenario"]}, key=_natural)
    colours = {b: f"C{i % 10}" for i, b in enumerate(bases)}
    for scenario in sorted(table["scenario"].unique(), key=_natural):
        data = table[table["scenario"] == scenario].sort_values("time_s")
        base = base_scenario(scenario)
        name = _scenario_tick(base) + (" (occluded)" if is_occluded(scenario) else "")
        style = dict(color=colours[base], linestyle="--" if is_occluded(scenario) else "-", marker=".")
        shown = data[data["shown"].astype(bool)]
        top.plot(shown["time_s"], shown["mean_probability"], label=f"{name}, {int(data['of_runs'].iloc[0])} runs",
                 **style)
        bottom.plot(data["time_s"], data["runs"], label=name, **style)
    top.set_ylabel(f"P(true goal of {vehicle})")
    top.set_ylim(0.0, 1.02)
    top.grid(alpha=0.3)
    top.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    top.set_title("Average probability of the true goal")
    from matplotlib.ticker import MaxNLocator

    bottom.yaxis.set_major_locator(MaxNLocator(integer=True, nbins=4))
    bottom.set_ylim(0, max(1, int(table["of_runs"].max()) if len(table) else 1) * 1.1)
    bottom.set_ylabel("runs")
    bottom.set_xlabel("time since the start [s]")
    bottom.grid(alpha=0.3)
    bottom.set_title("runs averaged per point (a line above stops where fewer than half remain)",
                     fontsize="small")
    fig.savefig(path)
    return fig


def plot_towns(table: pd.DataFrame, path: Path):
    """Per town, bars of the driving time per route and planner (x where no run reached the end); the Figure.

    One legend for all towns, outside the axes, so it covers no bar.
    """
    towns = sorted(table["town"].unique(), key=_natural)
    planners = sorted(table["planner"].unique(), key=_planner_rank)
    fig = _figure(4.6 * len(towns) + 1.3, 3.6)
    width = 0.8 / max(len(planners), 1)
    axes = fig.subplots(1, len(towns), squeeze=False)[0]
    handles = {}
    for ax, town in zip(axes, towns):
        group = table[table["town"] == town]
        routes = sorted(group["route"].unique(), key=_natural)
        index = {(r.route, r.planner): r for r in group.itertuples(index=False)}
        for k, planner in enumerate(planners):
            xs, means, errors, failed = [], [], [], []
            for i, route in enumerate(routes):
                r = index.get((route, planner))
                x = i - 0.4 + width * (k + 0.5)
                if r is not None and r.reached:
                    xs.append(x)
                    means.append(r.mean_s)
                    errors.append(r.se_s if math.isfinite(r.se_s) else 0.0)
                elif r is not None:
                    failed.append(x)
            colour = _colour(planner, k)
            bars = ax.bar(xs, means, width, yerr=errors if any(errors) else None, capsize=2, color=colour,
                          label=_label(planner))
            handles.setdefault(planner, bars)
            if failed:
                ax.plot(failed, [0.0] * len(failed), "x", color=colour, markersize=7, clip_on=False)
        ax.set_xticks(range(len(routes)))
        ax.set_xticklabels([re.sub(r"^route_?", "", r) for r in routes])
        ax.set_xlabel("route (x: did not reach the end)")
        ax.set_ylabel("driving time [s]")
        ax.set_title(town)
        ax.grid(axis="y", alpha=0.3)
    fig.legend([handles[p] for p in planners], [_label(p) for p in planners], loc="outside right upper",
               fontsize="small")
    fig.savefig(path)
    return fig


# -- the report ------------------------------------------------------------------------------
def _write_csv(table: pd.DataFrame, path: Path, written: list[Path]) -> None:
    table.to_csv(path, index=False, float_format="%.6f")
    written.append(path)


def write_report(results, out_dir="report", artifacts=None) -> list[Path]:
    """Write summary.md, the tables (CSV) and the figures (PNG) into `out_dir`; the written paths."""
    results = Path(results)
    frame = load_results(results)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    figures: list[Path] = []
    scenarios = frame[~frame["scenario"].map(is_town)]
    if not scenarios.empty:
        times = driving_time_table(scenarios)
        _write_csv(times, out / "driving_times.csv", written)
        if (times["reached"] > 0).any():
            plot_driving_times(times, out / "driving_times.png", "Driving time per scenario (mean ± s.e.)")
            figures.append(out / "driving_times.png")
    _write_csv(outcome_table(frame), out / "outcomes.csv", written)
    towns = town_table(frame)
    if not towns.empty:
        _write_csv(towns, out / "towns.csv", written)
        if (towns["reached"] > 0).any():
            plot_towns(towns, out / "town_driving_times.png")
            figures.append(out / "town_driving_times.png")
    if artifacts is not None:
        artifacts = Path(artifacts)
        if not artifacts.is_dir():
            raise ReportError(f"{artifacts}: artifacts folder not found")
        goals = goal_probability_table(frame, artifacts)
        if not goals.empty:
            _write_csv(goals, out / "goal_probability.csv", written)
            plot_goal_probability(goals, out / "goal_probability.png")
            figures.append(out / "goal_probability.png")
    summary = out / "summary.md"
    summary.write_text(summary_markdown(frame, str(results), [str(f) for f in figures]))
    return [summary, *written, *figures]
