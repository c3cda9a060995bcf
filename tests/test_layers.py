"""The bridge is the one place that talks to SUMO: no module outside igp2_sumo/sumo/ imports
libsumo or traci, or calls a SUMO domain (`sim.vehicle...`, `context.sim.simulation...`)."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "igp2_sumo"
SUMO_MODULES = {"libsumo", "traci"}
#: TraCI domains a SUMO handle (`sim`) exposes.
DOMAINS = {"vehicle", "simulation", "poi", "polygon", "gui", "trafficlight", "vehicletype", "route", "edge", "lane",
           "junction", "person"}


def sumo_uses(path: Path) -> list[str]:
    """'line: what' for each libsumo/traci import and SUMO domain access in a module."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found += [f"{node.lineno}: import {a.name}" for a in node.names if a.name.split(".")[0] in SUMO_MODULES]
        elif isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] in SUMO_MODULES:
            found.append(f"{node.lineno}: from {node.module} import ...")
        elif isinstance(node, ast.Attribute) and node.attr in DOMAINS:
            base = node.value
            if (isinstance(base, ast.Name) and base.id == "sim") or (isinstance(base, ast.Attribute) and base.attr == "sim"):
                found.append(f"{node.lineno}: sim.{node.attr}")
    return found


def test_no_sumo_call_outside_the_bridge():
    outside = {str(p.relative_to(PACKAGE)): uses for p in sorted(PACKAGE.rglob("*.py"))
               if "sumo" not in p.relative_to(PACKAGE).parts[:1] and (uses := sumo_uses(p))}
    assert outside == {}


def test_the_check_sees_the_bridges_own_calls():
    """The same check finds the SUMO calls of the bridge's episode loop (so it can fail)."""
    uses = sumo_uses(PACKAGE / "sumo" / "episode.py")
    assert any("sim.simulation" in u for u in uses) and any("sim.vehicle" in u for u in uses)
