"""Convex optimization through cvxpy: a QP from given matrices, and the convex power split.

QP (:func:`solve_qp_cvxpy`)
---------------------------
``min ½ zᵀPz + qᵀz  s.t.  l ≤ Az ≤ u`` — the form OSQP takes — handed to any installed cvxpy
solver (OSQP, Clarabel, ...), so a problem solved by OSQP directly and through cvxpy uses the
same matrices (the A/C piloting QP, :class:`hevptm.control.hmpc.PilotingQP`).

Convex power split (:func:`solve_convex_split`)
-----------------------------------------------
The Stage III problem of :mod:`hevptm.solvers.dp` with the engine on/off sequence **given**
(from the DP or the rule-based controller), as in the convex energy-management literature
(Murgovski et al. 2012; Egardt et al. 2014): with the integer decision fixed, what remains is
convex.  Per step ``k`` (powers in kW, SOC in %, energy in kJ inside the model)::

    min  Σ_k W_f,k Δt + φ (SOC_N - SOC_f)
    s.t. W_f,k = u_k c0 + c1 P_eng,k + c2 P_eng,k²                  (convex fuel map, c2 > 0)
         L_k ≤ P_eng,k ≤ U_k  (u_k = 1),   P_eng,k = 0  (u_k = 0)
         P_M/G,k = P_pt,k - P_eng,k
         SOC_{k+1} - SOC_k ≤ β_k + α_k P_M/G,k + γ_k P_M/G,k²      (Eq. 3 relaxed, γ_k < 0)
         SOC_min ≤ SOC_k ≤ SOC_max,  SOC_0 given,  |SOC_N - SOC_f| ≤ δ

The quadratic coefficients are read from the physics functions
(:func:`hevptm.formulations.powertrain.engine_fuel_power_w` and
:func:`~hevptm.formulations.powertrain.soc_increment_pct`, which are exactly quadratic in their
power argument) by evaluating them at three points, never re-typed; the admissible set ``L_k,
U_k, P_pt,k`` is :func:`hevptm.formulations.powersplit_mip.powersplit_data`.  Eq. (3) is concave
in ``P_M/G``, so its equality is relaxed to the convex hypograph (Murgovski's relaxation of the
battery dynamics); the relaxation is tight wherever charge has a positive marginal value (the
terminal charge ``φ < 0`` and no binding SOC upper limit), because discarded charge could instead
lower engine power.  The result is replayed on the plant as an open-loop engine-power schedule.

References
----------
Murgovski, N., Johannesson, L., Sjöberg, J., Egardt, B. (2012). Component sizing of a plug-in
hybrid electric powertrain via convex optimization. Mechatronics 22, 106-120.
Egardt, B., Murgovski, N., Pourabdollah, M., Johannesson Mardh, L. (2014). Electromobility
studies based on convex optimization. IEEE Control Systems Magazine 34(2), 32-49.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from hevptm.formulations import powertrain as pt
from hevptm.formulations.params import ParameterError, PlantParams, check_range
from hevptm.formulations.powersplit_mip import powersplit_data

KW = 1e3

#: cvxpy option that carries a time limit [s], per solver (solvers without one ignore the limit).
_TIME_LIMIT_OPTION = {"CLARABEL": "time_limit", "OSQP": "time_limit", "SCS": "time_limit_secs",
                      "HIGHS": "time_limit", "ECOS": None}


class SolverNotInstalledError(ParameterError):
    """A requested solver is not installed (the message names the field and the installed ones)."""


class ConvexSolveError(RuntimeError):
    """The convex solver returned no usable solution (status in the message)."""


def installed_cvxpy_solvers() -> list[str]:
    """Names of the solvers cvxpy can call here (upper case)."""
    import cvxpy as cp  # imported on use: ~1.8 s to import, and only the convex rows need it
    return sorted(cp.installed_solvers())


def check_cvxpy_solver(solver: str, field_name: str = "solver") -> str:
    """Upper-case name of an installed cvxpy solver, or :class:`SolverNotInstalledError`."""
    if not isinstance(solver, str) or not solver:
        raise ParameterError(f"{field_name}: expected a solver name, got {solver!r}")
    name = solver.upper()
    installed = installed_cvxpy_solvers()
    if name not in installed:
        raise SolverNotInstalledError(f"{field_name} = {solver!r}: this solver is not installed for cvxpy; "
                                      f"installed: {', '.join(installed)}")
    return name


def _time_limit_opts(solver: str, time_limit_s: float | None) -> dict:
    if time_limit_s is None:
        return {}
    check_range("time_limit_s", float(time_limit_s), 1e-3, 1e5, "s")
    key = _TIME_LIMIT_OPTION.get(solver)
    return {key: float(time_limit_s)} if key else {}


@dataclass
class QPSolution:
    """Outcome of :func:`solve_qp_cvxpy`: cvxpy status, ``z``, objective ``½zᵀPz + qᵀz``, solver
    iterations, wall time of the call [s] (modelling and solve) and the solver's own time [s]."""

    status: str
    ok: bool
    z: np.ndarray | None
    objective: float
    iterations: int
    wall_s: float
    solver_s: float


