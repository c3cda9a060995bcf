"""Whether this tree writes the same steps.csv and goals.csv as a baseline revision, run by run.

Each run is `igp2-sumo run` with the same arguments in both trees (`python -m igp2_sumo.cli`
in its own process, the tree's package first on the path, this checkout's experiment files),
then the two run folders' steps.csv and goals.csv are compared byte for byte. A refactor
that changes no behaviour passes on every run. Prints a table; exits 1 on any difference or
when a run of one tree fails where the other's does not.

    python benchmarks/check_identical.py --baseline REV [--runs "ARGS" ...] [--planner P] [--keep DIR]

A run is the argument string of one `igp2-sumo run`, e.g. "experiments/s3.sumocfg --instance 2"
or "experiments/town2/route_07.sumocfg --max-time 40"; `--planner P` is added to runs that do
not name one. The default runs are S1-S4 instances 1-3 and two town routes.
"""

from __future__ import annotations

import argparse
import json
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

from code_trees import ROOT, check_imports, code_trees, tree_env

COMPARED = ("steps.csv", "goals.csv")
DEFAULT_RUNS = tuple(f"experiments/s{s}.sumocfg --instance {i}" for s in (1, 2, 3, 4) for i in (1, 2, 3)) + (
    "experiments/town1/route_00.sumocfg", "experiments/town2/route_07.sumocfg --max-time 40")


def run_tree(code_root: Path, args: list[str], out: Path) -> tuple[int, str]:
    """One `igp2-sumo run` of `code_root`'s package into `out`; (exit code, outcome or error line)."""
    command = [sys.executable, "-P", "-m", "igp2_sumo.cli", "run", *args, "--out", str(out)]
    result = subprocess.run(command, env=tree_env(code_root), capture_output=True, text=True, cwd=ROOT)
    summary = out / "summary.json"
    if summary.exists():
        return result.returncode, json.loads(summary.read_text()).get("outcome", "?")
    lines = (result.stderr or result.stdout).strip().splitlines()
    return result.returncode, f"failed: {lines[-1] if lines else result.returncode}"


def same_file(a: Path, b: Path) -> str:
    """'same', 'DIFFERENT' or 'missing' (either file absent)."""
    if not a.exists() or not b.exists():
        return "missing"
    return "same" if a.read_bytes() == b.read_bytes() else "DIFFERENT"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", required=True, help="a git revision (or a folder holding an igp2_sumo package)")
    ap.add_argument("--runs", nargs="+", default=list(DEFAULT_RUNS), help="argument strings of `igp2-sumo run`")
    ap.add_argument("--planner", default="igp2", help="added to runs that name no --planner (default igp2)")
    ap.add_argument("--keep", type=Path, help="write the run folders here instead of a temporary folder")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="check-identical-") as tmp:
        root = args.keep or Path(tmp)
        trees = code_trees(args.baseline, Path(tmp))
        for code_root in trees.values():
            check_imports(code_root)
        (base_name, base_root), (this_name, this_root) = trees.items()
        print(f"steps.csv and goals.csv of {this_name} against {base_name}")
        print(f"{'run':66} {'outcome (base / this)':28} {'steps.csv':10} {'goals.csv':10}")
        different = 0
        for n, run in enumerate(args.runs):
            run_args = shlex.split(run)
            if "--planner" not in run_args:
                run_args += ["--planner", args.planner]
            outs = [root / f"{n:02d}-{label}" for label in ("base", "this")]
            (base_code, base_outcome), (this_code, this_outcome) = (
                run_tree(base_root, run_args, outs[0]), run_tree(this_root, run_args, outs[1]))
            verdicts = [same_file(outs[0] / name, outs[1] / name) for name in COMPARED]
            failed = base_code != this_code or base_outcome != this_outcome or any(v != "same" for v in verdicts)
            different += failed
            print(f"{' '.join(run_args):66} {base_outcome + ' / ' + this_outcome:28} {verdicts[0]:10} {verdicts[1]:10}"
                  f"{'  <-' if failed else ''}", flush=True)
        print(f"{len(args.runs) - different} of {len(args.runs)} runs identical")
        return 1 if different else 0


if __name__ == "__main__":
    sys.exit(main())
