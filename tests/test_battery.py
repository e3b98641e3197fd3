"""Battery models: the equivalent-circuit pack beside Eq. (3), their agreement over the studies'
operating range, the SOC-dependent DP kernel, the trip's marginal value of SOC."""

import numpy as np
import pyomo.environ as pyo
import pytest

from hevptm.formulations import powertrain as pt
from hevptm.formulations.battery import Eq3Battery, EquivalentCircuitBattery, battery_model
from hevptm.formulations.cycles import load_trace, stop_and_go_trace
from hevptm.formulations.params import ParameterError, load_battery_ecm, with_battery
from hevptm.formulations.scenario import load_scenario
from hevptm.control.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.solvers.dp import solve_dp
from hevptm.sim.replay import baseline_loads
from hevptm.solvers.mip import solve_mip
from hevptm.sim.simulate import simulate

SC = load_scenario()
SC_PHYS = SC.updated(battery="physical")
PLANT, PHYS = SC.plant, SC_PHYS.plant
AC = ConstantSetpointAC.from_scenario(SC)


def test_models_and_parameters():
    assert isinstance(battery_model(PLANT), Eq3Battery)
    b = battery_model(PHYS)
    assert isinstance(b, EquivalentCircuitBattery) and b.state_dependent
    e = load_battery_ecm()
    assert e.n_series == 56 and e.capacity_ah == 3.6
    # 4th-gen Prius Li-ion pack: 207.2 V nominal, ~745 Wh (Weber State / InsideEVs; FASTSim 2.7 MJ)
    assert b.ocv_v(50.0) == pytest.approx(207.2, abs=1.0)
    assert b.energy_drawn_j(100.0, 0.0) == pytest.approx(2.7e6, rel=0.05)
    # the polynomial fits the models use follow the tables
    err = b.fit_errors()
    assert err["ocv_cell_max_v"] < 0.01 and err["resistance_max_rel"] < 0.05
    with pytest.raises(ParameterError, match="battery = 'lead'"):
        with_battery(PLANT, "lead")
    with pytest.raises(ParameterError, match="needs the equivalent-circuit parameters"):
        PLANT.replace(battery_model="physical", battery_ecm=None)


def test_motor_loss_fit_reproduces_data_and_fastsim_curve():
    m = PLANT.motor
    c0, c1, c2 = pt.fit_motor_loss(m)
    assert c0 == pytest.approx(m.loss_c0_w, rel=1e-3) and c1 == pytest.approx(m.loss_c1, rel=1e-3)
    assert c2 == pytest.approx(m.loss_c2_per_w, rel=1e-3)
    p = np.linspace(1e3, 53e3, 60)
    ref = np.interp(p / m.p_max_w, m.eff_curve_frac, m.eff_curve_eff)
    assert np.max(np.abs(pt.motor_efficiency(p, m) - ref)) < 0.02
    assert np.max(np.abs(pt.motor_efficiency(-p, m) - ref)) < 0.03
    assert pt.motor_loss_w(0.0, m) == 0.0


def test_physical_increment_same_in_numpy_and_pyomo():
    b = battery_model(PHYS)
    mod = pyo.ConcreteModel()
    mod.p = pyo.Var(initialize=12e3)
    mod.a = pyo.Var(initialize=1500.0)
    mod.s = pyo.Var(initialize=57.0)
    num = b.soc_increment_pct(12e3, 1500.0, 57.0)
    assert pyo.value(b.soc_increment_pct(mod.p, mod.a, mod.s)) == pytest.approx(num, rel=1e-12)
    assert num < 0 and b.soc_increment_pct(-12e3, 1500.0, 57.0) > 0
    # the increment depends on SOC (through V_oc and R), weakly
    lo, hi = b.soc_increment_pct(12e3, 1500.0, 30.0), b.soc_increment_pct(12e3, 1500.0, 90.0)
    assert lo != hi and abs(lo / hi - 1) < 0.2


def agreement_grid():
    """Battery energy per second [W] of both models over the operating range of the studies:
    P_M/G in [-25, 25] kW, P_A/C in Eq. (3)'s trusted range [0.5, 2.2] kW, SOC 60 %."""
    e3, ph = battery_model(PLANT), battery_model(PHYS)
    pmg, pac = np.meshgrid(np.linspace(-25e3, 25e3, 51), np.linspace(500.0, e3.p_ac_max_w, 8))
    p_e3 = -e3.soc_increment_pct(pmg, pac) * e3.params.energy_per_pct_j
    p_ph = -ph.soc_increment_pct(pmg, pac, 60.0) * (ph.energy_drawn_j(61.0, 59.0) / 2.0)
    return pmg, pac, p_e3, p_ph


