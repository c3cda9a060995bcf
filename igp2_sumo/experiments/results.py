"""results.csv of a sweep: one line per finished run, appended atomically, read back for resuming and reports.

Each row is one physical line (fields never contain a newline) written with a single
`os.write` on an O_APPEND descriptor and fsync'd, so a sweep killed at any moment leaves at
most a trailing partial line, which the next opening drops. One sweep at a time holds an
exclusive lock on the file. `read_results` is the one reader of the file, for the sweep and
for `report`: checked rows, one per run.
"""

from __future__ import annotations

import csv
import errno
import fcntl
import io
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Mapping

#: The fixed column order of results.csv.
RESULT_COLUMNS = ("experiment", "config", "scenario", "planner", "instance", "seed", "param_hash", "outcome",
                  "driving_time_s", "collision", "error", "steps", "wall_time_s", "planning_time_mean_s",
                  "planning_time_max_s", "host")
#: The columns that identify a run: a row with the same values is not run again.
KEY_COLUMNS = ("config", "planner", "instance", "seed", "param_hash")
#: The columns that depend only on the run's inputs (identical for a repeated deterministic run).
OUTCOME_COLUMNS = ("outcome", "driving_time_s", "collision", "steps")
#: The outcomes a run can end with (as run.OUTCOMES, which imports SUMO: not imported here).
OUTCOMES = ("reached", "collision", "off_route", "stuck", "timeout", "error")
#: Columns holding a number, or nothing (a run that broke before it measured them).
NUMBER_COLUMNS = ("steps", "wall_time_s", "planning_time_mean_s", "planning_time_max_s")

RunKey = tuple[str, str, str, str, str]


class ResultsError(Exception):
    """results.csv cannot be used (other columns, locked by another sweep, unreadable); one line."""


def _clean(value) -> str:
    """A field as text on one line (None -> empty)."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    return " ".join(str(value).split()) if isinstance(value, str) else str(value)


def format_row(row: Mapping[str, object]) -> str:
    """One complete CSV line (with its newline) of `row` in RESULT_COLUMNS order."""
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="\n").writerow([_clean(row.get(c)) for c in RESULT_COLUMNS])
    return buffer.getvalue()


def row_key(row: Mapping[str, object]) -> RunKey:
    """The resume key (config, planner, instance, seed, param_hash) of a row, as text."""
    return tuple(_clean(row.get(c)) for c in KEY_COLUMNS)  # type: ignore[return-value]


def run_dir_name(scenario: str, planner: str, instance, seed, param_hash: str) -> str:
    """The artifacts folder name of one run: '<scenario>__<planner>__i<K>__s<seed>__<param_hash>'."""
    safe = "".join(ch if ch.isalnum() or ch in "-_." else "-" for ch in str(scenario))
    return f"{safe}__{planner}__i{instance}__s{seed}__{param_hash}"


def _header_line() -> str:
    return ",".join(RESULT_COLUMNS) + "\n"


def repair(path: Path) -> bool:
    """Drop a trailing partial line (a write cut by a kill); True when something was dropped."""
    with open(path, "rb+") as handle:
        handle.seek(0, os.SEEK_END)
        size = handle.tell()
        if size == 0:
            return False
        handle.seek(size - 1)
        if handle.read(1) == b"\n":
            return False
        # Find the last newline by reading backwards in blocks.
        end, keep = size, 0
        while end > 0:
            start = max(0, end - 65536)
            handle.seek(start)
            block = handle.read(end - start)
            index = block.rfind(b"\n")
            if index >= 0:
                keep = start + index + 1
                break
            end = start
        handle.truncate(keep)
        handle.flush()
        os.fsync(handle.fileno())
    return True


@dataclass(frozen=True)
class ResultsTable:
    """The rows of a results file read by the sweep's rules: complete lines, checked, one row per key."""

    rows: tuple[dict[str, str], ...]              # in file order of each key's last row
    partial_line: int | None = None               # line number of a dropped partial last line
    replaced: tuple[tuple[RunKey, int, int], ...] = ()   # (key, earlier line, later line) per replaced row

    def warnings(self, path) -> list[str]:
        """One line per thing a reader should know: a dropped partial line, rows replaced by later ones."""
        lines = []
        if self.partial_line is not None:
            lines.append(f"{path}: line {self.partial_line} is incomplete (a sweep was killed while writing it, "
                         f"or is writing it now); ignored, as the next sweep would drop it")
        if self.replaced:
            key, earlier, later = self.replaced[0]
            count = len(self.replaced)
            more = f"; {count - 1} more" if count > 1 else ""
            lines.append(f"{path}: {count} {'row was' if count == 1 else 'rows were'} replaced by a later row of "
                         f"the same run, which counts (line {later} replaces line {earlier}: {' '.join(key)}{more})")
        return lines


def _number(text: str) -> bool:
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


def _integer(text: str) -> bool:
    try:
        int(text)
    except ValueError:
        return False
    return True


def _shown(text: str, limit: int = 40) -> str:
    """A field for an error message: quoted, cut to `limit` characters."""
    return repr(text if len(text) <= limit else text[:limit] + "...")


