"""Corridor study (Stage I co-simulation): a 2-vehicle run, its files, resume, red lights, scoring."""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
import pandas as pd
import pytest

from hevptm.formulations.params import ParameterError
from hevptm.studies import corridor as cs

SMALL = dict(vehicles=2, seed=4, batch_size=2, spacing=100.0, jitter=30.0)


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("corridor")
    n0 = len(cs.RUN_COUNTER)
    t0 = time.perf_counter()
    summary = cs.run_corridor(SMALL, out)
    first_s = time.perf_counter() - t0
    return dict(out=out, summary=summary, runs=len(cs.RUN_COUNTER) - n0, first_s=first_s)


def test_two_vehicle_run_writes_all_files(study):
    out, s = study["out"], study["summary"]
    assert study["runs"] == 2  # one eco run and one baseline run for the single batch
    for name in ("vehicles.csv", "crossings.csv", "overrides.csv", "plans.csv", "queue_predictions.csv",
                 "summary.json", "report.md", "config.json", "fig6_savings.png", "fig7_example.png"):
        assert (out / name).is_file(), name
    veh = pd.read_csv(out / "vehicles.csv")
    assert list(veh["vehicle_id"]) == ["veh_000", "veh_001"]
    for col in ("release_s", "baseline_fuel_g", "eco_fuel_g", "baseline_energy_mj", "eco_energy_mj",
                "saving_pct", "baseline_travel_time_s", "eco_travel_time_s", "baseline_stops", "eco_stops",
                "overrides"):
        assert col in veh and veh[col].notna().all(), col
    for vid in veh["vehicle_id"]:
        for mode in ("eco", "baseline"):
            tr = pd.read_csv(out / "traces" / f"{vid}_{mode}.csv")
            assert np.allclose(np.diff(tr["t_s"]), 1.0)
            # the trace covers the whole route (3.4-3.5 km)
            assert 3300.0 < tr["pos_m"].iloc[-1] < 3600.0
    on_disk = json.loads((out / "summary.json").read_text())
    for key in ("vehicles", "mean_saving_pct", "max_saving_pct", "min_saving_pct", "n_negative",
                "mean_travel_time_change_pct", "queue_t3_mae_s", "queue_t3_p95_s"):
        assert key in on_disk, key
    assert on_disk["vehicles"] == 2
    assert on_disk["mean_saving_pct"] == pytest.approx(veh["saving_pct"].mean(), abs=1e-4)  # CSV: 6 digits
    assert on_disk["n_negative"] == int((veh["saving_pct"] < 0).sum())
    # the eco vehicles planned (range entry at each of the six lights)
    plans = pd.read_csv(out / "plans.csv")
    for vid in veh["vehicle_id"]:
        assert set(plans.loc[(plans["vehicle_id"] == vid) & (plans["reason"] == "range"), "tls_id"]) == \
            {f"I{k}" for k in range(1, 7)}


def test_no_eco_crossing_on_red(study):
    x = pd.read_csv(study["out"] / "crossings.csv", keep_default_na=False)
    eco = x[x["run"] == "eco"]
    assert len(eco) == 2 * 6  # each eco vehicle crosses all six stop bars
    assert len(x[x["run"] == "baseline"]) == 2 * 6
    assert set(eco["signal_state"]) <= {"G", "g", "y"}
    assert not (eco["signal_state"] == "r").any()
    assert (pd.read_csv(study["out"] / "vehicles.csv")["eco_red_crossings"] == 0).all()


def test_scoring_is_the_simulator_on_the_saved_trace(study):
    out = study["out"]
    veh = pd.read_csv(out / "vehicles.csv")
    for _, row in veh.iterrows():
        for mode in ("eco", "baseline"):
            tr = pd.read_csv(out / "traces" / f"{row['vehicle_id']}_{mode}.csv")
            res = cs.simulate(tr[["t_s", "v_mps"]], cs.ConstantSetpointAC(), cs.RuleBasedSplit())
            assert row[f"{mode}_energy_mj"] == pytest.approx(res.summary["energy_equiv_mj"], rel=1e-5)
            assert row[f"{mode}_fuel_g"] == pytest.approx(res.summary["fuel_g"], rel=1e-5)
        expect = 100.0 * (row["baseline_energy_mj"] - row["eco_energy_mj"]) / row["baseline_energy_mj"]
        assert row["saving_pct"] == pytest.approx(expect, rel=1e-4, abs=1e-4)


