"""IPOPT for Pyomo models through CasADi, as Pyomo solver plugins that behave like Pyomo's ``ipopt``.

No ``ipopt`` executable or AMPL Solver Library exists on our machines, so Pyomo's own ``ipopt``
plugin cannot run.  This module registers two plugins that take the route::

    Pyomo model --NL writer--> NL file --CasADi--> f, ∇f, sparse Jacobian, sparse Hessian --> IPOPT

(:mod:`~hevptm.solvers.ipopt_nlp` compiles, :mod:`~hevptm.solvers.ipopt_backends` runs IPOPT
through CasADi's ``nlpsol`` (default, Ipopt 3.14.19) or ``cyipopt`` (Ipopt 3.14.11)).

``SolverFactory("hevptm_ipopt")`` — :class:`IpoptBridge`
    A drop-in replacement for ``SolverFactory("ipopt")``: an ``OptSolver`` that writes the NL
    file through Pyomo's own solver machinery, so ``solve()`` takes the same keywords, results
    carry the solution and symbol map (``model.solutions.load_from(results)``), ``pyomo.kernel``
    models work, stale flags are set and import suffixes cleared by Pyomo's loaders, and failed
    solves are reported by them.
``SolverFactory("hevptm_ipopt_persistent")`` — :class:`PersistentIpopt`
    Pyomo's persistent-solver interface for receding-horizon use: compile once with
    :meth:`~PersistentIpopt.set_instance`, re-solve after changing variable bounds.

Why one module of about 760 lines: the two plugins are the two faces of one Pyomo interface —
they share the run options, the tracking of the model's constants, the plugin set-up, the
solution messages and the registration — and Pyomo's plugin machinery sees them together; the
compilation and the IPOPT call already live in :mod:`~hevptm.solvers.ipopt_nlp` and
:mod:`~hevptm.solvers.ipopt_backends`, and the results in :mod:`~hevptm.solvers.ipopt_results`.

Usage
-----
::

    import hevptm.solvers  # registers the plugins
    opt = pyo.SolverFactory("hevptm_ipopt")             # or (..., backend="cyipopt")
    opt.options["max_iter"] = 200                       # any IPOPT option passes through
    results = opt.solve(model, tee=True, timelimit=10)

Keywords of ``solve()`` (one-off plugin)
    ``tee`` (IPOPT log on stdout, ``print_level`` 5 unless set), ``load_solutions``,
    ``timelimit`` [s] (IPOPT ``max_wall_time`` unless ``max_wall_time``/``max_cpu_time`` are
    set; ends with ``maxTimeLimit``), ``logfile`` (IPOPT ``output_file``), ``keepfiles`` (keep
    the NL, ``.row``/``.col`` and log files and print their names), ``symbolic_solver_labels``
    (writes ``.row``/``.col`` files and the commented NL file, as Pyomo's ``ipopt`` does; the
    solution's symbols stay ``v<i>``/``c<j>``/``o0``), ``suffixes`` (names or regular
    expressions of suffixes to import, besides the model's import suffixes), ``warmstart``
    (start from the multipliers in the model's export suffixes ``dual``, ``ipopt_zL_in``,
    ``ipopt_zU_in`` with :data:`WARM_START_OPTIONS`; the primal start is always the variables'
    current values, as for Pyomo's ``ipopt``), ``options`` / ``options_string`` (IPOPT options
    for this call), ``backend`` (this call's back-end), ``report_timing``, ``select``, and the
    NL writer's options (``file_determinism``, ``export_defined_variables``, ...).  ``solnfile``
    and ``available`` are accepted and have no effect (no ``.sol`` file is written).

Import suffixes
    ``dual`` (constraints), ``ipopt_zL_out`` and ``ipopt_zU_out`` (variables), as from Pyomo's
    ``ipopt``.  Other import suffixes of the model (``rc``, ``slack``, ...) are cleared and left
    empty, and export suffixes other than the warm-start multipliers (e.g. ``scaling_factor``)
    are not passed to IPOPT; both with a warning.

Sign conventions of duals and bound multipliers: :mod:`~hevptm.solvers.ipopt_results`.

Failed solves
-------------
Statuses are those Pyomo's ``ipopt`` reports (:data:`~hevptm.solvers.ipopt_backends.IPOPT_STATUSES`).
Infeasible, iteration- and time-limited results carry the final iterate as their solution, which
Pyomo loads with its warning; unbounded and error results carry none (with
``load_solutions=True`` Pyomo then raises ``ValueError`` for an error status of a
``pyomo.environ`` model and logs "No solution is available" for a ``pyomo.kernel`` model).
``results.solution_loader.load()`` loads the final iterate of any result.  The persistent
plugin loads successful solves only and never raises on a failed one (:class:`PersistentIpopt`).
"""

