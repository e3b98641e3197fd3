"""HiGHS solves of the power-split MILP / LP relaxation, warm start, exact correction, rolling
horizon.

The model is in W and J (:mod:`hevptm.formulations.powersplit_mip`); its declared scaling (powers
and objective to kW/kJ) is applied here, at the solver interface (:mod:`hevptm.solvers.scaling`),
and the results are read back in W and J.

Solver
------
Pyomo's newer ``pyomo.contrib.solver`` HiGHS interface (options ``time_limit``, ``rel_gap``; it
returns the incumbent and the dual bound and honors the time limit — the older ``appsi_highs``
did not here).

The gap — one definition
------------------------
``gap = |incumbent - bound| / max(1, |incumbent|)`` with both objectives in the solver's units
(kJ), which is HiGHS's own ``mip_gap`` and the quantity its ``mip_rel_gap`` test compares
(:func:`mip_gap`).  The outcome follows from that gap alone: **the target gap is reached** when
``gap <= rel_gap`` — also when HiGHS happened to stop at its time limit in the same instant
(``MIPResult.time_limit_hit`` then says so) — and otherwise a stop at the limit is a
**time_limit** outcome with its gap and bound (:meth:`MIPResult.outcome`).  ``nodes`` is HiGHS's
branch-and-bound node count (the root node counts once it is solved; 0 means HiGHS stopped inside
the root node).

Warm start
----------
``warm_start_p_eng_w`` (e.g. the DP's schedule) is completed to a point of the model (Eq. 3
exact, fuel on the map: a feasible point of the relaxation) and handed to the ``highspy.Highs``
object (``setSolution``) after ``set_instance``; the solve then runs on the loaded instance
(``solve()`` would re-synchronize the instance and drop the point).  This touches the interface's
``_solver_model``, ``_pyomo_var_to_solver_var_map``, ``_active_config`` and ``_solve`` (Pyomo
6.10); if they change, the solve runs without the start and ``info["warm_start"]`` says why.
(Before, the persistent call lacked the interface's timer, raised inside Pyomo, and the start was
silently dropped.)

Exact correction (the terminal SOC window)
------------------------------------------
The MILP's tangent cuts over-estimate Eq. (3)'s SOC gain between tangent points, so the model's
SOC trajectory is optimistic: replayed with the exact Eq. (3), the MILP's engine schedule ended
0.11-0.24 points below the terminal window on UDDS and HWFET.  The MILP's job is the integer
decision; with the engine modes fixed the rest is convex.  So the incumbent's modes are kept and
the engine powers re-optimized exactly — the convex formulation of
:func:`hevptm.solvers.convex.solve_convex_split` (exact fuel map, Eq. (3) as its hypograph,
same admissible set), solved by Clarabel — for the terminal window shrunk by
:data:`CORRECTION_MARGIN_PCT` on each side so that solver tolerances cannot carry the replay
across its edge.  The corrected schedule is what the controller replays; the MILP's own schedule,
its model SOC and the correction's objective stay in the result.  The dual bound is untouched (the
cuts are outer approximations, so the bound stays a valid lower bound of the DP's problem).  The
alternatives were weighed: more cuts (the error falls only with the square of their number and
every cut is a row per step) or exact Eq. (3) at the last step only (the error is spread over
every engine-on step).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import highspy
import pyomo.environ as pyo
from pyomo.common.collections import ComponentMap
from pyomo.common.timing import HierarchicalTimer
from pyomo.contrib.solver.common.factory import SolverFactory
from pyomo.contrib.solver.common.results import TerminationCondition

from hevptm.formulations import powersplit_mip as psm
from hevptm.formulations import powertrain as pt
from hevptm.formulations.battery import battery_model
from hevptm.formulations.params import PlantParams
from hevptm.solvers import convex
from hevptm.solvers.scaling import factor, scale_in_place, unscaled_value

#: The exact correction aims at the terminal window shrunk by this much on each side [%].
CORRECTION_MARGIN_PCT = 1e-3


class MIPSolveError(RuntimeError):
    """HiGHS returned no usable solution (status named in the message)."""


def mip_gap(incumbent: float, bound: float) -> float:
    """The relative gap, HiGHS's definition: ``|incumbent - bound| / max(1, |incumbent|)``, both in
    the solver's objective units (kJ here); nan without a bound."""
    if bound is None or not np.isfinite(bound) or incumbent is None or not np.isfinite(incumbent):
        return float("nan")
    return abs(incumbent - bound) / max(1.0, abs(incumbent))


