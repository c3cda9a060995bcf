"""`igp2-sumo sweep`: run the grid of an experiment file (TOML) and append one results.csv row per run.

The grid is configs x planners x instances x seeds with one set of parameter overrides. Runs
already in results.csv (same config, planner, instance, seed and param_hash) are skipped, so
repeating the command resumes a sweep that was stopped or killed. See README "Sweeps and
reports" for the experiment file.
"""

from __future__ import annotations

import dataclasses
import difflib
import glob
import hashlib
import json
import math
import os
import sys
import threading
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

from tqdm import tqdm

from igp2_sumo.experiments.executors import (DEFAULT_TIMEOUT, RUN_OUTPUTS, DaskExecutor, Executor, LocalExecutor,
                                             RunSpec, check_scheduler_address)
from igp2_sumo.experiments.results import ResultsError, ResultsFile, read_rows, row_key, run_dir_name
from igp2_sumo.planning.predictors import planner_label

#: Top-level keys of an experiment file.
EXPERIMENT_KEYS = ("name", "description", "configs", "planners", "instances", "seeds", "max_time", "timeout",
                   "outputs", "overrides")


class ExperimentError(Exception):
    """The experiment file is missing or malformed; the message names the file (one line)."""


@dataclass(frozen=True)
class Experiment:
    """A parsed experiment file: the grid of runs and what every run shares."""

    path: Path                      # the TOML file
    name: str
    configs: tuple[str, ...]        # relative to the TOML's folder, globs expanded, in file order
    planners: tuple[str, ...]
    instances: tuple[int, ...]
    seeds: tuple[int, ...]
    overrides: tuple[tuple[str, str], ...] = ()
    max_time: float | None = None   # [s] simulated time per run; None: each config's end
    timeout: float = DEFAULT_TIMEOUT   # [s] wall clock per run
    description: str = ""
    param_hash: str = ""
    scenarios: tuple[tuple[str, str], ...] = ()   # (config, scenario) where the file names the scenario
    factories: tuple[tuple[str, str], ...] = ()   # (plugin planner as named, its factory with the file's path resolved)
    outputs: tuple[str, ...] | None = None    # of RUN_OUTPUTS; None: all with --artifacts, none without

    @property
    def folder(self) -> Path:
        return self.path.parent

    def runs(self, artifacts: Path | None = None, timeout: float | None = None,
             agent_factory: str | None = None) -> list[RunSpec]:
        """Every run of the grid, instance-major (a partial sweep covers every cell evenly), no duplicates.

        Without `artifacts` the runs compute none of RUN_OUTPUTS (nobody keeps them) unless the
        experiment's `outputs` names them."""
        specs: dict[tuple, RunSpec] = {}
        outputs = self.outputs if self.outputs is not None else (RUN_OUTPUTS if artifacts is not None else ())
        labels = unique_scenario_names(self.configs, dict(self.scenarios))
        factories = dict(self.factories)
        for instance in self.instances:
            for seed in self.seeds:
                for config in self.configs:
                    scenario = labels[config]
                    for planner in self.planners:
                        folder = None
                        if artifacts is not None:
                            name = run_dir_name(scenario, planner_label(planner), instance, seed, self.param_hash)
                            folder = str(Path(artifacts).resolve() / name)
                        spec = RunSpec(experiment=self.name, config=config,
                                       config_path=str((self.folder / config).resolve()), scenario=scenario,
                                       planner=planner, instance=instance, seed=seed, param_hash=self.param_hash,
                                       overrides=self.overrides, max_time=self.max_time,
                                       timeout=float(timeout if timeout is not None else self.timeout),
                                       artifacts=folder, agent_factory=factories.get(planner, agent_factory),
                                       outputs=outputs)
                        specs.setdefault(spec.key, spec)
        return list(specs.values())


def scenario_name(config: str) -> str:
    """The scenario label of a config: its path without '.sumocfg' ('s1', 'town1/route_03')."""
    path = Path(config)
    if path.is_absolute() or ".." in path.parts:
        return path.name.removesuffix(".sumocfg")
    text = path.as_posix()
    return text[: -len(".sumocfg")] if text.endswith(".sumocfg") else text