def solve_qp_cvxpy(P, q, A, l, u, solver: str = "CLARABEL", time_limit_s: float | None = None,
                   **solver_options) -> QPSolution:
    """Solve ``min ½ zᵀPz + qᵀz  s.t.  l ≤ Az ≤ u`` through cvxpy.

    Parameters
    ----------
    P : sparse (n, n)
        Symmetric positive semidefinite Hessian (OSQP's ``P``; only its upper triangle is read,
        as OSQP does).
    q : array (n,)
    A : sparse (m, n)
    l, u : array (m,)
        Row bounds (``±inf`` allowed; ``l = u`` rows are equalities).
    solver : str
        An installed cvxpy solver (:func:`installed_cvxpy_solvers`).
    time_limit_s : float, optional
    **solver_options
        Passed to the solver (e.g. OSQP's ``eps_abs``).
    """
    import cvxpy as cp  # imported on use: ~1.8 s to import, and only the convex rows need it

    name = check_cvxpy_solver(solver)
    t0 = time.perf_counter()
    P = sp.csc_matrix(P)
    upper = sp.triu(P, k=1)
    P_sym = (sp.diags(P.diagonal()) + upper + upper.T).tocsc()
    A = sp.csr_matrix(A)
    l, u = np.asarray(l, float), np.asarray(u, float)
    z = cp.Variable(P.shape[0])
    eq = np.isfinite(l) & np.isfinite(u) & (l == u)
    lo = ~eq & np.isfinite(l)
    hi = ~eq & np.isfinite(u)
    cons = []
    if eq.any():
        cons.append(A[eq] @ z == l[eq])
    if lo.any():
        cons.append(A[lo] @ z >= l[lo])
    if hi.any():
        cons.append(A[hi] @ z <= u[hi])
    prob = cp.Problem(cp.Minimize(0.5 * cp.quad_form(z, cp.psd_wrap(P_sym)) + np.asarray(q, float) @ z), cons)
    try:
        prob.solve(solver=name, **_time_limit_opts(name, time_limit_s), **solver_options)
    except cp.error.SolverError as exc:
        return QPSolution(f"error: {exc}", False, None, float("nan"), 0, time.perf_counter() - t0, float("nan"))
    ok = prob.status in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE)
    stats = prob.solver_stats
    return QPSolution(str(prob.status), ok, np.asarray(z.value) if ok else None,
                      float(prob.value) if ok else float("nan"), int(stats.num_iters or 0),
                      time.perf_counter() - t0, float(stats.solve_time or float("nan")))


# ------------------------------------------------------------------------------- power split
def _quadratic(fun, x, h):
    """Coefficients ``(c0, c1, c2)`` of ``fun(x + d) = c0 + c1 d + c2 d²`` from three evaluations
    (exact for the quadratic physics functions used here)."""
    f0, fp, fm = fun(x), fun(x + h), fun(x - h)
    return f0, (fp - fm) / (2 * h), (fp + fm - 2 * f0) / (2 * h * h)


@dataclass
class ConvexResult:
    """Result of :func:`solve_convex_split`; energies in J, powers in W, ``solve_time_s`` the wall
    time of modelling and solve [s] (the solver's own time is ``info["solver_time_s"]``)."""

    status: str
    objective_j: float
    p_eng_w: np.ndarray
    engine_on: np.ndarray
    soc_model_pct: np.ndarray
    solve_time_s: float
    iterations: int
    solver: str
    info: dict = field(default_factory=dict)

    def engine_schedule_w(self) -> np.ndarray:
        """Engine power to replay [W] (0 = off); :class:`hevptm.control.baseline.ScheduleController`
        replays it."""
        return np.where(self.engine_on, self.p_eng_w, 0.0)


