"""Cabin/A/C block: the 4-state model of :mod:`hevptm.formulations.cabin` (Eqs. 1-2) over the
caller's time set.

Exchanged quantities: ``eta`` (the A/C efficiency factor ``η_AC`` per step: numbers, or a Pyomo
expression of a speed variable when the speed is optimized jointly) in, ``p_ac_w[k]`` (the
electrical A/C load, to the battery) out.  The physics functions are called, never re-typed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pyomo.environ as pyo

from .. import cabin as cab
from ..params import CabinParams, ParameterError
from ..scenario import load_scenario
from . import Horizon, add_horizon, as_indexed, param_var, set_param

__all__ = ["ComfortBand", "add_cabin_block", "STATE_NAMES", "SOLUTION_COLUMNS", "build_cabin_model", "LATEX",
           "CABIN_LATEX"]

#: Block state variables and the keys of an initial-state dict.
STATE_NAMES = (("t_cab", "t_cab_c"), ("t_int", "t_int_c"), ("t_shell", "t_shell_c"), ("t_evap", "t_evap_c"))
#: What the block exposes to :func:`hevptm.solvers.solution.solution_frame`, ``{component: column}``:
#: the states [°C] per node, the commands and the A/C load per step.
SOLUTION_COLUMNS = {**dict(STATE_NAMES), "w_bl": "w_bl_kgps", "t_evap_sp": "t_evap_sp_c", "p_ac_w": "p_ac_w"}


@dataclass(frozen=True)
class ComfortBand:
    """Hard comfort limits ``T_LL <= T_cab[t] <= T_UL[t]`` on the nodes ``t >= first_node`` [°C].

    ``t_ul_c`` is a number or one value per node (e.g. the cool-down ramp of
    :meth:`hevptm.formulations.params.ComfortParams.upper_limit_c`).  Node 0 is the measured initial state and
    may lie outside the band.
    """

    t_ll_c: float
    t_ul_c: object
    first_node: int = 1


def add_cabin_block(b, horizon: Horizon, cabin: CabinParams, *, x0: dict, t_amb_c, q_solar_w, eta=None,
                    comfort: ComfortBand | None = None,
                    evap_limits: bool = False, inputs=None):
    """Add the 4-state cabin model (Eqs. 1-2) over ``horizon`` to block ``b``.

    Parameters
    ----------
    b : Block
    horizon : Horizon
        The caller's state nodes ``time`` and input steps ``steps`` (step length ``dt_s``).
    cabin : CabinParams
    eta : numbers, indexed component or mapping, optional
        ``η_AC`` per step [-].  Numbers (or None = 1, standstill) become parameter variables
        ``b.eta`` (equal bounds, updatable by a persistent solver); a Pyomo component or mapping
        indexed by the steps (e.g. ``η_AC`` of a speed variable) is used as is.
    x0 : dict
        Initial ``t_cab_c, t_int_c, t_shell_c, t_evap_c`` [°C], fixed by equal bounds at the first
        node (e.g. ``scenario.initial.cabin``).
    t_amb_c, q_solar_w : number or array
        Ambient temperature [°C] and solar load [W] per step (parameter variables ``b.t_amb``,
        ``b.q_sol``; e.g. ``scenario.ambient``).
    comfort : ComfortBand, optional
        Hard comfort limits as bounds of ``t_cab`` (the joint model); the MPC layers add their own
        soft forms instead.
    evap_limits : bool
        Bound ``T_evap`` to ``[t_evap_min_c, t_evap_max_c]`` on the nodes after the first.
    inputs : dict, optional
        ``{"w_bl_kgps": array, "t_evap_sp_c": array}``: fix the inputs (a replayed A/C schedule).

    Components
    ----------
    States ``t_cab, t_int, t_shell, t_evap`` [°C] on ``time``; inputs ``w_bl`` [kg/s] and
    ``t_evap_sp`` [°C] on ``steps`` within the actuator limits; constraints ``dyn_cab, dyn_int,
    dyn_shell, dyn_evap``; expressions ``eta_ac`` [-] (the η_AC used) and ``p_comp_w, p_bl_w,
    p_ac_w`` [W] on ``steps`` (``P_comp/η_AC``, ``P_bl``, their sum).
    """
    c = cabin
    time, steps, dt = horizon.time, horizon.steps, horizon.dt_s
    missing = [key for _, key in STATE_NAMES if key not in x0]
    if missing:
        raise ParameterError(f"cabin x0: missing state(s) {missing}")
    first = time.first()
    b.t_cab = pyo.Var(time, initialize=x0["t_cab_c"], doc="cabin air temperature T_cab [°C]")
    b.t_int = pyo.Var(time, initialize=x0["t_int_c"], doc="interior mass temperature T_int [°C]")
    b.t_shell = pyo.Var(time, initialize=x0["t_shell_c"], doc="shell temperature T_shell [°C]")
    b.t_evap = pyo.Var(time, initialize=x0["t_evap_c"], doc="evaporator wall temperature T_evap [°C]")
    b.w_bl = pyo.Var(steps, bounds=(c.w_bl_min_kgps, c.w_bl_max_kgps),
                     initialize=0.5 * (c.w_bl_min_kgps + c.w_bl_max_kgps), doc="blower air flow W_bl [kg/s]")
    b.t_evap_sp = pyo.Var(steps, bounds=(c.t_evap_sp_min_c, c.t_evap_sp_max_c),
                          initialize=0.5 * (c.t_evap_sp_min_c + c.t_evap_sp_max_c),
                          doc="evaporator wall set-point T_evap^sp [°C]")
    for name, key in STATE_NAMES:
        set_param(getattr(b, name)[first], x0[key])
    if evap_limits:
        for t in time:
            if t != first:
                b.t_evap[t].setlb(c.t_evap_min_c)
                b.t_evap[t].setub(c.t_evap_max_c)
    if inputs is not None:
        for name, key in (("w_bl", "w_bl_kgps"), ("t_evap_sp", "t_evap_sp_c")):
            vals = np.asarray(inputs[key], dtype=float)
            if vals.shape != (len(steps),):
                raise ParameterError(f"cabin inputs: {key} needs {len(steps)} values, got shape {vals.shape}")
            for k, val in zip(steps, vals):
                getattr(b, name)[k].fix(float(val))
    param_var(b, "t_amb", steps, t_amb_c, "ambient temperature preview T_amb [°C] (parameter: lb == ub)")
    param_var(b, "q_sol", steps, q_solar_w, "solar load preview Q_sol [W] (parameter: lb == ub)")
    if eta is None:
        eta = param_var(b, "eta", steps, 1.0, "A/C efficiency factor preview eta_AC(V) [-] (parameter: lb == ub)")
    else:
        eta = as_indexed(b, "eta", steps, eta, "A/C efficiency factor eta_AC(V) [-] (parameter: lb == ub)")
    b.eta_ac = pyo.Expression(steps, rule=lambda b, k: eta[k], doc="A/C efficiency factor eta_AC used [-]")

    def _step(b, k):
        return cab.cabin_step(b.t_cab[k], b.t_int[k], b.t_shell[k], b.t_evap[k], b.w_bl[k], b.t_amb[k],
                              b.q_sol[k], c, dt_s=dt)

    b.dyn_cab = pyo.Constraint(steps, rule=lambda b, k: b.t_cab[k + 1] == _step(b, k)[0],
                               doc="cabin air energy balance, Eq. (1) [°C]")
    b.dyn_int = pyo.Constraint(steps, rule=lambda b, k: b.t_int[k + 1] == _step(b, k)[1],
                               doc="interior mass energy balance, Eq. (1) [°C]")
    b.dyn_shell = pyo.Constraint(steps, rule=lambda b, k: b.t_shell[k + 1] == _step(b, k)[2],
                                 doc="shell energy balance, Eq. (1) [°C]")
    b.dyn_evap = pyo.Constraint(steps, rule=lambda b, k: b.t_evap[k + 1] == cab.evap_step_c(b.t_evap[k], b.t_evap_sp[k], c, dt_s=dt),
                                doc="evaporator wall lag, Eq. (2) [°C]")
    b.p_comp_w = pyo.Expression(steps, rule=lambda b, k: cab.compressor_power_w(b.w_bl[k], b.t_cab[k], b.t_amb[k], b.t_evap[k], c) / eta[k],
                                doc="compressor electrical power P_comp/eta_AC [W]")
    b.p_bl_w = pyo.Expression(steps, rule=lambda b, k: cab.blower_power_w(b.w_bl[k], c), doc="blower power P_bl [W]")
    b.p_ac_w = pyo.Expression(steps, rule=lambda b, k: b.p_comp_w[k] + b.p_bl_w[k], doc="A/C electrical load P_A/C [W]")
    if comfort is not None:
        # as bounds of T_cab (no constraint rows): T_LL <= T_cab[t] <= T_UL(t)
        t_ul = np.broadcast_to(np.asarray(comfort.t_ul_c, dtype=float), (len(time),))
        for t, ul in zip(time, t_ul):
            if t >= comfort.first_node:
                if ul < comfort.t_ll_c:
                    raise ParameterError(f"comfort band at node {t}: T_UL = {ul:g} °C is below T_LL = {comfort.t_ll_c:g} °C")
                b.t_cab[t].setlb(comfort.t_ll_c)
                b.t_cab[t].setub(float(ul))
        b.t_cab.doc = "cabin air temperature T_cab [°C], bounded by the comfort band T_LL <= T_cab <= T_UL(t)"
    return b


#: The cabin and A/C equations of :mod:`hevptm.formulations.cabin` (Eqs. 1-2 and the power model) as
#: LaTeX, shared by the LaTeX forms of the A/C models and of the blocks (``\Delta`` is the model step).
CABIN_LATEX = r"""
\paragraph{Cabin and A/C model} (\texttt{formulations/cabin.py}; explicit Euler over the model step $\Delta$;
with $T_{mix}$, $\varepsilon_e$, $T_{sa}$, $Q_e$ evaluated at $(W_{bl,i},T_{cab,i},T_{amb,i},T_{evap,i})$):
\[
\begin{aligned}
&T_{mix} = r\,T_{cab} + (1-r)\,T_{amb},\qquad
 \varepsilon_e(W) = 1 - e^{-UA_e/(W c_p)},\qquad
 T_{sa} = T_{mix} - \varepsilon_e(W_{bl})\,(T_{mix} - T_{evap})\\
&Q_e = L\,W_{bl}\,c_p\,\varepsilon_e(W_{bl})\,(T_{mix} - T_{evap}),\qquad
 \mathrm{COP} = \kappa\,\frac{T_{evap} + 273.15}{T_{amb} + \Delta T_c - T_{evap}},\qquad
 P_{comp}(W_{bl},T_{cab},T_{amb},T_{evap}) = \frac{Q_e}{\mathrm{COP}}\\
&P_{bl}(W_{bl}) = p_0 + k_{bl}\,W_{bl}^3,\qquad
 \eta_{AC}(V) = 1 + g\,\frac{1 - e^{-V/v_0}}{1 - e^{-25/v_0}}\\
&f_{T_{cab}}:\ \ T_{cab,i+1} = T_{cab,i} + \frac{\Delta}{C_{cab}}\Big[W_{bl,i}\,c_p\,(T_{sa,i} - T_{cab,i})
   + UA_{ci}(T_{int,i} - T_{cab,i}) + UA_{cs}(T_{shell,i} - T_{cab,i}) + Q_{occ}\Big]\\
&\phantom{f_{T_{cab}}:\ \ } T_{int,i+1} = T_{int,i} + \frac{\Delta}{C_{int}}\Big[UA_{ci}(T_{cab,i} - T_{int,i}) + f_s\,Q_{sol,i}\Big]\\
&\phantom{f_{T_{cab}}:\ \ } T_{shell,i+1} = T_{shell,i} + \frac{\Delta}{C_{shell}}\Big[UA_{cs}(T_{cab,i} - T_{shell,i})
   + UA_{sa}(T_{amb,i} - T_{shell,i}) + (1-f_s)\,Q_{sol,i}\Big]\\
&T_{evap,i+1} = T_{evap,i} + \big(1 - e^{-\Delta/\tau_e}\big)\big(T^{sp}_{evap,i} - T_{evap,i}\big)
\end{aligned}
\]
Symbols and data (\texttt{data/cabin.yaml}, section \texttt{cabin}):
$C_{cab}, C_{int}, C_{shell}$ = \texttt{c\_cab\_jpk}, \texttt{c\_int\_jpk}, \texttt{c\_shell\_jpk};
$UA_{ci}, UA_{cs}, UA_{sa}, UA_e$ = \texttt{ua\_cab\_int\_wpk}, \texttt{ua\_cab\_shell\_wpk}, \texttt{ua\_shell\_amb\_wpk}, \texttt{ua\_evap\_wpk};
$f_s$ = \texttt{solar\_frac\_int}; $Q_{occ}$ = \texttt{q\_occupant\_w}; $r$ = \texttt{recirc\_frac}; $c_p$ = \texttt{cp\_air\_jpkgk};
$L$ = \texttt{latent\_factor}; $\tau_e$ = \texttt{tau\_evap\_s}; $\kappa$ = \texttt{carnot\_frac}; $\Delta T_c$ = \texttt{dt\_cond\_k};
$p_0, k_{bl}$ = \texttt{bl\_p0\_w}, \texttt{bl\_k\_w\_per\_kgps3}; $g, v_0$ = \texttt{eta\_ac\_gain}, \texttt{eta\_ac\_v0\_mps};
$W_{bl}^{min}, W_{bl}^{max}$ = \texttt{w\_bl\_min\_kgps}, \texttt{w\_bl\_max\_kgps};
$T^{sp,min}_{evap}, T^{sp,max}_{evap}$ = \texttt{t\_evap\_sp\_min\_c}, \texttt{t\_evap\_sp\_max\_c};
$T^{min}_{evap}, T^{max}_{evap}$ = \texttt{t\_evap\_min\_c}, \texttt{t\_evap\_max\_c}.
"""

LATEX = r"""
The cabin/A/C block (\texttt{formulations/blocks/cabin.py}) over the caller's time set as a stand-alone model: sets
$\mathcal{K}^+ = \{0,\dots,N\}$ (state nodes, \texttt{time}), $\mathcal{K} = \{0,\dots,N-1\}$ (input steps of
$\Delta = 1$ s, \texttt{steps}); decision variables $W_{bl,k}$ ($\mathtt{w\_bl}$), $T^{sp}_{evap,k}$
($\mathtt{t\_evap\_sp}$) on $\mathcal{K}$ and the states $T_{cab,t}, T_{int,t}, T_{shell,t}, T_{evap,t}$ ($\mathtt{t\_cab}$,
$\mathtt{t\_int}$, $\mathtt{t\_shell}$, $\mathtt{t\_evap}$) on $\mathcal{K}^+\setminus\{0\}$ (node 0 is the given state,
held by equal bounds).
\[
\begin{aligned}
&\min\ \ \Delta\sum_{k\in\mathcal{K}} P_{A/C,k}\ [\mathrm{J}] && && (\mathtt{obj})
\end{aligned}
\]
subject to
\[
\begin{aligned}
&T_{cab,k+1} = f_{T_{cab}}(\cdot)_{cab} && k\in\mathcal{K} && (\mathtt{dyn\_cab},\ \text{Eq. 1})\\
&T_{int,k+1} = f_{T_{cab}}(\cdot)_{int} && k\in\mathcal{K} && (\mathtt{dyn\_int},\ \text{Eq. 1})\\
&T_{shell,k+1} = f_{T_{cab}}(\cdot)_{shell} && k\in\mathcal{K} && (\mathtt{dyn\_shell},\ \text{Eq. 1})\\
&T_{evap,k+1} = T_{evap,k} + (1-e^{-\Delta/\tau_e})(T^{sp}_{evap,k}-T_{evap,k}) && k\in\mathcal{K} && (\mathtt{dyn\_evap},\ \text{Eq. 2})\\
&W_{bl}^{min} \le W_{bl,k} \le W_{bl}^{max},\quad T^{sp,min}_{evap} \le T^{sp}_{evap,k} \le T^{sp,max}_{evap}
  && k\in\mathcal{K} && (\text{bounds of }\mathtt{w\_bl},\ \mathtt{t\_evap\_sp})\\
&T^{LL} \le T_{cab,t} \le T^{UL}_t\ \text{(comfort band, as bounds)},\quad T^{min}_{evap} \le T_{evap,t} \le T^{max}_{evap}
  && t\in\mathcal{K}^+\setminus\{0\} && (\text{bounds of }\mathtt{t\_cab},\ \mathtt{t\_evap})\\
&(T_{cab,0},T_{int,0},T_{shell,0},T_{evap,0}) = x_0;\quad T_{amb,k},\ Q_{sol,k},\ \eta_{AC,k}\ \text{given}
  && k\in\mathcal{K} && (\text{parameter variables, } lb = ub:\ \mathtt{t\_amb},\ \mathtt{q\_sol},\ \mathtt{eta})
\end{aligned}
\]
with
\[
\begin{aligned}
&\eta_{AC,k} = \eta_{AC}(\bar v_k)\ \text{(numbers here; the speed block's expression in the joint model)} && k\in\mathcal{K} && (\mathtt{eta\_ac})\\
&P^{el}_{comp,k} = P_{comp}(W_{bl,k},T_{cab,k},T_{amb,k},T_{evap,k})/\eta_{AC,k},\quad P^{el}_{bl,k} = P_{bl}(W_{bl,k}),\quad
 P_{A/C,k} = P^{el}_{comp,k} + P^{el}_{bl,k} && k\in\mathcal{K} && (\mathtt{p\_comp\_w},\ \mathtt{p\_bl\_w},\ \mathtt{p\_ac\_w})
\end{aligned}
\]
The export scenario: $T^{LL} = 22$ \textdegree{}C, $T^{UL}_t = 27$ \textdegree{}C, $x_0$ with $T_{cab,0} = 26.5$ \textdegree{}C and
$T_{evap,0} = 8$ \textdegree{}C (the other states from \texttt{data/scenario.yaml}), $\eta_{AC}$ of a constant 12 m/s.  No
scaling is declared (temperatures in \textdegree{}C, powers enter only the objective).
""" + CABIN_LATEX


def build_cabin_model(n: int = 60, v_mps: float = 12.0, cabin: CabinParams | None = None) -> pyo.ConcreteModel:
    """Stand-alone cabin block: least A/C energy [J] that keeps the cabin in a comfort band.

    Export scenario: ``n`` seconds at constant speed ``v_mps``, the cabin already cooled
    (``T_cab`` 26.5 °C, ``T_evap`` 8 °C, the rest from ``data/scenario.yaml``), band 22-27 °C.
    """
    sc = load_scenario()
    c = cabin or sc.plant.cabin
    m = pyo.ConcreteModel(name="cabin_block", doc="cabin/A/C block, least A/C energy in a comfort band")
    horizon = add_horizon(m, n, 1.0)
    m.cabin = pyo.Block()
    x0 = dict(sc.initial.cabin, t_cab_c=26.5, t_evap_c=8.0)
    add_cabin_block(m.cabin, horizon, c, eta=cab.eta_ac(np.full(n, float(v_mps)), c), x0=x0,
                    t_amb_c=sc.ambient.t_amb_c, q_solar_w=sc.ambient.q_solar_w,
                    comfort=ComfortBand(sc.comfort.t_ll_c, sc.comfort.t_ul_c), evap_limits=True)
    m.obj = pyo.Objective(expr=sum(m.cabin.p_ac_w[k] for k in m.steps) * horizon.dt_s, doc="A/C energy [J]")
    m.latex = LATEX
    return m