def unique_scenario_names(configs, labels: dict[str, str] | None = None) -> dict[str, str]:
    """Scenario label per config: the experiment's own label, else `scenario_name`, with the
    parent folders of the config added where two configs would share a label (absolute paths
    to town1/route_01 and town2/route_01), so their rows and artifact folders stay apart."""
    labels = labels or {}
    names = {config: labels.get(config) or scenario_name(config) for config in configs}
    clashing = [c for c in configs if c not in labels and sum(n == names[c] for n in names.values()) > 1]
    for config in clashing:
        parts = Path(config).with_suffix("").parts
        for depth in range(2, len(parts) + 1):
            name = "/".join(parts[-depth:])
            if all(name != "/".join(Path(other).with_suffix("").parts[-depth:]) for other in clashing if other != config):
                names[config] = name
                break
    return names


# -- reading the experiment file -------------------------------------------------------------
def _fail(path: Path, message: str) -> ExperimentError:
    return ExperimentError(f"{path}: {message}")


def _int_list(path: Path, key: str, value: Any, default: tuple[int, ...]) -> tuple[int, ...]:
    """An int, a list of ints, or a range table {start, stop[, step]} (stop exclusive); all >= 0."""
    items = _int_items(path, key, value, default)
    negative = [v for v in items if v < 0]
    if negative:
        raise _fail(path, f"{key}: must be >= 0, got {negative[0]}")
    return items


def _int_items(path: Path, key: str, value: Any, default: tuple[int, ...]) -> tuple[int, ...]:
    if value is None:
        return default
    if isinstance(value, bool):
        raise _fail(path, f"{key}: expected integers, got {value!r}")
    if isinstance(value, int):
        return (value,)
    if isinstance(value, list):
        if not value or not all(isinstance(v, int) and not isinstance(v, bool) for v in value):
            raise _fail(path, f"{key}: expected a non-empty list of integers, got {value!r}")
        return tuple(dict.fromkeys(value))
    if isinstance(value, dict):
        unknown = set(value) - {"start", "stop", "step"}
        if unknown or "stop" not in value:
            raise _fail(path, f"{key}: a range is {{start = A, stop = B, step = C}} with B exclusive, "
                              f"got {value!r}")
        start, stop, step = value.get("start", 0), value["stop"], value.get("step", 1)
        if not all(isinstance(v, int) and not isinstance(v, bool) for v in (start, stop, step)) or step == 0:
            raise _fail(path, f"{key}: start, stop and step must be integers (step not 0), got {value!r}")
        items = tuple(range(start, stop, step))
        if not items:
            raise _fail(path, f"{key}: the range {start}..{stop} (step {step}) is empty")
        return items
    raise _fail(path, f"{key}: expected an integer, a list or {{start, stop}}, got {type(value).__name__}")


