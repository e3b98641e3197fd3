"""Two-layer A/C MPC for eco-cooling (paper §IV-B): scheduling NLP (Eq. 5) and piloting NLP (Eq. 6).

Both layers are Pyomo models over the 4-state cabin model of :mod:`hevptm.formulations.cabin`
(the physics functions are called, never re-typed).  They are built as *blocks* over the caller's
time sets (:class:`hevptm.formulations.blocks.Horizon`) on the cabin block
:func:`hevptm.formulations.blocks.cabin.add_cabin_block`, so that a larger model can compose them
(joint co-optimization), and as stand-alone models (the model owns the sets ``K`` = nodes and
``U`` = steps; block plus objective) for the receding-horizon loop of :mod:`hevptm.control.hmpc`
and for export.

Everything that changes between receding-horizon solves is a Pyomo ``Var`` whose lower and upper
bounds are equal ("parameter variables"), so that the persistent IPOPT bridge
(``hevptm_ipopt_persistent``) compiles the model once and only reads bounds afterwards:

* the initial state ``t_cab[0], t_int[0], t_shell[0], t_evap[0]`` (full state measurement),
* the speed preview as the A/C efficiency ``eta[i] = η_AC(V)`` per model step,
* ambient temperature ``t_amb[i]`` and solar load ``q_sol[i]``,
* the comfort upper limit ``t_ul[i]`` (scheduling) or the reference ``t_ref[i]`` (piloting).

Use :func:`set_param` to set one of them.  The values they start from (initial state, ambient,
comfort upper limit or reference) are passed in by the caller; the comfort band (``T_sp``,
``T_LL``, ``T_UL``) is the scenario's :class:`~hevptm.formulations.params.ComfortParams`
(``data/scenario.yaml``), the weights and horizons :class:`ACMPCParams` (``data/ac_mpc.yaml``).

Scheduling layer (Eq. 5), horizon ``H_l`` with model step ``Δ`` (default 180 s, 5 s)::

    min  Σ_i Δ [ P_comp,i/η_i + P_bl,i + B (η_i - 1)/(ε_i + D) + ρ_ε ε_i + w_v (s_i + r_i) ]
         + H_l λ (T_sp - mean_i T_cab,i)²
    s.t. x_{i+1} = f(x_i, u_i; T_amb, Q_sol, Δ)                (Eqs. 1-2, cabin.cabin_step/evap_step_c)
         T_LL - r_i <= T_cab,i <= T_UL,i - ε_i + s_i,   s_i, r_i >= 0
         0 <= T_evap,i <= 12 °C,  0.05 <= W_bl <= 0.15 kg/s,  3 <= T_evap^sp <= 10 °C,  0 <= ε <= 3 °C

Deviations from Eq. (5), all documented in ``data/ac_mpc.yaml``: (i) the comfort bounds are soft
(exact penalty ``w_v``) because a hot cabin starts above ``T_UL``; (ii) a tiny ``ρ_ε ε`` term makes
ε unique where ``η_AC = 1`` (standstill), where the IOCH term vanishes; (iii) the model step is
``Δ`` (coarser than the plant's 1 s) to meet the real-time budget.

Piloting layer (Eq. 6), horizon ``H_s`` at 1 s::

    min  Σ_{i<H_s} (P_comp,i/η_i + P_bl,i) + w_c Σ_{i=1..H_s} (T_cab,i - T_ref,i)²,
         T_ref,i = T_UL - ε(i|k)  (from the scheduling layer)

The paper's Eq. (6) writes ``P_comp``; we divide by ``η_AC`` so that the piloting cost is the drawn
electrical power, as in Eq. (5) and the plant.

References
----------
Hwang, Amini, Kolmanovsky et al., "Sequential optimization of speed, thermal load, and power split
in connected HEVs", ACC 2019, §IV-B, Eqs. (5)-(6).
"""

from __future__ import annotations

import numpy as np
import pyomo.environ as pyo

from . import cabin as cab
from .blocks import Horizon, add_horizon, param_var, set_param
from .blocks.cabin import CABIN_LATEX, add_cabin_block
from .params import ACMPCParams, CabinParams, ComfortParams, ParameterError, load_ac_mpc
from .scenario import load_scenario
from .vehicle import step_kinematics