from __future__ import annotations

import dataclasses
import logging
import os
import tempfile
import time
from typing import Any, Mapping

import numpy as np
import pyomo.environ as pyo
import pyomo.kernel as pmo
from pyomo.common.collections import Bunch, ComponentSet
from pyomo.common.tempfiles import TempfileManager
from pyomo.core.base.block import BlockData
from pyomo.core.expr.symbol_map import SymbolMap
from pyomo.core.expr.visitor import identify_mutable_parameters, identify_variables
from pyomo.core.kernel.block import IBlock
from pyomo.core.staleflag import StaleFlagManager
from pyomo.opt import (ProblemFormat, ResultsFormat, SolverFactory, SolverResults, SolverStatus,
                       TerminationCondition)
from pyomo.opt.base.solvers import OptSolver
from pyomo.repn.plugins.nl_writer import NLWriter
from pyomo.solvers.plugins.solvers.persistent_solver import PersistentSolver

from .ipopt_backends import (BACKENDS, IPOPT_RETURN_STATUS, IPOPT_STATUSES, WARM_START_OPTIONS,
                             IpoptOutcome, IpoptStatus, check_backend, ipopt_options, ipopt_version,
                             make_backend)
from .ipopt_nlp import CompiledNlp, IpoptModelError, component_names, model_label
from .ipopt_results import (SOLUTION_SUFFIXES, IpoptSolutionLoader, add_solution, build_results,
                            import_suffixes, is_kernel, load_final_iterate, suffix_multipliers,
                            suffix_values, warn_unused_suffixes)

__all__ = [
    "BACKENDS",
    "CompiledNlp",
    "IPOPT_RETURN_STATUS",
    "IPOPT_STATUSES",
    "IpoptBridge",
    "IpoptModelError",
    "IpoptOutcome",
    "IpoptSolutionLoader",
    "IpoptStatus",
    "PersistentIpopt",
    "SOLUTION_SUFFIXES",
    "WARM_START_OPTIONS",
    "ipopt_version",
]

# Messages of Pyomo's solver protocol (failed loads) go where Pyomo's own plugins log them.
pyomo_logger = logging.getLogger("pyomo.solvers")

_CAPABILITIES = dict(linear=True, integer=False, quadratic_objective=True, quadratic_constraint=True,
                     sos1=False, sos2=False)

# solve() keywords consumed by OptSolver._presolve (the rest go to the NL writer).
_OPTSOLVER_KEYWORDS = {"logfile", "solnfile", "select", "load_solutions", "timelimit",
                       "report_timing", "tee", "available", "suffixes"}


def _version4(backend: str) -> tuple[int, int, int, int]:
    """Ipopt version as Pyomo's 4-tuple ``(major, minor, release, 0)``."""
    return (*ipopt_version(backend), 0)


def _check_model(model, who: str):
    if not isinstance(model, (BlockData, IBlock)):
        raise ValueError(f"{who} solves a Pyomo model (a ConcreteModel/Block or a pyomo.kernel "
                         f"block), got {type(model).__name__}.")
    return model


def run_options(plugin_options: Mapping[str, Any], tee, warm, timelimit, logfile,
                limit_name: str = "timelimit") -> dict:
    """IPOPT options of one call: a plugin's options plus a time limit [s] and a log file.

    ``timelimit`` becomes IPOPT's ``max_wall_time`` unless ``max_wall_time`` or ``max_cpu_time``
    is set; ``limit_name`` names it in the error for a non-positive value.
    """
    options = ipopt_options(plugin_options, tee, warm)
    if timelimit is not None:
        if not timelimit > 0:
            raise ValueError(f"{limit_name} must be a positive number of seconds, got {timelimit!r}.")
        if "max_wall_time" not in options and "max_cpu_time" not in options:
            options["max_wall_time"] = float(timelimit)
    if logfile is not None:
        options.setdefault("output_file", str(logfile))
        # IPOPT writes nothing to the file at its default file level when print_level is 0
        options.setdefault("file_print_level", plugin_options.get("print_level", 5))
    return options


def record_constants(model):
    """Fixed variables and mutable parameters of a model, with their values: ``(fixed, params)``.

    The NL file freezes them as constants of the compiled NLP (see :func:`changed_constants`).
    """
    if is_kernel(model):
        fixed = [v for v in model.components(ctype=pmo.variable._ctype) if v.fixed]
        params = list(model.components(ctype=pmo.parameter._ctype))
    else:
        fixed = [v for v in model.component_data_objects(pyo.Var, descend_into=True) if v.fixed]
        params = [p for comp in model.component_objects(pyo.Param, descend_into=True)
                  if comp.mutable for p in comp.values()]
    return [(v, v.value) for v in fixed], [(p, p.value) for p in params]


