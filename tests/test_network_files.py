"""The example networks of ``hevptm corridor --net`` (``data/networks/``): every shipped network and its
demand is there and parses, the demand uses the network's edges, the eco route the README runs on each
exists with fixed-time signals on it, and the Monaco cut carries its real elevation along the route."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from hevptm.sim.network import read_eco_route

ROOT = Path(__file__).resolve().parents[1]
NETWORKS = ROOT / "data/networks"
README = (ROOT / "README.md").read_text()
#: The eco route of each network in the README's network table: its ``--eco-route`` or ``--eco-from/--eco-to``.
COMMAND = re.compile(r"hevptm corridor --net \$D/(\w+)/\1\.net\.xml --routes \$D/\1/\1\.rou\.xml "
                     r"(?:--eco-route \"([^\"]+)\"|--eco-from[= ](\S+) --eco-to[= ](\S+))")
MONACO_ROUTE = ("1727#4 1727#5 -1701#2 -1701#0 1609#0 1609#2 1609#3 -1456#1 -1456#0 1345#1 1481 "
                "-427919#0 -427919#1")


def _readme_routes() -> dict:
    return {m.group(1): dict(eco_route=m.group(2), eco_from=m.group(3), eco_to=m.group(4))
            for m in COMMAND.finditer(README)}


def test_every_network_folder_is_in_the_readme_table_and_ships_its_files():
    folders = sorted(p.name for p in NETWORKS.iterdir() if p.is_dir())
    assert "monaco" in folders
    assert sorted(_readme_routes()) == folders
    for name in folders:
        for suffix in ("net", "rou"):
            assert (NETWORKS / name / f"{name}.{suffix}.xml").is_file(), f"{name}/{name}.{suffix}.xml"


@pytest.mark.parametrize("name", sorted(p.name for p in NETWORKS.iterdir() if p.is_dir()))
def test_the_network_and_its_demand_parse_and_the_readme_route_has_fixed_time_signals(name):
    net = ET.parse(NETWORKS / name / f"{name}.net.xml").getroot()
    assert net.tag == "net"
    edges = {e.get("id") for e in net.iter("edge") if e.get("function") != "internal"}
    tls = list(net.iter("tlLogic"))
    assert tls and {t.get("type") for t in tls} == {"static"}
    trips = list(ET.parse(NETWORKS / name / f"{name}.rou.xml").getroot().iter("trip"))
    assert len(trips) >= 500
    assert all(t.get("from") in edges and t.get("to") in edges for t in trips)
    route = read_eco_route(NETWORKS / name / f"{name}.net.xml", **_readme_routes()[name])
    assert len(route.signals) >= 1
    assert {s.program_type for s in route.signals} == {"static"}
    assert route.first_stop_bar_m() > 100.0


def _lane0_z(net_root, edge_id: str) -> np.ndarray:
    edge = next(e for e in net_root.iter("edge") if e.get("id") == edge_id)
    lane = edge.find("lane")
    return np.array([float(p.split(",")[2]) for p in lane.get("shape").split()])


def test_the_monaco_cut_carries_the_measured_climb_from_the_port():
    """The README's Monaco route: four signals, from the harbour (about 4 m) up 65 m of real terrain; the z
    of the lane shapes varies within edges (not one value per edge) and the smoothed grade is a city
    street's (up to 17 % for 60 m, 4 % or more over half the route), not a spike
    of the shape points."""
    assert _readme_routes()["monaco"]["eco_route"] == MONACO_ROUTE
    net_file = NETWORKS / "monaco/monaco.net.xml"
    route = read_eco_route(net_file, MONACO_ROUTE)
    assert [s.tls_id for s in route.signals] == ["9424", "cluster_5604_5747", "11141", "15335"]
    z = np.asarray(route.z_m)
    assert z[0] == pytest.approx(4.0, abs=1.0) and z[-1] == pytest.approx(68.5, abs=1.0)
    grade = 100.0 * np.diff(z) / np.diff(route.s_m)
    assert 12.0 < grade.max() < 20.0 and grade.min() > -5.0
    assert np.mean(grade > 4.0) > 0.4
    root = ET.parse(net_file).getroot()
    climbing = _lane0_z(root, "-1701#2")
    assert len(climbing) > 2 and np.ptp(climbing) > 10.0 and len(np.unique(climbing)) > 2
