"""The IPOPT plugin on Pyomo's new solver interface (``solvers/ipopt_contrib.py``).

Part 1 runs Pyomo's own checks of its new-interface solvers,
``pyomo/contrib/solver/tests/solvers/test_solvers.py`` (classes ``TestDualSignConvention``,
``TestSolvers``, ``TestLegacySolverInterface``), unchanged, against ``hevptm_ipopt`` and
``hevptm_ipopt_persistent`` on both back-ends.  Pyomo parametrizes each check over its solver
lists (``all_solvers``, ``nlp_solvers``, ``dual_solvers``, ...) with ``parameterized``; every
generated test keeps the original function as ``place_as``, which is called here with our solver.
The module's lists are extended with our solvers for the duration of a test (the bodies read them
at run time: ``(name, opt_class) in dual_solvers`` enables the dual checks, a name in
``nl_solvers_set`` the NL-writer settings), and its ``Ipopt`` is made the tuple
``(Ipopt, <our class>)`` so that ``isinstance(opt, Ipopt)`` gives our solver the expectations Pyomo
sets for its own IPOPT interface (local infeasibility, final iterates, time limits).

Selected: every check Pyomo runs against its own ``ipopt`` (a generated test named ``*_ipopt``),
in its variant without the NL writer's linear presolve.  Excluded, with the reason:

* the ``*_ipopt_presolve`` variants: the bridge compiles without linear presolve (its
  persistent re-solves read every variable's bounds from the model) and refuses
  ``writer_config.linear_presolve=True`` with a ``ValueError`` (tested below);
* ``test_external_function``: CasADi's NL reader takes no external (AMPL) functions; the bridge
  refuses them with a message (``IpoptModelError``);
* ``test_presolve_with_zero_coef``: a check of the NL writer's presolve;
* checks Pyomo does not run against ``ipopt``: MILP/GDP (``test_domain_with_integers``,
  ``test_with_gdp``), SOS (``test_sos``), HiGHS' node limit (``test_node_limit``).
"""

from __future__ import annotations

import io
import os
import warnings

import pytest

pytest.importorskip("parameterized")

import pyomo.environ as pyo  # noqa: E402
import pyomo.kernel as pmo  # noqa: E402
from pyomo.contrib.solver.common.factory import SolverFactory  # noqa: E402
from pyomo.contrib.solver.common.results import SolutionStatus, TerminationCondition  # noqa: E402
from pyomo.contrib.solver.common.util import NoOptimalSolutionError, NoSolutionError  # noqa: E402

import hevptm.solvers  # noqa: E402,F401  (registers the plugins)
from hevptm.solvers.ipopt_backends import BACKENDS  # noqa: E402
from hevptm.solvers.ipopt_bridge import IpoptBridge, PersistentIpopt  # noqa: E402
from hevptm.solvers.ipopt_contrib import IpoptContrib, PersistentIpoptContrib  # noqa: E402

with warnings.catch_warnings():  # Pyomo marks its tests "solver", unknown to pytest here
    warnings.simplefilter("ignore", pytest.PytestUnknownMarkWarning)
    import pyomo.contrib.solver.tests.solvers.test_solvers as pyomo_checks  # noqa: E402

PYOMO_CLASSES = ("TestDualSignConvention", "TestSolvers", "TestLegacySolverInterface")
#: Checks Pyomo runs against its ipopt that are excluded here (reasons in the module docstring).
EXCLUDED = {"test_external_function", "test_presolve_with_zero_coef"}
#: The lists of pyomo_checks that hold Pyomo's ipopt: our solvers join each of them.
IPOPT_LISTS = [name for name in ("all_solvers", "nlp_solvers", "qcp_solvers", "qp_solvers",
                                 "dual_solvers", "nl_solvers")
               if ("ipopt", pyomo_checks.Ipopt) in getattr(pyomo_checks, name)]


def _variant(cls, backend: str):
    """``cls`` with ``backend`` as its configured default (what ``opt_class()`` builds)."""
    config = cls.CONFIG()
    config.backend = backend
    return type(f"{cls.__name__}_{backend}", (cls,), {"CONFIG": config})


SOLVERS = [(cls.name, _variant(cls, backend), backend)
           for cls in (IpoptContrib, PersistentIpoptContrib) for backend in BACKENDS]


def _pyomo_checks():
    """(class name, check name, original function, takes use_presolve) of the selected checks."""
    selected = []
    for class_name in PYOMO_CLASSES:
        test_class = getattr(pyomo_checks, class_name)
        for attr in sorted(vars(test_class)):
            func = getattr(test_class, attr)
            original = getattr(func, "place_as", None)
            if original is None or not attr.endswith("_ipopt") or original.__name__ in EXCLUDED:
                continue
            takes_presolve = "use_presolve" in original.__code__.co_varnames[:original.__code__.co_argcount]
            selected.append((class_name, original.__name__, original, takes_presolve))
    return selected


