"""Stage III DP: correctness of the fast kernel, replay, terminal condition, grid convergence, errors."""

import numpy as np
import pytest

from hevptm.formulations import powertrain as pt
from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.control.baseline import ConstantSetpointAC
from hevptm.solvers.dp import TerminalInfeasibleError, solve_dp
from hevptm.sim.replay import baseline_loads
from hevptm.sim.simulate import InfeasibleDemandError, simulate


SC = load_scenario()
PLANT, SOC0 = SC.plant, SC.initial.soc_pct


@pytest.fixture(scope="module")
def short():
    trace = stop_and_go_trace(n_stops=3)
    return trace, baseline_loads(trace, SC)


@pytest.fixture(scope="module")
def plant():
    return PLANT


@pytest.mark.parametrize("grid", ["lattice", "pmg"])
def test_fast_kernel_equals_reference(short, grid):
    _, L = short
    kw = dict(n_soc=201, soc_range_pct=(50.0, 70.0), control_grid=grid, n_pmg=41)
    a = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, kernel="fast", **kw)
    b = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, kernel="reference", **kw)
    assert a.objective_j == pytest.approx(b.objective_j, rel=1e-9)
    for k in (0, len(L["p_trac_w"]) // 2, len(L["p_trac_w"]) - 1):
        fa, fb = np.isfinite(a.ctg[k].J), np.isfinite(b.ctg[k].J)
        assert np.array_equal(fa, fb)
        np.testing.assert_allclose(a.ctg[k].J[fa], b.ctg[k].J[fb], rtol=1e-9)


def test_dp_beats_rule_and_replay_respects_terminal_and_eq3(short, plant):
    trace, L = short
    sol = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=0.1, soc_tol_pct=0.1)
    ctl = sol.controller()
    res = simulate(trace, ConstantSetpointAC.from_scenario(SC), ctl, SC)
    base = L["result"].summary["energy_equiv_mj"]
    assert res.summary["energy_equiv_mj"] < base
    assert abs(res.summary["soc_end_pct"] - 60.0) <= 0.1 + 1e-9
    assert ctl.load_mismatch_w < 1e-6 and not ctl.infeasible_steps
    # the replay is the DP's value up to the interpolation of the cost-to-go
    assert res.summary["energy_equiv_mj"] * 1e6 == pytest.approx(sol.objective_j, rel=2e-3)
    ts = res.timeseries
    soc = pt.soc_trajectory_pct(60.0, ts["p_mg_w"].to_numpy(), ts["p_ac_w"].to_numpy(), plant.battery)
    np.testing.assert_allclose(ts["soc_pct"].to_numpy(), soc[:-1], atol=1e-9)
    assert res.summary["soc_end_pct"] == pytest.approx(soc[-1], abs=1e-9)
    assert set(np.unique(ts["engine_on"])) <= {0, 1}


def test_terminal_cost_mode_runs(short):
    _, L = short
    sol = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=0.2, terminal="cost", soc_range_pct=(40, 80))
    e = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=0.2, terminal="equal", soc_range_pct=(40, 80))
    assert sol.objective_j <= e.objective_j + 1e-6     # the constraint can only raise the optimum


def test_grid_convergence(short):
    trace, L = short
    e = []
    for step in (0.2, 0.1, 0.05):
        sol = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=step, soc_range_pct=(45, 75))
        e.append(simulate(trace, ConstantSetpointAC.from_scenario(SC), sol.controller(), SC).summary["energy_equiv_mj"])
    assert abs(e[2] - e[1]) / e[2] < 0.005


def test_narrow_terminal_window_inside_one_cell(short):
    trace, L = short
    sol = solve_dp(L["p_trac_w"][:120], L["p_ac_w"][:120], PLANT, SOC0, soc_step_pct=0.5, soc_tol_pct=0.02, n_sub=32,
                   soc_range_pct=(50, 70))
    out = sol.rollout()
    assert abs(out["soc_pct"][-1] - 60.0) <= 0.02 + 1e-9
    with pytest.raises(ValueError, match="soc_tol_pct"):
        solve_dp(L["p_trac_w"][:120], L["p_ac_w"][:120], PLANT, SOC0, soc_step_pct=0.5, soc_tol_pct=0.02, n_sub=4)


def test_infeasible_demand_names_second_and_limit(short):
    _, L = short
    p = L["p_trac_w"].copy()
    p[37] = 130e3
    with pytest.raises(InfeasibleDemandError, match=r"t = 37 s.*engine max"):
        solve_dp(p, L["p_ac_w"], PLANT, SOC0, soc_step_pct=0.5)


def test_unreachable_terminal_soc(short):
    _, L = short
    with pytest.raises(TerminalInfeasibleError, match="terminal SOC window"):
        solve_dp(L["p_trac_w"][:60], L["p_ac_w"][:60], PLANT, SOC0, soc_step_pct=0.5, soc_final_pct=90.0)


def test_bad_arguments(short):
    _, L = short
    with pytest.raises(ValueError, match="terminal"):
        solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, terminal="free")
    with pytest.raises(ValueError, match="soc0_pct"):
        solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, 99.0)
    bad = L["p_ac_w"].copy()
    bad[3] = np.nan
    with pytest.raises(ValueError, match="step 3"):
        solve_dp(L["p_trac_w"], bad, PLANT, SOC0)
