"""IPOPT for Pyomo NLPs through CasADi, with exact first and second derivatives.

No ``ipopt`` executable or AMPL Solver Library exists on our machines, so Pyomo's own ``ipopt``
plugin cannot run.  This module provides a Pyomo solver plugin that takes the route::

    Pyomo model --NLWriter--> NL file --casadi.NlpBuilder.import_nl--> CasADi expressions
        --expand to SX--> f, grad f, sparse Jacobian, sparse Lagrangian Hessian --> IPOPT

The derivatives are derived once per model (:class:`CompiledNlp`) and shared by two back-ends:

``"casadi"`` (default)
    CasADi's own ``nlpsol("ipopt")`` with the bundled Ipopt 3.14.19 / MUMPS; the compiled
    functions are handed to it as its ``grad_f``, ``jac_g`` and ``hess_lag``.  Faster.
``"cyipopt"``
    ``cyipopt.Problem`` from ``cyipopt-wheels`` (Ipopt 3.14.11) with Python callbacks that call
    the compiled CasADi functions and return dense NumPy arrays of the nonzeros.

Usage
-----
One-off solves (the model is compiled on every call)::

    import hevptm.solvers  # registers the plugins
    opt = pyo.SolverFactory("hevptm_ipopt")            # or (..., backend="cyipopt")
    opt.options["max_iter"] = 200                      # any IPOPT option passes through
    opt.options["backend"] = "cyipopt"                 # the back-end is an option too
    results = opt.solve(model, tee=False, load_solutions=True)

Receding-horizon (MPC) use, compiled once::

    opt = pyo.SolverFactory("hevptm_ipopt_persistent")  # or PersistentIpopt(model)
    opt.set_instance(model)
    for k in range(n_steps):
        model.x0.setlb(x_meas); model.x0.setub(x_meas)    # "parameter" = Var with lb == ub
        results = opt.solve()                              # warm-started from the last solve

Only the **bounds of variables** (and ``fix``/``unfix`` of variables that were free when the
instance was set) are read from the model on a persistent re-solve.  Model parameters that change
between solves must therefore be Pyomo ``Var`` objects with equal bounds, not ``Param`` objects:
the NL writer turns ``Param`` values, variables fixed at :meth:`PersistentIpopt.set_instance` time
and constraint right-hand sides into constants.  IPOPT's default
``fixed_variable_treatment=make_parameter`` removes equal-bound variables from the iteration.

Sign conventions
----------------
They match Pyomo's ``ipopt`` plugin (Ipopt's ``AmplTNLP``), whatever the objective sense:

* ``model.dual[c]`` is the sensitivity ``d(objective*)/d(rhs of c)``: for a minimisation an active
  ``body >= lb`` constraint has a dual >= 0 and an active ``body <= ub`` constraint a dual <= 0;
  for a maximisation the signs flip.  In terms of IPOPT's multiplier ``λ`` (of the minimisation
  form ``min s f`` with ``s = +1`` for minimise, ``-1`` for maximise, Lagrangian
  ``s f + λᵀ g``) the dual is ``-s λ``.
* ``model.ipopt_zL_out[v] = s z_L`` and ``model.ipopt_zU_out[v] = -s z_U`` with IPOPT's bound
  multipliers ``z_L, z_U >= 0``.

Declare ``model.dual = pyo.Suffix(direction=pyo.Suffix.IMPORT)`` (and/or ``ipopt_zL_out``,
``ipopt_zU_out``) to receive them.
"""

from __future__ import annotations

import ctypes
import logging
import os
import tempfile
import time
from dataclasses import dataclass
from typing import Any, Mapping

import casadi as ca
import cyipopt
import numpy as np
import pyomo.environ as pyo
from pyomo.common.collections import Bunch
from pyomo.opt import SolverFactory, SolverResults, SolverStatus, TerminationCondition
from pyomo.repn.plugins.nl_writer import NLWriter

__all__ = [
    "BACKENDS",
    "CompiledNlp",
    "IpoptBridge",
    "IpoptModelError",
    "IpoptOutcome",
    "IpoptSolutionLoader",
    "PersistentIpopt",
    "WARM_START_OPTIONS",
    "ipopt_version",
]

logger = logging.getLogger(__name__)

#: Available back-ends; the first is the default.
BACKENDS = ("casadi", "cyipopt")

