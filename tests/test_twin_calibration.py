"""The calibrated twin driver: statistics, the committed fit against its real-driving targets, and the
driver's parameters applied in SUMO."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import yaml

from hevptm.formulations.params import data_path
from hevptm.sim.corridor_run import simulate_run
from hevptm.studies import corridor as cs
from hevptm.studies.twin_calibration import (
    CHECKED,
    STATISTICS,
    driving_statistics,
    load_fit_params,
    reference_statistics,
    residual_pct,
)

CAL = yaml.safe_load(data_path("corridor/twin_calibration.yaml").read_text())


def test_statistics_of_a_trapezoid():
    # 0 -> 10 m/s at 1 m/s^2, 20 s at 10 m/s, 10 -> 0 at 2 m/s^2, 5 s standing, again
    leg = np.r_[np.arange(0.0, 10.0, 1.0), np.full(20, 10.0), np.arange(10.0, 0.0, -2.0), np.zeros(5)]
    v = np.r_[np.zeros(3), leg, leg]
    st = driving_statistics([v], 0.1, 0.5, 2.0)
    assert st["accel_mean_mps2"] == pytest.approx(1.0) and st["accel_p95_mps2"] == pytest.approx(1.0)
    assert st["decel_mean_mps2"] == pytest.approx(2.0)
    assert st["stops_per_km"] == pytest.approx(2 / st["distance_km"])  # the standstill at the start is not a stop
    # RPA: sum(v_mid * a+) / distance; each launch gives sum of mid speeds 0.5..9.5 (times 1 m/s^2)
    assert st["rpa_mps2"] == pytest.approx(2 * 50.0 / (st["distance_km"] * 1000.0))


def test_targets_are_the_references_recomputed_from_the_shipped_cycles():
    sc = cs.load_settings().scoring
    fit = load_fit_params()
    refs = reference_statistics(fit, sc.stop_speed_mps, sc.go_speed_mps)
    for k, _ in STATISTICS:
        assert CAL["targets"][k]["value"] == pytest.approx(fit.targets()[k], abs=1e-4)  # the fit used study.yaml's
        assert CAL["reference_udds"][k]["value"] == pytest.approx(refs["udds"][k], abs=1e-4)
        assert CAL["reference_tsdc_42648"][k]["value"] == pytest.approx(refs["tsdc_42648"][k], abs=1e-4)


def test_the_stated_targets_are_the_mean_of_the_references():
    sc = cs.load_settings().scoring
    fit = load_fit_params()
    refs = reference_statistics(fit, sc.stop_speed_mps, sc.go_speed_mps)
    for k, _ in STATISTICS:  # study.yaml states each target to 4 decimals
        assert fit.targets()[k] == pytest.approx(0.5 * (refs["udds"][k] + refs["tsdc_42648"][k]), abs=6e-5), k


def test_residual_against_a_target():
    assert residual_pct(1.1, 1.0) == pytest.approx(10.0) and residual_pct(0.45, 0.5) == pytest.approx(-10.0)


def test_the_fit_is_within_the_tolerance_on_the_checked_statistics():
    fit = load_fit_params()
    for k in CHECKED:
        twin, target = CAL["twin"][k]["value"], CAL["targets"][k]["value"]
        res = residual_pct(twin, target)
        assert abs(res) <= fit.tolerance_pct, k  # within 10 % of the mean of the real-driving references
        assert CAL["residuals"][f"{k}_pct"]["value"] == pytest.approx(res, abs=0.05)
    search = pd.read_csv(data_path("corridor/twin_calibration_search.csv"))
    fitted = search[~search["stage"].isin(["ideal", "human"])]
    best = fitted[fitted["worst_checked_pct"] <= fit.tolerance_pct]["objective"].min()
    drv = CAL["twin_calibrated"]
    assert drv["car_follow_model"]["value"] == fit.car_follow_model
    row = fitted[(fitted["accel_mps2"] == drv["accel_mps2"]["value"]) & (fitted["tau_s"] == drv["tau_s"]["value"])
                 & (fitted["decel_mps2"] == drv["decel_mps2"]["value"]) & (fitted["delta"] == drv["delta"]["value"])
                 & (fitted["action_step_s"] == drv["action_step_s"]["value"])]
    assert len(row) == 1 and row["objective"].iloc[0] == pytest.approx(best)  # the best candidate was kept
    # the ideal twin (the study's default) is far from real driving: it launches at the type's 2.6 m/s^2
    ideal = search[search["stage"] == "ideal"].iloc[0]
    assert ideal["accel_mean_mps2"] > 1.2 * CAL["targets"]["accel_mean_mps2"]["value"]


def test_the_calibrated_driver_is_what_the_twins_drive_in_sumo():
    settings = cs.load_settings()
    drv = settings.twin_drivers["calibrated"]
    assert drv.model == CAL["twin_calibrated"]["car_follow_model"]["value"]
    assert drv.accel_mps2 == CAL["twin_calibrated"]["accel_mps2"]["value"]
    cfg = cs.CorridorConfig.defaults(twin_driver="calibrated", n_vehicles=1, batch_size=1, warmup_s=150.0)
    runs, _ = simulate_run(3, [("veh_000", 150.0, 0)], (), cfg, settings)
    traj = runs["veh_000"].trajectory
    a = np.diff(traj["v_mps"].to_numpy()) / 0.1
    # SUMO's driver never exceeds the fitted maximum acceleration (the type's is 2.6 m/s^2)
    assert a.max() <= drv.accel_mps2 + 1e-6 and a.max() > 0.5 * drv.accel_mps2