__all__ = [
    "ACMPCParams", "load_ac_mpc", "add_scheduling_block", "add_piloting_block",
    "build_scheduling_model", "build_piloting_model", "build_ac_scheduling_model",
    "build_ac_piloting_model", "set_param", "eta_preview", "block_means", "LATEX_SCHEDULING",
    "LATEX_PILOTING", "SCHEDULING_LATEX", "PILOTING_LATEX", "CABIN_LATEX",
]


# --------------------------------------------------------------------------------------------
# helpers


def eta_preview(v_mps) -> np.ndarray:
    """Per-step mean speed of a speed trace, as the simulator uses it [m/s] (for ``η_AC``)."""
    return step_kinematics(np.asarray(v_mps, dtype=float))[0]


def block_means(values: np.ndarray, start: int, n_blocks: int, block: int) -> np.ndarray:
    """Means of ``values[start + j*block : start + (j+1)*block]`` for ``j < n_blocks``; beyond the
    end of ``values`` the last value is held."""
    values = np.asarray(values, dtype=float)
    idx = np.minimum(np.arange(start, start + n_blocks * block), len(values) - 1)
    return values[idx].reshape(n_blocks, block).mean(axis=1)


# --------------------------------------------------------------------------------------------
# blocks (over the caller's time sets, :class:`hevptm.formulations.blocks.Horizon`)


def add_scheduling_block(b, horizon: Horizon, cabin: CabinParams, mp: ACMPCParams, comfort: ComfortParams, *,
                         x0: dict, t_amb_c, q_solar_w, t_ul_c=None, eta=None):
    """Add the scheduling layer of Eq. (5) (without objective) to block ``b`` over ``horizon``
    (model step ``horizon.dt_s``; the stand-alone model uses ``H_l / Δ`` steps of ``Δ``).

    Adds the cabin block (:func:`hevptm.formulations.blocks.cabin.add_cabin_block`, with ``x0``,
    ``t_amb_c``, ``q_solar_w`` and ``eta`` as there) plus: slack ``eps`` [K] on the nodes in
    ``[0, eps_max]``, comfort-violation slacks ``viol_hi, viol_lo`` [K] >= 0, parameter variables
    ``t_ul`` [°C] (comfort upper limit per node: ``t_ul_c``, a number or one value per node;
    default the comfort band's constant ``T_UL``), the soft comfort constraints ``comfort_hi,
    comfort_lo`` (``T_LL`` of ``comfort``), the evaporator bounds ``0 <= t_evap <= 12 °C`` (as Var
    bounds on the nodes after the first), and the cost expressions (in J, i.e. summed over the
    seconds of the horizon) ``cost_power_j``, ``cost_ioch_j``, ``cost_sp_j`` (``T_sp`` of
    ``comfort``), ``cost_reg_j`` and their sum ``cost_j``.
    """
    add_cabin_block(b, horizon, cabin, eta=eta, x0=x0, t_amb_c=t_amb_c, q_solar_w=q_solar_w, evap_limits=True)
    eta = b.eta_ac
    K, U, dt = horizon.time, horizon.steps, horizon.dt_s
    n = len(U)
    b.eps = pyo.Var(K, bounds=(0.0, mp.eps_max_c), initialize=0.5, doc="IOCH slack eps: upper bound T_UL - eps [K]")
    b.viol_hi = pyo.Var(K, bounds=(0.0, None), initialize=0.0, doc="violation of T_cab <= T_UL - eps [K]")
    b.viol_lo = pyo.Var(K, bounds=(0.0, None), initialize=0.0, doc="violation of T_cab >= T_LL [K]")
    param_var(b, "t_ul", K, comfort.t_ul_c if t_ul_c is None else t_ul_c,
              "comfort upper limit T_UL [°C] (parameter: lb == ub)")
    b.comfort_hi = pyo.Constraint(K, rule=lambda b, i: b.t_cab[i] - b.t_ul[i] + b.eps[i] - b.viol_hi[i] <= 0,
                                  doc="T_cab <= T_UL - eps (soft) [°C]")
    b.comfort_lo = pyo.Constraint(K, rule=lambda b, i: b.t_cab[i] + b.viol_lo[i] >= comfort.t_ll_c,
                                  doc="T_cab >= T_LL (soft) [°C]")
    H = n * dt
    b.cost_power_j = pyo.Expression(expr=dt * sum(b.p_ac_w[i] for i in U), doc="A/C energy [J]")
    b.cost_ioch_j = pyo.Expression(expr=dt * sum(mp.b_ioch_wk * (eta[i] - 1.0) / (b.eps[i] + mp.d_ioch_k) for i in U),
                                   doc="IOCH term B (eta-1)/(eps+D) [J]")
    b.mean_t_cab = pyo.Expression(expr=sum(b.t_cab[i] for i in K) / (n + 1), doc="mean cabin temperature [°C]")
    b.cost_sp_j = pyo.Expression(expr=H * mp.lambda_sp_w_per_k2 * (comfort.t_sp_c - b.mean_t_cab) ** 2,
                                 doc="set-point term lambda (T_sp - mean T_cab)^2 summed over the horizon [J]")
    b.cost_reg_j = pyo.Expression(expr=dt * sum(mp.rho_eps_w_per_k * b.eps[i]
                                                 + mp.w_viol_w_per_k * (b.viol_hi[i] + b.viol_lo[i]) for i in K),
                                  doc="eps regularization and comfort-violation penalty [J]")
    b.cost_j = pyo.Expression(expr=b.cost_power_j + b.cost_ioch_j + b.cost_sp_j + b.cost_reg_j,
                              doc="scheduling cost of Eq. (5) [J]")
    return b


