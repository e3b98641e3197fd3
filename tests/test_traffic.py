"""Tests of the SUMO corridor, the traffic interface and the queue prediction."""

import math
import shutil
import time
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest
import sumolib

from hevptm.solvers import traffic as tr


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    return tr.corridor_files(cache_dir=tmp_path_factory.mktemp("corridor_cache"))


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
    again = tr.build_network(cache_dir=files.net.parent)
    assert again == files.net and again.stat().st_mtime_ns == mtime


def test_malformed_plain_file_is_named(tmp_path):
    plain = tmp_path / "plain"
    shutil.copytree(tr.CORRIDOR_DIR, plain)
    (plain / "corridor.edg.xml").write_text("<edges><edge id='x'")
    with pytest.raises(tr.CorridorFileError, match="corridor.edg.xml"):
        tr.build_network(plain, cache_dir=tmp_path / "cache")
    shutil.copy(tr.CORRIDOR_DIR / "corridor.edg.xml", plain / "corridor.edg.xml")
    (plain / "corridor.tll.xml").unlink()
    with pytest.raises(tr.CorridorFileError, match="corridor.tll.xml.*not found"):
        tr.build_network(plain, cache_dir=tmp_path / "cache")


def test_netconvert_rejection_is_reported(tmp_path):
    plain = tmp_path / "plain"
    shutil.copytree(tr.CORRIDOR_DIR, plain)
    edg = plain / "corridor.edg.xml"
    edg.write_text(edg.read_text().replace('from="W" to="W_I1_bay"', 'from="NOPE" to="W_I1_bay"'))
    with pytest.raises(tr.CorridorFileError, match="NOPE.*not known"):
        tr.build_network(plain, cache_dir=tmp_path / "cache")


def test_corrupt_route_file_is_named(files, tmp_path):
    bad = tmp_path / "bad.rou.xml"
    bad.write_text("<routes><flow id='x' route='nope' begin='0' end='9' period='1'/></routes>")
    with pytest.raises(tr.CorridorFileError, match="bad.rou.xml.*nope"):
        tr.CorridorSimulation(files=tr.CorridorFiles(files.net, bad)).start()
    bad.write_text("<routes><flow")
    with pytest.raises(tr.CorridorFileError, match="bad.rou.xml.*malformed"):
        tr.CorridorSimulation(files=tr.CorridorFiles(files.net, bad)).start()
    with pytest.raises(tr.CorridorFileError, match="missing.net.xml.*not found"):
        tr.CorridorSimulation(files=tr.CorridorFiles(tmp_path / "missing.net.xml", files.routes)).start()
    # a failed start leaves libsumo free for the next run
    with tr.CorridorSimulation(files=files, max_time_s=1.0) as sim:
        sim.run_until(1.0)


# -- signals and SPaT ---------------------------------------------------------------------------


def _plans():
    root = ET.parse(tr.CORRIDOR_DIR / "corridor.tll.xml").getroot()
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


def test_spat_from_plan_walks_the_fixed_time_plan():
    durations = [50, 4, 2, 32, 4, 2.0]
    states = ["Gr", "yr", "rr", "rG", "ry", "rr"]
    # at t=70 s the light is in phase 3 (cross green), which ends at 88 s
    spat = tr.spat_from_plan(durations, states, 0, 3, 88.0, 70.0, "X")
    assert spat.state == "r" and not spat.is_green and spat.time_to_switch_s == pytest.approx(18.0)
    assert spat.green_intervals[:3] == ((0.0, 50.0), (94.0, 144.0), (188.0, 238.0))
    assert spat.green_at_or_after(70.0) == (94.0, 144.0)
    assert spat.green_at_or_after(100.0) == (94.0, 144.0)
    assert spat.red_start_before(70.0) == 50.0
    with pytest.raises(ValueError, match="link_index must be in \\[0, 1\\]"):
        tr.spat_from_plan(durations, states, 2, 3, 88.0, 70.0, "X")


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
        with pytest.raises(tr.TrafficError, match="already running"):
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
    start = time.perf_counter()
    with tr.CorridorSimulation(seed=0, max_time_s=3600.0, demand_scale=8.0, files=files) as sim:
        with pytest.raises(tr.GridlockError, match="wait for insertion"):
            sim.run_until(3600.0)
        assert sim.time_s < 600.0
    assert time.perf_counter() - start < 30.0


# -- queue prediction -----------------------------------------------------------------------------


def _bsm(vid, d, v):
    return tr.BSM(vid, 100.0, "e", "e_0", 0, 300.0 - d, d, v)


RED_THEN_GREEN = tr.SPaT("X", 0, 100.0, "r", 120.0, ((40.0, 90.0), (120.0, 170.0), (220.0, 270.0)))


