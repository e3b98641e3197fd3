"""The joint fleet (``hevptm joint --source corridor --vehicles N``): its table and summary from the
vehicles' joint summaries, a failed vehicle recorded while the fleet goes on, and the resume."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from hevptm.formulations.params import ParameterError
from hevptm.sim.sumo import GridlockError
from hevptm.studies import engine as engines
from hevptm.studies import cli, io, joint_fleet, reference, rundir, sequential
from test_network_study import DEMAND, ROUTE, _grid
from test_protocol import _fake


def _battery(seq, joint, plan="refined", coord=None, decomposition=None, own=None):
    cands = {"sequential": seq, "coupled": joint if own is None else own, "refined": joint if own is None else own}
    dec = decomposition if decomposition is not None else seq - 0.5 * (seq - joint)
    return {"sequential_energy_mj": seq, "joint_energy_mj": joint, "sequential_gap_pct": 100 * (seq - joint) / seq,
            "planned": {"sequential_gap_pct": 100 * (seq - joint) / seq * 0.9}, "joint_plan": plan,
            "candidates_energy_mj": cands, "candidates_admissible": {k: True for k in cands},
            "decomposition_best_energy_mj": dec, "coordinated_energy_mj": coord,
            "coordinated_gap_recovered_pct": None if coord is None or seq == joint else 100 * (seq - coord) / (seq - joint),
            "decomposition": {"ac_split": {"gap_lost_pct_points": 1.0}}}


def _record(i, seq, joint, **kw):
    meta = {"vehicle_id": f"veh_{i:03d}", "sumo_seed": 0, "release_s": 300.0 + i, "lane": 0}
    return {"vehicle": meta, "failed": False, "summary": {"batteries": {"eq3": _battery(seq, joint, **kw)}}}


def test_table_and_summary_count_losses_failures_and_the_coordinated_share():
    recs = {"veh_000": _record(0, 4.0, 3.6, coord=3.8),
            "veh_001": _record(1, 4.0, 3.8, coord=3.9),
            # every plan of the joint procedure is worse than the sequential one: it returns the sequential plan
            "veh_002": _record(2, 4.0, 4.0, plan="sequential", own=4.1, coord=4.0),
            "veh_003": {"vehicle": {"vehicle_id": "veh_003", "sumo_seed": 0, "release_s": 303.0, "lane": 1},
                        "failed": True, "error": "GridlockError: SUMO gridlock at t = 900 s"}}
    t = joint_fleet.fleet_table(recs, ("eq3",))
    assert t["vehicle_id"].tolist() == ["veh_000", "veh_001", "veh_002", "veh_003"]
    assert t["failed"].tolist() == [False, False, False, True]
    assert t["eq3_joint_loses"].tolist()[:3] == [False, False, True]
    s = joint_fleet.fleet_summary(t, ("eq3",))
    b = s["batteries"]["eq3"]
    assert s["failed"] == 1 and "GridlockError" in s["failed_vehicles"]["veh_003"]
    assert b["vehicles"] == 3 and b["vehicles_joint_loses"] == 1 and b["vehicles_returned_sequential"] == 1
    assert b["gap_pct"]["mean"] == pytest.approx(np.mean([10.0, 5.0, 0.0]))
    lo, hi = b["gap_pct"]["ci95"]
    assert lo <= b["gap_pct"]["mean"] <= hi and lo < hi
    # pooled: (0.2 + 0.1 + 0) / (0.4 + 0.2 + 0) of the gap
    assert b["coordinated_share_pooled_pct"] == pytest.approx(50.0)
    assert b["decomposition_best_gap_pct"]["mean"] == pytest.approx(np.mean([5.0, 2.5, 0.0]))
    assert b["gap_lost_when_frozen_pts"]["ac_split"]["mean"] == pytest.approx(1.0)
    md = joint_fleet.fleet_markdown(s)
    assert "| eq3 | 3 |" in md and "veh_003 failed" in md


def test_fleet_run_records_a_failed_vehicle_goes_on_and_resumes(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setattr(sequential, "one_vehicle_traces", _fake_sumo([]))

    def fake(meta, options, traces, network):
        assert traces[2]["seed"] == meta["sumo_seed"] and traces[2]["release_s"] == meta["release_s"]
        assert network is None
        calls.append(meta["vehicle_id"])
        i = int(meta["vehicle_id"][-3:])
        if i == 1:
            return {"vehicle": meta, "failed": True, "error": "JointSolveError: IPOPT returned Maximum_Iterations"}
        rec = _record(i, 4.0, 3.7 + 0.05 * i)
        return {"vehicle": meta, "failed": False, "summary": rec["summary"],
                "files": {"summary.json": io.dumps_json(rec["summary"]).encode()}}

    monkeypatch.setattr(joint_fleet, "joint_vehicle", fake)
    cfg = joint_fleet.JointFleetConfig.from_args({"source": "corridor", "vehicles": 3, "battery": "eq3", "no_plot": True,
                                                  "quiet": True})
    out = tmp_path / "fleet"
    for expected_calls in (["veh_000", "veh_001", "veh_002"], []):
        calls.clear()
        with rundir.open_run(out, "joint", config={"vehicles": 3}) as rd, engines.open_engine(workers=1) as eng:
            s = joint_fleet.run(cfg, rd, eng)
        assert calls == expected_calls   # the second run reuses every saved vehicle, the failed one too
        assert s["vehicles"] == 3 and s["failed"] == 1 and s["batteries"]["eq3"]["vehicles"] == 2
        assert (out / "vehicles.csv").is_file() and (out / "fleet_summary.json").is_file()
        assert io.read_json(out / "vehicles" / "veh_001" / "result.json")["failed"] is True


def test_fleet_config_refuses_what_the_corridor_study_does_not_have():
    with pytest.raises(ParameterError, match=r"--vehicles 0: the corridor study has 50 vehicles"):
        joint_fleet.JointFleetConfig.from_args({"source": "corridor", "vehicles": 0})
    with pytest.raises(ParameterError, match="--duration"):
        joint_fleet.JointFleetConfig.from_args({"source": "corridor", "vehicles": 2, "duration": 100})
    a = joint_fleet.JointFleetConfig.from_args({"source": "corridor", "vehicles": 2, "battery": "eq3", "seed": 5})
    b = joint_fleet.JointFleetConfig.from_args({"source": "corridor", "vehicles": 7, "battery": "eq3", "seed": 9})
    assert a.options == b.options   # a vehicle's key does not depend on N nor on the main vehicle's options


def _fake_sumo(calls, gridlock=()):
    """The corridor vehicle's SUMO pair without SUMO (counted); the releases in ``gridlock`` fail."""
    pair = _fake(calls)

    def one_vehicle_traces(seed, release_s, lane, engine=None):
        if release_s in gridlock:
            calls.append((seed, release_s, lane))
            raise GridlockError(f"SUMO gridlock at t = {release_s + 100:g} s")
        return pair(seed, release_s, lane)
    return one_vehicle_traces