@dataclass
class MIPResult:
    """HiGHS result; energies in J, powers in W.

    ``incumbent_j``/``bound_j``/``gap`` are the MILP's own (model objective, dual bound, the gap of
    :func:`mip_gap`); ``p_eng_w`` is the schedule the controller replays — after the exact
    correction when it ran (``info["correction"]``), the MILP's own otherwise
    (``p_eng_milp_w``).  ``soc_model_pct`` is the MILP's model SOC.
    """

    status: str
    termination: str
    incumbent_j: float
    bound_j: float
    gap: float
    solve_time_s: float
    build_time_s: float
    p_eng_w: np.ndarray
    u: np.ndarray
    soc_model_pct: np.ndarray
    n_vars: int
    n_cons: int
    info: dict = field(default_factory=dict)
    rel_gap: float = 0.005
    time_limit_s: float = 60.0
    nodes: int | None = None
    correction_time_s: float = 0.0
    p_eng_milp_w: np.ndarray | None = None

    @property
    def time_limit_hit(self) -> bool:
        """HiGHS stopped at its time limit."""
        return self.termination == "maxTimeLimit"

    @property
    def gap_reached(self) -> bool:
        """The target gap was reached (``gap <= rel_gap``; a relaxation solved to optimality)."""
        if self.info.get("relax"):
            return self.termination == "convergenceCriteriaSatisfied"
        return bool(np.isfinite(self.gap) and self.gap <= self.rel_gap + 1e-12)

    @property
    def total_time_s(self) -> float:
        """Model build, HiGHS and the correction [s]."""
        return self.build_time_s + self.solve_time_s + self.correction_time_s

    def outcome(self) -> str:
        """One line: ``optimal (gap 0.012% <= 0.5%)``, ``time_limit (60 s; gap 1.234%, bound 14.0123 MJ)``
        or HiGHS's termination for anything else."""
        if self.info.get("relax"):
            return "optimal" if self.gap_reached else (
                f"time_limit ({self.time_limit_s:g} s)" if self.time_limit_hit else self.termination)
        if self.gap_reached:
            at = ", reached as the time limit hit" if self.time_limit_hit else ""
            return f"optimal (gap {self.gap:.3%} <= {100 * self.rel_gap:g}%{at})"
        bound = f"bound {self.bound_j / 1e6:.4f} MJ" if np.isfinite(self.bound_j) else "no bound"
        gap = f"gap {self.gap:.3%}" if np.isfinite(self.gap) else "gap unknown"
        if self.time_limit_hit:
            return f"time_limit ({self.time_limit_s:g} s; {gap}, {bound})"
        return f"{self.termination} ({gap}, {bound})"

    def engine_schedule_w(self, threshold: float = 0.5) -> np.ndarray:
        """Engine power to replay [W] (0 = off): the engine runs where ``u > threshold`` (rounds a
        relaxed solution); :class:`hevptm.control.baseline.ScheduleController` replays it."""
        return np.where(self.u > threshold, np.maximum(self.p_eng_w, 0.0), 0.0)


def _highs():
    return SolverFactory("highs")


