"""The foreign-network corpus: networks nobody here tuned IGP2 for.

Two kinds of entry, listed in CORPUS:
- bundled: a network that ships with the installed eclipse-sumo package (under SUMO_HOME),
  used in place, never copied or downloaded;
- generated: a network this script builds with netgenerate (grid, spider, rand; with and
  without guessed traffic lights) or netconvert (roundabouts from plain XML), with fixed
  seeds, into experiments/foreign/nets/ (not committed: SUMO stamps each file with a date).

`python experiments/foreign/make_corpus.py [--only NAME...] [--force]` builds the generated
ones that are missing and prints every entry with its path.
"""

from __future__ import annotations

import argparse
import math
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
NETS_DIR = HERE / "nets"


@dataclass(frozen=True)
class BundledNet:
    """A network shipped with eclipse-sumo, at `path` relative to SUMO_HOME."""

    name: str
    path: str
    note: str


@dataclass(frozen=True)
class GeneratedNet:
    """A network built by netgenerate (`args`) or from plain XML roundabouts (`roundabouts`)."""

    name: str
    note: str
    args: tuple[str, ...] = ()
    roundabouts: tuple[tuple[float, float], ...] = field(default_factory=tuple)
    roundabout_radius: float = 20.0
    arm_length: float = 150.0
    lanes: int = 1
    tls: bool = False


_GRID = ("--grid", "--grid.number", "4", "--grid.length", "120")
_SPIDER = ("--spider", "--spider.arm-number", "5", "--spider.circle-number", "4", "--spider.space-radius", "70")
_RAND = ("--rand", "--rand.iterations", "30", "--rand.min-distance", "40", "--rand.max-distance", "100")

