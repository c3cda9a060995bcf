"""The Python API: run episodes and sweeps from Python and read their results as DataFrames.

libsumo allows one simulation per process, so `run` starts each episode in a fresh Python
process (`python -m igp2_sumo.cli run ...`, the same code path as the command line) and reads
its outputs back: it can be called any number of times from one program. Bad input raises
`RunInputError` with the command line's one-line message; any other outcome (reached,
collision, ...) is in `RunResult.summary`.
"""

from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import pandas as pd

__all__ = ["RunError", "RunInputError", "RunResult", "SweepOutcome", "load_results", "run", "sweep"]

#: The line the command line prints before its one-line input error.
_ERROR_PREFIX = "igp2-sumo: error: "


class RunInputError(ValueError):
    """The run or sweep cannot start (bad config, planner, parameter, ...); the message is one line."""


class RunError(RuntimeError):
    """The run process failed without writing a summary (a crash, not an outcome)."""


@dataclass(frozen=True)
class RunResult:
    """One finished episode: summary.json as a dict, steps.csv and goals.csv as DataFrames."""

    summary: dict
    steps: pd.DataFrame     # one row per simulation step (time [s], x, y [m], heading [rad], speed [m/s], ...)
    goals: pd.DataFrame     # one row per planning step, observed vehicle and goal (probability, is_true_goal)
    out_dir: Path           # the run's folder (summary.json, steps.csv, goals.csv, fcd.xml, explanations)

    @property
    def outcome(self) -> str:
        """reached, collision, off_route, stuck, timeout or error."""
        return self.summary["outcome"]

    @property
    def driving_time(self) -> float:
        """Simulated time [s] from the ego's insertion to the end of the run."""
        return float(self.summary["driving_time_s"])


def _set_value(value: Any) -> str:
    """A parameter value as the text of `--set key=value` (lists comma-, lists of pairs semicolon-separated)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple)):
        if value and all(isinstance(v, (list, tuple)) for v in value):
            return ";".join(",".join(_set_value(x) for x in pair) for pair in value)
        return ",".join(_set_value(v) for v in value)
    return str(value)


def _one_line_error(stderr: str) -> str | None:
    """The command line's input error in its stderr, without the 'igp2-sumo: error: ' prefix."""
    for line in reversed(stderr.splitlines()):
        if line.startswith(_ERROR_PREFIX):
            return line[len(_ERROR_PREFIX):]
    return None


def _default_out(config: str | None, net: str | None, route_seed: int, planner: str, seed: int,
                 instance: int | None) -> Path:
    from igp2_sumo.experiments.outputs import default_out_dir
    from igp2_sumo.planning.predictors import planner_label

    if net is not None:
        stem = Path(net).name.removesuffix(".gz").removesuffix(".xml").removesuffix(".net")
        name = Path(f"{stem}-route{route_seed}.sumocfg")
    else:
        name = Path(config)
    return default_out_dir(name, planner_label(planner), seed, instance)


def run(config: str | os.PathLike | None = None, planner: str = "igp2", instance: int | None = None,
        seed: int = 0, params: Mapping[str, Any] | None = None, out: str | os.PathLike | None = None,
        max_time: float | None = None, net: str | os.PathLike | None = None, route_seed: int = 0,
        explanations: bool = True) -> RunResult:
    """Run one episode as `igp2-sumo run` does, in its own process, and return its results.

    `config`: a .sumocfg; or `net`: a .net.xml on which a random ego route is drawn from
    `route_seed` (give one of the two). `planner`: igp2, igp2-map, cvel, cvel-avg, cons,
    sh-cvel, sumo, or your own as 'package.module:factory' / 'path/file.py:factory'.
    `instance`: the paper's random instance K (None or 0: the routes as written).
    `params`: parameter overrides as `--set` takes them, e.g. {"bridge.observation_radius": 60}.
    `out`: the run's folder (default runs/<config>-<planner>-s<seed>-i<K>-<time>).
    `max_time`: simulated time limit [s] (default: the config's end, else 120 s).
    """
    if (config is None) == (net is None):
        raise RunInputError("give either a .sumocfg (config) or a network (net)")
    config = None if config is None else str(config)
    net = None if net is None else str(net)
    out_dir = Path(out) if out is not None else _default_out(config, net, route_seed, planner, seed, instance)
    args = [sys.executable, "-m", "igp2_sumo.cli", "run"]
    args += [config] if config is not None else ["--net", net, "--route-seed", str(route_seed)]
    args += ["--planner", planner, "--seed", str(seed), "--out", str(out_dir)]
    if instance is not None:
        args += ["--instance", str(instance)]
    if max_time is not None:
        args += ["--max-time", repr(float(max_time))]
    for key, value in (params or {}).items():
        args += ["--set", f"{key}={_set_value(value)}"]
    if not explanations:
        args.append("--no-explanations")
    proc = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if proc.returncode == 2:
        raise RunInputError(_one_line_error(proc.stderr) or proc.stderr.strip().splitlines()[-1])
    summary_path = out_dir / "summary.json"
    if proc.returncode not in (0, 1) or not summary_path.exists():
        tail = proc.stderr.strip().splitlines()[-1:] or [f"exit code {proc.returncode}"]
        raise RunError(f"the run process failed (exit code {proc.returncode}): {tail[0]}")
    return read_run(out_dir)


