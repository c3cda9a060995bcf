"""The code trees a benchmark compares: this checkout and a baseline revision's package side by side.

A baseline is a git revision (its `igp2_sumo` package extracted with `git archive`) or a folder
holding an `igp2_sumo` package. Both trees run with the same inputs (this checkout's
experiments/, networks/, routes/): a child process imports the package of its tree because
the tree comes first on PYTHONPATH.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
THIS_TREE = "this tree"


def export(rev: str, into: Path) -> Path:
    """The package of revision `rev` extracted into `into` (importable with PYTHONPATH)."""
    archive = subprocess.run(["git", "archive", rev, "igp2_sumo"], cwd=ROOT, capture_output=True)
    if archive.returncode != 0:
        raise SystemExit(f"git archive {rev}: {archive.stderr.decode().strip() or 'failed'}")
    subprocess.run(["tar", "-x", "-C", str(into)], input=archive.stdout, check=True)
    return into


def code_trees(baseline: str | None, tmp: Path) -> dict[str, Path]:
    """{name: package root}: the baseline first (when given), then this tree. A revision is
    exported into `tmp`/baseline; a folder is used as it is."""
    trees = {THIS_TREE: ROOT}
    if baseline and Path(baseline).is_dir():
        return {baseline: Path(baseline).resolve(), **trees}
    if baseline:
        base = tmp / "baseline"
        base.mkdir(parents=True, exist_ok=True)
        return {f"@{baseline[:8]}": export(baseline, base), **trees}
    return trees


def tree_env(code_root: Path) -> dict[str, str]:
    """The environment of a child process that imports `code_root`'s igp2_sumo package (run it
    with `python -P` when it is started with -m or -c: else the working folder comes first)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = str(code_root) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def check_imports(code_root: Path) -> None:
    """Exit with a message unless a child process with tree_env(code_root) imports that tree's package."""
    probe = subprocess.run([sys.executable, "-P", "-c", "import igp2_sumo, sys; sys.stdout.write(igp2_sumo.__file__)"],
                           env=tree_env(code_root), capture_output=True, text=True, cwd=ROOT)
    found = Path(probe.stdout.strip() or ".").resolve()
    if probe.returncode != 0 or Path(code_root).resolve() not in found.parents:
        raise SystemExit(f"{code_root}: a child process imports igp2_sumo from {found}, not from this tree "
                         f"({probe.stderr.strip()[-300:]})")