PYOMO_CHECKS = _pyomo_checks()


def _cases():
    for class_name, check, original, takes_presolve in PYOMO_CHECKS:
        for name, cls, backend in SOLVERS:
            if class_name == "TestLegacySolverInterface" and backend != BACKENDS[0]:
                continue  # these build the solver by name (SolverFactory(name + "_v2")): default back-end
            yield pytest.param(class_name, original, takes_presolve, name, cls,
                               id=f"{check}-{name}-{backend}")


@pytest.fixture
def pyomo_lists_with(monkeypatch):
    """Add one of our solvers to pyomo_checks' solver lists, as Pyomo lists its ipopt."""

    def add(name, cls):
        for list_name in IPOPT_LISTS:
            monkeypatch.setattr(pyomo_checks, list_name, getattr(pyomo_checks, list_name) + [(name, cls)])
        monkeypatch.setattr(pyomo_checks, "nl_solvers_set", pyomo_checks.nl_solvers_set | {name})
        monkeypatch.setattr(pyomo_checks, "Ipopt", (pyomo_checks.Ipopt, cls))

    return add


def test_selection_of_pyomo_checks():
    """The share is what the docstring says: Pyomo's ipopt checks minus the two excluded."""
    names = {check for _, check, _, _ in PYOMO_CHECKS}
    assert len(PYOMO_CHECKS) == 49
    assert not names & EXCLUDED
    assert {"test_equality", "test_inequality_max", "test_bounds", "test_range_max",
            "test_results_infeasible", "test_time_limit", "test_param_changes",
            "test_solution_loader", "test_load_solutions"} <= names
    assert not names & {"test_domain_with_integers", "test_with_gdp", "test_sos", "test_node_limit"}


@pytest.mark.parametrize("class_name, original, takes_presolve, name, cls", list(_cases()))
def test_pyomo_contrib_solver_check(class_name, original, takes_presolve, name, cls, pyomo_lists_with):
    pyomo_lists_with(name, cls)
    case = getattr(pyomo_checks, class_name)()
    if takes_presolve:
        original(case, name, cls, False)
    else:
        original(case, name, cls)


# --- Part 2: the bridge's own behaviour on the new interface --------------------------------------


def hs71() -> pyo.ConcreteModel:
    """Hock & Schittkowski problem 71 (the Ipopt documentation's example), with import suffixes."""
    m = pyo.ConcreteModel()
    m.x = pyo.Var([1, 2, 3, 4], bounds=(1, 5), initialize={1: 1, 2: 5, 3: 5, 4: 1})
    m.obj = pyo.Objective(expr=m.x[1] * m.x[4] * (m.x[1] + m.x[2] + m.x[3]) + m.x[3])
    m.prod = pyo.Constraint(expr=m.x[1] * m.x[2] * m.x[3] * m.x[4] >= 25)
    m.sumsq = pyo.Constraint(expr=sum(m.x[i] ** 2 for i in m.x) == 40)
    m.dual = pyo.Suffix(direction=pyo.Suffix.IMPORT)
    m.ipopt_zL_out = pyo.Suffix(direction=pyo.Suffix.IMPORT)
    return m


def receding() -> pyo.ConcreteModel:
    """A small receding-horizon NLP: initial state and preview are variables with equal bounds,
    a parameter scales the effort cost."""
    m = pyo.ConcreteModel()
    m.k = pyo.RangeSet(0, 10)
    m.x = pyo.Var(m.k, bounds=(-5, 5), initialize=0.0)
    m.u = pyo.Var(m.k, bounds=(-1, 1), initialize=0.0)
    m.w = pyo.Var(m.k, initialize=0.0)  # preview, lb == ub
    m.r = pyo.Param(initialize=0.5, mutable=True)
    for k in m.k:
        m.w[k].setlb(0.1 * k)
        m.w[k].setub(0.1 * k)
    m.x[0].setlb(1.0)
    m.x[0].setub(1.0)
    m.dyn = pyo.Constraint(range(10), rule=lambda m, k: m.x[k + 1] == 0.9 * m.x[k] + pyo.sin(m.u[k]) + 0.1 * m.w[k])
    m.obj = pyo.Objective(expr=sum((m.x[k] - 0.5) ** 2 + m.r * m.u[k] ** 2 for k in m.k))
    return m


def one_off_optimum(model, backend=BACKENDS[0]):
    """Objective and variable values of a fresh one-off solve of a copy of ``model``."""
    clone = model.clone()
    res = SolverFactory("hevptm_ipopt", backend=backend).solve(clone, solver_options={"tol": 1e-10})
    return res.incumbent_objective, [v.value for v in clone.component_data_objects(pyo.Var)]


