"""The foreign-network corpus: its networks build with real netgenerate/netconvert, and
bench_networks.py runs planners on them end to end (one real `igp2-sumo run` per row)."""

from __future__ import annotations

import csv
import re
import subprocess
import sys
from pathlib import Path

import pytest

sumolib = pytest.importorskip("sumolib")

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "experiments" / "foreign"))

import make_corpus  # noqa: E402

_HEADER = re.compile(r"<!-- generated on .*?-->", re.DOTALL)


def _entry(name: str) -> make_corpus.GeneratedNet:
    (entry,) = make_corpus.entries([name])
    return entry


def test_corpus_has_at_least_twenty_networks_that_exist_or_build():
    names = [e.name for e in make_corpus.CORPUS]
    assert len(names) == len(set(names)) >= 20
    bundled = [e for e in make_corpus.CORPUS if isinstance(e, make_corpus.BundledNet)]
    missing = [e.path for e in bundled if not make_corpus.net_path(e).is_file()]
    assert not missing, f"bundled networks not shipped by this eclipse-sumo: {missing}"


def test_roundabout_network_is_built_with_its_roundabouts(tmp_path):
    path = make_corpus.build(_entry("roundabout2_2lane"), nets_dir=tmp_path)
    net = sumolib.net.readNet(str(path))
    assert len(net.getRoundabouts()) == 2
    ring = net.getEdge("ring0_0")
    assert ring.getLaneNumber() == 2
    # Every arm that enters a roundabout has a way out of it into another arm.
    entering = net.getEdge("in0_1")
    assert entering.getOutgoing(), "an entry arm leads nowhere"


def test_generated_networks_are_deterministic_and_keep_their_traffic_lights(tmp_path):
    entry = _entry("rand_s4242_tls")
    first = make_corpus.build(entry, nets_dir=tmp_path / "a")
    second = make_corpus.build(entry, nets_dir=tmp_path / "b")
    assert _HEADER.sub("", first.read_text()) == _HEADER.sub("", second.read_text())
    net = sumolib.net.readNet(str(first), withPrograms=True)
    assert net.getTrafficLights(), "--tls.guess gave a network without traffic lights"
    plain = sumolib.net.readNet(str(make_corpus.build(_entry("grid4"), nets_dir=tmp_path)), withPrograms=True)
    assert not plain.getTrafficLights()


def test_unknown_network_name_is_refused_with_the_known_names():
    with pytest.raises(ValueError, match="unknown corpus network.*nosuchnet.*grid4"):
        make_corpus.entries(["nosuchnet"])


def test_bench_runs_each_network_and_route_and_prints_a_total(tmp_path):
    out = tmp_path / "table.csv"
    proc = subprocess.run(
        [sys.executable, str(REPO / "benchmarks" / "bench_networks.py"), "--only", "roundabout1", "sumo_rilsa1",
         "--routes", "1", "--max-time", "10", "--planners", "cvel", "--out", str(out),
         "--artifacts", str(tmp_path / "runs"), "--nets-dir", str(tmp_path / "nets")],
        capture_output=True, text=True, timeout=300, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    rows = list(csv.DictReader(out.open()))
    assert [(r["network"], r["route"], r["planner"]) for r in rows] == [("roundabout1", "1", "cvel"),
                                                                       ("sumo_rilsa1", "1", "cvel")]
    by_net = {r["network"]: r for r in rows}
    # A 10 s run on the roundabout starts, drives and is timed by its summary.json.
    ran = by_net["roundabout1"]
    assert ran["outcome"] in ("reached", "timeout", "stuck", "collision", "off_route")
    assert float(ran["driving_s"]) > 0 and float(ran["plan_median_ms"]) > 0
    assert (tmp_path / "runs" / "roundabout1" / "cvel-route1" / "summary.json").is_file()
    # RiLSA1 is too small for a 300 m route: recorded with the CLI's reason, and the bench goes on.
    small = by_net["sumo_rilsa1"]
    assert small["outcome"] == "no-route" and "no route of at least 300 m" in small["reason"]
    assert "| roundabout1 | 1 | cvel |" in proc.stdout and "| sumo_rilsa1 | 1 | cvel |" in proc.stdout
    assert "cvel: reached " in proc.stdout and "/1 started (2 runs on 2 networks; not started: 1)" in proc.stdout
    assert "tracebacks 0" in proc.stdout
    # The CSV gives back the same table.
    again = subprocess.run([sys.executable, str(REPO / "benchmarks" / "bench_networks.py"), "--from-csv", str(out)],
                           capture_output=True, text=True, timeout=60, cwd=REPO)
    assert again.returncode == 0 and "| roundabout1 | 1 | cvel |" in again.stdout
