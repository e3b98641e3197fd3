"""The SUMO corridor: network build and cache, the libsumo interface, the stop-bar crossing log."""

import re
import shutil
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest
import sumolib

from hevptm.sim import corridor_network as net
from hevptm.sim import sumo as tr
from hevptm.studies import queue_accuracy


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    return net.corridor_files(cache_dir=tmp_path_factory.mktemp("corridor_cache"))


# -- network ----------------------------------------------------------------------------------


def test_network_builds_with_six_signals_over_3p5_km(files):
    net = sumolib.net.readNet(str(files.net))
    assert sorted(t.getID() for t in net.getTrafficLights()) == [f"I{k}" for k in range(1, 7)]
    eb = ET.parse(files.routes).getroot().find("route[@id='eco_eb']").get("edges").split()
    length = sum(net.getEdge(e).getLength() for e in eb)
    assert 3300.0 < length < 3600.0
    # two lanes per direction, three along the left-turn bays
    assert net.getEdge("I2_I3").getLaneNumber() == 2
    assert net.getEdge("I2_I3_bay").getLaneNumber() == 3


def test_network_build_is_cached(files):
    mtime = files.net.stat().st_mtime_ns
    again = net.build_network(cache_dir=files.net.parent)
    assert again == files.net and again.stat().st_mtime_ns == mtime


def test_malformed_plain_file_is_named(tmp_path):
    plain = tmp_path / "plain"
    shutil.copytree(net.CORRIDOR_DIR, plain)
    (plain / "corridor.edg.xml").write_text("<edges><edge id='x'")
    with pytest.raises(net.CorridorFileError, match="corridor.edg.xml"):
        net.build_network(plain, cache_dir=tmp_path / "cache")
    shutil.copy(net.CORRIDOR_DIR / "corridor.edg.xml", plain / "corridor.edg.xml")
    (plain / "corridor.tll.xml").unlink()
    with pytest.raises(net.CorridorFileError, match="corridor.tll.xml.*not found"):
        net.build_network(plain, cache_dir=tmp_path / "cache")


def test_netconvert_rejection_is_reported(tmp_path):
    plain = tmp_path / "plain"
    shutil.copytree(net.CORRIDOR_DIR, plain)
    edg = plain / "corridor.edg.xml"
    edg.write_text(edg.read_text().replace('from="W" to="W_I1_bay"', 'from="NOPE" to="W_I1_bay"'))
    with pytest.raises(net.CorridorFileError, match="NOPE.*not known"):
        net.build_network(plain, cache_dir=tmp_path / "cache")


def test_corrupt_route_file_is_named(files, tmp_path):
    bad = tmp_path / "bad.rou.xml"
    bad.write_text("<routes><flow id='x' route='nope' begin='0' end='9' period='1'/></routes>")
    with pytest.raises(net.CorridorFileError, match="bad.rou.xml.*nope"):
        tr.CorridorSimulation(files=net.CorridorFiles(files.net, bad)).start()
    bad.write_text("<routes><flow")
    with pytest.raises(net.CorridorFileError, match="bad.rou.xml.*malformed"):
        tr.CorridorSimulation(files=net.CorridorFiles(files.net, bad)).start()
    with pytest.raises(net.CorridorFileError, match="missing.net.xml.*not found"):
        tr.CorridorSimulation(files=net.CorridorFiles(tmp_path / "missing.net.xml", files.routes)).start()
    # a failed start leaves libsumo free for the next run
    with tr.CorridorSimulation(files=files, max_time_s=1.0) as sim:
        sim.run_until(1.0)


# -- signals and SPaT ---------------------------------------------------------------------------


def _plans():
    root = ET.parse(net.CORRIDOR_DIR / "corridor.tll.xml").getroot()
    out = {}
    for logic in root.findall("tlLogic"):
        phases = [(float(p.get("duration")), p.get("state")) for p in logic.findall("phase")]
        out[logic.get("id")] = (float(logic.get("offset")), phases)
    return out


def _plan_state(offset, phases, t):
    pos = (t - offset) % sum(d for d, _ in phases)
    for d, state in phases:
        if pos < d - 1e-9:
            return state
        pos -= d
    return phases[0][1]


