"""Bad input to `igp2-sumo run` is one line on stderr naming the option, file or vehicle, exit 2.

Every case is a real CLI subprocess; none of them may leave a run folder behind, since the
input is refused before SUMO starts.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
S1 = REPO / "experiments" / "s1.sumocfg"
S1_ROUTES = REPO / "routes" / "s1.rou.xml"
S1_NET = REPO / "networks" / "s1" / "s1.net.xml"

pytestmark = pytest.mark.timeout(120)


def cli(*args, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "igp2_sumo.cli", *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, timeout=110)


def assert_one_line_error(result: subprocess.CompletedProcess, *words: str) -> str:
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("igp2-sumo: error: ")
    for word in words:
        assert word in lines[0]
    return lines[0]


def s1_variant(folder: Path, name: str, old: str, new: str) -> Path:
    """A copy of S1 whose route file has `old` replaced by `new`."""
    routes = S1_ROUTES.read_text()
    assert old in routes
    (folder / f"{name}.rou.xml").write_text(routes.replace(old, new))
    config = S1.read_text().replace("../networks/s1/s1.net.xml", str(S1_NET)).replace(
        "../routes/s1.rou.xml", f"{name}.rou.xml")
    config = "\n".join(line for line in config.splitlines() if "igp2-events" not in line)
    path = folder / f"{name}.sumocfg"
    path.write_text(config)
    return path


@pytest.mark.parametrize("option", ["--instance", "--seed"])
def test_a_negative_instance_or_seed_is_one_line(tmp_path, option):
    result = cli("run", S1, option, "-1", "--out", tmp_path / "run", cwd=tmp_path)
    assert_one_line_error(result, option, "-1")
    assert not (tmp_path / "run").exists()


def test_a_negative_route_seed_is_one_line(tmp_path):
    net = REPO / "networks" / "town1" / "town1.net.xml"
    result = cli("run", "--net", net, "--route-seed", "-1", "--out", tmp_path / "run", cwd=tmp_path)
    assert_one_line_error(result, "--route-seed", "-1")
    assert not (tmp_path / "run").exists()


def test_a_route_with_disconnected_edges_names_the_file_and_vehicle(tmp_path):
    config = s1_variant(tmp_path, "gap", '<route edges="E_west E_south"/>', '<route edges="E_south E_west"/>')
    result = cli("run", config, "--planner", "cvel", "--out", tmp_path / "run", cwd=tmp_path)
    line = assert_one_line_error(result, "gap.rou.xml", "'V1'", "'E_south'", "'E_west'")
    assert "connect" in line
    assert not (tmp_path / "run").exists()


def test_an_ego_departing_after_the_end_names_the_file_and_the_ego(tmp_path):
    config = s1_variant(tmp_path, "late", 'id="ego" type="ego_car" depart="0"', 'id="ego" type="ego_car" depart="75"')
    result = cli("run", config, "--planner", "cvel", "--out", tmp_path / "run", cwd=tmp_path)
    assert_one_line_error(result, "late.rou.xml", "'ego'", "t=75 s", "t=60 s")
    assert not (tmp_path / "run").exists()
    # the same ego within a longer --max-time is a valid run
    ok = cli("run", config, "--planner", "cvel", "--max-time", "85", "--out", tmp_path / "run", cwd=tmp_path)
    assert ok.returncode in (0, 1), ok.stderr
    assert "igp2-sumo: error" not in ok.stderr
