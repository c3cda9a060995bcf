"""Sweep throughput: a fixed sub-grid swept by this tree and by a baseline revision, side by side.

The grid is S1-S4 x every scenario planner x N instances, and two town routes x (igp2, cons)
with a --max-time cap. Each tree sweeps it with `igp2-sumo sweep` (its package first on the
path, this checkout's experiment files), twice:

- lean: without --artifacts, as a sweep for the tables runs: the sweep's wall time, the mean
  wall time per run (results.csv wall_time_s), the real-time factor (driving time over run
  wall time) and the peak memory (VmHWM) of the largest run/worker process;
- split: with --artifacts, so each run's summary.json splits its wall time into start-up
  (outside run_episode: process, imports, hand-off), setup+outputs (inside run_episode but
  outside the step loop: map, SUMO start, files), simulation (SUMO steps), planning (the
  agent) and bridge (the rest of the loop).

The rows of the two trees are compared on outcome, driving time and steps. Ratios are
baseline / this tree, measured in the same invocation (the machine may be shared).

`--growth N` instead sweeps S2 x cvel x instances 1..N/10 and 1..N with one worker (this
tree only) and prints the peak memory of the worker process(es) after each: a worker whose
memory grew from run to run would show a higher peak after N runs.

    python benchmarks/bench_sweep.py [--baseline REV|DIR] [--instances N] [--workers W]
                                     [--town-max-time S] [--no-split] [--growth N]
"""

from __future__ import annotations

import argparse
import csv
import json
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from code_trees import ROOT, check_imports, code_trees, tree_env

SCENARIOS = ("s1", "s2", "s3", "s4")
SCENARIO_PLANNERS = ("igp2", "igp2-map", "cvel", "cvel-avg", "cons", "sumo")
TOWNS = ("town1/route_00", "town2/route_07")
TOWN_PLANNERS = ("igp2", "cons")
RUN_MARK = "igp2_sumo.experiments.executors"
SPLIT = ("startup", "setup+outputs", "simulation", "planning", "bridge")


def write_experiments(folder: Path, instances: int, town_max_time: float) -> dict[str, Path]:
    """The two experiment files of the grid: {group: path}."""
    def toml(name, configs, planners, extra):
        path = folder / f"{name}.toml"
        configs = [str(ROOT / "experiments" / f"{c}.sumocfg") for c in configs]
        path.write_text(f'name = "{name}"\nconfigs = {json.dumps(configs)}\nplanners = {json.dumps(list(planners))}\n'
                        f"seeds = [0]\n{extra}\n")
        return path

    return {"scenarios": toml("scenarios", SCENARIOS, SCENARIO_PLANNERS, f"instances = {{start = 1, stop = {instances + 1}}}"),
            "towns": toml("towns", TOWNS, TOWN_PLANNERS, f"instances = [0]\nmax_time = {town_max_time:g}")}


def _descendants(pid: int) -> list[int]:
    children: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                ppid = int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            children.setdefault(ppid, []).append(int(entry.name))
    found, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def _peak_kib(pid: int) -> int | None:
    """VmHWM [KiB] of a run/worker process, None for other processes."""
    try:
        if RUN_MARK not in Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace"):
            return None
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
    except (OSError, ValueError):
        return None
    return None


@dataclass
class Sweep:
    """One sweep of one group by one tree."""

    wall: float
    rows: list[dict]
    peak_mib: float
    workers_seen: int
    artifacts: Path | None = None
    split: dict = field(default_factory=dict)