def test_fleet_vehicles_are_saved_with_their_crossings_and_shared_through_a_store(tmp_path, monkeypatch):
    calls = []
    schedule = joint_fleet.release_schedule(joint_fleet.CorridorConfig.defaults()).iloc[:3]
    failing = float(schedule["release_s"].iloc[1])
    monkeypatch.setattr(sequential, "one_vehicle_traces", _fake_sumo(calls, gridlock=(failing,)))
    store = tmp_path / "store"
    with rundir.open_run(tmp_path / "fleet", "joint") as rd:
        first = joint_fleet.fleet_vehicles(rd, 3, engines.Engine(), vehicle_run=str(store), quiet=True)
    expected = [(int(r.sumo_seed), float(r.release_s), int(r.lane)) for r in schedule.itertuples()]
    assert calls == expected and list(first) == list(schedule["vehicle_id"])
    assert isinstance(first["veh_001"][1], sequential.VehicleFailed) and "GridlockError" in first["veh_001"][1]
    saved = io.read_json(store / "traces" / "veh_000" / sequential.TRACE_FILES["crossings"])
    assert [c["tls_id"] for c in saved] == ["I1", "I2", "I1"]
    # another study (the reference) on the same store: no SUMO run, the failure too is reused
    with rundir.open_run(tmp_path / "ref", "reference") as rd:
        again = joint_fleet.fleet_vehicles(rd, 3, engines.Engine(), vehicle_run=str(store), quiet=True)
    assert calls == expected
    assert again["veh_001"][1] == first["veh_001"][1]
    assert np.array_equal(again["veh_002"][1][1]["v_mps"].to_numpy(), first["veh_002"][1][1]["v_mps"].to_numpy())
    rec = reference.vehicle_rows(again["veh_001"][0], reference.Config(n_vehicles=3), again["veh_001"][1])
    assert rec["rows"] == [] and "GridlockError" in rec["error"]
    # only for the configuration that made it: a vehicle saved with other data (here: another release) is run again
    units = io.read_json(store / rundir.META_DIR / "units.json")
    units["traces/veh_002/traces"]["key"] = "0" * 64
    io.write_json(store / rundir.META_DIR / "units.json", units)
    with rundir.open_run(tmp_path / "ref", "reference") as rd:
        joint_fleet.fleet_vehicles(rd, 3, engines.Engine(), vehicle_run=str(store), quiet=True)
    assert calls == expected + [expected[2]]
    # without a store each study keeps its vehicles in its own directory
    with rundir.open_run(tmp_path / "own", "joint") as rd:
        joint_fleet.fleet_vehicles(rd, 1, engines.Engine(), quiet=True)
    assert (tmp_path / "own" / "traces" / "veh_000" / sequential.TRACE_FILES["eco"]).is_file()
    assert calls[-1] == expected[0]