def changed_constants(nlp: CompiledNlp, constants) -> tuple[bool, list]:
    """Which recorded constants (:func:`record_constants`) changed, and which of those the NLP uses.

    Returns
    -------
    changed : bool
        A recorded fixed variable was unfixed or changed value, or a parameter changed value.
    stale : list
        The changed components that the compiled constraints or objective use (the NLP must be
        compiled again before a solve).
    """
    fixed, params = constants
    changed_vars = [v for v, val in fixed if not v.fixed or v.value != val]
    changed_params = [p for p, val in params if p.value != val]
    if not changed_vars and not changed_params:
        return False, []
    exprs = [c.body for c in nlp.constraints]
    if nlp.objective is not None:
        exprs.append(nlp.objective.expr)
    used_vars, used_params = ComponentSet(), ComponentSet()
    for expr in exprs:
        if changed_vars:
            used_vars.update(identify_variables(expr, include_fixed=True))
        if changed_params:
            used_params.update(identify_mutable_parameters(expr))
    return True, ([v for v in changed_vars if v in used_vars]
                  + [p for p in changed_params if p in used_params])


def _init_plugin(plugin, backend, solver_io, executable, plugin_name):
    """Problem format, capabilities and back-end of a plugin (shared by both plugins)."""
    if solver_io not in (None, "nl"):
        raise ValueError(f"{plugin_name} reads the model as an NL file: solver_io must be 'nl' "
                         f"(or omitted), got {solver_io!r}.")
    if executable is not None:
        raise ValueError(f"{plugin_name} runs IPOPT in-process (CasADi or cyipopt); it has no "
                         f"executable, got executable={executable!r}.")
    plugin.options.setdefault("backend", check_backend(backend))
    check_backend(plugin.options["backend"])
    plugin._valid_problem_formats = [ProblemFormat.nl]
    plugin._valid_result_formats = {ProblemFormat.nl: [ResultsFormat.soln]}
    plugin.set_problem_format(ProblemFormat.nl)
    plugin._capabilities = Bunch(**_CAPABILITIES)


