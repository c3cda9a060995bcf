"""The road map read from a SUMO network: lanes, connections, junctions and roundabouts.

Modules (the lowest layer; it imports nothing else of the package):
- geometry: angle wrapping, the oriented-box overlap test and time derivatives every layer uses
- memo: values derived from a map object, kept on the object itself
- polyline: 2-D polylines with arc-length (Frenet) coordinates, under every lane and path
- lane: lanes, lane links and junction connections as SUMO defines them
- junction: junctions with SUMO's right-of-way (foe and response) tables
- road_map: `RoadMap.from_sumo`, the spatial index and position-to-lane queries, lane routes
- sumo_config: which network, routes and additional files a `.sumocfg` names
"""

from igp2_sumo.map.junction import Junction
from igp2_sumo.map.lane import Connection, Lane, LaneLink, RightOfWay, TurnDirection
from igp2_sumo.map.polyline import Polyline
from igp2_sumo.map.geometry import wrap_angle
from igp2_sumo.map.road_map import MapLoadError, RoadMap, Roundabout

__all__ = ["Connection", "Junction", "Lane", "LaneLink", "MapLoadError", "Polyline", "RightOfWay",
           "RoadMap", "Roundabout", "TurnDirection", "wrap_angle"]
