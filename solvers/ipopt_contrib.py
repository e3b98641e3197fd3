"""IPOPT through CasADi on Pyomo's new solver interface (``pyomo.contrib.solver``).

The same route as the legacy plugins of :mod:`~hevptm.solvers.ipopt_bridge` — Pyomo model → NL
file → CasADi (:class:`~hevptm.solvers.ipopt_nlp.CompiledNlp`) → IPOPT on the ``casadi`` or
``cyipopt`` back-end (:mod:`~hevptm.solvers.ipopt_backends`) — with the new interface's
configuration, results and solution loader.  Registered with
``pyomo.contrib.solver.common.factory.SolverFactory``:

``SolverFactory("hevptm_ipopt")`` — :class:`IpoptContrib`
    A ``SolverBase``: compiles the model on every :meth:`~IpoptContrib.solve`.
``SolverFactory("hevptm_ipopt_persistent")`` — :class:`PersistentIpoptContrib`
    A ``PersistentSolverBase``: compiles once, re-solves after bound changes with a warm start,
    and recompiles when the model's structure, a parameter or a fixed variable changed.

Pyomo's factory also registers each class with the legacy ``pyomo.environ.SolverFactory``
(through its ``LegacySolverWrapper``) under ``"hevptm_ipopt_v2"`` and
``"hevptm_ipopt_persistent_v2"``, as Pyomo does for its ``"ipopt_v2"``; the legacy names
``"hevptm_ipopt"`` and ``"hevptm_ipopt_persistent"`` stay the plugins of
:mod:`~hevptm.solvers.ipopt_bridge`.

Usage
-----
::

    import hevptm.solvers  # registers the plugins
    from pyomo.contrib.solver.common.factory import SolverFactory
    opt = SolverFactory("hevptm_ipopt")           # backend="cyipopt" for the other back-end
    results = opt.solve(model, tee=True, time_limit=10, solver_options={"max_iter": 200})
    results.termination_condition, results.incumbent_objective
    results.solution_loader.get_duals()

Configuration (``opt.config`` or keywords of ``solve``)
    The interface's ``tee`` (streams or loggers; the IPOPT log at ``print_level`` 5 unless set),
    ``load_solutions``, ``raise_exception_on_nonoptimal_result``, ``symbolic_solver_labels``,
    ``time_limit`` [s] (IPOPT ``max_wall_time`` unless ``max_wall_time``/``max_cpu_time`` are in
    ``solver_options``), ``solver_options`` (any IPOPT option, passed through), ``timer``; plus
    ``backend`` (``"casadi"``, default, or ``"cyipopt"``) and ``writer_config`` (the NL writer's
    options, with its defaults as for Pyomo's ``ipopt`` except ``linear_presolve`` and
    ``scale_model``, which must stay ``False``: the compiled NLP reads every variable's bounds and
    value from the model; a trivially infeasible constraint found by the writer ends the solve as
    ``provenInfeasible``).  ``threads`` and ``working_dir`` have
    no effect (IPOPT's MUMPS runs single-threaded; no solver files are written), with a warning.

Results
    ``termination_condition`` and ``solution_status`` from IPOPT's return status
    (:data:`CONTRIB_STATUSES`), ``incumbent_objective`` for a feasible or optimal result,
    ``objective_bound`` ``-inf`` for a minimisation and ``inf`` for a maximisation (the
    interface's value for a solver that proves no bound: IPOPT is a local solver; ``None``
    without an objective), ``solver_name``,
    ``solver_version`` (the back-end's Ipopt), ``solver_log`` (the captured IPOPT output),
    ``timing_info`` (``start_timestamp``, ``wall_time``, ``compile_time``, ``ipopt_time``,
    ``callback_time`` [s] and the ``timer``), ``extra_info`` (``iteration_count``,
    ``return_status``, ``solver_message``, ``backend``) and ``solution_loader``
    (:class:`BridgeSolutionLoader`: ``load_vars``, ``get_vars``, ``get_duals``,
    ``get_reduced_costs``, ``load_import_suffixes``).  An infeasible, iteration- or time-limited
    result carries IPOPT's final iterate, as from Pyomo's ``ipopt``; unbounded and error results
    carry none.  Duals follow Pyomo's convention (``d objective* / d rhs``), reduced costs are the
    bound multiplier of the active bound, both as from Pyomo's ``ipopt``
    (:mod:`~hevptm.solvers.ipopt_results`).
"""