CORPUS: tuple[BundledNet | GeneratedNet, ...] = (
    # netgenerate grids
    GeneratedNet("grid4", "4x4 grid, 120 m blocks, 2 lanes, priority junctions", _GRID + ("-L", "2")),
    GeneratedNet("grid4_tls", "4x4 grid, 120 m blocks, 2 lanes, guessed traffic lights",
                 _GRID + ("-L", "2", "--tls.guess", "true")),
    GeneratedNet("grid5_1lane_tls", "5x5 grid, 100 m blocks, 1 lane, guessed traffic lights",
                 ("--grid", "--grid.number", "5", "--grid.length", "100", "-L", "1", "--tls.guess", "true")),
    GeneratedNet("grid_6x3", "6x3 grid, 150 m x 80 m blocks, 1 lane, attached 60 m stubs",
                 ("--grid", "--grid.x-number", "6", "--grid.y-number", "3", "--grid.x-length", "150",
                  "--grid.y-length", "80", "--grid.attach-length", "60", "-L", "1")),
    # netgenerate spiders
    GeneratedNet("spider5", "spider, 5 arms, 4 circles 70 m apart, 1 lane", _SPIDER + ("-L", "1")),
    GeneratedNet("spider5_tls", "spider, 5 arms, 4 circles, 2 lanes, guessed traffic lights",
                 _SPIDER + ("-L", "2", "--tls.guess", "true")),
    GeneratedNet("spider6_nocenter", "spider, 6 arms, 3 circles 90 m apart, no centre node",
                 ("--spider", "--spider.arm-number", "6", "--spider.circle-number", "3",
                  "--spider.space-radius", "90", "--spider.omit-center", "-L", "1")),
    # netgenerate random networks, seeds of our choice
    GeneratedNet("rand_s11", "random, seed 11, 1 lane", _RAND + ("--seed", "11", "-L", "1")),
    GeneratedNet("rand_s4242_tls", "random, seed 4242, guessed traffic lights (issue 17's example)",
                 _RAND + ("--seed", "4242", "--tls.guess", "true")),
    GeneratedNet("rand_s7_2lane", "random, seed 7, 2 lanes, 40 iterations",
                 ("--rand", "--rand.iterations", "40", "--rand.min-distance", "50", "--rand.max-distance", "120",
                  "--seed", "7", "-L", "2")),
    GeneratedNet("rand_grid_s5_tls", "random on a 80 m grid, seed 5, guessed traffic lights",
                 ("--rand", "--rand.grid", "--rand.iterations", "40", "--rand.min-distance", "80",
                  "--seed", "5", "--tls.guess", "true")),
    # netconvert roundabouts from plain XML
    GeneratedNet("roundabout1", "one 4-arm roundabout, radius 20 m, 150 m arms, 1 lane", roundabouts=((0.0, 0.0),)),
    GeneratedNet("roundabout2_2lane", "two 4-arm roundabouts 250 m apart, radius 25 m, 2 lanes",
                 roundabouts=((0.0, 0.0), (250.0, 0.0)), roundabout_radius=25.0, lanes=2),
    GeneratedNet("roundabout2x2_tls", "2x2 roundabouts 220 m apart, guessed traffic lights at the arms' ends",
                 roundabouts=((0.0, 0.0), (220.0, 0.0), (0.0, 220.0), (220.0, 220.0)), tls=True),
    # bundled with eclipse-sumo (SUMO_HOME)
    BundledNet("sumo_cross", "tools/game/cross/cross.net.xml", "the game's crossing, traffic light"),
    BundledNet("sumo_square", "tools/game/square/square.net.xml", "the game's square of traffic lights"),
    BundledNet("sumo_grid6", "tools/game/grid6/grid6.net.xml", "the game's 6x6 grid"),
    BundledNet("sumo_kuehne", "tools/game/kuehne/kuehne.net.xml", "the game's Kuehne town"),
    BundledNet("sumo_corridor", "tools/game/corridor/corridor.net.xml", "the game's corridor"),
    BundledNet("sumo_highway", "tools/game/highway/highway.net.xml", "the game's highway"),
    BundledNet("sumo_ramp", "tools/game/ramp/ramp.net.xml", "the game's on-ramp"),
    BundledNet("sumo_ingolstadt", "tools/game/fkk_in/ingolstadt.net.xml.gz", "an Ingolstadt junction (OSM)"),
    BundledNet("sumo_fokr_bs", "tools/game/fokr_bs_demo/fokr_bs.net.xml.gz", "a Braunschweig junction"),
    BundledNet("sumo_bs3d", "tools/game/bs3d/bs.net.xml", "Braunschweig 3D city cut"),
    BundledNet("sumo_a10kw", "tools/game/A10KW/osm.net.xml", "A10 motorway junction (OSM)"),
    BundledNet("sumo_racing", "tools/game/racing/spreewaldring.net.xml", "Spreewaldring race track"),
    BundledNet("sumo_rilsa1", "tools/sumolib/scenario/scenarios/RiLSA1/rilsa1.net.xml",
               "RiLSA guideline junction, traffic light"),
    BundledNet("sumo_rilsa1_both_tls", "tools/sumolib/scenario/scenarios/RiLSA1BothTLS/rilsa1both.net.xml",
               "two RiLSA junctions, both with traffic lights"),
    BundledNet("sumo_rilsa1_out_tls", "tools/sumolib/scenario/scenarios/RiLSA1OutTLS/rilsa1.net.xml",
               "RiLSA junction with outer traffic lights"),
    BundledNet("sumo_rilsa_example2", "tools/sumolib/scenario/scenarios/RealWorld/RiLSA_example2/rilsa2.net.xml",
               "RiLSA real-world example 2"),
)


def sumo_home() -> Path:
    """SUMO_HOME of the installed eclipse-sumo package."""
    import sumo

    return Path(sumo.SUMO_HOME)


def net_path(entry: BundledNet | GeneratedNet, nets_dir: Path = NETS_DIR) -> Path:
    """Where the entry's .net.xml is (bundled) or will be built into `nets_dir` (generated)."""
    if isinstance(entry, BundledNet):
        return sumo_home() / entry.path
    return Path(nets_dir) / f"{entry.name}.net.xml"


def entries(only: list[str] | None = None) -> list[BundledNet | GeneratedNet]:
    """The corpus, or the named entries of it; raises ValueError naming unknown names."""
    if not only:
        return list(CORPUS)
    by_name = {e.name: e for e in CORPUS}
    unknown = [n for n in only if n not in by_name]
    if unknown:
        raise ValueError(f"unknown corpus network(s) {', '.join(unknown)}; known: {', '.join(by_name)}")
    return [by_name[n] for n in only]


def _tool(name: str) -> str:
    path = sumo_home() / "bin" / name
    return str(path) if path.exists() else (shutil.which(name) or name)


def _run(cmd: list[str]) -> None:
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{Path(cmd[0]).name} failed ({proc.returncode}): {proc.stderr.strip()[-400:]}")