def test_signals_cycle_per_plan(files):
    plans = _plans()
    with tr.CorridorSimulation(seed=0, max_time_s=210.0, files=files) as sim:
        for t_check in (3.5, 40.5, 61.5, 97.5, 150.5, 205.5):  # off the integer switch times
            sim.run_until(t_check)
            for tls, (offset, phases) in plans.items():
                assert sim.signal_state(tls) == _plan_state(offset, phases, sim.time_s), (tls, sim.time_s)
        spat = sim.spat("I3", 1)
        offset, phases = plans["I3"]
        for start, end in spat.green_intervals:
            mid = 0.5 * (start + end)
            assert _plan_state(offset, phases, mid)[1] == "G"
            assert _plan_state(offset, phases, start - 0.5)[1] != "G"
            assert _plan_state(offset, phases, end + 0.5)[1] != "G"


# -- simulation ----------------------------------------------------------------------------------


def _run(files, seed):
    with tr.CorridorSimulation(seed=seed, max_time_s=120.0, files=files) as sim:
        sim.release_eco("eco", 30.0, lane=1)
        sim.run_until(120.0)
        return sim.trajectory("eco"), sim.bsm_frame()


def test_same_seed_same_trajectories_and_repeated_runs(files):
    traj_a, bsm_a = _run(files, 7)
    traj_b, bsm_b = _run(files, 7)
    traj_c, bsm_c = _run(files, 8)
    assert len(traj_a) > 500
    pd.testing.assert_frame_equal(traj_a, traj_b)
    pd.testing.assert_frame_equal(bsm_a, bsm_b)
    assert not (len(bsm_a) == len(bsm_c) and np.allclose(bsm_a["speed_mps"], bsm_c["speed_mps"]))


def test_one_simulation_at_a_time(files):
    with tr.CorridorSimulation(seed=0, max_time_s=1.0, files=files):
        with pytest.raises(net.TrafficError, match="already running"):
            tr.CorridorSimulation(seed=1, files=files).start()


def test_eco_follows_command_when_unobstructed_and_sumo_overrides_at_red(files):
    with tr.CorridorSimulation(seed=0, max_time_s=120.0, files=files) as sim:
        sim.release_eco("eco", 0.0, lane=0)
        sim.step()
        sim.command_speed("eco", 12.0)
        sim.run_until(20.0)
        traj = sim.trajectory("eco")
        steady = traj[traj["t_s"] > 8.0]
        assert np.allclose(steady["v_mps"], 12.0, atol=1e-6)
        assert not traj["override"].any()
        assert np.diff(steady["pos_m"]).mean() == pytest.approx(1.2, abs=1e-6)
        state = sim.eco_state("eco")
        assert state.tls_id == "I1" and state.link_index == 1
        assert state.dist_to_stop_m == pytest.approx(385.0 - state.pos_route_m, abs=5.0)
        # At 17 m/s the eco vehicle passes I1 and I2 on green and meets I3's red (its main
        # street green starts at 98 s): SUMO brakes for the light (or the queue at it) and
        # the trajectory flags the override.
        sim.command_speed("eco", 17.0)
        sim.run_until(97.0)
        traj = sim.trajectory("eco")
        state = sim.eco_state("eco")
        assert state.tls_id == "I3" and state.speed_mps < 1.0
        assert traj["override"].any()
        ahead = sim.bsms_ahead("eco")
        assert all(b.dist_to_stop_m < state.dist_to_stop_m for b in ahead)


def test_time_cap_is_hard(files):
    with tr.CorridorSimulation(seed=0, max_time_s=5.0, files=files) as sim:
        with pytest.raises(tr.SimulationTimeLimitError, match="max_time_s=5.0"):
            sim.run_until(6.0)
        sim.run_until(5.0)
        with pytest.raises(tr.SimulationTimeLimitError):
            sim.step()


