"""The corridor study on a user's SUMO network (``--net/--routes/--eco-route``): a two-signal grid built by
SUMO's ``netgenerate`` run through real SUMO, its resume and unit keys (the files' contents), the grade
read from the lane shapes, and the refusals of a network the study cannot use."""

from __future__ import annotations

import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from hevptm.formulations.params import ParameterError
from hevptm.formulations.scenario import load_scenario
from hevptm.sim import corridor_run
from hevptm.sim.corridor_network import sumo_binary
from hevptm.sim.network import NetworkError, read_eco_route
from hevptm.studies import corridor as cs
from hevptm.studies import cli, joint, sequential
from hevptm.studies.corridor_vehicle import score_trace, trace_1s

ROUTE = "left0A0 A0B0 B0right0"
DEMAND = """<routes>
    <vType id="car" length="4.5" minGap="2.5" sigma="0.5"/>
    <flow id="we" type="car" begin="0" end="3600" from="left0A0" to="B0right0" vehsPerHour="{we}"/>
    <flow id="ew" type="car" begin="0" end="3600" from="right0B0" to="A0left0" vehsPerHour="300"/>
    <trip id="t0" type="car" depart="5" from="top0A0" to="A0bottom0"/>
    <flow id="sn" type="car" begin="0" end="3600" from="bottom1B0" to="B0top1" vehsPerHour="200"/>
</routes>
"""
SMALL = dict(vehicles=2, batch_size=2, warmup=120.0, spacing=60.0, jitter=20.0, seed=3)


def _grid(path: Path, attach_m: float = 250.0) -> Path:
    """A 2 x 1 grid of signalized junctions A0, B0 (netgenerate's guessed fixed-time signals)."""
    subprocess.run([sumo_binary("netgenerate"), "--grid", "--grid.x-number", "2", "--grid.y-number", "1",
                    "--grid.length", "300", "--grid.attach-length", f"{attach_m:g}", "--default.lanenumber", "2",
                    "--default.speed", "13.89", "--tls.guess", "true", "--no-turnarounds", "true",
                    "--output-file", str(path)], check=True, capture_output=True)
    return path


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    d = tmp_path_factory.mktemp("grid")
    net = _grid(d / "grid.net.xml")
    routes = d / "grid.rou.xml"
    routes.write_text(DEMAND.format(we=500))
    return net, routes


@pytest.fixture(scope="module")
def study(grid, tmp_path_factory):
    net, routes = grid
    out = tmp_path_factory.mktemp("netstudy") / "run"
    n0 = len(corridor_run.RUN_COUNTER)
    summary = cs.run_corridor(dict(SMALL, net=str(net), routes=str(routes), eco_route=ROUTE, no_plot=True), out)
    return dict(out=out, summary=summary, runs=len(corridor_run.RUN_COUNTER) - n0)


def test_the_study_runs_on_a_user_network_through_sumo(study):
    s, out = study["summary"], study["out"]
    assert study["runs"] == 3 and s["vehicles"] == 2 and not s["failed_vehicles"]
    veh = pd.read_csv(out / "vehicles.csv")
    assert veh["saving_pct"].notna().all() and (veh["baseline_distance_m"] > 700).all()
    cross = pd.read_csv(out / "crossings.csv")
    # both of the route's signals, read from the network, are crossed by every vehicle in both runs
    for (vid, run), g in cross.groupby(["vehicle_id", "run"]):
        assert list(g["tls_id"]) == ["A0", "B0"], (vid, run)
    assert s["eco_red_crossings"] == 0 and (cross["signal_state"] != "r").all()
    plans = pd.read_csv(out / "plans.csv")
    assert set(plans["tls_id"]) <= {"A0", "B0"} and len(plans) >= 2
    tr = pd.read_csv(out / "traces" / "veh_000_eco.csv")
    assert "grade_pct" in tr and (tr["grade_pct"] == 0.0).all()  # netgenerate's grid is flat


def test_resume_and_the_files_contents_are_the_unit_keys(study, grid, tmp_path):
    net, routes = grid
    args = dict(SMALL, net=str(net), routes=str(routes), eco_route=ROUTE, no_plot=True)
    n0 = len(corridor_run.RUN_COUNTER)
    again = cs.run_corridor(args, study["out"])
    assert len(corridor_run.RUN_COUNTER) == n0 and again["vehicles_resumed"] == 2
    # the same options, the demand file's content edited: every vehicle is simulated again
    shutil.copytree(study["out"], tmp_path / "run")
    saved = Path(routes).read_text()
    try:
        Path(routes).write_text(DEMAND.format(we=650))
        n1 = len(corridor_run.RUN_COUNTER)
        third = cs.run_corridor(args, tmp_path / "run")
        assert third["vehicles_resumed"] == 0 and len(corridor_run.RUN_COUNTER) - n1 == 3
    finally:
        Path(routes).write_text(saved)