def add_piloting_block(b, horizon: Horizon, cabin: CabinParams, mp: ACMPCParams, *, x0: dict, t_amb_c, q_solar_w,
                       t_ref_c, eta=None):
    """Add the piloting layer of Eq. (6) (without objective) to block ``b`` over ``horizon`` (1-s steps).

    Adds the cabin block (as :func:`add_scheduling_block`) plus the reference parameter variables
    ``t_ref`` [°C] on the nodes (``t_ref_c``, a number or one value per node: ``T_UL - ε(i|k)``
    from the scheduling layer), and ``cost_power_j``, ``cost_track_j`` and ``cost_j`` [J].
    """
    add_cabin_block(b, horizon, cabin, eta=eta, x0=x0, t_amb_c=t_amb_c, q_solar_w=q_solar_w)
    K, U = horizon.time, horizon.steps
    first = K.first()
    param_var(b, "t_ref", K, t_ref_c, "reference T_UL - eps(i|k) from the scheduling layer [°C] (parameter)")
    b.cost_power_j = pyo.Expression(expr=horizon.dt_s * sum(b.p_ac_w[i] for i in U), doc="A/C energy [J]")
    b.cost_track_j = pyo.Expression(expr=mp.w_c_w_per_k2 * sum((b.t_cab[i] - b.t_ref[i]) ** 2 for i in K if i != first),
                                    doc="tracking term w_c (T_cab - T_ref)^2 [J]")
    b.cost_j = pyo.Expression(expr=b.cost_power_j + b.cost_track_j, doc="piloting cost of Eq. (6) [J]")
    return b


# --------------------------------------------------------------------------------------------
# stand-alone models

OBJECTIVE_SCALE_J = 1e3  # objectives in kJ


def _set_eta(m, eta) -> None:
    if eta is None:
        return
    eta = np.asarray(eta, dtype=float)
    if eta.shape != (len(m.U),):
        raise ParameterError(f"eta: expected {len(m.U)} values (one per model step), got shape {eta.shape}")
    for i in m.U:
        set_param(m.eta[i], eta[i])


def build_scheduling_model(cabin: CabinParams, mp: ACMPCParams, comfort: ComfortParams, *, x0: dict, t_amb_c: float,
                           q_solar_w: float, t_ul_c=None, eta: np.ndarray | None = None, n_steps: int | None = None,
                           dt_s: float | None = None) -> pyo.ConcreteModel:
    """Stand-alone scheduling NLP of Eq. (5): :func:`add_scheduling_block` plus ``min cost_j``.

    Parameters
    ----------
    cabin, mp, comfort
        Cabin model, MPC settings and comfort band (a :class:`~hevptm.formulations.scenario.Scenario`
        holds all three: ``sc.plant.cabin``, ``sc.controllers.ac_mpc``, ``sc.comfort``).
    x0 : dict
        Initial cabin state ``t_cab_c, t_int_c, t_shell_c, t_evap_c`` [°C].
    t_amb_c, q_solar_w : float or array
        Ambient temperature [°C] and solar load [W] over the horizon.
    t_ul_c : float or array, optional
        Comfort upper limit per node [°C]; default the comfort band's ``T_UL``.
    eta : array, optional
        ``η_AC`` per model step (length ``n_steps``); default 1 (standstill).
    n_steps, dt_s : optional
        Model steps and step [s]; default ``H_l / Δ`` steps of ``Δ`` (``mp``).
    """
    m = pyo.ConcreteModel(name="ac_scheduling", doc="A/C MPC scheduling layer, paper Eq. (5)")
    horizon = add_horizon(m, mp.n_sched if n_steps is None else int(n_steps),
                          mp.dt_sched_s if dt_s is None else float(dt_s), time_name="K", steps_name="U")
    add_scheduling_block(m, horizon, cabin, mp, comfort, x0=x0, t_amb_c=t_amb_c, q_solar_w=q_solar_w, t_ul_c=t_ul_c)
    _set_eta(m, eta)
    m.obj = pyo.Objective(expr=m.cost_j / OBJECTIVE_SCALE_J, sense=pyo.minimize, doc="Eq. (5) cost [kJ]")
    m.latex = LATEX_SCHEDULING  # indexed form for ``hevptm export --format latex``
    return m


