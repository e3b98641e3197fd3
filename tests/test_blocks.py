"""Composable stage blocks on one shared time set: the longitudinal, cabin and power-split blocks
agree with the plant, take numbers or components, and share one admissible power split."""

import numpy as np
import pandas as pd
import pyomo.environ as pyo
import pytest

import hevptm.solvers  # noqa: F401  (registers hevptm_ipopt)
from hevptm.formulations import cabin as cab
from hevptm.formulations import powertrain as pt
from hevptm.formulations.blocks import add_horizon
from hevptm.formulations.blocks.cabin import ComfortBand, add_cabin_block
from hevptm.formulations.blocks.longitudinal import (Arrival, DrivingTask, TaskInfeasibleError, add_longitudinal_block,
                                                     check_task, speed_trace)
from hevptm.formulations.blocks.powersplit import add_powersplit_block, export_loads
from hevptm.formulations.cycles import load_trace
from hevptm.formulations.params import ParameterError
from hevptm.formulations.scenario import load_scenario
from hevptm.formulations.vehicle import step_kinematics, trace_traction
from hevptm.control.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.solvers.dp import control_set
from hevptm.solvers.joint import solve_stage1
from hevptm.solvers.scaling import deactivate_scaling, scale_in_place, unscaled_value
from hevptm.sim.simulate import simulate

SC = load_scenario()
PLANT, AMB = SC.plant, SC.ambient
INPUTS = dict(x0=SC.initial.cabin, t_amb_c=AMB.t_amb_c, q_solar_w=AMB.q_solar_w)


def _window_task():
    v = load_trace("udds").iloc[:150]["v_mps"].to_numpy()
    x = np.concatenate([[0.0], np.cumsum(step_kinematics(v)[0])])
    # a green window at 300 m, open 8 s after the cycle passes there
    t_cross = float(np.interp(300.0, x, np.arange(x.size)))
    return DrivingTask.from_trace(v, arrivals=(Arrival(300.0, t_cross + 8.0, t_cross + 20.0, "W1"),)), t_cross


def test_stage1_on_the_block_meets_the_task_and_the_plant_agrees():
    task, t_cross = _window_task()
    out = solve_stage1(task, PLANT)
    v = out.policy["v_mps"]
    assert v.shape == (task.duration_s,) and v.min() >= -1e-9 and v.max() <= task.v_max_mps + 1e-6
    # the simulator scores exactly the model's distance (same kinematics convention)
    trace = pd.DataFrame({"t_s": np.arange(v.size, dtype=float), "v_mps": v})
    s = simulate(trace, ConstantSetpointAC.from_scenario(SC), RuleBasedSplit.from_scenario(SC), SC).summary
    assert s["distance_m"] == pytest.approx(task.distance_m, rel=1e-6)
    # the stop bar is crossed inside its window, not before it opens
    x = np.concatenate([[0.0], np.cumsum(step_kinematics(v)[0])])
    t_pass = float(np.interp(300.0, x, np.arange(x.size)))
    assert task.arrivals[0].t_open_s - 1.0 <= t_pass <= task.arrivals[0].t_close_s + 1.0
    assert t_pass > t_cross + 5.0
    _, a = step_kinematics(v)
    assert a.max() <= task.a_max_mps2 + 1e-6 and a.min() >= -task.b_max_mps2 - 1e-6
    assert np.max(np.abs(np.diff(a[:-1]))) <= task.j_max_mps3 + 1e-5


def test_longitudinal_block_traction_is_the_plants():
    v = load_trace("udds").iloc[20:80]["v_mps"].to_numpy()
    task = DrivingTask.from_trace(v)
    m = pyo.ConcreteModel()
    h = add_horizon(m, task.duration_s)
    m.speed = pyo.Block()
    add_longitudinal_block(m.speed, h, PLANT, task, v_fixed_mps=v, smooth_w=1.0)
    ref = trace_traction(v, PLANT.vehicle, PLANT.motor)
    model = np.array([pyo.value(m.speed.p_dem_w[k]) for k in m.steps])
    np.testing.assert_allclose(model, ref["p_trac_w"] + ref["p_brake_w"], atol=1.0)   # smooth switch of 1 W
    assert np.allclose(speed_trace(m.speed), v)


@pytest.mark.parametrize("task, match", [
    (DrivingTask(60, 2000.0, 0.0, 0.0, 20.0), "cannot be driven in 60 s"),
    (DrivingTask(60, 500.0, 5.0, 0.0, 20.0, arrivals=(Arrival(400.0, 0.0, 10.0, "I1"),)),
     "green window I1: the stop bar at 400.0 m cannot be reached by the window's close at 10 s"),
    (DrivingTask(60, 500.0, 5.0, 0.0, 20.0, arrivals=(Arrival(100.0, 58.0, 59.0, "I2"),)),
     "green window I2: opening at 58 s leaves 2 s for the remaining 400.0 m"),
])
def test_infeasible_task_names_the_constraint(task, match):
    with pytest.raises(TaskInfeasibleError, match=match):
        check_task(task)