def test_gridlock_is_detected_quickly(files):
    """Quickly in simulated time: at a periodic check, within the first 600 of the 3600 s asked for."""
    crit = tr.GridlockCriteria()
    with tr.CorridorSimulation(seed=0, max_time_s=3600.0, demand_scale=8.0, files=files, gridlock=crit) as sim:
        with pytest.raises(tr.GridlockError, match="wait for insertion") as err:
            sim.run_until(3600.0)
        t_detect_s = sim.time_s
    pending, at_s = re.search(r"(\d+) vehicles wait for insertion at ([\d.]+) s", str(err.value)).groups()
    assert int(pending) > crit.max_pending and float(at_s) == pytest.approx(t_detect_s)
    assert t_detect_s < 600.0 and t_detect_s % crit.check_every_s == pytest.approx(0.0, abs=1e-6)


# -- bad corridor files and the cache -----------------------------------------------------------


def test_corridor_without_signals_is_refused(tmp_path):
    plain = tmp_path / "plain"
    shutil.copytree(net.CORRIDOR_DIR, plain)
    nod = plain / "corridor.nod.xml"
    nod.write_text(nod.read_text().replace('type="traffic_light"', 'type="priority"'))
    with pytest.raises(net.CorridorFileError, match="corridor.nod.xml: no signalized intersection"):
        net.build_network(plain, cache_dir=tmp_path / "cache")
    shutil.copy(net.CORRIDOR_DIR / "corridor.nod.xml", nod)
    (plain / "corridor.tll.xml").write_text("<tlLogics/>")
    with pytest.raises(net.CorridorFileError, match="corridor.tll.xml: no signal plan"):
        net.build_network(plain, cache_dir=tmp_path / "cache")
    # an error of the traffic layer is a ValueError carrying the one line a user should see
    assert issubclass(net.CorridorFileError, ValueError)