def test_without_net_the_builtin_corridor_options_are_unchanged():
    config = cs.Config.from_args(dict(vehicles=2))
    assert not set(cs.NETWORK_OPTIONS) & set(config.key_dict())
    assert cs.network_of(config) is None


def _sloped(tmp_path: Path) -> Path:
    """A straight 3-node road rising 12 m over its first 400 m, flat after, signal at the middle node."""
    nod = tmp_path / "s.nod.xml"
    edg = tmp_path / "s.edg.xml"
    nod.write_text('<nodes><node id="a" x="0" y="0" z="0"/><node id="b" x="400" y="0" z="12" type="traffic_light"/>'
                   '<node id="c" x="800" y="0" z="12"/><node id="n" x="400" y="200" z="12"/>'
                   '<node id="s" x="400" y="-200" z="12"/></nodes>')
    edg.write_text('<edges><edge id="ab" from="a" to="b" numLanes="1" speed="13.89"/>'
                   '<edge id="bc" from="b" to="c" numLanes="1" speed="13.89"/>'
                   '<edge id="nb" from="n" to="b" numLanes="1" speed="13.89"/>'
                   '<edge id="bs" from="b" to="s" numLanes="1" speed="13.89"/></edges>')
    net = tmp_path / "s.net.xml"
    subprocess.run([sumo_binary("netconvert"), "-n", str(nod), "-e", str(edg), "-o", str(net), "--no-turnarounds",
                    "true"], check=True, capture_output=True)
    return net


def test_grade_from_the_lane_shapes_enters_the_scoring(tmp_path):
    route = read_eco_route(_sloped(tmp_path), "ab bc")
    assert route.has_grade and [s.tls_id for s in route.signals] == ["b"]
    z = np.asarray(route.z_m)
    assert z[0] < 1.0 and abs(z[-1] - 12.0) < 0.01  # smoothed, the ends keep their elevation
    g = route.grade_pct(np.array([100.0, 200.0, 700.0]))
    rise = 100.0 * 12.0 / route.signals[0].stop_bar_m  # 12 m over the approach lane (shorter than 400 m)
    assert g[0] == pytest.approx(rise, rel=0.03) and g[2] == pytest.approx(0.0, abs=1e-9)
    # a 1-s trace along the route carries the grade; the plant climbs: more energy than the flat trace
    t = np.arange(0.0, 60.1, 0.1)
    traj = pd.DataFrame(dict(t_s=t, pos_m=12.0 * t, v_mps=np.full_like(t, 12.0), v_cmd_mps=np.nan, override=False))
    hilly, flat = trace_1s(traj, route), trace_1s(traj)
    assert "grade_pct" in hilly and "grade_pct" not in flat
    sc = load_scenario()
    e_hilly, e_flat = score_trace(hilly, sc)["energy_equiv_mj"], score_trace(flat, sc)["energy_equiv_mj"]
    assert e_hilly > e_flat + 0.05  # m g dz = 1635 kg * 9.81 * ~12 m = 0.19 MJ at the wheel


def _run_refused(args, tmp_path, exc, match):
    with pytest.raises(exc, match=match) as err:
        cs.run_corridor(dict(SMALL, no_plot=True, **args), tmp_path / "x")
    assert "\n" not in str(err.value)
    assert not (tmp_path / "x").exists()
    return str(err.value)


