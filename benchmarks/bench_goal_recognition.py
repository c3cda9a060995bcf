"""Benchmark: goal recognition per planning step on S1-S4 and on town frames, before and after.

One planning step is one `GoalRecogniser.recognise_all(frame)` (every observed vehicle), fed
at 1 Hz in time order as the planner calls it:

- S1-S4: the recordings of `tests/recorded_scenarios.py` (SUMO driving everybody), frames
  every 1 s from --start to --until;
- town1, town2: frames recorded from a real run (route_00, its ego-ring traffic: 8 vehicles
  within 75 m of the ego, those within 50 m observed), the ego driven by Cons, one frame per
  second from --town-from to --town-until; recorded once in a subprocess (libsumo runs one
  simulation per process) and cached next to the S1-S4 recordings.

Two recognisers run side by side on the same frames, alternating which goes first: "before"
(`RecognitionParams.reference()`: one A* per goal, nothing kept between steps but r_hat, goal
sets and filled gaps) and "after" (the defaults). Printed per scenario and recogniser: the
median and worst CPU time of a step, the median split A* / smoothing / rest (CPU time, from
RecognitionTimings), IPOPT runs per step, and the ratio of the median and of the worst step to
the recognition share of the planning-step budget: 60% of a 100 ms median (60 ms) on S1-S4 and
of a 300 ms median (180 ms) on the towns, 60% of 1 s (600 ms) for the worst / 95th percentile.
The last columns compare the two recognisers' goal distributions (total variation distance,
mean and max over vehicles and steps).

    python benchmarks/bench_goal_recognition.py                       # S1-S4, town1, town2
    python benchmarks/bench_goal_recognition.py --scenarios s3 town1  # some of them
    python benchmarks/bench_goal_recognition.py --no-reference        # only "after"
    python benchmarks/bench_goal_recognition.py --baseline 9f305c7    # also that revision's code
    python benchmarks/bench_goal_recognition.py --profile             # pyinstrument, "after"
    python benchmarks/bench_goal_recognition.py --live s4 town1/route_09 --baseline a48d9dd

--live CONFIG...: the frames every planning step of a live igp2 run saw (experiments/CONFIG.sumocfg,
towns cut at --live-time), recorded once in a subprocess and cached, replayed through a fresh
recogniser with the run's recognition parameters (the towns' 50 m view region). Printed per run:
CPU per step (median, p95), IPOPT solves per step (solver windows, counted), and with --baseline
the same for that revision's code on the same frames and the total variation between the two
goal distributions (max and mean over vehicles and steps).

CPU time is process time (the machine may be shared; wall time is printed for the steps too).
"""

from __future__ import annotations

import argparse
import hashlib
import os
import pickle
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))
sys.path.insert(0, str(REPO))

from recorded_scenarios import SCENARIOS, default_cache_dir, frame_at, load_recording  # noqa: E402

from igp2_sumo.recognition import GoalRecogniser, RecognitionParams  # noqa: E402

TOWNS = ("town1", "town2")
BUDGET_MEDIAN = {"scenario": 0.6 * 0.100, "town": 0.6 * 0.300}   # [s] recognition share of a step
BUDGET_WORST = 0.6 * 1.0                                          # [s] worst (S1-S4) / 95th percentile (towns)

_RECORD_TOWN = r"""
import pickle, sys
from igp2_sumo.experiments.run import run_episode
from igp2_sumo.planning import make_ego_agent
config, out, t0, t1, run_dir = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
frames = []
def factory(*args, **kwargs):
    agent = make_ego_agent(*args, **kwargs)
    step = agent.step
    def recording_step(frame, dt):
        if abs(frame.time - round(frame.time)) < 1e-6 and t0 - 1e-6 <= frame.time <= t1 + 1e-6:
            frames.append(frame)
        return step(frame, dt)
    agent.step = recording_step
    agent.reads_true_maneuvers = lambda time: True     # every recorded frame carries them (Cons reads none)
    return agent
run_episode(config, planner="cons", out_dir=run_dir, max_time=t1 + 0.5, agent_factory=factory, explanations=False)
with open(out, "wb") as handle:
    pickle.dump(frames, handle)
"""


