"""Tests of the IPOPT bridge (``SolverFactory("hevptm_ipopt")`` and its persistent variant)."""

import math

import pyomo.environ as pyo
import pytest
from pyomo.opt import SolverStatus, TerminationCondition

import hevptm.solvers  # noqa: F401  (registers the plugins)
from hevptm.solvers.ipopt_bridge import BACKENDS, IpoptModelError, PersistentIpopt

TC = TerminationCondition


def _solve(model, backend, **kwds):
    return pyo.SolverFactory("hevptm_ipopt", backend=backend).solve(model, **kwds)


# --- Hock & Schittkowski (1981) test problems: model, f*, x* --------------------------------


def hs006():
    m = pyo.ConcreteModel()
    m.x = pyo.Var([1, 2], initialize={1: -1.2, 2: 1.0})
    m.obj = pyo.Objective(expr=(1 - m.x[1]) ** 2)
    m.c = pyo.Constraint(expr=10 * (m.x[2] - m.x[1] ** 2) == 0)
    return m, 0.0, [1.0, 1.0]


def hs010():
    m = pyo.ConcreteModel()
    m.x = pyo.Var([1, 2], initialize={1: -10.0, 2: 10.0})
    m.obj = pyo.Objective(expr=m.x[1] - m.x[2])
    m.c = pyo.Constraint(expr=-3 * m.x[1] ** 2 + 2 * m.x[1] * m.x[2] - m.x[2] ** 2 + 1 >= 0)
    return m, -1.0, [0.0, 1.0]


def hs021():
    m = pyo.ConcreteModel()
    m.x = pyo.Var([1, 2], initialize=-1.0)
    m.x[1].setlb(2), m.x[1].setub(50), m.x[2].setlb(-50), m.x[2].setub(50)
    m.obj = pyo.Objective(expr=0.01 * m.x[1] ** 2 + m.x[2] ** 2 - 100)
    m.c = pyo.Constraint(expr=10 * m.x[1] - m.x[2] >= 10)
    return m, -99.96, [2.0, 0.0]


def hs028():
    m = pyo.ConcreteModel()
    m.x = pyo.Var([1, 2, 3], initialize={1: -4.0, 2: 1.0, 3: 1.0})
    m.obj = pyo.Objective(expr=(m.x[1] + m.x[2]) ** 2 + (m.x[2] + m.x[3]) ** 2)
    m.c = pyo.Constraint(expr=m.x[1] + 2 * m.x[2] + 3 * m.x[3] == 1)
    return m, 0.0, [0.5, -0.5, 0.5]


def hs035():
    m = pyo.ConcreteModel()
    m.x = pyo.Var([1, 2, 3], initialize=0.5, within=pyo.NonNegativeReals)
    x = m.x
    m.obj = pyo.Objective(expr=9 - 8 * x[1] - 6 * x[2] - 4 * x[3] + 2 * x[1] ** 2 + 2 * x[2] ** 2
                          + x[3] ** 2 + 2 * x[1] * x[2] + 2 * x[1] * x[3])
    m.c = pyo.Constraint(expr=x[1] + x[2] + 2 * x[3] <= 3)
    return m, 1.0 / 9.0, [4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0]


def hs071():
    m = pyo.ConcreteModel()
    m.x = pyo.Var([1, 2, 3, 4], bounds=(1, 5), initialize={1: 1, 2: 5, 3: 5, 4: 1})
    x = m.x
    m.obj = pyo.Objective(expr=x[1] * x[4] * (x[1] + x[2] + x[3]) + x[3])
    m.c1 = pyo.Constraint(expr=x[1] * x[2] * x[3] * x[4] >= 25)
    m.c2 = pyo.Constraint(expr=x[1] ** 2 + x[2] ** 2 + x[3] ** 2 + x[4] ** 2 == 40)
    return m, 17.0140173, [1.0, 4.7429994, 3.8211503, 1.3794082]


