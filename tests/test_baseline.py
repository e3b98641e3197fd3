"""Baseline controllers and the simulator on the built-in cycles."""

import numpy as np
import pandas as pd
import pytest

from hevptm.formulations.cycles import load_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.control.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.sim.simulate import InfeasibleDemandError, simulate

SC = load_scenario()


def _controllers(sc=SC):
    return ConstantSetpointAC.from_scenario(sc), RuleBasedSplit.from_scenario(sc)


@pytest.mark.parametrize("cycle", ["udds", "hwfet"])
def test_rule_based_split_is_charge_sustaining(cycle):
    s = simulate(load_trace(cycle), *_controllers(), SC).summary
    assert abs(s["soc_end_pct"] - s["soc_start_pct"]) <= 1.0
    assert 30.0 < s["fuel_economy_mpg"] < 90.0


def test_constant_setpoint_tracks_26c_after_cooldown():
    ts = simulate(load_trace("udds"), *_controllers(), SC).timeseries
    after = ts[ts["t_s"] >= 200]
    assert abs(after["t_cab_c"].mean() - 26.0) < 0.1
    assert after["t_cab_c"].max() < 26.3 and after["t_cab_c"].min() > 25.7
    c = SC.plant.cabin
    assert ts["w_bl_kgps"].between(c.w_bl_min_kgps, c.w_bl_max_kgps).all()
    assert ts["t_evap_sp_c"].between(c.t_evap_sp_min_c, c.t_evap_sp_max_c).all()


def test_soc_stays_in_window():
    ts = simulate(load_trace("hwfet"), *_controllers(), SC).timeseries
    b = SC.plant.battery
    assert ts["soc_pct"].between(b.soc_min_pct, b.soc_max_pct).all()


def test_impossible_demand_names_the_second_and_limit():
    v = np.zeros(30)
    v[10:] = np.minimum(np.arange(20) * 8.0, 38.0)  # 8 m/s^2 launch: beyond engine + motor
    with pytest.raises(InfeasibleDemandError, match=r"t = 11 s \(step 11\): traction .* kW exceeds engine max 71.0 kW"):
        simulate(pd.DataFrame({"t_s": np.arange(30.0), "v_mps": v}), *_controllers(), SC)


def test_set_point_comes_from_the_comfort_band():
    """The constant set-point PI tracks the scenario's T_sp (the one source of the set-point)."""
    sc = SC.updated(t_sp_c=24.5)
    ts = simulate(load_trace("udds").iloc[:600], *_controllers(sc), sc).timeseries
    assert abs(ts[ts["t_s"] >= 300]["t_cab_c"].mean() - 24.5) < 0.1