def build_piloting_model(cabin: CabinParams, mp: ACMPCParams, *, x0: dict, t_amb_c: float, q_solar_w: float,
                         t_ref_c, eta: np.ndarray | None = None, n_steps: int | None = None) -> pyo.ConcreteModel:
    """Stand-alone piloting NLP of Eq. (6): :func:`add_piloting_block` plus ``min cost_j``
    (arguments as :func:`build_scheduling_model`; ``t_ref_c`` the reference per node [°C])."""
    m = pyo.ConcreteModel(name="ac_piloting", doc="A/C MPC piloting layer, paper Eq. (6)")
    horizon = add_horizon(m, mp.n_pilot if n_steps is None else int(n_steps), 1.0, time_name="K", steps_name="U")
    add_piloting_block(m, horizon, cabin, mp, x0=x0, t_amb_c=t_amb_c, q_solar_w=q_solar_w, t_ref_c=t_ref_c)
    _set_eta(m, eta)
    m.obj = pyo.Objective(expr=m.cost_j / OBJECTIVE_SCALE_J, sense=pyo.minimize, doc="Eq. (6) cost [kJ]")
    m.latex = LATEX_PILOTING  # indexed form for ``hevptm export --format latex``
    return m


def _default_speed(n_s: int) -> np.ndarray:
    """Small default scenario: 40 s stop, then 20 m/s cruise (per-second speeds)."""
    v = np.full(n_s + 1, 20.0)
    v[: min(40, n_s)] = 0.0
    return v


def _export_inputs(sc) -> dict:
    return {"x0": sc.initial.cabin, "t_amb_c": sc.ambient.t_amb_c, "q_solar_w": sc.ambient.q_solar_w}


def build_ac_scheduling_model(n_steps: int = 12, dt_s: float = 5.0) -> pyo.ConcreteModel:
    """Export scenario: 60 s scheduling horizon (12 × 5 s) from the default scenario's initial cabin
    state (30 °C), ambient and comfort band; stop then 20 m/s."""
    sc = load_scenario()
    cabin = sc.plant.cabin
    eta_s = cab.eta_ac(eta_preview(_default_speed(int(n_steps * dt_s))), cabin)
    return build_scheduling_model(cabin, sc.controllers.ac_mpc, sc.comfort, **_export_inputs(sc), n_steps=n_steps,
                                  dt_s=dt_s, eta=block_means(eta_s, 0, n_steps, int(round(dt_s))))


def build_ac_piloting_model(n_steps: int = 10) -> pyo.ConcreteModel:
    """Export scenario: 10 s piloting horizon at standstill from the default scenario's initial cabin
    state (30 °C) and ambient, tracking the reference ``T_UL`` (27 °C)."""
    sc = load_scenario()
    return build_piloting_model(sc.plant.cabin, sc.controllers.ac_mpc, **_export_inputs(sc), t_ref_c=sc.comfort.t_ul_c,
                                n_steps=n_steps)