from __future__ import annotations

import datetime
import io
import logging
import time
from typing import Sequence

import casadi as ca
import numpy as np
from pyomo.common.collections import ComponentMap
from pyomo.common.config import ConfigValue, In
from pyomo.common.tee import TeeStream, capture_output
from pyomo.common.timing import HierarchicalTimer
from pyomo.contrib.solver.common.base import Availability, PersistentSolverBase, SolverBase
from pyomo.contrib.solver.common.config import PersistentSolverConfig, SolverConfig
from pyomo.contrib.solver.common.factory import SolverFactory
from pyomo.contrib.solver.common.results import Results, SolutionStatus, TerminationCondition
from pyomo.contrib.solver.common.solution_loader import NoSolutionSolutionLoader, SolutionLoader
from pyomo.contrib.solver.common.util import (NoOptimalSolutionError, NoSolutionError,
                                             get_objective)
from pyomo.core.base.block import BlockData
from pyomo.common.errors import InfeasibleConstraintException
from pyomo.core.base.constraint import Constraint
from pyomo.core.base.expression import Expression
from pyomo.core.staleflag import StaleFlagManager
from pyomo.repn.ampl import TOL
from pyomo.repn.plugins.nl_writer import NLWriter

from .ipopt_backends import BACKENDS, IpoptOutcome, ipopt_version, make_backend
from .ipopt_bridge import changed_constants, record_constants, run_options
from .ipopt_nlp import CompiledNlp, component_names, model_label
from .ipopt_results import suffix_values

__all__ = ["BridgeSolutionLoader", "CONTRIB_STATUSES", "IpoptContrib", "PersistentIpoptContrib"]

logger = logging.getLogger(__name__)

TC, SS = TerminationCondition, SolutionStatus

#: IPOPT return status -> (termination condition, solution status) of the new interface.  As
#: Pyomo's ``ipopt`` maps the AMPL solve codes Ipopt writes for them
#: (``pyomo.contrib.solver.solvers.asl_sol_reader.asl_solve_code_to_solution_status``), with
#: time limits as ``maxTimeLimit`` (Pyomo's reports every limit as ``iterationLimit``), a user stop
#: as ``interrupted`` and a too-small search direction as ``minStepLength``.  A solution status
#: other than ``noSolution`` means the results carry IPOPT's final iterate.
CONTRIB_STATUSES = {
    "Solve_Succeeded": (TC.convergenceCriteriaSatisfied, SS.optimal),
    "Solved_To_Acceptable_Level": (TC.convergenceCriteriaSatisfied, SS.optimal),
    "Feasible_Point_Found": (TC.convergenceCriteriaSatisfied, SS.optimal),
    "Infeasible_Problem_Detected": (TC.locallyInfeasible, SS.infeasible),
    "Diverging_Iterates": (TC.unbounded, SS.noSolution),
    "Maximum_Iterations_Exceeded": (TC.iterationLimit, SS.unknown),
    "Maximum_CpuTime_Exceeded": (TC.maxTimeLimit, SS.unknown),
    "Maximum_WallTime_Exceeded": (TC.maxTimeLimit, SS.unknown),
    "User_Requested_Stop": (TC.interrupted, SS.unknown),
    "Search_Direction_Becomes_Too_Small": (TC.minStepLength, SS.noSolution),
}
_ERROR_STATUS = (TC.error, SS.noSolution)

# NL-writer options the compiled NLP relies on: bounds and values are read from the model's
# variables in NL order, so no variable may be presolved away or scaled.
_FIXED_WRITER_OPTIONS = ("linear_presolve", "scale_model")


def _declare_bridge_options(config) -> None:
    """Add the bridge's options (``backend``, ``writer_config``) to an interface config."""
    config.declare("backend", ConfigValue(
        domain=In(BACKENDS), default=BACKENDS[0],
        description="IPOPT back-end: 'casadi' (CasADi's nlpsol, Ipopt 3.14.19) or 'cyipopt'."))
    writer = NLWriter.CONFIG()
    for key in _FIXED_WRITER_OPTIONS:
        writer.get(key).set_default_value(False)
        writer[key] = False
    config.declare("writer_config", writer)