def test_resume_runs_no_new_simulation(study):
    before = (study["out"] / "vehicles.csv").read_text()
    n0 = len(cs.RUN_COUNTER)
    t0 = time.perf_counter()
    again = cs.run_corridor(SMALL, study["out"])
    assert len(cs.RUN_COUNTER) == n0
    assert again["batches_simulated"] == 0 and again["vehicles_resumed"] == 2
    assert time.perf_counter() - t0 < 0.5 * study["first_s"]
    assert again["mean_saving_pct"] == pytest.approx(study["summary"]["mean_saving_pct"])
    assert (study["out"] / "vehicles.csv").read_text() == before


def test_other_arguments_in_same_out_dir_refused(study):
    with pytest.raises(ParameterError, match="different arguments"):
        cs.run_corridor(dict(SMALL, seed=5), study["out"])


def test_override_and_stop_counts_consistent(study):
    out = study["out"]
    veh = pd.read_csv(out / "vehicles.csv")
    ov = pd.read_csv(out / "overrides.csv")
    for _, row in veh.iterrows():
        mine = ov[ov["vehicle_id"] == row["vehicle_id"]]
        assert len(mine) == row["overrides"]
        assert mine["duration_s"].sum() == pytest.approx(row["override_s"], abs=0.05)
        eco = pd.read_csv(out / "traces" / f"{row['vehicle_id']}_eco.csv")
        assert eco["override"].sum() >= (1 if row["overrides"] else 0)


def test_count_stops_hysteresis():
    v = [10, 5, 0.2, 0.0, 1.0, 0.3, 3.0, 10, 0.1, 0.0, 5]
    assert cs.count_stops(v) == 2  # creeping at 1 m/s inside a stop does not start a new one
    assert cs.count_stops([12.0, 13.0, 11.0]) == 0


@pytest.mark.parametrize("kw, field", [
    (dict(vehicles=0), "n_vehicles"),
    (dict(vehicles=201), "n_vehicles"),
    (dict(seed=-1), "seed"),
    (dict(comm_range=10.0), "comm_range_m"),
])
def test_bad_arguments(tmp_path, kw, field):
    with pytest.raises(ParameterError, match=field) as err:
        cs.run_corridor(dict(SMALL, **kw), tmp_path / "x")
    assert "allowed range" in str(err.value)
    assert not (tmp_path / "x").exists()


def test_argparse_wiring(tmp_path):
    p = argparse.ArgumentParser()
    cs.add_corridor_arguments(p)
    ns = p.parse_args(["--vehicles", "3", "--seed", "7", "--batch-size", "2"])
    cfg, no_plot = cs._config(ns)
    assert (cfg.n_vehicles, cfg.seed, cfg.batch_size, no_plot) == (3, 7, 2, False)
    sched = cs.release_schedule(cfg)
    assert list(sched["batch"]) == [0, 0, 1]
    assert sched.loc[1, "release_s"] - sched.loc[0, "release_s"] >= cfg.spacing_s - cfg.jitter_s
    # the first vehicles' schedule does not depend on N
    assert cs.release_schedule(cs.CorridorConfig(n_vehicles=5, seed=7, batch_size=2)).iloc[:3].equals(sched)
    with pytest.raises(ParameterError, match="n_vehicles"):
        cs._config(p.parse_args(["--vehicles", "-3"]))


def test_one_vehicle_traces_pair():
    base, eco, info = cs.one_vehicle_traces(seed=11, release_s=310.0, lane=1)
    for tr in (base, eco):
        assert list(tr.columns[:2]) == ["t_s", "v_mps"]
        assert tr["t_s"].iloc[0] == 0.0 and np.allclose(np.diff(tr["t_s"]), 1.0)
        assert 3300.0 < tr["pos_m"].iloc[-1] < 3600.0
    assert info["eco_energy_mj"] == pytest.approx(cs.score_trace(eco)["energy_equiv_mj"])
    assert {c["tls_id"] for c in info["crossings"] if c["run"] == "eco"} == {f"I{k}" for k in range(1, 7)}
    assert all(c["signal_state"] != "r" for c in info["crossings"])
    assert eco["v_cmd_mps"].notna().any() and base["v_cmd_mps"].isna().all()
    with pytest.raises(ParameterError, match="lane"):
        cs.one_vehicle_traces(seed=11, release_s=310.0, lane=2)
