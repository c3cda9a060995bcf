"""Run a scenario's ego observation on real libsumo with its scenario events (scripted
occlusion) and/or a line-of-sight sensor, SUMO driving every vehicle, and print per step
what the observer saw. Used by tests/test_occlusion.py in a subprocess (one simulation
per process):

    python tests/occlusion_probe.py CONFIG STEPS [--line-of-sight TYPES] [--watch V]

One JSON line per step: time, the vehicles in the frame and the unseen ones, and for the
watched vehicle SUMO's lateral speed and, when seen, its history length and gaps. The last
line {"end": ...} holds the watched vehicle's history with its gaps filled (recognition's
fill_gaps) and, if it was seen, its goal probabilities from the goal recogniser.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from igp2_sumo.map import RoadMap
from igp2_sumo.map.sumo_config import read_sumocfg
from igp2_sumo.planlibrary.maneuvers import DrivingContext
from igp2_sumo.recognition.occlusion import fill_gaps
from igp2_sumo.sumo.observer import Observer
from igp2_sumo.sumo.scenario_events import ScenarioEventRunner, load_events_for_config
from igp2_sumo.sumo.session import SessionOptions, SumoSession


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("config")
    ap.add_argument("steps", type=int)
    ap.add_argument("--line-of-sight", default=None, help="comma-separated occluder polygon types")
    ap.add_argument("--watch", default="V1")
    ap.add_argument("--radius", type=float, default=250.0)
    ap.add_argument("--recognise", action="store_true", help="goal recognition on the last frame with --watch")
    args = ap.parse_args()
    config = read_sumocfg(Path(args.config))
    road_map = RoadMap.from_sumo(config.net_file)
    events = ScenarioEventRunner(load_events_for_config(args.config))
    sight = None
    if args.line_of_sight is not None:
        from igp2_sumo.sumo.line_of_sight import LineOfSight, LineOfSightParams

        sight = LineOfSight(LineOfSightParams(occluders=tuple(args.line_of_sight.split(","))))
    with SumoSession(config, SessionOptions(seed=0)) as session:
        sim = session.sim
        while "ego" not in sim.vehicle.getIDList():
            session.step()
            events.step(sim)
        observer = Observer(sim, road_map, "ego", args.radius, step_length=session.step_length,
                            hidden=events.hidden, line_of_sight=sight)
        observer.subscribe()
        watch, last = args.watch, None
        for _ in range(args.steps):
            x, y = sim.vehicle.getPosition("ego")
            observer.move_to(x, y)
            if not observer.read():
                break
            now = session.state_time()
            frame = observer.frame(now, observer.ego_sample.state(now))
            row = {"t": round(now, 3), "others": sorted(frame.others), "unseen": sorted(observer.unseen),
                   "fired": [e.action for t, e in events.fired if abs(t - now) < 1e-9]}
            if watch in sim.vehicle.getIDList():
                row["lateral_speed"] = sim.vehicle.getLateralSpeed(watch)
            agent = frame.others.get(watch)
            if agent is not None:
                row.update({"n": len(agent.history), "gaps": list(agent.gaps)})
                last = (frame, agent)
            print(json.dumps(row))
            session.step()
            events.step(sim)
        end = {"end": True}
        if last is not None:
            frame, agent = last
            context = DrivingContext(road_map)
            history = agent.history.trajectory()
            filled = fill_gaps(history, agent.gaps, context)
            end.update({"history_t": [round(float(t), 3) for t in history.t],
                        "filled_t": [round(float(t), 3) for t in filled.t],
                        "filled_xy": [[float(a), float(b)] for a, b in zip(filled.x, filled.y)]})
            if args.recognise:
                from igp2_sumo.recognition.goal_recognition import GoalRecogniser

                result = GoalRecogniser(road_map).recognise(agent, frame)
                end["goals"] = {goal.name: float(p) for goal, p in result.goal_probabilities().items()}
                end["recognised_at"] = frame.time
        print(json.dumps(end))


if __name__ == "__main__":
    main()