def test_truncated_cached_network_names_the_cache(files, tmp_path):
    cache = tmp_path / "cache"
    built = net.build_network(cache_dir=cache)
    built.write_bytes(built.read_bytes()[: len(built.read_bytes()) // 2])
    with pytest.raises(net.CorridorFileError) as err:
        net.build_network(cache_dir=cache)
    msg = str(err.value)
    assert str(built) in msg and "delete it or the cache folder" in msg and "HEVPTM_CACHE_DIR" in msg
    assert "\n" not in msg
    # the simulation names the cache too when it is handed the damaged file
    with pytest.raises(net.CorridorFileError, match="network cache .* may be deleted"):
        tr.CorridorSimulation(files=net.CorridorFiles(built, files.routes)).start()


def test_cache_location_is_overridable(monkeypatch, tmp_path):
    monkeypatch.setenv("HEVPTM_CACHE_DIR", str(tmp_path / "elsewhere"))
    assert net.default_cache_dir() == tmp_path / "elsewhere" / "corridor"


def test_route_speed_limit_from_the_plain_inputs():
    assert net.route_speed_limit_mps("eb") == pytest.approx(17.88)
    with pytest.raises(ValueError, match="direction"):
        net.route_speed_limit_mps("nb")


def test_release_after_the_end_of_the_simulation_is_refused(files):
    with tr.CorridorSimulation(seed=0, max_time_s=100.0, files=files) as sim:
        with pytest.raises(ValueError, match="after the end of the simulation.*max_time_s = 100"):
            sim.release_eco("late", 150.0)


def test_human_driver_settings_are_applied(files):
    human = tr.DriverParams(sigma=0.5, action_step_s=1.0, tau_s=1.2)
    with tr.CorridorSimulation(seed=0, max_time_s=20.0, files=files) as sim:
        sim.release_eco("h", 1.0, lane=0, driver=human)
        sim.release_eco("i", 1.0, lane=1)
        sim.run_until(5.0)
        v = sim._t.vehicle
        assert v.getImperfection("h") == pytest.approx(0.5) and v.getActionStepLength("h") == pytest.approx(1.0)
        assert v.getTau("h") == pytest.approx(1.2)
        assert v.getImperfection("i") == pytest.approx(0.0)
    with pytest.raises(ValueError, match="sigma"):
        tr.DriverParams(sigma=2.0, action_step_s=1.0, tau_s=1.2)


def test_an_idm_driver_drives_its_own_vehicle_type(files):
    idm = tr.DriverParams(car_follow_model="IDM", sigma=0.0, action_step_s=1.0, tau_s=1.4, accel_mps2=1.6,
                          decel_mps2=2.0, delta=2.0)
    with tr.CorridorSimulation(seed=0, max_time_s=20.0, files=files, drivers=(idm,)) as sim:
        sim.release_eco("d", 1.0, lane=0, driver=idm)
        sim.release_eco("i", 1.0, lane=1)
        sim.run_until(5.0)
        v, vt = sim._t.vehicle, sim._t.vehicletype
        # the eco type's IDM copy (made vehicle-specific, "...@d", by the setters at insertion), the eco type
        assert v.getTypeID("d").split("@")[0] == "eco_IDM_0" and v.getTypeID("i") == "eco"
        assert vt.getAccel("eco_IDM_0") == pytest.approx(1.6) and vt.getDecel("eco_IDM_0") == pytest.approx(2.0)
        assert v.getAccel("d") == pytest.approx(1.6) and v.getAccel("i") == pytest.approx(2.6)
        assert v.getTau("d") == pytest.approx(1.4) and v.getActionStepLength("d") == pytest.approx(1.0)
        assert vt.getLength("eco_IDM_0") == vt.getLength("eco") and vt.getMinGap("eco_IDM_0") == vt.getMinGap("eco")
    with tr.CorridorSimulation(seed=0, max_time_s=20.0, files=files) as sim:
        with pytest.raises(ValueError, match="not among the simulation's drivers"):
            sim.release_eco("d", 1.0, lane=0, driver=idm)
    with pytest.raises(ValueError, match="sigma must be 0 with car_follow_model IDM"):
        tr.DriverParams(car_follow_model="IDM", sigma=0.5, action_step_s=1.0, tau_s=1.2)
    with pytest.raises(ValueError, match="delta applies to car_follow_model IDM only"):
        tr.DriverParams(sigma=0.5, action_step_s=1.0, tau_s=1.2, delta=4.0)
    with pytest.raises(ValueError, match="car_follow_model must be one of Krauss, IDM"):
        tr.DriverParams(car_follow_model="Wiedemann", sigma=0.0, action_step_s=1.0, tau_s=1.2)


# -- the stop-bar crossing log: one definition of "crossed" ---------------------------------------


def test_crossing_log_records_every_vehicle_at_the_stop_bars(files):
    with tr.CorridorSimulation(seed=3, max_time_s=400.0, files=files, watch_directions=("eb",)) as sim:
        sim.release_eco("eco", 20.0, lane=0)
        while not sim.has_arrived("eco"):
            sim.step()
        xs = sim.crossings()
        traj = sim.trajectory("eco")
    assert list(xs.columns) == ["vehicle_id", "tls_id", "lane_id", "link_index", "t_cross_s", "v_cross_mps",
                                "signal_state"]
    mine = xs[xs["vehicle_id"] == "eco"]
    assert list(mine["tls_id"]) == [f"I{k}" for k in range(1, 7)]  # each light once, in order
    assert set(xs["signal_state"]) <= {"G", "g", "y"}               # nobody crosses on red
    assert xs["vehicle_id"].nunique() > 20                           # background vehicles too
    # the crossing time lies within the step in which the vehicle left the approach lane
    for c in mine.itertuples():
        before = traj[(traj["t_s"] <= c.t_cross_s + 0.1) & traj["lane_id"].str.startswith(c.lane_id)]
        assert len(before) and c.t_cross_s <= before["t_s"].max() + 0.1


def test_queue_accuracy_harness_against_sumo(files):
    df = queue_accuracy.measure_queue_prediction(seed=3, duration_s=420.0, warmup_s=120.0, release_every_s=20.0,
                                                 files=files)
    assert set(df["predictor"]) == {"model", "lane_change"}
    for name, g in df.groupby("predictor"):
        ok = g[g["status"] == "ok"]
        assert len(ok) >= 10 and ok["queue_pred"].sum() >= 2, name
        assert np.isfinite(ok["cross_err_s"]).all()
        s = queue_accuracy.queue_error_summary(g)
        assert s["cross_mae_s"] < 5.0 and 0.5 < s["front_match_rate"] <= 1.0
    # both predictors saw the same traffic: the same approaches, the same actual front vehicles
    a, b = (df[df["predictor"] == k].reset_index(drop=True) for k in ("model", "lane_change"))
    pd.testing.assert_series_equal(a["actual_front_id"], b["actual_front_id"])
