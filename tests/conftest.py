"""Shared test fixtures: SUMO tools, generated networks, the OSM networks shipped with SUMO.

Networks are built once per test session into a temporary folder and cached by their
arguments, so any number of tests can ask for the same network cheaply.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

REPO = Path(__file__).resolve().parents[1]

# Property tests must give the same verdict on every run and machine.
settings.register_profile("deterministic", derandomize=True, database=None, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "deterministic"))



@dataclass(frozen=True)
class Run:
    """One `igp2-sumo run` subprocess: its exit code, output, and run folder."""

    returncode: int
    stdout: str
    stderr: str
    out: Path

    @property
    def summary(self) -> dict:
        return json.loads((self.out / "summary.json").read_text())

# -- SUMO installation ----------------------------------------------------------------------
def sumo_home() -> Path:
    """The SUMO installation: $SUMO_HOME if set, else the `eclipse-sumo` package."""
    if os.environ.get("SUMO_HOME"):
        return Path(os.environ["SUMO_HOME"])
    import sumo

    return Path(sumo.SUMO_HOME)


def sumo_binary(name: str) -> str:
    """Path of a SUMO tool (netgenerate, netconvert, sumo, ...); skips the test if absent."""
    for folder in (Path(sys.executable).parent, sumo_home() / "bin"):
        candidate = folder / name
        if candidate.exists():
            return str(candidate)
    found = shutil.which(name)
    if found is None:
        pytest.skip(f"SUMO tool {name!r} is not installed")
    return found


def run_tool(args: list[str], cwd: Path) -> None:
    """Run a SUMO tool and fail the test with its stderr when it does not succeed."""
    result = subprocess.run(args, cwd=cwd, capture_output=True, text=True)
    if result.returncode != 0:
        pytest.fail(f"{Path(args[0]).name} failed ({result.returncode}): {result.stderr.strip()}")


# -- generated networks ---------------------------------------------------------------------
#: Small, fast networks of each netgenerate kind [m].
NETGEN_KINDS = {
    "grid": ["--grid", "--grid.number", "3", "--grid.length", "100"],
    "spider": ["--spider", "--spider.arm-number", "5", "--spider.circle-number", "2",
               "--spider.space-radius", "80"],
    "random": ["--rand", "--rand.iterations", "40", "--rand.min-distance", "60",
               "--rand.max-distance", "200"],
}


@pytest.fixture(scope="session")
def netgen(tmp_path_factory):
    """`netgen(kind, lanes=1, seed=0, *extra, pedestrians=False)` -> Path of a cached .net.xml.

    kind is grid, spider or random; lanes the lanes per edge (1..4); extra any further
    netgenerate options (e.g. "--no-turnarounds", "--tls.guess"). With pedestrians, netconvert
    adds sidewalks and crossings.
    """
    folder = tmp_path_factory.mktemp("netgen")
    cache: dict[tuple, Path] = {}

    def build(kind: str, lanes: int = 1, seed: int = 0, *extra: str, pedestrians: bool = False) -> Path:
        key = (kind, lanes, seed, extra, pedestrians)
        if key in cache:
            return cache[key]
        name = f"{kind}_{lanes}l_s{seed}_{len(cache)}"
        net = folder / f"{name}.net.xml"
        run_tool([sumo_binary("netgenerate"), *NETGEN_KINDS[kind], "--default.lanenumber", str(lanes),
                  "--seed", str(seed), *extra, "--no-warnings", "-o", str(net)], cwd=folder)
        if pedestrians:
            plain = net
            net = folder / f"{name}_ped.net.xml"
            run_tool([sumo_binary("netconvert"), "-s", str(plain), "--sidewalks.guess",
                      "--crossings.guess", "--no-warnings", "-o", str(net)], cwd=folder)
        cache[key] = net
        return net

    return build


@pytest.fixture(scope="session")
def netconvert_plain(tmp_path_factory):
    """`netconvert_plain(name, nodes_xml, edges_xml, *options)` -> Path of a .net.xml.

    nodes_xml / edges_xml are the inner XML of <nodes> / <edges>; coordinates are kept as
    written (`--offset.disable-normalization`).
    """
    folder = tmp_path_factory.mktemp("plain")

    def build(name: str, nodes_xml: str, edges_xml: str, *options: str) -> Path:
        nod = folder / f"{name}.nod.xml"
        edg = folder / f"{name}.edg.xml"
        net = folder / f"{name}.net.xml"
        nod.write_text(f"<nodes>\n{nodes_xml}\n</nodes>\n")
        edg.write_text(f"<edges>\n{edges_xml}\n</edges>\n")
        run_tool([sumo_binary("netconvert"), "-n", str(nod), "-e", str(edg),
                  "--offset.disable-normalization", "--no-warnings", *options, "-o", str(net)],
                 cwd=folder)
        return net

    return build


# -- real-world networks --------------------------------------------------------------------
#: OSM-derived networks shipped with eclipse-sumo that load in under a second each: a town
#: centre (traffic lights), a suburb with a roundabout, and a 740-edge town with rail crossings.
OSM_NETWORKS = ("tools/game/fkk_in/ingolstadt.net.xml.gz", "tools/game/A10KW/osm.net.xml",
                "tools/game/DRT/osm.net.xml")


def osm_network_paths() -> list[Path]:
    """The OSM networks that this SUMO installation ships (may be fewer than listed)."""
    return [p for p in (sumo_home() / rel for rel in OSM_NETWORKS) if p.exists()]


@pytest.fixture(scope="session")
def osm_networks() -> list[Path]:
    """Paths of the shipped OSM networks; skips when the installation has none."""
    paths = osm_network_paths()
    if not paths:
        pytest.skip(f"no OSM networks under {sumo_home() / 'tools'}")
    return paths


# -- scenario networks ----------------------------------------------------------------------
def scenario_network(name: str) -> Path:
    """networks/<name>/<name>.net.xml of this repository (may not exist yet)."""
    return REPO / "networks" / name / f"{name}.net.xml"


# -- loading --------------------------------------------------------------------------------
@pytest.fixture(scope="session")
def load_map():
    """`load_map(path)` -> RoadMap, read once per session per path."""
    from igp2_sumo.map import RoadMap

    cache: dict[Path, RoadMap] = {}

    def load(path) -> RoadMap:
        path = Path(path)
        if path not in cache:
            cache[path] = RoadMap.from_sumo(path)
        return cache[path]

    return load


#: Modules whose shared fixtures run many simulations: collected first, so that with
#: `pytest -n 2 --dist loadfile` (the README's test command) they start at once on their
#: own workers instead of ending the suite with one worker busy and the other idle.
SLOW_MODULES = ("test_town_runs", "test_scenarios", "test_bridge", "test_sweep", "test_goal_recognition")


def pytest_collection_modifyitems(items):
    def rank(item) -> int:
        name = Path(str(item.fspath)).stem
        return SLOW_MODULES.index(name) if name in SLOW_MODULES else len(SLOW_MODULES)

    items.sort(key=rank)   # stable: the order inside a module is kept


def read_terminal(master: int) -> bytes:
    """Everything a child process writes to the pseudo-terminal `master` until it closes its end."""
    shown = bytearray()
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:          # EIO: the child closed its end
            break
        if not chunk:
            break
        shown.extend(chunk)
    return bytes(shown)