def _set_warm_start(opt, model, values: dict) -> None:
    """Pass a primal point ``{var: value}`` to the loaded HiGHS instance (raises on failure)."""
    h = opt._solver_model
    vmap = opt._pyomo_var_to_solver_var_map
    ncol = h.getNumCol()
    lp = h.getLp()
    col = np.clip(np.zeros(ncol), np.asarray(lp.col_lower_), np.asarray(lp.col_upper_))
    for v, val in values.items():
        j = vmap.get(id(v))
        if j is not None:
            col[j] = val
    st = h.setSolution(ncol, np.arange(ncol, dtype=np.int32), col)   # sparse form (HiGHS >= 1.7)
    if st == highspy.HighsStatus.kError:
        raise RuntimeError("HiGHS refused the start point (setSolution returned an error)")


def warm_start_values(model, p_trac_w, p_ac_w, p_eng_w, plant: PlantParams, soc0_pct: float) -> dict:
    """Values of all model variables for an engine-power schedule (e.g. the DP's), Eq. (3) exact,
    in the model's (possibly scaled) units."""
    d = pt.split_limits(p_trac_w, p_ac_w, plant)
    pe = np.asarray(p_eng_w, float)
    u = (pe > 0).astype(float)
    pmg = d["p_pt_off"] - pe
    soc = pt.soc_trajectory_pct(soc0_pct, pmg, p_ac_w, plant.battery)
    fuel = np.where(u > 0, pt.engine_fuel_power_w(pe, plant.engine), 0.0)
    vals = ComponentMap()
    for k in model.K:
        vals[model.u[k]] = u[k]
        vals[model.p_eng[k]] = pe[k] * factor(model, model.p_eng[k])
        vals[model.p_mg[k]] = pmg[k] * factor(model, model.p_mg[k])
        vals[model.fuel_w[k]] = fuel[k] * factor(model, model.fuel_w[k])
    for k in model.K1:
        vals[model.soc[k]] = soc[k]
    return vals


def _highs_reported_gap(opt) -> float | None:
    """HiGHS's own ``mip_gap`` (a fraction) of the last solve, for the record (None if unavailable)."""
    try:
        g = float(opt._solver_model.getInfo().mip_gap)
    except Exception:  # noqa: BLE001 - private API, informational only
        return None
    return g / 100.0 if np.isfinite(g) else None


def _watch(h, progress, every_s: float = 0.5) -> None:
    """Subscribe ``progress(time_s=, gap=, nodes=)`` to HiGHS's MIP interrupt callback (at most every
    ``every_s`` of solver time; the gap is :func:`mip_gap` of the callback's bounds)."""
    last = [-every_s]

    def on_event(e):
        d = e.data_out
        if d.running_time - last[0] >= every_s:
            last[0] = d.running_time
            progress(time_s=float(d.running_time), gap=mip_gap(d.mip_primal_bound, d.mip_dual_bound),
                     nodes=int(d.mip_node_count))

    h.cbMipInterrupt += on_event


def _solve_with_start(opt, m, cfg: dict, values: dict | None, progress=None):
    """The persistent call with a start point (see the module notes) and/or a progress callback;
    returns HiGHS's results."""
    opt._active_config = opt.config(value=cfg, preserve_implicit=True)
    try:
        opt.set_instance(m)
        if values is not None:
            _set_warm_start(opt, m, values)
        if progress is not None:
            _watch(opt._solver_model, progress)
        return opt._solve()
    finally:
        opt._active_config = opt.config


def correct_schedule(p_trac_w, p_ac_w, engine_on, plant: PlantParams, soc0_pct: float, *, terminal: str = "equal",
                     soc_tol_pct: float = 0.1, soc_final_pct: float | None = None,
                     solver: str = "CLARABEL", time_limit_s: float | None = None) -> convex.ConvexResult:
    """The exact correction of the module notes: the engine powers re-optimized for fixed modes
    (:func:`hevptm.solvers.convex.solve_convex_split`), terminal window shrunk by
    :data:`CORRECTION_MARGIN_PCT` (at most half the tolerance) on each side."""
    margin = min(CORRECTION_MARGIN_PCT, 0.5 * soc_tol_pct)
    return convex.solve_convex_split(p_trac_w, p_ac_w, engine_on, plant, soc0_pct, solver=solver, terminal=terminal,
                                     soc_tol_pct=soc_tol_pct - margin, soc_final_pct=soc_final_pct,
                                     time_limit_s=time_limit_s)


