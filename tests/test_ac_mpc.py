"""Tests of the two-layer A/C MPC: models (Eqs. 5-6), closed loop, fallback, study outputs."""

import json

import numpy as np
import pandas as pd
import pyomo.environ as pyo
import pytest
from pyomo.opt import TerminationCondition

import hevptm.solvers  # noqa: F401  (registers the IPOPT plugins)
from hevptm.formulations import ac_mpc as am
from hevptm.formulations import cabin as cab
from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.params import ParameterError
from hevptm.formulations.scenario import load_scenario
from hevptm.control.baseline import RuleBasedSplit
from hevptm.control.hmpc import HMPCController, PilotingNLP, PilotingQP, SchedulingNLP, check_mpc_comfort
from hevptm.sim.simulate import simulate
from hevptm.studies.cabin import run_cabin, run_controller

SC = load_scenario().updated(h_long_s=60.0, h_short_s=15.0)  # short horizons: fast tests
PLANT, CAB, MP, COMFORT, AMB = SC.plant, SC.plant.cabin, SC.controllers.ac_mpc, SC.comfort, SC.ambient
INPUTS = dict(t_amb_c=AMB.t_amb_c, q_solar_w=AMB.q_solar_w)


@pytest.fixture(scope="module")
def trace():
    return stop_and_go_trace(n_stops=2, cruise_mps=15.0, stop_s=25, cruise_s=40)  # 201 s


@pytest.fixture(scope="module")
def runs(trace):
    base_ts, base = run_controller(trace, "constant", SC)
    ts, s = run_controller(trace, "hmpc", SC, piloting="nlp")
    return base_ts, base, ts, s


def _solve(m):
    return pyo.SolverFactory("hevptm_ipopt").solve(m, options={"print_level": 0})


# --- parameters ---------------------------------------------------------------------------


def test_params_loaded_and_validated():
    sc = load_scenario()
    mp, comfort = sc.controllers.ac_mpc, sc.comfort
    assert comfort.t_ll_c == 22.0 and mp.eps_max_c == 3.0 and mp.h_long_s == 180.0 and mp.h_short_s == 30.0
    assert comfort.t_ul_c == pytest.approx(comfort.t_sp_c + 1.0)
    assert mp.n_sched == 36 and mp.n_pilot == 30
    with pytest.raises(ParameterError, match="h_long_s"):
        mp.replace(h_long_s=62.0)  # not a multiple of the 5-s model step
    with pytest.raises(ParameterError, match=r"ac_mpc.eps_max_c = -1.*\[0.0, 10.0\]"):
        mp.replace(eps_max_c=-1.0)


# --- scheduling model (Eq. 5) -------------------------------------------------------------


def test_scheduling_model_uses_plant_physics_and_shapes_eps():
    n, dt = 12, 5.0
    v = np.r_[np.zeros(30), np.full(31, 20.0)]  # 30 s stop, then 20 m/s
    eta = am.block_means(cab.eta_ac(am.eta_preview(v), CAB), 0, n, 5)
    x0 = {"t_cab_c": 26.5, "t_int_c": 28.0, "t_shell_c": 33.0, "t_evap_c": 8.0}
    m = am.build_scheduling_model(CAB, MP, COMFORT, x0=x0, **INPUTS, n_steps=n, dt_s=dt, eta=eta)
    res = _solve(m)
    assert res.solver.termination_condition == TerminationCondition.optimal
    # the model's trajectory is the plant functions' rollout of its own inputs
    x = [x0[k] for k in ("t_cab_c", "t_int_c", "t_shell_c", "t_evap_c")]
    for i in range(n):
        w, sp = m.w_bl[i].value, m.t_evap_sp[i].value
        assert CAB.w_bl_min_kgps - 1e-7 <= w <= CAB.w_bl_max_kgps + 1e-7
        assert CAB.t_evap_sp_min_c - 1e-7 <= sp <= CAB.t_evap_sp_max_c + 1e-7
        tc, ti, ts = cab.cabin_step(x[0], x[1], x[2], x[3], w, AMB.t_amb_c, AMB.q_solar_w, CAB, dt_s=dt)
        x = [tc, ti, ts, cab.evap_step_c(x[3], sp, CAB, dt_s=dt)]
        assert m.t_cab[i + 1].value == pytest.approx(x[0], abs=1e-5)
        assert m.t_evap[i + 1].value == pytest.approx(x[3], abs=1e-5)
    eps = np.array([m.eps[i].value for i in m.K])
    t_cab = np.array([m.t_cab[i].value for i in m.K])
    assert np.all(t_cab <= COMFORT.t_ul_c - eps + 1e-5)  # comfort bound holds (no violation needed)
    assert eps[:5].max() < 0.05  # standstill (eta = 1): the bound rises to T_UL
    assert eps[7:11].mean() > 0.3  # driving fast (eta > 1): the bound falls
    assert eta[-1] > 1.2


