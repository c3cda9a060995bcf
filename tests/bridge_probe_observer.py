"""Run the Observer on real libsumo and print, per step, what it reports and where SUMO has V.

Used by tests/test_maneuver_truth.py in a subprocess (libsumo allows one simulation per
process): `python tests/bridge_probe_observer.py CONFIG RADIUS STEPS`. The vehicle "ego"
stands still and anchors the observation; V drives a loop, out of the radius and back in, and
arrives. One JSON line per step until V has arrived, then one line {"end": ...} once the ego
has left too (its stop ends later; the observer then reads False) and the POI was moved.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from igp2_sumo.map import RoadMap
from igp2_sumo.map.sumo_config import read_sumocfg
from igp2_sumo.sumo.observer import OBSERVER_POI, Observer
from igp2_sumo.sumo.session import SessionOptions, SumoSession


def main(config_path: str, radius: float, steps: int) -> None:
    config = read_sumocfg(Path(config_path))
    road_map = RoadMap.from_sumo(config.net_file)
    with SumoSession(config, SessionOptions(seed=0)) as session:
        sim = session.sim
        session.step()
        observer = Observer(sim, road_map, "ego", radius, step_length=session.step_length)
        observer.subscribe()
        print(json.dumps({"poi": list(sim.poi.getPosition(OBSERVER_POI)),
                          "ego_front": list(sim.vehicle.getPosition("ego"))}))
        for _ in range(steps):
            now = session.state_time()
            assert observer.read()
            raw = sim.poi.getContextSubscriptionResults(OBSERVER_POI) or {}
            frame = observer.frame(now, observer.ego_sample.state(now))
            present = "V" in sim.vehicle.getIDList()
            row = {"t": round(now, 3), "others": sorted(frame.others), "tracked": sorted(observer.tracked_ids()),
                   "context": sorted(raw), "context_vars": sorted(raw["V"]) if "V" in raw else None,
                   "arrived": list(sim.simulation.getArrivedIDList()),
                   "present": present, "v_front": list(sim.vehicle.getPosition("V")) if present else None}
            agent = frame.others.get("V")
            if agent is not None:
                row.update({"n": len(agent.history), "gaps": list(agent.gaps), "lane": agent.lane_id,
                            "sumo_lane": sim.vehicle.getLaneID("V"), "x": agent.state.x, "y": agent.state.y,
                            "heading": agent.state.heading, "m": agent.true_maneuver.name,
                            # the frame's state is the one the plain constructor makes from SUMO's sample
                            "plain_state": agent.state == observer.samples["V"].state(now, agent.state.dims),
                            "position_read_only": not agent.state.position.flags.writeable,
                            "history_times": [round(float(t), 3) for t in agent.history.trajectory().t]})
            print(json.dumps(row))
            if row["arrived"] == ["V"]:
                break
            session.step()
        # The ego's stop ends after V's arrival; it drives to the end of its edge and arrives.
        stepped = 0
        while observer.read() and stepped < steps:
            session.step()
            stepped += 1
        ego_left = observer.ego_sample is None
        observer.move_to(3.0, 4.0)
        print(json.dumps({"end": {"t": round(session.state_time(), 3), "ego_left": ego_left,
                                  "ego_arrived": observer.ego_arrived,
                                  "ego_in_sumo": "ego" in sim.vehicle.getIDList(),
                                  "poi": list(sim.poi.getPosition(OBSERVER_POI)),
                                  "tracked": sorted(observer.tracked_ids())}}))


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]), int(sys.argv[3]))