def solve_mip(p_trac_w, p_ac_w, plant: PlantParams, soc0_pct: float, *,
              relax: bool = False, rel_gap: float = 0.005, time_limit_s: float = 60.0, warm_start_p_eng_w=None,
              correct: bool | None = None, threads: int | None = None, tee: bool = False,
              solver_options: dict | None = None, progress=None, **formulation) -> MIPResult:
    """Build and solve the power-split MILP (or LP relaxation) with HiGHS.

    Parameters
    ----------
    p_trac_w, p_ac_w : array (n,)
        Loads [W].
    relax : bool
        Solve the continuous relaxation (engine mode in [0, 1]).
    rel_gap : float
        Relative MIP gap (default 0.005 = 0.5 %; the definition of :func:`mip_gap`).
    time_limit_s : float
        Time limit of the HiGHS call [s] (default 60).
    warm_start_p_eng_w : array (n,), optional
        Engine-power schedule (e.g. from the DP) given to HiGHS as its first incumbent
        (``info["warm_start"]``: ``"used"`` or why not).
    correct : bool, optional
        Run the exact correction of the module notes (default: for the MILP, not for the relaxation).
    threads : int, optional
        HiGHS threads.
    solver_options : dict, optional
        Further HiGHS options (e.g. ``{"objective_target": ...}``).
    progress : callable, optional
        Called during the branch and bound as ``progress(time_s=, gap=, nodes=)`` (HiGHS's MIP
        callback, at most every 0.5 s) and once at the end with ``done=True``; e.g.
        :class:`hevptm.studies.progress.MIPProgress` (a bar with the time limit as ETA).
    **formulation
        Passed to :func:`hevptm.formulations.blocks.powersplit.add_powersplit_block` (``fuel``,
        ``n_fuel_cuts``, ``n_soc_cuts``, ``terminal``, ``soc_tol_pct``, ``soc_final_pct``,
        ``min_on_s``, ...).

    Returns
    -------
    MIPResult (objective and bound in J; :meth:`MIPResult.outcome` for the one-line status).

    Raises
    ------
    MIPSolveError
        When HiGHS returns no feasible point (status in the message); nothing is written.
    ValueError
        Bad options (each names the field and its allowed range) or a SOC-dependent battery.
    """
    if battery_model(plant).state_dependent:
        raise ValueError(f"the power-split MILP relaxes Eq. (3); battery model {plant.battery_model!r} is not "
                         "supported (use the DP, which handles it exactly)")
    soc0 = float(soc0_pct)
    if isinstance(rel_gap, bool) or not (0.0 <= rel_gap < 1.0):
        raise ValueError(f"rel_gap = {rel_gap} is outside the allowed range [0, 1)")
    if isinstance(time_limit_s, bool) or not (0.0 < time_limit_s <= 1e5):
        raise ValueError(f"time_limit_s = {time_limit_s} s is outside the allowed range (0, 1e5] s")
    correct = (not relax) if correct is None else bool(correct)
    t0 = time.perf_counter()
    m = psm.build_powersplit_mip_model(p_trac_w, p_ac_w, plant, soc0, relax=relax, **formulation)
    scale_in_place(m)
    obj_scale = factor(m, m.obj)
    build_s = time.perf_counter() - t0
    cfg = dict(time_limit=float(time_limit_s), rel_gap=float(rel_gap), load_solutions=False,
               raise_exception_on_nonoptimal_result=False, tee=tee, timer=HierarchicalTimer(),
               solver_options=dict(solver_options or {}))
    if threads:
        cfg["threads"] = int(threads)
    warm = "none given"
    t1 = time.perf_counter()
    res = None
    opt = _highs()
    if warm_start_p_eng_w is not None and not relax:
        try:
            values = warm_start_values(m, p_trac_w, p_ac_w, warm_start_p_eng_w, plant, soc0)
            res = _solve_with_start(opt, m, cfg, values, progress)
            warm = "used"
        except (AttributeError, TypeError, RuntimeError) as exc:   # the interface's private API moved
            warm = f"not used: {type(exc).__name__}: {exc}"
            opt = _highs()
            res = None
    elif warm_start_p_eng_w is not None:
        warm = "not used: the relaxation takes no start point"
    if res is None and progress is not None:
        try:
            res = _solve_with_start(opt, m, cfg, None, progress)
        except (AttributeError, TypeError):  # the interface's private API moved: solve without the callback
            opt = _highs()
    if res is None:
        res = opt.solve(m, **cfg)
    solve_s = time.perf_counter() - t1
    tc = res.termination_condition
    if res.incumbent_objective is None:
        raise MIPSolveError(f"HiGHS found no feasible power split: termination {tc.name}, status "
                            f"{res.solution_status.name}")
    res.solution_loader.load_vars()
    inc_s = float(res.incumbent_objective)
    if res.objective_bound is not None:
        bound_s = float(res.objective_bound)
    elif relax and tc == TerminationCondition.convergenceCriteriaSatisfied:
        bound_s = inc_s
    else:
        bound_s = float("nan")
    gap = mip_gap(inc_s, bound_s)
    nodes = getattr(res.extra_info, "mip_node_count", None)
    nodes = int(nodes) if nodes is not None and nodes >= 0 else None
    n = len(m.K)
    u = np.array([pyo.value(m.u[k]) for k in range(n)])
    p_eng = np.array([unscaled_value(m, m.p_eng[k]) for k in range(n)])
    info = {"warm_start": warm, "relax": relax, **dict(formulation),
            "lp_iterations": getattr(res.extra_info, "simplex_iteration_count", None),
            "highs_mip_gap": _highs_reported_gap(opt)}
    out = MIPResult(
        status=res.solution_status.name, termination=tc.name, incumbent_j=inc_s / obj_scale,
        bound_j=bound_s / obj_scale, gap=gap, solve_time_s=solve_s, build_time_s=build_s, p_eng_w=p_eng, u=u,
        soc_model_pct=np.array([pyo.value(m.soc[k]) for k in range(n + 1)]), n_vars=m.nvariables(),
        n_cons=m.nconstraints(), info=info, rel_gap=float(rel_gap), time_limit_s=float(time_limit_s), nodes=nodes,
        p_eng_milp_w=p_eng)
    if progress is not None:
        progress(time_s=solve_s, gap=gap, nodes=nodes, done=True)
    if correct:
        _apply_correction(out, p_trac_w, p_ac_w, plant, soc0, formulation, time_limit_s)
    return out


