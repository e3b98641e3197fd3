"""Stage III MILP / LP relaxation: bounds ordering, agreement with DP, replay, export builders."""

import argparse
import json

import numpy as np
import pandas as pd
import pyomo.environ as pyo
import pytest

from hevptm.formulations import powersplit_mip as psm
from hevptm.formulations import powertrain as pt
from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.control.baseline import ConstantSetpointAC, ScheduleController
from hevptm.solvers.dp import solve_dp
from hevptm.solvers.mip import solve_mip, solve_mip_rolling
from hevptm.sim.replay import baseline_loads
from hevptm.sim.simulate import InfeasibleDemandError, simulate
from hevptm.studies.powersplit import add_powersplit_arguments, run_powersplit

SC = load_scenario()
PLANT, SOC0 = SC.plant, SC.initial.soc_pct


@pytest.fixture(scope="module")
def case():
    trace = stop_and_go_trace(n_stops=2)
    L = baseline_loads(trace, SC)
    dp = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=0.05, soc_range_pct=(45, 75))
    dp_rep = simulate(trace, ConstantSetpointAC.from_scenario(SC), dp.controller(), SC)
    mip = solve_mip(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, time_limit_s=30)
    lp = solve_mip(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, relax=True, time_limit_s=30)
    return trace, L, dp, dp_rep, mip, lp


def test_relaxation_below_mip_and_bound_below_dp(case):
    trace, L, dp, dp_rep, mip, lp = case
    assert lp.incumbent_j <= mip.incumbent_j + 1e-6
    assert lp.incumbent_j <= mip.bound_j + 1e-6
    assert mip.bound_j <= mip.incumbent_j + 1e-6
    assert mip.gap <= 0.005 + 1e-9 or mip.termination == "maxTimeLimit"
    # the MILP is a relaxation of the DP's problem: its dual bound bounds the DP's replay from below
    assert mip.bound_j <= dp_rep.summary["energy_equiv_mj"] * 1e6
    assert (dp_rep.summary["energy_equiv_mj"] * 1e6 - mip.bound_j) / mip.bound_j < 0.02


def test_mip_replay_agrees_with_dp(case):
    trace, L, dp, dp_rep, mip, lp = case
    rep = simulate(trace, ConstantSetpointAC.from_scenario(SC), ScheduleController.of(mip), SC)
    e_mip, e_dp = rep.summary["energy_equiv_mj"], dp_rep.summary["energy_equiv_mj"]
    assert abs(e_mip - e_dp) / e_dp < 0.03
    assert e_mip < L["result"].summary["energy_equiv_mj"]
    # the SOC relaxation is nearly tight: model SOC vs exact Eq. (3) replay
    assert abs(rep.summary["soc_end_pct"] - mip.soc_model_pct[-1]) < 0.3


def test_bigm_relaxation_is_weaker(case):
    trace, L, dp, dp_rep, mip, lp = case
    lp_bigm = solve_mip(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, relax=True, fuel="bigm")
    assert lp_bigm.incumbent_j < lp.incumbent_j


def test_rolling_horizon_feasible(case):
    trace, L, dp, dp_rep, mip, lp = case
    r = solve_mip_rolling(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, window_s=120, overlap_s=40, time_limit_s=30)
    rep = simulate(trace, ConstantSetpointAC.from_scenario(SC), ScheduleController.of(r), SC)
    assert rep.summary["energy_equiv_mj"] < L["result"].summary["energy_equiv_mj"]
    assert r.incumbent_j == pytest.approx(rep.summary["energy_equiv_mj"] * 1e6, rel=1e-6)


def test_builders_and_latex():
    m = psm.build_powersplit_mip_model()
    r = psm.build_powersplit_relaxed_model()
    assert len(m.K) == 120 and m.u[5].domain.name == "Binary" and r.u[5].domain.name == "UnitInterval"
    assert "\\min" in psm.LATEX and "u_k" in psm.LATEX
    assert "[W]" in m.p_eng.doc and "[%]" in m.soc.doc


def test_infeasible_demand(case):
    trace, L, *_ = case
    p = L["p_trac_w"].copy()
    p[11] = 150e3
    with pytest.raises(InfeasibleDemandError, match="step 11"):
        solve_mip(p, L["p_ac_w"], PLANT, SOC0)
    with pytest.raises(ValueError, match="rel_gap"):
        solve_mip(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, rel_gap=2.0)