class IpoptContribConfig(SolverConfig):
    """Configuration of :class:`IpoptContrib`: Pyomo's ``SolverConfig`` plus ``backend`` and
    ``writer_config``."""

    def __init__(self, description=None, doc=None, implicit=False, implicit_domain=None,
                 visibility=0):
        super().__init__(description=description, doc=doc, implicit=implicit,
                         implicit_domain=implicit_domain, visibility=visibility)
        _declare_bridge_options(self)


class PersistentIpoptContribConfig(PersistentSolverConfig):
    """Configuration of :class:`PersistentIpoptContrib`: Pyomo's ``PersistentSolverConfig``
    plus ``backend``, ``writer_config`` and ``warmstart``."""

    def __init__(self, description=None, doc=None, implicit=False, implicit_domain=None,
                 visibility=0):
        super().__init__(description=description, doc=doc, implicit=implicit,
                         implicit_domain=implicit_domain, visibility=visibility)
        _declare_bridge_options(self)
        self.warmstart = self.declare("warmstart", ConfigValue(
            domain=bool, default=True,
            description="Start a re-solve from the previous optimal primal-dual solution."))


class BridgeSolutionLoader(SolutionLoader):
    """Solution loader of one IPOPT result (its final iterate) for Pyomo's new interface.

    Parameters
    ----------
    model : BlockData
    nlp : CompiledNlp
    outcome : IpoptOutcome
    """

    def __init__(self, model, nlp: CompiledNlp, outcome: IpoptOutcome):
        self._pyomo_model = model
        self._nlp = nlp
        self._outcome = outcome
        self._valid = True

    def invalidate(self) -> None:
        """Mark the loader stale (a persistent solver re-solved); its getters then raise."""
        self._valid = False

    def _check_valid(self) -> None:
        if not self._valid:
            raise RuntimeError("The results in the solver are no longer valid (it solved again).")

    def _suffix(self, name):
        self._check_valid()
        return suffix_values(self._nlp, self._outcome)[name]

    def get_number_of_solutions(self) -> int:
        return 1

    def get_vars(self, vars_to_load: Sequence | None = None) -> ComponentMap:
        self._check_valid()
        values = ComponentMap(zip(self._nlp.variables, self._outcome.x.tolist()))
        return values if vars_to_load is None else _select(values, vars_to_load, "variable")

    def load_vars(self, vars_to_load: Sequence | None = None) -> None:
        """Set the model's variables (all free variables of the NLP, or ``vars_to_load``)."""
        if vars_to_load is not None:
            return super().load_vars(vars_to_load)
        self._check_valid()
        for var, value in zip(self._nlp.variables, self._outcome.x.tolist()):
            if not var.fixed:
                var.set_value(value, skip_validation=True)
        StaleFlagManager.mark_all_as_stale(delayed=True)

    def get_duals(self, cons_to_load: Sequence | None = None) -> dict:
        constraints, values = self._suffix("dual")
        duals = dict(zip(constraints, values))
        return duals if cons_to_load is None else _select(duals, cons_to_load, "constraint")

    def get_reduced_costs(self, vars_to_load: Sequence | None = None) -> ComponentMap:
        """Bound multiplier of each variable: that of the lower bound unless the upper bound's is
        larger in magnitude (as from Pyomo's ``ipopt``)."""
        variables, z_l = self._suffix("ipopt_zL_out")
        _, z_u = self._suffix("ipopt_zU_out")
        rc = ComponentMap((v, hi if abs(hi) > abs(lo) else lo) for v, lo, hi in zip(variables, z_l, z_u))
        return rc if vars_to_load is None else _select(rc, vars_to_load, "variable")

    def load_import_suffixes(self) -> None:
        """Clear the model's import suffixes; fill ``dual``, ``rc``, ``ipopt_zL_out``, ``ipopt_zU_out``."""
        suffixes = self._collect_and_clear_import_suffixes()
        if "dual" in suffixes:
            suffixes["dual"].update(self.get_duals())
        if "rc" in suffixes:
            suffixes["rc"].update(self.get_reduced_costs())
        for name in ("ipopt_zL_out", "ipopt_zU_out"):
            if name in suffixes:
                suffixes[name].update(zip(*self._suffix(name)))


