"""Planners on the foreign-network corpus: one `igp2-sumo run --net` per network x route x planner.

    python benchmarks/bench_networks.py [--planners igp2,sumo] [--routes 3] [--max-time 90]
        [--only NAME...] [--workers N] [--out TABLE.md|.csv] [--artifacts DIR]

Each run is its own subprocess (one libsumo simulation per process). Prints, per network
and route, the outcome, summary.json's failure reason, driving time and planning-time
median/p95/max, then totals per planner: reached/started, collisions, tracebacks (runs
whose stderr has "Traceback"). Runs go route seed by route seed over the whole corpus, so
a stopped benchmark still covers every network for the first seeds; the table at --out is
rewritten after every run. Any planner name is passed through to `igp2-sumo run`.
"""

from __future__ import annotations

import argparse
import csv
import json
import statistics
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "experiments" / "foreign"))

import make_corpus  # noqa: E402  (the corpus lives beside its experiments, not in the package)

COLUMNS = ("network", "route", "planner", "outcome", "reason", "driving_s", "plan_median_ms", "plan_p95_ms",
           "plan_max_ms", "collision", "hit", "traceback", "wall_s")


@dataclass(frozen=True)
class Job:
    """One run: a corpus network, a route seed and a planner."""

    network: str
    net: Path
    route: int
    planner: str


@dataclass(frozen=True)
class Row:
    """The measured result of one run; times in [s] or [ms] as named."""

    network: str
    route: int
    planner: str
    outcome: str
    reason: str
    driving_s: float | None
    plan_median_ms: float | None
    plan_p95_ms: float | None
    plan_max_ms: float | None
    collision: bool
    hit: str
    traceback: bool
    wall_s: float

    @property
    def started(self) -> bool:
        """Whether the run simulated anything (a route was found and SUMO ran)."""
        return self.outcome not in ("no-route", "error")


def _igp2_sumo() -> list[str]:
    exe = Path(sys.executable).parent / "igp2-sumo"
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "igp2_sumo.cli"]


def _one_line(text: str, net: Path) -> str:
    """The last line of stderr that is no warning, without the CLI's prefix and the net's path."""
    lines = [ln.strip() for ln in text.strip().splitlines() if ln.strip() and "Warning" not in ln]
    line = lines[-1] if lines else ""
    for prefix in ("igp2-sumo: error: ", "error: ", f"{net}: "):
        line = line.removeprefix(prefix)
    return line[:160]


def run_job(job: Job, max_time: float, artifacts: Path, wall_limit: float) -> Row:
    """Run one `igp2-sumo run --net` subprocess and read its summary.json."""
    out = artifacts / job.network / f"{job.planner}-route{job.route}"
    cmd = _igp2_sumo() + ["run", "--net", str(job.net), "--route-seed", str(job.route), "--max-time",
                          f"{max_time:g}", "--planner", job.planner, "--out", str(out), "--no-explanations"]
    summary_file = out / "summary.json"
    summary_file.unlink(missing_ok=True)
    start = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=wall_limit, cwd=ROOT)
        stderr, returncode = proc.stderr, proc.returncode
    except subprocess.TimeoutExpired as exc:
        stderr = exc.stderr.decode() if isinstance(exc.stderr, bytes) else (exc.stderr or "")
        returncode = None
    wall = time.perf_counter() - start
    out.mkdir(parents=True, exist_ok=True)
    (out / "bench_stderr.txt").write_text(stderr)
    traceback = "Traceback" in stderr
    if summary_file.exists():
        summary = json.loads(summary_file.read_text())
        planning = summary.get("planning_time_s") or {}

        def ms(key):
            value = planning.get(key)
            return None if value is None else round(1000.0 * value, 1)

        return Row(job.network, job.route, job.planner, summary["outcome"], summary.get("failure_reason") or "",
                   summary.get("driving_time_s"), ms("median"), ms("p95"), ms("max"),
                   bool(summary.get("collision")), _who_hit_whom(summary), traceback, round(wall, 1))
    if returncode is None:
        outcome, reason = "error", f"no summary after the wall-time limit of {wall_limit:g} s"
    elif "no route of at least" in stderr:
        outcome, reason = "no-route", _one_line(stderr, job.net).split(";")[0]
    else:
        outcome, reason = "error", _one_line(stderr, job.net) or f"exit code {returncode}, no summary.json"
    return Row(job.network, job.route, job.planner, outcome, reason, None, None, None, None, False, "", traceback,
               round(wall, 1))


def _who_hit_whom(summary: dict) -> str:
    """SUMO's record of the run's first collision, "collider>victim" with the ego as "ego"; "" if none."""
    records = summary.get("collisions") or []
    if not records:
        return ""
    ego = summary.get("ego_id", "ego")
    first = records[0]
    return ">".join("ego" if v == ego else str(v) for v in (first["collider"], first["victim"]))


def _fmt(value) -> str:
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else ""
    if isinstance(value, float):
        return f"{value:.1f}"
    return str(value)


def totals(rows: list[Row]) -> list[str]:
    """One line per planner: reached/started, collisions, tracebacks, runs without a route."""
    lines = []
    for planner in dict.fromkeys(r.planner for r in rows):
        mine = [r for r in rows if r.planner == planner]
        started = [r for r in mine if r.started]
        reached = [r for r in started if r.outcome == "reached"]
        outcomes = {}
        for r in started:
            if r.outcome != "reached":
                outcomes[r.outcome] = outcomes.get(r.outcome, 0) + 1
        others = ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items()))
        drive = [r.driving_s for r in reached if r.driving_s is not None]
        median_drive = f", median driving time of reached {statistics.median(drive):.1f} s" if drive else ""
        lines.append(f"{planner}: reached {len(reached)}/{len(started)} started"
                     f" ({len(mine)} runs on {len({r.network for r in mine})} networks;"
                     f" not started: {len(mine) - len(started)})"
                     f"{'; ' + others if others else ''}; collisions {sum(r.collision for r in mine)}"
                     f" (ego the collider in {sum(r.hit.startswith('ego>') for r in mine)});"
                     f" tracebacks {sum(r.traceback for r in mine)}{median_drive}")
    return lines


