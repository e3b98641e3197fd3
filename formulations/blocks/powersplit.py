"""Power-split block: engine mode and power, electric propulsion power and SOC over the caller's
time set (Stage III, paper Eq. 7), for the MILP and for the joint NLP.

Exchanged quantities in: the traction demand at the power-split device ``p_trac_w[k]`` and the
A/C load ``p_ac_w[k]`` [W] — numbers (the sequential setting) or Pyomo expressions (the joint
model's speed and cabin blocks).  Out: ``soc[t]`` [%], ``fuel_w[k]`` [W] and the objective
expression ``obj_j`` [J] = fuel energy + the terminal SOC charge ``Φ``.

The admissible split is the one of :func:`hevptm.formulations.powertrain.split_limits` (numeric
loads: per-step engine range ``[L_k, U_k]`` and M/G range as bounds) or, for expression loads,
the same limits written as constraints (:func:`~hevptm.formulations.powertrain.mg_power_limits_w`
and the engine range ``p_min_on u <= P_eng <= p_max u``).

Two formulations
----------------
``"linear"`` (numeric loads, Eq. 3): the MILP of :mod:`hevptm.formulations.powersplit_mip` —
engine on/off convex hull ``L_k u_k <= P_eng,k <= U_k u_k``; fuel by perspective (or big-M)
tangent cuts of the convex fuel line; Eq. (3) relaxed to its hypograph by tangent cuts (tight
whenever charge has positive value; see that module).
``"nonlinear"`` (numbers or expressions, either battery): SOC dynamics as the exact equality of the
battery model (:mod:`hevptm.formulations.battery`), fuel by the perspective of the fuel line
(:func:`~hevptm.formulations.powertrain.engine_fuel_power_perspective_w`) for a relaxed mode or
the line itself for a binary one.

All powers in W, energies in J, SOC in %.  A ``scaling_factor`` suffix (powers and power
constraints × 1e-3) is declared for the solver interface (:mod:`hevptm.solvers.scaling`).

Domain of Eq. (3): when the A/C load is a decision of the model (an expression) and the battery is
Eq. (3), ``eq3_domain`` constraints hold ``P_A/C`` below the A/C power up to which Eq. (3) is
trusted (:attr:`hevptm.formulations.battery.Eq3Battery.p_ac_max_w`).
"""

from __future__ import annotations

import numpy as np
import pyomo.environ as pyo

from .. import cabin as cab
from .. import ops
from .. import powertrain as pt
from ..battery import battery_model
from ..cycles import stop_and_go_trace
from ..params import ParameterError, PlantParams, check_range, terminal_soc_tol_pct
from ..scenario import Scenario, load_scenario
from ..powertrain import InfeasibleDemandError, demand_exceeds_message
from ..vehicle import trace_traction
from . import Horizon, add_horizon, set_scaling

__all__ = ["add_powersplit_block", "build_powersplit_nlp_model", "export_loads", "split_inputs", "FORMULATIONS", "ENGINE_MODES", "POWER_SCALE", "LATEX",
           "SPLIT_DATA_LATEX", "SPLIT_FUNCTIONS_LATEX", "SOLUTION_COLUMNS"]

FORMULATIONS = ("linear", "nonlinear")
ENGINE_MODES = ("binary", "relaxed")
#: Scaling of powers [W] at the solver interface (to kW).
POWER_SCALE = 1e-3
#: What the block exposes to :func:`hevptm.solvers.solution.solution_frame`, ``{component: column}``:
#: engine mode, engine and M/G power per step, SOC per node.
SOLUTION_COLUMNS = {"u": "u", "p_eng": "p_eng_w", "p_mg": "p_mg_w", "soc": "soc_pct"}


def _tangent(fun, x, d):
    """Value and slope of a (at most quadratic) function at ``x`` by central difference (exact)."""
    fp, fm, f0 = fun(x + d), fun(x - d), fun(x)
    return f0, (fp - fm) / (2 * d)


def _numeric(x) -> bool:
    return x is not None and ops.is_numeric(np.asarray(x) if isinstance(x, (list, tuple)) else x)