def test_eq3_and_physical_agree_over_the_operating_range():
    pmg, pac, p_e3, p_ph = agreement_grid()
    rel = np.abs(p_e3 - p_ph) / (np.abs(pmg) + pac)
    # at low A/C power the two agree over the whole propulsion range: within 11 % of |P_M/G| + P_A/C
    low = pac == pac.min()
    big = low & (np.abs(pmg) >= 5e3)
    assert np.max(rel[big]) < 0.11
    # A/C off (Eq. 3's other branch, xi7..xi9) against the pack without A/C: within 13 % (largest at full
    # regeneration, where Eq. (3) recovers ~72 % and the pack ~85 % of the M/G power)
    e3, ph = battery_model(PLANT), battery_model(PHYS)
    p = np.linspace(-25e3, 25e3, 51)
    p = p[np.abs(p) >= 5e3]
    off_e3 = -e3.soc_increment_pct(p, 0.0) * e3.params.energy_per_pct_j
    off_ph = -ph.soc_increment_pct(p, 0.0, 60.0) * (ph.energy_drawn_j(61.0, 59.0) / 2.0)
    assert np.max(np.abs(off_e3 - off_ph) / np.abs(p)) < 0.13
    # with the A/C on, Eq. (3)'s positive cross term xi3 P_M/G P_A/C makes propulsion *cheaper* the
    # more A/C power is drawn: at 2.2 kW A/C and 20 kW it draws >= 15 % less than the pack — the
    # artefact an optimizer that chooses the A/C power would exploit, hence the cross-check
    i = np.argmin(np.abs(pmg[0] - 20e3))
    assert p_e3[-1, i] < 0.85 * p_ph[-1, i]
    assert p_e3[-1, i] < p_e3[0, i] and p_ph[-1, i] > p_ph[0, i]
    # beyond its trusted A/C range, more A/C power raises Eq. (3)'s SOC; never the pack's
    assert e3.soc_increment_pct(0.0, 4400.0) > e3.soc_increment_pct(0.0, 2200.0)
    assert ph.soc_increment_pct(0.0, 4400.0, 60.0) < ph.soc_increment_pct(0.0, 2200.0, 60.0)


def test_simulate_physical_udds_within_10pct_of_eq3():
    tr = load_trace("udds")
    a = simulate(tr, AC, RuleBasedSplit.from_scenario(SC), SC).summary
    b = simulate(tr, AC, RuleBasedSplit.from_scenario(SC), SC_PHYS).summary
    assert b["battery"] == "physical" and b["feasible"]
    assert abs(b["energy_equiv_mj"] / a["energy_equiv_mj"] - 1) < 0.10
    assert abs(b["soc_end_pct"] - b["soc_start_pct"]) < 1.5


@pytest.fixture(scope="module")
def short_loads():
    trace = stop_and_go_trace(n_stops=2)
    return trace, baseline_loads(trace, SC_PHYS)


@pytest.mark.parametrize("grid", ["pmg", "lattice"])
def test_dp_on_physical_battery_replays_its_value(short_loads, grid):
    trace, L = short_loads
    with pytest.raises(ValueError, match="depends on SOC"):
        solve_dp(L["p_trac_w"], L["p_ac_w"], PHYS, 60.0, kernel="fast")
    sol = solve_dp(L["p_trac_w"], L["p_ac_w"], PHYS, 60.0, soc_step_pct=0.05, soc_range_pct=(45, 75), n_pmg=101,
                   control_grid=grid)
    # the reference kernel with exact per-state increments, or the compiled one on the lattice of pack currents
    assert (sol.kernel, sol.control_grid) == (("reference", "pmg") if grid == "pmg" else ("compiled", "lattice"))
    ctl = sol.controller()
    res = simulate(trace, AC, ctl, SC_PHYS)
    assert not ctl.infeasible_steps and abs(res.summary["soc_end_pct"] - 60.0) <= 0.1 + 1e-9
    assert res.summary["energy_equiv_mj"] * 1e6 == pytest.approx(sol.objective_j, rel=3e-3)
    assert res.summary["energy_equiv_mj"] < L["result"].summary["energy_equiv_mj"]
    # the replay's SOC follows the physical model at the plant's SOC
    b = battery_model(PHYS)
    ts = res.timeseries
    inc = b.soc_increment_pct(ts["p_mg_w"].to_numpy(), ts["p_ac_w"].to_numpy(), ts["soc_pct"].to_numpy())
    np.testing.assert_allclose(np.diff(ts["soc_pct"]), inc[:-1], atol=1e-10)
    with pytest.raises(ValueError, match="battery model 'physical' is not supported"):
        solve_mip(L["p_trac_w"], L["p_ac_w"], PHYS, 60.0)


@pytest.mark.parametrize("cycle, lo, hi", [("udds", 2.95, 3.45), ("hwfet", 3.0, 3.5)])
def test_marginal_value_of_soc(cycle, lo, hi):
    # the charge-sustaining marginal on UDDS is ~3.15 J of fuel per J of battery energy, HWFET ~3.24;
    # the fixed factor 1/(0.38 x 0.85) = 3.10 undervalues it
    L = baseline_loads(load_trace(cycle), SC)
    sol = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SC.initial.soc_pct, soc_step_pct=0.1, soc_range_pct=(45, 75))
    ratio = sol.marginal_soc_value_j_per_pct() / PLANT.battery.energy_per_pct_j
    assert lo < ratio < hi
    assert ratio > pt.fuel_per_battery_energy(PLANT.accounting)
