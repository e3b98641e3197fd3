"""Plant physics: energy balance, Eq. (3), A/C calibration, parameter validation."""

import math

import numpy as np
import pandas as pd
import pyomo.environ as pyo
import pytest

from hevptm.formulations import cabin as cab
from hevptm.formulations import powertrain as pt
from hevptm.formulations import vehicle as veh
from hevptm.formulations.cycles import load_trace, stop_and_go_trace
from hevptm.formulations.params import ParameterError, load_plant
from hevptm.formulations.scenario import load_scenario
from hevptm.control.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.sim.simulate import simulate

SC = load_scenario()
PLANT = SC.plant


def _baseline(trace):
    return simulate(trace, ConstantSetpointAC.from_scenario(SC), RuleBasedSplit.from_scenario(SC), SC)


def test_eq3_coefficients_are_the_papers():
    assert PLANT.battery.xi == (-4.74e-5, -4.11e-10, 6.17e-9, -3.8e-5, 8.63e-9, -0.03, -4.46e-5, -4.84e-10, -0.01)


def test_soc_increment_matches_eq3_by_hand():
    x = PLANT.battery.xi
    p_mg, p_ac = 12_000.0, 1_500.0
    on = x[0] * p_mg + x[1] * p_mg**2 + x[2] * p_mg * p_ac + x[3] * p_ac + x[4] * p_ac**2 + x[5]
    off = x[6] * p_mg + x[7] * p_mg**2 + x[8]
    assert pt.soc_increment_pct(p_mg, p_ac, PLANT.battery) == pytest.approx(on, rel=1e-12)
    assert pt.soc_increment_pct(p_mg, 0.0, PLANT.battery) == pytest.approx(off, rel=1e-12)
    # the same function builds a Pyomo expression with the same value
    m = pyo.ConcreteModel()
    m.p = pyo.Var(initialize=p_mg)
    assert pyo.value(pt.soc_increment_pct(m.p, p_ac, PLANT.battery)) == pytest.approx(on, rel=1e-12)


def test_regeneration_raises_soc():
    assert pt.soc_increment_pct(-10_000.0, 0.0, PLANT.battery) > 0
    assert pt.soc_increment_pct(10_000.0, 0.0, PLANT.battery) < 0


def test_road_load_at_cruise_is_plausible():
    # Prius-class car at 100 km/h needs ~ 11-14 kW at the wheels
    p = veh.wheel_power_w(27.78, 0.0, PLANT.vehicle)
    assert 10e3 < p < 15e3


def test_traction_power_same_in_numpy_and_pyomo():
    pw = np.array([-8000.0, 5000.0])
    num = veh.traction_power_w(pw, PLANT.vehicle)
    assert num[1] == pytest.approx(5000 / 0.98) and num[0] == pytest.approx(-8000 * 0.98)
    m = pyo.ConcreteModel()
    m.x = pyo.Var(initialize=5000.0)
    assert pyo.value(veh.traction_power_w(m.x, PLANT.vehicle, smooth_w=1.0)) == pytest.approx(5000 / 0.98, rel=1e-4)


def test_engine_fit_tracks_fastsim_curve():
    e = PLANT.engine
    p = np.linspace(e.p_min_on_w, e.p_max_w, 50)
    ref = np.interp(p / e.p_max_w, e.eff_curve_frac, e.eff_curve_eff)
    assert np.max(np.abs(pt.engine_efficiency(p, e) - ref) / ref) < 0.04
    assert pt.engine_speed_rpm(e.p_max_w, e) == pytest.approx(5200.0)