def row_problem(row: Mapping[str, str]) -> str | None:
    """Why `row` (text fields) is not a row the sweep writes, or None when it is."""
    for column in KEY_COLUMNS:
        if not row[column]:
            return f"empty {column}"
    for column in ("instance", "seed"):
        if not _integer(row[column]):
            return f"{column} {_shown(row[column])} is not an integer"
    if row["outcome"] not in OUTCOMES:
        return f"unknown outcome {_shown(row['outcome'])} (one of {', '.join(OUTCOMES)})"
    driving = row["driving_time_s"]
    if driving or row["outcome"] != "error":   # only a run that broke may have no driving time
        if not _number(driving) or float(driving) < 0:
            return f"driving_time_s {_shown(driving)} is not a number of seconds >= 0"
    if row["collision"].lower() not in ("true", "false"):
        return f"collision {_shown(row['collision'])} is neither true nor false"
    for column in NUMBER_COLUMNS:
        if row[column] and not _number(row[column]):
            return f"{column} {_shown(row[column])} is not a number"
    return None


def read_results(path: Path) -> ResultsTable:
    """The rows of a results file by the sweep's rules; ResultsError (file and line) for a malformed one.

    A trailing partial line (a write cut by a kill) is left out and reported in `partial_line`;
    when a run's key appears on several lines the last line counts, as `--retry-errors`
    replaces a run's row; blank lines are skipped. A missing or empty file has no rows.
    """
    path = Path(path)
    if not path.exists():
        return ResultsTable(())
    try:
        text = path.read_text()
    except UnicodeDecodeError:
        raise ResultsError(f"{path}: not a sweep results file (not text)") from None
    except OSError as exc:
        raise ResultsError(f"{path}: cannot read ({exc.strerror or exc})") from None
    lines = text.split("\n")
    partial = None
    if lines[-1]:
        partial = len(lines)
    lines.pop()   # after the last newline: empty, or the partial line
    if not lines:
        return ResultsTable((), partial)
    try:
        header = next(csv.reader([lines[0]]), [])
    except csv.Error as exc:
        raise ResultsError(f"{path}: not a sweep results file (line 1: {exc})") from None
    if tuple(header) != RESULT_COLUMNS:
        raise ResultsError(f"{path}: not a sweep results file (its columns are {','.join(header)[:120]})")
    rows: dict[RunKey, dict[str, str]] = {}
    line_of: dict[RunKey, int] = {}
    replaced = []
    for number, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        try:
            fields = next(csv.reader([line]))
        except csv.Error as exc:
            raise ResultsError(f"{path}: line {number}: not a CSV row ({exc}); fix or delete the line") from None
        if len(fields) != len(RESULT_COLUMNS):
            raise ResultsError(f"{path}: line {number}: {len(fields)} fields where a results row has "
                               f"{len(RESULT_COLUMNS)}; fix or delete the line")
        row = dict(zip(RESULT_COLUMNS, fields))
        problem = row_problem(row)
        if problem:
            raise ResultsError(f"{path}: line {number}: {problem}; fix or delete the line")
        key = row_key(row)
        if key in rows:
            replaced.append((key, line_of[key], number))
            del rows[key]   # the later row takes the earlier one's place at the end
        rows[key] = row
        line_of[key] = number
    return ResultsTable(tuple(rows.values()), partial, tuple(replaced))


def read_rows(path: Path) -> list[dict[str, str]]:
    """The rows of a results file (`read_results`: checked, one per run, a partial last line ignored)."""
    return list(read_results(path).rows)


class ResultsFile:
    """results.csv opened for appending by one sweep: `done` keys, `append(row)`, `drop(keys)`, `close()`.

    The sweep holds an exclusive lock on `<results>.lock` while the file is open, so two sweeps
    never write to the same results file.
    """

    def __init__(self, path: Path):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fd: int | None = None
        self._lock_fd: int | None = os.open(self.path.with_name(self.path.name + ".lock"), os.O_RDWR | os.O_CREAT,
                                            0o644)
        try:
            fcntl.flock(self._lock_fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            self.close()
            if exc.errno in (errno.EAGAIN, errno.EACCES, errno.EWOULDBLOCK):
                raise ResultsError(f"{self.path}: another sweep is writing to this file") from None
            raise
        try:
            self._open()
        except Exception:
            self.close()
            raise

    def _open(self) -> None:
        self._fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_APPEND, 0o644)
        self.repaired = repair(self.path)
        if os.fstat(self._fd).st_size == 0:
            self._write(_header_line())
        self.rows = read_rows(self.path)
        self.done: set[RunKey] = {row_key(r) for r in self.rows}

    def _write(self, line: str) -> None:
        data = line.encode()
        written = os.write(self._fd, data)
        if written != len(data):  # a short write would leave a partial line: cut it off again
            repair(self.path)
            raise ResultsError(f"{self.path}: short write ({written} of {len(data)} bytes)")
        os.fsync(self._fd)

    def append(self, row: Mapping[str, object]) -> None:
        """Write one row as one line, flushed to disk; its key then counts as done."""
        self._write(format_row(row))
        self.done.add(row_key(row))

    def drop(self, keys: Iterable[RunKey]) -> int:
        """Rewrite the file without the rows whose key is in `keys` (temp file + rename); count dropped."""
        drop = set(keys)
        kept = [r for r in self.rows if row_key(r) not in drop]
        if len(kept) == len(self.rows):
            return 0
        tmp = self.path.with_name(self.path.name + ".tmp")
        with open(tmp, "w") as handle:
            handle.write(_header_line())
            handle.writelines(format_row(r) for r in kept)
            handle.flush()
            os.fsync(handle.fileno())
        os.close(self._fd)
        tmp.replace(self.path)
        dropped = len(self.rows) - len(kept)
        self._open()
        return dropped

    def close(self) -> None:
        """Close the file and release the lock."""
        for name in ("_fd", "_lock_fd"):
            fd = getattr(self, name, None)
            if fd is not None:
                os.close(fd)
                setattr(self, name, None)

    def __enter__(self) -> "ResultsFile":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
