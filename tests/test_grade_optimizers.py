"""Road grade in the optimizers: the DP's and the MILP's loads, the longitudinal block, the joint
model and the replay of a policy read the trace's grade through the one road-load function."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pyomo.environ as pyo
import pytest

from hevptm.control.baseline import ConstantSetpointAC, ScheduleController
from hevptm.formulations.blocks import add_horizon
from hevptm.formulations.blocks.joint import JointScenario, build_joint_model
from hevptm.formulations.blocks.longitudinal import DrivingTask, add_longitudinal_block
from hevptm.formulations.cycles import grade_along, load_trace, stop_and_go_trace, trace_grade_rad, validate_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.formulations.vehicle import step_kinematics, trace_loads, trace_traction
from hevptm.sim.replay import baseline_loads, repair_and_replay
from hevptm.sim.simulate import simulate
from hevptm.solvers.dp import solve_dp
from hevptm.solvers.mip import solve_mip

SC = load_scenario()
PLANT, SOC0 = SC.plant, SC.initial.soc_pct
MG = PLANT.vehicle.mass_kg * PLANT.vehicle.gravity_mps2


def _hills(trace: pd.DataFrame, climb_m: float = 6.0, amp_m: float = 5.0, wave_m: float = 700.0) -> pd.DataFrame:
    """``trace`` with an elevation over distance: a wave (back to its start level at the end) plus a
    net climb of ``climb_m``."""
    v = trace["v_mps"].to_numpy()
    s_m = np.concatenate([[0.0], np.cumsum(step_kinematics(v)[0][:-1])])
    wave = np.sin(np.pi * s_m / s_m[-1] * max(1, round(2 * s_m[-1] / wave_m)))
    return trace.assign(z_m=amp_m * wave + climb_m * s_m / s_m[-1])


@pytest.fixture(scope="module")
def hilly():
    flat = stop_and_go_trace(n_stops=2)
    return flat, _hills(flat)


def test_loads_on_a_grade_are_the_simulators(hilly):
    flat, hill = hilly
    L = baseline_loads(hill, SC)
    # the simulator's regen-limited demand before brake blending, on the trace's grade
    tr = validate_trace(hill)
    ref = trace_traction(tr["v_mps"].to_numpy(), PLANT.vehicle, PLANT.motor, grade_rad=trace_grade_rad(tr))
    np.testing.assert_array_equal(L["p_trac_w"], ref["p_trac_w"])
    assert np.abs(L["p_trac_w"] - baseline_loads(flat, SC)["p_trac_w"]).max() > 1e3
    # the loads' grade work is the climb
    d_wheel = trace_loads(hill, PLANT)["p_wheel_w"].sum() - trace_loads(flat, PLANT)["p_wheel_w"].sum()
    assert d_wheel == pytest.approx(MG * 6.0, rel=1e-9)


def test_flat_trace_gives_todays_loads_and_dp_exactly(hilly):
    flat, _ = hilly
    L0 = baseline_loads(flat, SC)
    for same in (flat.assign(grade_pct=0.0), flat.assign(z_m=12.0)):
        L1 = baseline_loads(same, SC)
        np.testing.assert_array_equal(L1["p_trac_w"], L0["p_trac_w"])
        np.testing.assert_array_equal(L1["p_ac_w"], L0["p_ac_w"])
    a = solve_dp(L0["p_trac_w"], L0["p_ac_w"], PLANT, SOC0, soc_step_pct=0.1)
    b = solve_dp(baseline_loads(flat.assign(grade_pct=0.0), SC)["p_trac_w"], L0["p_ac_w"], PLANT, SOC0, soc_step_pct=0.1)
    assert a.objective_j == b.objective_j


def test_dp_on_a_hilly_trace_agrees_with_the_plant_and_pays_the_climb(hilly):
    flat, hill = hilly
    ac = ConstantSetpointAC.from_scenario(SC)
    out = {}
    for name, tr in (("flat", flat), ("hill", hill)):
        L = baseline_loads(tr, SC)
        sol = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=0.1, soc_tol_pct=0.1)
        ctl = sol.controller()
        res = simulate(tr, ac, ctl, SC)
        out[name] = (sol, ctl, res, L)
    sol, ctl, res, L = out["hill"]
    # the DP saw the plant's loads on the hills: no mismatch, its value is the replay's energy
    assert ctl.load_mismatch_w < 1e-6 and not ctl.infeasible_steps
    assert res.summary["energy_equiv_mj"] * 1e6 == pytest.approx(sol.objective_j, rel=2e-3)
    assert res.summary["energy_equiv_mj"] < L["result"].summary["energy_equiv_mj"]
    # the climb costs more fuel energy than its potential energy, and not more than at 20 % efficiency
    extra_j = sol.objective_j - out["flat"][0].objective_j
    assert MG * 6.0 < extra_j < MG * 6.0 / 0.2
    # a DP that ignores the hills sees other loads than the plant
    flat_ctl = out["flat"][0].controller()
    simulate(hill, ac, flat_ctl, SC, soc_window="flag")
    assert flat_ctl.load_mismatch_w > 1e3


def test_mip_on_a_hilly_trace_replays_like_its_model(hilly):
    _, hill = hilly
    L = baseline_loads(hill, SC)
    mip = solve_mip(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, time_limit_s=30)
    rep = simulate(hill, ConstantSetpointAC.from_scenario(SC), ScheduleController.of(mip), SC)
    assert abs(rep.summary["soc_end_pct"] - mip.soc_model_pct[-1]) < 0.3
    dp = solve_dp(L["p_trac_w"], L["p_ac_w"], PLANT, SOC0, soc_step_pct=0.05, soc_range_pct=(45, 75))
    dp_rep = simulate(hill, ConstantSetpointAC.from_scenario(SC), dp.controller(), SC)
    assert mip.bound_j <= dp_rep.summary["energy_equiv_mj"] * 1e6
    assert abs(rep.summary["energy_equiv_mj"] / dp_rep.summary["energy_equiv_mj"] - 1.0) < 0.03


def _block(task, v):
    m = pyo.ConcreteModel()
    h = add_horizon(m, task.duration_s)
    m.speed = pyo.Block()
    add_longitudinal_block(m.speed, h, PLANT, task, v_fixed_mps=v, smooth_w=1.0)
    return m


def test_longitudinal_block_on_a_grade_is_the_plants():
    tr = validate_trace(_hills(load_trace("udds").iloc[20:120].reset_index(drop=True), climb_m=4.0, wave_m=300.0))
    v = tr["v_mps"].to_numpy()
    task = DrivingTask.from_trace(v, grade_pct=tr["grade_pct"].to_numpy())
    m = _block(task, v)
    ref = trace_loads(tr, PLANT)
    wheel = np.array([pyo.value(m.speed.p_wheel_w[k]) for k in m.steps])
    np.testing.assert_allclose(wheel, ref["p_wheel_w"], rtol=1e-12, atol=1e-6)
    model = np.array([pyo.value(m.speed.p_dem_w[k]) for k in m.steps])
    np.testing.assert_allclose(model, ref["p_trac_w"] + ref["p_brake_w"], atol=1.0)   # smooth switch of 1 W
    # flat: a zero grade builds the same numbers as no grade
    flat0 = _block(DrivingTask.from_trace(v), v)
    flat1 = _block(DrivingTask.from_trace(v, grade_pct=np.zeros(v.size)), v)
    a = [pyo.value(flat0.speed.p_wheel_w[k]) for k in flat0.steps]
    assert a == [pyo.value(flat1.speed.p_wheel_w[k]) for k in flat1.steps]
    assert np.abs(np.array(a) - wheel).max() > 1e3


def test_joint_model_road_load_is_the_simulators_on_a_grade():
    n = 60
    tr = validate_trace(_hills(load_trace("udds").iloc[:n], climb_m=3.0, wave_m=250.0))
    v = tr["v_mps"].to_numpy()
    task = DrivingTask.from_trace(v, grade_pct=tr["grade_pct"].to_numpy())
    x0 = dict(SC.initial.cabin, t_cab_c=26.5, t_evap_c=8.0)
    sc = JointScenario(task, tuple([SC.comfort.t_ul_c] * (n + 1)), SC.comfort.t_ll_c, x0, SC.ambient.t_amb_c,
                       SC.ambient.q_solar_w, SOC0)
    m = build_joint_model(sc, PLANT, warm={"v_mps": v})
    sim = simulate(tr, ConstantSetpointAC.from_scenario(SC), ScheduleController(np.zeros(n)), SC, soc_window="flag")
    wheel = np.array([pyo.value(m.speed.p_wheel_w[k]) for k in m.steps])
    np.testing.assert_allclose(wheel, sim.timeseries["p_wheel_w"].to_numpy(), rtol=1e-9, atol=1e-6)
    assert abs(wheel.sum() - trace_loads(tr.drop(columns="grade_pct"), PLANT)["p_wheel_w"].sum()) > 1e4


def test_grade_follows_the_road_not_the_clock():
    ref = validate_trace(_hills(load_trace("udds").iloc[:300].reset_index(drop=True), climb_m=5.0))
    v = ref["v_mps"].to_numpy()
    same = grade_along(ref, v)
    np.testing.assert_allclose(same["grade_pct"], ref["grade_pct"], atol=1e-9)
    # another speed over the same distance meets the same hills: the grade work is the road's climb
    slow = np.clip(0.8 * v + 0.2 * v.mean(), 0.0, None)
    slow *= step_kinematics(v)[0].sum() / step_kinematics(slow)[0].sum()
    other = grade_along(ref, slow)
    d_wheel = trace_loads(other, PLANT)["p_wheel_w"].sum() - trace_loads(other.drop(columns="grade_pct"), PLANT)[
        "p_wheel_w"].sum()
    assert d_wheel == pytest.approx(MG * 5.0, rel=1e-6)
    assert not np.allclose(other["grade_pct"], ref["grade_pct"], atol=0.1)
    assert "grade_pct" not in grade_along(ref.drop(columns="grade_pct"), slow).columns


def test_repair_and_replay_scores_a_policy_on_the_road():
    ref = validate_trace(_hills(load_trace("udds").iloc[:200].reset_index(drop=True), climb_m=4.0))
    v = ref["v_mps"].to_numpy()
    n = v.size
    w = np.full(n, SC.plant.cabin.w_bl_max_kgps * 0.5)
    sp = np.full(n, 8.0)
    hill, _ = repair_and_replay(v, w, sp, SC, road=ref)
    flat, _ = repair_and_replay(v, w, sp, SC)
    d_wheel = hill.timeseries["p_wheel_w"].sum() - flat.timeseries["p_wheel_w"].sum()
    assert d_wheel == pytest.approx(MG * 4.0, rel=1e-9)
    assert hill.summary["energy_equiv_mj"] > flat.summary["energy_equiv_mj"]