def town_frames(town: str, t0: float, t1: float, cache_dir: Path):
    """(road map, frames) of a town run, recorded in a subprocess and cached."""
    from igp2_sumo.map import RoadMap

    config = REPO / "experiments" / town / "route_00.sumocfg"
    net = REPO / "networks" / town / f"{town}.net.xml"
    digest = hashlib.sha1()
    for path in (config, net, *sorted(config.parent.glob("route_00*"))):
        digest.update(path.read_bytes())
    digest.update(f"{t0}:{t1}:{_RECORD_TOWN}".encode())
    out = cache_dir / f"{town}-route_00-{digest.hexdigest()[:12]}.pkl"
    if not out.exists():
        cache_dir.mkdir(parents=True, exist_ok=True)
        run_dir = cache_dir / f"{town}-run"
        print(f"recording {town} frames {t0:g}-{t1:g} s (one SUMO run) ...", flush=True)
        subprocess.run([sys.executable, "-c", _RECORD_TOWN, str(config), str(out), str(t0), str(t1), str(run_dir)],
                       cwd=REPO, check=True, capture_output=True, text=True)
    with open(out, "rb") as handle:
        frames = pickle.load(handle)
    return RoadMap.from_sumo(str(net)), frames


_BASELINE = r"""
import json, pickle, sys, time
tree, jobs_file = sys.argv[1], sys.argv[2]
sys.path.insert(0, tree)
from igp2_sumo.map import RoadMap
from igp2_sumo.recognition import GoalRecogniser
with open(jobs_file, "rb") as handle:
    jobs = pickle.load(handle)
out = {}
for name, net, frames in jobs:
    recogniser = GoalRecogniser(RoadMap.from_sumo(net))
    cpu = []
    for frame in frames:
        started = time.process_time()
        recogniser.recognise_all(frame)
        cpu.append(time.process_time() - started)
    out[name] = cpu
print(json.dumps(out))
"""


