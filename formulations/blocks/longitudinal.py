"""Longitudinal block: position, speed, acceleration and traction power over the caller's time set
(Stage I's vehicle, time-indexed).

Kinematics follow the plant's convention (:mod:`hevptm.formulations.vehicle`): step ``k`` has mean
speed ``(v_k + v_{k+1})/2`` and acceleration ``(v_{k+1} - v_k)/Δt``, so a solution's speed nodes
are a 1-s trace the simulator scores exactly as the model saw it::

    v[k+1] = v[k] + a[k] Δt,        x[k+1] = x[k] + (v[k] + v[k+1]) Δt / 2
    P_wheel[k] = F(v̄_k, a_k, θ_k) v̄_k                    (vehicle.wheel_power_w, grade θ_k)
    P_dem[k]   = P_wheel / η_t  or  P_wheel η_t           (vehicle.traction_power_w, smooth switch)
    P_trac[k]  = P_dem[k] - P_brake[k],   P_brake <= 0,   P_trac >= -P_regen,max

``P_trac`` is the demand at the power-split device (the exchanged quantity, to the power-split
block); the friction brakes ``P_brake`` take what the M/G may not regenerate.  Limits: speed in
``[0, v_max]``, acceleration in ``[-b_max, a_max]``, jerk ``|a[k+1] - a[k]| <= j_max Δt``.  Green
windows are arrival constraints: the stop bar at ``s_i`` may not be passed before the window opens
(``x[⌊t_open⌋] <= s_i``) and must be passed when it closes (``x[⌈t_close⌉] >= s_i``); with
``v >= 0`` the position is monotone, so the crossing lies in the window.

Road grade: the task's ``grade_rad`` (one value per step, [rad]; empty: flat) is the grade the
reference trace of the task meets at each second (:meth:`DrivingTask.from_trace` of a trace with
``grade_pct``), passed to the one road-load function.  It is attached to the step, not to the
position: exact when the speed is the reference's (``v_fixed_mps``, the sequential setting); with a
free speed it is the reference's timing of the hills, and the plant's replay of a solution places
the grade by distance (:func:`hevptm.formulations.cycles.grade_along`), so the score is exact.

The Stage I objective on the block, ``stage1_cost_j``, is Stage I's proxy
(:mod:`hevptm.formulations.speed_profile`): the marginal fuel of the engine supplying the positive
traction power, ``Σ (a1 P⁺ + a2 P⁺²) Δt``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pyomo.environ as pyo

from .. import ops
from ..cycles import stop_and_go_trace
from ..params import ParameterError, PlantParams, load_plant
from ..powertrain import engine_fuel_power_w
from ..speed_profile import limits_or_defaults
from ..vehicle import step_kinematics, traction_power_w, wheel_power_w
from . import Horizon, add_horizon, set_param, set_scaling

__all__ = ["Arrival", "DrivingTask", "add_longitudinal_block", "check_task", "speed_trace", "TaskInfeasibleError",
           "build_stage1_model", "LATEX",
           "LONGITUDINAL_LATEX", "LONGITUDINAL_EXPRESSIONS_LATEX"]


class TaskInfeasibleError(ParameterError):
    """The driving task (distance, time, windows, limits) cannot be met; the message names the
    constraint."""


@dataclass(frozen=True)
class Arrival:
    """A green window at a stop bar: pass ``position_m`` [m] within ``[t_open_s, t_close_s]`` [s]
    (times from the start of the task)."""

    position_m: float
    t_open_s: float
    t_close_s: float
    name: str = ""


@dataclass(frozen=True)
class DrivingTask:
    """What the speed must achieve: the same for the sequential and the joint solution.

    ``duration_s`` (steps of 1 s), ``distance_m``, start and end speed [m/s], speed limit [m/s],
    acceleration/deceleration [m/s²] and jerk [m/s³] limits (default
    :func:`~hevptm.formulations.speed_profile.driving_limit_defaults`), and green-window arrivals.
    ``hold_last`` (default True): the last step holds its speed (``a = 0``), the plant's convention
    for the last sample of a trace, so that the trace of the solution's first ``duration_s`` nodes
    is scored by the simulator over exactly the model's steps.
    """

    duration_s: int
    distance_m: float
    v0_mps: float
    v_end_mps: float | None
    v_max_mps: float
    a_max_mps2: float | None = None      # default: speed_profile.driving_limit_defaults()
    b_max_mps2: float | None = None
    j_max_mps3: float | None = None
    arrivals: tuple = field(default_factory=tuple)
    hold_last: bool = True
    grade_rad: tuple = field(default_factory=tuple)   # per step [rad]; empty: flat (module notes)

    def __post_init__(self):
        names = ("a_max_mps2", "b_max_mps2", "j_max_mps3")
        for name, value in zip(names, limits_or_defaults(**{k: getattr(self, k) for k in names})):
            object.__setattr__(self, name, value)
        grade = tuple(float(g) for g in np.asarray(self.grade_rad, dtype=float).ravel())
        if grade and len(grade) != self.duration_s:
            raise ParameterError(f"grade_rad needs one value per step ({self.duration_s}), got {len(grade)}")
        object.__setattr__(self, "grade_rad", grade)

    def step_grade_rad(self, i: int) -> float:
        """The road grade of step ``i`` [rad] (0 on a flat task)."""
        return self.grade_rad[i] if self.grade_rad else 0.0

    def steps_grade_rad(self):
        """The road grade of every step [rad] as :func:`~hevptm.formulations.vehicle.trace_traction`
        takes it: an array, or ``0.0`` on a flat task (so flat numbers stay exactly today's)."""
        return np.asarray(self.grade_rad, dtype=float) if self.grade_rad else 0.0

    @classmethod
    def from_trace(cls, v_mps, v_max_mps: float | None = None, arrivals=(), grade_pct=None, **limits) -> "DrivingTask":
        """The task of a 1-s speed trace of ``L`` samples as the simulator scores it: ``L`` steps,
        its distance, start and end speed, (default) its own top speed as the speed limit, and its
        road grade ``grade_pct`` [%] of every step if it has one (a validated trace's column)."""
        v = np.asarray(v_mps, dtype=float)
        v_mean, _ = step_kinematics(v)
        grade = () if grade_pct is None else np.asarray(grade_pct, dtype=float) / 100.0
        return cls(duration_s=len(v), distance_m=float(np.sum(v_mean)), v0_mps=float(v[0]), v_end_mps=float(v[-1]),
                   v_max_mps=float(v.max() if v_max_mps is None else v_max_mps), arrivals=tuple(arrivals),
                   grade_rad=grade, **limits)


def check_task(task: DrivingTask) -> None:
    """Reject a task no speed trajectory can meet, naming the constraint (before any solve).

    Checks: the distance is reachable in the time under the speed and acceleration limits; each
    green window can be reached no earlier than it opens is possible (not forced before it) and no
    later than it closes, from the start, in order.
    """
    if task.duration_s < 2:
        raise TaskInfeasibleError(f"duration_s = {task.duration_s} s: a driving task needs at least 2 s")
    for name, val, hi in (("v0_mps", task.v0_mps, task.v_max_mps),
                          ("v_end_mps", task.v_end_mps if task.v_end_mps is not None else 0.0, task.v_max_mps)):
        if not (0.0 <= val <= hi + 1e-9):
            raise TaskInfeasibleError(f"{name} = {val:g} m/s is outside the allowed range [0, v_max = {hi:g}] m/s")
    t, vmax, a = float(task.duration_s), task.v_max_mps, task.a_max_mps2
    # farthest distance in time t from v0 under v_max and a_max (ignoring the end speed)
    t_acc = max(vmax - task.v0_mps, 0.0) / a
    d_max = (task.v0_mps * min(t, t_acc) + 0.5 * a * min(t, t_acc) ** 2 + vmax * max(t - t_acc, 0.0))
    if task.distance_m > d_max + 1e-6:
        raise TaskInfeasibleError(
            f"distance {task.distance_m:.1f} m cannot be driven in {t:g} s: at most {d_max:.1f} m under the speed "
            f"limit {vmax:g} m/s and a_max {a:g} m/s^2")
    prev_pos, prev_t = 0.0, 0.0
    for arr in task.arrivals:
        if not (0.0 <= arr.t_open_s <= arr.t_close_s <= t):
            raise TaskInfeasibleError(
                f"green window {arr.name or arr.position_m}: [{arr.t_open_s:g}, {arr.t_close_s:g}] s must satisfy "
                f"0 <= open <= close <= duration {t:g} s")
        if not (0.0 < arr.position_m < task.distance_m):
            raise TaskInfeasibleError(f"green window {arr.name}: stop bar at {arr.position_m:.1f} m is outside the "
                                      f"route (0, {task.distance_m:.1f}) m")
        # the stop bar must be reachable by the window's close (from the previous one, at v_max)
        if arr.position_m - prev_pos > vmax * (arr.t_close_s - prev_t) + 1e-6:
            raise TaskInfeasibleError(
                f"green window {arr.name or arr.position_m}: the stop bar at {arr.position_m:.1f} m cannot be reached "
                f"by the window's close at {arr.t_close_s:g} s (at most {vmax * (arr.t_close_s - prev_t):.1f} m from "
                f"{prev_pos:.1f} m at the speed limit {vmax:g} m/s)")
        # after the window opens the rest of the route must still fit in the remaining time
        if task.distance_m - arr.position_m > vmax * (t - arr.t_open_s) + 1e-6:
            raise TaskInfeasibleError(
                f"green window {arr.name or arr.position_m}: opening at {arr.t_open_s:g} s leaves "
                f"{t - arr.t_open_s:g} s for the remaining {task.distance_m - arr.position_m:.1f} m (at most "
                f"{vmax * (t - arr.t_open_s):.1f} m at the speed limit)")
        prev_pos, prev_t = arr.position_m, arr.t_open_s


def add_longitudinal_block(b, horizon: Horizon, plant: PlantParams, task: DrivingTask, *, v_fixed_mps=None,
                           smooth_w: float = 200.0, check: bool = True):
    """Add the longitudinal vehicle over ``horizon`` to block ``b``.

    Parameters
    ----------
    b : Block
    horizon : Horizon
        The caller's time sets; ``horizon.n_steps`` must equal ``task.duration_s``.
    plant : PlantParams
    task : DrivingTask
        Distance, time, end speeds, limits and green windows.
    v_fixed_mps : array (N,) or (N+1,), optional
        Fix the speed to this trace (the sequential setting: the speed is Stage I's); the traction
        power and friction split remain, as the plant computes them.  ``N`` values: a trace
        (the last node repeats the last value, the plant's hold step).
    smooth_w : float
        Width [W] of the smooth switch of the driveline efficiency (propelling/braking).
    check : bool
        Run :func:`check_task` first.

    Components
    ----------
    ``x`` [m], ``v`` [m/s] on the nodes; ``a`` [m/s²], ``p_brake_w`` [W] (≤ 0) on the steps;
    expressions ``v_mean_mps``, ``p_wheel_w``, ``p_dem_w``, ``p_trac_w`` [W] on the steps;
    constraints ``kin_v``, ``kin_x``, ``jerk``, ``regen``, ``arrive_not_before``,
    ``arrive_by``; ``stage1_cost_j`` (Stage I's proxy) [J].
    """
    if check:
        check_task(task)
    T, K, dt = horizon.time, horizon.steps, horizon.dt_s
    n = len(K)
    if n != task.duration_s:
        raise ParameterError(f"the horizon has {n} steps but the task lasts {task.duration_s} s")
    veh = plant.vehicle
    first, last = T.first(), T.last()
    # initial guess: constant acceleration profile that closes the distance (v linear in time)
    v_guess = np.full(n + 1, task.distance_m / (n * dt))
    b.x = pyo.Var(T, bounds=(0.0, task.distance_m), doc="position along the route [m]")
    b.v = pyo.Var(T, bounds=(0.0, task.v_max_mps), doc="speed [m/s]")
    b.a = pyo.Var(K, bounds=(-task.b_max_mps2, task.a_max_mps2), initialize=0.0, doc="acceleration [m/s^2]")
    for i, t in enumerate(T):
        b.v[t].set_value(float(np.clip(v_guess[i], 0.0, task.v_max_mps)))
        b.x[t].set_value(min(task.distance_m, task.distance_m * i / n))
    set_param(b.x[first], 0.0)
    set_param(b.v[first], task.v0_mps)
    if v_fixed_mps is not None:
        vf = np.asarray(v_fixed_mps, dtype=float)
        if vf.shape == (n,):
            vf = np.append(vf, vf[-1])
        if vf.shape != (n + 1,):
            raise ParameterError(f"v_fixed_mps needs {n} or {n + 1} speeds, got shape {vf.shape}")
        for i, t in enumerate(T):
            b.v[t].setlb(None)
            b.v[t].setub(None)
            set_param(b.v[t], vf[i])
        x_nodes = np.concatenate([[0.0], np.cumsum(0.5 * (vf[:-1] + vf[1:]) * dt)])
        for i, t in enumerate(T):
            b.x[t].setub(None)
            b.x[t].set_value(float(x_nodes[i]))
        for i, k in enumerate(K):
            b.a[k].setlb(None)
            b.a[k].setub(None)
            b.a[k].set_value(float((vf[i + 1] - vf[i]) / dt))
    else:
        if task.v_end_mps is not None:
            set_param(b.v[last], task.v_end_mps)
        set_param(b.x[last], task.distance_m)
        if task.hold_last:
            set_param(b.a[K.last()], 0.0)
    b.kin_v = pyo.Constraint(K, rule=lambda m, k: m.v[k + 1] == m.v[k] + m.a[k] * dt, doc="v[k+1] = v[k] + a[k] dt [m/s]")
    b.kin_x = pyo.Constraint(K, rule=lambda m, k: m.x[k + 1] == m.x[k] + 0.5 * (m.v[k] + m.v[k + 1]) * dt,
                             doc="x[k+1] = x[k] + mean speed dt [m]")
    if v_fixed_mps is None:
        k_last = K.last()  # (a RangeSet's last() walks the set: once, not per step)
        jk = [k for k in K if k != k_last]
        jmax = task.j_max_mps3 * dt
        b.jerk = pyo.Constraint(jk, rule=lambda m, k: (-jmax, m.a[k + 1] - m.a[k], jmax),
                                doc="jerk within +-j_max [m/s^2 per step]")
        before, by = [], []
        for i, arr in enumerate(task.arrivals):
            t_open = int(math.floor(arr.t_open_s + 1e-9))
            t_close = int(math.ceil(arr.t_close_s - 1e-9))
            before.append((i, t_open, arr.position_m))
            by.append((i, t_close, arr.position_m))
        b.WINDOWS = pyo.Set(initialize=range(len(task.arrivals)), doc="green windows")
        b.arrive_not_before = pyo.Constraint(b.WINDOWS, rule=lambda m, i: m.x[before[i][1]] <= before[i][2],
                                             doc="stop bar not passed before its window opens [m]")
        b.arrive_by = pyo.Constraint(b.WINDOWS, rule=lambda m, i: m.x[by[i][1]] >= by[i][2],
                                     doc="stop bar passed when its window closes [m]")
    b.v_mean_mps = pyo.Expression(K, rule=lambda m, k: 0.5 * (m.v[k] + m.v[k + 1]), doc="mean speed of the step [m/s]")
    b.p_wheel_w = pyo.Expression(K, rule=lambda m, k: wheel_power_w(m.v_mean_mps[k], m.a[k], veh,
                                                                    task.step_grade_rad(k)),
                                 doc="wheel power F(v, a, grade) v [W]")
    b.p_dem_w = pyo.Expression(K, rule=lambda m, k: traction_power_w(m.p_wheel_w[k], veh, smooth_w=smooth_w),
                               doc="traction demand at the power-split device before braking [W]")
    b.p_brake_w = pyo.Var(K, bounds=(None, 0.0), initialize=0.0, doc="friction brake power (<= 0) [W]")
    b.p_trac_w = pyo.Expression(K, rule=lambda m, k: m.p_dem_w[k] - m.p_brake_w[k],
                                doc="traction power at the power-split device P_trac = P_eng + P_M/G [W]")
    b.regen = pyo.Constraint(K, rule=lambda m, k: m.p_trac_w[k] >= -plant.motor.p_regen_max_w,
                             doc="regeneration within the M/G rating; the friction brakes take the rest [W]")
    eng = plant.engine
    b.stage1_cost_j = pyo.Expression(
        expr=dt * sum(engine_fuel_power_w(ops.smooth_pos(b.p_dem_w[k], smooth_w), eng, on=0.0) for k in K),
        doc="Stage I proxy: marginal engine fuel of the positive traction power [J]")
    set_scaling(b, b.p_brake_w, 1e-3)
    set_scaling(b, b.regen, 1e-3)
    set_scaling(b, b.x, 1e-2)
    set_scaling(b, b.kin_x, 1e-2)
    return b


def speed_trace(b) -> np.ndarray:
    """The solution's speed as a 1-s trace for the simulator [m/s]: the nodes ``0..N-1`` (with
    ``hold_last``, node ``N`` repeats node ``N-1``, which the plant's hold step reproduces)."""
    vals = np.array([pyo.value(b.v[t]) for t in b.v.index_set()])
    return np.clip(vals[:-1], 0.0, None)


#: The longitudinal block's rows (shared by the Stage I and the joint LaTeX forms).
LONGITUDINAL_LATEX = r"""
&v_{k+1} = v_k + a_k\,\Delta t && k\in\mathcal{K} && (\mathtt{kin\_v})\\
&x_{k+1} = x_k + \tfrac12 (v_k + v_{k+1})\,\Delta t && k\in\mathcal{K} && (\mathtt{kin\_x})\\
&-j_{max}\Delta t \le a_{k+1} - a_k \le j_{max}\Delta t && k\in\mathcal{K}\setminus\{N-1\} && (\mathtt{jerk})\\
&x_{\lfloor t^{o}_i\rfloor} \le s_i && i\in\mathcal{W} && (\mathtt{arrive\_not\_before})\\
&x_{\lceil t^{c}_i\rceil} \ge s_i && i\in\mathcal{W} && (\mathtt{arrive\_by})\\
&P^{trac}_k \ge -P^{regen}_{max} && k\in\mathcal{K} && (\mathtt{regen})\\
&0 \le x_t \le D,\quad 0 \le v_t \le v_{max},\quad -b_{max} \le a_k \le a_{max},\quad P^{brk}_k \le 0
  && && (\text{bounds of } \mathtt{x},\ \mathtt{v},\ \mathtt{a},\ \mathtt{p\_brake\_w})\\
&x_0 = 0,\ x_N = D,\ v_0 = v^{0},\ v_N = v^{end},\ a_{N-1} = 0\ \text{(hold of the last step; equal bounds)} && &&
"""

#: The longitudinal block's named expressions.
LONGITUDINAL_EXPRESSIONS_LATEX = r"""
&\bar v_k = \tfrac12 (v_k + v_{k+1}) && k\in\mathcal{K} && (\mathtt{v\_mean\_mps})\\
&P^{wh}_k = F(\bar v_k, a_k, \theta_k)\,\bar v_k,\quad F(v, a, \theta) = m_{eff}\,a + \tfrac12 \rho\,C_d A\,v^2 + m g\,(C_{rr} + \theta)
  && k\in\mathcal{K} && (\mathtt{p\_wheel\_w})\\
&P^{dem}_k = \frac{\sigma(P^{wh}_k)}{\eta_t} + \big(P^{wh}_k - \sigma(P^{wh}_k)\big)\,\eta_t,\quad
  \sigma(x) = \tfrac12\big(x + \sqrt{x^2 + w^2}\big) && k\in\mathcal{K} && (\mathtt{p\_dem\_w})\\
&P^{trac}_k = P^{dem}_k - P^{brk}_k && k\in\mathcal{K} && (\mathtt{p\_trac\_w})
"""

LATEX = r"""
Stage I on the longitudinal block (\texttt{formulations/blocks/longitudinal.py}): sets $\mathcal{K}^+ = \{0,\dots,N\}$
(nodes, \texttt{time}), $\mathcal{K} = \{0,\dots,N-1\}$ (steps of $\Delta t = 1$ s, \texttt{steps}), $\mathcal{W}$ the
green windows (\texttt{WINDOWS}); decision variables $x_t$ ($\mathtt{x}$, position), $v_t$ ($\mathtt{v}$, speed) on
$\mathcal{K}^+$, $a_k$ ($\mathtt{a}$, acceleration) and $P^{brk}_k$ ($\mathtt{p\_brake\_w}$, friction brakes) on
$\mathcal{K}$.
\[
\begin{aligned}
&\min\ \ \underbrace{\Delta t \sum_{k\in\mathcal{K}} \Big(a_1\,\sigma(P^{dem}_k) + a_2\,\sigma(P^{dem}_k)^2\Big)}_{\mathtt{stage1\_cost\_j}}
  \ [\mathrm{J}]\ \text{(Stage I's proxy: marginal fuel of the positive traction power)} && && (\mathtt{obj})
\end{aligned}
\]
subject to
\[
\begin{aligned}""" + LONGITUDINAL_LATEX.rstrip("\n") + r"""
\end{aligned}
\]
with
\[
\begin{aligned}""" + LONGITUDINAL_EXPRESSIONS_LATEX.rstrip("\n") + r"""
\end{aligned}
\]
where $D$ is the task's distance, $v^0, v^{end}$ its end speeds, $v_{max}, a_{max}, b_{max}, j_{max}$ its limits,
$s_i$ the stop bar of window $i$ and $[t^o_i, t^c_i]$ its green window (\texttt{DrivingTask}, \texttt{Arrival});
$m_{eff} = m + n_w J_w / r_w^2$; $\theta_k$ the road grade of step $k$ (\texttt{DrivingTask.grade\_rad}, 0 on a
flat road); $w$ the width of the smooth switch (\texttt{smooth\_w}, 200 W).  Symbols and data
(\texttt{data/prius.yaml}): $m, J_w, n_w, r_w, C_d, A, C_{rr}, \rho, g, \eta_t$ = \texttt{vehicle.mass\_kg},
\texttt{wheel\_inertia\_kgm2}, \texttt{n\_wheels}, \texttt{wheel\_radius\_m}, \texttt{drag\_coef},
\texttt{frontal\_area\_m2}, \texttt{rr\_coef}, \texttt{air\_density\_kgpm3}, \texttt{gravity\_mps2}, \texttt{trans\_eff};
$a_1, a_2$ = \texttt{engine.fuel\_a1}, \texttt{fuel\_a2\_per\_w}; $P^{regen}_{max}$ = \texttt{motor.p\_regen\_max\_w}.
Scaling at the solver interface: $P^{brk}$ and $\mathtt{regen}$ times $10^{-3}$, $x$ and $\mathtt{kin\_x}$ times
$10^{-2}$; no objective scaling.
"""


def build_stage1_model(task: DrivingTask | None = None, plant: PlantParams | None = None) -> pyo.ConcreteModel:
    """Stand-alone Stage I on the block: the longitudinal block plus Stage I's proxy objective [J].

    Without a task, a small export scenario: the first 90 s of the synthetic stop-and-go trace,
    with one green window at the first stop bar (its crossing within ±5 s of the trace's).
    """
    plant = plant or load_plant()
    if task is None:
        v = stop_and_go_trace().iloc[:90]["v_mps"].to_numpy()
        x = np.concatenate([[0.0], np.cumsum(step_kinematics(v)[0])])
        k = int(np.argmax(v[25:] == 0.0)) + 25 if np.any(v[25:] == 0.0) else 60
        pos = float(x[k]) * 0.98
        t_cross = float(np.interp(pos, x, np.arange(x.size)))
        task = DrivingTask.from_trace(v, arrivals=(Arrival(pos, max(t_cross - 5.0, 0.0), t_cross + 5.0, "I1"),))
    m = pyo.ConcreteModel(name="stage1_speed", doc="Stage I speed on the longitudinal block")
    horizon = add_horizon(m, task.duration_s, 1.0)
    m.speed = pyo.Block()
    add_longitudinal_block(m.speed, horizon, plant, task)
    m.obj = pyo.Objective(expr=m.speed.stage1_cost_j, doc="Stage I proxy: marginal traction fuel [J]")
    m.latex = LATEX
    return m
