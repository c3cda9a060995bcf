"""The files one run writes: summary.json, steps.csv (per step) and goals.csv (per planning step).

steps.csv carries the commanded ego centre and SUMO's reported front bumper (and the centre
derived from it) so the front/centre conversion can be checked; it holds no wall-clock values,
so identical runs write identical files.
"""

from __future__ import annotations

import csv
import io
import json
import math
import time
from pathlib import Path

import numpy as np

STEP_COLUMNS = ("time", "x", "y", "heading", "speed", "acceleration", "macro_action", "maneuver",
                "sumo_front_x", "sumo_front_y", "sumo_x", "sumo_y", "position_error", "sumo_lane")
GOAL_COLUMNS = ("time", "vehicle", "goal", "goal_x", "goal_y", "probability", "is_true_goal",
                "true_goal_edge", "goal_edge")


def default_out_dir(config: Path, planner: str, seed: int, instance: int | None, root: Path = Path("runs")) -> Path:
    """runs/<config-stem>-<planner>-s<seed>-i<instance>-<timestamp>, made unique with a suffix."""
    stamp = time.strftime("%Y%m%d-%H%M%S")
    base = root / f"{Path(config).stem}-{planner}-s{seed}-i{instance or 0}-{stamp}"
    candidate, n = base, 1
    while candidate.exists():
        n += 1
        candidate = base.with_name(f"{base.name}-{n}")
    return candidate


def _num(value: float | None, digits: int = 6) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return ""
    return f"{value:.6f}" if digits == 6 else f"{value:.{digits}f}"


class CsvTable:
    """A CSV file written row by row (header first); close() flushes it."""

    def __init__(self, path: Path, columns: tuple[str, ...]):
        self.path = path
        self.columns = columns
        self._handle = open(path, "w", newline="")
        self._writer = csv.writer(self._handle)
        self._writer.writerow(columns)
        self.rows = 0

    def write(self, row: dict) -> None:
        self._writer.writerow([row.get(c, "") for c in self.columns])
        self.rows += 1

    def write_line(self, line: str) -> None:
        """One row already formatted as csv.writer would (fields, commas, "\\r\\n")."""
        self._handle.write(line)
        self.rows += 1

    def close(self) -> None:
        if not self._handle.closed:
            self._handle.close()


def step_values(time_s: float, state, macro_action: str, maneuver: str, sumo_sample) -> tuple:
    """One steps.csv row's values in STEP_COLUMNS order: the commanded ego centre [m, rad, m/s,
    m/s^2] and SUMO's view of the ego (front bumper, the centre derived from it, their distance
    to the commanded centre [m], its lane); None for the SUMO columns when there is no sample."""
    position = state.position
    px, py = float(position[0]), float(position[1])
    ego = (time_s, px, py, state.heading, state.speed, state.acceleration, macro_action, maneuver)
    if sumo_sample is None:
        return ego + (None, None, None, None, None, None)
    fx, fy = sumo_sample.front
    heading = sumo_sample.heading
    half = 0.5 * sumo_sample.length
    cx = float(fx) - half * math.cos(heading)     # = centre_from_front(front, heading, length)
    cy = float(fy) - half * math.sin(heading)
    return ego + (fx, fy, cx, cy, float(np.hypot(cx - px, cy - py)), sumo_sample.lane_id)


#: A steps.csv line of finite numbers and plain texts (csv.writer's excel dialect), in one format operation.
_STEP_LINE = "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%s,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%s\r\n"
#: Characters that make csv.writer quote a field.
_QUOTED = (",", '"', "\r", "\n")
_plain_texts: set = set()
_line_buffer = io.StringIO()
_line_writer = csv.writer(_line_buffer)


def _plain(text) -> bool:
    """Whether csv.writer writes this text field as it is (no quotes)."""
    if text in _plain_texts:
        return True
    if not isinstance(text, str) or any(c in text for c in _QUOTED):
        return False
    if len(_plain_texts) < 10000:
        _plain_texts.add(text)
    return True


