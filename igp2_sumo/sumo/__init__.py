"""The bridge to SUMO: the only layer that imports libsumo/traci.

Modules:
- session: starting and closing the one SUMO simulation of this process
- scenario: the ego, its goal, every vehicle's route and random instances of a config
- scenario_events: scripted behaviours of scenario vehicles that SUMO cannot express itself
- episode: the step loop of one run and its end rules (goal, collision, off route, stuck, time)
- observer: the ego's observations each step, converted to the planner frame
- line_of_sight: which vehicles the ego can see past other vehicles and building polygons
- maneuver_truth: a SUMO vehicle's true current maneuver (the simulated maneuver detector)
- ego_control: moving the ego where the agent says and keeping its SUMO route meaningful
- ego_ring_traffic: random traffic kept around the ego in the towns ("ego-ring" mode)
- gui_overlays: goals, predictions and the ego's plan drawn into sumo-gui
- replay: `igp2-sumo gui`: sumo-gui on a network, a config or a finished run
"""
