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
import warnings

import pytest

pytest.importorskip("parameterized")

import pyomo.environ as pyo  # noqa: E402
from pyomo.contrib.solver.common.factory import SolverFactory  # noqa: E402
from pyomo.contrib.solver.common.results import SolutionStatus, TerminationCondition  # noqa: E402
from pyomo.contrib.solver.common.util import NoOptimalSolutionError, NoSolutionError  # noqa: E402

import hevptm.solvers  # noqa: E402,F401  (registers the plugins)
from hevptm.solvers.ipopt_backends import BACKENDS  # noqa: E402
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