def _apply_correction(out: MIPResult, p_trac_w, p_ac_w, plant, soc0, formulation: dict, time_limit_s) -> None:
    """Run :func:`correct_schedule` on the incumbent's modes and record it in ``out``."""
    on = out.u > 0.5
    d = pt.split_limits(p_trac_w, p_ac_w, plant)
    pe_milp = np.where(on, np.maximum(out.p_eng_w, 0.0), 0.0)
    soc_exact = pt.soc_trajectory_pct(soc0, d["p_pt_off"] - pe_milp, p_ac_w, plant.battery)
    rec = {"soc_end_exact_before_pct": float(soc_exact[-1])}
    t0 = time.perf_counter()
    try:
        c = correct_schedule(p_trac_w, p_ac_w, on, plant, soc0, terminal=formulation.get("terminal", "equal"),
                             soc_tol_pct=formulation.get("soc_tol_pct", 0.1),
                             soc_final_pct=formulation.get("soc_final_pct"), time_limit_s=time_limit_s)
    except (convex.ConvexSolveError, ValueError) as exc:
        rec["status"] = f"failed ({exc}); the MILP's own schedule is replayed"
    else:
        out.p_eng_w = c.p_eng_w
        soc_after = pt.soc_trajectory_pct(soc0, d["p_pt_off"] - c.p_eng_w, p_ac_w, plant.battery)
        rec.update(status="ok", solver=c.solver, objective_j=c.objective_j,
                   soc_end_exact_after_pct=float(soc_after[-1]),
                   mean_abs_change_w=float(np.mean(np.abs(c.p_eng_w - pe_milp))),
                   relaxation_slack_pct=c.info["relaxation_slack_pct"], mode_changes=c.info["mode_changes"])
    out.correction_time_s = time.perf_counter() - t0
    out.info["correction"] = rec