def add_powersplit_block(b, horizon: Horizon, plant: PlantParams, p_trac_w, p_ac_w, *, soc0_pct: float,
                         formulation: str = "linear", engine_mode: str = "binary", fuel: str = "perspective",
                         n_fuel_cuts: int = 16, n_soc_cuts: int = 16, soc_cuts: str | None = None, terminal: str = "equal",
                         soc_tol_pct: float | None = None, soc_final_pct: float | None = None, min_on_s: int = 0,
                         min_off_s: int = 0, eq3_domain: bool = True, eq3_p_ac_max_w=None, t_s=None):
    """Add the power-split variables and constraints over ``horizon`` to block ``b``.

    Parameters
    ----------
    b : Block
    horizon : Horizon
        The caller's time sets (1-s steps: Eq. 3 is identified at 1 s).
    plant : PlantParams
        ``plant.battery_model`` selects Eq. (3) or the equivalent-circuit pack.
    p_trac_w, p_ac_w : array (n,) or indexed Pyomo components
        Traction demand at the power-split device (regen-limited; with a speed block its friction
        brake is already taken out) and A/C load [W].
    soc0_pct : float
        Initial SOC [%].
    formulation : {"linear", "nonlinear"}
        MILP with tangent cuts (numeric loads, Eq. 3) or the exact NLP form (see module notes).
    engine_mode : {"binary", "relaxed"}
        Engine mode ``u`` binary or in ``[0, 1]``.
    fuel : {"perspective", "bigm"}
        Fuel cuts of the linear formulation.
    n_fuel_cuts, n_soc_cuts : int
        Tangent points per step (linear formulation).
    soc_cuts : {"perspective", "plain"}, optional
        Eq. (3)'s tangent cuts in perspective form on the engine-on range (the convex hull of the
        on/off disjunction, as the fuel cuts) or plain on the step's whole ``P_M/G`` range.
        Default: perspective with ``fuel="perspective"``, plain with ``fuel="bigm"``.
    terminal : {"equal", "cost"}
        ``|SOC_N - SOC_f| <= soc_tol_pct`` plus Φ, or Φ only.
    soc_tol_pct : float, optional
        Terminal tolerance [%]; default ``accounting.soc_tol_pct`` of the plant, ``data/prius.yaml``.
    soc_final_pct : float, optional
        Terminal target [%] (default ``soc0_pct``).
    min_on_s, min_off_s : int
        Optional minimum engine on/off durations [s] (0 = none).
    eq3_domain : bool
        With Eq. (3) and expression A/C loads: hold ``P_A/C`` in Eq. (3)'s trusted range.
    eq3_p_ac_max_w : float or array (n,), optional
        Upper end of that range per step [W]; default :attr:`~hevptm.formulations.battery.Eq3Battery.p_ac_max_w`.
        (The joint study widens it to the A/C power the sequential solution drew at each second, so
        that the sequential solution stays a feasible point of the joint model.)
    t_s : array, optional
        Step times [s] for messages.

    Components
    ----------
    ``u`` (engine mode), ``p_eng`` [W], ``p_mg`` [W] on the steps; ``soc`` [%] on the nodes;
    ``fuel_w`` [W] (Var with cuts, or Expression); constraints ``balance``, ``eng_lo``, ``eng_hi``,
    (``mg_bat``), ``fuel_cut`` or none, ``soc_cut`` or ``soc_dyn``, ``soc_term_lo/hi``,
    (``eq3_domain``); ``obj_j`` [J] (fuel energy + Φ), ``phi_j_per_pct`` [J/%].

    Raises
    ------
    InfeasibleDemandError
        Numeric loads with a step no admissible split can meet.
    ParameterError
        Bad option values, or the linear formulation asked for expression loads or a SOC-dependent
        battery.
    """
    bat, eng = plant.battery, plant.engine
    model = battery_model(plant)
    if formulation not in FORMULATIONS:
        raise ParameterError(f"formulation = {formulation!r}; allowed {list(FORMULATIONS)}")
    if engine_mode not in ENGINE_MODES:
        raise ParameterError(f"engine_mode = {engine_mode!r}; allowed {list(ENGINE_MODES)}")
    if fuel not in ("perspective", "bigm"):
        raise ParameterError(f"fuel must be 'perspective' or 'bigm', got {fuel!r}")
    if terminal not in ("equal", "cost"):
        raise ParameterError(f"terminal must be 'equal' or 'cost', got {terminal!r}")
    soc_cuts = ("perspective" if fuel == "perspective" else "plain") if soc_cuts is None else soc_cuts
    if soc_cuts not in ("perspective", "plain"):
        raise ParameterError(f"soc_cuts must be 'perspective' or 'plain', got {soc_cuts!r}")
    check_range("soc0_pct", float(soc0_pct), bat.soc_min_pct, bat.soc_max_pct, "%")
    check_range("n_fuel_cuts", float(n_fuel_cuts), 2, 500, "-")
    check_range("n_soc_cuts", float(n_soc_cuts), 2, 500, "-")
    soc_tol_pct = terminal_soc_tol_pct(plant, soc_tol_pct)
    check_range("soc_tol_pct", float(soc_tol_pct), 0.0, 100.0, "%")
    if abs(horizon.dt_s - bat.dt_s) > 1e-12:
        raise ParameterError(f"the power-split block needs {bat.dt_s:g}-s steps (Eq. 3), got {horizon.dt_s:g} s")
    K, T = horizon.steps, horizon.time
    steps = list(K)
    n = len(steps)
    first, last = T.first(), T.last()
    trac_num, ac_num = _numeric(p_trac_w), _numeric(p_ac_w)
    if formulation == "linear" and not (trac_num and ac_num):
        raise ParameterError("formulation='linear' (MILP) needs numeric loads; use formulation='nonlinear' "
                             "for loads that are model expressions")
    if formulation == "linear" and model.state_dependent:
        raise ParameterError(f"formulation='linear' relaxes Eq. (3); the {model.name!r} battery needs "
                             "formulation='nonlinear'")
    relax = engine_mode == "relaxed"
    p_trac = np.asarray(p_trac_w, float) if trac_num else p_trac_w
    p_ac = np.asarray(p_ac_w, float) if ac_num else p_ac_w
    t_s = np.arange(n, dtype=float) if t_s is None else np.asarray(t_s, float)

    # ---- admissible split (one definition: powertrain.split_limits / mg_power_limits_w)
    if trac_num and ac_num:
        if p_trac.shape != (n,) or p_ac.shape != (n,):
            raise ParameterError(f"p_trac_w and p_ac_w need {n} values, got {p_trac.shape}, {p_ac.shape}")
        d = pt.split_limits(p_trac, p_ac, plant)
        bad = ~(d["on_ok"] | d["off_ok"])
        if bad.any():
            k = int(np.argmax(bad))
            raise InfeasibleDemandError(k, float(t_s[k]), demand_exceeds_message(p_trac[k], d["mg_hi"][k], p_ac[k], plant))
        L = {kk: float(d["on_lo"][i]) for i, kk in enumerate(steps)}
        U = {kk: float(d["on_hi"][i]) for i, kk in enumerate(steps)}
        on_ok = {kk: bool(d["on_ok"][i]) for i, kk in enumerate(steps)}
        off_ok = {kk: bool(d["off_ok"][i]) for i, kk in enumerate(steps)}
        p_pt = {kk: float(d["p_pt_off"][i]) for i, kk in enumerate(steps)}
        mg_b = {kk: (float(d["mg_lo"][i]), float(d["mg_hi"][i])) for i, kk in enumerate(steps)}
        p_ac_of = {kk: float(p_ac[i]) for i, kk in enumerate(steps)}
    else:
        L = {kk: eng.p_min_on_w for kk in steps}
        U = {kk: eng.p_max_w for kk in steps}
        on_ok = {kk: True for kk in steps}
        off_ok = {kk: True for kk in steps}
        # numeric traction: regen-limited by the M/G rating (the battery limit is a constraint below)
        p_pt = {kk: (max(float(p_trac[i]), -plant.motor.p_regen_max_w) if trac_num else p_trac[kk])
                for i, kk in enumerate(steps)}
        mg_b = {kk: (-plant.motor.p_regen_max_w, plant.motor.p_max_w) for kk in steps}
        p_ac_of = {kk: (float(p_ac[i]) if ac_num else p_ac[kk]) for i, kk in enumerate(steps)}
    soc_f = float(soc0_pct if soc_final_pct is None else soc_final_pct)

    b.u = pyo.Var(K, domain=pyo.UnitInterval if relax else pyo.Binary, initialize=0.5 if relax else 0,
                  doc="engine mode (1 on) [-]")
    b.p_eng = pyo.Var(K, bounds=lambda m, k: (0.0, max(U[k], 0.0)), initialize=0.0, doc="engine power [W]")
    b.p_mg = pyo.Var(K, bounds=lambda m, k: mg_b[k], initialize=0.0, doc="electric propulsion power P_M/G [W]")
    b.soc = pyo.Var(T, bounds=(bat.soc_min_pct, bat.soc_max_pct), initialize=float(soc0_pct),
                    doc="battery state of charge [%]")
    b.soc[first].fix(float(soc0_pct))
    for k in steps:
        if not on_ok[k]:
            b.u[k].fix(0)
        elif not off_ok[k]:
            b.u[k].fix(1)

    b.balance = pyo.Constraint(K, rule=lambda m, k: m.p_mg[k] == p_pt[k] - m.p_eng[k],
                               doc="power balance P_trac = P_eng + P_M/G [W]")
    b.eng_lo = pyo.Constraint(K, rule=lambda m, k: m.p_eng[k] >= (L[k] if on_ok[k] else 0.0) * m.u[k],
                              doc="engine power >= L_k u_k [W]")
    b.eng_hi = pyo.Constraint(K, rule=lambda m, k: m.p_eng[k] <= (U[k] if on_ok[k] else 0.0) * m.u[k],
                              doc="engine power <= U_k u_k [W]")
    power_cons = [b.balance, b.eng_lo, b.eng_hi]
    if trac_num and not ac_num:
        # the battery's charging limit moves with the A/C load: a friction slack takes the braking
        # power the M/G may not absorb (as the plant's brakes do)
        b.p_fric = pyo.Var(K, bounds=lambda m, k: (min(p_pt[k], 0.0), 0.0), initialize=0.0,
                           doc="extra friction braking (<= 0) [W]")
        b.balance.deactivate()
        b.balance_fric = pyo.Constraint(K, rule=lambda m, k: m.p_mg[k] == p_pt[k] - m.p_eng[k] - m.p_fric[k],
                                        doc="power balance P_trac = P_eng + P_M/G + P_brake,extra [W]")
        power_cons.append(b.balance_fric)
        set_scaling(b, b.p_fric, POWER_SCALE)
    if not ac_num:
        b.mg_bat = pyo.Constraint(K, rule=lambda m, k: (-bat.p_chg_max_w, m.p_mg[k] + p_ac_of[k], bat.p_dis_max_w),
                                  doc="battery power limits -P_chg,max <= P_M/G + P_A/C <= P_dis,max [W]")
        power_cons.append(b.mg_bat)
        if model.name == "eq3" and eq3_domain:
            cap = np.broadcast_to(np.asarray(model.p_ac_max_w if eq3_p_ac_max_w is None else eq3_p_ac_max_w,
                                             dtype=float), (n,))
            cap_of = dict(zip(steps, cap))
            b.eq3_domain = pyo.Constraint(K, rule=lambda m, k: p_ac_of[k] <= float(cap_of[k]),
                                          doc="A/C load within the range Eq. (3) is trusted on [W]")
            power_cons.append(b.eq3_domain)
    elif not trac_num:
        # numeric A/C, expression traction: the battery limits are bounds on P_M/G
        for i, k in enumerate(steps):
            lo, hi = pt.mg_power_bounds_w(p_ac[i], plant.motor, bat)
            b.p_mg[k].setlb(lo)
            b.p_mg[k].setub(hi)

    # ---- fuel
    if formulation == "linear":
        cut = _linear_cut_coefficients(steps, L, U, on_ok, off_ok, p_pt, p_ac_of, eng, model, soc_cuts,
                                       int(n_fuel_cuts), int(n_soc_cuts))
        pos = cut["pos"]
        b.fuel_w = pyo.Var(K, bounds=(0.0, None), initialize=0.0, doc="fuel power [W]")
        b.FC = pyo.RangeSet(0, int(n_fuel_cuts) - 1, doc="fuel tangent points")
        fc_u, fc_p, m_big = cut["fuel_u"], cut["fuel_p"], cut["m_big"]

        def fuel_cut(m, k, i):
            r = pos[k]
            if not on_ok[k]:   # engine off throughout: fuel 0 (one row)
                return m.fuel_w[k] >= 0.0 if i == 0 else pyo.Constraint.Skip
            if fuel == "perspective":
                return m.fuel_w[k] >= fc_u[r][i] * m.u[k] + fc_p[r][i] * m.p_eng[k]
            return m.fuel_w[k] >= fc_u[r][i] + fc_p[r][i] * m.p_eng[k] - m_big * (1 - m.u[k])

        b.fuel_cut = pyo.Constraint(K, b.FC, rule=fuel_cut, doc="fuel map tangent cuts [W]")
        power_cons.append(b.fuel_cut)
        set_scaling(b, b.fuel_w, POWER_SCALE)
    elif relax:
        b.fuel_w = pyo.Expression(K, rule=lambda m, k: pt.engine_fuel_power_perspective_w(m.p_eng[k], m.u[k], eng),
                                  doc="fuel power, perspective of the fuel line (relaxed mode) [W]")
    else:
        b.fuel_w = pyo.Expression(K, rule=lambda m, k: pt.engine_fuel_power_w(m.p_eng[k], eng, on=m.u[k]),
                                  doc="fuel power on the optimal operating line [W]")

    # ---- SOC dynamics
    if formulation == "linear" and soc_cuts == "perspective":
        # convex hull of the on/off disjunction for Eq. (3) too: engine off, the increment is the
        # number g_k(P_pt,k); engine on, h_k(P) = g_k(P_pt,k - P) on [L_k, U_k] (concave), whose
        # tangents enter in perspective form with the u_k, P_eng,k of the fuel cuts
        b.SC = pyo.RangeSet(0, int(n_soc_cuts) - 1, doc="SOC tangent points")
        sc_u, sc_p, g_off = cut["soc_u"], cut["soc_p"], cut["g_off"]

        def soc_cut(m, k, j):
            r = pos[k]
            if not on_ok[k]:   # engine off throughout: Eq. (3) at P_pt,k (one row)
                return m.soc[k + 1] - m.soc[k] <= g_off[r] if j == 0 else pyo.Constraint.Skip
            off_part = g_off[r] * (1 - m.u[k]) if off_ok[k] else 0.0
            return m.soc[k + 1] - m.soc[k] <= off_part + sc_u[r][j] * m.u[k] + sc_p[r][j] * m.p_eng[k]

        b.soc_cut = pyo.Constraint(K, b.SC, rule=soc_cut,
                                   doc="Eq. (3) relaxed to its hypograph, perspective tangent cuts [%]")
    elif formulation == "linear":
        b.SC = pyo.RangeSet(0, int(n_soc_cuts) - 1, doc="SOC tangent points")
        sc_c, sc_p = cut["soc_c"], cut["soc_p"]
        b.soc_cut = pyo.Constraint(K, b.SC, rule=lambda m, k, j: m.soc[k + 1] - m.soc[k] <= sc_c[pos[k]][j]
                                   + sc_p[pos[k]][j] * m.p_mg[k], doc="Eq. (3) relaxed to its hypograph, tangent cuts [%]")
    else:
        def soc_dyn(m, k):
            pa = p_ac_of[k]
            ac_on = (pa > 0.0) if isinstance(pa, float) else None
            return m.soc[k + 1] == m.soc[k] + model.soc_increment_pct(m.p_mg[k], pa, m.soc[k], ac_on=ac_on)

        b.soc_dyn = pyo.Constraint(K, rule=soc_dyn, doc=f"SOC dynamics, battery model '{model.name}' [%]")
    if terminal == "equal":
        b.soc_term_lo = pyo.Constraint(expr=b.soc[last] >= soc_f - soc_tol_pct, doc="terminal SOC lower [%]")
        b.soc_term_hi = pyo.Constraint(expr=b.soc[last] <= soc_f + soc_tol_pct, doc="terminal SOC upper [%]")
    if min_on_s > 1 or min_off_s > 1:
        b.y = pyo.Var(K, bounds=(0, 1), doc="engine start indicator [-]")
        b.z = pyo.Var(K, bounds=(0, 1), doc="engine stop indicator [-]")
        k_first = K.first()
        b.startstop = pyo.Constraint(K, rule=lambda m, k: m.y[k] - m.z[k] == m.u[k] - (m.u[k - 1] if k > k_first else 0))
        if min_on_s > 1:
            b.min_on = pyo.Constraint(K, rule=lambda m, k: sum(m.y[t] for t in range(max(k_first, k - min_on_s + 1), k + 1)) <= m.u[k])
        if min_off_s > 1:
            b.min_off = pyo.Constraint(K, rule=lambda m, k: sum(m.z[t] for t in range(max(k_first, k - min_off_s + 1), k + 1)) <= 1 - m.u[k])

    # ---- objective: fuel energy + Φ, the equivalent-energy charge of the SOC change (linear in SOC_N)
    phi = float(pt.equivalent_energy_j(0.0, soc_f, soc_f + 1.0, eng, model, plant.accounting))  # J per % (< 0)
    ref = soc_f if terminal == "equal" else float(soc0_pct)
    b.phi_j_per_pct = phi
    b.obj_j = pyo.Expression(expr=sum(b.fuel_w[k] * bat.dt_s for k in K) + phi * (b.soc[last] - ref),
                             doc="fuel energy + terminal SOC charge [J]")
    for comp in (b.p_eng, b.p_mg):
        set_scaling(b, comp, POWER_SCALE)
    for con in power_cons:
        set_scaling(b, con, POWER_SCALE)
    return b