_CABIN_CONSTRAINTS_LATEX = r"""
&T_{cab,i+1} = f_{T_{cab}}(\cdot)_{cab} && \forall i\in\mathcal{U} && (\mathtt{dyn\_cab},\ \text{Eq. 1})\\
&T_{int,i+1} = f_{T_{cab}}(\cdot)_{int} && \forall i\in\mathcal{U} && (\mathtt{dyn\_int},\ \text{Eq. 1})\\
&T_{shell,i+1} = f_{T_{cab}}(\cdot)_{shell} && \forall i\in\mathcal{U} && (\mathtt{dyn\_shell},\ \text{Eq. 1})\\
&T_{evap,i+1} = T_{evap,i} + (1-e^{-\Delta/\tau_e})(T^{sp}_{evap,i}-T_{evap,i}) && \forall i\in\mathcal{U} && (\mathtt{dyn\_evap},\ \text{Eq. 2})\\
&W_{bl}^{min} \le W_{bl,i} \le W_{bl}^{max},\quad T^{sp,min}_{evap} \le T^{sp}_{evap,i} \le T^{sp,max}_{evap}
  && \forall i\in\mathcal{U} && (\text{bounds of }\mathtt{w\_bl},\ \mathtt{t\_evap\_sp})\\"""

_CABIN_EXPRESSIONS_LATEX = r"""
&P^{el}_{comp,i} = P_{comp}(W_{bl,i},T_{cab,i},T_{amb,i},T_{evap,i})/\eta_{AC,i},\quad P^{el}_{bl,i} = P_{bl}(W_{bl,i}),\quad
 P_{A/C,i} = P^{el}_{comp,i} + P^{el}_{bl,i} && \forall i\in\mathcal{U} && (\mathtt{p\_comp\_w},\ \mathtt{p\_bl\_w},\ \mathtt{p\_ac\_w})\\"""

_CABIN_INPUTS_LATEX = r"""
&(T_{cab,0},T_{int,0},T_{shell,0},T_{evap,0}) = x(k)\ \text{(measured)};\quad T_{amb,i},\ Q_{sol,i},\ \eta_{AC,i}\ \text{(preview)}
  && \forall i\in\mathcal{U} && (\text{parameter variables, } lb = ub:\ \mathtt{t\_amb},\ \mathtt{q\_sol},\ \mathtt{eta})\\"""

LATEX_SCHEDULING = r"""
Sets $\mathcal{K}=\{0,\dots,N\}$ (state nodes), $\mathcal{U}=\{0,\dots,N-1\}$ (input steps), $N = H_l/\Delta$;
decision variables $W_{bl,i}, T^{sp}_{evap,i}$ ($i\in\mathcal{U}$; $\mathtt{w\_bl}$, $\mathtt{t\_evap\_sp}$),
$T_{cab,i}, T_{int,i}, T_{shell,i}, T_{evap,i}$ ($i\in\mathcal{K}\setminus\{0\}$; $\mathtt{t\_cab}$, $\mathtt{t\_int}$, $\mathtt{t\_shell}$,
$\mathtt{t\_evap}$; node 0 is the measured state, held by equal bounds), $\epsilon_i, s_i, r_i$ ($i\in\mathcal{K}$;
$\mathtt{eps}$, $\mathtt{viol\_hi}$, $\mathtt{viol\_lo}$).
\[
\begin{aligned}
&\min\ \ \frac{1}{10^3}\Big(\underbrace{\Delta\sum_{i\in\mathcal{U}} P_{A/C,i}}_{\mathtt{cost\_power\_j}}
  + \underbrace{\Delta\sum_{i\in\mathcal{U}} B\,\frac{\eta_{AC,i}-1}{\epsilon_i+D}}_{\mathtt{cost\_ioch\_j}}
  + \underbrace{H_l\,\lambda\Big(T^{sp}_{cab} - \bar T_{cab}\Big)^2}_{\mathtt{cost\_sp\_j}}
  + \underbrace{\Delta\sum_{i\in\mathcal{K}}\big[\rho_\epsilon \epsilon_i + w_v(s_i+r_i)\big]}_{\mathtt{cost\_reg\_j}}\Big)
  \ [\mathrm{kJ}] && (\mathtt{obj},\ \text{Eq. 5})\\
&\bar T_{cab} = \frac{1}{N+1}\sum_{i\in\mathcal{K}} T_{cab,i} && (\mathtt{mean\_t\_cab})
\end{aligned}
\]
subject to
\[
\begin{aligned}""" + _CABIN_CONSTRAINTS_LATEX + r"""
&T_{cab,i} - T^{UL}_{cab,i} + \epsilon_i - s_i \le 0 && \forall i\in\mathcal{K} && (\mathtt{comfort\_hi})\\
&T_{cab,i} + r_i \ge T^{LL}_{cab} && \forall i\in\mathcal{K} && (\mathtt{comfort\_lo})\\
&0 \le \epsilon_i \le \epsilon^{max},\quad s_i \ge 0,\quad r_i \ge 0 && \forall i\in\mathcal{K}
  && (\text{bounds of }\mathtt{eps},\ \mathtt{viol\_hi},\ \mathtt{viol\_lo})\\
&T^{min}_{evap} \le T_{evap,i} \le T^{max}_{evap} && \forall i\in\mathcal{K}\setminus\{0\} && (\text{bounds of }\mathtt{t\_evap})\\"""\
    + _CABIN_INPUTS_LATEX + r"""
&T^{UL}_{cab,i}\ \text{(comfort upper limit)} && \forall i\in\mathcal{K} && (\text{parameter variable }\mathtt{t\_ul})
\end{aligned}
\]
with
\[
\begin{aligned}""" + _CABIN_EXPRESSIONS_LATEX + r"""
\end{aligned}
\]
Weights and limits (\texttt{data/ac\_mpc.yaml}, section \texttt{ac\_mpc}): $B$ = \texttt{b\_ioch\_wk}, $D$ = \texttt{d\_ioch\_k},
$\lambda$ = \texttt{lambda\_sp\_w\_per\_k2}, $\rho_\epsilon$ = \texttt{rho\_eps\_w\_per\_k}, $w_v$ = \texttt{w\_viol\_w\_per\_k},
$\epsilon^{max}$ = \texttt{eps\_max\_c}, $H_l = N\Delta$ (\texttt{h\_long\_s}, \texttt{dt\_sched\_s}); comfort band
(\texttt{data/scenario.yaml}, section \texttt{comfort}): $T^{sp}_{cab}$ = \texttt{t\_sp\_c}, $T^{LL}_{cab}$ = \texttt{t\_ll\_c},
$T^{UL}_{cab,i}$ from \texttt{t\_ul\_c} and \texttt{cooldown\_rate\_c\_per\_s}.
""" + CABIN_LATEX