#: Ipopt ``ApplicationReturnStatus`` codes (``IpReturnCodes_inc.h``) and their names, the names
#: being what CasADi reports as ``stats()["return_status"]``.
IPOPT_RETURN_STATUS = {
    0: "Solve_Succeeded",
    1: "Solved_To_Acceptable_Level",
    2: "Infeasible_Problem_Detected",
    3: "Search_Direction_Becomes_Too_Small",
    4: "Diverging_Iterates",
    5: "User_Requested_Stop",
    6: "Feasible_Point_Found",
    -1: "Maximum_Iterations_Exceeded",
    -2: "Restoration_Failed",
    -3: "Error_In_Step_Computation",
    -4: "Maximum_CpuTime_Exceeded",
    -5: "Maximum_WallTime_Exceeded",
    -10: "Not_Enough_Degrees_Of_Freedom",
    -11: "Invalid_Problem_Definition",
    -12: "Invalid_Option",
    -13: "Invalid_Number_Detected",
    -100: "Unrecoverable_Exception",
    -101: "NonIpopt_Exception_Thrown",
    -102: "Insufficient_Memory",
    -199: "Internal_Error",
}

# Return status -> (SolverStatus, TerminationCondition), following Pyomo's ASL ``.sol`` reader
# (solve_result_num ranges of AmplTNLP); unlisted statuses are solver errors.
_STATUS_MAP = {
    "Solve_Succeeded": (SolverStatus.ok, TerminationCondition.optimal),
    "Solved_To_Acceptable_Level": (SolverStatus.ok, TerminationCondition.optimal),
    "Feasible_Point_Found": (SolverStatus.ok, TerminationCondition.feasible),
    "Infeasible_Problem_Detected": (SolverStatus.warning, TerminationCondition.infeasible),
    "Diverging_Iterates": (SolverStatus.warning, TerminationCondition.unbounded),
    "Maximum_Iterations_Exceeded": (SolverStatus.warning, TerminationCondition.maxIterations),
    "Maximum_CpuTime_Exceeded": (SolverStatus.warning, TerminationCondition.maxTimeLimit),
    "Maximum_WallTime_Exceeded": (SolverStatus.warning, TerminationCondition.maxTimeLimit),
    "User_Requested_Stop": (SolverStatus.aborted, TerminationCondition.userInterrupt),
    "Search_Direction_Becomes_Too_Small": (SolverStatus.warning, TerminationCondition.other),
    "Restoration_Failed": (SolverStatus.warning, TerminationCondition.other),
}
_LOADABLE = (TerminationCondition.optimal, TerminationCondition.feasible)

# CasADi operations whose result is not twice continuously differentiable.
_NONSMOOTH_OPS = {
    getattr(ca, "OP_" + name): name.lower()
    for name in ("FABS", "FLOOR", "CEIL", "SIGN", "COPYSIGN", "FMIN", "FMAX", "FMOD", "REMAINDER",
                 "LT", "LE", "EQ", "NE", "NOT", "AND", "OR", "IF_ELSE_ZERO")
}

#: Options applied when a persistent solve is warm-started (user options override them).
WARM_START_OPTIONS = {
    "warm_start_init_point": "yes",
    "warm_start_bound_push": 1e-6,
    "warm_start_slack_bound_push": 1e-6,
    "warm_start_mult_bound_push": 1e-6,
    "mu_init": 1e-4,
}

_NOT_IPOPT_OPTIONS = ("backend",)


class IpoptModelError(ValueError):
    """The Pyomo model is not a smooth continuous NLP that the bridge can hand to IPOPT."""


def _names(components, limit=5) -> str:
    """Comma-separated names of the first ``limit`` components, with a count of the rest."""
    shown = ", ".join(c.name for c in components[:limit])
    rest = len(components) - limit
    return shown + (f" (and {rest} more)" if rest > 0 else "")