HS_PROBLEMS = [hs006, hs010, hs021, hs028, hs035, hs071]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("problem", HS_PROBLEMS, ids=lambda p: p.__name__)
def test_hock_schittkowski(problem, backend):
    m, f_star, x_star = problem()
    res = _solve(m, backend, options={"tol": 1e-10})
    assert res.solver.status == SolverStatus.ok
    assert res.solver.termination_condition == TC.optimal
    assert res.solver.return_status == "Solve_Succeeded"
    assert res.solver.iterations > 0 and res.solver.wallclock_time > 0
    assert pyo.value(m.obj) == pytest.approx(f_star, rel=1e-6, abs=1e-9)
    assert res.problem.upper_bound == pytest.approx(pyo.value(m.obj), rel=1e-12)
    assert [v.value for v in m.x.values()] == pytest.approx(x_star, rel=1e-6, abs=1e-6)


def hs040_max():
    """HS040 (min -x1 x2 x3 x4) written as a maximisation; f* = 0.25."""
    m = pyo.ConcreteModel()
    m.x = pyo.Var([1, 2, 3, 4], initialize=0.8)
    x = m.x
    m.obj = pyo.Objective(expr=x[1] * x[2] * x[3] * x[4], sense=pyo.maximize)
    m.c1 = pyo.Constraint(expr=x[1] ** 3 + x[2] ** 2 == 1)
    m.c2 = pyo.Constraint(expr=x[1] ** 2 * x[4] - x[3] == 0)
    m.c3 = pyo.Constraint(expr=x[4] ** 2 - x[2] == 0)
    return m


@pytest.mark.parametrize("backend", BACKENDS)
def test_maximize(backend):
    m = hs040_max()
    res = _solve(m, backend, options={"tol": 1e-10})
    assert res.solver.termination_condition == TC.optimal
    assert pyo.value(m.obj) == pytest.approx(0.25, rel=1e-7)
    x_star = [2 ** (-1 / 3), 2 ** (-1 / 2), 2 ** (-11 / 12), 2 ** (-1 / 4)]
    assert [v.value for v in m.x.values()] == pytest.approx(x_star, rel=1e-6)
    assert res.problem.lower_bound == pytest.approx(0.25, rel=1e-7)


# --- duals ----------------------------------------------------------------------------------


def _declare_suffixes(m):
    m.dual = pyo.Suffix(direction=pyo.Suffix.IMPORT)
    m.ipopt_zL_out = pyo.Suffix(direction=pyo.Suffix.IMPORT)
    m.ipopt_zU_out = pyo.Suffix(direction=pyo.Suffix.IMPORT)


@pytest.mark.parametrize("backend", BACKENDS)
def test_hs071_duals_match_ipopt_multipliers(backend):
    # Ipopt's documented HS071 multipliers are lambda = (-0.552294, 0.161469) and z_L[1] = 1.08787;
    # Pyomo's ipopt plugin reports -lambda as the dual of a minimisation.
    m, _, _ = hs071()
    _declare_suffixes(m)
    _solve(m, backend, options={"tol": 1e-10})
    assert m.dual[m.c1] == pytest.approx(0.552294, rel=1e-5)
    assert m.dual[m.c2] == pytest.approx(-0.161469, rel=1e-5)
    assert m.ipopt_zL_out[m.x[1]] == pytest.approx(1.087871, rel=1e-5)
    assert abs(m.ipopt_zL_out[m.x[2]]) < 1e-6 and abs(m.ipopt_zU_out[m.x[2]]) < 1e-6