def test_a_stopped_fleet_resumes_vehicle_by_vehicle(tmp_path, monkeypatch):
    """A run stopped in its third vehicle keeps the two finished ones; the re-run computes only the
    third, and what the stopped computation left in its folder is not kept."""
    calls, stop = [], {"veh_002"}
    monkeypatch.setattr(sequential, "one_vehicle_traces", _fake_sumo([]))

    def fake(meta, options, traces, network):
        vid = meta["vehicle_id"]
        calls.append(vid)
        if vid in stop:
            stop.discard(vid)
            raise KeyboardInterrupt   # the run is stopped while this vehicle computes
        rec = _record(int(vid[-3:]), 4.0, 3.7)
        return {"vehicle": meta, "failed": False, "summary": rec["summary"],
                "files": {"summary.json": io.dumps_json(rec["summary"]).encode(), "driven/plan.csv": b"t_s\n0\n"}}

    monkeypatch.setattr(joint_fleet, "joint_vehicle", fake)
    cfg = joint_fleet.JointFleetConfig.from_args({"source": "corridor", "vehicles": 3, "battery": "eq3", "no_plot": True,
                                                  "quiet": True})
    out = tmp_path / "fleet"
    with pytest.raises(KeyboardInterrupt):
        with rundir.open_run(out, "joint", config={"vehicles": 3}) as rd, engines.open_engine(workers=1) as eng:
            joint_fleet.run(cfg, rd, eng)
    assert calls == ["veh_000", "veh_001", "veh_002"]
    assert (out / "vehicles" / "veh_001" / "driven" / "plan.csv").read_bytes() == b"t_s\n0\n"
    assert not (out / "fleet_summary.json").exists()
    (out / "vehicles" / "veh_002").mkdir(parents=True, exist_ok=True)
    (out / "vehicles" / "veh_002" / "partial.csv").write_text("half")
    calls.clear()
    with rundir.open_run(out, "joint", config={"vehicles": 3}) as rd, engines.open_engine(workers=1) as eng:
        s = joint_fleet.run(cfg, rd, eng)
    assert calls == ["veh_002"] and s["vehicles"] == 3 and s["failed"] == 0
    assert sorted(p.name for p in (out / "vehicles" / "veh_002").rglob("*") if p.is_file()) == \
        ["plan.csv", "result.json", "summary.json"]


