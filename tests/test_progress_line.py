"""`igp2-sumo run`'s progress line: drawn on a terminal, absent from logs and pipes.

The CLI runs as a real subprocess with its stderr on a pseudo-terminal (`pty`) or on a pipe.
"""

from __future__ import annotations

import os
import pty
import subprocess
import sys
import threading
from pathlib import Path

from conftest import read_terminal

REPO = Path(__file__).resolve().parents[1]
RUN = [sys.executable, "-m", "igp2_sumo.cli", "run", str(REPO / "experiments" / "s2.sumocfg"), "--planner", "cvel",
       "--no-explanations"]


def run_with_terminal_stderr(out: Path) -> tuple[int, str, str]:
    """Exit code, stdout and what the terminal showed on stderr."""
    master, slave = pty.openpty()
    proc = subprocess.Popen([*RUN, "--out", str(out)], stdout=subprocess.PIPE, stderr=slave, cwd=REPO)
    os.close(slave)
    shown = bytearray()

    def read() -> None:
        shown.extend(read_terminal(master))

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    stdout, _ = proc.communicate(timeout=300)
    reader.join(timeout=10)
    os.close(master)
    return proc.returncode, stdout.decode(), shown.decode(errors="replace")


def test_a_terminal_shows_time_speed_macro_action_and_planning_time(tmp_path):
    code, stdout, shown = run_with_terminal_stderr(tmp_path / "tty")
    assert code == 0, shown
    assert stdout.startswith("reached")
    lines = [part for part in shown.split("\r") if part.strip(" \x1b[K\n")]
    assert lines, shown
    assert any("t=" in line and "m/s" in line and "planning" in line and " ms " in line for line in lines), shown
    # the macro actions named are the ones steps.csv records
    steps = (tmp_path / "tty" / "steps.csv").read_text().splitlines()[1:]
    actions = {row.split(",")[6] for row in steps}
    assert any(action in line for line in lines for action in actions), (shown, actions)
    # the line is erased at the end: the terminal's last output is the erase sequence
    assert shown.rstrip("\n").endswith("\r\x1b[K")


def test_no_progress_line_when_stderr_is_not_a_terminal(tmp_path):
    result = subprocess.run([*RUN, "--out", str(tmp_path / "pipe")], capture_output=True, cwd=REPO)
    assert result.returncode == 0
    assert result.stderr == b""
    assert b"\r" not in result.stdout and b"\x1b" not in result.stdout
    assert result.stdout.decode().startswith("reached")