def test_study_compare_and_single(tmp_path):


    csv = tmp_path / "short.csv"
    stop_and_go_trace(n_stops=1).to_csv(csv, index=False)
    ap = add_powersplit_arguments(argparse.ArgumentParser())
    args = ap.parse_args(["--cycle", str(csv), "--compare", "--mip-time-limit", "20", "--soc-step", "0.1"])
    s = run_powersplit(args, tmp_path / "cmp")
    tab = pd.read_csv(tmp_path / "cmp" / "comparison.csv")
    assert list(tab["method"]) == ["rule", "dp", "mip", "relaxed"]
    assert tab.set_index("method").loc["mip", "status"].startswith(("optimal (gap", "time_limit ("))
    assert (tmp_path / "cmp" / "comparison.md").exists() and (tmp_path / "cmp" / "comparison.png").exists()
    row = tab.set_index("method")
    assert row.loc["dp", "saving_vs_rule_pct"] > 0 and bool(row.loc["dp", "terminal_ok"])
    assert row.loc["relaxed", "objective_mj"] <= row.loc["mip", "objective_mj"] + 1e-9
    args = ap.parse_args(["--cycle", str(csv), "--method", "mip", "--mip-time-limit", "20"])
    s = run_powersplit(args, tmp_path / "one")
    js = json.loads((tmp_path / "one" / "summary.json").read_text())
    for key in ("energy_equiv_mj", "fuel_g", "method", "solve_time_s", "objective", "bound_mj", "gap", "status",
                "time_limit_hit", "gap_reached", "nodes"):
        assert key in js
    assert js["status"].startswith("optimal (gap") == js["gap_reached"] and js["gap"] <= 0.005
    assert abs(js["soc_end_pct"] - js["soc_start_pct"]) <= 0.1   # the corrected schedule lands in the window
    ts = pd.read_csv(tmp_path / "one" / "timeseries.csv")
    assert "engine_on" in ts.columns and len(ts) == len(stop_and_go_trace(n_stops=1))


def test_one_gap_definition_nodes_and_corrected_replay_in_the_window(case):
    trace, L, dp, dp_rep, mip, lp = case
    # the gap is HiGHS's own mip_gap, and the outcome follows from it
    assert mip.info["highs_mip_gap"] is not None
    assert mip.gap == pytest.approx(mip.info["highs_mip_gap"], rel=1e-9, abs=1e-12)
    assert mip.gap_reached and mip.outcome().startswith("optimal (gap")
    assert mip.nodes is not None and mip.nodes >= 1          # the root node was solved
    # the exact correction keeps the MILP's modes and lands the exact replay inside the window
    c = mip.info["correction"]
    assert c["status"] == "ok" and c["mode_changes"] == 0
    assert np.array_equal(mip.p_eng_w > 0, mip.u > 0.5)
    rep = simulate(trace, ConstantSetpointAC.from_scenario(SC), ScheduleController.of(mip), SC)
    assert abs(rep.summary["soc_end_pct"] - 60.0) <= 0.1 - 0.5e-3
    assert rep.summary["soc_end_pct"] == pytest.approx(c["soc_end_exact_after_pct"], abs=1e-9)
    # ... and does not cost more than the DP's schedule beyond its grid error
    assert rep.summary["energy_equiv_mj"] <= dp_rep.summary["energy_equiv_mj"] * (1 + 1e-4)
    # without the correction the MILP's own schedule is replayed
    raw = solve_mip(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, time_limit_s=30, correct=False)
    assert "correction" not in raw.info and np.allclose(raw.p_eng_w, raw.p_eng_milp_w)


def test_perspective_soc_cuts_tighten_the_relaxation(case):
    trace, L, dp, dp_rep, mip, lp = case
    plain = solve_mip(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, relax=True, soc_cuts="plain", time_limit_s=30)
    assert lp.incumbent_j > plain.incumbent_j
    # the hull formulation's relaxation is within 0.5 % of the MILP (Eq. 3 coupled only through SOC)
    assert (mip.incumbent_j - lp.incumbent_j) / mip.incumbent_j < 0.005
    with pytest.raises(ValueError, match="soc_cuts must be 'perspective' or 'plain'"):
        solve_mip(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_cuts="hull")


def test_warm_start_is_taken_by_highs(case):
    """HiGHS stops at the first incumbent that meets an objective target: with a target every
    point meets, that incumbent is the start point when HiGHS took it."""
    trace, L, *_ = case
    plant = PLANT
    start = L["result"].timeseries["p_eng_w"].to_numpy()   # the rule's schedule, far from optimal
    r = solve_mip(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, terminal="cost", warm_start_p_eng_w=start, correct=False,
                  solver_options={"objective_target": 1e12})
    assert r.info["warm_start"] == "used" and r.termination == "objectiveLimit"
    d = pt.split_limits(L["p_trac_w"], L["p_ac_w"], plant)
    soc = pt.soc_trajectory_pct(60.0, d["p_pt_off"] - start, L["p_ac_w"], plant.battery)
    fuel = np.where(start > 0, pt.engine_fuel_power_w(start, plant.engine), 0.0).sum()
    m = psm.build_powersplit_mip_model(L["p_trac_w"], L["p_ac_w"], plant, SOC0, terminal="cost")
    expected = fuel + m.phi_j_per_pct * (soc[-1] - 60.0)
    assert r.incumbent_j == pytest.approx(expected, rel=1e-7)
    assert np.allclose(r.p_eng_w, start, atol=1e-3)
    assert pyo.value(m.obj) is not None
