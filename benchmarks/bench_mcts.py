"""Median time of one full MCTS call (K = 30, d_max = 5) on S1–S4, from recorded planning steps.

Each scenario is first run once under the chosen planner in its own process (libsumo allows
one simulation per process); every planning step's frame and predictions are pickled. The
search is then re-run on those inputs, so only MCTS is timed, side by side for all scenarios
in one process. Usage: python benchmarks/bench_mcts.py [--planner igp2] [--repeats 3]

The digest column hashes every search's root statistics (Q to the last bit, visits,
outcomes, sampled goals) and plan: a pure speed change must leave it as it was (run this
script with PYTHONPATH pointing at the old and the new code to compare).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import pickle
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ("s1", "s2", "s3", "s4")
BUDGET = 1.0     # [s] one planning step at 1 Hz replanning


def record(scenario: str, planner: str, out: Path) -> None:
    """Run the scenario and pickle (frame, prediction) of every planning step."""
    from dataclasses import replace

    from igp2_sumo.experiments.run import run_episode
    from igp2_sumo.planning import make_ego_agent

    captured = []

    def factory(*args, **kwargs):
        agent = make_ego_agent(*args, **kwargs)
        original = agent.replan

        def replan(frame):
            report = original(frame)
            captured.append((frame, replace(agent.last_prediction, recognition={})))
            return report

        agent.replan = replan
        return agent

    with tempfile.TemporaryDirectory() as tmp:
        run_episode(ROOT / "experiments" / f"{scenario}.sumocfg", planner=planner, out_dir=Path(tmp) / "run",
                    agent_factory=factory)
    out.write_bytes(pickle.dumps(captured))


def time_searches(path: Path, repeats: int, reuse: bool = True) -> tuple[list[float], str]:
    """Wall times [s] of every search (each planning step `repeats` times) and a digest of the
    first repeat's root statistics and plans."""
    import numpy as np

    from igp2_sumo.map import RoadMap
    from igp2_sumo.planlibrary import DrivingContext
    from igp2_sumo.planning import MCTS
    from igp2_sumo.planning.ego_agent import PlannerParams
    from igp2_sumo.sumo.scenario import load_scenario

    captured = pickle.loads(path.read_bytes())
    scenario = path.stem.split(".")[0]
    cfg = ROOT / "experiments" / f"{scenario}.sumocfg"
    from igp2_sumo.map.sumo_config import read_sumocfg

    config = read_sumocfg(cfg)
    road_map = RoadMap.from_sumo(config.net_file)
    goal = load_scenario(config.route_files, road_map)[0].goal
    from dataclasses import replace

    params = PlannerParams()
    params = replace(params, mcts=replace(params.mcts, reuse_segments=reuse))
    times = []
    digest = hashlib.sha1()
    for frame, prediction in captured:
        for repeat in range(repeats):
            mcts = MCTS(params.mcts, params.control, params.reward)
            context = DrivingContext(road_map, params.maneuvers, None, prediction.give_way_policy,
                                     dict(frame.signals), goal,
                                     horizon_steps=int(params.agent.prediction_horizon / params.mcts.dt) + 1)
            started = time.perf_counter()
            result = mcts.search(frame.ego, goal, context, prediction, np.random.default_rng(0))
            times.append(time.perf_counter() - started)
            if repeat == 0:
                digest.update(_fingerprint(result).encode())
    return times, digest.hexdigest()[:12]


def _fingerprint(result) -> str:
    """A search's root statistics and plan as text, floats to the last bit."""
    root = [{k: (float(v).hex() if isinstance(v, float) else v) for k, v in row.items()}
            for row in result.root_summary()]
    return json.dumps({"root": root, "plan": [a.name for a in result.plan]}, sort_keys=True)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--planner", default="igp2")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--record-only", metavar="SCENARIO")
    parser.add_argument("--out")
    args = parser.parse_args()
    if args.record_only:
        record(args.record_only, args.planner, Path(args.out))
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        files = {}
        for scenario in SCENARIOS:
            out = Path(tmp) / f"{scenario}.pkl"
            subprocess.run([sys.executable, __file__, "--record-only", scenario, "--planner", args.planner,
                            "--out", str(out)], check=True, cwd=ROOT, capture_output=True)
            files[scenario] = out
        print(f"MCTS call ({args.planner} predictions, K=30, d_max=5), {args.repeats} repeats per planning step;")
        print("'no reuse' re-simulates every segment whose sample differs in any vehicle")
        print(f"{'scenario':8} {'steps':>5} {'median [ms]':>12} {'max [ms]':>10} {'median/1s':>10} "
              f"{'no reuse [ms]':>14} {'speed-up':>9} {'digest':>13}")
        for scenario, path in files.items():
            times, digest = time_searches(path, args.repeats)
            plain, _ = time_searches(path, args.repeats, reuse=False)
            med, med_plain = statistics.median(times), statistics.median(plain)
            print(f"{scenario:8} {len(times) // args.repeats:5d} {med * 1000:12.1f} {max(times) * 1000:10.1f} "
                  f"{med / BUDGET:10.3f} {med_plain * 1000:14.1f} {med_plain / med:9.2f} {digest:>13}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