LATEX_PILOTING = r"""
Sets $\mathcal{K}=\{0,\dots,N\}$ (state nodes), $\mathcal{U}=\{0,\dots,N-1\}$ (input steps of $\Delta = 1$ s), $N = H_s$;
decision variables $W_{bl,i}, T^{sp}_{evap,i}$ ($i\in\mathcal{U}$; $\mathtt{w\_bl}$, $\mathtt{t\_evap\_sp}$),
$T_{cab,i}, T_{int,i}, T_{shell,i}, T_{evap,i}$ ($i\in\mathcal{K}\setminus\{0\}$; $\mathtt{t\_cab}$, $\mathtt{t\_int}$, $\mathtt{t\_shell}$,
$\mathtt{t\_evap}$; node 0 is the measured state, held by equal bounds).
\[
\begin{aligned}
&\min\ \ \frac{1}{10^3}\Big(\underbrace{\sum_{i\in\mathcal{U}} P_{A/C,i}}_{\mathtt{cost\_power\_j}}
  + \underbrace{w_c \sum_{i\in\mathcal{K}\setminus\{0\}} \big(T_{cab,i} - T_{ref,i}\big)^2}_{\mathtt{cost\_track\_j}}\Big)\ [\mathrm{kJ}],
  \qquad T_{ref,i} = T^{UL}_{cab} - \epsilon(i|k) && (\mathtt{obj},\ \text{Eq. 6})
\end{aligned}
\]
subject to
\[
\begin{aligned}""" + _CABIN_CONSTRAINTS_LATEX + _CABIN_INPUTS_LATEX + r"""
&T_{ref,i}\ \text{(from the scheduling layer)} && \forall i\in\mathcal{K} && (\text{parameter variable }\mathtt{t\_ref})
\end{aligned}
\]
with
\[
\begin{aligned}""" + _CABIN_EXPRESSIONS_LATEX + r"""
\end{aligned}
\]
The state nodes $i\ge1$ have no bounds in this layer. Weight $w_c$ = \texttt{w\_c\_w\_per\_k2} (\texttt{data/ac\_mpc.yaml}).
""" + CABIN_LATEX

#: aliases
SCHEDULING_LATEX = LATEX_SCHEDULING
PILOTING_LATEX = LATEX_PILOTING