def test_a_vehicle_whose_study_fails_is_one_line_and_leaves_no_files(monkeypatch):
    """The task runs the joint study in a temporary folder and returns its files' bytes; a failure of
    the study (an IPOPT failure) is its one-line record, with no files."""
    meta = {"vehicle_id": "veh_004", "sumo_seed": 0, "release_s": 420.0, "lane": 1}
    seen = {}

    def case(seed, release_s, lane, traces=None, network=None):
        seen["case"] = (seed, release_s, lane, network)
        return "case"

    def study(args, out_dir, case=None, progress=True):
        seen["args"], seen["out"] = args, joint_fleet.Path(out_dir)
        if args["battery"] == "physical":
            raise joint_fleet.JointSolveError("IPOPT returned Restoration_Failed\nat iteration 41")
        io.write_json(seen["out"] / "summary.json", {"batteries": {}})
        io.atomic_write_text(seen["out"] / "cases" / "eq3" / "joint" / "timeseries.csv", "t_s\n0\n")
        return {"batteries": {}}

    monkeypatch.setattr(joint_fleet, "corridor_case", case)
    monkeypatch.setattr(joint_fleet, "run_joint", study)
    net = {"net": "/n.net.xml", "routes": "/r.rou.xml", "eco_route": "a b"}
    rec = joint_fleet.joint_vehicle(meta, {"battery": "eq3"}, ("base", "eco", {}), net)
    assert seen["case"] == (0, 420.0, 1, net) and seen["args"]["release"] == 420.0 and seen["args"]["quiet"]
    assert rec["failed"] is False and sorted(rec["files"]) == ["cases/eq3/joint/timeseries.csv", "summary.json"]
    assert rec["files"]["cases/eq3/joint/timeseries.csv"] == b"t_s\n0\n"
    assert not seen["out"].exists()   # the temporary folder is gone
    bad = joint_fleet.joint_vehicle(meta, {"battery": "physical"}, ("base", "eco", {}))
    assert bad == {"vehicle": meta, "failed": True,
                   "error": "JointSolveError: IPOPT returned Restoration_Failed at iteration 41"}
    assert not seen["out"].exists()
    failed_sumo = joint_fleet.joint_vehicle(meta, {}, sequential.VehicleFailed("GridlockError: SUMO gridlock"))
    assert failed_sumo["failed"] and failed_sumo["error"] == "GridlockError: SUMO gridlock"


def test_where_the_units_run_is_not_part_of_a_vehicle_s_key():
    ns = cli.build_parser().parse_args(["joint", "--source", "corridor", "--vehicles", "2", "--out", "x"])
    one = joint_fleet.JointFleetConfig.from_args(ns)
    ns2 = cli.build_parser().parse_args(["joint", "--source", "corridor", "--vehicles", "2", "--out", "x",
                                         "--workers", "2", "--scheduler", "tcp://127.0.0.1:8786"])
    two = joint_fleet.JointFleetConfig.from_args(ns2)
    assert one.options == two.options and "workers" not in one.joint_options and one.network() is None