def test_a_network_the_study_cannot_use_is_refused(grid, tmp_path):
    net, routes = grid
    base = dict(net=str(net), routes=str(routes))
    _run_refused(dict(base, eco_route="A0B0"), tmp_path, NetworkError, "no signal on the eco route")
    _run_refused(dict(base, eco_route="left0A0 nowhere"), tmp_path, NetworkError,
                 "--eco-route: edge.s. nowhere are not in the network")
    _run_refused(dict(base, eco_route="left0A0 B0right0"), tmp_path, NetworkError, "does not follow")
    _run_refused(dict(base, eco_from="B0right0", eco_to="left0A0"), tmp_path, NetworkError, "no route from edge")
    actuated = tmp_path / "actuated.net.xml"
    actuated.write_text(Path(net).read_text().replace('type="static"', 'type="actuated"'))
    _run_refused(dict(base, net=str(actuated), eco_route=ROUTE), tmp_path, NetworkError,
                 "signal A0 on the eco route runs a 'actuated' program")
    short = _grid(tmp_path / "short.net.xml", attach_m=20.0)
    _run_refused(dict(base, net=str(short), eco_route=ROUTE), tmp_path, ParameterError,
                 r"--eco-route: the route reaches its first signal \(A0\) after .* shorter than the stopping distance")
    _run_refused(dict(routes=str(routes), eco_route=ROUTE), tmp_path, ParameterError, "--eco-route needs --net")
    _run_refused(dict(net=str(net), eco_route=ROUTE), tmp_path, ParameterError, "--net needs --routes")
    _run_refused(dict(base), tmp_path, ParameterError, "--net needs the eco route")
    _run_refused(dict(base, eco_route=ROUTE, direction="wb"), tmp_path, ParameterError,
                 "--direction applies to the built-in corridor only")
    empty = tmp_path / "empty.rou.xml"
    empty.write_text("<routes/>")
    _run_refused(dict(base, routes=str(empty), eco_route=ROUTE), tmp_path, NetworkError, "no background demand")
    _run_refused(dict(base, net=str(routes), eco_route=ROUTE), tmp_path, NetworkError, "--net .*expected <net>")


def test_the_command_line_refuses_in_one_line(grid, tmp_path, capsys):
    net, routes = grid
    code = cli.main(["corridor", "--net", str(net), "--routes", str(routes), "--eco-route", "A0B0",
                     "--out", str(tmp_path / "x"), "--workers", "1"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1 and "no signal on the eco route" in err


def test_shortest_path_route_and_the_network_geometry(grid):
    net, _ = grid
    route = read_eco_route(net, eco_from="left0A0", eco_to="B0right0")
    assert route.edges == tuple(ROUTE.split()) and route.entry_lanes == 2
    assert [s.tls_id for s in route.signals] == ["A0", "B0"]
    assert all(s.program_type == "static" and s.n_lanes == 2 and s.speed_limit_mps == pytest.approx(13.89)
               for s in route.signals)
    root = ET.parse(net).getroot()
    first = root.find("edge[@id='left0A0']/lane")
    assert route.signals[0].stop_bar_m == pytest.approx(float(first.get("length")), abs=1e-3)
    assert route.signals[1].stop_bar_m > route.signals[0].stop_bar_m + 250.0


def test_the_main_study_vehicle_on_a_user_network(grid):
    net, routes = grid
    network = dict(net=str(net), routes=str(routes), eco_route=ROUTE)
    base, eco, info = cs.one_vehicle_traces(seed=2, release_s=150.0, lane=1, network=network)
    assert "grade_pct" in eco and "grade_pct" in base
    assert [c["tls_id"] for c in info["crossings"] if c["run"] == "eco"] == ["A0", "B0"]
    assert info["eco_red_crossings"] == 0 and eco["pos_m"].iloc[-1] > 700.0


def test_sequential_and_joint_take_the_network_options(grid):
    net, routes = grid
    opts = dict(net=str(net), routes=str(routes), eco_from="left0A0", eco_to="B0right0")
    assert sequential.Config.from_args(opts).network()["eco_from"] == "left0A0"
    assert joint.Config.from_args(dict(opts, source="corridor")).network()["net"] == str(Path(net).resolve())
    with pytest.raises(ParameterError, match="--net applies to --source corridor"):
        joint.Config.from_args(opts)
    with pytest.raises(ParameterError, match="--eco-from needs --net"):
        sequential.Config.from_args(dict(eco_from="left0A0"))
    for command in ("sequential", "joint"):
        ns = cli.build_parser().parse_args([command, "--net", str(net), "--routes", str(routes), "--eco-route", ROUTE,
                                            "--out", "x"])
        assert (ns.net, ns.routes, ns.eco_route) == (str(net), str(routes), ROUTE)
    # without the options both keep the built-in corridor's configuration
    assert not set(cs.NETWORK_OPTIONS) & set(sequential.Config.from_args({}).key_dict())
    assert not set(cs.NETWORK_OPTIONS) & set(joint.Config.from_args({}).key_dict())