def test_registered_in_both_factories():
    assert isinstance(SolverFactory("hevptm_ipopt"), IpoptContrib)
    assert isinstance(SolverFactory("hevptm_ipopt_persistent"), PersistentIpoptContrib)
    assert SolverFactory("hevptm_ipopt_persistent").is_persistent()
    # the legacy names stay the legacy plugins; Pyomo's wrapper of the new ones is "<name>_v2"
    assert isinstance(pyo.SolverFactory("hevptm_ipopt"), IpoptBridge)
    assert isinstance(pyo.SolverFactory("hevptm_ipopt_persistent"), PersistentIpopt)
    m = hs71()
    legacy = pyo.SolverFactory("hevptm_ipopt_v2").solve(m)
    pyo.assert_optimal_termination(legacy)
    assert pyo.value(m.obj) == pytest.approx(17.014017, abs=1e-5)


@pytest.mark.parametrize("backend", BACKENDS)
def test_same_solution_as_legacy_plugin(backend):
    """Values, duals and bound multipliers of HS71 agree with the legacy plugin's."""
    legacy_model, new_model = hs71(), hs71()
    pyo.assert_optimal_termination(pyo.SolverFactory("hevptm_ipopt", backend=backend).solve(legacy_model))
    res = SolverFactory("hevptm_ipopt").solve(new_model, backend=backend)
    assert res.termination_condition == TerminationCondition.convergenceCriteriaSatisfied
    assert res.solution_status == SolutionStatus.optimal
    assert res.solver_version == tuple(SolverFactory("hevptm_ipopt", backend=backend).version())
    assert res.extra_info.backend == backend and res.extra_info.iteration_count > 0
    assert res.incumbent_objective == pytest.approx(pyo.value(legacy_model.obj), abs=1e-9)
    assert res.objective_bound == -float("inf")  # a local NLP solver proves no bound
    for i in legacy_model.x:
        assert new_model.x[i].value == pytest.approx(legacy_model.x[i].value, abs=1e-9)
    for con in ("prod", "sumsq"):
        legacy_dual = legacy_model.dual[legacy_model.component(con)]
        assert new_model.dual[new_model.component(con)] == pytest.approx(legacy_dual, abs=1e-9)
    rc = res.solution_loader.get_reduced_costs()
    assert rc[new_model.x[1]] == pytest.approx(legacy_model.ipopt_zL_out[legacy_model.x[1]], abs=1e-9)
    assert new_model.ipopt_zL_out[new_model.x[1]] == pytest.approx(rc[new_model.x[1]], abs=1e-12)


@pytest.mark.parametrize("backend", BACKENDS)
def test_persistent_bound_change_reuses_the_compiled_nlp(backend):
    m = receding()
    opt = SolverFactory("hevptm_ipopt_persistent", backend=backend, solver_options={"tol": 1e-10})
    first = opt.solve(m)
    compiled = opt._nlp
    assert first.termination_condition == TerminationCondition.convergenceCriteriaSatisfied
    m.x[0].setlb(-0.5)
    m.x[0].setub(-0.5)  # a new initial state: bounds only
    for k in m.k:
        m.w[k].setlb(0.2 * k)
        m.w[k].setub(0.2 * k)
    second = opt.solve(m)
    assert opt._nlp is compiled  # no recompilation
    objective, values = one_off_optimum(m, backend)
    assert second.incumbent_objective == pytest.approx(objective, rel=1e-8)
    assert [v.value for v in m.component_data_objects(pyo.Var)] == pytest.approx(values, abs=1e-6)
    assert first.solution_loader is not second.solution_loader
    with pytest.raises(RuntimeError, match="no longer valid"):
        first.solution_loader.get_vars()


def test_persistent_parameter_change_recompiles_and_update_parameters():
    m = receding()
    opt = SolverFactory("hevptm_ipopt_persistent", solver_options={"tol": 1e-10})
    before = opt.solve(m).incumbent_objective
    compiled = opt._nlp
    m.r.value = 5.0
    auto = opt.solve(m)  # detected by auto_updates.update_parameters
    assert opt._nlp is not compiled
    assert auto.incumbent_objective == pytest.approx(one_off_optimum(m)[0], rel=1e-8)
    assert auto.incumbent_objective != pytest.approx(before, rel=1e-3)
    # with the automatic check off, the change is seen only after update_parameters()
    opt.config.auto_updates.update_parameters = False
    m.r.value = 0.5
    stale = opt.solve(m)
    assert stale.incumbent_objective == pytest.approx(auto.incumbent_objective, rel=1e-8)
    opt.update_parameters()
    fresh = opt.solve(m)
    assert fresh.incumbent_objective == pytest.approx(before, rel=1e-8)


