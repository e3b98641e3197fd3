"""Stage III power split as a mixed-integer linear program (and its continuous relaxation).

The same problem as the DP (:mod:`hevptm.solvers.dp`): given ``P_trac(k)`` and ``P_A/C(k)``,
choose the engine mode ``u_k ∈ {0, 1}`` and engine power ``P_eng,k`` (``P_M/G,k = P_trac,k -
P_eng,k``) minimizing fuel energy plus the terminal charge ``Φ`` of the net SOC change, subject
to Eq. (3), the engine, motor and battery limits, the SOC window and the terminal condition.

Formulation (powers in W, SOC in %, energy in J; the solver interface scales powers to kW)
------------------------------------------------------------------------------------------
The model is the power-split block :func:`hevptm.formulations.blocks.powersplit.add_powersplit_block`
(``formulation="linear"``) over the model's own time sets plus its objective.
* **Engine on/off — convex hull.** Per step the engine power lies in ``{0} ∪ [L_k, U_k]`` with
  ``L_k = max(p_min_on, P_trac - P_M/G,max)``, ``U_k = min(p_max, P_trac - P_M/G,min)``; the
  constraints ``L_k u_k ≤ P_eng,k ≤ U_k u_k`` describe exactly its convex hull.  Steps where
  only one mode is admissible have ``u_k`` fixed.
* **Fuel map.** ``W_f(P) = a0 + a1 P + a2 P²`` (convex) when on, 0 off.  Two choices:
  ``fuel="perspective"`` (default): the perspective tangent cuts
  ``f_k ≥ (W_f(P_i) - W_f'(P_i) P_i) u_k + W_f'(P_i) P_eng,k`` at ``n_fuel_cuts`` points
  ``P_i ∈ [L_k, U_k]`` — the convex hull of the on/off piecewise-linear fuel map (Frangioni &
  Gentile 2006); ``fuel="bigm"``: the same tangents ``f_k ≥ W_f(P_i) + W_f'(P_i)(P_eng,k - P_i)
  - M (1 - u_k)`` with ``M = W_f(p_max)`` — the plain big-M model whose LP relaxation is weak.
  The tangents under-estimate ``W_f`` by at most ``a2 (ΔP/2)²`` between cut points.
* **SOC dynamics — concave relaxation, also in perspective form.** Eq. (3) is ``ΔSOC = g_k(P_M/G)``
  with ``g_k`` concave (``ξ2, ξ8 < 0``; the A/C term only shifts the slope).  The equality is
  non-convex; it is relaxed to the hypograph ``SOC_{k+1} - SOC_k ≤ g_k(P_M/G,k)``.  With
  ``fuel="perspective"`` the hypograph is written for the on/off disjunction like the fuel map:
  engine off, ``ΔSOC_k ≤ g_k(P_pt,k)`` (a number, exact); engine on, ``h_k(P) = g_k(P_pt,k - P)``
  on ``[L_k, U_k]``, whose tangents at ``n_soc_cuts`` points ``P_j`` enter in perspective form,
  ``ΔSOC_k ≤ g_k(P_pt,k)(1 - u_k) + (h_k(P_j) - h_k'(P_j) P_j) u_k + h_k'(P_j) P_eng,k``.  With
  both maps in this form every step's constraints describe the convex hull of its two modes
  (shared ``u_k``, ``P_eng,k``), so the LP relaxation is the tightest per-step formulation — and
  since the steps are coupled only through the SOC, its optimum has almost every ``u_k`` integral
  (on UDDS HiGHS closes the gap in the root node; the older model, with Eq. (3)'s cuts on the
  whole ``P_M/G`` range, kept 1.2 % after 22 s of root cuts and needed 58-71 s; ``fuel="bigm"``
  keeps those plain cuts, ``soc_cuts`` chooses explicitly).  The relaxation lets the battery
  *discard* charge.  It is **tight** — the optimum has ``SOC_{k+1} - SOC_k = g_k`` — whenever
  charge has positive marginal value at every step: with the terminal charge ``Φ`` decreasing in
  SOC(N) and the SOC upper limit not binding, discarding charge can only raise the objective,
  because any discarded charge can instead be spent electrically to lower engine power.  It can
  be slack when charge is forced in (regeneration against the SOC upper limit or the upper end
  of the terminal window).  The tangents over-estimate the SOC gain by at most ``|ξ2| (ΔP/2)²``
  per engine-on step (2e-3 % at 16 cuts over 68 kW), which sums over a cycle: the model's SOC is
  optimistic, and the MILP's own schedule replayed with the exact Eq. (3) ends up to a few tenths
  of a point low.  :func:`hevptm.solvers.mip.solve_mip` therefore corrects the continuous powers
  exactly for the incumbent's modes (see there); the bound is unaffected.
* **Cut count.** 16 tangent points per map and step by default (the block's default): on UDDS
  the bound is 0.13 % below the DP optimum with 16 cuts, 0.06 % with 24 and 0.6 % with 8, and
  the model grows by two rows per step and cut.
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
from .blocks import add_horizon, set_scaling
from .blocks.powersplit import (POWER_SCALE, SPLIT_DATA_LATEX, SPLIT_FUNCTIONS_LATEX, add_powersplit_block,
                                export_loads, split_inputs)
from .params import PlantParams

__all__ = ["LATEX", "mip_latex", "powersplit_data", "export_loads", "build_powersplit_mip_model", "build_powersplit_relaxed_model",
           "add_powersplit_block"]

def mip_latex(*, relax: bool = False, fuel: str = "perspective", soc_cuts: str | None = None,
              terminal: str = "equal", min_on_s: int = 0, min_off_s: int = 0) -> str:
    """LaTeX of the MILP (or its relaxation) as built with these options, constraint for constraint
    (the model's ``latex`` attribute; ``LATEX`` is the default model's)."""
    soc_cuts = ("perspective" if fuel == "perspective" else "plain") if soc_cuts is None else soc_cuts
    mode = (r"u_k \in [0, 1]\ \text{(continuous relaxation)}" if relax else r"u_k \in \{0, 1\}")
    if fuel == "perspective":
        fuel_row = (r"&f_k \ge \big(W_f(P_{k,i}) - W_f'(P_{k,i})\,P_{k,i}\big)\,u_k + W_f'(P_{k,i})\,P^{eng}_k"
                    r" && k \in \mathcal{K},\ \mathrm{on}_k,\ i \in \mathcal{I} && (\mathtt{fuel\_cut},\ \text{perspective})\\")
    else:
        fuel_row = (r"&f_k \ge W_f(P_{k,i}) + W_f'(P_{k,i})\,(P^{eng}_k - P_{k,i}) - M\,(1 - u_k),\quad M = W_f(P^{eng}_{max})"
                    r" && k \in \mathcal{K},\ \mathrm{on}_k,\ i \in \mathcal{I} && (\mathtt{fuel\_cut},\ \text{big-M})\\")
    if soc_cuts == "perspective":
        soc_rows = (r"&\mathrm{SOC}_{k+1} - \mathrm{SOC}_k \le [\mathrm{off}_k]\,g_k(P^{pt}_k)\,(1 - u_k)"
                    r" + \big(h_k(P_{k,j}) - h_k'(P_{k,j})\,P_{k,j}\big)\,u_k + h_k'(P_{k,j})\,P^{eng}_k,"
                    r"\quad h_k(P) = g_k(P^{pt}_k - P)"
                    r" && k \in \mathcal{K},\ \mathrm{on}_k,\ j \in \mathcal{J} && (\mathtt{soc\_cut},\ \text{perspective})\\"
                    "\n"
                    r"&\mathrm{SOC}_{k+1} - \mathrm{SOC}_k \le g_k(P^{pt}_k)\ \text{(one row)}"
                    r" && k \in \mathcal{K},\ \text{not on}_k && (\mathtt{soc\_cut})\\")
        points = (r"$P_{k,i} = L_k + (U_k - L_k)\,\frac{i}{n_f - 1}$ and $P_{k,j} = L_k + (U_k - L_k)\,\frac{j}{n_s - 1}$ "
                  r"(tangent points on the engine-on range)")
    else:
        soc_rows = (r"&\mathrm{SOC}_{k+1} - \mathrm{SOC}_k \le g_k(Q_{k,j}) + g_k'(Q_{k,j})\,(P^{mg}_k - Q_{k,j})"
                    r" && k \in \mathcal{K},\ j \in \mathcal{J} && (\mathtt{soc\_cut},\ \text{plain})\\")
        points = (r"$P_{k,i} = L_k + (U_k - L_k)\,\frac{i}{n_f - 1}$ and $Q_{k,j}$ uniform on the step's whole $P^{mg}$ range "
                  r"$[\,P^{pt}_k - U_k\ (\text{on}_k;\ \text{else } P^{pt}_k),\ \max(P^{pt}_k\ (\text{off}_k),\ P^{pt}_k - L_k\ (\text{on}_k))\,]$")
    term = (r"&\mathrm{SOC}_f - \delta \le \mathrm{SOC}_N \quad(\mathtt{soc\_term\_lo}),\qquad "
            r"\mathrm{SOC}_N \le \mathrm{SOC}_f + \delta \quad(\mathtt{soc\_term\_hi}) && && \text{terminal window}\\"
            if terminal == "equal" else r"&\text{no terminal window (terminal = cost: } \varphi \text{ only)} && && \\")
    ref = r"\mathrm{SOC}_f" if terminal == "equal" else r"\mathrm{SOC}^{init}"
    minonoff = ""
    if min_on_s > 1 or min_off_s > 1:
        minonoff = (r"&y_k - z_k = u_k - u_{k-1}\ (u_{-1} = 0),\quad \textstyle\sum_{\tau=k-m_{on}+1}^{k} y_\tau \le u_k,\quad "
                    r"\sum_{\tau=k-m_{off}+1}^{k} z_\tau \le 1 - u_k,\quad y_k, z_k \in [0, 1]"
                    r" && k \in \mathcal{K} && (\mathtt{y},\ \mathtt{z},\ \mathtt{startstop}"
                    + (r",\ \mathtt{min\_on}" if min_on_s > 1 else "") + (r",\ \mathtt{min\_off}" if min_off_s > 1 else "")
                    + r")\\" + "\n")
    title = "continuous relaxation of the power-split MILP" if relax else "power-split MILP"
    return (r"""