def _roundabout_plain(entry: GeneratedNet, nod: Path, edg: Path) -> None:
    """Plain XML of 4-arm roundabouts at entry.roundabouts; neighbours share an arm."""
    r, arm, lanes = entry.roundabout_radius, entry.arm_length, entry.lanes
    centres = list(entry.roundabouts)
    nodes: dict[str, tuple[float, float]] = {}
    edges: list[tuple[str, str, str, int]] = []
    rings: list[tuple[list[str], list[str]]] = []
    directions = ((1, 0), (0, 1), (-1, 0), (0, -1))  # E, N, W, S
    for k, (cx, cy) in enumerate(centres):
        ring_nodes = []
        for d, (dx, dy) in enumerate(directions):
            nid = f"r{k}_{d}"
            nodes[nid] = (cx + r * dx, cy + r * dy)
            ring_nodes.append(nid)
        ring_edges = []
        for d in range(4):
            a, b = ring_nodes[d], ring_nodes[(d + 1) % 4]  # counter-clockwise (right-hand traffic)
            eid = f"ring{k}_{d}"
            edges.append((eid, a, b, lanes))
            ring_edges.append(eid)
        rings.append((ring_nodes, ring_edges))
    linked: set[frozenset[int]] = set()
    for k, (cx, cy) in enumerate(centres):
        for d, (dx, dy) in enumerate(directions):
            ring_node = f"r{k}_{d}"
            neighbour = None
            for j, (ox, oy) in enumerate(centres):
                if j != k and math.isclose((ox - cx) * dy, (oy - cy) * dx, abs_tol=1e-6) \
                        and (ox - cx) * dx + (oy - cy) * dy > 0:
                    if neighbour is None or math.dist((cx, cy), (ox, oy)) < math.dist((cx, cy), centres[neighbour]):
                        neighbour = j
            if neighbour is not None:
                pair = frozenset((k, neighbour))
                if pair in linked:
                    continue
                linked.add(pair)
                other = f"r{neighbour}_{(d + 2) % 4}"
                edges.append((f"l{k}_{neighbour}", ring_node, other, lanes))
                edges.append((f"l{neighbour}_{k}", other, ring_node, lanes))
            else:
                end = f"a{k}_{d}"
                nodes[end] = (cx + (r + arm) * dx, cy + (r + arm) * dy)
                edges.append((f"in{k}_{d}", end, ring_node, lanes))
                edges.append((f"out{k}_{d}", ring_node, end, lanes))
    nod.write_text("<nodes>\n" + "".join(
        f'    <node id="{n}" x="{x:.2f}" y="{y:.2f}" type="{"traffic_light" if entry.tls and n.startswith("a") else "priority"}"/>\n'
        for n, (x, y) in nodes.items()) + "</nodes>\n")
    lines = [f'    <edge id="{e}" from="{a}" to="{b}" numLanes="{n}" speed="13.89"/>\n' for e, a, b, n in edges]
    lines += [f'    <roundabout nodes="{" ".join(rn)}" edges="{" ".join(re)}"/>\n' for rn, re in rings]
    edg.write_text("<edges>\n" + "".join(lines) + "</edges>\n")


def build(entry: GeneratedNet, force: bool = False, nets_dir: Path = NETS_DIR) -> Path:
    """Build one generated network into `nets_dir` (if missing or forced); returns its path."""
    out = net_path(entry, nets_dir)
    if out.exists() and not force:
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    common = ["--no-warnings", "true", "-o", str(out)]
    if entry.roundabouts:
        with tempfile.TemporaryDirectory() as tmp:
            nod, edg = Path(tmp) / "net.nod.xml", Path(tmp) / "net.edg.xml"
            _roundabout_plain(entry, nod, edg)
            _run([_tool("netconvert"), "-n", str(nod), "-e", str(edg), "--roundabouts.guess", "true"] + common)
    else:
        _run([_tool("netgenerate"), *entry.args] + common)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="+", metavar="NAME", help="only these corpus networks")
    parser.add_argument("--force", action="store_true", help="rebuild generated networks that exist")
    parser.add_argument("--nets-dir", type=Path, default=NETS_DIR, help="where generated networks go")
    args = parser.parse_args(argv)
    try:
        chosen = entries(args.only)
    except ValueError as exc:
        print(f"make_corpus: {exc}", file=sys.stderr)
        return 2
    for entry in chosen:
        if isinstance(entry, GeneratedNet):
            try:
                build(entry, force=args.force, nets_dir=args.nets_dir)
            except RuntimeError as exc:
                print(f"make_corpus: {entry.name}: {exc}", file=sys.stderr)
                return 1
        path = net_path(entry, args.nets_dir)
        state = "ok" if path.exists() else "MISSING"
        print(f"{entry.name:22s} {state:7s} {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