def test_persistent_resolve_sees_new_initial_state():
    s = SchedulingNLP(CAB, MP, COMFORT)
    x0 = {"t_cab_c": 26.0, "t_int_c": 27.0, "t_shell_c": 32.0, "t_evap_c": 8.0}
    eta = np.full(MP.n_sched, 1.2)
    t_ul = np.full(MP.n_sched + 1, COMFORT.t_ul_c)
    r1 = s.solve(x0, eta, 35.0, 800.0, t_ul)
    r2 = s.solve(dict(x0, t_cab_c=26.8), eta, 35.0, 800.0, t_ul)
    assert r1.ok and r2.ok
    assert r1.plan["t_cab_c"][0] == pytest.approx(26.0) and r2.plan["t_cab_c"][0] == pytest.approx(26.8)
    # a fresh (non-persistent) solve of the same data gives the same plan
    m = am.build_scheduling_model(CAB, MP, COMFORT, x0=dict(x0, t_cab_c=26.8), t_amb_c=35.0, q_solar_w=800.0, eta=eta)
    assert _solve(m).solver.termination_condition == TerminationCondition.optimal
    assert np.allclose([m.t_cab[i].value for i in m.K], r2.plan["t_cab_c"], atol=2e-3)


# --- piloting model (Eq. 6) and its QP ----------------------------------------------------


def test_piloting_nlp_and_qp_track_reference():
    x0 = {"t_cab_c": 26.8, "t_int_c": 27.5, "t_shell_c": 32.0, "t_evap_c": 8.0}
    eta = np.full(MP.n_pilot, 1.1)
    t_ref = np.full(MP.n_pilot + 1, 26.3)
    nlp = PilotingNLP(CAB, MP).solve(x0, eta, 35.0, 800.0, t_ref)
    assert nlp.ok
    assert abs(nlp.plan["t_cab_c"][-1] - 26.3) < 0.15
    qp = PilotingQP(CAB, MP)
    for _ in range(8):  # real-time iterations about the shifted plan from the same state
        res = qp.solve(x0, eta, 35.0, 800.0, t_ref)
        assert res.ok, res.status
    assert abs(res.plan["t_cab_c"][-1] - 26.3) < 0.2
    # the QP's first move cools (more blower or colder evaporator than the minimum-cooling input)
    u = res.plan["u"][0]
    assert u[0] > CAB.w_bl_min_kgps + 1e-3 or u[1] < CAB.t_evap_sp_max_c - 1e-3


def test_export_builders_and_latex():
    for build, latex in ((am.build_ac_scheduling_model, am.LATEX_SCHEDULING),
                         (am.build_ac_piloting_model, am.LATEX_PILOTING)):
        m = build()
        assert isinstance(m, pyo.ConcreteModel)
        assert len(list(m.component_data_objects(pyo.Objective, active=True))) == 1
        assert "[°C]" in m.t_cab.doc and "kg/s" in m.w_bl.doc
        assert r"\begin{aligned}" in latex and r"\mathcal{K}" in latex and m.latex is latex
        assert _solve(m).solver.termination_condition == TerminationCondition.optimal


# --- closed loop ----------------------------------------------------------------------------


def test_closed_loop_saves_ac_energy_and_keeps_comfort(runs):
    base_ts, base, ts, s = runs
    assert s["failed_solves"] == 0
    assert s["ac_energy_mj"] < 0.97 * base["ac_energy_mj"]
    assert s["max_excursion_after_cooldown_c"] <= 0.2
    assert abs(s["mean_cabin_after_cooldown_c"] - base["mean_cabin_after_cooldown_c"]) <= 0.7
    # the scheduled bound is higher while stopped than while cruising (after cool-down)
    after = ts[ts["t_s"] >= s["cooldown_end_s"]]
    assert after.loc[after.v_mps < 0.1, "t_cab_ref_c"].mean() > after.loc[after.v_mps > 14, "t_cab_ref_c"].mean() + 0.2
    # during cool-down the cabin follows the descending upper bound, the baseline cools faster
    cd = ts[ts["t_s"] < s["cooldown_end_s"]]
    cdb = base_ts[base_ts["t_s"] < s["cooldown_end_s"]]
    assert np.sqrt(np.mean((cd.t_cab_c - cd.t_ul_c) ** 2)) < 0.5 * np.sqrt(np.mean((cdb.t_cab_c - cdb.t_ul_c) ** 2))
    # the simulator applied exactly the controller's commands within the actuator limits
    assert ts.w_bl_kgps.between(CAB.w_bl_min_kgps, CAB.w_bl_max_kgps).all()
    assert ts.t_evap_sp_c.between(CAB.t_evap_sp_min_c, CAB.t_evap_sp_max_c).all()


