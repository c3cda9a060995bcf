"""A full IGP2 planning step (goal recognition for every observed vehicle + MCTS) against the
real-time budget, the co-simulation's real-time factor, and the bridge's cost per SUMO step.

Each scenario runs once under igp2 in its own process (libsumo allows one simulation per
process), with the agent wrapped to record, per planning step, the step's wall time and its
split: recognition (A*, smoothing, the rest) and MCTS. All runs are measured in this one
invocation, one after another, so the figures are comparable.

    python benchmarks/bench_planning_step.py [--towns N] [--town-time S] [--only RUN ...]

On a shared machine the wall times move with the load; the CPU columns (process time of the
planning step) move less.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ("s1", "s2", "s3", "s4")
TOWN_ROUTES = ("town1/route_09", "town2/route_07", "town1/route_05")
#: Budgets [s]: (median, worst) for S1–S4; (median, 95th percentile) for towns.
SCENARIO_BUDGET = (0.1, 1.0)
TOWN_BUDGET = (0.3, 1.0)
RTF_TARGET = 10.0


def child(config: str, out: Path, max_time: float | None) -> None:
    """Run one episode under igp2 and dump the per-planning-step timings to out/steps.json."""
    import time

    from igp2_sumo.experiments.run import run_episode
    from igp2_sumo.planning import make_ego_agent

    records = []

    def factory(*args, **kwargs):
        agent = make_ego_agent(*args, **kwargs)
        original = agent.replan

        def replan(frame):
            cpu0 = time.process_time()
            report = original(frame)
            cpu = time.process_time() - cpu0
            rec = report.recognition
            astar = sum(r.timings.astar for r in rec.values())
            smooth = sum(r.timings.smoothing for r in rec.values())
            records.append({"time": frame.time, "vehicles": len(frame.others), "total": report.planning_time,
                            "cpu": cpu, "recognition": report.recognition_time,
                            "search": report.search_time, "astar": astar, "smoothing": smooth})
            return report

        agent.replan = replan
        return agent

    summary = run_episode(ROOT / "experiments" / f"{config}.sumocfg", planner="igp2", out_dir=out / "run",
                          max_time=max_time, agent_factory=factory, explanations=False)
    (out / "steps.json").write_text(json.dumps({"records": records, "summary": summary.to_json()}))


def _pct(values, q):
    values = sorted(values)
    if not values:
        return float("nan")
    k = min(len(values) - 1, max(0, int(round(q * (len(values) - 1)))))
    return values[k]


def report(label: str, data: dict, budget: tuple[float, float], tail: str) -> None:
    recs = data["records"]
    s = data["summary"]
    totals = [r["total"] for r in recs]
    med = statistics.median(totals) if totals else float("nan")
    worst = max(totals) if tail == "worst" else _pct(totals, 0.95)
    cpus = [r["cpu"] for r in recs]
    cpu_med = statistics.median(cpus) if cpus else float("nan")
    cpu_tail = (max(cpus) if tail == "worst" else _pct(cpus, 0.95)) if cpus else float("nan")
    split = {k: statistics.median([r[k] for r in recs]) if recs else 0.0
             for k in ("recognition", "astar", "smoothing", "search")}
    timing = s.get("timing_ms_per_step", {})
    bridge_ratio = timing.get("bridge", 0.0) / timing["sumo"] if timing.get("sumo") else float("nan")
    rtf = s.get("real_time_factor", 0.0)
    print(f"{label:16} {len(recs):5d} {med * 1000:8.0f} {med / budget[0]:6.2f} {worst * 1000:8.0f} "
          f"{worst / budget[1]:6.2f}  {split['recognition'] * 1000:6.0f} {split['astar'] * 1000:6.0f} "
          f"{split['smoothing'] * 1000:6.0f} {split['search'] * 1000:6.0f}  {rtf:6.1f} {rtf / RTF_TARGET:5.2f}  "
          f"{bridge_ratio:6.2f}  {cpu_med * 1000:7.0f} {cpu_tail * 1000:7.0f}  {s.get('outcome')}"
          f" ({s.get('driving_time_s')} s)")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--child", nargs=3, metavar=("CONFIG", "OUT", "MAX_TIME"), help=argparse.SUPPRESS)
    parser.add_argument("--towns", type=int, default=2, help="how many town routes to include (default 2)")
    parser.add_argument("--town-time", type=float, default=40.0, help="simulated seconds per town run")
    parser.add_argument("--only", nargs="+", metavar="RUN",
                        help="run only these (s1..s4, town1/route_09, ...; a town route not in the default list works)")
    args = parser.parse_args()
    if args.child:
        config, out, max_time = args.child
        child(config, Path(out), float(max_time) if max_time != "none" else None)
        return 0
    runs = [(s, "none", SCENARIO_BUDGET, "worst") for s in SCENARIOS]
    runs += [(t, str(args.town_time), TOWN_BUDGET, "p95") for t in TOWN_ROUTES[: args.towns]]
    if args.only:
        known = {r[0]: r for r in runs}
        runs = [known.get(name, (name, str(args.town_time), TOWN_BUDGET, "p95")) for name in args.only]
    print("IGP2 planning step (recognition of every observed vehicle + MCTS K=30, d_max=5), wall time [ms]")
    print("budgets: S1-S4 median 100 ms, worst 1 s; towns median 300 ms, p95 1 s; real-time factor >= 10;")
    print("bridge/SUMO = the bridge's own work per step over SUMO's step (target <= 1). Split columns are medians.")
    print(f"{'run':16} {'steps':>5} {'median':>8} {'/bud':>6} {'tail':>8} {'/bud':>6}  {'recog':>6} {'A*':>6} "
          f"{'smooth':>6} {'MCTS':>6}  {'RTF':>6} {'/10':>5}  {'br/SU':>6}  {'cpu med':>7} {'cpu tl':>7}  outcome")
    with tempfile.TemporaryDirectory() as tmp:
        for config, max_time, budget, tail in runs:
            out = Path(tmp) / config.replace("/", "-")
            out.mkdir(parents=True)
            proc = subprocess.run([sys.executable, __file__, "--child", config, str(out), max_time], cwd=ROOT,
                                  capture_output=True, text=True)
            if proc.returncode != 0 or not (out / "steps.json").exists():
                print(f"{config:16} failed: {proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else '?'}")
                continue
            report(config, json.loads((out / "steps.json").read_text()), budget, tail)
    return 0


if __name__ == "__main__":
    sys.exit(main())
