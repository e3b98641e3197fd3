"""cvxpy: the QP from OSQP's matrices, the piloting QP on three solvers, the convex power split."""

import numpy as np
import osqp
import pytest
import scipy.sparse as sp

from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.params import ParameterError
from hevptm.formulations.scenario import load_scenario
from hevptm.solvers import convex
from hevptm.control.baseline import ConstantSetpointAC, ScheduleController
from hevptm.solvers.dp import solve_dp
from hevptm.control.hmpc import PilotingQP
from hevptm.sim.replay import baseline_loads
from hevptm.sim.simulate import simulate

SC = load_scenario()
PLANT, MP = SC.plant, SC.controllers.ac_mpc


def test_cvxpy_qp_equals_osqp_on_the_same_matrices():
    rng = np.random.default_rng(0)
    n, m = 12, 9
    M = rng.normal(size=(n, n))
    P = sp.csc_matrix(M @ M.T + 0.1 * np.eye(n))
    q = rng.normal(size=n)
    A = sp.csc_matrix(rng.normal(size=(m, n)))
    l, u = -rng.uniform(0.1, 1, m), rng.uniform(0.1, 1, m)
    l[:2] = u[:2] = 0.3  # equality rows
    u[5] = np.inf
    solver = osqp.OSQP()
    solver.setup(P=sp.triu(P).tocsc(), q=q, A=A, l=l, u=u, verbose=False, eps_abs=1e-9, eps_rel=1e-9, polishing=True)
    ref = solver.solve(raise_error=False)
    for name in ("OSQP", "CLARABEL"):
        r = convex.solve_qp_cvxpy(sp.triu(P), q, A, l, u, solver=name)
        assert r.ok and r.objective == pytest.approx(ref.info.obj_val, rel=1e-6)
        np.testing.assert_allclose(r.z, ref.x, atol=1e-4)


def test_piloting_qp_same_data_same_answer_on_three_solvers():
    x0 = {"t_cab_c": 26.8, "t_int_c": 27.5, "t_shell_c": 32.0, "t_evap_c": 8.0}
    eta = np.full(MP.n_pilot, 1.1)
    t_ref = np.full(MP.n_pilot + 1, 26.3)
    out = {}
    for s in ("osqp", "cvxpy-osqp", "cvxpy-clarabel"):
        qp = PilotingQP(PLANT.cabin, MP, solver=s)
        data = qp.problem(x0, eta, 35.0, 800.0, t_ref)
        qp.reset_warm_start()
        r = qp.solve(x0, eta, 35.0, 800.0, t_ref)
        assert r.ok, r.status
        out[s] = (data, r)
    d0 = out["osqp"][0]
    for s, (d, r) in out.items():
        assert (d.P != d0.P).nnz == 0 and (d.A != d0.A).nnz == 0 and np.array_equal(d.q, d0.q)
        assert np.array_equal(d.l, d0.l) and np.array_equal(d.u, d0.u) and d.constant == d0.constant
        ref = out["osqp"][1].plan
        assert r.plan["objective_kj"] == pytest.approx(ref["objective_kj"], rel=1e-6)
        np.testing.assert_allclose(r.plan["u"], ref["u"], atol=1e-4)
    # the objective is the NLP cost approximated at the linearization point: z = 0 gives the constant
    assert d0.objective(np.zeros(d0.q.size)) == d0.constant > 0


def test_uninstalled_or_unknown_solver_is_a_clear_error():
    installed = convex.installed_cvxpy_solvers()
    if "ECOS" not in installed:
        with pytest.raises(convex.SolverNotInstalledError, match=r"solver = 'ecos'.*not installed.*CLARABEL"):
            convex.check_cvxpy_solver("ecos")
        with pytest.raises(convex.SolverNotInstalledError, match="qp solver"):
            PilotingQP(PLANT.cabin, MP, solver="cvxpy-ecos")
    with pytest.raises(ParameterError, match="qp solver = 'gurobi'"):
        PilotingQP(PLANT.cabin, MP, solver="gurobi")
    with pytest.raises(ParameterError, match="time_limit_s = 0"):
        PilotingQP(PLANT.cabin, MP, time_limit_s=0.0)


@pytest.fixture(scope="module")
def split_case():
    trace = stop_and_go_trace().iloc[:300].reset_index(drop=True)
    loads = baseline_loads(trace, SC)
    sol = solve_dp(loads["p_trac_w"], loads["p_ac_w"], PLANT, 60.0, soc_step_pct=0.05)
    dp = simulate(trace, ConstantSetpointAC.from_scenario(SC), sol.controller(), SC)
    return trace, loads, dp


def test_convex_split_with_dp_modes_is_at_least_as_good_as_dp_and_tight(split_case):
    trace, loads, dp = split_case
    on = dp.timeseries["p_eng_w"].to_numpy() > 0
    r = convex.solve_convex_split(loads["p_trac_w"], loads["p_ac_w"], on, PLANT, 60.0)
    assert r.status == "optimal" and r.info["mode_changes"] == 0 and np.array_equal(r.engine_on, on)
    # the DP's trajectory is feasible for the convex problem (same modes, Eq. 3 with equality)
    assert r.objective_j / 1e6 <= dp.summary["energy_equiv_mj"] * (1 + 1e-6)
    assert r.info["relaxation_slack_pct"] < 1e-5  # Eq. (3) holds with equality at the optimum
    res = simulate(trace, ConstantSetpointAC.from_scenario(SC), ScheduleController.of(r), SC)
    assert res.summary["energy_equiv_mj"] == pytest.approx(r.objective_j / 1e6, rel=1e-5)
    assert abs(res.summary["soc_end_pct"] - 60.0) <= 0.1 + 1e-6
    np.testing.assert_allclose(res.timeseries["soc_pct"], r.soc_model_pct[:-1], atol=1e-5)


def test_convex_split_with_rule_modes_is_worse_than_dp(split_case):
    trace, loads, dp = split_case
    rule_on = loads["result"].timeseries["p_eng_w"].to_numpy() > 0
    r = convex.solve_convex_split(loads["p_trac_w"], loads["p_ac_w"], rule_on, PLANT, 60.0)
    res = simulate(trace, ConstantSetpointAC.from_scenario(SC), ScheduleController.of(r), SC)
    assert res.summary["energy_equiv_mj"] > dp.summary["energy_equiv_mj"]
    # and better than the rule itself on the same on/off sequence (or equal)
    assert res.summary["energy_equiv_mj"] <= loads["result"].summary["energy_equiv_mj"] + 1e-9


def test_convex_split_bad_input(split_case):
    _, loads, _ = split_case
    n = len(loads["p_trac_w"])
    with pytest.raises(ParameterError, match="equal length"):
        convex.solve_convex_split(loads["p_trac_w"], loads["p_ac_w"], np.ones(n - 1, bool), PLANT, 60.0)
    with pytest.raises(ParameterError, match="terminal"):
        convex.solve_convex_split(loads["p_trac_w"], loads["p_ac_w"], np.ones(n, bool), PLANT, 60.0, terminal="x")
    with pytest.raises(ParameterError, match="time_limit_s"):
        convex.solve_convex_split(loads["p_trac_w"], loads["p_ac_w"], np.ones(n, bool), PLANT, 60.0, time_limit_s=0.0)