def _select(values, components, kind: str):
    missing = [c for c in components if c not in values]
    if missing:
        raise ValueError(f"{component_names(missing)}: not a {kind} of the solved NLP (the free "
                         f"{kind}s of the model's active objective and constraints).")
    return type(values)((c, values[c]) for c in components)


def _check_config(solver, model, config) -> None:
    """One-line errors for a model or option the bridge cannot take; warnings for no-ops."""
    if not isinstance(model, BlockData):
        raise ValueError(f"{solver.name} (pyomo.contrib.solver interface) solves a Pyomo "
                         f"ConcreteModel or Block, got {type(model).__name__} (pyomo.kernel models: "
                         "use pyomo.environ.SolverFactory('hevptm_ipopt')).")
    for key in _FIXED_WRITER_OPTIONS:
        if config.writer_config[key]:
            raise ValueError(f"{solver.name}: writer_config.{key}=True is not supported (allowed: "
                             "False); the compiled NLP reads bounds and values of every variable "
                             "from the model, unpresolved and unscaled.")
    if config.time_limit is not None and not config.time_limit > 0:
        raise ValueError(f"{solver.name}: time_limit must be a positive number of seconds, got "
                         f"{config.time_limit!r}.")
    if config.threads not in (None, 1):
        logger.warning("%s: threads=%s has no effect (IPOPT with MUMPS runs single-threaded).",
                       solver.name, config.threads)
    if config.working_dir is not None:
        logger.warning("%s: working_dir has no effect (no solver files are written).", solver.name)


def _constraint_exprs(model) -> dict:
    """Active constraints of a model -> their expression objects (compared by identity)."""
    return {c: c.expr for c in model.component_data_objects(Constraint, active=True, descend_into=True)}


def _named_exprs(model) -> dict:
    """Named ``Expression`` components of a model: id -> (component, its expression object)."""
    return {id(e): (e, e.expr) for e in model.component_data_objects(Expression, descend_into=True)}


def _compile(model, config) -> CompiledNlp:
    options = dict(config.writer_config.value())
    options["symbolic_solver_labels"] = bool(config.symbolic_solver_labels)
    return CompiledNlp(model, writer_options=options)


def _run_ipopt(backend, nlp: CompiledNlp, config, x0, multipliers, bounds=None):
    """Run IPOPT from ``x0`` within ``bounds`` (default: the model's current variable bounds);
    returns the outcome and its log."""
    streams = list(config.tee)
    options = run_options(config.solver_options.value(), bool(streams), multipliers is not None,
                          config.time_limit, None, limit_name="time_limit")
    lbx, ubx = nlp.variable_bounds() if bounds is None else bounds
    start = np.clip(x0, lbx, ubx)
    if int(options.get("print_level", 0)) == 0 and not streams:
        return backend.solve(start, lbx, ubx, multipliers, options), ""
    log = io.StringIO()
    with capture_output(TeeStream(log, *streams), capture_fd=True):
        outcome = backend.solve(start, lbx, ubx, multipliers, options)
    return outcome, log.getvalue()


def _base_results(solver, model, config, termination, status, message, log) -> Results:
    results = Results()
    results.solver_name = solver.name
    results.solver_version = ipopt_version(config.backend)
    results.termination_condition = termination
    results.solution_status = status
    results.solver_log = log
    results.solver_config = config
    results.extra_info.solver_message = message
    results.extra_info.backend = config.backend
    if status == SS.noSolution:
        results.solution_loader = NoSolutionSolutionLoader(model, message + "; no solution.")
    return results


def _deliver(results: Results, config, message: str) -> Results:
    """Raise or load per ``raise_exception_on_nonoptimal_result`` and ``load_solutions``."""
    if config.raise_exception_on_nonoptimal_result and results.solution_status != SS.optimal:
        raise NoOptimalSolutionError(f"{message}: {results.termination_condition.name} (set "
                                     "raise_exception_on_nonoptimal_result=False to get the results).")
    if config.load_solutions:
        if results.solution_status == SS.noSolution:
            raise NoSolutionError(f"{message}: no solution to load (set load_solutions=False to "
                                  "get the results).")
        results.solution_loader.load_solution()
    return results