def baseline_steps(ref: str, jobs) -> dict[str, list[float]]:
    """Per-step CPU times of the recogniser at git revision `ref` on the same frames, in a
    subprocess importing that revision's code (files it lacks, e.g. an uncommitted velocity
    smoother, are taken from the working tree)."""
    import json
    import shutil
    import tempfile

    with tempfile.TemporaryDirectory(prefix="igp2-baseline-") as tmp:
        tree = Path(tmp) / "tree"
        tree.mkdir()
        archive = subprocess.run(["git", "archive", ref], cwd=REPO, check=True, capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", str(tree)], input=archive, check=True)
        for path in (REPO / "igp2_sumo").rglob("*.py"):
            target = tree / path.relative_to(REPO)
            if not target.exists():
                target.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(path, target)
        jobs_file = Path(tmp) / "jobs.pkl"
        with open(jobs_file, "wb") as handle:
            pickle.dump(jobs, handle)
        out = subprocess.run([sys.executable, "-c", _BASELINE, str(tree), str(jobs_file)], cwd=tree, check=True,
                             capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def scenario_frames(name: str, start: float, until: float, cache_dir: Path):
    rec = load_recording(name, cache_dir)
    times = np.arange(start, until + 1e-9, 1.0)
    return rec.road_map, [frame_at(rec, float(t)) for t in times]


class Steps:
    """Per-step CPU/wall times and the A* / smoothing split of one recogniser."""

    def __init__(self):
        self.cpu, self.wall, self.astar, self.smoothing, self.ipopt, self.vehicles = [], [], [], [], [], []

    def add(self, results, cpu: float, wall: float) -> None:
        tm = [r.timings for r in results.values()]
        self.cpu.append(cpu)
        self.wall.append(wall)
        self.astar.append(sum(t.astar_cpu for t in tm))
        self.smoothing.append(sum(t.smoothing_cpu for t in tm))
        self.ipopt.append(sum(t.smoothings for t in tm))
        self.vehicles.append(len(results))


def _step(recogniser: GoalRecogniser, frame, steps: Steps, profiler=None):
    if profiler is not None:
        profiler.start()
    wall, cpu = time.perf_counter(), time.process_time()
    results = recogniser.recognise_all(frame)
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    if profiler is not None:
        profiler.stop()
    steps.add(results, cpu, wall)
    return results


def _tv(a, b) -> list[float]:
    out = []
    for vid, ra in a.items():
        rb = b.get(vid)
        if rb is not None and len(ra.probabilities) == len(rb.probabilities):
            out.append(0.5 * float(np.abs(np.array(ra.probabilities) - np.array(rb.probabilities)).sum()))
    return out


def run(names, args) -> None:
    cache_dir = default_cache_dir()
    profiler = None
    if args.profile:
        from pyinstrument import Profiler

        profiler = Profiler(interval=0.0005)
    header = (f"{'scenario':9} {'recogniser':10} {'steps':>5} {'veh':>4} | {'median':>7} {'worst':>7} {'p95':>7} "
              f"{'wall':>7} | {'A*':>6} {'smooth':>6} {'rest':>6} {'IPOPT':>5} | {'med/bud':>7} {'worst/bud':>9} "
              f"| {'speedup':>7} {'TV mean':>7} {'TV max':>6}")
    print("CPU time [ms] per planning step (one recognise_all); budget: 60% of 100 ms (S1-S4) or 300 ms "
          "(towns) for the median, 60% of 1 s for the worst (S1-S4) / 95th percentile (towns)")
    print(header)
    print("-" * len(header))
    for name in names:
        kind = "town" if name in TOWNS else "scenario"
        if kind == "town":
            road_map, frames = town_frames(name, args.town_from, args.town_until, cache_dir)
        else:
            road_map, frames = scenario_frames(name, args.start, args.until, cache_dir)
        modes = {"after": GoalRecogniser(road_map)}
        if not args.no_reference:
            modes = {"before": GoalRecogniser(road_map, RecognitionParams.reference()), **modes}
        steps = {m: Steps() for m in modes}
        tvs = []
        for i, frame in enumerate(frames):
            order = list(modes) if i % 2 == 0 else list(reversed(modes))
            results = {m: _step(modes[m], frame, steps[m], profiler if m == "after" else None) for m in order}
            if "before" in results:
                tvs += _tv(results["before"], results["after"])
        if args.baseline:
            cpu = baseline_steps(args.baseline, [(name, str(road_map.source), frames)])[name]
            baseline = Steps()
            baseline.cpu, baseline.wall = cpu, cpu
            baseline.astar = baseline.smoothing = baseline.ipopt = [float("nan")] * len(cpu)
            baseline.vehicles = steps["after"].vehicles
            steps = {f"@{args.baseline[:8]}": baseline, **steps}
        median_budget = BUDGET_MEDIAN[kind]
        base = statistics.median(steps["before"].cpu) if "before" in steps else None
        for mode, s in steps.items():
            med = statistics.median(s.cpu)
            worst = max(s.cpu)
            p95 = float(np.percentile(s.cpu, 95))
            tail = p95 if kind == "town" else worst
            speed = f"{base / med:6.1f}x" if base is not None and mode == "after" else f"{'':7}"
            agree = (f"{np.mean(tvs):7.3f} {max(tvs):6.3f}" if tvs and mode == "after" else f"{'':7} {'':6}")
            rest = [c - a - sm for c, a, sm in zip(s.cpu, s.astar, s.smoothing)]
            print(f"{name:9} {mode:10} {len(s.cpu):5d} {np.mean(s.vehicles):4.1f} | "
                  f"{med * 1e3:7.0f} {worst * 1e3:7.0f} "
                  f"{p95 * 1e3:7.0f} {statistics.median(s.wall) * 1e3:7.0f} | "
                  f"{statistics.median(s.astar) * 1e3:6.0f} {statistics.median(s.smoothing) * 1e3:6.0f} "
                  f"{statistics.median(rest) * 1e3:6.0f} {statistics.median(s.ipopt):5.0f} | "
                  f"{med / median_budget:7.2f} {tail / BUDGET_WORST:9.2f} | {speed} {agree}", flush=True)
        if args.baseline:
            old = statistics.median(steps[f"@{args.baseline[:8]}"].cpu)
            print(f"{'':9} median step: {args.baseline[:8]} {old * 1e3:.0f} ms -> after "
                  f"{statistics.median(steps['after'].cpu) * 1e3:.0f} ms "
                  f"({old / statistics.median(steps['after'].cpu):.1f}x)", flush=True)
    if profiler is not None:
        print(profiler.output_text(unicode=False, color=False))


# -- live igp2 frames -----------------------------------------------------------------------------
_RECORD_LIVE = r"""
import pickle, sys
from igp2_sumo.experiments.run import run_episode
from igp2_sumo.planning import make_ego_agent
config, out, max_time, run_dir = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
frames, setup = [], {}
def factory(*args, **kwargs):
    agent = make_ego_agent(*args, **kwargs)
    setup.update(net=str(agent.road_map.source), params=agent.recogniser.params,
                 maneuver_params=agent.recogniser.maneuver_params)
    replan = agent.replan
    def recording(frame):
        frames.append(frame)
        return replan(frame)
    agent.replan = recording
    return agent
run_episode(config, planner="igp2", out_dir=run_dir, max_time=None if max_time == "none" else float(max_time),
            agent_factory=factory, explanations=False)
with open(out, "wb") as handle:
    pickle.dump(dict(setup, frames=frames), handle)
"""

_REPLAY = r"""
import json, pickle, sys, time
sys.path.insert(0, sys.argv[1])
from igp2_sumo.map import RoadMap
from igp2_sumo.planlibrary.velocity_smoother import VelocitySmoother
from igp2_sumo.recognition import GoalRecogniser
with open(sys.argv[2], "rb") as handle:
    data = pickle.load(handle)
windows = [0]
solve_window = VelocitySmoother._solve_window
def counted(self, *args, **kwargs):
    windows[0] += 1
    return solve_window(self, *args, **kwargs)
VelocitySmoother._solve_window = counted
road_map = RoadMap.from_sumo(data["net"])
recogniser = GoalRecogniser(road_map, data["params"], data["maneuver_params"])
steps = []
for frame in data["frames"]:
    windows[0] = 0
    started = time.process_time()
    results = recogniser.recognise_all(frame, road_map)
    cpu = time.process_time() - started
    steps.append({"cpu": cpu, "ipopt": windows[0],
                  "probs": {a: {f"{g.name}|{g.key()}": p for g, p in zip(r.goals, r.probabilities)}
                            for a, r in results.items()}})
print(json.dumps(steps))
"""


def live_frames(config: str, max_time: str, cache_dir: Path) -> Path:
    """The pickled frames (and recognition setup) of a live igp2 run of `config`, recorded once."""
    path = REPO / "experiments" / f"{config}.sumocfg"
    digest = hashlib.sha1(path.read_bytes() + f"{max_time}:{_RECORD_LIVE}".encode()).hexdigest()[:12]
    out = cache_dir / f"live-{config.replace('/', '-')}-{digest}.pkl"
    if not out.exists():
        cache_dir.mkdir(parents=True, exist_ok=True)
        print(f"recording the frames of a live igp2 run of {config} ...", flush=True)
        subprocess.run([sys.executable, "-c", _RECORD_LIVE, str(path), str(out), max_time,
                        str(cache_dir / f"live-{config.replace('/', '-')}-run")], cwd=REPO, check=True,
                       capture_output=True, text=True)
    return out


def replay(tree: Path, frames: Path) -> list[dict]:
    """Per step: CPU [s], IPOPT solves and goal probabilities of the recogniser in `tree`."""
    import json

    out = subprocess.run([sys.executable, "-c", _REPLAY, str(tree), str(frames)], cwd=tree, check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def _tv_steps(a: list[dict], b: list[dict]) -> list[float]:
    out = []
    for sa, sb in zip(a, b):
        for vid, pa in sa["probs"].items():
            pb = sb["probs"].get(vid)
            if pb is not None:
                out.append(0.5 * sum(abs(pa.get(k, 0.0) - pb.get(k, 0.0)) for k in set(pa) | set(pb)))
    return out


def run_live(configs, args) -> None:
    import shutil
    import tempfile

    cache_dir = default_cache_dir()
    print("CPU time per planning step [ms] (one recognise_all over a live igp2 run's frames), IPOPT solves per step")
    print(f"{'run':16} {'code':10} {'steps':>5} | {'median':>7} {'p95':>7} {'total':>8} | {'IPOPT med':>9} {'total':>6} | "
          f"{'TV mean':>7} {'TV max':>6}")
    with tempfile.TemporaryDirectory(prefix="igp2-live-") as tmp:
        trees = {"now": REPO}
        if args.baseline:
            tree = Path(tmp) / "baseline"
            tree.mkdir()
            archive = subprocess.run(["git", "archive", args.baseline], cwd=REPO, check=True,
                                     capture_output=True).stdout
            subprocess.run(["tar", "-x", "-C", str(tree)], input=archive, check=True)
            trees = {f"@{args.baseline[:8]}": tree, "now": REPO}
        for config in configs:
            frames = live_frames(config, "none" if config in SCENARIOS else str(args.live_time), cache_dir)
            results = {}
            for label, tree in trees.items():
                results[label] = steps = replay(tree, frames)
                cpu = [s["cpu"] for s in steps]
                ipopt = [s["ipopt"] for s in steps]
                tvs = _tv_steps(results[next(iter(trees))], steps) if label != next(iter(trees)) else []
                agree = f"{np.mean(tvs):7.4f} {max(tvs):6.3f}" if tvs else f"{'':7} {'':6}"
                print(f"{config:16} {label:10} {len(steps):5d} | {statistics.median(cpu) * 1e3:7.0f} "
                      f"{np.percentile(cpu, 95) * 1e3:7.0f} {sum(cpu) * 1e3:8.0f} | {statistics.median(ipopt):9.1f} "
                      f"{sum(ipopt):6d} | {agree}", flush=True)
        shutil.rmtree(tmp, ignore_errors=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS) + list(TOWNS),
                        choices=list(SCENARIOS) + list(TOWNS), help="default: all")
    parser.add_argument("--start", type=float, default=0.5, help="S1-S4: first planning step [s] (default 0.5)")
    parser.add_argument("--until", type=float, default=8.5, help="S1-S4: last planning step [s] (default 8.5)")
    parser.add_argument("--town-from", type=float, default=5.0, help="towns: first planning step [s] (default 5)")
    parser.add_argument("--town-until", type=float, default=16.0, help="towns: last planning step [s] (default 16)")
    parser.add_argument("--no-reference", action="store_true", help="only the current recogniser")
    parser.add_argument("--baseline", metavar="GITREF", default="",
                        help="also time the recogniser of this git revision on the same frames (in a subprocess, "
                             "after the others: CPU time per step only)")
    parser.add_argument("--profile", action="store_true", help="pyinstrument over the current recogniser's steps")
    parser.add_argument("--live", nargs="+", metavar="CONFIG", default=None,
                        help="replay the frames of live igp2 runs instead (s1..s4, town1/route_09, ...)")
    parser.add_argument("--live-time", type=float, default=90.0, help="--live towns: simulated seconds (default 90)")
    args = parser.parse_args()
    if args.live:
        run_live(args.live, args)
    else:
        run(args.scenarios, args)


if __name__ == "__main__":
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    main()
