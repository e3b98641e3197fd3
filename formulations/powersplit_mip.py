"""Stage III power split as a mixed-integer linear program (and its continuous relaxation).

The same problem as the DP (:mod:`hevptm.solvers.dp`): given ``P_trac(k)`` and ``P_A/C(k)``,
choose the engine mode ``u_k ∈ {0, 1}`` and engine power ``P_eng,k`` (``P_M/G,k = P_trac,k -
P_eng,k``) minimizing fuel energy plus the terminal charge ``Φ`` of the net SOC change, subject
to Eq. (3), the engine, motor and battery limits, the SOC window and the terminal condition.

Formulation (powers in kW, SOC in %, energy in kJ inside the model for conditioning)
----------------------------------------------------------------------------------------
* **Engine on/off — convex hull.** Per step the engine power lies in ``{0} ∪ [L_k, U_k]`` with
  ``L_k = max(p_min_on, P_trac - P_M/G,max)``, ``U_k = min(p_max, P_trac - P_M/G,min)``; the
  constraints ``L_k u_k ≤ P_eng,k ≤ U_k u_k`` describe exactly its convex hull.  Steps where
  only one mode is admissible have ``u_k`` fixed.
* **Fuel map.** ``W_f(P) = a0 + a1 P + a2 P²`` (convex) when on, 0 off.  Two choices:
  ``fuel="perspective"`` (default): the perspective tangent cuts
  ``f_k ≥ (W_f(P_i) - W_f'(P_i) P_i) u_k + W_f'(P_i) P_eng,k`` at ``n_fuel_cuts`` points
  ``P_i ∈ [L_k, U_k]`` — the convex hull of the on/off piecewise-linear fuel map (Frangioni &
  Gentile 2006), so the LP relaxation is as tight as a per-step formulation can be;
  ``fuel="bigm"``: the same tangents ``f_k ≥ W_f(P_i) + W_f'(P_i)(P_eng,k - P_i) - M (1 - u_k)``
  with ``M = W_f(p_max)`` — the plain big-M model whose LP relaxation is weak.  The tangents
  under-estimate ``W_f`` by at most ``a2 (ΔP/2)²`` between cut points, so the model's fuel is a
  lower bound of the true fuel (≤ 0.04 % of the fuel power at 24 cuts).
* **SOC dynamics — concave relaxation.** Eq. (3) is ``ΔSOC = g_k(P_M/G)`` with ``g_k`` concave
  (``ξ2, ξ8 < 0``; the A/C term only shifts the slope).  The equality is non-convex; it is relaxed
  to the hypograph ``SOC_{k+1} - SOC_k ≤ g_k(P_M/G,k)``, written as ``n_soc_cuts`` tangent
  half-planes (outer approximation of a convex set).  The relaxation lets the battery *discard*
  charge.  It is **tight** — the optimum has ``SOC_{k+1} - SOC_k = g_k`` — whenever charge has
  positive marginal value at every step: with the terminal charge ``Φ`` decreasing in SOC(N) and
  the SOC upper limit not binding, discarding charge can only raise the objective, because any
  discarded charge can instead be spent electrically to lower engine power.  It can be slack when
  charge is forced in (regeneration against the SOC upper limit or the upper end of the terminal
  window); the replay on the plant then applies the exact Eq. (3), and the difference shows up as
  the gap between the model's objective and the replayed energy (reported).  The tangent outer
  approximation adds at most ``|ξ2| (ΔP/2)²`` per step (≈ 5e-4 % at 24 cuts over 54 kW).
* **Terminal condition**: ``|SOC_N - SOC_f| ≤ tol`` (``terminal="equal"``) or none
  (``terminal="cost"``); ``Φ`` is linear — the equivalent-energy charge
  (:func:`hevptm.formulations.powertrain.equivalent_energy_j`) — in both cases, as in the DP.
* Optional **minimum on/off times** (``min_on_s``, ``min_off_s``; start indicator ``y_k ≥ u_k -
  u_{k-1}``, ``Σ_{τ<m} y_{k-τ} ≤ u_k``).  They restrict the problem (no longer a relaxation of
  the DP's problem) and are off by default.

Every component of the model is therefore a relaxation of the problem the DP solves on its
grid, so the MIP's dual bound is a valid lower bound on the true optimum of that problem:
``bound ≤ J* ≤ J_DP(replayed)``.  ``relax=True`` makes ``u_k ∈ [0, 1]`` (the continuous
relaxation, an LP whose objective is ≤ the MIP's).

References
----------
Frangioni, A., Gentile, C. (2006). Perspective cuts for a class of convex 0-1 mixed integer
programs. Math. Program. 106, 225-236.
Murgovski, N., Johannesson, L., Sjöberg, J., Egardt, B. (2012). Component sizing of a plug-in
hybrid electric powertrain via convex optimization. Mechatronics 22, 106-120 (relaxation of the
battery dynamics to a convex set).
"""