@pytest.mark.parametrize("argv, message", [
    (["--vehicles", "51"], "--vehicles 51: the corridor study has 50 vehicles"),
    (["--vehicles", "0"], "allowed range [1, 50]"),
    (["--vehicles", "2", "--workers", "0"], "--workers: expected an integer in the allowed range"),
    (["--vehicles", "2", "--eco-route", "a b"], "--eco-route needs --net"),
])
def test_bad_fleet_options_end_with_one_line(argv, message, tmp_path, capsys):
    code = cli.main(["joint", "--source", "corridor", *argv, "--out", str(tmp_path / "x")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1 and message in err, err
    assert not (tmp_path / "x").exists()


#: The joint study's wall-clock fields (they differ between any two runs; every other value must not).
WALL_FIELDS = {"sim_wall_s", "wall_s", "solve_s", "stage1_s", "stage2_s", "sequential_dp_s", "joint_build_s",
               "joint_solve_s", "joint_dp_s", "refine_s"}


def _without_wall_times(x):
    if isinstance(x, dict):
        return {k: _without_wall_times(v) for k, v in x.items() if k not in WALL_FIELDS}
    return [_without_wall_times(v) for v in x] if isinstance(x, list) else x


def _same_vehicle_files(a: Path, b: Path) -> list[str]:
    """The files of two vehicle folders that differ (JSON without the wall times; comparison.md without
    its seconds); every other file byte for byte."""
    names = sorted(p.relative_to(a).as_posix() for p in a.rglob("*") if p.is_file())
    assert names == sorted(p.relative_to(b).as_posix() for p in b.rglob("*") if p.is_file())
    differ = []
    for n in names:
        x, y = (a / n).read_bytes(), (b / n).read_bytes()
        if n.endswith(".json"):
            x, y = (_without_wall_times(json.loads(v)) for v in (x, y))
        elif n == "comparison.md":
            x, y = (re.sub(r"[0-9.]+ s\b", "- s", v.decode()) for v in (x, y))
        if x != y:
            differ.append(n)
    return differ


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    d = tmp_path_factory.mktemp("grid")
    routes = d / "grid.rou.xml"
    routes.write_text(DEMAND.format(we=500))
    return _grid(d / "grid.net.xml"), routes


def test_the_fleet_on_a_user_network_on_two_workers_and_resumed_serially(grid, tmp_path, monkeypatch):
    """``joint --vehicles 2`` on a netgenerate grid through real SUMO: the vehicles are the network
    study's (its signals are the windows), both computed on two Dask workers; a copy of the run with
    one vehicle's files deleted is resumed with ``--workers 1`` (the other vehicle reused) and ends
    with the same fleet files byte for byte and the same vehicle files but for wall times."""
    net, routes = grid
    argv = ["joint", "--source", "corridor", "--vehicles", "2", "--net", str(net), "--routes", str(routes),
            "--eco-route", ROUTE, "--battery", "eq3", "--no-decomposition", "--no-coordinated", "--no-plot", "--quiet",
            "--vehicle-run", str(tmp_path / "store")]
    two = tmp_path / "two"
    assert cli.main([*argv, "--workers", "2", "--out", str(two)]) == 0
    s = io.read_json(two / "fleet_summary.json")
    assert s["vehicles"] == 2 and s["failed"] == 0 and s["network"]["eco_route"] == ROUTE
    for vid in ("veh_000", "veh_001"):
        v = io.read_json(two / "vehicles" / vid / "summary.json")
        assert [w["name"] for w in v["task"]["windows"]] == ["A0", "B0"]   # the grid's signals, not the corridor's
        assert v["drive"]["follower_check"]["red_crossings"] == 0
    assert "network study on grid.net.xml" in (two / "fleet.md").read_text()
    one = tmp_path / "one"
    shutil.copytree(two, one)
    shutil.rmtree(one / "vehicles" / "veh_001")
    computed = []
    study = joint_fleet.run_joint
    monkeypatch.setattr(joint_fleet, "run_joint", lambda args, *a, **k: computed.append(args["release"]) or
                        study(args, *a, **k))
    assert cli.main([*argv, "--workers", "1", "--out", str(one)]) == 0
    assert computed == [io.read_json(two / "vehicles" / "veh_001" / "result.json")["vehicle"]["release_s"]]
    for f in ("vehicles.csv", "fleet_summary.json", "fleet.md"):
        assert (one / f).read_bytes() == (two / f).read_bytes(), f
    assert _same_vehicle_files(two / "vehicles" / "veh_001", one / "vehicles" / "veh_001") == []


def test_a_network_the_fleet_cannot_use_ends_with_one_line(grid, tmp_path, capsys):
    net, routes = grid
    code = cli.main(["joint", "--source", "corridor", "--vehicles", "2", "--net", str(net), "--routes", str(routes),
                     "--eco-route", "A0B0", "--workers", "1", "--out", str(tmp_path / "x")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1 and "no signal on the eco route" in err, err
    assert not (tmp_path / "x").exists()