def _results(solver, model, nlp: CompiledNlp, outcome: IpoptOutcome, config, log: str) -> Results:
    """The new interface's results of one IPOPT run (loaded or raised per ``config``)."""
    termination, status = CONTRIB_STATUSES.get(outcome.return_status, _ERROR_STATUS)
    message = f"IPOPT returned {outcome.return_status} on model '{model_label(model)}'"
    results = _base_results(solver, model, config, termination, status, message, log)
    if status != SS.noSolution:
        results.solution_loader = BridgeSolutionLoader(model, nlp, outcome)
    if nlp.objective is not None:
        # the interface's value for a solver that proves no bound (IPOPT is a local solver)
        results.objective_bound = -np.inf if nlp.sense > 0 else np.inf
        if status in (SS.feasible, SS.optimal):
            results.incumbent_objective = float(outcome.objective)
    results.extra_info.iteration_count = outcome.iterations
    results.extra_info.return_status = outcome.return_status
    results.timing_info.ipopt_time = outcome.solve_time_s
    results.timing_info.callback_time = outcome.callback_time_s
    return _deliver(results, config, message)


def _infeasible_results(solver, model, config, err: InfeasibleConstraintException) -> Results:
    """Results of a model the NL writer found infeasible (a violated constraint on constants)."""
    message = (f"Model '{model_label(model)}' has a trivially infeasible constraint (no free "
               f"variables): {str(err).strip().splitlines()[0]}")
    results = _base_results(solver, model, config, TC.provenInfeasible, SS.noSolution, message, "")
    results.extra_info.iteration_count = 0
    return _deliver(results, config, message)


def _finish(results: Results, t0: float, start_timestamp, compile_s: float, timer) -> Results:
    results.timing_info.start_timestamp = start_timestamp
    results.timing_info.compile_time = compile_s
    results.timing_info.timer = timer
    results.timing_info.wall_time = time.perf_counter() - t0
    return results


class IpoptContrib(SolverBase):
    """``pyomo.contrib.solver`` interface ``SolverFactory("hevptm_ipopt")``: IPOPT via CasADi.

    Compiles the model (:class:`~hevptm.solvers.ipopt_nlp.CompiledNlp`) on every :meth:`solve`
    and starts IPOPT from the variables' current values (``None`` as 0, clipped to the bounds).
    Options and results: see the module docstring.
    """

    CONFIG = IpoptContribConfig()

    def available(self) -> Availability:
        """``FullLicense``: both back-ends ship as Python wheels."""
        return Availability.FullLicense

    def version(self) -> tuple[int, int, int]:
        """Ipopt library version of the configured back-end, ``(major, minor, release)``."""
        return ipopt_version(self.config.backend)

    def solve(self, model, **kwds) -> Results:
        """Solve ``model``; keywords override :attr:`config` for this call."""
        t0 = time.perf_counter()
        start_timestamp = datetime.datetime.now(datetime.timezone.utc)
        config = self.config(value=kwds, preserve_implicit=True)
        timer = config.timer = config.timer or HierarchicalTimer()
        _check_config(self, model, config)
        StaleFlagManager.mark_all_as_stale()
        timer.start("compile")
        try:
            nlp = _compile(model, config)
        except InfeasibleConstraintException as err:
            timer.stop("compile")
            return _finish(_infeasible_results(self, model, config, err), t0, start_timestamp,
                           time.perf_counter() - t0, timer)
        backend = make_backend(config.backend, nlp)
        timer.stop("compile")
        compile_s = time.perf_counter() - t0
        timer.start("ipopt")
        outcome, log = _run_ipopt(backend, nlp, config, nlp.initial_point(), None)
        timer.stop("ipopt")
        return _finish(_results(self, model, nlp, outcome, config, log), t0, start_timestamp,
                       compile_s, timer)