def test_power_balance_each_step_in_simulation():
    ts = _baseline(load_trace("udds").iloc[:400]).timeseries
    # powertrain: P_trac = P_eng + P_M/G, and P_trac + friction brake = demand from the road load
    demand = veh.split_braking(veh.traction_power_w(ts["p_wheel_w"].to_numpy(), PLANT.vehicle), PLANT.motor)
    np.testing.assert_allclose(ts["p_trac_w"], ts["p_eng_w"] + ts["p_mg_w"], atol=1e-6)
    np.testing.assert_allclose(ts["p_trac_w"] + ts["p_brake_w"], demand[0] + demand[1], atol=1e-6)
    np.testing.assert_allclose(ts["p_bat_w"], ts["p_mg_w"] + ts["p_ac_w"], atol=1e-9)
    np.testing.assert_allclose(ts["p_ac_w"], ts["p_comp_w"] + ts["p_bl_w"], atol=1e-9)
    # SOC row k+1 from row k by Eq. (3)
    inc = pt.soc_increment_pct(ts["p_mg_w"].to_numpy(), ts["p_ac_w"].to_numpy(), PLANT.battery)
    np.testing.assert_allclose(np.diff(ts["soc_pct"]), inc[:-1], atol=1e-10)
    # limits
    lo, hi = pt.mg_power_bounds_w(ts["p_ac_w"].to_numpy(), PLANT.motor, PLANT.battery)
    assert np.all(ts["p_mg_w"] >= lo - 1e-6) and np.all(ts["p_mg_w"] <= hi + 1e-6)
    on = ts["engine_on"] == 1
    assert np.all(ts.loc[on, "p_eng_w"] >= PLANT.engine.p_min_on_w - 1e-9)
    assert np.all(ts.loc[~on, "fuel_rate_gps"] == 0.0)


def test_eta_ac_shape():
    c = PLANT.cabin
    assert cab.eta_ac(0.0, c) == 1.0
    assert cab.eta_ac(25.0, c) == pytest.approx(1.3)
    v = np.linspace(0, 40, 41)
    assert np.all(np.diff(cab.eta_ac(v, c)) > 0)


def _cool_down(c, t_amb=35.0, w=0.15, sp=3.0, n=600):
    x = list(SC.initial.cabin.values())
    for k in range(n):
        x = list(cab.cabin_step(*x, w, t_amb, SC.ambient.q_solar_w, c)) + [cab.evap_step_c(x[3], sp, c)]
        if x[0] <= 26.0:
            return k + 1
    return math.inf


def test_cool_down_time_in_calibration_range():
    c = PLANT.cabin
    assert SC.initial.t_cab_c == 30.0 and SC.ambient.t_amb_c == 35.0
    assert 60 <= _cool_down(c) <= 120


def test_steady_ac_power_in_calibration_range():
    trace = pd.DataFrame({"t_s": np.arange(900.0), "v_mps": np.zeros(900)})
    ts = _baseline(trace).timeseries
    tail = ts.iloc[-300:]
    assert abs(tail["t_cab_c"].mean() - 26.0) < 0.1
    assert 1000.0 <= tail["p_ac_w"].mean() <= 2500.0
    # driving: same cabin, lower A/C power (eta_AC > 1)
    ts2 = _baseline(stop_and_go_trace(n_stops=8)).timeseries
    moving = ts2.iloc[300:][ts2["v_mps"].iloc[300:] > 10]
    standing = ts2.iloc[300:][ts2["v_mps"].iloc[300:] == 0]
    assert moving["p_comp_w"].mean() < standing["p_comp_w"].mean()


def test_parameter_out_of_range_names_field_and_range(tmp_path):
    src = (load_plant.__globals__["data_path"]("prius.yaml")).read_text()
    bad = tmp_path / "prius.yaml"
    bad.write_text(src.replace("mass_kg:            {value: 1635.0", "mass_kg:            {value: -5.0"))
    with pytest.raises(ParameterError, match=r"vehicle.mass_kg = -5.0 kg is outside the allowed range \[500.0, 5000.0\]"):
        load_plant(vehicle_file=bad)
    with pytest.raises(ParameterError, match=r"initial_state.soc_pct = 99.0 % is outside the allowed range \[25.0, 95.0\] %"):
        SC.updated(soc_pct=99.0)
    with pytest.raises(ParameterError, match=r"initial_state.soc_pct = 60.0 % is outside the allowed range \[65.0, 95.0\] %"):
        SC.replace(plant=PLANT.replace(battery=PLANT.battery.replace(soc_min_pct=65.0)))
    with pytest.raises(ParameterError, match="cabin.w_bl_min_kgps must not exceed"):
        PLANT.cabin.replace(w_bl_min_kgps=0.2)
    with pytest.raises(ParameterError, match="not found"):
        load_plant(vehicle_file=tmp_path / "missing.yaml")