def read_run(out_dir: str | os.PathLike) -> RunResult:
    """The results of a finished run from its folder (summary.json, steps.csv, goals.csv)."""
    import json

    out_dir = Path(out_dir)
    summary = json.loads((out_dir / "summary.json").read_text())
    return RunResult(summary=summary, steps=pd.read_csv(out_dir / "steps.csv"),
                     goals=pd.read_csv(out_dir / "goals.csv"), out_dir=out_dir)


@dataclass(frozen=True)
class SweepOutcome:
    """What one sweep did and the results CSV it appended to (all of its rows, as `load_results`)."""

    results_csv: Path
    total: int          # runs in the grid
    skipped: int        # already in the CSV
    ran: int            # finished by this call
    errors: int         # of those, outcome "error"

    @property
    def results(self) -> pd.DataFrame:
        return load_results(self.results_csv)


def sweep(experiment: str | os.PathLike | Mapping[str, Any], workers: int | None = None,
          out: str | os.PathLike | None = None, artifacts: str | os.PathLike | None = None,
          timeout: float | None = None, progress: bool = False) -> SweepOutcome:
    """Run an experiment's grid as `igp2-sumo sweep` does, in worker processes that stay up.

    `experiment`: an experiment TOML file, or a dict with the same keys (configs relative to
    the current folder; `name` defaults to "experiment").
    `workers`: local worker processes (default: the number of cores).
    `out`: the results CSV (default results/<name>.csv); runs already in it are skipped.
    `timeout`: wall-clock limit [s] per run (default: the experiment's, else 600 s).
    """
    from igp2_sumo.experiments.executors import ExecutorError
    from igp2_sumo.experiments.results import ResultsError
    from igp2_sumo.experiments.sweep import ExperimentError, experiment_from_data, load_experiment, run_sweep

    try:
        if isinstance(experiment, Mapping):
            data = {"name": "experiment", **experiment}    # results/experiment.csv unless named
            loaded = experiment_from_data(data, Path.cwd() / "experiment (dict)")
        else:
            loaded = load_experiment(experiment)
        with open(os.devnull, "w") as quiet:
            result = run_sweep(loaded, out=out, artifacts=artifacts, workers=workers, timeout=timeout,
                               stream=None if progress else quiet, progress=progress)
    except (ExperimentError, ExecutorError, ResultsError) as exc:
        raise RunInputError(str(exc)) from None
    return SweepOutcome(results_csv=Path(result.results), total=result.total, skipped=result.skipped,
                        ran=result.ran, errors=result.errors)


def load_results(csv: str | os.PathLike) -> pd.DataFrame:
    """A sweep's results CSV as a DataFrame, read by the rules `report` uses (one row per run,
    the last of repeated rows, a partial last line left out); columns as results.csv.

    Numbers are typed: instance and seed int, driving_time_s, wall_time_s and the planning
    times float [s] (NaN where empty), steps float, collision bool.
    """
    from igp2_sumo.experiments.results import RESULT_COLUMNS, ResultsError, read_results

    try:
        table = read_results(Path(csv))
    except ResultsError as exc:
        raise RunInputError(str(exc)) from None
    frame = pd.DataFrame(list(table.rows), columns=list(RESULT_COLUMNS))
    for column in ("instance", "seed"):
        frame[column] = frame[column].astype(int)
    for column in ("driving_time_s", "steps", "wall_time_s", "planning_time_mean_s", "planning_time_max_s"):
        frame[column] = pd.to_numeric(frame[column].replace("", None), errors="coerce").astype(float)
    frame["collision"] = frame["collision"] == "true"
    return frame
