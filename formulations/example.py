"""A documented example model: minimum-energy cabin cool-down.

Shows the pattern every stage model follows: the owner creates the time sets
(:func:`hevptm.formulations.blocks.add_horizon`), a block builder adds a stage's variables and
constraints over them, with the quantities it exchanges with other stages (here the A/C
efficiency of the vehicle speed) taken either as fixed data or as components of a larger model,
and the stand-alone builder adds the objective.

Problem: from a hot soak, bring the cabin air to ``t_target_c`` within ``n`` seconds with the least
A/C electrical energy, using the 4-state model of :mod:`hevptm.formulations.cabin`.
"""

from __future__ import annotations

import numpy as np
import pyomo.environ as pyo

from . import cabin as cab
from .ac_mpc import CABIN_LATEX
from .blocks import add_horizon
from .blocks.cabin import add_cabin_block
from .params import CabinParams
from .scenario import load_scenario

LATEX = r"""
Sets $\mathcal{T}=\{0,\dots,N\}$ (\texttt{T}, time samples of 1 s), $\mathcal{K}=\{0,\dots,N-1\}$ (\texttt{K}, control steps),
owned by the model and passed to the cabin block (\texttt{cabin}); decision variables $W_{bl,k}, T^{sp}_{evap,k}$ ($k\in\mathcal{K}$) and
the states at $k\in\mathcal{T}\setminus\{0\}$; the states at $k = 0$ are held at the hot-soak values $x_0$ by equal bounds; ambient
$T_{amb}$, solar load $Q_{sol}$ and the A/C efficiency $\eta_{AC}(V)$ of the constant speed $V$ are parameter variables.
\[
\begin{aligned}
&\min\ \ \frac{1}{10^3}\sum_{k\in\mathcal{K}} P_{A/C,k}\cdot 1\,\mathrm{s}\ \ [\mathrm{kJ}] && && (\mathtt{energy})\\
&P_{A/C,k} = \frac{P_{comp}(W_{bl,k},T_{cab,k},T_{amb,k},T_{evap,k})}{\eta_{AC,k}} + P_{bl}(W_{bl,k}),\quad \eta_{AC,k} = \eta_k
 && \forall k\in\mathcal{K} && (\mathtt{p\_comp\_w},\ \mathtt{p\_bl\_w},\ \mathtt{p\_ac\_w},\ \mathtt{eta\_ac})\\
&\text{s.t.}\ \ T_{cab,k+1} = f_{T_{cab}}(\cdot)_{cab},\quad T_{int,k+1} = f_{T_{cab}}(\cdot)_{int},\quad T_{shell,k+1} = f_{T_{cab}}(\cdot)_{shell}
 && \forall k\in\mathcal{K} && (\mathtt{dyn\_cab},\ \mathtt{dyn\_int},\ \mathtt{dyn\_shell},\ \text{Eq. 1})\\
&\phantom{\text{s.t.}\ \ } T_{evap,k+1} = T_{evap,k} + (1-e^{-1/\tau_e})(T^{sp}_{evap,k}-T_{evap,k}) && \forall k\in\mathcal{K} && (\mathtt{dyn\_evap},\ \text{Eq. 2})\\
&\phantom{\text{s.t.}\ \ } T_{cab,N} \le T_{target} && && (\mathtt{target})\\
&\phantom{\text{s.t.}\ \ } W_{bl}^{min} \le W_{bl,k} \le W_{bl}^{max},\quad T^{sp,min}_{evap} \le T^{sp}_{evap,k} \le T^{sp,max}_{evap}
 && \forall k\in\mathcal{K} && (\text{bounds of }\mathtt{w\_bl},\ \mathtt{t\_evap\_sp})\\
&\phantom{\text{s.t.}\ \ } T^{min}_{evap} \le T_{evap,k} \le T^{max}_{evap}\quad (T_{cab}, T_{int}, T_{shell} \text{ free})
 && \forall k\in\mathcal{T}\setminus\{0\} && (\text{bounds of }\mathtt{t\_evap};\ \mathtt{t\_cab},\ \mathtt{t\_int},\ \mathtt{t\_shell})\\
&\phantom{\text{s.t.}\ \ } (T_{cab,0},T_{int,0},T_{shell,0},T_{evap,0}) = x_0 && && (\text{equal bounds})\\
&\phantom{\text{s.t.}\ \ } T_{amb,k} = T_{amb},\quad Q_{sol,k} = Q_{sol},\quad \eta_k = \eta_{AC}(V)
 && \forall k\in\mathcal{K} && (\text{parameter variables, } lb = ub:\ \mathtt{t\_amb},\ \mathtt{q\_sol},\ \mathtt{eta})
\end{aligned}
\]
""" + CABIN_LATEX


def build_example_model(n: int = 120, t_target_c: float = 26.0, v_mps: float = 10.0,
                        params: CabinParams | None = None) -> pyo.ConcreteModel:
    """Minimum-energy cool-down over ``n`` seconds at constant speed ``v_mps`` [m/s].

    The model owns the time sets (``T`` nodes, ``K`` steps); the cabin block
    (:func:`hevptm.formulations.blocks.cabin.add_cabin_block`) is added over them with the speed
    entering as fixed data, ``η_AC(v)`` per step — a joint model would pass an expression of its
    speed variable instead.
    """
    sc = load_scenario()
    p = params or sc.plant.cabin
    m = pyo.ConcreteModel(name="example_cooldown", doc="Minimum-energy cabin cool-down (example model)")
    horizon = add_horizon(m, n, 1.0, time_name="T", steps_name="K")
    m.cabin = pyo.Block()
    eta = cab.eta_ac(np.full(n, float(v_mps)), p)
    add_cabin_block(m.cabin, horizon, p, eta=eta, x0=sc.initial.cabin, t_amb_c=sc.ambient.t_amb_c,
                    q_solar_w=sc.ambient.q_solar_w, evap_limits=True)
    m.target = pyo.Constraint(expr=m.cabin.t_cab[n] <= t_target_c, doc="cabin at target at the end [°C]")
    m.energy = pyo.Objective(expr=sum(m.cabin.p_ac_w[k] for k in m.K) * 1e-3, doc="A/C energy [kJ]")
    m.latex = LATEX
    return m
