"""``hevptm sweep`` on a user's SUMO network (``fixed: net/routes/eco_route``): two points through real
SUMO on a two-signal grid (one vehicle), the resume and the files' contents in the unit keys, the
shipped example spec on ``data/networks/hilly``, and the one-line refusals of a bad network option."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pandas as pd
import pytest

from hevptm.sim import corridor_run
from hevptm.sim.corridor_network import sumo_binary
from hevptm.studies import io, rundir, sweep
from hevptm.studies.cli import main

ROUTE = "left0A0 A0B0 B0right0"
DEMAND = """<routes>
    <vType id="car" length="4.5" minGap="2.5" sigma="0.5"/>
    <flow id="we" type="car" begin="0" end="3600" from="left0A0" to="B0right0" vehsPerHour="{we}"/>
    <flow id="ew" type="car" begin="0" end="3600" from="right0B0" to="A0left0" vehsPerHour="300"/>
</routes>
"""


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    """A 2 x 1 grid of signalized junctions A0, B0 (netgenerate's guessed fixed-time signals) in
    ``<dir>/net/``; sweep specs go to ``<dir>/specs/`` and name the files relative to it."""
    d = tmp_path_factory.mktemp("netsweep")
    (d / "net").mkdir()
    (d / "specs").mkdir()
    net = d / "net" / "grid.net.xml"
    subprocess.run([sumo_binary("netgenerate"), "--grid", "--grid.x-number", "2", "--grid.y-number", "1",
                    "--grid.length", "300", "--grid.attach-length", "250", "--default.lanenumber", "2",
                    "--default.speed", "13.89", "--tls.guess", "true", "--no-turnarounds", "true",
                    "--output-file", str(net)], check=True, capture_output=True)
    (d / "net" / "grid.rou.xml").write_text(DEMAND.format(we=500))
    return d


def _spec(d: Path, network: str, grid: str = "  comm_range_m: [200, 400]\n", name: str = "spec.yaml") -> Path:
    p = d / "specs" / name
    p.write_text("study: corridor\ndescription: network test sweep\nfixed:\n  n_vehicles: 1\n  seed: 3\n"
                 "  warmup_s: 120.0\n" + network + "grid:\n" + grid)
    return p


NETWORK = f"  net: ../net/grid.net.xml\n  routes: ../net/grid.rou.xml\n  eco_route: \"{ROUTE}\"\n"


@pytest.fixture(scope="module")
def swept(grid):
    out = grid / "run"
    n0 = len(corridor_run.RUN_COUNTER)
    assert main(["sweep", "--spec", str(_spec(grid, NETWORK)), "--out", str(out), "--workers", "1", "--quiet",
                 "--no-plot"]) == 0
    return dict(out=out, runs=len(corridor_run.RUN_COUNTER) - n0)


def test_a_sweep_runs_on_a_user_network_through_sumo(swept, grid):
    out = swept["out"]
    # two points, one vehicle: one baseline run shared by both ranges, one eco run each
    assert swept["runs"] == 3
    res = pd.read_csv(out / "results.csv")
    assert sorted(res["comm_range_m"]) == [200, 400] and res["saving_pct"].notna().all()
    assert (res["net"] == str((grid / "net" / "grid.net.xml").resolve())).all() and (res["eco_route"] == ROUTE).all()
    assert (res["eco_red_crossings"] == 0).all() and (res["baseline_distance_m"] > 700.0).all()
    for r in (200, 400):
        saved = io.read_json(out / "scenarios" / f"comm_range_m={r}" / "seed=3" / "vehicles" / "veh_000.json")
        cross = pd.DataFrame(saved["crossings"])
        for _, g in cross.groupby("run"):  # both signals of the route, read from the network, in order
            assert list(g["tls_id"]) == ["A0", "B0"] and (g["signal_state"] != "r").all()
    summary = pd.read_csv(out / "summary.csv")
    assert list(summary["vehicles"]) == [1, 1] and list(summary["failed_vehicles"]) == [0, 0]


def test_the_sweep_resumes_and_the_network_files_count_by_content(swept, grid, tmp_path):
    spec = _spec(grid, NETWORK)
    n0 = len(corridor_run.RUN_COUNTER)
    assert main(["sweep", "--spec", str(spec), "--out", str(swept["out"]), "--workers", "1", "--quiet",
                 "--no-plot"]) == 0
    assert len(corridor_run.RUN_COUNTER) == n0  # every vehicle reused
    # the same spec, the demand file's content edited: both points are simulated again
    shutil.copytree(swept["out"], tmp_path / "run")
    routes = grid / "net" / "grid.rou.xml"
    saved = routes.read_text()
    try:
        routes.write_text(DEMAND.format(we=650))
        n1 = len(corridor_run.RUN_COUNTER)
        assert main(["sweep", "--spec", str(spec), "--out", str(tmp_path / "run"), "--workers", "1", "--quiet",
                     "--no-plot"]) == 0
        assert len(corridor_run.RUN_COUNTER) - n1 == 3
    finally:
        routes.write_text(saved)


def test_the_shipped_network_spec_is_valid():
    spec = sweep.load_spec(rundir.data_dir() / sweep.SPEC_NETWORK_EXAMPLE)
    net = (rundir.data_dir() / "networks" / "hilly" / "hilly.net.xml").resolve()
    assert spec.fixed["net"] == str(net) and Path(spec.fixed["routes"]).is_file()
    scens = sweep.scenarios(spec)
    assert [sc.name for sc in scens] == ["comm_range_m=200", "comm_range_m=500"]
    st = scens[0].studies[0]
    route = st.settings.files.eco_route
    assert route.has_grade and len(route.signals) == 8 and st.cfg.n_vehicles == 2


@pytest.mark.parametrize("network, grid_text, message", [
    ("  routes: ../net/grid.rou.xml\n  eco_route: A0B0\n", None, "fixed.eco_route needs fixed.net"),
    ("  net: ../net/grid.net.xml\n  eco_route: A0B0\n", None, "fixed.net needs fixed.routes"),
    ("  net: ../net/grid.net.xml\n  routes: ../net/grid.rou.xml\n", None, "fixed.net needs the eco route"),
    (NETWORK + "  eco_from: left0A0\n", None, "give the route's edges or fixed.eco_from/fixed.eco_to, not both"),
    ("  net: ../net/nowhere.net.xml\n  routes: ../net/grid.rou.xml\n  eco_route: A0B0\n", None,
     "fixed.net: file"),
    ("  net: [a, b]\n  routes: ../net/grid.rou.xml\n  eco_route: A0B0\n", None, "fixed.net must be a file path"),
    ("  routes: ../net/grid.rou.xml\n  eco_route: A0B0\n", "  net: [../net/grid.net.xml]\n",
     "grid.net: the network is the base configuration of a sweep"),
    ("  net: ../net/grid.net.xml\n  routes: ../net/grid.rou.xml\n  eco_route: A0B0\n", None,
     "fixed.eco_route: no signal on the eco route"),
    ("  net: ../net/grid.net.xml\n  routes: ../net/grid.rou.xml\n  eco_route: [left0A0, nowhere]\n", None,
     "fixed.eco_route: edge(s) nowhere are not in the network"),
    (NETWORK + "  direction: wb\n", None, "fixed.direction applies to the built-in corridor only"),
])
def test_a_bad_network_option_in_a_spec_is_refused_in_one_line(grid, tmp_path, capsys, network, grid_text, message):
    spec = _spec(grid, network, grid=grid_text or "  comm_range_m: [200]\n", name=f"bad{abs(hash(network)) % 10**6}.yaml")
    out = tmp_path / "o"
    n0 = len(corridor_run.RUN_COUNTER)
    assert main(["sweep", "--spec", str(spec), "--out", str(out), "--workers", "1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("hevptm sweep: error: --spec") and message in err[0], err
    assert not out.exists() and len(corridor_run.RUN_COUNTER) == n0