class PersistentIpoptContrib(IpoptContrib, PersistentSolverBase):
    """``pyomo.contrib.solver`` persistent interface ``SolverFactory("hevptm_ipopt_persistent")``.

    :meth:`set_instance` (or the first :meth:`solve` of a model) compiles the model once.  A
    re-solve reads the variables' current bounds (a variable fixed with ``fix()`` counts as equal
    bounds) and, with ``warmstart`` (default), starts from the previous optimal primal-dual
    solution — the fast path of a receding horizon, whose changing data are variables with equal
    bounds.  Everything else that a change of the model can reach recompiles the NLP before the
    next solve (compilation, not IPOPT, is then the cost, and the warm start is dropped):

    * detected on every solve per ``config.auto_updates``: active constraints added, removed or
      given a new expression (``check_for_new_or_removed_constraints``, ``update_constraints``), a
      new active objective or a new objective expression or sense (``check_for_new_objective``,
      ``update_objective``), a parameter the NLP uses that changed value (``update_parameters``),
      a variable fixed at compilation that was unfixed or given a new value (``update_vars``), a
      named ``Expression`` of the model given a new expression (``update_named_expressions``);
    * declared: :meth:`add_constraints`, :meth:`remove_constraints`, :meth:`add_block`,
      :meth:`remove_block`, :meth:`set_objective`, :meth:`add_variables`,
      :meth:`remove_variables`, :meth:`add_parameters`, :meth:`remove_parameters`, and
      :meth:`update_parameters` / :meth:`update_variables` when the change is one the NLP uses.

    The compiled NLP always mirrors the model's active components: a constraint passed to
    :meth:`remove_constraints` must be deactivated or deleted from the model first, and the
    objective passed to :meth:`set_objective` must be its active objective.  A constraint all of
    whose variables are fixed (or have equal bounds) at a re-solve and that is violated ends the
    solve as ``provenInfeasible`` without a solution, as when the NL writer finds it constant.
    """

    CONFIG = PersistentIpoptContribConfig()

    def __init__(self, **kwds):
        super().__init__(**kwds)
        self._model = None
        self._nlp = None
        self._backends = {}
        self._warm = None
        self._dirty = False
        self._loader = None
        self._snapshot = None
        self._constants = ([], [])
        self._jac_rows = self._jac_cols = self._g_fun = None

    # --- instance -------------------------------------------------------------------------------

    def set_instance(self, model) -> None:
        """Compile ``model`` with the active configuration; forgets any warm start."""
        config = self._active_config
        _check_config(self, model, config)
        self._invalidate()
        self._model = None
        self._nlp = _compile(model, config)
        self._model = model
        self._backends = {}
        self._warm = None
        self._dirty = False
        self._snapshot = self._structure(model)
        self._jac_rows = self._jac_cols = self._g_fun = None
        backend = self._backend(config.backend)
        for warm in (False, True):  # CasADi builds one nlpsol per option set: both ahead of solves
            backend.prepare(run_options(config.solver_options.value(), bool(config.tee), warm,
                                        config.time_limit, None, limit_name="time_limit"))
        self._constants = record_constants(model)

    @staticmethod
    def _structure(model):
        """What a recompilation depends on: active constraints with their expressions, the
        active objective with its expression and sense, the model's named expressions."""
        obj = get_objective(model)
        return (_constraint_exprs(model), obj, None if obj is None else (obj.expr, obj.sense),
                _named_exprs(model))

    def _backend(self, name: str):
        if name not in self._backends:
            self._backends[name] = make_backend(name, self._nlp)
        return self._backends[name]

    def _require_instance(self, who: str) -> None:
        if self._nlp is None:
            raise RuntimeError(f"{self.name}.{who}(): call set_instance(model) or solve(model) first.")

    def _invalidate(self) -> None:
        if self._loader is not None:
            self._loader.invalidate()
        self._loader = None

    # --- updates --------------------------------------------------------------------------------

    def update(self, config=None) -> None:
        """Detect the model changes that ``config.auto_updates`` asks for (see the class docstring)."""
        self._require_instance("update")
        auto = (config or self._active_config).auto_updates
        if self._dirty:
            return
        cons, obj, obj_key, named = self._snapshot
        if auto.check_for_new_or_removed_constraints or auto.update_constraints:
            current = _constraint_exprs(self._model)
            if auto.check_for_new_or_removed_constraints and current.keys() != cons.keys():
                self._dirty = True
            elif auto.update_constraints and any(
                    current.get(c, expr) is not expr for c, expr in cons.items()):
                self._dirty = True
        if not self._dirty and (auto.check_for_new_objective or auto.update_objective):
            current_obj = get_objective(self._model)
            if auto.check_for_new_objective and current_obj is not obj:
                self._dirty = True
            elif (auto.update_objective and current_obj is obj and obj is not None
                  and (obj.expr is not obj_key[0] or obj.sense != obj_key[1])):
                self._dirty = True
        if not self._dirty and auto.update_named_expressions:
            current = _named_exprs(self._model)
            self._dirty = current.keys() != named.keys() or any(
                current[key][1] is not expr for key, (_, expr) in named.items())
        if not self._dirty and (auto.update_parameters or auto.update_vars):
            self._check_constants(params=auto.update_parameters, variables=auto.update_vars)

    def _check_constants(self, params: bool = True, variables: bool = True) -> None:
        """Recompile before the next solve if a constant of the NLP that it uses changed."""
        fixed, values = self._constants
        constants = (fixed if variables else [], values if params else [])
        changed, stale = changed_constants(self._nlp, constants)
        if stale:
            self._dirty = True
        elif changed:  # changes the NLP does not use: remember the new values
            self._constants = record_constants(self._model)

    def update_parameters(self) -> None:
        """Take the model's current parameter values (a change the NLP uses recompiles it)."""
        self._require_instance("update_parameters")
        self._check_constants(params=True, variables=False)

    def update_variables(self, variables) -> None:
        """Take the current state of ``variables``: bounds are read on every solve; a variable
        fixed at compilation that was unfixed or given a new value recompiles the NLP."""
        self._require_instance("update_variables")
        free = {id(v) for v in self._nlp.variables}
        fixed = {id(v) for v, _ in self._constants[0]}
        unknown = [v for v in variables if id(v) not in free and id(v) not in fixed]
        if unknown:
            raise ValueError(f"{self.name}.update_variables(): {component_names(unknown)} not in "
                             "the instance; call add_variables() or set_instance(model).")
        self._check_constants(params=False, variables=True)

    def _declare_change(self, who: str) -> None:
        self._require_instance(who)
        self._dirty = True

    def add_constraints(self, cons) -> None:
        """Recompile before the next solve with the model's active constraints (``cons`` among them)."""
        inactive = [c for c in cons if not c.active]
        if inactive:
            raise ValueError(f"{self.name}.add_constraints(): {component_names(inactive)} not active "
                             "in the model; the compiled NLP holds the model's active constraints.")
        self._declare_change("add_constraints")

    def remove_constraints(self, cons) -> None:
        """Recompile before the next solve without ``cons`` (deactivated or deleted in the model)."""
        active = [c for c in cons if c.active and c.parent_block() is not None]
        if active:
            raise ValueError(f"{self.name}.remove_constraints(): {component_names(active)} still "
                             "active in the model; deactivate or delete them first (the compiled "
                             "NLP holds the model's active constraints).")
        self._declare_change("remove_constraints")

    def set_objective(self, obj) -> None:
        """Recompile before the next solve with ``obj``, which must be the model's active objective."""
        self._require_instance("set_objective")
        if obj is not get_objective(self._model):
            raise ValueError(f"{self.name}.set_objective(): the objective must be the model's "
                             "active objective (activate it and deactivate the others first).")
        self._dirty = True

    # --- solve ----------------------------------------------------------------------------------

    def solve(self, model, **kwds) -> Results:
        """Re-solve the instance (``model`` is compiled first if it is not the instance)."""
        t0 = time.perf_counter()
        start_timestamp = datetime.datetime.now(datetime.timezone.utc)
        config = self._active_config = self.config(value=kwds, preserve_implicit=True)
        try:
            timer = config.timer = config.timer or HierarchicalTimer()
            _check_config(self, model, config)
            self._invalidate()
            StaleFlagManager.mark_all_as_stale()
            timer.start("compile")
            try:
                if model is not self._model:
                    self.set_instance(model)
                else:
                    self.update(config)
                    if self._dirty:
                        self.set_instance(model)
                bounds = self._nlp.variable_bounds()
                self._check_trivial_constraints(*bounds)
            except InfeasibleConstraintException as err:  # the instance is cleared
                timer.stop("compile")
                return _finish(_infeasible_results(self, model, config, err), t0, start_timestamp,
                               time.perf_counter() - t0, timer)
            backend = self._backend(config.backend)
            timer.stop("compile")
            compile_s = time.perf_counter() - t0
            warm = self._warm if config.warmstart else None
            x0, multipliers = ((warm.x, (warm.lam_g, warm.z_l, warm.z_u)) if warm is not None
                               else (self._nlp.initial_point(), None))
            timer.start("ipopt")
            outcome, log = _run_ipopt(backend, self._nlp, config, x0, multipliers, bounds)
            timer.stop("ipopt")
            if outcome.return_status in ("Solve_Succeeded", "Solved_To_Acceptable_Level"):
                self._warm = outcome
            results = _results(self, model, self._nlp, outcome, config, log)
            if isinstance(results.solution_loader, BridgeSolutionLoader):
                self._loader = results.solution_loader
            return _finish(results, t0, start_timestamp, compile_s, timer)
        finally:
            self._active_config = self.config

    def _check_trivial_constraints(self, lbx, ubx) -> None:
        """Raise ``InfeasibleConstraintException`` if a constraint all of whose variables are
        fixed now (fixed or with equal bounds ``lbx == ubx``, as IPOPT treats them) is violated
        beyond the NL writer's tolerance, as the NL writer does for the constraints it finds
        constant when it compiles."""
        nlp = self._nlp
        fixed = lbx == ubx
        if not fixed.any() or nlp.m == 0:
            return
        if self._jac_rows is None:
            self._jac_rows, self._jac_cols = map(np.asarray, nlp.jac_g.sparsity().get_triplet())
            self._g_fun = ca.Function("g", [nlp.x], [nlp.g])
        free_per_row = np.bincount(self._jac_rows, weights=~fixed[self._jac_cols], minlength=nlp.m)
        rows = np.flatnonzero(free_per_row == 0)
        if rows.size == 0:
            return
        x = np.where(fixed, lbx, 0.0)
        g = self._g_fun(x).full().ravel()[rows]
        bad = rows[(nlp.g_lb[rows] - g > TOL) | (nlp.g_ub[rows] - g < -TOL)]
        if bad.size:
            con = nlp.constraints[bad[0]]
            raise InfeasibleConstraintException(
                f"constraint '{con.name}' has only fixed variables and its value "
                f"{g[np.searchsorted(rows, bad[0])]} lies outside its bounds "
                f"[{nlp.g_lb[bad[0]]}, {nlp.g_ub[bad[0]]}] ({bad.size} such constraint(s)).")

    def reset_warm_start(self) -> None:
        """Make the next solve start from the model's variable values (cold start)."""
        self._warm = None

    def _last_loader(self) -> BridgeSolutionLoader:
        if self._loader is None:
            raise NoSolutionError(f"{self.name}: no solution available; call solve() first.")
        return self._loader

    def _get_primals(self, vars_to_load=None):
        return self._last_loader().get_vars(vars_to_load)

    def _get_duals(self, cons_to_load=None):
        return self._last_loader().get_duals(cons_to_load)

    def _get_reduced_costs(self, vars_to_load=None):
        return self._last_loader().get_reduced_costs(vars_to_load)


#: Persistent-interface methods that only mark the NLP for recompilation from the model's active
#: components (the argument says what changed; the model is read again in full).
RECOMPILING_METHODS = ("add_variables", "remove_variables", "add_parameters", "remove_parameters",
                       "add_block", "remove_block")


def _recompiling(method: str):
    def declare(self, components) -> None:
        self._declare_change(method)

    declare.__name__ = declare.__qualname__ = method
    declare.__doc__ = "Recompile the NLP from the model's active components before the next solve."
    return declare


for _method in RECOMPILING_METHODS:
    setattr(PersistentIpoptContrib, _method, _recompiling(_method))
del _method


SolverFactory.register("hevptm_ipopt", legacy_name="hevptm_ipopt_v2",
                       doc="IPOPT via CasADi with exact derivatives (hevptm; backends "
                       "casadi/cyipopt)")(IpoptContrib)
SolverFactory.register("hevptm_ipopt_persistent", legacy_name="hevptm_ipopt_persistent_v2",
                       doc="Persistent IPOPT via CasADi for receding-horizon re-solves "
                       "(hevptm)")(PersistentIpoptContrib)