from __future__ import annotations

import numpy as np
import pyomo.environ as pyo

from . import powertrain as pt
from .params import PlantParams, check_range, load_plant

KW = 1e3

LATEX = r"""
\begin{aligned}
&\text{Sets: } \mathcal{K}=\{0,\dots,N-1\},\ \mathcal{K}^+=\{0,\dots,N\},\
  \mathcal{I}_k \text{ fuel tangent points } P_i\in[L_k,U_k],\ \mathcal{J}_k \text{ SOC tangent points } Q_j\in[\underline P^{mg}_k,\overline P^{mg}_k]\\
&\min_{u,P^{eng},P^{mg},f,\mathrm{SOC}}\ \sum_{k\in\mathcal{K}} f_k\,\Delta t \;+\; \varphi\,(\mathrm{SOC}_N-\mathrm{SOC}_f)\\
&\text{s.t. } P^{mg}_k = P^{trac}_k - P^{eng}_k, && k\in\mathcal{K}\\
&\quad L_k\,u_k \le P^{eng}_k \le U_k\,u_k,\quad u_k\in\{0,1\}\ (\text{relaxed: }[0,1]), && k\in\mathcal{K}\\
&\quad f_k \ge \big(W_f(P_i)-W_f'(P_i)P_i\big)\,u_k + W_f'(P_i)\,P^{eng}_k, && k\in\mathcal{K},\ i\in\mathcal{I}_k\\
&\quad \mathrm{SOC}_{k+1}-\mathrm{SOC}_k \le g_k(Q_j) + g_k'(Q_j)\,(P^{mg}_k-Q_j), && k\in\mathcal{K},\ j\in\mathcal{J}_k\\
&\quad \mathrm{SOC}_0=\mathrm{SOC}^{init},\quad \mathrm{SOC}^{\min}\le \mathrm{SOC}_k\le \mathrm{SOC}^{\max}, && k\in\mathcal{K}^+\\
&\quad |\mathrm{SOC}_N-\mathrm{SOC}_f| \le \delta \quad(\text{terminal}=\text{equal})\\
&\text{with } W_f(P)=a_0+a_1P+a_2P^2,\ g_k(P)=\text{Eq.\,(3)} \text{ at } P_{A/C,k},\
 L_k=\max(P^{eng}_{\min,on},P^{trac}_k-\overline P^{mg}_k),\ U_k=\min(P^{eng}_{\max},P^{trac}_k-\underline P^{mg}_k)
\end{aligned}
"""


def _tangent(fun, x, d=1.0):
    """Value and slope of a (at most quadratic) function at ``x`` by central difference (exact)."""
    fp, fm, f0 = fun(x + d), fun(x - d), fun(x)
    return f0, (fp - fm) / (2 * d)


