"""The joint fleet (``hevptm joint --source corridor --vehicles N``): its table and summary from the
vehicles' joint summaries, a failed vehicle recorded while the fleet goes on, and the resume."""

from __future__ import annotations

import numpy as np
import pytest

from hevptm.formulations.params import ParameterError
from hevptm.sim.sumo import GridlockError
from hevptm.studies import engine as engines
from hevptm.studies import io, joint_fleet, reference, rundir, sequential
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

    def fake(meta, options, out_dir, traces):
        assert traces[2]["seed"] == meta["sumo_seed"] and traces[2]["release_s"] == meta["release_s"]
        calls.append(meta["vehicle_id"])
        i = int(meta["vehicle_id"][-3:])
        if i == 1:
            return {"vehicle": meta, "failed": True, "error": "JointSolveError: IPOPT returned Maximum_Iterations"}
        rec = _record(i, 4.0, 3.7 + 0.05 * i)
        io.write_json(joint_fleet.Path(out_dir) / "summary.json", rec["summary"])
        return {"vehicle": meta, "failed": False, "summary": rec["summary"]}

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