The """ + title + r""" (\texttt{formulations/powersplit\_mip.py} on the power-split block,
\texttt{formulation="linear"}): sets $\mathcal{K} = \{0,\dots,N-1\}$ (steps of $\Delta t$, \texttt{K}),
$\mathcal{K}^+ = \{0,\dots,N\}$ (SOC nodes, \texttt{K1}), $\mathcal{I} = \{0,\dots,n_f-1\}$ (fuel tangent points,
\texttt{FC}), $\mathcal{J} = \{0,\dots,n_s-1\}$ (SOC tangent points, \texttt{SC}).  Decision variables
$u_k$ ($\mathtt{u}$), $P^{eng}_k$ ($\mathtt{p\_eng}$), $P^{mg}_k$ ($\mathtt{p\_mg}$), $f_k$ ($\mathtt{fuel\_w}$,
fuel power) on $\mathcal{K}$ and $\mathrm{SOC}_t$ ($\mathtt{soc}$) on $\mathcal{K}^+$.
""" + SPLIT_DATA_LATEX + r"""
\[
\begin{aligned}
&\min\ \ \underbrace{\sum_{k\in\mathcal{K}} f_k\,\Delta t + \varphi\,(\mathrm{SOC}_N - """ + ref + r""")}_{\mathtt{obj\_j}}
  \ [\mathrm{J}] && && (\mathtt{obj})
\end{aligned}
\]
subject to
\[
\begin{aligned}
&""" + mode + r""";\quad u_k = 0\ \text{if not on}_k,\quad u_k = 1\ \text{if not off}_k\ \text{(mode fixing)}
  && k \in \mathcal{K} && (\text{domain and fixing of } \mathtt{u})\\
&0 \le P^{eng}_k \le \max(U_k, 0),\quad \underline P^{mg}_k \le P^{mg}_k \le \overline P^{mg}_k,\quad f_k \ge 0
  && k \in \mathcal{K} && (\text{bounds of } \mathtt{p\_eng},\ \mathtt{p\_mg},\ \mathtt{fuel\_w})\\
&\mathrm{SOC}^{min} \le \mathrm{SOC}_t \le \mathrm{SOC}^{max},\quad \mathrm{SOC}_0 = \mathrm{SOC}^{init}\ \text{(fixed)}
  && t \in \mathcal{K}^+ && (\text{bounds of } \mathtt{soc})\\
&P^{mg}_k = P^{pt}_k - P^{eng}_k && k \in \mathcal{K} && (\mathtt{balance})\\
&P^{eng}_k \ge L_k\,u_k\ \ (0 \text{ if not on}_k) && k \in \mathcal{K} && (\mathtt{eng\_lo})\\
&P^{eng}_k \le U_k\,u_k\ \ (0 \text{ if not on}_k) && k \in \mathcal{K} && (\mathtt{eng\_hi})\\
""" + fuel_row + r"""
&f_k \ge 0\ \text{(one row)} && k \in \mathcal{K},\ \text{not on}_k && (\mathtt{fuel\_cut})\\
""" + soc_rows + "\n" + minonoff + term + r"""
\end{aligned}
\]
with """ + points + r""", $\mathrm{SOC}_f$ the terminal target (default $\mathrm{SOC}^{init}$), $\delta$ its
tolerance (\texttt{soc\_tol\_pct}), $n_f, n_s$ = \texttt{n\_fuel\_cuts}, \texttt{n\_soc\_cuts}, and
""" + SPLIT_FUNCTIONS_LATEX + r"""
Scaling at the solver interface (\texttt{solvers/scaling.py}, declared in the \texttt{scaling\_factor} suffix):
$P^{eng}$, $P^{mg}$, $f$ and the rows $\mathtt{balance}$, $\mathtt{eng\_lo}$, $\mathtt{eng\_hi}$, $\mathtt{fuel\_cut}$ times
$10^{-3}$ (kW), the objective times $10^{-3}$ (kJ); the SOC rows stay in \%.  The tangents under-estimate $W_f$ and
over-estimate $g_k$ between their points, so every row is a relaxation of the problem the DP solves.
""")


#: LaTeX of the default MILP (:func:`mip_latex`; each built model carries its own in ``latex``).
LATEX = mip_latex()


def powersplit_data(p_trac_w, p_ac_w, plant: PlantParams):
    """Per-step bounds of the model (:func:`hevptm.formulations.powertrain.split_limits` under the
    names of the formulation): ``L``, ``U`` (engine-on range), ``on_ok``, ``off_ok``, ``p_pt``
    (engine-off demand after extra friction braking), ``mg_lo``, ``mg_hi`` [W]."""
    d = pt.split_limits(p_trac_w, p_ac_w, plant)
    return {"L": d["on_lo"], "U": d["on_hi"], "on_ok": d["on_ok"], "off_ok": d["off_ok"], "p_pt": d["p_pt_off"],
            "mg_lo": d["mg_lo"], "mg_hi": d["mg_hi"]}


def build_powersplit_mip_model(p_trac_w=None, p_ac_w=None, plant: PlantParams | None = None,
                               soc0_pct: float | None = None, relax: bool = False, **kw) -> pyo.ConcreteModel:
    """Stand-alone power-split MILP: the power-split block (linear formulation) over the model's
    time sets ``K`` (steps) and ``K1`` (nodes), objective fuel + Φ [J] (scaled to kJ at the solver
    interface through the ``scaling_factor`` suffix).

    Without loads, the small export scenario of :func:`export_loads` (plant and initial SOC of
    the default scenario unless given); with loads, ``plant`` and ``soc0_pct`` are required.

    Parameters
    ----------
    **kw
        Passed to :func:`hevptm.formulations.blocks.powersplit.add_powersplit_block` (``fuel``,
        ``n_fuel_cuts``, ``n_soc_cuts``, ``terminal``, ``soc_tol_pct``, ``soc_final_pct``,
        ``min_on_s``, ``min_off_s``, ``t_s``).
    """
    p_trac_w, p_ac_w, plant, soc0_pct = split_inputs("build_powersplit_mip_model", p_trac_w, p_ac_w, plant, soc0_pct)
    soc0 = soc0_pct
    m = pyo.ConcreteModel(name="powersplit_relaxed" if relax else "powersplit_mip")
    horizon = add_horizon(m, len(np.asarray(p_trac_w)), plant.battery.dt_s, time_name="K1", steps_name="K")
    add_powersplit_block(m, horizon, plant, p_trac_w, p_ac_w, soc0_pct=soc0, formulation="linear",
                         engine_mode="relaxed" if relax else "binary", **kw)
    m.obj = pyo.Objective(expr=m.obj_j, sense=pyo.minimize, doc="fuel energy + terminal SOC charge [J]")
    set_scaling(m, m.obj, POWER_SCALE)
    m.latex = mip_latex(relax=relax, fuel=kw.get("fuel", "perspective"), soc_cuts=kw.get("soc_cuts"),
                        terminal=kw.get("terminal", "equal"), min_on_s=kw.get("min_on_s", 0),
                        min_off_s=kw.get("min_off_s", 0))
    return m


def build_powersplit_relaxed_model(p_trac_w=None, p_ac_w=None, plant=None, soc0_pct=None, **kw):
    """Continuous relaxation of :func:`build_powersplit_mip_model` (engine mode in [0, 1])."""
    return build_powersplit_mip_model(p_trac_w, p_ac_w, plant, soc0_pct, relax=True, **kw)