def step_line(values: tuple) -> str:
    """The steps.csv line of step_values' tuple: numbers with 6 decimals (the time with 3), a
    non-finite number or a missing SUMO value as an empty field, texts quoted as csv.writer does.

    Every step writes one, so rows of finite numbers and plain texts (every row in practice)
    take one format operation; the rest go through csv.writer with the same text.
    """
    try:
        # (a non-finite value makes the sum non-finite; a missing one raises TypeError)
        if (math.isfinite(sum(values[:6]) + sum(values[8:13])) and _plain(values[6]) and _plain(values[7])
                and _plain(values[13])):
            return _STEP_LINE % values
    except (TypeError, ValueError):
        pass
    fields = [_num(values[0], 3), *(_num(v) for v in values[1:6]), values[6], values[7],
              *(_num(v) for v in values[8:13]), values[13] if values[13] is not None else ""]
    _line_buffer.seek(0)
    _line_buffer.truncate()
    _line_writer.writerow(fields)
    return _line_buffer.getvalue()


class StepTable(CsvTable):
    """steps.csv: `add` keeps each step's values and the rows are formatted and written by
    `flush` (at close, or every `flush_rows` rows), off the per-step loop: formatting a row
    took about as long as SUMO's step. A run that ends with a Python exception still writes
    every row (run_episode closes the table in `finally`); a crash of the process itself
    loses the rows not flushed yet.
    """

    def __init__(self, path: Path, columns: tuple[str, ...] = STEP_COLUMNS, flush_rows: int = 6000):
        super().__init__(path, columns)
        self.flush_rows = int(flush_rows)
        self._pending: list[tuple] = []

    def add(self, time_s: float, state, macro_action: str, maneuver: str, sumo_sample) -> None:
        """The row of one step (the objects must not change afterwards: the bridge makes new ones
        every step)."""
        pending = self._pending
        pending.append((time_s, state, macro_action, maneuver, sumo_sample))
        if len(pending) >= self.flush_rows:
            self.flush()

    def flush(self) -> None:
        pending, self._pending = self._pending, []
        for row in pending:
            self.write_line(step_line(step_values(*row)))

    def close(self) -> None:
        if not self._handle.closed:
            self.flush()
        super().close()


class GoalTable(CsvTable):
    """goals.csv: `add` keeps the values of a row and the rows are formatted and written at
    close (or every `flush_rows` rows), off the per-step loop, as StepTable does."""

    def __init__(self, path: Path, columns: tuple[str, ...] = GOAL_COLUMNS, flush_rows: int = 20000):
        super().__init__(path, columns)
        self.flush_rows = int(flush_rows)
        self._pending: list[tuple] = []

    def add(self, time_s: float, vehicle, goal: str, x: float, y: float, probability: float, is_true: bool,
            true_edge: str, goal_edge: str) -> None:
        pending = self._pending
        pending.append((time_s, vehicle, goal, x, y, probability, is_true, true_edge, goal_edge))
        if len(pending) >= self.flush_rows:
            self.flush()

    def flush(self) -> None:
        pending, self._pending = self._pending, []
        for time_s, vehicle, goal, x, y, probability, is_true, true_edge, goal_edge in pending:
            self.write({"time": f"{time_s:.3f}", "vehicle": vehicle, "goal": goal, "goal_x": f"{x:.3f}",
                        "goal_y": f"{y:.3f}", "probability": f"{probability:.6f}",
                        "is_true_goal": "true" if is_true else "false", "true_goal_edge": true_edge,
                        "goal_edge": goal_edge})

    def close(self) -> None:
        if not self._handle.closed:
            self.flush()
        super().close()


def timing_stats(values: list[float]) -> dict:
    """{median, p95, max} [s] of a list of durations (zeros when empty)."""
    if not values:
        return {"median": 0.0, "p95": 0.0, "max": 0.0}
    arr = np.asarray(values, dtype=float)
    return {"median": float(np.median(arr)), "p95": float(np.percentile(arr, 95)), "max": float(arr.max())}


def write_json(path: Path, data: dict) -> None:
    """Write JSON atomically (a crash never leaves half a summary)."""
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(data, indent=2, sort_keys=False) + "\n")
    tmp.replace(path)