def _linear_cut_coefficients(steps, L, U, on_ok, off_ok, p_pt, p_ac, eng, battery, soc_cuts: str, n_fuel: int,
                             n_soc: int) -> dict:
    """Coefficients of the MILP's tangent cuts, one row per step, one column per tangent point.

    Tangent points are evenly spaced on the engine-on range ``[L_k, U_k]`` (fuel; SOC with the
    perspective cuts) or on the step's whole ``P_M/G`` range (SOC, plain cuts).  Returns ``pos``
    (step -> row), ``fuel_u``/``fuel_p`` (perspective: ``f >= fuel_u u + fuel_p P_eng``; big-M: the
    tangent's value at 0 and slope), ``m_big`` [W], ``soc_u``/``soc_p``/``g_off`` (perspective:
    ``ΔSOC <= g_off (1 - u) + soc_u u + soc_p P_eng``) or ``soc_c``/``soc_p`` (plain: ``ΔSOC <=
    soc_c + soc_p P_M/G``).  The maps are the physics functions (quadratic, so the central
    difference gives the exact slope)."""
    pos = {k: r for r, k in enumerate(steps)}
    lo = np.array([L[k] for k in steps], float)
    hi = np.array([U[k] for k in steps], float)
    ok = np.array([on_ok[k] for k in steps], bool)
    off = np.array([off_ok[k] for k in steps], bool)
    ppt = np.array([p_pt[k] for k in steps], float)
    pac = np.array([p_ac[k] for k in steps], float)
    hi_on = np.where(ok, hi, lo)

    def points(a, c, n):
        return a[:, None] + (c - a)[:, None] * (np.arange(n) / (n - 1))[None, :]

    def wf(p):
        return pt.engine_fuel_power_w(p, eng)

    pf = points(lo, hi_on, n_fuel)
    f0, fs = _tangent(wf, pf, 1.0)
    out = {"pos": pos, "fuel_p": fs, "m_big": float(wf(np.asarray(eng.p_max_w)))}
    out["fuel_u"] = f0 - fs * pf   # the tangent at P = 0 (perspective: times u)

    def g(p_mg):
        return battery.soc_increment_pct(p_mg, np.broadcast_to(pac[:, None], p_mg.shape))

    if soc_cuts == "perspective":
        ps = points(lo, hi_on, n_soc)
        h0, hs = _tangent(lambda p: g(ppt[:, None] - p), ps, 1.0)
        out.update(soc_u=h0 - hs * ps, soc_p=hs,
                   g_off=np.where(off, battery.soc_increment_pct(ppt, pac), 0.0))
    else:
        q_lo = np.where(ok, ppt - hi, ppt)
        q_hi = np.maximum(np.where(off, ppt, ppt - lo), np.where(ok, ppt - lo, -np.inf))
        q_hi = np.where(q_hi > q_lo, q_hi, q_lo)
        qs = points(q_lo, q_hi, n_soc)
        g0, gs = _tangent(g, qs, 1.0)
        out.update(soc_c=g0 - gs * qs, soc_p=gs)
    # Python floats: a NumPy scalar times a Pyomo variable takes NumPy's slow ufunc path
    return {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in out.items()}