def qp_with_known_multipliers(sense):
    """min/max ±[(x-3)² + (y-3)² + (z+1)²]  s.t.  x + y <= 2,  z >= 0,  w² >= 4 (range w<=5).

    By hand: x = y = 1, z = 0, w = 2.  f*(r) = (6 - r)²/2 for x + y <= r gives df*/dr = -4 at
    r = 2; the bound z >= 0 has df*/dlb = 2; w² >= 4 with cost w gives df*/d(rhs) = 1/(2w) = 0.25.
    """
    s = 1.0 if sense == pyo.minimize else -1.0
    m = pyo.ConcreteModel()
    m.x = pyo.Var(initialize=0.0)
    m.y = pyo.Var(initialize=0.0)
    m.z = pyo.Var(bounds=(0, None), initialize=1.0)
    m.w = pyo.Var(bounds=(0, None), initialize=3.0)
    m.obj = pyo.Objective(expr=s * ((m.x - 3) ** 2 + (m.y - 3) ** 2 + (m.z + 1) ** 2 + m.w),
                          sense=sense)
    m.lin = pyo.Constraint(expr=m.x + m.y <= 2)
    m.quad = pyo.Constraint(expr=pyo.inequality(4, m.w ** 2, 25))
    return m, s


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("sense", [pyo.minimize, pyo.maximize], ids=["min", "max"])
def test_duals_sign_convention(backend, sense):
    m, s = qp_with_known_multipliers(sense)
    _declare_suffixes(m)
    _solve(m, backend, options={"tol": 1e-10})
    assert [m.x.value, m.y.value, m.z.value, m.w.value] == pytest.approx([1, 1, 0, 2], abs=1e-7)
    # Sensitivities of the optimal objective value (in the model's own sense).
    assert m.dual[m.lin] == pytest.approx(s * -4.0, rel=1e-7)
    assert m.dual[m.quad] == pytest.approx(s * 0.25, rel=1e-7)
    assert m.ipopt_zL_out[m.z] == pytest.approx(s * 2.0, rel=1e-6)
    assert abs(m.ipopt_zU_out[m.z]) < 1e-8


# --- termination conditions -----------------------------------------------------------------


def infeasible_model():
    m = pyo.ConcreteModel()
    m.x = pyo.Var(initialize=0.3)
    m.y = pyo.Var(initialize=0.2)
    m.obj = pyo.Objective(expr=(m.x - 1) ** 2 + m.y ** 2)
    m.disk = pyo.Constraint(expr=m.x ** 2 + m.y ** 2 <= 1)
    m.far = pyo.Constraint(expr=m.x + m.y >= 3)
    return m


@pytest.mark.parametrize("backend", BACKENDS)
def test_infeasible_reports_and_does_not_load(backend):
    m = infeasible_model()
    m.dual = pyo.Suffix(direction=pyo.Suffix.IMPORT)
    res = _solve(m, backend)
    assert res.solver.termination_condition == TC.infeasible
    assert res.solver.status == SolverStatus.warning
    assert res.solver.return_status == "Infeasible_Problem_Detected"
    assert (m.x.value, m.y.value) == (0.3, 0.2)
    assert len(m.dual) == 0
    res.solution_loader.load()  # explicitly asked for: the final (infeasible) iterate
    assert (m.x.value, m.y.value) != (0.3, 0.2)


@pytest.mark.parametrize("backend", BACKENDS)
def test_max_iter_returns_max_iterations(backend):
    m, _, _ = hs071()
    opt = pyo.SolverFactory("hevptm_ipopt")
    opt.options["backend"] = backend
    opt.options["max_iter"] = 2
    res = opt.solve(m)
    assert res.solver.termination_condition == TC.maxIterations
    assert res.solver.iterations == 2
    assert m.x[2].value == 5  # not loaded


@pytest.mark.parametrize("backend", BACKENDS)
def test_wall_time_limit_returns_max_time_limit(backend):
    m, _, _ = hs071()
    res = _solve(m, backend, options={"max_wall_time": 1e-9})
    assert res.solver.termination_condition == TC.maxTimeLimit
    assert res.solver.return_status == "Maximum_WallTime_Exceeded"


@pytest.mark.parametrize("backend", BACKENDS)
def test_load_solutions_false_leaves_model_until_asked(backend):
    m, f_star, _ = hs071()
    res = _solve(m, backend, load_solutions=False)
    assert res.solver.termination_condition == TC.optimal
    assert m.x[2].value == 5
    res.solution_loader.load()
    assert pyo.value(m.obj) == pytest.approx(f_star, rel=1e-6)