class IpoptBridge(OptSolver):
    """Pyomo solver plugin ``SolverFactory("hevptm_ipopt")``: IPOPT through CasADi.

    Behaves like Pyomo's ``ipopt`` plugin (see the module docstring for the keywords of
    :meth:`solve`); compiles the model on every solve — use :class:`PersistentIpopt` to
    compile once and re-solve.

    Parameters
    ----------
    backend : {"casadi", "cyipopt"}, optional
        Default back-end (stored as ``options["backend"]``); default ``"casadi"``.
    options : mapping, optional
        Initial IPOPT options.
    solver_io : {"nl", None}
        Accepted for compatibility with ``SolverFactory(..., solver_io="nl")``.
    **kwds
        Passed to Pyomo's ``OptSolver`` (``name``, ``doc``).

    Attributes
    ----------
    options : pyomo.common.collections.Bunch
        IPOPT options passed through verbatim (``max_iter``, ``tol``, ``print_level``,
        ``max_wall_time``, ...; booleans become ``"yes"``/``"no"``), plus the plugin's own key
        ``"backend"``.  With the ``cyipopt`` back-end, option values must have IPOPT's type
        (``max_iter=10``, not ``10.0``).  ``sb="yes"`` (no banner) is set by default.
    """

    def __init__(self, backend: str = BACKENDS[0], options: Mapping[str, Any] | None = None,
                 solver_io: str | None = None, executable=None, **kwds):
        kwds.setdefault("type", "hevptm_ipopt")
        kwds.pop("solver", None)  # SolverFactory("hevptm_ipopt:x") also sets options["solver"]
        super().__init__(options=dict(options or {}), **kwds)
        _init_plugin(self, backend, solver_io, executable, self.name)
        self._tempfiles = None
        self._keepfiles = False
        self._model = self._last = None

    def warm_start_capable(self) -> bool:
        """``True``: ``solve(warmstart=True)`` starts from the multipliers in the export suffixes."""
        return True

    def version(self) -> tuple[int, int, int, int]:
        """Ipopt library version of the selected back-end, ``(major, minor, release, 0)``."""
        return _version4(self.options["backend"])

    def _default_results_format(self, prob_format):
        return ResultsFormat.soln

    def solve(self, *args, **kwds) -> SolverResults:
        """Solve a model with IPOPT from its current variable values (Pyomo ``OptSolver.solve``).

        Returns
        -------
        pyomo.opt.SolverResults
            See :func:`~hevptm.solvers.ipopt_results.build_results`; with
            ``load_solutions=False`` it also carries the solution (``model.solutions.load_from``
            loads it).
        """
        t0 = time.perf_counter()
        try:
            results = super().solve(*args, **kwds)
        finally:
            if self._tempfiles is not None:  # an error stopped the solve before _postsolve
                TempfileManager.pop(remove=not self._keepfiles)
                self._tempfiles = None
            self._model = self._last = None  # hold no reference to the model between solves
        results.solver.wallclock_time = time.perf_counter() - t0
        return results

    def _presolve(self, *args, **kwds):
        if len(args) != 1:
            raise ValueError(f"{self.name}.solve() takes one model, got {len(args)} arguments.")
        self._model = _check_model(args[0], f"{self.name}.solve()")
        self._keepfiles = bool(kwds.pop("keepfiles", False))
        self._warmstart = bool(kwds.pop("warmstart", False))
        backend = kwds.pop("backend", None)
        self._backend_name = check_backend(self.options["backend"] if backend is None else backend)
        unknown = sorted(set(kwds) - _OPTSOLVER_KEYWORDS - set(NLWriter.CONFIG))
        if unknown:
            raise ValueError(
                f"{self.name}.solve() got unknown keyword(s) {', '.join(unknown)}; it accepts tee, "
                "load_solutions, timelimit, logfile, keepfiles, symbolic_solver_labels, suffixes, "
                "warmstart, options, options_string, backend, report_timing, select and the NL "
                "writer's options.")
        self._labelled = bool(kwds.get("symbolic_solver_labels", False))
        self._t_start = time.perf_counter()
        self._tempfiles = TempfileManager.push()
        OptSolver._presolve(self, *args, **kwds)

    def _symbol_map(self) -> SymbolMap:
        model = self._model
        if is_kernel(model):
            return getattr(model, "._symbol_maps")[self._smap_id]
        return model.solutions.symbol_map[self._smap_id]

    def _apply_solver(self):
        model = self._model
        smap = self._symbol_map()

        def in_order(prefix):
            out = []
            while f"{prefix}{len(out)}" in smap.bySymbol:
                out.append(smap.bySymbol[f"{prefix}{len(out)}"])
            return out

        with open(self._problem_files[0]) as stream:
            text = stream.read()
        nlp = CompiledNlp(model, text, in_order("v"), in_order("c"), in_order("o"),
                          labelled=self._labelled)
        solver = make_backend(self._backend_name, nlp)
        warn_unused_suffixes(model)
        wants_multipliers = self._warmstart or str(self.options.get("warm_start_init_point", "")) == "yes"
        multipliers = suffix_multipliers(model, nlp) if wants_multipliers else None
        log_file = self._log_file
        if log_file is None and self._keepfiles:
            log_file = self._log_file = TempfileManager.create_tempfile(suffix="_ipopt.log")
        options = run_options(self.options, self._tee, self._warmstart and multipliers is not None,
                               self._timelimit, log_file)
        setup_s = time.perf_counter() - self._t_start
        if self._keepfiles:
            print(f"Solver log file: '{log_file}'")
            print(f"Solver problem files: {tuple(self._problem_files)}")
        lbx, ubx = nlp.variable_bounds()
        outcome = solver.solve(np.clip(nlp.initial_point(), lbx, ubx), lbx, ubx, multipliers, options)
        self._last = (nlp, outcome, setup_s)
        return Bunch(rc=0, log=None)

    def _postsolve(self):
        nlp, outcome, setup_s = self._last
        results = build_results(self.name, self._backend_name, nlp, outcome, setup_s)
        if outcome.has_solution:
            labels = ([f"v{i}" for i in range(nlp.n)], [f"c{j}" for j in range(nlp.m)], ["o0"])
            add_solution(results, nlp, outcome, labels, self._suffixes)
        TempfileManager.pop(remove=not self._keepfiles)
        self._tempfiles = None
        return results


_NO_SOLUTION = ("No solution is available: IPOPT returned %s (%s) on model '%s'; the model was "
                "not changed.")
_NOT_LOADED = ("IPOPT returned %s (%s) on model '%s'; its final iterate was not loaded (the "
               "persistent plugin loads successful solves only): model.solutions.load_from(results) "
               "or results.solution_loader.load() loads it.")