#: The data of one step, from the loads (:func:`hevptm.formulations.powertrain.split_limits`); shared
#: by the LaTeX forms of the MILP and of the power-split NLP.
SPLIT_DATA_LATEX = r"""
Data of step $k$ from its loads $P^{trac}_k$ (regen-limited traction demand at the power-split device) and
$P^{A/C}_k$ (\texttt{powertrain.split\_limits}, the admissible split the simulator, the DP and the blocks share):
\[
\begin{aligned}
&\underline P^{mg}_k = \max\big(-P^{regen}_{max},\ -P^{chg}_{max} - P^{A/C}_k\big),\qquad
 \overline P^{mg}_k = \min\big(P^{mot}_{max},\ P^{dis}_{max} - P^{A/C}_k\big)\\
&L_k = \max\big(P^{eng}_{min,on},\ P^{trac}_k - \overline P^{mg}_k\big),\qquad
 U_k = \min\big(P^{eng}_{max},\ P^{trac}_k - \underline P^{mg}_k\big),\qquad
 \mathrm{on}_k = [L_k \le U_k],\qquad \mathrm{off}_k = [P^{trac}_k \le \overline P^{mg}_k]\\
&P^{pt}_k = \max\big(P^{trac}_k,\ \underline P^{mg}_k\big)\quad\text{(friction-brake clipping: with the engine off the
 brakes take } \min(P^{trac}_k - \underline P^{mg}_k, 0)\text{, the braking the M/G and battery may not absorb)}
\end{aligned}
\]
"""