@pytest.mark.parametrize("backend", BACKENDS)
def test_bound_constrained_only(backend):
    """Rosenbrock in a box (no constraints, m = 0): x* = (1, 1) inside, or on the bound."""
    m = pyo.ConcreteModel()
    m.x = pyo.Var([1, 2], initialize=-1.0, bounds=(-2, 2))
    m.obj = pyo.Objective(expr=100 * (m.x[2] - m.x[1] ** 2) ** 2 + (1 - m.x[1]) ** 2)
    res = _solve(m, backend, options={"tol": 1e-10})
    assert res.solver.termination_condition == TC.optimal and res.problem.number_of_constraints == 0
    assert [m.x[1].value, m.x[2].value] == pytest.approx([1.0, 1.0], abs=1e-6)
    m.x[1].setub(0.5)
    _solve(m, backend, options={"tol": 1e-10})
    assert [m.x[1].value, m.x[2].value] == pytest.approx([0.5, 0.25], abs=1e-6)


@pytest.mark.parametrize("backend", BACKENDS)
def test_options_pass_through(backend, capfd):
    m, _, _ = hs071()
    opt = pyo.SolverFactory("hevptm_ipopt", backend=backend)
    res = opt.solve(m, options={"print_level": 5, "max_iter": 50, "tol": 1e-3})
    out = capfd.readouterr().out
    assert "Number of Iterations" in out and "Ipopt is released" not in out
    assert res.solver.termination_condition == TC.optimal
    res_quiet = opt.solve(hs071()[0], options={"tol": 1e-12})
    assert capfd.readouterr().out == ""
    assert res_quiet.solver.iterations > res.solver.iterations
    with pytest.raises(ValueError, match="did not accept the options"):
        opt.solve(hs071()[0], options={"no_such_option": 1})
    with pytest.raises(ValueError, match="did not accept the options"):
        opt.solve(hs071()[0], options={"max_iter": "many"})


# --- model features and errors --------------------------------------------------------------


@pytest.mark.parametrize("backend", BACKENDS)
def test_fixed_vars_params_and_expressions(backend):
    m = pyo.ConcreteModel()
    m.p = pyo.Param(initialize=2.0, mutable=True)
    m.a = pyo.Var(initialize=3.0)
    m.a.fix()
    m.x = pyo.Var(initialize=1.0)
    m.y = pyo.Var(initialize=1.0)
    m.e = pyo.Expression(expr=(m.x - m.a) ** 2)
    m.obj = pyo.Objective(expr=m.e + (m.y - m.p) ** 2 + pyo.exp(m.x - 3))
    m.c = pyo.Constraint(expr=m.x + m.y * m.a <= 10 + m.p)  # inactive at the optimum
    _solve(m, backend)
    # Unconstrained optimum: x solves 2(x-3) + e^(x-3) = 0 -> x = 3 - 0.35173..; y = 2.
    x_star = 3 - 0.3517337112491958
    assert m.x.value == pytest.approx(x_star, rel=1e-7)
    assert m.y.value == pytest.approx(2.0, rel=1e-7)
    assert m.a.value == 3.0


def test_plugin_metadata():
    opt = pyo.SolverFactory("hevptm_ipopt")
    assert opt.available() and opt.license_is_valid() and not opt.warm_start_capable()
    assert opt.version()[:2] == (3, 14)
    assert pyo.SolverFactory("hevptm_ipopt", backend="cyipopt").version() == (3, 14, 11)
    assert pyo.SolverFactory("hevptm_ipopt_persistent").warm_start_capable()


def test_errors_name_the_problem():
    m = pyo.ConcreteModel()
    m.x = pyo.Var()
    m.c = pyo.Constraint(expr=m.x >= 1)
    with pytest.raises(IpoptModelError, match="0 active objectives"):
        _solve(m, "casadi")

    m.obj = pyo.Objective(expr=m.x ** 2)
    m.n = pyo.Var(within=pyo.Integers, bounds=(0, 3))
    m.c2 = pyo.Constraint(expr=m.n + m.x <= 5)
    with pytest.raises(IpoptModelError, match=r"integer/binary variable\(s\): n"):
        _solve(m, "casadi")

    m.n.domain = pyo.Reals
    m.kink = pyo.Constraint(expr=abs(m.x - 2) <= 1)
    with pytest.raises(IpoptModelError, match=r"constraint 'kink' \(fabs\)"):
        _solve(m, "cyipopt")

    m.kink.deactivate()
    m.obj.expr = m.x ** 2 + pyo.Expr_if(m.x >= 0, m.x, -m.x)
    with pytest.raises(IpoptModelError, match="If-then-else"):
        _solve(m, "casadi")

    with pytest.raises(ValueError, match="Unknown IPOPT bridge backend"):
        pyo.SolverFactory("hevptm_ipopt").solve(m, backend="knitro")