def test_cabin_block_takes_numbers_or_components_and_follows_the_plant():
    c = PLANT.cabin
    n = 30
    m = pyo.ConcreteModel()
    h = add_horizon(m, n)
    m.v = pyo.Var(h.steps, initialize=12.0)                       # a "speed variable" of a larger model
    m.cabin = pyo.Block()
    w, sp = np.linspace(0.08, 0.14, n), np.linspace(9.0, 4.0, n)
    add_cabin_block(m.cabin, h, c, **INPUTS, eta={k: cab.eta_ac(m.v[k], c) for k in h.steps},
                    inputs={"w_bl_kgps": w, "t_evap_sp_c": sp})
    x = SC.initial.cabin
    xs = [x["t_cab_c"], x["t_int_c"], x["t_shell_c"], x["t_evap_c"]]
    for k in range(n):
        p_ac = cab.ac_power_w(w[k], xs[0], AMB.t_amb_c, xs[3], 12.0, c)
        # the model's expressions at the plant's states reproduce the plant's A/C power
        for name, val in zip(("t_cab", "t_int", "t_shell", "t_evap"), xs):
            getattr(m.cabin, name)[k].set_value(val)
        assert pyo.value(m.cabin.p_ac_w[k]) == pytest.approx(p_ac, rel=1e-12)
        xs = list(cab.cabin_step(*xs, w[k], AMB.t_amb_c, AMB.q_solar_w, c)) + [cab.evap_step_c(xs[3], sp[k], c)]
    with pytest.raises(ParameterError, match="T_UL = 21 °C is below T_LL = 22 °C"):
        add_cabin_block(pyo.Block(concrete=True), h, c, **INPUTS, comfort=ComfortBand(22.0, 21.0))


def test_one_admissible_split_everywhere():
    L = export_loads(SC)
    d = pt.split_limits(L["p_trac_w"], L["p_ac_w"], PLANT)
    # the MILP block's engine range and M/G bounds
    m = pyo.ConcreteModel()
    h = add_horizon(m, len(L["p_trac_w"]))
    add_powersplit_block(m, h, PLANT, L["p_trac_w"], L["p_ac_w"], soc0_pct=60.0)
    for k in m.steps:
        assert m.p_mg[k].bounds == pytest.approx((d["mg_lo"][k], d["mg_hi"][k]))
        if d["on_ok"][k]:
            assert m.p_eng[k].ub == pytest.approx(d["on_hi"][k])
    # the DP's controls lie in the same set
    c = control_set(L["p_trac_w"], L["p_ac_w"], PLANT, 11)
    on = c["valid"][:, 1:]
    pe = c["p_eng_w"][:, 1:]
    assert np.all((pe >= d["on_lo"][:, None] - 1e-6)[on]) and np.all((pe <= d["on_hi"][:, None] + 1e-6)[on])
    np.testing.assert_allclose(c["p_mg_w"][c["valid"][:, 0], 0], d["p_pt_off"][c["valid"][:, 0]])
    # expression loads: the battery limit is the same affine limit as mg_power_limits_w
    lower, upper = pt.mg_power_limits_w(1500.0, PLANT.motor, PLANT.battery)
    lo, hi = pt.mg_power_bounds_w(1500.0, PLANT.motor, PLANT.battery)
    assert (lo, hi) == (max(lower), min(upper))


def test_nonlinear_split_block_with_expression_loads_solves():
    # loads as Pyomo components (here fixed variables standing for another block's expressions)
    L = export_loads(SC)
    n = 60
    m = pyo.ConcreteModel()
    h = add_horizon(m, n)
    m.trac = pyo.Var(h.steps, initialize=lambda mm, k: float(L["p_trac_w"][k]))
    m.ac = pyo.Var(h.steps, initialize=lambda mm, k: float(L["p_ac_w"][k]))
    for k in h.steps:
        m.trac[k].fix()
        m.ac[k].fix()
    m.split = pyo.Block()
    add_powersplit_block(m.split, h, PLANT, m.trac, m.ac, soc0_pct=60.0, formulation="nonlinear", engine_mode="relaxed")
    assert hasattr(m.split, "eq3_domain") and hasattr(m.split, "mg_bat")
    m.obj = pyo.Objective(expr=m.split.obj_j)
    m.scaling_factor = pyo.Suffix(direction=pyo.Suffix.EXPORT)
    m.scaling_factor[m.obj] = 1e-3
    scale_in_place(m)
    res = pyo.SolverFactory("hevptm_ipopt").solve(m, options={"print_level": 0})
    assert res.solver.termination_condition == pyo.TerminationCondition.optimal
    assert abs(pyo.value(m.split.soc[n]) - 60.0) <= 0.1 + 1e-6
    with pytest.raises(ParameterError, match="needs numeric loads"):
        add_powersplit_block(pyo.Block(concrete=True), h, PLANT, m.trac, m.ac, soc0_pct=60.0)


def test_scaling_keeps_named_expressions_shared_and_values_in_si():
    m = pyo.ConcreteModel()
    m.p = pyo.Var(bounds=(0, 5e4), initialize=1e4)
    m.e = pyo.Expression(expr=m.p * 2.0)
    m.c1 = pyo.Constraint(expr=m.e >= 2e3)
    m.c2 = pyo.Constraint(expr=m.e <= 8e4)
    m.o = pyo.Objective(expr=m.e)
    m.scaling_factor = pyo.Suffix(direction=pyo.Suffix.EXPORT)
    m.scaling_factor[m.p] = 1e-3
    m.scaling_factor[m.o] = 1e-3
    scale_in_place(m)
    assert m.p.ub == pytest.approx(50.0) and m.p.value == pytest.approx(10.0)
    # the constraints still refer to the (rewritten) named expression: x = 2 p in SI = 2 (p'/1e-3)
    assert pyo.value(m.c1.body) == pytest.approx(2e4)
    saved = m.e.expr
    m.e.set_value(0.0 * m.p)
    assert pyo.value(m.c1.body) == 0.0 and pyo.value(m.c2.body) == 0.0   # shared, not copied
    m.e.set_value(saved)
    res = pyo.SolverFactory("hevptm_ipopt").solve(m, options={"print_level": 0})
    assert res.solver.termination_condition == pyo.TerminationCondition.optimal
    assert unscaled_value(m, m.p) == pytest.approx(1e3, rel=1e-6)
    deactivate_scaling(m)