def solve_mip_rolling(p_trac_w, p_ac_w, plant: PlantParams, soc0_pct: float, *,
                      window_s: int = 300, overlap_s: int = 100, rel_gap: float = 0.005,
                      time_limit_s: float = 60.0, soc_tol_pct: float = 0.1, progress: bool = False,
                      **formulation) -> MIPResult:
    """Rolling-horizon decomposition: MILPs over windows of ``window_s`` steps.

    Each window starts at the SOC the previous one left (Eq. 3 exact, from the committed
    schedule) and ends charge-sustaining, ``SOC(end) ≈ SOC(0)`` within ``soc_tol_pct`` (the
    terminal condition of the full problem, applied per window); the first ``window_s -
    overlap_s`` steps are committed.  The total time limit is shared equally.  It yields an
    incumbent, not a bound (``bound_j`` is nan): the per-window bounds do not add up to a bound
    of the whole horizon because the windows' terminal SOC is fixed heuristically.
    """
    bat = plant.battery
    soc0 = float(soc0_pct)
    p_trac = np.asarray(p_trac_w, float)
    p_ac = np.asarray(p_ac_w, float)
    n = p_trac.size
    step = max(1, window_s - overlap_s)
    n_win = int(np.ceil(max(n - window_s, 0) / step)) + 1
    pe = np.zeros(n)
    soc = soc0
    k0, t_all, worst_gap = 0, 0.0, 0.0
    t0 = time.perf_counter()
    while k0 < n:
        k1 = min(n, k0 + window_s)
        last = k1 == n
        r = solve_mip(p_trac[k0:k1], p_ac[k0:k1], plant, soc, rel_gap=rel_gap, time_limit_s=time_limit_s / n_win,
                      terminal="equal", soc_final_pct=soc0, soc_tol_pct=soc_tol_pct, **formulation)
        worst_gap = max(worst_gap, r.gap)
        kc = k1 if last else k0 + step
        pe[k0:kc] = np.where(r.u[:kc - k0] > 0.5, r.p_eng_w[:kc - k0], 0.0)
        d = pt.split_limits(p_trac[k0:kc], p_ac[k0:kc], plant)
        soc = float(pt.soc_trajectory_pct(soc, d["p_pt_off"] - pe[k0:kc], p_ac[k0:kc], bat)[-1])
        if progress:
            print(f"  rolling MIP: steps {k0}-{kc} committed, gap {r.gap:.3%}, SOC {soc:.2f} %", flush=True)
        k0 = kc
    t_all = time.perf_counter() - t0
    d = pt.split_limits(p_trac, p_ac, plant)
    socs = pt.soc_trajectory_pct(soc0, d["p_pt_off"] - pe, p_ac, bat)
    fuel = np.where(pe > 0, pt.engine_fuel_power_w(pe, plant.engine), 0.0).sum() * bat.dt_s
    obj = float(fuel + pt.equivalent_energy_j(0.0, soc0, socs[-1], plant.engine, bat, plant.accounting))
    return MIPResult("feasible", "rolling_horizon", obj, float("nan"), float("nan"), t_all, 0.0, pe,
                     (pe > 0).astype(float), socs, 0, 0, info={"windows": n_win, "worst_window_gap": worst_gap})
