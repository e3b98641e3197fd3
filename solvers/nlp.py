"""One IPOPT call for the project's NLPs and one options policy, per problem class.

:func:`solve_nlp` solves a model through ``SolverFactory("hevptm_ipopt")`` with the options of its
problem class (:data:`NLP_OPTIONS`, the one place they are said) updated by the caller's; the
persistent solves (:class:`hevptm.solvers.ipopt_bridge.PersistentIpopt`) take theirs from
:func:`nlp_options` too.

Problem classes (all chosen, numerical settings; the values are those each solve was developed
with, so changing one changes that solve's results):

``planning``
    The joint NLP and Stage I on the blocks (:mod:`hevptm.solvers.joint`): ``tol`` 1e-6,
    ``acceptable_tol`` 1e-4, 3000 iterations.
``split``
    The power-split NLP (:mod:`hevptm.solvers.split_nlp`): tighter, ``tol`` 1e-7,
    ``acceptable_tol`` 1e-5, 3000 iterations (its fixed-mode schedule is replayed against a
    terminal window shrunk by only :data:`~hevptm.solvers.mip.CORRECTION_MARGIN_PCT`).
``speed_fit``
    Stage I's per-approach Eq. (4) fit (:mod:`hevptm.control.speed_plan`): ``tol`` 1e-9, 300
    iterations.
``ac_mpc``
    The A/C MPC layers (:mod:`hevptm.control.hmpc`): ``print_level`` 0 here; ``tol`` and
    ``max_iter`` are data (``ipopt_tol``, ``ipopt_max_iter`` of ``data/ac_mpc.yaml``), passed in.
"""

from __future__ import annotations

import time

import pyomo.environ as pyo
from pyomo.opt import TerminationCondition

from hevptm.formulations.params import ParameterError

from . import ipopt_bridge  # noqa: F401  (registers SolverFactory("hevptm_ipopt"))

__all__ = ["NLP_OPTIONS", "nlp_options", "solve_nlp"]

#: IPOPT options per problem class (module notes).
NLP_OPTIONS = {
    "planning": {"print_level": 0, "max_iter": 3000, "tol": 1e-6, "acceptable_tol": 1e-4},
    "split": {"print_level": 0, "max_iter": 3000, "tol": 1e-7, "acceptable_tol": 1e-5},
    "speed_fit": {"tol": 1e-9, "max_iter": 300, "print_level": 0},
    "ac_mpc": {"print_level": 0},
}
#: Terminations that count as solved.
SOLVED = (TerminationCondition.optimal, TerminationCondition.locallyOptimal)


def nlp_options(problem: str, extra: dict | None = None) -> dict:
    """The IPOPT options of ``problem`` (a key of :data:`NLP_OPTIONS`) updated by ``extra``."""
    if problem not in NLP_OPTIONS:
        raise ParameterError(f"problem class {problem!r}: expected one of {sorted(NLP_OPTIONS)}")
    return {**NLP_OPTIONS[problem], **(extra or {})}


def solve_nlp(m, problem: str, options: dict | None = None, *, backend: str | None = None,
              tee: bool = False) -> tuple[pyo.SolverResults, bool, float]:
    """Solve ``m`` with IPOPT (``SolverFactory("hevptm_ipopt")``) and the options of ``problem``.

    Parameters
    ----------
    m : Pyomo model (scaled already, if it is scaled)
    problem : str
        Its problem class (:data:`NLP_OPTIONS`).
    options : dict, optional
        IPOPT options replacing the class's.
    backend : str, optional
        The plugin's back-end (default the plugin's).
    tee : bool
        Show IPOPT's output.

    Returns
    -------
    (results, solved, wall time of the call [s]); ``solved`` when IPOPT ends optimal or locally
    optimal (the values are loaded into ``m`` either way, as the plugin does).
    """
    opt = pyo.SolverFactory("hevptm_ipopt")
    opt.options.update(nlp_options(problem, options))
    if backend is not None:
        opt.options["backend"] = backend
    t0 = time.perf_counter()
    res = opt.solve(m, tee=tee)
    return res, res.solver.termination_condition in SOLVED, time.perf_counter() - t0