def test_persistent_update_variables():
    m = receding()
    m.u[9].fix(0.3)  # fixed at compilation: a constant of the NLP
    opt = SolverFactory("hevptm_ipopt_persistent", solver_options={"tol": 1e-10})
    opt.config.auto_updates.update_vars = False
    first = opt.solve(m).incumbent_objective
    m.u[9].fix(-0.8)
    assert opt.solve(m).incumbent_objective == pytest.approx(first, rel=1e-10)  # not seen yet
    opt.update_variables([m.u[9]])
    assert opt.solve(m).incumbent_objective == pytest.approx(one_off_optimum(m)[0], rel=1e-8)
    outside = pyo.Var(initialize=1.0)
    outside.construct()
    with pytest.raises(ValueError, match="not in the instance"):
        opt.update_variables([outside])


def test_persistent_add_and_remove_constraints():
    m = receding()
    opt = SolverFactory("hevptm_ipopt_persistent", solver_options={"tol": 1e-10})
    opt.config.auto_updates.check_for_new_or_removed_constraints = False
    opt.solve(m)
    m.cap = pyo.Constraint(expr=m.x[5] <= 0.0)
    opt.add_constraints([m.cap])
    res = opt.solve(m)
    assert m.x[5].value <= 1e-7
    assert res.solution_loader.get_duals([m.cap])[m.cap] <= 0.0  # min, active <= constraint
    with pytest.raises(ValueError, match="still active"):
        opt.remove_constraints([m.cap])
    m.cap.deactivate()
    opt.remove_constraints([m.cap])
    assert opt.solve(m).incumbent_objective == pytest.approx(one_off_optimum(m)[0], rel=1e-8)
    m.other = pyo.Objective(expr=m.x[1] ** 2)
    with pytest.raises(ValueError, match="active objective"):
        opt.set_objective(m.other)


def test_refused_options_and_models():
    m = hs71()
    opt = SolverFactory("hevptm_ipopt")
    with pytest.raises(ValueError, match=r"writer_config.linear_presolve=True is not supported \(allowed: False\)"):
        opt.solve(m, writer_config={"linear_presolve": True})
    with pytest.raises(ValueError, match="time_limit must be a positive number"):
        opt.solve(m, time_limit=0)
    with pytest.raises(ValueError, match="backend"):
        opt.solve(m, backend="ma57")
    k = pmo.block()
    k.x = pmo.variable()
    k.o = pmo.objective(k.x ** 2)
    with pytest.raises(ValueError, match="pyomo.kernel models"):
        opt.solve(k)


@pytest.mark.parametrize("backend", BACKENDS)
def test_tee_to_streams_and_log(backend):
    stream = io.StringIO()
    res = SolverFactory("hevptm_ipopt", backend=backend).solve(hs71(), tee=stream)
    assert "EXIT: Optimal Solution Found." in stream.getvalue()
    assert res.solver_log == stream.getvalue()


@pytest.mark.parametrize("backend", BACKENDS)
def test_time_limit_and_nonoptimal_results(backend):
    m = receding()
    opt = SolverFactory("hevptm_ipopt", backend=backend)
    with pytest.raises(NoOptimalSolutionError):
        opt.solve(m, time_limit=1e-9)
    res = opt.solve(m, time_limit=1e-9, raise_exception_on_nonoptimal_result=False, load_solutions=False)
    assert res.termination_condition == TerminationCondition.maxTimeLimit
    assert res.solution_status == SolutionStatus.unknown
    assert res.incumbent_objective is None
    assert len(res.solution_loader.get_vars()) == 32  # final iterate: x, u (11 each), w[0..9]
    m.x[0].setlb(10.0)
    m.x[0].setub(10.0)  # x[1] <= 0.9 * 10 + 1 + 0.1 * 0 = 10 cannot reach x's bound of 5: infeasible
    res = opt.solve(m, raise_exception_on_nonoptimal_result=False, load_solutions=False)
    assert res.termination_condition in (TerminationCondition.locallyInfeasible, TerminationCondition.error)
    with pytest.raises(NoOptimalSolutionError):
        opt.solve(m)


def test_readme_examples_of_both_interfaces_print_what_they_say(capsys):
    readme = os.path.join(os.path.dirname(__file__), os.pardir, "README.md")
    with open(readme, encoding="utf-8") as stream:
        section = stream.read().split("## IPOPT plugin", 1)[1].split("\n## ", 1)[0]
    legacy, new = [block.split("```", 1)[0] for block in section.split("```python\n")[1:3]]
    assert "pyomo.contrib.solver" in new
    namespace = {}
    exec(compile(legacy, "README.md", "exec"), namespace)
    exec(compile(new, "README.md", "exec"), namespace)
    printed = capsys.readouterr().out.strip().splitlines()
    assert printed == [legacy.rsplit("# ", 1)[1].strip(), new.rsplit("# ", 1)[1].strip()]