def test_queue_prediction_synthetic_queue_matches_hand_computation():
    p = tr.QueueModelParams()
    ahead = [_bsm("c", 100.0, 10.0), _bsm("a", 0.5, 0.0), _bsm("b", 8.0, 0.0)]
    pred = tr.predict_queue(100.0, 300.0, 12.0, ahead, RED_THEN_GREEN, p)
    # shockwaves: w2 = q_s/(k_j - q_s/v_s), w0 = Q0/(t0 - t_r), w1 = q_a/(k_j - k_a)
    w2 = (1 / 1.5) / (1 / 7.5 - (1 / 1.5) / 8.6)
    assert pred.w2_mps == pytest.approx(w2) == pytest.approx(11.944, abs=1e-3)
    assert pred.w0_mps == pytest.approx(13.0 / 10.0)
    k_a = 1.0 / (300.0 - 13.0)
    assert pred.w1_mps == pytest.approx(k_a * 10.0 / (1 / 7.5 - k_a))
    # front vehicle c: queue position 8.0 + 7.5, cruise then brake at 2.5 m/s²
    x = 15.5
    t1 = 100.0 + (100.0 - x) / 10.0 + 10.0 / (2 * 2.5)
    t2 = 120.0 + 0.2 + x / w2
    t3 = t2 + math.sqrt(2 * x / 1.6)
    assert pred.front_id == "c" and pred.queue_forms and pred.n_queue == 3
    assert (pred.t1_s, pred.t2_s, pred.t3_s) == pytest.approx((t1, t2, t3))
    assert (pred.t1_s, pred.t2_s, pred.t3_s) == pytest.approx((110.45, 121.498, 125.899), abs=1e-3)
    assert pred.w3_mps == pytest.approx(x / (t3 - t2))
    assert pred.q_max_m == pytest.approx(x + 5.0)
    assert (pred.window_start_s, pred.window_end_s) == pytest.approx((t3 + 1.5, 170.0))
    assert not pred.cycle_failure


def test_queue_prediction_without_queue_gives_the_green_window():
    green_now = tr.SPaT("X", 0, 100.0, "G", 150.0, ((0.0, 50.0), (90.0, 150.0), (190.0, 250.0)))
    pred = tr.predict_queue(100.0, 300.0, 15.0, [_bsm("f", 50.0, 15.0)], green_now)
    front_cross = 100.0 + (17.0 - 15.0) / 1.6 + (50.0 - (17.0**2 - 15.0**2) / 3.2) / 17.0
    assert not pred.queue_forms and math.isnan(pred.t3_s)
    assert pred.front_cross_s == pytest.approx(front_cross)
    assert (pred.window_start_s, pred.window_end_s) == pytest.approx((front_cross + 1.5, 150.0))
    # alone, arriving on red: the window is the next green from its start
    pred = tr.predict_queue(100.0, 100.0, 15.0, [], RED_THEN_GREEN)
    assert pred.front_id is None and not pred.queue_forms
    assert (pred.window_start_s, pred.window_end_s) == (120.0, 170.0)


def test_queue_prediction_cycle_failure_moves_to_next_green():
    short = tr.SPaT("X", 0, 100.0, "r", 120.0, ((40.0, 90.0), (120.0, 130.0), (220.0, 230.0)))
    ahead = [_bsm(f"v{k}", 0.5 + 7.5 * k, 0.0) for k in range(7)]
    pred = tr.predict_queue(100.0, 300.0, 12.0, ahead, short)
    assert pred.cycle_failure and pred.queue_forms
    assert pred.green_start_s == 220.0 and pred.t3_s > 220.0
    assert pred.window_start_s == pytest.approx(pred.t3_s + 1.5)


def test_queue_prediction_rejects_bad_input():
    with pytest.raises(ValueError, match="eco_dist_m must be >= 0"):
        tr.predict_queue(100.0, -1.0, 10.0, [], RED_THEN_GREEN)
    with pytest.raises(ValueError, match="sat_headway_s must be > 0"):
        tr.QueueModelParams(sat_headway_s=0.0)
    with pytest.raises(ValueError, match="jam density"):
        tr.QueueModelParams(sat_headway_s=0.5)


def test_queue_prediction_against_sumo(files):
    df = tr.measure_queue_prediction(seed=3, duration_s=420.0, warmup_s=120.0, release_every_s=20.0, files=files)
    ok = df[df["status"] == "ok"]
    assert len(ok) >= 10 and ok["queue_pred"].sum() >= 2
    assert np.isfinite(ok["cross_err_s"]).all()
    assert np.isfinite(ok.loc[ok["queue_pred"], "t3_err_s"]).all()
    summary = tr.queue_error_summary(df)
    assert summary["cross_mae_s"] < 5.0