def test_closed_loop_qp_piloting_and_sched_period(trace):
    ts, s = run_controller(trace, "hmpc", SC, piloting="qp", sched_period=5)
    assert s["failed_solves"] == 0
    assert ts["mpc_sched_solve_s"].notna().sum() == int(np.ceil(len(trace) / 5))
    assert s["max_excursion_after_cooldown_c"] <= 0.2


def test_injected_failures_fall_back_and_recover(trace):
    def fault(k, layer):
        return 80 <= k < 95 or (layer == "scheduling" and k in (120, 121))

    ctrl = HMPCController.from_scenario(trace, SC, piloting="nlp", fault_injector=fault)
    res = simulate(trace, ctrl, RuleBasedSplit.from_scenario(SC), SC)
    log = ctrl.log_frame()
    assert len(res.timeseries) == len(trace) == len(log)  # the loop completed
    assert list(log["mode"].iloc[80:82]) == ["shifted", "shifted"]  # previous plan shifted
    assert (log["mode"].iloc[82:95] == "baseline").all()  # three in a row -> baseline controller
    assert log["mode"].iloc[95] == "mpc"  # back as soon as the solves succeed
    assert list(log["mode"].iloc[120:122]) == ["shifted", "shifted"] and log["mode"].iloc[122] == "mpc"
    assert (~log["pilot_ok"]).sum() == 15 and (~log["sched_ok"]).sum() == 17
    ts = res.timeseries
    window = ts.iloc[80:140]
    assert window.t_cab_c.max() <= COMFORT.t_ul_c + 0.2 and window.t_cab_c.min() >= COMFORT.t_ll_c


def test_genuine_solver_failure_is_caught(trace):
    ctrl = HMPCController.from_scenario(trace.iloc[:40], SC, piloting="nlp", ipopt_options={"max_iter": 1})
    res = simulate(trace.iloc[:40], ctrl, RuleBasedSplit.from_scenario(SC), SC)
    log = ctrl.log_frame()
    assert len(res.timeseries) == 40
    assert (~log["sched_ok"]).any()
    assert log["sched_status"].str.contains("Maximum_Iterations").any()
    assert (log["mode"] == "baseline").any()


def test_bad_inputs_rejected(trace):
    with pytest.raises(ParameterError, match="piloting"):
        HMPCController.from_scenario(trace, SC, piloting="lp")
    with pytest.raises(ParameterError, match="sched_period_s"):
        HMPCController.from_scenario(trace, SC, sched_period_s=0)
    with pytest.raises(ParameterError, match="speed preview"):
        HMPCController.from_scenario(np.array([1.0, -2.0]), SC)
    # the H-MPC's comfort band: T_UL from the set-point to 5 K above it
    with pytest.raises(ParameterError, match=r"comfort.t_ul_c = 25 °C is outside the allowed range \[26, 31\] °C"):
        HMPCController.from_scenario(trace, SC.updated(t_ul_c=25.0))
    check_mpc_comfort(SC.updated(t_ul_c=31.0).comfort)


def test_run_cabin_writes_outputs(tmp_path, trace):
    csv = tmp_path / "trace.csv"
    trace.iloc[:120].to_csv(csv, index=False)
    out = tmp_path / "out"
    s = run_cabin({"cycle": str(csv), "controller": "hmpc", "piloting": "qp", "h_long": 60.0, "h_short": 15.0}, out)
    for key in ("energy_equiv_mj", "fuel_g", "ac_energy_mj", "controller", "comfort_violation_c_s",
                "mean_cabin_after_cooldown_c", "solve_time_p50_s", "solve_time_max_s", "failed_solves",
                "ac_energy_saving_pct", "energy_saving_pct", "signatures"):
        assert key in s
    on_disk = json.loads((out / "summary.json").read_text())
    assert on_disk["controller"] == "hmpc" and on_disk["failed_solves"] == s["failed_solves"]
    ts = pd.read_csv(out / "timeseries.csv")
    for col in ("t_s", "soc_pct", "p_ac_w", "t_cab_c", "t_cab_ref_c", "t_evap_c", "t_evap_sp_c", "w_bl_kgps", "eps_c"):
        assert col in ts.columns
    assert len(ts) == 120
    assert (out / "cabin_fig9.png").stat().st_size > 10_000