# --- persistent receding-horizon use --------------------------------------------------------

HORIZON = 20


def mpc_model(x_init):
    """1-state MPC: x[k+1] = a x[k] + b u[k] - c x[k]³, tracking cost, input bounds.

    The initial state is a variable with lb == ub (a "parameter variable")."""
    a, b, c = 0.95, 0.4, 0.02
    m = pyo.ConcreteModel()
    m.k = pyo.RangeSet(0, HORIZON)
    m.x = pyo.Var(m.k, initialize=x_init, bounds=(-10, 10))
    m.u = pyo.Var(m.k, initialize=0.0, bounds=(-1, 1))
    m.x[0].setlb(x_init)
    m.x[0].setub(x_init)
    m.dyn = pyo.Constraint(pyo.RangeSet(0, HORIZON - 1),
                           rule=lambda m, k: m.x[k + 1] == a * m.x[k] + b * m.u[k] - c * m.x[k] ** 3)
    m.obj = pyo.Objective(expr=sum((m.x[k] - 1.0) ** 2 + 0.1 * m.u[k] ** 2 for k in m.k)
                          + 0.05 * sum(m.u[k] * m.x[k] for k in m.k))
    m.dual = pyo.Suffix(direction=pyo.Suffix.IMPORT)
    return m


@pytest.mark.parametrize("backend", BACKENDS)
def test_persistent_resolve_matches_fresh_solve(backend):
    opts = {"tol": 1e-12}
    m = mpc_model(3.0)
    opt = pyo.SolverFactory("hevptm_ipopt_persistent", backend=backend, options=opts)
    opt.set_instance(m)
    first = opt.solve()
    assert first.solver.termination_condition == TC.optimal
    assert m.u[0].value == pytest.approx(-1.0, abs=1e-7)  # pushing 3 down to 1: bound active

    for x_new in (-2.0, 0.5):
        m.x[0].setlb(x_new)
        m.x[0].setub(x_new)
        warm = opt.solve(m)
        ref = mpc_model(x_new)
        pyo.SolverFactory("hevptm_ipopt", backend=backend).solve(ref, options=opts)
        assert warm.solver.termination_condition == TC.optimal
        assert m.x[0].value == x_new
        assert pyo.value(m.obj) == pytest.approx(pyo.value(ref.obj), rel=1e-7)
        for k in m.k:
            assert m.u[k].value == pytest.approx(ref.u[k].value, abs=1e-7)
            assert m.x[k].value == pytest.approx(ref.x[k].value, abs=1e-7)
        for k in ref.dyn:
            assert m.dual[m.dyn[k]] == pytest.approx(ref.dual[ref.dyn[k]], abs=1e-6)
        assert warm.solver.setup_time < 0.01


def test_persistent_fix_counts_as_bounds_and_rejects_other_models():
    m = mpc_model(1.0)
    opt = PersistentIpopt(m, options={"tol": 1e-10})
    opt.solve()
    m.u[0].fix(0.25)
    opt.solve()
    assert m.u[0].value == 0.25
    assert m.x[1].value == pytest.approx(0.95 + 0.4 * 0.25 - 0.02, rel=1e-9)
    m.u[0].unfix()
    opt.solve(warm_start=False)
    assert m.u[0].value != pytest.approx(0.25, abs=1e-3)
    with pytest.raises(ValueError, match="set_instance"):
        opt.solve(mpc_model(1.0))
    with pytest.raises(RuntimeError, match="set_instance"):
        PersistentIpopt().solve()


def test_persistent_warm_start_saves_iterations():
    m = mpc_model(3.0)
    opt = PersistentIpopt(m)
    cold = opt.solve()
    m.x[0].setlb(2.9)
    m.x[0].setub(2.9)
    warm = opt.solve()
    assert warm.solver.termination_condition == TC.optimal
    assert warm.solver.iterations < cold.solver.iterations
    assert not math.isnan(pyo.value(m.obj))