def solve_convex_split(p_trac_w, p_ac_w, engine_on, plant: PlantParams, soc0_pct: float, *, solver: str = "CLARABEL", terminal: str = "equal",
                       soc_tol_pct: float = 0.1, soc_final_pct: float | None = None,
                       time_limit_s: float | None = None) -> ConvexResult:
    """Convex power split for a given engine on/off sequence (see the module notes).

    Parameters
    ----------
    p_trac_w, p_ac_w : array (n,)
        Traction and A/C power [W] (the loads of the DP and MILP).
    engine_on : array of bool (n,)
        Engine mode per step (e.g. ``p_eng_w > 0`` of a DP or rule-based replay).  Steps where
        the requested mode is inadmissible take the other mode (counted in ``info``).
    plant : PlantParams
    soc0_pct : float
        Initial SOC [%].
    solver : str
        cvxpy solver (``"CLARABEL"`` default; ``"ECOS"``, ``"SCS"`` if installed).
    terminal : {"equal", "cost"}
        Terminal SOC within ``soc_tol_pct`` of ``soc_final_pct``, or the terminal charge only.
    soc_tol_pct : float
        Terminal tolerance [%].
    soc_final_pct : float, optional
        Terminal target [%]; default ``soc0_pct``.
    time_limit_s : float, optional
        Passed to the solver where it has a time limit.

    Returns
    -------
    ConvexResult (``info``: ``relaxation_slack_pct`` — largest ``g_k - ΔSOC_k`` at the optimum,
    0 when Eq. (3) holds with equality — ``mode_changes``, ``n_on``, ``solver_time_s``).

    Raises
    ------
    SolverNotInstalledError, ParameterError
        Unknown/uninstalled solver or inputs out of range.
    ConvexSolveError
        The solver found no solution (infeasible on/off sequence, time limit, numerical failure).
    """
    import cvxpy as cp  # imported on use: ~1.8 s to import, and only the convex rows need it

    name = check_cvxpy_solver(solver)
    bat, eng = plant.battery, plant.engine
    soc0 = float(soc0_pct)
    check_range("soc0_pct", soc0, bat.soc_min_pct, bat.soc_max_pct, "%")
    check_range("soc_tol_pct", float(soc_tol_pct), 0.0, 100.0, "%")
    if terminal not in ("equal", "cost"):
        raise ParameterError(f"terminal = {terminal!r}; allowed ('equal', 'cost')")
    p_trac = np.asarray(p_trac_w, float)
    p_ac = np.asarray(p_ac_w, float)
    want = np.asarray(engine_on, bool)
    if p_trac.ndim != 1 or p_trac.shape != p_ac.shape or want.shape != p_trac.shape:
        raise ParameterError(f"p_trac_w, p_ac_w and engine_on must be 1-D of equal length, got {p_trac.shape}, "
                             f"{p_ac.shape}, {want.shape}")
    d = powersplit_data(p_trac, p_ac, plant)
    on = np.where(want, d["on_ok"], ~d["off_ok"])
    if not np.all(np.where(on, d["on_ok"], d["off_ok"])):
        k = int(np.argmin(np.where(on, d["on_ok"], d["off_ok"])))
        raise ParameterError(f"step {k}: no admissible engine mode meets the demand {p_trac[k] / KW:.1f} kW")
    n = p_trac.size
    soc_f = soc0 if soc_final_pct is None else float(soc_final_pct)
    t0 = time.perf_counter()

    # quadratic coefficients from the physics functions (kW, kJ/s, %)
    c0, c1, c2 = _quadratic(lambda p: pt.engine_fuel_power_w(np.asarray(p) * KW, eng) / KW, 0.0, 10.0)
    beta, alpha, gamma = _quadratic(lambda p: pt.soc_increment_pct(np.asarray(p) * KW, p_ac, bat), np.zeros(n), 10.0)
    if c2 <= 0 or np.any(gamma > 0):
        raise ParameterError("the fuel map must be convex and Eq. (3) concave in P_M/G for the convex formulation")
    lo = np.where(on, d["L"], 0.0) / KW
    hi = np.where(on, d["U"], 0.0) / KW
    p_pt = d["p_pt"] / KW

    pe = cp.Variable(n, name="p_eng_kw")
    soc = cp.Variable(n + 1, name="soc_pct")
    pmg = p_pt - pe
    fuel = on.astype(float) * c0 + c1 * pe + c2 * cp.square(pe)
    cons = [pe >= lo, pe <= hi, soc[0] == soc0, soc >= bat.soc_min_pct, soc <= bat.soc_max_pct,
            soc[1:] - soc[:-1] <= beta + cp.multiply(alpha, pmg) + cp.multiply(gamma, cp.square(pmg))]
    if terminal == "equal":
        cons += [soc[n] >= soc_f - soc_tol_pct, soc[n] <= soc_f + soc_tol_pct]
    phi = float(pt.equivalent_energy_j(0.0, soc_f, soc_f + 1.0, eng, bat, plant.accounting)) / KW  # kJ per %
    ref = soc_f if terminal == "equal" else soc0
    prob = cp.Problem(cp.Minimize(cp.sum(fuel) * bat.dt_s + phi * (soc[n] - ref)), cons)
    try:
        prob.solve(solver=name, **_time_limit_opts(name, time_limit_s))
    except cp.error.SolverError as exc:
        raise ConvexSolveError(f"convex power split ({name}): {exc}") from exc
    wall = time.perf_counter() - t0
    if prob.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE):
        raise ConvexSolveError(f"convex power split ({name}): status {prob.status}")
    p_eng = np.where(on, np.clip(pe.value, lo, hi), 0.0)
    socv = np.asarray(soc.value)
    g = beta + alpha * (p_pt - p_eng) + gamma * (p_pt - p_eng) ** 2
    stats = prob.solver_stats
    return ConvexResult(
        status=str(prob.status), objective_j=float(prob.value) * KW, p_eng_w=p_eng * KW, engine_on=on,
        soc_model_pct=socv, solve_time_s=wall, iterations=int(stats.num_iters or 0), solver=name,
        info={"relaxation_slack_pct": float(np.max(g - np.diff(socv))), "mode_changes": int(np.sum(on != want)),
              "n_on": int(on.sum()), "solver_time_s": float(stats.solve_time or float("nan"))})