class CompiledNlp:
    """A Pyomo model compiled once into CasADi SX functions with exact derivatives.

    The model is written as an NL file (no presolve, no scaling, no labels), imported with
    ``casadi.NlpBuilder.import_nl``, expanded from MX to SX, and differentiated: objective
    gradient, sparse constraint Jacobian and the upper triangle of the Lagrangian Hessian
    ``∇²(λ_f s f + λ_gᵀ g)``.  Both back-ends use these expressions.

    Parameters
    ----------
    model : pyomo.core.base.block.BlockData
        A concrete Pyomo model with exactly one active objective, continuous variables and
        twice differentiable expressions.

    Attributes
    ----------
    variables : list of VarData
        The free variables in NL-file (solver) order.
    constraints : list of ConstraintData
        The active, non-trivial constraints in NL-file order.
    objective : ObjectiveData
        The active objective.
    sense : float
        ``+1.0`` for minimise, ``-1.0`` for maximise; IPOPT minimises ``sense * objective``.
    g_lb, g_ub : numpy.ndarray
        Constraint bounds as written to the NL file.
    x, f, g, grad_f, jac_g, hess_lag : casadi.SX
        Symbolic variables, objective (minimisation form), constraint bodies, objective gradient,
        constraint Jacobian (``m x n``) and upper-triangular Lagrangian Hessian (``n x n``) in
        terms of ``x``, ``lam_f`` and ``lam_g``.
    lam_f, lam_g : casadi.SX
        Symbolic objective factor and constraint multipliers of the Hessian.
    timings : dict
        Set-up times [s]: ``nl_write_s``, ``nl_import_s``, ``derivatives_s``.

    Raises
    ------
    IpoptModelError
        No or several active objectives, discrete variables, external functions, no free
        variables, expressions CasADi cannot import (e.g. ``Expr_if``), or non-smooth operations
        (``abs``, ``floor``, ``ceil``, comparisons).
    """

    def __init__(self, model):
        objectives = list(model.component_data_objects(pyo.Objective, active=True))
        if len(objectives) != 1:
            raise IpoptModelError(
                f"Model '{model.name}' has {len(objectives)} active objectives; IPOPT needs exactly one"
                + (f" (active: {_names(objectives)})" if objectives else "") + ".")
        self.model = model
        self.objective = objectives[0]
        self.sense = 1.0 if self.objective.sense == pyo.minimize else -1.0
        self.timings = {}

        with tempfile.TemporaryDirectory(prefix="hevptm_ipopt_") as tmp:
            nl_path = os.path.join(tmp, "model.nl")
            t0 = time.perf_counter()
            with open(nl_path, "w", newline="") as stream:
                info = NLWriter().write(model, stream, symbolic_solver_labels=False,
                                        linear_presolve=False, scale_model=False)
            t1 = time.perf_counter()
            self._check_nl_info(model, info)
            builder = ca.NlpBuilder()
            try:
                builder.import_nl(nl_path, {})
            except RuntimeError as err:
                raise IpoptModelError(
                    f"CasADi could not import model '{model.name}' (unsupported expression; IPOPT "
                    f"needs smooth algebraic functions): {str(err).strip().splitlines()[-1]}") from err
            t2 = time.perf_counter()
        self.variables = list(info.variables)
        self.constraints = list(info.constraints)
        self.g_lb = np.asarray(builder.g_lb, dtype=float)
        self.g_ub = np.asarray(builder.g_ub, dtype=float)

        x_mx = ca.vertcat(*builder.x)
        g_mx = ca.vertcat(*builder.g) if builder.g else ca.MX(0, 1)
        expanded = ca.Function("nlp", [x_mx], [builder.f, g_mx]).expand()
        self.x = ca.SX.sym("x", x_mx.numel())
        self.f, self.g = expanded(self.x)
        self._check_smooth()
        self.lam_f = ca.SX.sym("lam_f")
        self.lam_g = ca.SX.sym("lam_g", self.g.numel())
        self.grad_f = ca.gradient(self.f, self.x)
        self.jac_g = ca.jacobian(self.g, self.x)
        lagrangian = self.lam_f * self.f + ca.dot(self.lam_g, self.g)
        self.hess_lag = ca.triu(ca.hessian(lagrangian, self.x)[0])
        self.timings.update(nl_write_s=t1 - t0, nl_import_s=t2 - t1,
                            derivatives_s=time.perf_counter() - t2)

    @staticmethod
    def _check_nl_info(model, info):
        discrete = [v for v in info.variables if not v.is_continuous()]
        if discrete:
            raise IpoptModelError(
                f"Model '{model.name}' has {len(discrete)} integer/binary variable(s): "
                f"{_names(discrete)}. IPOPT solves continuous NLPs only; fix them or relax them "
                "(TransformationFactory('core.relax_integer_vars')).")
        if info.external_function_libraries:
            raise IpoptModelError(
                f"Model '{model.name}' uses external functions "
                f"({', '.join(info.external_function_libraries)}); CasADi cannot import them.")
        if not info.variables:
            raise IpoptModelError(
                f"Model '{model.name}' has no free variables in its objective or constraints.")

    def _check_smooth(self):
        """Raise :class:`IpoptModelError` naming the rows that use non-smooth operations."""

        def bad_ops(expr):
            fun = ca.Function("check", [self.x], [expr])
            return {_NONSMOOTH_OPS[op] for op in map(fun.instruction_id, range(fun.n_instructions()))
                    if op in _NONSMOOTH_OPS}

        if not bad_ops(ca.vertcat(self.f, self.g)):
            return
        offenders = [f"objective '{self.objective.name}' ({', '.join(sorted(ops))})"
                     for ops in [bad_ops(self.f)] if ops]
        offenders += [f"constraint '{con.name}' ({', '.join(sorted(ops))})"
                      for i, con in enumerate(self.constraints) for ops in [bad_ops(self.g[i])] if ops]
        raise IpoptModelError(
            "IPOPT needs twice continuously differentiable functions, but these use non-smooth "
            f"operations: {'; '.join(offenders[:5])}"
            + (f" (and {len(offenders) - 5} more)" if len(offenders) > 5 else "")
            + ". Reformulate them smoothly (e.g. abs(x) -> sqrt(x**2 + eps), or split variables).")

    @property
    def n(self) -> int:
        """Number of free variables."""
        return len(self.variables)

    @property
    def m(self) -> int:
        """Number of constraints."""
        return len(self.constraints)

    def variable_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Current variable bounds read from the Pyomo model, in solver order.

        Variables fixed in Pyomo get equal bounds at their fixed value; missing bounds are
        ``∓inf``.

        Returns
        -------
        lb, ub : numpy.ndarray
            Lower and upper bounds, shape ``(n,)``.
        """
        lb = np.empty(self.n)
        ub = np.empty(self.n)
        for i, var in enumerate(self.variables):
            if var.fixed:
                lb[i] = ub[i] = var.value
            else:
                lo, hi = var.bounds
                lb[i] = -np.inf if lo is None else lo
                ub[i] = np.inf if hi is None else hi
        return lb, ub

    def initial_point(self) -> np.ndarray:
        """Current variable values in solver order (``None`` counts as 0)."""
        return np.array([0.0 if v.value is None else v.value for v in self.variables])


@dataclass
class IpoptOutcome:
    """Raw result of one IPOPT run, in solver order and IPOPT's minimisation-form signs.

    Attributes
    ----------
    x : numpy.ndarray
        Final primal iterate, shape ``(n,)``.
    objective : float
        Objective value of the Pyomo model (its own sense) at ``x``.
    lam_g : numpy.ndarray
        IPOPT constraint multipliers ``λ`` of ``min s f s.t. g_L <= g <= g_U``, shape ``(m,)``.
    z_l, z_u : numpy.ndarray
        IPOPT bound multipliers, both >= 0, shape ``(n,)``.
    return_status : str
        IPOPT's return status name, e.g. ``"Solve_Succeeded"``.
    iterations : int
        IPOPT iterations.
    solve_time_s : float
        Wall time of the IPOPT call [s].
    callback_time_s : float
        Wall time spent evaluating the NLP functions during it [s] (for ``cyipopt`` including the
        Python callback overhead).
    """

    x: np.ndarray
    objective: float
    lam_g: np.ndarray
    z_l: np.ndarray
    z_u: np.ndarray
    return_status: str
    iterations: int
    solve_time_s: float
    callback_time_s: float

    @property
    def status(self) -> tuple[SolverStatus, TerminationCondition]:
        """Pyomo solver status and termination condition."""
        return _STATUS_MAP.get(self.return_status, (SolverStatus.error, TerminationCondition.error))


def _ipopt_options(options: Mapping[str, Any], tee: bool, warm: bool) -> dict:
    """IPOPT options: quiet (or level 5 with ``tee``), warm-start options, then the user's."""
    merged = {"sb": "yes", "print_level": 5 if tee else 0}
    if warm:
        merged.update(WARM_START_OPTIONS)
    for key, value in options.items():
        if key in _NOT_IPOPT_OPTIONS:
            continue
        if isinstance(value, bool):
            value = "yes" if value else "no"
        elif isinstance(value, np.generic):
            value = value.item()
        merged[key] = value
    return merged