def sweep(code_root: Path, toml: Path, out: Path, workers: int, artifacts: Path | None) -> Sweep:
    command = [sys.executable, "-P", "-m", "igp2_sumo.cli", "sweep", str(toml), "--out", str(out),
               "--workers", str(workers)] + (["--artifacts", str(artifacts)] if artifacts else [])
    started = time.perf_counter()
    proc = subprocess.Popen(command, env=tree_env(code_root), cwd=out.parent, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    peaks: dict[int, int] = {}
    while proc.poll() is None:
        for pid in _descendants(proc.pid):
            kib = _peak_kib(pid)
            if kib is not None:
                peaks[pid] = max(peaks.get(pid, 0), kib)
        time.sleep(0.2)
    wall = time.perf_counter() - started
    stdout, stderr = proc.communicate()
    if proc.returncode != 0:
        raise SystemExit(f"{toml.name}: the sweep of {code_root} failed:\n{stderr[-2000:]}")
    with open(out, newline="") as handle:
        rows = list(csv.DictReader(handle))
    result = Sweep(wall, rows, max(peaks.values(), default=0) / 1024.0, len(peaks), artifacts)
    if artifacts:
        result.split = split_times(rows, artifacts)
    return result


def split_times(rows: list[dict], artifacts: Path) -> dict[str, float]:
    """Mean time per run [s] of each SPLIT part, from results.csv and the runs' summary.json."""
    parts = {name: [] for name in (*SPLIT, "total")}
    for summary_path in artifacts.glob("*/summary.json"):
        summary = json.loads(summary_path.read_text())
        row = next(r for r in rows if Path(r["config"]).resolve() == Path(summary["config"]).resolve()
                   and r["planner"] == summary["planner"] and int(r["instance"]) == int(summary["instance"]))
        total = float(row["wall_time_s"])
        steps = max(int(summary["steps"]), 1)
        ms = summary["timing_ms_per_step"]
        loop = steps * (ms["sumo"] + ms["agent"] + ms["bridge"]) / 1000.0
        inside = float(summary["wall_time_s"])
        parts["startup"].append(total - inside)
        parts["setup+outputs"].append(inside - loop)
        parts["simulation"].append(steps * ms["sumo"] / 1000.0)
        parts["planning"].append(steps * ms["agent"] / 1000.0)
        parts["bridge"].append(steps * ms["bridge"] / 1000.0)
        parts["total"].append(total)
    return {name: statistics.fmean(values) if values else float("nan") for name, values in parts.items()}


def _key(row: dict) -> tuple:
    return row["config"], row["planner"], row["instance"], row["seed"]


def compare(a: list[dict], b: list[dict]) -> tuple[int, int]:
    """(rows with the same outcome, driving time and steps, rows compared)."""
    other = {_key(r): r for r in b}
    same = sum(1 for r in a if _key(r) in other and all(r[c] == other[_key(r)][c]
                                                       for c in ("outcome", "driving_time_s", "steps")))
    return same, len(a)


def summary_line(group: str, name: str, s: Sweep) -> str:
    walls = [float(r["wall_time_s"]) for r in s.rows if r["wall_time_s"]]
    driving = sum(float(r["driving_time_s"] or 0.0) for r in s.rows)
    errors = sum(r["outcome"] == "error" for r in s.rows)
    rtf = driving / sum(walls) if walls else 0.0
    return (f"{group:10} {name:12} {s.wall:8.1f} {len(s.rows):5d} {statistics.fmean(walls):8.2f} {rtf:6.1f} "
            f"{s.peak_mib:8.0f} {s.workers_seen:6d} {errors:6d}")


def growth(runs: int) -> int:
    """Peak RSS of one worker after runs/10 and after `runs` consecutive runs (this tree)."""
    with tempfile.TemporaryDirectory(prefix="bench-sweep-") as tmp:
        tmp = Path(tmp)
        print("S2 x cvel, --workers 1, this tree: peak RSS of the run/worker processes")
        for n in (max(runs // 10, 1), runs):
            folder = tmp / f"growth-{n}"
            folder.mkdir()
            toml = folder / "growth.toml"
            toml.write_text(f'name = "growth"\nconfigs = ["{ROOT / "experiments" / "s2.sumocfg"}"]\n'
                            f'planners = ["cvel"]\ninstances = {{start = 1, stop = {n + 1}}}\nmax_time = 30\n')
            result = sweep(ROOT, toml, folder / "results.csv", 1, None)
            walls = [float(r["wall_time_s"]) for r in result.rows]
            print(f"{n:5d} runs: peak {result.peak_mib:6.0f} MiB over {result.workers_seen} process(es), "
                  f"sweep {result.wall:6.1f} s, median run wall {statistics.median(walls):.2f} s", flush=True)
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", help="a git revision (or a folder holding an igp2_sumo package) to compare with")
    ap.add_argument("--instances", type=int, default=1, help="instances 1..N of S1-S4 (default 1)")
    ap.add_argument("--workers", type=int, default=2, help="--workers of every sweep (default 2)")
    ap.add_argument("--town-max-time", type=float, default=30.0, help="--max-time [s] of the town runs (default 30)")
    ap.add_argument("--no-split", action="store_true", help="skip the --artifacts sweeps (no per-part split)")
    ap.add_argument("--growth", type=int, default=None, metavar="N",
                    help="only the memory check: S2 x cvel x N/10 and N instances, one worker")
    args = ap.parse_args()
    if args.growth:
        return growth(args.growth)
    with tempfile.TemporaryDirectory(prefix="bench-sweep-") as tmp:
        tmp = Path(tmp)
        trees = code_trees(args.baseline, tmp)
        for code_root in trees.values():
            check_imports(code_root)
        experiments = write_experiments(tmp, args.instances, args.town_max_time)
        results: dict[tuple[str, str, str], Sweep] = {}
        modes = ("lean",) if args.no_split else ("lean", "split")
        for mode in modes:
            for group, toml in experiments.items():
                for n, (name, code_root) in enumerate(trees.items()):
                    folder = tmp / f"{mode}-{group}-{n}"
                    folder.mkdir()
                    results[mode, group, name] = sweep(code_root, toml, folder / "results.csv", args.workers,
                                                       folder / "artifacts" if mode == "split" else None)
        names = list(trees)
        print(f"sweeps with --workers {args.workers}: S1-S4 x {len(SCENARIO_PLANNERS)} planners x "
              f"{args.instances} instance(s); {len(TOWNS)} town routes x {len(TOWN_PLANNERS)} planners, "
              f"--max-time {args.town_max_time:g} s")
        print("lean (no --artifacts): sweep wall [s], runs, mean run wall [s], real-time factor, peak RSS of the "
              "largest run/worker process [MiB], run/worker processes, errors")
        print(f"{'group':10} {'code':12} {'sweep':>8} {'runs':>5} {'per-run':>8} {'RTF':>6} {'peakMiB':>8} "
              f"{'procs':>6} {'errors':>6}")
        for group in experiments:
            for name in names:
                print(summary_line(group, name, results["lean", group, name]))
        if "split" in modes:
            print("split (with --artifacts): mean time per run [s]")
            print(f"{'group':10} {'code':12} " + " ".join(f"{p:>13}" for p in (*SPLIT, "total")))
            for group in experiments:
                for name in names:
                    split = results["split", group, name].split
                    print(f"{group:10} {name:12} " + " ".join(f"{split[p]:13.3f}" for p in (*SPLIT, "total")))
        if len(names) == 2:
            base, this = names
            print(f"ratios {base} / {this} (> 1: this tree is faster), and identical rows "
                  f"(outcome, driving time, steps)")
            for group in experiments:
                lean_b, lean_t = results["lean", group, base], results["lean", group, this]
                same, total = compare(lean_t.rows, lean_b.rows)
                line = f"{group:10} sweep wall {lean_b.wall / lean_t.wall:5.2f}x"
                if "split" in modes:
                    sb, st = results["split", group, base].split, results["split", group, this].split
                    line += "  " + "  ".join(f"{p} {sb[p] / st[p]:5.2f}x" for p in ("startup", "setup+outputs",
                                                                                    "total") if st[p] > 0)
                print(line + f"  identical rows {same}/{total}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