class PersistentIpopt(PersistentSolver):
    """Persistent IPOPT for receding-horizon use: compile once, re-solve with new bounds.

    Registered as ``SolverFactory("hevptm_ipopt_persistent")``; follows Pyomo's persistent-solver
    interface (``set_instance``, ``solve``, ``has_instance``, ``load_vars``, ``load_duals``,
    ``update_var``) where it applies to a compiled NLP.  :meth:`set_instance` writes the NL file,
    derives the CasADi functions and sets up the back-end once.  Each :meth:`solve` then only
    reads the variable bounds from the model (a variable fixed with ``fix()`` counts as equal
    bounds), warm-starts IPOPT from the previous optimal solution (primal and dual), solves and
    loads the result.

    What a re-solve does not see: ``Param`` values and variables fixed at :meth:`set_instance`
    are constants of the compiled NLP (a re-solve after changing one of them that the
    constraints or objective use raises ``ValueError``; call :meth:`set_instance` again), and
    constraint expressions, bounds or (de)activation are not re-read.  Model the quantities that
    change between solves (initial state, preview) as ``Var`` with equal bounds.  The structural
    methods of Pyomo's interface (``add_constraint``, ``remove_var``, ``set_objective``, ...)
    raise ``NotImplementedError`` for the same reason.

    A failed re-solve never raises and never overwrites the model: without a solution it logs
    "No solution is available"; the final iterate of an infeasible or limited solve is kept in
    ``results.solution`` (with a warning) instead of being loaded, so that the model keeps the
    last good solution for the next (cold) start.

    Parameters
    ----------
    model : BlockData or pyomo.kernel block, optional
        If given, :meth:`set_instance` is called with it.
    backend : {"casadi", "cyipopt"}, optional
        Default back-end, as for :class:`IpoptBridge`.
    options : mapping, optional
        Initial IPOPT options.
    solver_io : {"nl", None}
        Accepted for compatibility with ``SolverFactory``.
    """

    def __init__(self, model=None, backend: str = BACKENDS[0],
                 options: Mapping[str, Any] | None = None, solver_io: str | None = None,
                 executable=None, **kwds):
        kwds.setdefault("type", "hevptm_ipopt_persistent")
        kwds.pop("solver", None)
        super().__init__(options=dict(options or {}), **kwds)
        _init_plugin(self, backend, solver_io, executable, self.name)
        self._python_api_exists = True
        self._nlp = None
        self._backends = {}
        self._warm = None
        self._last = None
        self._labels = None
        self._constants = ([], [])
        self.setup_time_s = 0.0
        if model is not None:
            self.set_instance(model)

    # --- capabilities -----------------------------------------------------------------------

    def available(self, exception_flag: bool = True) -> bool:
        """Always ``True``: both back-ends ship as Python wheels."""
        return True

    def warm_start_capable(self) -> bool:
        """``True``: re-solves start from the previous primal-dual solution."""
        return True

    def version(self) -> tuple[int, int, int, int]:
        """Ipopt library version of the selected back-end, ``(major, minor, release, 0)``."""
        return _version4(self.options["backend"])

    # --- instance ---------------------------------------------------------------------------

    @property
    def compiled(self) -> CompiledNlp:
        """The compiled instance (raises if :meth:`set_instance` was not called)."""
        if self._nlp is None:
            raise RuntimeError(f"{type(self).__name__}: call set_instance(model) before solve().")
        return self._nlp

    def set_instance(self, model, symbolic_solver_labels: bool = False,
                     skip_trivial_constraints: bool = False, output_fixed_variable_bounds=None,
                     **kwds) -> None:
        """Compile ``model`` and set up the default back-end; forgets any warm start.

        Parameters
        ----------
        model : BlockData or pyomo.kernel block
        symbolic_solver_labels : bool
            Use component names as the symbols of ``results.solution`` (else ``v<i>``, ``c<j>``,
            ``o0`` as in the NL file).
        skip_trivial_constraints : bool
            Leave constraints with a constant body out of the NLP (they then get no dual).
        output_fixed_variable_bounds
            Accepted for Pyomo compatibility; no effect (fixed variables are constants).
        **kwds
            NL writer options (``file_determinism``, ...).
        """
        unknown = sorted(set(kwds) - set(NLWriter.CONFIG))
        if unknown:
            raise ValueError(f"{self.name}.set_instance() got unknown keyword(s) {', '.join(unknown)}.")
        t0 = time.perf_counter()
        model = _check_model(model, f"{self.name}.set_instance()")
        self._nlp = None
        self._pyomo_model = model
        nlp = CompiledNlp(model, writer_options={**kwds,
                                                 "skip_trivial_constraints": bool(skip_trivial_constraints)})
        self._nlp = nlp
        self._backends = {}
        self._warm = self._last = None
        objectives = [] if nlp.objective is None else [nlp.objective]
        if symbolic_solver_labels:
            labels = tuple([str(c.name) for c in comps]
                           for comps in (nlp.variables, nlp.constraints, objectives))
        else:
            labels = ([f"v{i}" for i in range(nlp.n)], [f"c{j}" for j in range(nlp.m)],
                      [f"o{k}" for k in range(len(objectives))])
        self._labels = labels
        self._symbol_map = SymbolMap()
        for comps, names in zip((nlp.variables, nlp.constraints, objectives), labels):
            self._symbol_map.addSymbols(zip(comps, names))
        self._constants = record_constants(model)
        warn_unused_suffixes(model)
        for warm in (False, True):
            self._backend(self.options["backend"]).prepare(ipopt_options(self.options, False, warm))
        self.setup_time_s = time.perf_counter() - t0

    def _check_constants(self) -> None:
        """Raise if a constant of the compiled NLP that its expressions use has changed."""
        changed, stale = changed_constants(self._nlp, self._constants)
        if stale:
            raise ValueError(
                f"{self.name}: {component_names(stale)} changed since "
                f"set_instance() compiled model '{model_label(self._pyomo_model)}' (a parameter or a "
                "variable fixed then is a constant of the compiled NLP). Call set_instance(model) "
                "again, or model changing data as variables with equal bounds.")
        if changed:  # changes that the NLP does not use are harmless: remember the new values
            self._constants = record_constants(self._pyomo_model)

    def _backend(self, name):
        if name not in self._backends:
            self._backends[name] = make_backend(name, self._nlp)
        return self._backends[name]

    def reset_warm_start(self) -> None:
        """Make the next solve start from the model's variable values (cold start)."""
        self._warm = None

    def permute_warm_start(self, perm_x, perm_g) -> bool:
        """Reorder the stored warm start (the previous optimal solution, primal and multipliers):
        entry ``i`` of the next start becomes entry ``perm_x[i]`` (variables, bound multipliers)
        or ``perm_g[i]`` (constraint multipliers) of the stored one — e.g. a receding horizon
        shifted by the steps it moved on.  Returns ``False`` (and does nothing) without one."""
        if self._warm is None:
            return False
        perm_x, perm_g = np.asarray(perm_x, dtype=int), np.asarray(perm_g, dtype=int)
        w = self._warm
        if perm_x.shape != w.x.shape or perm_g.shape != w.lam_g.shape:
            raise ValueError(f"{self.name}.permute_warm_start(): perm_x and perm_g need shapes {w.x.shape} and "
                             f"{w.lam_g.shape}, got {perm_x.shape} and {perm_g.shape}.")
        self._warm = dataclasses.replace(w, x=w.x[perm_x], lam_g=w.lam_g[perm_g], z_l=w.z_l[perm_x],
                                         z_u=w.z_u[perm_x])
        return True

    # --- solve --------------------------------------------------------------------------------

    def solve(self, *args, **kwds) -> SolverResults:
        """Re-solve the instance with the model's current variable bounds.

        Keywords are those of :meth:`IpoptBridge.solve` (``tee``, ``load_solutions``,
        ``timelimit``, ``logfile``, ``keepfiles`` (keeps the log file), ``suffixes``,
        ``options``, ``options_string``, ``backend``, ``report_timing``), plus:

        warmstart : bool, default True
            Start from the previous optimal solution (primal and multipliers) with
            :data:`WARM_START_OPTIONS`; without one, from the multipliers in the model's export
            suffixes if it declares them, else (or with ``warmstart=False``) cold from the
            model's variable values.  (Pyomo's persistent solvers default to ``False``; this
            plugin exists for receding-horizon re-solves.)
        save_results : bool, default True
            With ``load_solutions=False``, store the solution in the results so that
            ``model.solutions.load_from(results)`` can load it.

        Returns
        -------
        pyomo.opt.SolverResults
            As for :meth:`IpoptBridge.solve`; ``setup_time`` excludes :meth:`set_instance`
            (see :attr:`setup_time_s`).
        """
        t0 = time.perf_counter()
        nlp = self.compiled
        model = self._pyomo_model
        if args and (len(args) > 1 or args[0] is not model):
            raise ValueError(f"{self.name}.solve() got a model other than the instance; call "
                             "set_instance(model) first.")
        patterns = list(kwds.pop("suffixes", None) or [])
        patterns += [name for name in import_suffixes(model) if name not in patterns]
        orig_options = self.options
        self.options = Bunch(**orig_options)
        self.options.update(kwds.pop("options", None) or {})
        self.options.update(self._options_string_to_dict(kwds.pop("options_string", "")))
        try:
            tee = bool(kwds.pop("tee", False))
            load_solutions = bool(kwds.pop("load_solutions", True))
            warmstart = bool(kwds.pop("warmstart", True))
            save_results = bool(kwds.pop("save_results", True))
            keepfiles = bool(kwds.pop("keepfiles", False))
            logfile = kwds.pop("logfile", None)
            timelimit = kwds.pop("timelimit", None)
            report_timing = bool(kwds.pop("report_timing", False))
            backend = kwds.pop("backend", None)
            for ignored in ("select", "available", "symbolic_solver_labels"):
                kwds.pop(ignored, None)
            if kwds:
                raise ValueError(f"{self.name}.solve() got unknown keyword(s) "
                                 f"{', '.join(sorted(kwds))}.")
            self._check_constants()
            name = check_backend(self.options["backend"] if backend is None else backend)
            if logfile is None and keepfiles:
                handle, logfile = tempfile.mkstemp(prefix="hevptm_ipopt_", suffix=".log")
                os.close(handle)
            if keepfiles:
                print(f"Solver log file: '{logfile}'")
            lbx, ubx = nlp.variable_bounds()
            t1 = time.perf_counter()
            outcome = self._run_ipopt(name, lbx, ubx, tee, warmstart, timelimit, logfile)
            t2 = time.perf_counter()
        finally:
            self.options = orig_options
        results = build_results(self.name, name, nlp, outcome, t1 - t0)
        self._deliver(results, outcome, patterns, load_solutions, save_results)
        results.solver.wallclock_time = time.perf_counter() - t0
        if report_timing:
            print(f"      {t1 - t0:6.2f} seconds required for presolve")
            print(f"      {t2 - t1:6.2f} seconds required for solver")
            print(f"      {time.perf_counter() - t2:6.2f} seconds required for postsolve")
        return results

    def _run_ipopt(self, name, lbx, ubx, tee=False, warmstart=True, timelimit=None, logfile=None) -> IpoptOutcome:
        """One IPOPT run of back-end ``name`` within the bounds ``lbx, ubx`` (solver order), started
        from the previous optimal solution (``warmstart``) or the model's values; an optimal outcome
        becomes the next warm start."""
        nlp = self.compiled
        warm = self._warm if warmstart else None
        if warm is not None:
            x0, multipliers = warm.x, (warm.lam_g, warm.z_l, warm.z_u)
        else:
            x0, multipliers = nlp.initial_point(), None
            if warmstart or str(self.options.get("warm_start_init_point", "")) == "yes":
                multipliers = suffix_multipliers(self._pyomo_model, nlp)
        options = run_options(self.options, tee, warmstart and multipliers is not None, timelimit, logfile)
        outcome = self._backend(name).solve(np.clip(x0, lbx, ubx), lbx, ubx, multipliers, options)
        if outcome.report.termination_condition == TerminationCondition.optimal:
            self._warm = outcome
        self._last = outcome
        return outcome

    # --- array-level re-solves (receding horizon) --------------------------------------------

    def var_positions(self, variables) -> np.ndarray:
        """Solver-order positions of free variables of the instance (``VarData``s, in the given order)."""
        return self._positions(variables, self.compiled.variables, "variable")

    def _positions(self, components, in_order, kind) -> np.ndarray:
        where = {id(c): i for i, c in enumerate(in_order)}
        components = list(components)
        missing = [c for c in components if id(c) not in where]
        if missing:
            raise ValueError(f"{self.name}: {component_names(missing)} not a {kind} of the compiled instance.")
        return np.array([where[id(c)] for c in components], dtype=int)

    def solve_bounds(self, lbx, ubx, *, warmstart: bool = True, timelimit: float | None = None,
                     backend: str | None = None) -> IpoptOutcome:
        """Re-solve the instance within the variable bounds ``lbx, ubx`` (arrays in solver order,
        e.g. :meth:`~hevptm.solvers.ipopt_nlp.CompiledNlp.variable_bounds` with the parameter
        variables' entries, found by :meth:`var_positions`, set to their new values).

        The fast path of a receding horizon: the model is neither read nor loaded (its variable
        values and bounds stay as they are; read the solution from the outcome's ``x`` at
        :meth:`var_positions`).  Warm start and options as in :meth:`solve` (``tee`` off).

        Returns
        -------
        IpoptOutcome
            ``report.termination_condition`` is Pyomo's; ``objective`` the model objective.
        """
        lbx, ubx = np.asarray(lbx, dtype=float), np.asarray(ubx, dtype=float)
        n = self.compiled.n
        if lbx.shape != (n,) or ubx.shape != (n,):
            raise ValueError(f"{self.name}.solve_bounds(): lbx and ubx need shape ({n},), got {lbx.shape} "
                             f"and {ubx.shape}.")
        name = check_backend(self.options["backend"] if backend is None else backend)
        return self._run_ipopt(name, lbx, ubx, False, warmstart, timelimit, None)

    def _deliver(self, results, outcome, patterns, load_solutions, save_results) -> None:
        """Load a successful result into the model; keep any solution in ``results``.

        A successful (status ``ok``) result is loaded with Pyomo's semantics
        (:func:`~hevptm.solvers.ipopt_results.load_final_iterate`).  The final iterate of an
        unsuccessful one (infeasible, iteration or time limit) is not loaded — in a receding
        horizon the model keeps the last good solution, from which a cold restart begins — but
        stays in ``results.solution`` with the symbol map, as is a solution that was not asked
        to be loaded (``save_results``).  As in Pyomo's plugins, the solution of a loaded
        ``pyomo.environ`` result is not kept in the results, that of a kernel model is.
        """
        nlp, model = self._nlp, self._pyomo_model
        report = outcome.report
        if not outcome.has_solution:
            if load_solutions:
                pyomo_logger.warning(_NO_SOLUTION, outcome.return_status, report.message,
                                     model_label(model))
            return
        kernel = is_kernel(model)
        if load_solutions and report.solver_status == SolverStatus.ok:
            load_final_iterate(model, nlp, outcome, patterns)
            if not kernel:
                return
        elif load_solutions:
            pyomo_logger.warning(_NOT_LOADED, outcome.return_status, report.message,
                                 model_label(model))
        elif not (save_results or kernel):
            return
        add_solution(results, nlp, outcome, self._labels, patterns)
        if kernel:
            results.solution(0).symbol_map = self._symbol_map
            results.solution(0).default_variable_value = self._default_variable_value
        else:
            results._smap = self._symbol_map

    # --- loading after the fact -------------------------------------------------------------

    def _require_last(self) -> IpoptOutcome:
        if self._last is None:
            raise RuntimeError(f"{self.name}: nothing to load; call solve() first.")
        return self._last

    def load_vars(self, vars_to_load=None) -> None:
        """Load the last solve's values into the model (all its variables, or ``vars_to_load``)."""
        outcome, nlp = self._require_last(), self._nlp
        values = dict(zip(map(id, nlp.variables), outcome.x.tolist()))
        targets = nlp.variables if vars_to_load is None else list(vars_to_load)
        missing = [v for v in targets if id(v) not in values]
        if missing:
            raise ValueError(f"{self.name}.load_vars(): {component_names(missing)} not in the instance.")
        for var in targets:
            if not var.fixed:
                var.set_value(values[id(var)], skip_validation=True)
        StaleFlagManager.mark_all_as_stale(delayed=True)

    def load_duals(self, cons_to_load=None) -> None:
        """Load the last solve's duals into ``model.dual`` (created as an import suffix if absent)."""
        outcome, nlp, model = self._require_last(), self._nlp, self._pyomo_model
        duals = dict(zip(map(id, nlp.constraints), suffix_values(nlp, outcome)["dual"][1]))
        targets = nlp.constraints if cons_to_load is None else list(cons_to_load)
        missing = [c for c in targets if id(c) not in duals]
        if missing:
            raise ValueError(f"{self.name}.load_duals(): {component_names(missing)} not in the instance.")
        suffix = getattr(model, "dual", None)
        if suffix is None:
            model.dual = (pmo.suffix(direction=pmo.suffix.IMPORT) if is_kernel(model)
                          else pyo.Suffix(direction=pyo.Suffix.IMPORT))
            suffix = model.dual
        suffix.update((c, duals[id(c)]) for c in targets)

    def update_var(self, var) -> None:
        """Nothing to do: bounds and fixed state of the instance's variables are read on every solve."""
        if not any(v is var for v in self.compiled.variables):
            raise ValueError(f"{self.name}.update_var(): variable '{var.name}' is not a free "
                             "variable of the compiled instance; call set_instance(model) again.")


#: Pyomo persistent-solver methods that change the solver model's structure: refused, because the
#: compiled NLP is fixed at set_instance().
STRUCTURAL_METHODS = ("add_block", "set_objective", "add_constraint", "add_var", "add_sos_constraint",
                      "add_column", "remove_block", "remove_constraint", "remove_sos_constraint",
                      "remove_var")


def _refused(method: str):
    def refuse(self, *args, **kwds):
        raise NotImplementedError(
            f"{self.name}.{method}(): the compiled NLP is fixed at set_instance(); change the "
            "model and call set_instance(model) again.")

    refuse.__name__ = refuse.__qualname__ = method
    refuse.__doc__ = "Refused (``NotImplementedError``): call :meth:`set_instance` after changing the model."
    return refuse


for _method in STRUCTURAL_METHODS:
    setattr(PersistentIpopt, _method, _refused(_method))
del _method


SolverFactory.register("hevptm_ipopt", doc="IPOPT via CasADi with exact derivatives "
                       "(hevptm; backends casadi/cyipopt)")(IpoptBridge)
SolverFactory.register("hevptm_ipopt_persistent", doc="Persistent IPOPT via CasADi for "
                       "receding-horizon re-solves (hevptm)")(PersistentIpopt)