def _option_error(options: Mapping[str, Any], detail: str) -> ValueError:
    return ValueError(f"IPOPT did not accept the options {options}: {detail}. Check the option "
                      "name and its type (integer, number or string) in the IPOPT documentation.")


class _CasadiBackend:
    """CasADi ``nlpsol("ipopt")`` fed with the compiled derivative functions."""

    name = "casadi"

    def __init__(self, nlp: CompiledNlp):
        self._nlp = nlp
        p = ca.SX.sym("p", 0)
        self._problem = {"x": nlp.x, "p": p, "f": nlp.f, "g": nlp.g}
        self._functions = {
            "grad_f": ca.Function("nlp_grad_f", [nlp.x, p], [nlp.f, nlp.grad_f],
                                  ["x", "p"], ["f", "grad_f_x"]),
            "jac_g": ca.Function("nlp_jac_g", [nlp.x, p], [nlp.g, nlp.jac_g],
                                 ["x", "p"], ["g", "jac_g_x"]),
            "hess_lag": ca.Function("nlp_hess_l", [nlp.x, p, nlp.lam_f, nlp.lam_g], [nlp.hess_lag],
                                    ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"]),
        }
        self._solvers = {}  # one nlpsol per distinct IPOPT option set (its options are fixed)

    def prepare(self, options: dict):
        """The ``nlpsol`` for an IPOPT option set, built on first use (CasADi fixes options)."""
        key = tuple(sorted((k, repr(v)) for k, v in options.items()))
        if key not in self._solvers:
            try:
                self._solvers[key] = ca.nlpsol(
                    "hevptm_ipopt", "ipopt", self._problem,
                    {**self._functions, "print_time": False, "ipopt": options})
            except RuntimeError as err:
                raise _option_error(options, str(err).strip().splitlines()[-1]) from err
        return self._solvers[key]

    def solve(self, x0, lbx, ubx, multipliers, options) -> IpoptOutcome:
        """Run IPOPT; ``multipliers`` is ``(lam_g, z_l, z_u)`` for a warm start, else ``None``."""
        solver = self.prepare(options)
        args = {"x0": x0, "lbx": lbx, "ubx": ubx, "lbg": self._nlp.g_lb, "ubg": self._nlp.g_ub}
        if multipliers is not None:
            lam_g, z_l, z_u = multipliers
            args.update(lam_g0=lam_g, lam_x0=z_u - z_l)
        t0 = time.perf_counter()
        sol = solver(**args)
        elapsed = time.perf_counter() - t0
        stats = solver.stats()
        lam_x = sol["lam_x"].full().ravel()
        return IpoptOutcome(
            x=sol["x"].full().ravel(), objective=self._nlp.sense * float(sol["f"]),
            lam_g=sol["lam_g"].full().ravel(), z_l=np.maximum(-lam_x, 0.0), z_u=np.maximum(lam_x, 0.0),
            return_status=stats["return_status"], iterations=int(stats["iter_count"]),
            solve_time_s=elapsed,
            callback_time_s=sum(v for k, v in stats.items() if k.startswith("t_wall_nlp_")))


class _BufferedFunction:
    """A CasADi function evaluated in place on preallocated NumPy arrays.

    ``Function.buffer()`` avoids the per-call NumPy <-> DM conversions of ``Function.__call__``
    (about 0.1 ms for a 1,000-vector, ten times the evaluation itself).
    """

    def __init__(self, fun: ca.Function):
        self._buffer, self._trigger = fun.buffer()
        self._inputs = [np.zeros(fun.nnz_in(i)) for i in range(fun.n_in())]
        self.output = np.zeros(fun.nnz_out(0))
        for i, array in enumerate(self._inputs):
            self._buffer.set_arg(i, memoryview(array))
        self._buffer.set_res(0, memoryview(self.output))

    def __call__(self, *args) -> np.ndarray:
        """Evaluate at ``args``; returns the (reused) output array."""
        for array, arg in zip(self._inputs, args):
            array[:] = arg
        self._trigger()
        return self.output


class _CyipoptCallbacks:
    """``cyipopt`` problem object: compiled CasADi functions returning dense nonzero arrays."""

    def __init__(self, nlp: CompiledNlp):
        x = nlp.x
        self._f = _BufferedFunction(ca.Function("f", [x], [nlp.f]))
        self._grad = _BufferedFunction(ca.Function("grad_f", [x], [nlp.grad_f]))
        self._g = _BufferedFunction(ca.Function("g", [x], [nlp.g]))
        self._jac = _BufferedFunction(ca.Function("jac_g_nz", [x], [nlp.jac_g.nz[:]]))
        self._hess = _BufferedFunction(ca.Function("hess_lag_nz", [x, nlp.lam_f, nlp.lam_g],
                                                   [nlp.hess_lag.nz[:]]))
        self._jac_structure = tuple(map(np.asarray, nlp.jac_g.sparsity().get_triplet()))
        rows, cols = nlp.hess_lag.sparsity().get_triplet()
        self._hess_structure = (np.asarray(cols), np.asarray(rows))  # upper (r <= c) -> lower
        self.iterations = 0
        self.callback_time_s = 0.0

    def _timed(self, fun, *args) -> np.ndarray:
        t0 = time.perf_counter()
        out = fun(*args)
        self.callback_time_s += time.perf_counter() - t0
        return out

    def objective(self, x):
        return float(self._timed(self._f, x)[0])

    def gradient(self, x):
        return self._timed(self._grad, x)

    def constraints(self, x):
        return self._timed(self._g, x)

    def jacobian(self, x):
        return self._timed(self._jac, x)

    def jacobianstructure(self):
        return self._jac_structure

    def hessian(self, x, lagrange, obj_factor):
        return self._timed(self._hess, x, obj_factor, lagrange)

    def hessianstructure(self):
        return self._hess_structure

    def intermediate(self, alg_mod, iter_count, *_):
        self.iterations = iter_count


class _CyipoptBackend:
    """``cyipopt.Problem`` (Ipopt 3.14.11) over :class:`_CyipoptCallbacks`."""

    name = "cyipopt"

    def __init__(self, nlp: CompiledNlp):
        self._nlp = nlp
        self._callbacks = _CyipoptCallbacks(nlp)

    def prepare(self, options: dict) -> None:
        """Nothing to build ahead: a ``cyipopt.Problem`` holds its bounds, so each solve makes one."""

    def solve(self, x0, lbx, ubx, multipliers, options) -> IpoptOutcome:
        """Run IPOPT; ``multipliers`` is ``(lam_g, z_l, z_u)`` for a warm start, else ``None``."""
        nlp, callbacks = self._nlp, self._callbacks
        # A Problem holds its bounds, so it is re-created per solve (cheap; nothing is derived).
        problem = cyipopt.Problem(n=nlp.n, m=nlp.m, problem_obj=callbacks, lb=lbx, ub=ubx,
                                  cl=nlp.g_lb, cu=nlp.g_ub)
        for key, value in options.items():
            try:
                problem.add_option(key, value)
            except TypeError as err:
                raise _option_error(options, f"{key}={value!r} was rejected") from err
        callbacks.iterations, callbacks.callback_time_s = 0, 0.0
        warm = {} if multipliers is None else dict(zip(("lagrange", "zl", "zu"), multipliers))
        t0 = time.perf_counter()
        x, info = problem.solve(x0, **warm)
        elapsed = time.perf_counter() - t0
        problem.close()
        return IpoptOutcome(
            x=np.asarray(x), objective=nlp.sense * float(info["obj_val"]),
            lam_g=np.asarray(info["mult_g"]), z_l=np.asarray(info["mult_x_L"]),
            z_u=np.asarray(info["mult_x_U"]),
            return_status=IPOPT_RETURN_STATUS.get(int(info["status"]), f"Unknown_Status_{info['status']}"),
            iterations=callbacks.iterations, solve_time_s=elapsed,
            callback_time_s=callbacks.callback_time_s)


_BACKEND_CLASSES = {"casadi": _CasadiBackend, "cyipopt": _CyipoptBackend}


def _check_backend(name) -> str:
    if name not in _BACKEND_CLASSES:
        raise ValueError(f"Unknown IPOPT bridge backend {name!r}; choose one of {BACKENDS}.")
    return name


def ipopt_version(backend: str = BACKENDS[0]) -> tuple[int, int, int]:
    """Version ``(major, minor, release)`` of the Ipopt library a back-end uses."""
    if _check_backend(backend) == "cyipopt":
        return tuple(cyipopt.IPOPT_VERSION)
    lib = ctypes.CDLL(os.path.join(os.path.dirname(ca.__file__), "libipopt.so"))
    parts = [ctypes.c_int() for _ in range(3)]
    lib.GetIpoptVersion(*map(ctypes.byref, parts))
    return tuple(p.value for p in parts)


class IpoptSolutionLoader:
    """Loads one IPOPT result into its Pyomo model; attached to results as ``solution_loader``.

    :meth:`IpoptBridge.solve` loads optimal results itself (``load_solutions=True``).  A result
    that is not optimal (infeasible, iteration or time limit, ...) is never loaded automatically;
    call :meth:`load` to load the final iterate anyway.
    """

    def __init__(self, nlp: CompiledNlp, outcome: IpoptOutcome):
        self._nlp = nlp
        self.outcome = outcome

    def load(self) -> None:
        """Set variable values and fill the declared import suffixes of the model.

        Fills ``dual`` (constraints), ``ipopt_zL_out`` and ``ipopt_zU_out`` (variables) when the
        model declares them as import suffixes; see the module docstring for signs.
        """
        nlp, out = self._nlp, self.outcome
        for var, value in zip(nlp.variables, out.x.tolist()):
            var.set_value(value, skip_validation=True)
        for name, components, values in (
            ("dual", nlp.constraints, -nlp.sense * out.lam_g),
            ("ipopt_zL_out", nlp.variables, nlp.sense * out.z_l),
            ("ipopt_zU_out", nlp.variables, -nlp.sense * out.z_u),
        ):
            suffix = nlp.model.component(name)
            if isinstance(suffix, pyo.Suffix) and suffix.import_enabled():
                suffix.update(zip(components, values.tolist()))


class IpoptBridge:
    """Pyomo solver plugin ``SolverFactory("hevptm_ipopt")``: IPOPT through CasADi.

    Compiles the model (:class:`CompiledNlp`) on every :meth:`solve`; use
    :class:`PersistentIpopt` to compile once and re-solve.

    Parameters
    ----------
    backend : {"casadi", "cyipopt"}, optional
        Default back-end (stored as ``options["backend"]``); default ``"casadi"``.
    options : mapping, optional
        Initial IPOPT options.

    Attributes
    ----------
    options : pyomo.common.collections.Bunch
        IPOPT options passed through verbatim (``max_iter``, ``tol``, ``print_level``,
        ``max_wall_time``, ...; booleans become ``"yes"``/``"no"``), plus the bridge's own key
        ``"backend"``.  With the ``cyipopt`` back-end, option values must have IPOPT's type
        (``max_iter=10``, not ``10.0``).  ``sb="yes"`` (no banner) is set by default.
    """

    name = "hevptm_ipopt"

    def __init__(self, backend: str = BACKENDS[0], options: Mapping[str, Any] | None = None):
        self.options = Bunch(backend=_check_backend(backend), **(options or {}))

    def available(self, exception_flag: bool = True) -> bool:
        """Always ``True``: both back-ends ship as Python wheels."""
        return True

    def license_is_valid(self) -> bool:
        """Always ``True`` (IPOPT is open source)."""
        return True

    def warm_start_capable(self) -> bool:
        """``False``: a one-off solve starts from the model's variable values."""
        return False

    def version(self) -> tuple[int, int, int]:
        """Ipopt library version of the selected back-end."""
        return ipopt_version(self.options["backend"])

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def solve(self, model, *, tee: bool = False, load_solutions: bool = True,
              options: Mapping[str, Any] | None = None, backend: str | None = None) -> SolverResults:
        """Compile ``model`` and solve it with IPOPT from its current variable values.

        Parameters
        ----------
        model : pyomo.core.base.block.BlockData
            The model; see :class:`CompiledNlp` for what is supported.
        tee : bool
            Show IPOPT's iteration log (``print_level`` 5 unless set in the options).
        load_solutions : bool
            Load values and suffixes into the model if the result is optimal (or a feasible point
            was requested and found).  Other results are never loaded automatically; use
            ``results.solution_loader.load()``.
        options : mapping, optional
            IPOPT options for this call, overriding :attr:`options`.
        backend : {"casadi", "cyipopt"}, optional
            Back-end for this call, overriding ``options["backend"]``.

        Returns
        -------
        pyomo.opt.SolverResults
            See :meth:`_results`.
        """
        t0 = time.perf_counter()
        backend_name, ipopt_options = self._resolve(options, backend, tee, warm=False)
        nlp = CompiledNlp(model)
        solver = _BACKEND_CLASSES[backend_name](nlp)
        setup_s = time.perf_counter() - t0
        lbx, ubx = nlp.variable_bounds()
        outcome = solver.solve(np.clip(nlp.initial_point(), lbx, ubx), lbx, ubx, None, ipopt_options)
        return self._results(nlp, outcome, backend_name, load_solutions, setup_s, t0)

    def _resolve(self, options, backend, tee, warm) -> tuple[str, dict]:
        """Back-end name and the IPOPT option dictionary of one call."""
        merged = {**self.options, **(options or {})}
        name = _check_backend(backend if backend is not None else merged["backend"])
        return name, _ipopt_options(merged, tee, warm)

    def _results(self, nlp, outcome, backend_name, load_solutions, setup_s, t0) -> SolverResults:
        """Pyomo results of one solve; loads the solution if asked and loadable.

        The ``solver`` section carries ``status``, ``termination_condition``, ``message`` and
        ``return_status`` (IPOPT's status name), ``iterations``, ``backend``, and times [s]:
        ``wallclock_time`` (whole call), ``setup_time`` (compilation/back-end set-up),
        ``ipopt_time`` (the IPOPT call) and ``callback_time`` (function evaluations within it).
        ``results.problem`` has sizes, sense and the objective value as the bound in the
        direction of optimisation; ``results.solution_loader`` is an :class:`IpoptSolutionLoader`.
        """
        status, condition = outcome.status
        loader = IpoptSolutionLoader(nlp, outcome)
        loaded = load_solutions and condition in _LOADABLE
        if loaded:
            loader.load()
        elif load_solutions:
            logger.warning("IPOPT returned %s on model '%s'; the solution was not loaded (call "
                           "results.solution_loader.load() to load the final iterate).",
                           outcome.return_status, nlp.model.name)
        results = SolverResults()
        problem = results.problem
        problem.name = nlp.model.name
        problem.number_of_variables = nlp.n
        problem.number_of_constraints = nlp.m
        problem.number_of_objectives = 1
        problem.sense = nlp.objective.sense
        if condition in _LOADABLE:
            if nlp.sense > 0:
                problem.upper_bound = outcome.objective
            else:
                problem.lower_bound = outcome.objective
        info = results.solver
        info.name = f"{self.name} ({backend_name} backend)"
        info.status = status
        info.termination_condition = condition
        info.message = info.return_status = outcome.return_status
        info.iterations = outcome.iterations
        info.backend = backend_name
        info.setup_time = setup_s
        info.ipopt_time = outcome.solve_time_s
        info.callback_time = outcome.callback_time_s
        info.wallclock_time = time.perf_counter() - t0
        results.solution_loader = loader
        return results


class PersistentIpopt(IpoptBridge):
    """Persistent IPOPT bridge for receding-horizon use: compile once, re-solve with new bounds.

    Registered as ``SolverFactory("hevptm_ipopt_persistent")``.  :meth:`set_instance` writes the
    NL file, derives the CasADi functions and sets up the back-end once.  Each :meth:`solve`
    then only reads the variable bounds from the model (fast gather in solver order; a variable
    fixed with ``fix()`` counts as equal bounds), warm-starts IPOPT from the previous successful
    solution (primal and dual), solves and loads the result.  Changes to ``Param`` values,
    constraint expressions or bounds, or to which components are active are **not** seen: model
    the quantities that change between solves (initial state, preview) as ``Var`` with equal
    bounds.

    Parameters
    ----------
    model : pyomo.core.base.block.BlockData, optional
        If given, :meth:`set_instance` is called with it.
    backend : {"casadi", "cyipopt"}, optional
        Default back-end, as for :class:`IpoptBridge`.
    options : mapping, optional
        Initial IPOPT options.
    """

    name = "hevptm_ipopt_persistent"

    def __init__(self, model=None, backend: str = BACKENDS[0],
                 options: Mapping[str, Any] | None = None):
        super().__init__(backend=backend, options=options)
        self._nlp = None
        self._backends = {}
        self._warm = None
        self.setup_time_s = 0.0
        if model is not None:
            self.set_instance(model)

    def warm_start_capable(self) -> bool:
        """``True``: re-solves start from the previous primal-dual solution."""
        return True

    @property
    def compiled(self) -> CompiledNlp:
        """The compiled instance (raises if :meth:`set_instance` was not called)."""
        if self._nlp is None:
            raise RuntimeError(f"{type(self).__name__}: call set_instance(model) before solve().")
        return self._nlp

    def set_instance(self, model) -> None:
        """Compile ``model`` and set up the default back-end; forgets any warm start.

        The back-end is prepared for cold and warm solves with the current :attr:`options`
        (other option sets, e.g. from ``tee`` or per-call options, are prepared on first use).
        """
        t0 = time.perf_counter()
        self._nlp = CompiledNlp(model)
        self._backends = {}
        self._warm = None
        for warm in (False, True):
            name, ipopt_options = self._resolve(None, None, False, warm)
            self._backend(name).prepare(ipopt_options)
        self.setup_time_s = time.perf_counter() - t0

    def _backend(self, name):
        if name not in self._backends:
            self._backends[name] = _BACKEND_CLASSES[name](self._nlp)
        return self._backends[name]

    def reset_warm_start(self) -> None:
        """Make the next solve start from the model's variable values (cold start)."""
        self._warm = None

    def solve(self, model=None, *, tee: bool = False, load_solutions: bool = True,
              options: Mapping[str, Any] | None = None, backend: str | None = None,
              warm_start: bool = True) -> SolverResults:
        """Re-solve the instance with the model's current variable bounds.

        Parameters
        ----------
        model : optional
            Must be the instance given to :meth:`set_instance`, if passed (Pyomo convention).
        tee, load_solutions, options, backend
            As for :meth:`IpoptBridge.solve`.
        warm_start : bool
            Start from the previous successful solution (primal and multipliers) with
            :data:`WARM_START_OPTIONS`; otherwise, or if there is none yet, start from the
            model's variable values.

        Returns
        -------
        pyomo.opt.SolverResults
            As for :meth:`IpoptBridge.solve`; ``setup_time`` is 0 (see :attr:`setup_time_s`).
        """
        t0 = time.perf_counter()
        nlp = self.compiled
        if model is not None and model is not nlp.model:
            raise ValueError(f"{type(self).__name__}.solve() got a model other than the instance; "
                             "call set_instance(model) first.")
        warm = self._warm if warm_start else None
        backend_name, ipopt_options = self._resolve(options, backend, tee, warm is not None)
        solver = self._backend(backend_name)
        setup_s = time.perf_counter() - t0
        lbx, ubx = nlp.variable_bounds()
        if warm is None:
            x0, multipliers = nlp.initial_point(), None
        else:
            x0, multipliers = warm.x, (warm.lam_g, warm.z_l, warm.z_u)
        outcome = solver.solve(np.clip(x0, lbx, ubx), lbx, ubx, multipliers, ipopt_options)
        if outcome.status[1] in _LOADABLE:
            self._warm = outcome
        return self._results(nlp, outcome, backend_name, load_solutions, setup_s, t0)


SolverFactory.register(IpoptBridge.name, doc="IPOPT via CasADi with exact derivatives "
                       "(hevptm; backends casadi/cyipopt)")(IpoptBridge)
SolverFactory.register(PersistentIpopt.name, doc="Persistent IPOPT via CasADi for "
                       "receding-horizon re-solves (hevptm)")(PersistentIpopt)
