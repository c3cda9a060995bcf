"""The bridge's own work per SUMO step against SUMO's step, this tree and a baseline side by side.

The bridge's work is the episode loop's time minus `simulationStep` and `agent.step`
(summary.json `timing_ms_per_step`): the Frame, the ego command (moveToXY), scenario events,
end-of-run checks and outputs. Each run is one igp2 episode (seed 0) in its own process
(libsumo runs one simulation per process); with --baseline REV the same runs are made with
that revision's code (`git archive`), alternating which goes first, and the steps.csv files of
the two are compared. Printed per run: the bridge's and SUMO's time per step [us] and their
ratio (target <= 1 on S1-S4), medians over the repetitions.

    python benchmarks/bench_bridge.py [--runs s1 s2 s3 s4] [--repeat 5] [--baseline REV|DIR] [--max-time S]
                                      [--set bridge.occlusion=line_of_sight ...]

The machine may be shared: the ratio of two times measured in the same process moves much
less than either time.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from code_trees import ROOT, code_trees, tree_env

RATIO_TARGET = 1.0


def child(config: str, out: Path, max_time: float | None, overrides: dict[str, str] | None = None) -> None:
    """One igp2 episode; prints its summary's timing (ms per step) as one JSON line."""
    from igp2_sumo.experiments.run import run_episode

    summary = run_episode(ROOT / "experiments" / f"{config}.sumocfg", planner="igp2", out_dir=out,
                          max_time=max_time, explanations=False, overrides=overrides)
    print(json.dumps({"timing": summary.details["timing_ms_per_step"], "outcome": summary.outcome}))


def run_once(code_root: Path, config: str, out: Path, max_time: float | None, sets: list[str] = ()) -> dict:
    """Run `child` in a subprocess, with `code_root`'s package first on the path."""
    env = tree_env(code_root)
    args = [sys.executable, __file__, "--child", config, str(out)] + (["--max-time", str(max_time)] if max_time else [])
    args += [a for item in sets for a in ("--set", item)]
    result = subprocess.run(args, env=env, capture_output=True, text=True, cwd=ROOT)
    if result.returncode != 0:
        raise SystemExit(f"{config}: the run failed ({code_root}):\n{result.stderr[-2000:]}")
    return json.loads(result.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", nargs="+", default=["s1", "s2", "s3", "s4"],
                    help="experiments/<RUN>.sumocfg, e.g. s3 or town1/route_09")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--baseline", help="a git revision (or a folder holding an igp2_sumo package) to compare with")
    ap.add_argument("--max-time", type=float, default=None, help="time limit [s] of each run (towns)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a parameter override of every run (as run --set), e.g. bridge.occlusion=line_of_sight")
    ap.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        child(args.child[0], Path(args.child[1]), args.max_time, dict(item.split("=", 1) for item in args.set))
        return
    with tempfile.TemporaryDirectory(prefix="bench-bridge-") as tmp:
        tmp = Path(tmp)
        trees = code_trees(args.baseline, tmp)
        print(f"bridge and SUMO time per step [us], medians of {args.repeat} runs each (igp2, seed 0); "
              f"target bridge/SUMO <= {RATIO_TARGET:g}")
        print(f"{'run':18} {'code':12} {'bridge':>7} {'SUMO':>7} {'br/SU':>6} {'min':>6} {'max':>6}  steps.csv")
        for config in args.runs:
            samples: dict[str, list[dict]] = {name: [] for name in trees}
            for k in range(args.repeat):
                order = list(trees) if k % 2 == 0 else list(reversed(trees))
                for name in order:
                    out = tmp / f"{config.replace('/', '_')}-{k}-{len(samples[name])}-{name.strip('@ ')}"
                    samples[name].append(run_once(trees[name], config, out, args.max_time, args.set) | {"out": out})
            first = {name: (runs[0]["out"] / "steps.csv").read_bytes() for name, runs in samples.items()}
            same = len(set(first.values())) == 1
            verdict = ("identical" if same else "DIFFERENT") if len(trees) > 1 else "-"
            for name, runs in samples.items():
                bridge = [1000.0 * r["timing"]["bridge"] for r in runs]
                sumo = [1000.0 * r["timing"]["sumo"] for r in runs]
                ratios = [b / s for b, s in zip(bridge, sumo)]
                print(f"{config:18} {name:12} {statistics.median(bridge):7.1f} {statistics.median(sumo):7.1f} "
                      f"{statistics.median(ratios):6.2f} {min(ratios):6.2f} {max(ratios):6.2f}  "
                      f"{verdict} ({runs[0]['outcome']})", flush=True)


if __name__ == "__main__":
    main()