def powersplit_data(p_trac_w, p_ac_w, plant: PlantParams):
    """Per-step bounds of the model: admissible modes, engine-power hull ``[L, U]``, P_M/G range.

    Returns
    -------
    dict of arrays [W]: ``L``, ``U`` (engine on range), ``on_ok``, ``off_ok``, ``p_pt`` (demand
    at the power-split device after extra friction braking), ``mg_lo``, ``mg_hi``.
    """
    p_trac = np.asarray(p_trac_w, float)
    p_ac = np.asarray(p_ac_w, float)
    eng = plant.engine
    lo, hi = pt.mg_power_bounds_w(p_ac, plant.motor, plant.battery)
    lo, hi = np.atleast_1d(lo), np.atleast_1d(hi)
    L = np.maximum(eng.p_min_on_w, p_trac - hi)
    U = np.minimum(eng.p_max_w, p_trac - lo)
    on_ok = L <= U
    off_ok = p_trac <= hi
    p_pt = np.maximum(p_trac, lo)  # engine off below the charging limit: friction brakes take the rest
    return {"L": L, "U": U, "on_ok": on_ok, "off_ok": off_ok, "p_pt": p_pt, "mg_lo": lo, "mg_hi": hi}


def add_powersplit_block(b, p_trac_w, p_ac_w, plant: PlantParams, soc0_pct: float, *,
                         fuel: str = "perspective", n_fuel_cuts: int = 24, n_soc_cuts: int = 24,
                         terminal: str = "equal", soc_tol_pct: float = 0.1, soc_final_pct: float | None = None,
                         relax: bool = False, min_on_s: int = 0, min_off_s: int = 0):
    """Add the power-split variables and constraints to a Pyomo block ``b`` (see module notes).

    Parameters
    ----------
    b : pyomo Block or ConcreteModel
    p_trac_w, p_ac_w : array (n,)
        Traction and A/C power [W] (fixed data: the sequential setting).
    plant : PlantParams
    soc0_pct : float
        Initial SOC [%].
    fuel : {"perspective", "bigm"}
    n_fuel_cuts, n_soc_cuts : int
        Tangent points of the fuel map and of Eq. (3) per step.
    terminal : {"equal", "cost"}
    soc_tol_pct : float
        Terminal tolerance [%].
    soc_final_pct : float, optional
        Terminal target [%] (default ``soc0_pct``).
    relax : bool
        Engine mode in [0, 1] instead of binary.
    min_on_s, min_off_s : int
        Optional minimum engine on/off durations [s] (0 = none).

    Returns
    -------
    The block, with ``b.obj_expr`` (objective in kJ) and ``b.phi_kj_per_pct``.
    """
    bat, eng = plant.battery, plant.engine
    if fuel not in ("perspective", "bigm"):
        raise ValueError(f"fuel must be 'perspective' or 'bigm', got {fuel!r}")
    if terminal not in ("equal", "cost"):
        raise ValueError(f"terminal must be 'equal' or 'cost', got {terminal!r}")
    check_range("soc0_pct", float(soc0_pct), bat.soc_min_pct, bat.soc_max_pct, "%")
    check_range("n_fuel_cuts", float(n_fuel_cuts), 2, 500, "-")
    check_range("n_soc_cuts", float(n_soc_cuts), 2, 500, "-")
    p_trac = np.asarray(p_trac_w, float)
    p_ac = np.asarray(p_ac_w, float)
    n = p_trac.size
    d = powersplit_data(p_trac, p_ac, plant)
    if not np.all(d["on_ok"] | d["off_ok"]):
        from hevptm.solvers.simulate import InfeasibleDemandError
        k = int(np.argmin(d["on_ok"] | d["off_ok"]))
        raise InfeasibleDemandError(k, float(k), f"traction {p_trac[k] / 1e3:.1f} kW exceeds engine max "
                                    f"{eng.p_max_w / 1e3:.1f} kW + electric max {d['mg_hi'][k] / 1e3:.1f} kW")
    soc_f = float(soc0_pct if soc_final_pct is None else soc_final_pct)

    b.K = pyo.RangeSet(0, n - 1, doc="time steps (1 s)")
    b.K1 = pyo.RangeSet(0, n, doc="time instants")
    b.u = pyo.Var(b.K, domain=pyo.UnitInterval if relax else pyo.Binary, doc="engine mode (1 on) [-]")
    b.p_eng = pyo.Var(b.K, bounds=lambda m, k: (0.0, max(d["U"][k], 0.0) / KW), doc="engine power [kW]")
    b.p_mg = pyo.Var(b.K, bounds=lambda m, k: (d["mg_lo"][k] / KW, d["mg_hi"][k] / KW),
                     doc="electric propulsion power P_M/G [kW]")
    b.fuel = pyo.Var(b.K, bounds=(0.0, None), doc="fuel power [kW]")
    b.soc = pyo.Var(b.K1, bounds=(bat.soc_min_pct, bat.soc_max_pct), doc="battery state of charge [%]")
    b.soc[0].fix(float(soc0_pct))
    for k in range(n):
        if not d["on_ok"][k]:
            b.u[k].fix(0)
        elif not d["off_ok"][k]:
            b.u[k].fix(1)

    b.balance = pyo.Constraint(b.K, rule=lambda m, k: m.p_mg[k] == d["p_pt"][k] / KW - m.p_eng[k],
                               doc="power balance P_trac = P_eng + P_M/G [kW]")

    def eng_lo(m, k):
        return m.p_eng[k] >= (d["L"][k] / KW if d["on_ok"][k] else 0.0) * m.u[k]

    def eng_hi(m, k):
        return m.p_eng[k] <= (d["U"][k] / KW if d["on_ok"][k] else 0.0) * m.u[k]

    b.eng_lo = pyo.Constraint(b.K, rule=eng_lo, doc="engine power >= L_k u_k [kW]")
    b.eng_hi = pyo.Constraint(b.K, rule=eng_hi, doc="engine power <= U_k u_k [kW]")

    # fuel tangents (kW): W_f from the physics function, exact central-difference slope
    def wf_kw(p_kw):
        return pt.engine_fuel_power_w(np.asarray(p_kw) * KW, eng) / KW

    m_big = float(wf_kw(eng.p_max_w / KW))
    b.FC = pyo.RangeSet(0, n_fuel_cuts - 1, doc="fuel tangent points")

    def fuel_cut(m, k, i):
        if not d["on_ok"][k]:
            return m.fuel[k] >= 0.0
        L, U = d["L"][k] / KW, d["U"][k] / KW
        pi = L + (U - L) * i / (n_fuel_cuts - 1)
        f0, s = _tangent(wf_kw, pi, 1e-3)
        if fuel == "perspective":
            return m.fuel[k] >= (f0 - s * pi) * m.u[k] + s * m.p_eng[k]
        return m.fuel[k] >= f0 + s * (m.p_eng[k] - pi) - m_big * (1 - m.u[k])

    b.fuel_cut = pyo.Constraint(b.K, b.FC, rule=fuel_cut, doc="fuel map tangent cuts [kW]")

    # SOC: hypograph of the concave Eq. (3), tangents over the P_M/G range of the step
    b.SC = pyo.RangeSet(0, n_soc_cuts - 1, doc="SOC tangent points")
    pmg_lo = np.where(d["on_ok"], d["p_pt"] - d["U"], d["p_pt"])
    pmg_hi = np.where(d["off_ok"], d["p_pt"], d["p_pt"] - d["L"])
    pmg_hi = np.maximum(pmg_hi, np.where(d["on_ok"], d["p_pt"] - d["L"], pmg_hi))

    def soc_cut(m, k, j):
        lo, hi = pmg_lo[k] / KW, pmg_hi[k] / KW
        qj = lo + (hi - lo) * j / (n_soc_cuts - 1) if hi > lo else lo
        g0, s = _tangent(lambda p: pt.soc_increment_pct(np.asarray(p) * KW, p_ac[k], bat), qj, 1e-3)
        return m.soc[k + 1] - m.soc[k] <= g0 + s * (m.p_mg[k] - qj)

    b.soc_cut = pyo.Constraint(b.K, b.SC, rule=soc_cut, doc="Eq. (3) relaxed to its hypograph, tangent cuts [%]")
    if terminal == "equal":
        b.soc_term_lo = pyo.Constraint(expr=b.soc[n] >= soc_f - soc_tol_pct, doc="terminal SOC lower [%]")
        b.soc_term_hi = pyo.Constraint(expr=b.soc[n] <= soc_f + soc_tol_pct, doc="terminal SOC upper [%]")
    if min_on_s > 1 or min_off_s > 1:
        b.y = pyo.Var(b.K, bounds=(0, 1), doc="engine start indicator [-]")
        b.z = pyo.Var(b.K, bounds=(0, 1), doc="engine stop indicator [-]")
        b.startstop = pyo.Constraint(b.K, rule=lambda m, k: m.y[k] - m.z[k] == m.u[k] - (m.u[k - 1] if k > 0 else 0))
        if min_on_s > 1:
            b.min_on = pyo.Constraint(b.K, rule=lambda m, k: sum(m.y[t] for t in range(max(0, k - min_on_s + 1), k + 1)) <= m.u[k])
        if min_off_s > 1:
            b.min_off = pyo.Constraint(b.K, rule=lambda m, k: sum(m.z[t] for t in range(max(0, k - min_off_s + 1), k + 1)) <= 1 - m.u[k])

    phi = float(pt.equivalent_energy_j(0.0, soc_f, soc_f + 1.0, eng, bat, plant.accounting)) / KW  # kJ per % (< 0)
    ref = soc_f if terminal == "equal" else float(soc0_pct)
    b.phi_kj_per_pct = phi
    b.obj_expr = sum(b.fuel[k] * bat.dt_s for k in range(n)) + phi * (b.soc[n] - ref)
    b.obj_offset_j = 0.0
    return b