#: Eq. (3), the fuel line and the terminal charge (symbols of the power-split LaTeX forms).
SPLIT_FUNCTIONS_LATEX = r"""
\[
\begin{aligned}
&W_f(P) = a_0 + a_1 P + a_2 P^2\ \text{(fuel line, convex)},\qquad
 g_k(P) = \begin{cases} \xi_1 P + \xi_2 P^2 + \xi_3 P\,P^{A/C}_k + \xi_4 P^{A/C}_k + \xi_5 (P^{A/C}_k)^2 + \xi_6, & P^{A/C}_k > 0\\
 \xi_7 P + \xi_8 P^2 + \xi_9, & P^{A/C}_k = 0\end{cases}\ \text{(Eq. 3, concave: } \xi_2, \xi_8 < 0\text{)}\\
&\varphi = -\frac{1/|\xi_7|}{\eta_{ref}\,\eta_{e\to b}}\ [\mathrm{J}/\%]\ \text{(equivalent-energy charge of +1 \% SOC, } < 0\text{)}
\end{aligned}
\]
Symbols and data (\texttt{data/prius.yaml}): $a_0, a_1, a_2$ = \texttt{engine.fuel\_a0\_w}, \texttt{fuel\_a1},
\texttt{fuel\_a2\_per\_w}; $P^{eng}_{max}, P^{eng}_{min,on}$ = \texttt{engine.p\_max\_w}, \texttt{p\_min\_on\_w};
$P^{mot}_{max}, P^{regen}_{max}$ = \texttt{motor.p\_max\_w}, \texttt{p\_regen\_max\_w};
$P^{dis}_{max}, P^{chg}_{max}$ = \texttt{battery.p\_dis\_max\_w}, \texttt{p\_chg\_max\_w}; $\xi_1,\dots,\xi_9$ =
\texttt{battery.xi}; $\mathrm{SOC}^{min}, \mathrm{SOC}^{max}, \mathrm{SOC}^{init}$ = \texttt{battery.soc\_min\_pct},
\texttt{soc\_max\_pct}, \texttt{soc\_init\_pct}; $\eta_{ref}, \eta_{e\to b}$ = \texttt{accounting.eta\_engine\_ref},
\texttt{eta\_engine\_to\_battery}; $\Delta t$ = \texttt{battery.dt\_s}.
"""