def _format_value(value: Any) -> str:
    """A TOML value as the text of a `--set` override (lists become comma-separated tuples)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, list):
        return ",".join(_format_value(v) for v in value)
    return str(value)


def _flatten(table: dict, prefix: str = "") -> dict[str, Any]:
    """Nested tables (TOML's dotted keys) -> {'section.key': value}."""
    flat: dict[str, Any] = {}
    for key, value in table.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            flat.update(_flatten(value, name + "."))
        else:
            flat[name] = value
    return flat


def _canonical_overrides(path: Path, overrides: dict[str, str]) -> dict[str, Any]:
    """Check the overrides against the run parameters; {full.dotted.key: typed value} for hashing."""
    from igp2_sumo.experiments.parameters import ParameterError, apply_overrides, as_dict, default_run_parameters

    defaults = default_run_parameters()
    try:
        params = apply_overrides(defaults, overrides)
    except ParameterError as exc:
        raise _fail(path, f"overrides: {exc}") from None
    sections = {f.name for f in dataclasses.fields(params)}
    canonical: dict[str, Any] = {}
    for key, text in overrides.items():
        parts = key.split(".")
        if parts[0] not in sections:
            parts = ["planner", *parts]   # the planner's sections may be named without 'planner.'
        value: Any = params
        try:
            for part in parts:
                value = getattr(value, part)
            canonical[".".join(parts)] = as_dict(value)
        except AttributeError:
            canonical[key] = text
    return canonical


def parameter_hash(canonical_overrides: dict[str, Any], max_time: float | None) -> str:
    """10 hex digits identifying the overrides (typed, so 50 and 50.0 agree) and max_time [s]."""
    data = dict(canonical_overrides)
    if max_time is not None:
        data["run.max_time"] = float(max_time)
    text = json.dumps(data, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:10]


def _expand_configs(path: Path, entries: Any) -> tuple[tuple[str, ...], tuple[tuple[str, str], ...]]:
    """(configs, (config, scenario) labels) from strings (paths or globs) and {path, scenario} tables."""
    if isinstance(entries, (str, dict)):
        entries = [entries]
    if not isinstance(entries, list) or not entries:
        raise _fail(path, "configs: expected a non-empty list of .sumocfg paths (relative to this file)")
    folder = path.parent
    found: list[str] = []
    labels: list[tuple[str, str]] = []
    for entry in entries:
        scenario = None
        if isinstance(entry, dict):
            unknown = set(entry) - {"path", "scenario"}
            if unknown or not isinstance(entry.get("path"), str) or not isinstance(entry.get("scenario", ""), str):
                raise _fail(path, f"configs: a table entry is {{path = \"x.sumocfg\", scenario = \"name\"}}, "
                                  f"got {entry!r}")
            entry, scenario = entry["path"], entry.get("scenario") or None
        if not isinstance(entry, str) or not entry:
            raise _fail(path, f"configs: expected .sumocfg paths, got {entry!r}")
        if glob.has_magic(entry):
            if scenario:
                raise _fail(path, f"configs: {entry!r}: a glob cannot have one scenario name")
            matches = sorted(m for m in glob.glob(entry, root_dir=folder, recursive=True) if m.endswith(".sumocfg"))
            if not matches:
                raise _fail(path, f"configs: {entry!r} matches no .sumocfg under {folder}")
            found.extend(Path(m).as_posix() for m in matches)
        else:
            if not (folder / entry).is_file():
                raise _fail(path, f"configs: {entry} not found (looked for {folder / entry})")
            config = Path(entry).as_posix()
            found.append(config)
            if scenario:
                if "," in scenario:
                    raise _fail(path, f"configs: scenario names cannot contain commas, got {scenario!r}")
                labels.append((config, scenario))
    return tuple(dict.fromkeys(found)), tuple(labels)


def _positive(path: Path, key: str, value: Any) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0 or not math.isfinite(value):
        raise _fail(path, f"{key}: expected a number > 0 [s], got {value!r}")
    return float(value)


def _plugin_factory(path: Path, planner: str) -> str:
    """A plugin planner's factory with a file relative to the experiment's folder made absolute;
    imported once here so that a broken one is an error before any run starts."""
    from igp2_sumo.experiments.run import RunInputError, load_agent_factory

    target, _, function = planner.rpartition(":")
    spec = f"{(path.parent / target).resolve()}:{function}" if target.endswith(".py") else planner
    try:
        load_agent_factory(spec)
    except RunInputError as exc:
        raise _fail(path, f"planners: {exc}") from None
    return spec


def _outputs(path: Path, value: Any) -> tuple[str, ...] | None:
    """The experiment's `outputs`: a list of RUN_OUTPUTS names (may be empty), or None when absent."""
    if value is None:
        return None
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise _fail(path, f"outputs: expected a list of {', '.join(map(repr, RUN_OUTPUTS))}, got {value!r}")
    unknown = [v for v in value if v not in RUN_OUTPUTS]
    if unknown:
        raise _fail(path, f"outputs: unknown output {unknown[0]!r} (choose from {', '.join(RUN_OUTPUTS)})")
    return tuple(dict.fromkeys(value))


def load_experiment(path) -> Experiment:
    """Read and check an experiment file; ExperimentError names the file and the problem."""
    path = Path(path)
    try:
        with open(path, "rb") as handle:
            data = tomllib.load(handle)
    except FileNotFoundError:
        raise _fail(path, "experiment file not found") from None
    except IsADirectoryError:
        raise _fail(path, "is a folder, not an experiment file") from None
    except tomllib.TOMLDecodeError as exc:
        raise _fail(path, f"not valid TOML: {exc}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise _fail(path, f"cannot read: {exc}") from None
    return experiment_from_data(data, path)


def experiment_from_data(data: dict, path) -> Experiment:
    """Check an experiment's keys as read from `path` (its folder anchors relative configs)."""
    from igp2_sumo.experiments.run import PLANNERS
    from igp2_sumo.planning.predictors import is_plugin_planner

    path = Path(path).resolve()
    unknown = [k for k in data if k not in EXPERIMENT_KEYS]
    if unknown:
        close = difflib.get_close_matches(unknown[0], EXPERIMENT_KEYS, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise _fail(path, f"unknown key {unknown[0]!r}{hint}; keys are {', '.join(EXPERIMENT_KEYS)}")
    for required in ("configs", "planners"):
        if required not in data:
            raise _fail(path, f"missing {required!r}")
    name = data.get("name", path.stem)
    if not isinstance(name, str) or not name.strip() or "," in name:
        raise _fail(path, f"name: expected a non-empty string without commas, got {name!r}")
    planners = data["planners"]
    if isinstance(planners, str):
        planners = [planners]
    if not isinstance(planners, list) or not planners:
        raise _fail(path, "planners: expected a non-empty list of planner names")
    factories = {}
    for planner in planners:
        if not isinstance(planner, str):
            raise _fail(path, f"planners: expected planner names, got {planner!r}")
        if is_plugin_planner(planner):
            factories[planner] = _plugin_factory(path, planner)
        elif planner not in PLANNERS:
            raise _fail(path, f"planners: unknown planner {planner!r} (choose from {', '.join(PLANNERS)}, or "
                              f"your own as 'package.module:factory' or 'path/file.py:factory')")
    overrides_table = data.get("overrides", {})
    if not isinstance(overrides_table, dict):
        raise _fail(path, "overrides: expected a table of section.key = value")
    flat = _flatten(overrides_table)
    for key, value in flat.items():
        items = value if isinstance(value, list) else [value]
        if not all(isinstance(v, (str, int, float, bool)) for v in items):
            raise _fail(path, f"overrides: {key}: expected a string, number, boolean or list of them")
    overrides = {k: _format_value(v) for k, v in sorted(flat.items())}
    max_time = _positive(path, "max_time", data.get("max_time"))
    timeout = _positive(path, "timeout", data.get("timeout")) or DEFAULT_TIMEOUT
    description = data.get("description", "")
    if not isinstance(description, str):
        raise _fail(path, "description: expected a string")
    outputs = _outputs(path, data.get("outputs"))
    canonical = _canonical_overrides(path, overrides)
    configs, labels = _expand_configs(path, data["configs"])
    return Experiment(path=path, name=name.strip(), configs=configs, scenarios=labels,
                      planners=tuple(dict.fromkeys(planners)),
                      instances=_int_list(path, "instances", data.get("instances"), (0,)),
                      seeds=_int_list(path, "seeds", data.get("seeds"), (0,)),
                      overrides=tuple(overrides.items()), max_time=max_time, timeout=timeout,
                      description=description, param_hash=parameter_hash(canonical, max_time),
                      factories=tuple(factories.items()), outputs=outputs)


# -- progress --------------------------------------------------------------------------------
def _columns(stream: TextIO) -> int:
    """The width of the terminal `stream` writes to (100 when it tells none)."""
    try:
        return os.get_terminal_size(stream.fileno()).columns or 100
    except (AttributeError, OSError, ValueError):
        return 100


class Progress:
    """The sweep's progress bar on stderr (tqdm): done / failed / left, elapsed time and ETA.

    On a terminal a thread redraws the bar every REFRESH seconds, so elapsed time and ETA move
    while runs are in flight. Elsewhere (a log file, a pipe) there are no carriage returns or
    escape codes: the same line is printed whole, at most every LOG_PERIOD seconds and at the end.
    """

    REFRESH = 1.0        # [s] redraw period on a terminal
    LOG_PERIOD = 10.0    # [s] least time between two lines elsewhere
    FORMAT = ("{percentage:3.0f}%|{bar:24}| {n_fmt}/{total_fmt} done{postfix}, "
              "elapsed {elapsed}, ETA {remaining}")

    def __init__(self, total: int, stream: TextIO | None = None, enabled: bool = True):
        self.total = total
        self.done = 0
        self.failed = 0
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.started = time.monotonic()
        self._last_plain = -math.inf
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._bar: tqdm | None = None
        self._thread: threading.Thread | None = None

    def _counts(self) -> str:
        return f"{self.failed} failed, {self.total - self.done} left"

    def line(self) -> str:
        """The bar as one line of text."""
        return tqdm.format_meter(self.done, self.total, time.monotonic() - self.started,
                                 bar_format=self.FORMAT, postfix=self._counts(), ascii=True)

    def start(self) -> None:
        if not self.enabled:
            return
        if not self.tty:
            self._plain(force=True)
            return
        # smoothing=0: the ETA is from the mean time per run so far, not from the last few
        self._bar = tqdm(total=self.total, file=self.stream, bar_format=self.FORMAT, smoothing=0,
                         ncols=_columns(self.stream), mininterval=0, leave=True)
        self._bar.set_postfix_str(self._counts(), refresh=True)
        self._thread = threading.Thread(target=self._tick, name="igp2-sweep-progress", daemon=True)
        self._thread.start()

    def _tick(self) -> None:
        while not self._stop.wait(self.REFRESH):
            with self._lock:
                if self._bar is not None:
                    self._bar.refresh()

    def _plain(self, force: bool = False) -> None:
        now = time.monotonic()
        if force or now - self._last_plain >= self.LOG_PERIOD or self.done == self.total:
            self.stream.write(self.line() + "\n")
            self.stream.flush()
            self._last_plain = now

    def update(self, failed: bool) -> None:
        with self._lock:
            self.done += 1
            self.failed += int(failed)
            if not self.enabled:
                return
            if self._bar is not None:
                self._bar.set_postfix_str(self._counts(), refresh=False)
                self._bar.update(1)
                self._bar.refresh()
            else:
                self._plain()

    def message(self, text: str) -> None:
        """Print a line above the bar."""
        if not self.enabled:
            return
        with self._lock:
            if self._bar is not None:
                self._bar.write(text, file=self.stream)
            else:
                self.stream.write(text + "\n")
                self.stream.flush()

    def close(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
        with self._lock:
            if self._bar is not None:
                self._bar.close()
                self._bar = None


# -- the sweep -------------------------------------------------------------------------------
@dataclass
class SweepResult:
    """What one `sweep` invocation did."""

    experiment: Experiment
    results: Path
    total: int          # runs in the grid
    skipped: int        # already in results.csv
    ran: int            # finished by this invocation
    errors: int         # of those, outcome "error"
    outcomes: dict


def default_results_path(experiment: Experiment) -> Path:
    """results/<experiment name>.csv in the current folder."""
    return Path("results") / f"{experiment.name}.csv"


def make_executor(workers: int | None = None, scheduler: str | None = None) -> Executor:
    """A DaskExecutor when a scheduler address is given, else a LocalExecutor with `workers` processes."""
    if scheduler:
        return DaskExecutor(scheduler)
    return LocalExecutor(workers)


def run_sweep(experiment_path, out=None, artifacts=None, workers: int | None = None, scheduler: str | None = None,
              timeout: float | None = None, retry_errors: bool = False, agent_factory: str | None = None,
              dry_run: bool = False, stream: TextIO | None = None, progress: bool = True) -> SweepResult:
    """Run the experiment's runs that results.csv does not hold yet; rows are appended as runs end.

    `experiment_path` is an experiment file or an Experiment already loaded."""
    stream = stream or sys.stderr
    experiment = experiment_path if isinstance(experiment_path, Experiment) else load_experiment(experiment_path)
    if agent_factory:
        target, sep, function = agent_factory.rpartition(":")
        if sep and target.endswith(".py"):   # the runs may start in another folder (Dask workers)
            agent_factory = f"{Path(target).resolve()}:{function}"
    results_path = Path(out) if out is not None else default_results_path(experiment)
    if results_path.is_dir() or str(out or "").endswith("/"):
        raise ResultsError(f"{results_path}: is a folder; --out takes the results CSV file, "
                           f"e.g. {results_path / (experiment.name + '.csv')}")
    specs = experiment.runs(artifacts=Path(artifacts) if artifacts is not None else None, timeout=timeout,
                            agent_factory=agent_factory)
    outcomes: dict[str, int] = {}
    if dry_run:
        return _dry_run(experiment, specs, results_path, retry_errors, stream)
    if scheduler:
        check_scheduler_address(scheduler)
    # Opened (and locked) by its resolved path: a second sweep writing to the same file through a
    # symbolic link takes the same lock and is refused.
    with ResultsFile(results_path.resolve()) as results:
        if results.repaired:
            print(f"igp2-sumo sweep: {results_path}: dropped a partial last line (a sweep was killed "
                  f"while writing)", file=stream)
        if retry_errors:
            wanted = {s.key for s in specs}
            dropped = results.drop(k for k in (row_key(r) for r in results.rows if r.get("outcome") == "error")
                                   if k in wanted)
            if dropped:
                print(f"igp2-sumo sweep: {results_path}: running {dropped} error run(s) again", file=stream)
        todo = [s for s in specs if s.key not in results.done]
        skipped = len(specs) - len(todo)
        if not todo:
            print(f"igp2-sumo sweep: {experiment.name}: {len(specs)} runs, {skipped} already in {results_path}, "
                  f"0 to run", file=stream)
            return SweepResult(experiment, results_path, len(specs), skipped, 0, 0, outcomes)
        executor = make_executor(workers, scheduler)
        bar = Progress(len(todo), stream, enabled=progress)
        errors = 0
        try:
            print(f"igp2-sumo sweep: {experiment.name}: {len(specs)} runs, {skipped} already in {results_path}, "
                  f"{len(todo)} to run on {executor.describe()}", file=stream, flush=True)
            bar.start()
            for spec, row in executor.run(todo):
                results.append(row)
                outcome = str(row.get("outcome"))
                outcomes[outcome] = outcomes.get(outcome, 0) + 1
                failed = outcome == "error"
                errors += failed
                if failed:
                    bar.message(f"igp2-sumo sweep: error: {spec.label()}: {row.get('error') or 'no message'}")
                bar.update(failed)
        finally:
            bar.close()
            executor.close()
        return SweepResult(experiment, results_path, len(specs), skipped, bar.done, errors, outcomes)


def _dry_run(experiment: Experiment, specs: list[RunSpec], results_path: Path, retry_errors: bool,
             stream: TextIO) -> SweepResult:
    """List the runs still to do without creating, locking or repairing the results file."""
    rows = read_rows(results_path)
    done = {row_key(r) for r in rows if not (retry_errors and r.get("outcome") == "error")}
    todo = [s for s in specs if s.key not in done]
    skipped = len(specs) - len(todo)
    print(f"igp2-sumo sweep: {experiment.name}: {len(specs)} runs, {skipped} already in {results_path}, "
          f"{len(todo)} to run" + (" (dry run)" if todo else ""), file=stream)
    for spec in todo:
        print(f"  {spec.label()} [{spec.config}, {spec.param_hash}]", file=stream)
    return SweepResult(experiment, results_path, len(specs), skipped, 0, 0, {})


def describe_result(result: SweepResult) -> str:
    """The one line the CLI prints at the end of a sweep."""
    counts = ", ".join(f"{k} {v}" for k, v in sorted(result.outcomes.items())) or "nothing new"
    return (f"{result.experiment.name}: ran {result.ran} of {result.total} runs ({result.skipped} were done): "
            f"{counts} -> {result.results}")