def build_powersplit_mip_model(p_trac_w=None, p_ac_w=None, plant: PlantParams | None = None,
                               soc0_pct: float | None = None, relax: bool = False, **kw) -> pyo.ConcreteModel:
    """Stand-alone power-split MILP (objective: fuel + Φ [kJ]).

    Without loads, a small default scenario: the first 120 s of the synthetic stop-and-go trace,
    loads from the baseline simulation (constant set-point A/C, rule-based split).
    """
    plant = plant or load_plant()
    if p_trac_w is None or p_ac_w is None:
        from hevptm.solvers.mip import baseline_loads
        from hevptm.formulations.cycles import stop_and_go_trace
        loads = baseline_loads(stop_and_go_trace().iloc[:120].reset_index(drop=True), plant)
        p_trac_w, p_ac_w = loads["p_trac_w"], loads["p_ac_w"]
    soc0 = plant.battery.soc_init_pct if soc0_pct is None else soc0_pct
    m = pyo.ConcreteModel(name="powersplit_relaxed" if relax else "powersplit_mip")
    add_powersplit_block(m, p_trac_w, p_ac_w, plant, soc0, relax=relax, **kw)
    m.obj = pyo.Objective(expr=m.obj_expr, sense=pyo.minimize, doc="fuel energy + terminal SOC charge [kJ]")
    return m


def build_powersplit_relaxed_model(p_trac_w=None, p_ac_w=None, plant=None, soc0_pct=None, **kw):
    """Continuous relaxation of :func:`build_powersplit_mip_model` (engine mode in [0, 1])."""
    return build_powersplit_mip_model(p_trac_w, p_ac_w, plant, soc0_pct, relax=True, **kw)