LATEX = r"""
The power-split block in its nonlinear form (\texttt{formulations/blocks/powersplit.py},
\texttt{formulation="nonlinear"}, \texttt{engine\_mode="relaxed"}) with the loads as numbers: sets
$\mathcal{K} = \{0,\dots,N-1\}$ (steps of $\Delta t$, \texttt{steps}), $\mathcal{K}^+ = \{0,\dots,N\}$ (nodes,
\texttt{time}); decision variables $u_k$ ($\mathtt{u}$, engine mode), $P^{eng}_k$ ($\mathtt{p\_eng}$), $P^{mg}_k$
($\mathtt{p\_mg}$) on $\mathcal{K}$ and $\mathrm{SOC}_t$ ($\mathtt{soc}$) on $\mathcal{K}^+$.  The admissible split
is the MILP's (the data $\underline P^{mg}_k, \overline P^{mg}_k, L_k, U_k, \mathrm{on}_k, \mathrm{off}_k, P^{pt}_k$
of \texttt{powertrain.split\_limits}, below).
\[
\begin{aligned}
&\min\ \ \underbrace{\sum_{k\in\mathcal{K}} f_k\,\Delta t + \varphi\,(\mathrm{SOC}_N - \mathrm{SOC}_f)}_{\mathtt{obj\_j}}\ [\mathrm{J}],
 \qquad f_k = a_0 u_k + a_1 P^{eng}_k + \frac{a_2 (P^{eng}_k)^2}{u_k + \epsilon}
 && && (\mathtt{obj},\ \mathtt{fuel\_w})
\end{aligned}
\]
subject to
\[
\begin{aligned}
&u_k \in [0, 1];\quad u_k = 0\ \text{if not on}_k,\quad u_k = 1\ \text{if not off}_k\ \text{(mode fixing)}
  && k \in \mathcal{K} && (\text{domain and fixing of } \mathtt{u})\\
&0 \le P^{eng}_k \le \max(U_k, 0),\quad \underline P^{mg}_k \le P^{mg}_k \le \overline P^{mg}_k
  && k \in \mathcal{K} && (\text{bounds of } \mathtt{p\_eng},\ \mathtt{p\_mg})\\
&\mathrm{SOC}^{min} \le \mathrm{SOC}_t \le \mathrm{SOC}^{max},\quad \mathrm{SOC}_0 = \mathrm{SOC}^{init}\ \text{(fixed)}
  && t \in \mathcal{K}^+ && (\text{bounds of } \mathtt{soc})\\
&P^{mg}_k = P^{pt}_k - P^{eng}_k && k \in \mathcal{K} && (\mathtt{balance})\\
&P^{eng}_k \ge L_k\,u_k\ \ (0 \text{ if not on}_k) && k \in \mathcal{K} && (\mathtt{eng\_lo})\\
&P^{eng}_k \le U_k\,u_k\ \ (0 \text{ if not on}_k) && k \in \mathcal{K} && (\mathtt{eng\_hi})\\
&\mathrm{SOC}_{k+1} = \mathrm{SOC}_k + \Delta\mathrm{SOC}(P^{mg}_k, P^{A/C}_k, \mathrm{SOC}_k) && k \in \mathcal{K} && (\mathtt{soc\_dyn})\\
&\mathrm{SOC}_f - \delta \le \mathrm{SOC}_N \quad(\mathtt{soc\_term\_lo}),\qquad \mathrm{SOC}_N \le \mathrm{SOC}_f + \delta
  \quad(\mathtt{soc\_term\_hi}) && && \text{terminal window}
\end{aligned}
\]
with $\epsilon = 10^{-4}$ (the perspective of the fuel line: the convex hull of the on/off fuel map;
\texttt{powertrain.engine\_fuel\_power\_perspective\_w}), $\mathrm{SOC}_f = \mathrm{SOC}^{init}$, $\delta$ =
\texttt{soc\_tol\_pct}, and $\Delta\mathrm{SOC}$ the battery model of the plant (\texttt{formulations/battery.py}):
Eq. (3), $\Delta\mathrm{SOC} = g_k(P^{mg}_k)$ (below; SOC-independent), or the equivalent-circuit pack,
\[
\Delta\mathrm{SOC} = -\frac{100\,\Delta t}{3600\,Q}\,I_{eff},\quad
I = \frac{2 P_{bat}}{V_{oc}(\mathrm{SOC}) + \sqrt{V_{oc}(\mathrm{SOC})^2 - 4 R(\mathrm{SOC})\,P_{bat}}},\quad
P_{bat} = P^{mg} + \ell(P^{mg}) + P^{A/C} + P_{aux},\quad I_{eff} = I - (1 - \eta_c)\min(I, 0)
\]
($V_{oc}$, $R$ polynomial fits to \texttt{data/battery\_ecm.yaml}, $\ell$ the M/G loss of \texttt{powertrain.motor\_loss\_w},
$\min(I,0)$ written smoothly in the model).  Scaling at the solver interface: $P^{eng}$, $P^{mg}$ and the rows
$\mathtt{balance}$, $\mathtt{eng\_lo}$, $\mathtt{eng\_hi}$ times $10^{-3}$ (kW), the objective times $10^{-3}$ (kJ).
With loads that are other blocks' expressions (the joint model) the limits become rows instead of bounds (see the
joint model's LaTeX).  The relaxation is not convex (the equality of Eq. 3, the pack's square root): its optimum is
local, not a bound.
""" + SPLIT_DATA_LATEX + SPLIT_FUNCTIONS_LATEX


