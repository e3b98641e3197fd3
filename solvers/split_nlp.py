"""The power split as an NLP on the power-split block, for either battery: relaxed engine mode,
rounding, fixed-mode re-solve.

1. The block's nonlinear form (:func:`hevptm.formulations.blocks.powersplit.build_powersplit_nlp_model`:
   engine mode ``u ∈ [0, 1]``, the perspective of the fuel line, the battery model's exact SOC
   dynamics — Eq. (3) or the equivalent-circuit pack) through ``SolverFactory("hevptm_ipopt")``,
   scaled at the solver interface (:mod:`hevptm.solvers.scaling`).  The relaxation is not convex
   (Eq. 3's equality, the pack's square root), so its optimum is a local one and not a bound.
2. Repair: the mode is rounded (``u > threshold`` on), fixed, and the same model re-solved for the
   continuous engine powers with the modes fixed (the perspective fuel at ``u = 1`` is the fuel
   line up to its ``eps``), so the schedule meets the exact SOC dynamics and the terminal window
   (shrunk by :data:`~hevptm.solvers.mip.CORRECTION_MARGIN_PCT` on each side, as the MILP's
   correction, so that IPOPT's tolerance cannot carry the replay across its edge).
3. The fixed-mode schedule is replayed on the plant by the caller
   (:class:`~hevptm.control.baseline.ScheduleController`); nothing here is scored by an
   optimizer's objective.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import pyomo.environ as pyo
from pyomo.opt import TerminationCondition

from hevptm.formulations.blocks.powersplit import build_powersplit_nlp_model
from hevptm.formulations.params import PlantParams
from hevptm.solvers import ipopt_bridge  # noqa: F401  (registers SolverFactory("hevptm_ipopt"))
from hevptm.solvers.mip import CORRECTION_MARGIN_PCT
from hevptm.solvers.scaling import factor, scale_in_place

__all__ = ["SplitNlpError", "SplitNlpResult", "solve_split_nlp", "IPOPT_OPTIONS"]

#: IPOPT options of both solves (chosen: tolerances of a planning problem).
IPOPT_OPTIONS = {"print_level": 0, "max_iter": 3000, "tol": 1e-7, "acceptable_tol": 1e-5}


class SplitNlpError(RuntimeError):
    """IPOPT did not solve the relaxed or the fixed-mode NLP (status in the message)."""


@dataclass
class SplitNlpResult:
    """Both solves: objectives [J] (the models' own), IPOPT iterations and wall times [s], the
    relaxed mode, the fixed-mode schedule [W] and its model SOC [%]."""

    status: str
    objective_relaxed_j: float
    objective_j: float
    iterations: int
    solve_time_s: float
    build_time_s: float
    u_relaxed: np.ndarray
    engine_on: np.ndarray
    p_eng_w: np.ndarray
    soc_model_pct: np.ndarray
    info: dict = field(default_factory=dict)

    def engine_schedule_w(self) -> np.ndarray:
        """Engine power to replay [W] (0 = off), the fixed-mode solution;
        :class:`hevptm.control.baseline.ScheduleController` replays it."""
        return np.where(self.engine_on, np.maximum(self.p_eng_w, 0.0), 0.0)


def _solve(m, options: dict, backend: str):
    opt = pyo.SolverFactory("hevptm_ipopt")
    opt.options.update({**IPOPT_OPTIONS, **options, "backend": backend})
    t0 = time.perf_counter()
    res = opt.solve(m)
    ok = res.solver.termination_condition in (TerminationCondition.optimal, TerminationCondition.locallyOptimal)
    return res, ok, time.perf_counter() - t0


def solve_split_nlp(p_trac_w, p_ac_w, plant: PlantParams, soc0_pct: float, *, threshold: float = 0.5,
                    backend: str = "casadi", time_limit_s: float | None = None,
                    options: dict | None = None) -> SplitNlpResult:
    """Relaxed-mode NLP, rounding at ``threshold``, fixed-mode NLP (see the module notes).

    Parameters
    ----------
    p_trac_w, p_ac_w : array (n,)
        Loads [W] (those of the DP and the MILP); the terminal window is ``±0.1 %`` around the
        initial SOC (the block's default).
    plant : PlantParams
        ``plant.battery_model`` selects Eq. (3) or the equivalent-circuit pack.
    soc0_pct : float
        Initial SOC [%].
    threshold : float
        Rounding threshold of the relaxed mode (in ``(0, 1)``).
    backend : {"casadi", "cyipopt"}
        IPOPT back-end of the plugin.
    time_limit_s : float, optional
        IPOPT's ``max_wall_time`` for each solve [s].

    Raises
    ------
    SplitNlpError
        A solve did not converge (which one, IPOPT's status and iterations in the message).
    ValueError
        ``threshold`` outside ``(0, 1)``.
    """
    if not 0.0 < threshold < 1.0:
        raise ValueError(f"threshold = {threshold} is outside the allowed range (0, 1)")
    opts = dict(options or {})
    if time_limit_s is not None:
        opts["max_wall_time"] = float(time_limit_s)
    t0 = time.perf_counter()
    m = build_powersplit_nlp_model(p_trac_w, p_ac_w, plant, soc0_pct)
    last = m.time.last()
    for con, shift in ((m.soc_term_lo, CORRECTION_MARGIN_PCT), (m.soc_term_hi, -CORRECTION_MARGIN_PCT)):
        bound = (con.lower if shift > 0 else con.upper) + shift
        con.set_value(m.soc[last] >= bound if shift > 0 else m.soc[last] <= bound)
    scale_in_place(m)
    build_s = time.perf_counter() - t0
    K, T = list(m.steps), list(m.time)
    res, ok, t_relax = _solve(m, opts, backend)
    it_relax = int(res.solver.iterations or 0)
    if not ok:
        raise SplitNlpError(f"relaxed power-split NLP: IPOPT returned {res.solver.return_status} "
                            f"({res.solver.termination_condition}) after {it_relax} iterations")
    obj_relaxed = pyo.value(m.obj) / factor(m, m.obj)
    u = np.array([pyo.value(m.u[k]) for k in K])
    on = u > threshold
    for k, is_on in zip(K, on):
        if not m.u[k].fixed:
            m.u[k].fix(1.0 if is_on else 0.0)
    on = np.array([pyo.value(m.u[k]) > 0.5 for k in K])   # steps whose mode the block fixed keep it
    res2, ok2, t_fixed = _solve(m, opts, backend)
    it_fixed = int(res2.solver.iterations or 0)
    if not ok2:
        raise SplitNlpError(f"fixed-mode power-split NLP (modes rounded at {threshold:g}): IPOPT returned "
                            f"{res2.solver.return_status} ({res2.solver.termination_condition}) after {it_fixed} "
                            "iterations")
    p_eng = np.array([pyo.value(m.p_eng[k]) / factor(m, m.p_eng[k]) for k in K])
    frac = int(np.sum((u > 1e-3) & (u < 1.0 - 1e-3)))
    return SplitNlpResult(
        status="optimal", objective_relaxed_j=float(obj_relaxed), objective_j=float(pyo.value(m.obj) / factor(m, m.obj)),
        iterations=it_relax + it_fixed, solve_time_s=t_relax + t_fixed, build_time_s=build_s, u_relaxed=u,
        engine_on=on, p_eng_w=np.where(on, p_eng, 0.0), soc_model_pct=np.array([pyo.value(m.soc[t]) for t in T]),
        info={"iterations_relaxed": it_relax, "iterations_fixed": it_fixed, "time_relaxed_s": t_relax,
              "time_fixed_s": t_fixed, "fractional_modes": frac, "n_on": int(on.sum()), "battery": plant.battery_model})