def markdown(rows: list[Row]) -> str:
    """The results table and totals as markdown."""
    head = ("network", "route", "planner", "outcome", "reason", "driving [s]", "plan median [ms]",
            "plan p95 [ms]", "plan max [ms]", "collision (collider>victim)", "traceback")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in sorted(rows, key=lambda r: (r.network, r.route, r.planner)):
        cells = (r.network, r.route, r.planner, r.outcome, r.reason.replace("|", "/"), r.driving_s, r.plan_median_ms,
                 r.plan_p95_ms, r.plan_max_ms, r.hit or r.collision, r.traceback)
        lines.append("| " + " | ".join(_fmt(c) for c in cells) + " |")
    return "\n".join(lines) + "\n\n" + "\n".join(f"- {t}" for t in totals(rows)) + "\n"


def write_table(rows: list[Row], path: Path) -> None:
    """CSV if the path ends in .csv, else markdown."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".csv":
        with path.open("w", newline="") as fh:
            writer = csv.DictWriter(fh, fieldnames=COLUMNS)
            writer.writeheader()
            for r in sorted(rows, key=lambda r: (r.network, r.route, r.planner)):
                writer.writerow(asdict(r))
    else:
        path.write_text(markdown(rows))


def read_csv(path: Path) -> list[Row]:
    """Rows of a table written by write_table as CSV."""
    def num(text):
        return float(text) if text not in ("", None) else None

    with path.open(newline="") as fh:
        return [Row(d["network"], int(d["route"]), d["planner"], d["outcome"], d["reason"], num(d["driving_s"]),
                    num(d["plan_median_ms"]), num(d["plan_p95_ms"]), num(d["plan_max_ms"]), d["collision"] == "True",
                    d.get("hit", ""), d["traceback"] == "True", float(d["wall_s"])) for d in csv.DictReader(fh)]


def print_row(r: Row) -> None:
    print(f"{r.network:22s} route {r.route}  {r.planner:8s} {r.outcome:9s} drive {_fmt(r.driving_s):>5s} s  "
          f"plan med/p95/max {_fmt(r.plan_median_ms)}/{_fmt(r.plan_p95_ms)}/{_fmt(r.plan_max_ms)} ms  "
          f"wall {r.wall_s:.0f} s  {r.reason}{'  TRACEBACK' if r.traceback else ''}", flush=True)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--planners", default="igp2", help="comma-separated planner names (default igp2)")
    parser.add_argument("--routes", type=int, default=3, help="route seeds 1..N per network (default 3)")
    parser.add_argument("--max-time", type=float, default=90.0, help="simulated time limit per run [s]")
    parser.add_argument("--only", nargs="+", metavar="NAME", help="only these corpus networks")
    parser.add_argument("--workers", type=int, default=1, help="parallel runs (default 1)")
    parser.add_argument("--out", type=Path, help="also write the table here (.csv, else markdown)")
    parser.add_argument("--artifacts", type=Path, default=ROOT / "results" / "foreign",
                        help="run folders (default results/foreign)")
    parser.add_argument("--nets-dir", type=Path, default=make_corpus.NETS_DIR,
                        help="where generated networks are built (default experiments/foreign/nets)")
    parser.add_argument("--wall-limit", type=float, default=None,
                        help="wall-clock limit per run [s] (default 10 x max-time + 60)")
    parser.add_argument("--from-csv", type=Path, metavar="CSV",
                        help="run nothing: print the markdown table and totals of a CSV written by --out")
    args = parser.parse_args(argv)
    if args.from_csv:
        print(markdown(read_csv(args.from_csv)), end="")
        return 0
    planners = [p.strip() for p in args.planners.split(",") if p.strip()]
    if not planners or args.routes < 1 or args.workers < 1 or not args.max_time > 0:
        parser.error("need at least one planner, --routes >= 1, --workers >= 1 and --max-time > 0")
    try:
        chosen = make_corpus.entries(args.only)
    except ValueError as exc:
        parser.error(str(exc))
    nets = {}
    for entry in chosen:
        if isinstance(entry, make_corpus.GeneratedNet):
            make_corpus.build(entry, nets_dir=args.nets_dir)
        nets[entry.name] = make_corpus.net_path(entry, args.nets_dir)
    # Route seed outermost: a benchmark stopped early still has every network's first routes.
    jobs = [Job(name, net, k, p) for k in range(1, args.routes + 1) for name, net in nets.items() for p in planners]
    wall_limit = args.wall_limit or 10.0 * args.max_time + 60.0
    rows: list[Row] = []
    print(f"{len(jobs)} runs: {len(nets)} networks x {args.routes} routes x {','.join(planners)}, "
          f"max time {args.max_time:g} s, {args.workers} worker(s)", flush=True)

    def done(row: Row) -> None:
        rows.append(row)
        print_row(row)
        if args.out:
            write_table(rows, args.out)

    if args.workers == 1:
        for job in jobs:
            done(run_job(job, args.max_time, args.artifacts, wall_limit))
    else:
        with ThreadPoolExecutor(args.workers) as pool:
            futures = [pool.submit(run_job, job, args.max_time, args.artifacts, wall_limit) for job in jobs]
            for fut in futures:
                done(fut.result())
    print()
    print(markdown(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