def export_loads(scenario: Scenario, n_s: int = 120) -> dict:
    """Loads of the small export scenario [W]: the first ``n_s`` seconds of the synthetic
    stop-and-go trace (traction from the road-load physics) and the A/C load of the scenario's
    initial cabin state and ambient at mid blower flow and evaporator set-point, divided by
    ``η_AC`` of the speed."""
    plant = scenario.plant
    trace = stop_and_go_trace().iloc[:n_s]
    v = trace["v_mps"].to_numpy(float)
    tr = trace_traction(v, plant.vehicle, plant.motor)
    c = plant.cabin
    w = 0.5 * (c.w_bl_min_kgps + c.w_bl_max_kgps)
    v_mean = 0.5 * (v + np.append(v[1:], v[-1]))
    p_ac = cab.ac_power_w(w, scenario.initial.t_cab_c, scenario.ambient.t_amb_c,
                          0.5 * (c.t_evap_sp_min_c + c.t_evap_sp_max_c), v_mean, c)
    return {"p_trac_w": tr["p_trac_w"], "p_ac_w": np.asarray(p_ac, float)}


def split_inputs(builder: str, p_trac_w, p_ac_w, plant: PlantParams | None, soc0_pct: float | None):
    """The loads, plant and start SOC of a stand-alone power-split model: as given (then ``plant`` and
    ``soc0_pct`` are required), or without loads the export scenario (:func:`export_loads` on the
    default scenario, with ``plant`` and ``soc0_pct`` if given).  Returns
    ``(p_trac_w, p_ac_w, plant, soc0_pct)``."""
    if p_trac_w is None or p_ac_w is None:  # the export scenario
        sc = load_scenario()
        plant = plant or sc.plant
        loads = export_loads(sc.replace(plant=plant))
        return loads["p_trac_w"], loads["p_ac_w"], plant, sc.initial.soc_pct if soc0_pct is None else soc0_pct
    if plant is None or soc0_pct is None:
        raise ParameterError(f"{builder}: given loads, the plant and soc0_pct are required")
    return p_trac_w, p_ac_w, plant, soc0_pct


def build_powersplit_nlp_model(p_trac_w=None, p_ac_w=None, plant: PlantParams | None = None,
                               soc0_pct: float | None = None) -> pyo.ConcreteModel:
    """Stand-alone nonlinear power-split block (relaxed engine mode, exact SOC dynamics) [J].

    Without loads, the small export scenario of
    :func:`hevptm.formulations.powersplit_mip.export_loads` (120 s of stop-and-go).
    """
    p_trac_w, p_ac_w, plant, soc0_pct = split_inputs("build_powersplit_nlp_model", p_trac_w, p_ac_w, plant, soc0_pct)
    m = pyo.ConcreteModel(name="powersplit_nlp", doc="power-split block, relaxed engine mode, exact SOC dynamics")
    horizon = add_horizon(m, len(np.asarray(p_trac_w)), plant.battery.dt_s)
    add_powersplit_block(m, horizon, plant, p_trac_w, p_ac_w, soc0_pct=soc0_pct,
                         formulation="nonlinear", engine_mode="relaxed")
    m.obj = pyo.Objective(expr=m.obj_j, doc="fuel energy + terminal SOC charge [J]")
    set_scaling(m, m.obj, POWER_SCALE)
    m.latex = LATEX
    return m

