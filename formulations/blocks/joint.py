"""The joint model: speed + A/C + power split in ONE Pyomo model on the composable blocks.

Over one time set (1-s steps), the longitudinal block's speed feeds the cabin block's A/C
efficiency ``η_AC(v̄_k)`` and its traction power the power-split block; the cabin block's A/C load
feeds the power-split block's battery.  The objective is the power-split block's fuel energy plus
the terminal SOC charge [J]; comfort is a constraint (the comfort band, and optionally a cap on the
mean cabin temperature), so the joint solution cannot buy energy with comfort.

The three couplings can be frozen one at a time, to measure which of them earns a joint advantage
(:data:`COUPLINGS`):

``speed_ac``    η_AC is fixed to the η_AC of a given (the sequential) speed instead of following
                the speed variable;
``ac_split``    the power split sees a given A/C load profile instead of the cabin block's, and the
                cabin block's own A/C energy is priced at the fixed fuel-per-battery-energy factor;
``speed_split`` the power split sees a given traction profile instead of the speed block's, and
                the speed is priced by Stage I's proxy (:attr:`longitudinal stage1_cost_j`).

Each frozen model is still scored on the plant with its true loads (the study does the replay).

The engine mode is relaxed (``u ∈ [0, 1]``, perspective fuel model).  With the physical battery the
M/G's saturating no-load loss ``c0 s/(s + P_knee)`` (:func:`~hevptm.formulations.powertrain.motor_loss_w`),
concave in ``|P_M/G|``, is by default replaced by its convex envelope over the M/G's power range — the
chord ``c0 s / (s_max + P_knee)``, an under-estimate that is exact at zero and full power
(:func:`convex_mg_loss`, ``mg_loss="convex"``): the concave term makes "M/G exactly idle" a choice at
every second, and IPOPT creeps through them for hundreds of iterations (``mg_loss="exact"`` keeps it).
The repair and the plant use the exact loss.  The relaxation is an NLP
that is **not convex** (road load cubic in speed, bilinear cabin dynamics, Eq. (3)'s quadratic
cross terms, the physical battery's square root), so its optimum is not a bound on the joint
problem; the study repairs the mode by DP on the joint's loads and replays on the plant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pyomo.environ as pyo

from .. import cabin as cab
from .. import powertrain as pt
from ..battery import battery_model
from ..cycles import load_trace
from ..params import MotorParams, ParameterError, PlantParams
from ..scenario import load_scenario
from ..vehicle import trace_traction
from . import add_horizon, set_scaling
from .cabin import CABIN_LATEX, ComfortBand, add_cabin_block
from .longitudinal import LONGITUDINAL_EXPRESSIONS_LATEX, LONGITUDINAL_LATEX, DrivingTask, add_longitudinal_block
from .powersplit import POWER_SCALE, SPLIT_FUNCTIONS_LATEX, add_powersplit_block

__all__ = ["JointScenario", "build_joint_model", "build_joint_export_model", "initialize_from", "convex_mg_loss",
           "COUPLINGS", "MG_LOSS_FORMS", "LATEX"]

COUPLINGS = ("speed_ac", "ac_split", "speed_split")
#: How the joint model sees the M/G loss of the physical battery: its convex envelope, or exact.
MG_LOSS_FORMS = ("convex", "exact")

LATEX = r"""
Speed, A/C and power split in one model (\texttt{formulations/blocks/joint.py}) on the composable blocks
\texttt{speed} (longitudinal), \texttt{cabin} and \texttt{split} (power split, nonlinear form, relaxed engine
mode) over one time set: nodes $\mathcal{K}^+ = \{0,\dots,N\}$ (\texttt{time}), steps $\mathcal{K} = \{0,\dots,N-1\}$
of $\Delta t = 1$ s (\texttt{steps}).  Decision variables: $x_t, v_t$ ($\mathtt{x}$, $\mathtt{v}$), $a_k$, $P^{brk}_k$
($\mathtt{a}$, $\mathtt{p\_brake\_w}$) of the speed block; $W_{bl,k}$, $T^{sp}_{evap,k}$ ($\mathtt{w\_bl}$,
$\mathtt{t\_evap\_sp}$) and the states $T_{cab,t}, T_{int,t}, T_{shell,t}, T_{evap,t}$ ($\mathtt{t\_cab}$, $\mathtt{t\_int}$,
$\mathtt{t\_shell}$, $\mathtt{t\_evap}$) of the cabin block; $u_k$, $P^{eng}_k$, $P^{mg}_k$, $\mathrm{SOC}_t$
($\mathtt{u}$, $\mathtt{p\_eng}$, $\mathtt{p\_mg}$, $\mathtt{soc}$) of the power-split block.  The couplings are
expressions: the speed's $\bar v_k$ sets $\eta_{AC,k}$, its $P^{trac}_k$ is the split's demand, the cabin's $P_{A/C,k}$ the
split's A/C load.
\[
\begin{aligned}
&\min\ \ \underbrace{\sum_{k\in\mathcal{K}} f_k\,\Delta t + \varphi\,(\mathrm{SOC}_N - \mathrm{SOC}_f)}_{\mathtt{obj\_j}}\ [\mathrm{J}],\qquad
 f_k = a_0 u_k + a_1 P^{eng}_k + \frac{a_2 (P^{eng}_k)^2}{u_k + \epsilon} && && (\mathtt{obj},\ \mathtt{fuel\_w})
\end{aligned}
\]
subject to the speed block's rows
\[
\begin{aligned}""" + LONGITUDINAL_LATEX.rstrip("\n") + r"""
\end{aligned}
\]
the cabin block's rows
\[
\begin{aligned}
&T_{cab,k+1} = f_{T_{cab}}(\cdot)_{cab},\quad T_{int,k+1} = f_{T_{cab}}(\cdot)_{int},\quad T_{shell,k+1} = f_{T_{cab}}(\cdot)_{shell}
  && k\in\mathcal{K} && (\mathtt{dyn\_cab},\ \mathtt{dyn\_int},\ \mathtt{dyn\_shell},\ \text{Eq. 1})\\
&T_{evap,k+1} = T_{evap,k} + (1-e^{-\Delta t/\tau_e})(T^{sp}_{evap,k}-T_{evap,k}) && k\in\mathcal{K} && (\mathtt{dyn\_evap},\ \text{Eq. 2})\\
&W_{bl}^{min} \le W_{bl,k} \le W_{bl}^{max},\quad T^{sp,min}_{evap} \le T^{sp}_{evap,k} \le T^{sp,max}_{evap}
  && k\in\mathcal{K} && (\text{bounds of }\mathtt{w\_bl},\ \mathtt{t\_evap\_sp})\\
&T^{LL} \le T_{cab,t} \le T^{UL}_t\ \text{(comfort band)},\quad T^{min}_{evap} \le T_{evap,t} \le T^{max}_{evap}
  && t\in\mathcal{K}^+\setminus\{0\} && (\text{bounds of }\mathtt{t\_cab},\ \mathtt{t\_evap})\\
&(T_{cab,0},T_{int,0},T_{shell,0},T_{evap,0}) = x_0;\quad T_{amb,k},\ Q_{sol,k}\ \text{given}
  && k\in\mathcal{K} && (\text{parameter variables, } lb = ub:\ \mathtt{t\_amb},\ \mathtt{q\_sol})
\end{aligned}
\]
and the power-split block's rows (its loads are the other blocks' expressions, so the M/G and battery limits are rows)
\[
\begin{aligned}
&u_k \in [0, 1],\quad 0 \le P^{eng}_k \le P^{eng}_{max},\quad -P^{regen}_{max} \le P^{mg}_k \le P^{mot}_{max}
  && k\in\mathcal{K} && (\text{bounds of }\mathtt{u},\ \mathtt{p\_eng},\ \mathtt{p\_mg})\\
&\mathrm{SOC}^{min} \le \mathrm{SOC}_t \le \mathrm{SOC}^{max},\quad \mathrm{SOC}_0 = \mathrm{SOC}^{init}\ \text{(fixed)}
  && t\in\mathcal{K}^+ && (\text{bounds of }\mathtt{soc})\\
&P^{mg}_k = P^{trac}_k - P^{eng}_k && k\in\mathcal{K} && (\mathtt{balance})\\
&P^{eng}_k \ge P^{eng}_{min,on}\,u_k && k\in\mathcal{K} && (\mathtt{eng\_lo})\\
&P^{eng}_k \le P^{eng}_{max}\,u_k && k\in\mathcal{K} && (\mathtt{eng\_hi})\\
&-P^{chg}_{max} \le P^{mg}_k + P_{A/C,k} \le P^{dis}_{max} && k\in\mathcal{K} && (\mathtt{mg\_bat})\\
&P_{A/C,k} \le P^{A/C}_{max} = -\xi_4 / (2\,\xi_5)\ \text{(the range Eq. (3) is trusted on)} && k\in\mathcal{K} && (\mathtt{eq3\_domain})\\
&\mathrm{SOC}_{k+1} = \mathrm{SOC}_k + \Delta\mathrm{SOC}(P^{mg}_k, P_{A/C,k}, \mathrm{SOC}_k) && k\in\mathcal{K} && (\mathtt{soc\_dyn})\\
&\mathrm{SOC}_f - \delta \le \mathrm{SOC}_N \quad(\mathtt{soc\_term\_lo}),\qquad \mathrm{SOC}_N \le \mathrm{SOC}_f + \delta
  \quad(\mathtt{soc\_term\_hi}) && && \text{terminal window}
\end{aligned}
\]
($\Delta\mathrm{SOC}$ of the physical battery: the M/G loss $c_0 s/(s+P_{knee}) + c_1 s + c_2 (P^{mg})^2$,
$s = \sqrt{(P^{mg})^2 + w^2} - w$, enters by default as its convex envelope $c_0 s/(s_{max}+P_{knee}) + c_1 s + c_2 (P^{mg})^2$,
\texttt{mg\_loss = "convex"}; the repair and the plant use the exact loss), with the speed block's expressions
\[
\begin{aligned}""" + LONGITUDINAL_EXPRESSIONS_LATEX.rstrip("\n") + r"""\\
&\Delta t \sum_{k\in\mathcal{K}} \Big(a_1\,\sigma(P^{dem}_k) + a_2\,\sigma(P^{dem}_k)^2\Big)\ \text{(Stage I's proxy; in the
 objective only when } \texttt{speed\_split} \text{ is frozen)} && && (\mathtt{stage1\_cost\_j})
\end{aligned}
\]
and the cabin block's
\[
\begin{aligned}
&\eta_{AC,k} = \eta_{AC}(\bar v_k) && k\in\mathcal{K} && (\mathtt{eta\_ac})\\
&P^{el}_{comp,k} = P_{comp}(W_{bl,k},T_{cab,k},T_{amb,k},T_{evap,k})/\eta_{AC,k},\quad P^{el}_{bl,k} = P_{bl}(W_{bl,k}),\quad
 P_{A/C,k} = P^{el}_{comp,k} + P^{el}_{bl,k} && k\in\mathcal{K} && (\mathtt{p\_comp\_w},\ \mathtt{p\_bl\_w},\ \mathtt{p\_ac\_w})
\end{aligned}
\]
Here $\Delta\mathrm{SOC}$ is Eq. (3)'s A/C-on branch, $\xi_1 P + \xi_2 P^2 + \xi_3 P\,P_{A/C} + \xi_4 P_{A/C} + \xi_5 P_{A/C}^2
+ \xi_6$ (the A/C load is a decision), or the equivalent-circuit pack of the power-split NLP's form when the plant has
the physical battery (then $\mathtt{eq3\_domain}$ is absent); $\epsilon = 10^{-4}$; $\mathrm{SOC}_f = \mathrm{SOC}^{init}$,
$\delta$ = \texttt{soc\_tol\_pct}; $W_f$, $\varphi$ and the power symbols as below.  Options of
\texttt{build\_joint\_model} that add rows (not in this instance): a cap on the mean cabin temperature after the
cool-down (\texttt{mean\_cabin\_max\_c}); freezing a coupling (\texttt{frozen}): \texttt{speed\_ac} fixes
$\eta_{AC,k}$ to given numbers, \texttt{ac\_split} gives the split a fixed A/C load (adds Eq. (3)'s domain row on the
cabin's own load and prices its energy at the fixed fuel-per-battery-energy factor), \texttt{speed\_split} gives the
split a fixed traction profile (adds the Stage I proxy to the objective).  Scaling at the solver interface: the
objective times $10^{-3}$ (kJ); $P^{eng}$, $P^{mg}$, $P^{brk}$ and the rows $\mathtt{balance}$, $\mathtt{eng\_lo}$,
$\mathtt{eng\_hi}$, $\mathtt{mg\_bat}$, $\mathtt{eq3\_domain}$, $\mathtt{regen}$ times $10^{-3}$ (kW); $x$ and
$\mathtt{kin\_x}$ times $10^{-2}$.  The relaxation is not convex; the study repairs the engine mode by DP on the
joint solution's loads and scores everything on the plant.
""" + SPLIT_FUNCTIONS_LATEX + CABIN_LATEX


@dataclass(frozen=True)
class JointScenario:
    """Everything both the sequential chain and the joint model must respect.

    Parameters
    ----------
    task : DrivingTask
        Distance, time, end speeds, limits and green windows.
    t_ul_c : array (N+1,)
        Comfort upper limit per node [°C] (Stage II's, with the cool-down ramp).
    t_ll_c : float
        Comfort lower limit [°C].
    cabin_x0 : dict
        Initial cabin state [°C].
    t_amb_c, q_solar_w : float
        Ambient temperature [°C] and solar load [W].
    soc0_pct : float
        Initial SOC [%]; the terminal target is the same.
    soc_tol_pct : float, optional
        Terminal tolerance [%]; default the plant's ``accounting.soc_tol_pct`` (``data/prius.yaml``).
    mean_cabin_max_c : float, optional
        Upper limit of the mean cabin temperature over the plant's rows from ``mean_from_node`` on
        [°C] (e.g. the sequential solution's mean after its cool-down), so that comfort is
        matched, not traded.
    mean_from_node : int
        First node (second) of that mean (the end of the cool-down ramp).
    eq3_p_ac_max_w : tuple (N,), optional
        Per-step upper end of the A/C power over which Eq. (3) is used [W]; default its trusted
        range (:attr:`~hevptm.formulations.battery.Eq3Battery.p_ac_max_w`).
    """

    task: DrivingTask
    t_ul_c: tuple
    t_ll_c: float
    cabin_x0: dict
    t_amb_c: float
    q_solar_w: float
    soc0_pct: float
    soc_tol_pct: float | None = None
    mean_cabin_max_c: float | None = None
    mean_from_node: int = 0
    eq3_p_ac_max_w: tuple | None = None
    info: dict = field(default_factory=dict)

    @property
    def n_steps(self) -> int:
        return int(self.task.duration_s)


def convex_mg_loss(motor: MotorParams) -> MotorParams:
    """The M/G with its saturating no-load loss replaced by the loss's convex envelope (module notes).

    :func:`~hevptm.formulations.powertrain.motor_loss_w` is ``c0 s/(s + K) + c1 s + c2 P²`` with the
    smooth magnitude ``s``; its first term is concave in ``s``.  On ``s ∈ [0, s_max]`` (``s_max`` the
    smooth magnitude of the larger of the motoring and generating ratings) its convex envelope is the
    chord ``c0 s / (s_max + K)``, so the envelope of the loss is the same function with ``c0 = 0`` and
    ``c1 + c0/(s_max + K)``: at most the exact loss everywhere on the M/G's range, equal at zero
    and at full power, convex in ``P`` (``s`` is convex).

    Returns
    -------
    MotorParams (the ratings and every other field unchanged).
    """
    p = max(motor.p_max_w, motor.p_regen_max_w)
    s_max = math.sqrt(p * p + motor.loss_smooth_w ** 2) - motor.loss_smooth_w
    return motor.replace(loss_c0_w=0.0, loss_c1=motor.loss_c1 + motor.loss_c0_w / (s_max + motor.loss_knee_w))


def build_joint_model(scenario: JointScenario, plant: PlantParams, *, frozen: dict | None = None,
                      smooth_w: float = 200.0, warm: dict | None = None, name: str = "joint",
                      mg_loss: str = "convex", engine_modes=None) -> pyo.ConcreteModel:
    """Speed + A/C + power split in one model over one time set (see the module notes).

    Parameters
    ----------
    scenario : JointScenario
    plant : PlantParams
        ``plant.battery_model`` selects Eq. (3) (held to its trusted A/C range) or the
        equivalent-circuit pack.
    frozen : dict, optional
        Couplings to freeze and their fixed data: ``{"speed_ac": eta (N,), "ac_split": p_ac_w (N,),
        "speed_split": p_trac_w (N,)}`` (any subset; see :data:`COUPLINGS`).
    smooth_w : float
        Width [W] of the smooth driveline switch.
    warm : dict, optional
        Starting point: ``v_mps`` (N,), ``w_bl_kgps``, ``t_evap_sp_c`` (N,) and optionally
        ``p_eng_w`` (N,), ``soc_pct`` (N+1,) — e.g. the sequential solution; the cabin states are
        initialized by the block dynamics' rollout of the inputs.
    mg_loss : {"convex", "exact"}
        Physical battery: the M/G loss's convex envelope (:func:`convex_mg_loss`) or the exact loss
        in the SOC dynamics (no effect with Eq. 3, which has no separate M/G loss).
    engine_modes : array (N,) of 0/1, optional
        Engine mode per step, fixed (e.g. the DP repair's): the split's fuel is then the exact
        fuel line (``on · (a0 + a1 P + a2 P²)``) instead of the relaxed mode's perspective.

    Returns
    -------
    ConcreteModel with blocks ``speed``, ``cabin``, ``split``, the objective ``obj`` [J] and
    ``m.time``/``m.steps``.
    """
    if mg_loss not in MG_LOSS_FORMS:
        raise ParameterError(f"mg_loss = {mg_loss!r}; allowed {list(MG_LOSS_FORMS)}")
    frozen = dict(frozen or {})
    unknown = set(frozen) - set(COUPLINGS)
    if unknown:
        raise ParameterError(f"frozen: unknown coupling(s) {sorted(unknown)}; allowed {list(COUPLINGS)}")
    n = scenario.n_steps
    m = pyo.ConcreteModel(name=name, doc="joint speed + A/C + power split")
    horizon = add_horizon(m, n, 1.0)
    m.speed = pyo.Block()
    add_longitudinal_block(m.speed, horizon, plant, scenario.task, smooth_w=smooth_w)
    m.cabin = pyo.Block()
    c = plant.cabin
    if "speed_ac" in frozen:
        eta = np.asarray(frozen["speed_ac"], dtype=float)
        if eta.shape != (n,):
            raise ParameterError(f"frozen speed_ac: eta needs {n} values, got shape {eta.shape}")
    else:
        eta = {k: cab.eta_ac(m.speed.v_mean_mps[k], c) for k in m.steps}
    t_ul = np.asarray(scenario.t_ul_c, dtype=float)
    if t_ul.shape != (n + 1,):
        raise ParameterError(f"t_ul_c needs {n + 1} values (one per node), got shape {t_ul.shape}")
    add_cabin_block(m.cabin, horizon, c, eta=eta, x0=scenario.cabin_x0, t_amb_c=scenario.t_amb_c,
                    q_solar_w=scenario.q_solar_w, comfort=ComfortBand(scenario.t_ll_c, t_ul), evap_limits=True)
    if scenario.mean_cabin_max_c is not None:
        # the plant's rows are the nodes 0..N-1 (the state at the start of each step)
        k0 = int(scenario.mean_from_node)
        if not 0 <= k0 < n:
            raise ParameterError(f"mean_from_node = {k0} is outside the allowed range [0, {n - 1}]")
        m.mean_cabin = pyo.Constraint(
            expr=sum(m.cabin.t_cab[t] for t in range(k0, n)) / (n - k0) <= scenario.mean_cabin_max_c,
            doc="mean cabin temperature (after the cool-down) <= the given cap [°C]")
    p_trac = frozen.get("speed_split", m.speed.p_trac_w)
    p_ac = frozen.get("ac_split", m.cabin.p_ac_w)
    for key in ("speed_split", "ac_split"):
        if key in frozen and np.asarray(frozen[key]).shape != (n,):
            raise ParameterError(f"frozen {key}: needs {n} values, got shape {np.asarray(frozen[key]).shape}")
    cap = None if scenario.eq3_p_ac_max_w is None else np.asarray(scenario.eq3_p_ac_max_w, dtype=float)
    if cap is not None and cap.shape != (n,):
        raise ParameterError(f"eq3_p_ac_max_w needs {n} values, got shape {cap.shape}")
    if "ac_split" in frozen and plant.battery_model == "eq3":
        # the A/C load is still a decision: Eq. (3)'s domain applies to it
        lim = np.broadcast_to(battery_model(plant).p_ac_max_w if cap is None else cap, (n,))
        m.eq3_domain_ac = pyo.Constraint(m.steps, rule=lambda mm, k: mm.cabin.p_ac_w[k] <= float(lim[k]),
                                         doc="A/C load within the range Eq. (3) is trusted on [W]")
    m.split = pyo.Block()
    split_plant = plant
    if mg_loss == "convex" and plant.battery_model != "eq3":
        split_plant = plant.replace(motor=convex_mg_loss(plant.motor))
    m.mg_loss = mg_loss if plant.battery_model != "eq3" else "none (Eq. 3)"
    add_powersplit_block(m.split, horizon, split_plant, p_trac, p_ac, soc0_pct=scenario.soc0_pct, formulation="nonlinear",
                         engine_mode="relaxed" if engine_modes is None else "binary", terminal="equal",
                         soc_tol_pct=scenario.soc_tol_pct, eq3_p_ac_max_w=cap)
    if engine_modes is not None:
        modes = np.asarray(engine_modes, dtype=float)
        if modes.shape != (n,) or not np.isin(modes, (0.0, 1.0)).all():
            raise ParameterError(f"engine_modes needs {n} values of 0 or 1, got shape {modes.shape}")
        for i, k in enumerate(m.steps):
            m.split.u[k].fix(int(modes[i]))
    obj = m.split.obj_j
    if "ac_split" in frozen:
        factor = pt.fuel_per_battery_energy(plant.accounting)
        obj = obj + factor * sum(m.cabin.p_ac_w[k] for k in m.steps)
    if "speed_split" in frozen:
        obj = obj + m.speed.stage1_cost_j
    m.obj = pyo.Objective(expr=obj, sense=pyo.minimize, doc="fuel energy + terminal SOC charge [J]")
    set_scaling(m, m.obj, POWER_SCALE)
    if warm:
        initialize_from(m, plant, warm, scenario)
    return m


def _set_clipped(var, value) -> None:
    """Set a starting value within the variable's bounds (a start from another solution may lie a
    solver tolerance outside them)."""
    lo = -np.inf if var.lb is None else var.lb
    hi = np.inf if var.ub is None else var.ub
    var.set_value(float(np.clip(value, lo, hi)))


def initialize_from(m, plant: PlantParams, warm: dict, scenario: JointScenario) -> None:
    """Set a starting point from a speed trace and A/C inputs (e.g. the sequential solution):
    speed, position and acceleration nodes, the A/C inputs and the cabin states by the block's
    own dynamics, a rough split (engine covering positive traction), SOC at its start value."""
    n = scenario.n_steps
    c = plant.cabin
    v = np.asarray(warm.get("v_mps", [pyo.value(m.speed.v[t]) for t in m.time]), dtype=float)
    v = np.append(v, v[-1]) if v.size == n else v
    # traction of the starting speed from the plant physics (numbers; the model's expressions agree)
    p_trac = np.maximum(trace_traction(v[:-1], plant.vehicle, plant.motor, grade_rad=scenario.task.steps_grade_rad())
                        ["p_trac_w"], -plant.motor.p_regen_max_w)
    if "v_mps" in warm:
        x = np.concatenate([[0.0], np.cumsum(0.5 * (v[:-1] + v[1:]))])
        for t in m.time:
            for var, val in ((m.speed.v[t], v[t]), (m.speed.x[t], x[t])):
                if not var.fixed and var.lb != var.ub:
                    _set_clipped(var, val)
        for k in m.steps:
            var = m.speed.a[k]
            if not var.fixed and var.lb != var.ub:
                _set_clipped(var, v[k + 1] - v[k])
    if "w_bl_kgps" in warm:
        w = np.asarray(warm["w_bl_kgps"], dtype=float)
        sp = np.asarray(warm["t_evap_sp_c"], dtype=float)
        xs = [scenario.cabin_x0[key] for key in ("t_cab_c", "t_int_c", "t_shell_c", "t_evap_c")]
        for k in m.steps:
            for var, val in ((m.cabin.w_bl[k], w[k]), (m.cabin.t_evap_sp[k], sp[k])):
                if not var.fixed:
                    _set_clipped(var, val)
            tc, ti, ts = cab.cabin_step(*xs, w[k], scenario.t_amb_c, scenario.q_solar_w, c)
            xs = [tc, ti, ts, cab.evap_step_c(xs[3], sp[k], c)]
            for name, val in zip(("t_cab", "t_int", "t_shell", "t_evap"), xs):
                var = getattr(m.cabin, name)[k + 1]
                lo, hi = var.bounds
                var.set_value(float(np.clip(val, lo if lo is not None else -np.inf, hi if hi is not None else np.inf)))
    if "p_eng_w" in warm:
        # a split to start from (e.g. the sequential DP's replay): engine power, mode, SOC
        pe = np.asarray(warm["p_eng_w"], dtype=float)
        soc = np.asarray(warm["soc_pct"], dtype=float)
        for i, k in enumerate(m.steps):
            u = 1.0 if pe[i] > 0 else 0.02
            if not m.split.u[k].fixed:
                m.split.u[k].set_value(u)
            m.split.p_eng[k].set_value(float(np.clip(pe[i], 0.0, m.split.p_eng[k].ub)))
            m.split.p_mg[k].set_value(float(np.clip(p_trac[i] - pe[i], m.split.p_mg[k].lb, m.split.p_mg[k].ub)))
        for i, t in enumerate(m.time):
            if not m.split.soc[t].fixed:
                m.split.soc[t].set_value(float(np.clip(soc[min(i, soc.size - 1)], plant.battery.soc_min_pct,
                                                       plant.battery.soc_max_pct)))
        return
    for i, k in enumerate(m.steps):
        p = float(p_trac[i])
        pe = max(p, 0.0)
        u = min(1.0, max(pe / 2e4, 0.05))
        m.split.u[k].set_value(u)
        m.split.p_eng[k].set_value(min(pe, plant.engine.p_max_w * u))
        m.split.p_mg[k].set_value(float(np.clip(p - m.split.p_eng[k].value, -plant.motor.p_regen_max_w,
                                                plant.motor.p_max_w)))


def build_joint_export_model(n: int = 60, plant: PlantParams | None = None) -> pyo.ConcreteModel:
    """The joint model for review, on a small scenario: the first ``n`` seconds of UDDS as the
    task (distance, time, end speeds), a cooled cabin (26.5 °C, band 22-27 °C), Eq. (3) battery."""
    base = load_scenario()
    plant = plant or base.plant
    v = load_trace("udds").iloc[:n]["v_mps"].to_numpy()
    task = DrivingTask.from_trace(v)
    x0 = dict(base.initial.cabin, t_cab_c=26.5, t_evap_c=8.0)
    sc = JointScenario(task, tuple([base.comfort.t_ul_c] * (n + 1)), base.comfort.t_ll_c, x0, base.ambient.t_amb_c,
                       base.ambient.q_solar_w, base.initial.soc_pct)
    m = build_joint_model(sc, plant, warm={"v_mps": v})
    m.latex = LATEX
    return m
