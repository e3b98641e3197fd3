"""Stage I: the NLP that fits the parameters ``(v_p, m, n)`` of the Eq. (4) speed profile to one
approach (:func:`build_speed_fit_model`, its data :func:`set_speed_fit_data` and its starting point
:func:`grid_start`).

The profile, its closed forms (distance, peaks, the Stage I fuel proxy), the driving limits and the
derivation of the fit's constraints and objective are in :mod:`hevptm.formulations.speed_profile`;
solving the fit and choosing among the profile types is the planner's job
(:mod:`hevptm.control.speed_plan`).
"""

from __future__ import annotations

import math

import numpy as np
import pyomo.environ as pyo

from .cycles import GRADE_MAX_PCT
from .params import PlantParams, load_plant
from .speed_profile import (
    DEFAULT_SMOOTH_W,
    FIT_TYPES,
    MIN_ENERGY_SAMPLES,
    DrivingLimits,
    ProfileInputError,
    ProfileParams,
    approach_cost_j,
    check_value,
    closing_vp_mps,
    default_energy_samples,
    energy_samples,
    exit_energy_fuel_j,
    peak_accel_mps2,
    peak_jerks_mps3,
    profile_distance,
    smooth_fuel_w,
    smooth_traction_w,
)

__all__ = ["LATEX", "build_speed_fit_model", "set_speed_fit_data", "grid_start", "GRADE_MAX_RAD"]

#: Steepest mean approach grade a fit takes [rad] (the traces' limit, ``cycles.GRADE_MAX_PCT`` / 100).
GRADE_MAX_RAD = GRADE_MAX_PCT / 100.0

LATEX = r"""
Decision variables $v_p$, $m$, $n$ (\texttt{vp}, \texttt{m}, \texttt{n}); the approach $(v_0, d_{stop}, t_{arr})$, the speed limit
$v_{lim}$, the minimum cruise speed $v_{min}$ and the driving limits $a_{max}, b_{max}, j_{max}$ are data of the scenario, held by
equal bounds ($\mathtt{v0}$, $\mathtt{d\_stop}$, $\mathtt{t\_arr}$, $\mathtt{v\_limit}$, $\mathtt{v\_min}$, $\mathtt{a\_max}$,
$\mathtt{b\_max}$, $\mathtt{j\_max}$), so that one compiled model serves every approach of the same structure.  Sample set
$\mathcal{S}=\{(1,k),(2,k): k\in\mathcal{K}\}\cup\{(3,0)\}$ (\texttt{S}), $\mathcal{K}=\{0,\dots,N-1\}$,
phases $\phi_k=\frac{\pi}{2}\frac{k+1/2}{N}$.
\[
\begin{aligned}
&\min_{v_p,\,m,\,n}\ \ 10^{-3}\big(E_f + E_{ke}\big)\ [\mathrm{kJ}] && (\mathtt{cost})\\
&E_f = \sum_{s\in\mathcal{S}} \Delta t_s\,\big(a_1 [P_{trac,s}]^{+} + a_2 ([P_{trac,s}]^{+})^2\big) && (\mathtt{fuel\_j})\\
&E_{ke} = a_1\,P_{trac}\big(\tfrac12 m_{eff}(v_0^2-v_c^2)\big) && (\mathtt{exit\_fuel\_j})\\
&P_{trac,s} = P_{trac}\big(P_{wh}(V_s,a_s)\big) && \forall s\in\mathcal{S} && (\mathtt{p\_trac})\\
&(V,a,\Delta t)_{1k}=\big(v_p-v_r\cos\phi_k,\ v_r m\sin\phi_k,\ t_p/N\big) && \forall k\in\mathcal{K} && \text{(Eq. 4, piece 1)}\\
&(V,a,\Delta t)_{2k}=\big(v_p-v_r\tfrac{m}{n}\cos(\phi_k+\tfrac{\pi}{2}),\ v_r m\sin(\phi_k+\tfrac{\pi}{2}),\ (t_q-t_p)/N\big)
  && \forall k\in\mathcal{K} && \text{(Eq. 4, piece 2)}\\
&(V,a,\Delta t)_{30}=\big(v_c,\ 0,\ t_{arr}-t_q\big) && && \text{(Eq. 4, cruise)}\\
&v_r=v_p-v_0,\quad t_p=\tfrac{\pi}{2m},\quad t_q=t_p+\tfrac{\pi}{2n},\quad v_c=v_p+v_r\tfrac{m}{n}
  && && (\mathtt{t\_p},\ \mathtt{t\_q},\ \mathtt{v\_c})\\
&D = v_p t_q - \tfrac{v_r}{m} + \tfrac{v_r m}{n^2} + v_c\,(t_{arr}-t_q) && && (\mathtt{distance})
\end{aligned}
\]
subject to
\[
\begin{aligned}
&D = d_{stop} && (\mathtt{close\_distance})\\
&t_q \le t_{arr} && (\mathtt{cruise\_in\_time})\\
&v_r m \le a_{max},\qquad -v_r m \le b_{max} && (\mathtt{accel\_max},\ \mathtt{decel\_max})\\
&-j_{max} \le v_r m^2 \le j_{max},\qquad -j_{max} \le v_r m n \le j_{max} && (\mathtt{jerk1\_min},\ \mathtt{jerk1\_max},\ \mathtt{jerk2\_min},\ \mathtt{jerk2\_max})\\
&v_{min} \le v_c \le v_{lim},\quad v_{min} = \rho_c\,v_{lim} && (\mathtt{cruise\_min},\ \mathtt{cruise\_max})\\
&v_p\in[v_0,\,v_{lim}]\ (\text{speed up}),\quad v_p\in[\rho_c v_{lim},\,v_0]\ (\text{slow down}),\quad
 m,n\in\big[\tfrac{\pi}{2t_{arr}},\,2\pi\big] && (\text{bounds of }\mathtt{vp},\ \mathtt{m},\ \mathtt{n})\\
&v_p = d_{stop}/t_{arr}\quad\text{(the paper's choice; only with \texttt{fix\_vp\_to\_mean})} && (\mathtt{paper\_vp})
\end{aligned}
\]
with the vehicle and engine physics of \texttt{formulations/vehicle.py} and \texttt{formulations/powertrain.py}:
\[
\begin{aligned}
&P_{wh}(V,a) = \big(m_{eff}\,a + \tfrac12\rho_a C_d A\,V^2 + M g\,(C_{rr} + \bar\theta)\big)\,V,\qquad m_{eff} = M + n_w J_w/r_w^2\\
&P_{trac}(P) = \frac{[P]^+}{\eta_t} + \big(P - [P]^+\big)\,\eta_t,\qquad [x]^+=\tfrac12\big(x+\sqrt{x^2+\epsilon^2}\big),\ \epsilon = \texttt{smooth\_w}
  \ (\text{20 W by default; in J for } E_{ke})
\end{aligned}
\]
Symbols and data (\texttt{data/prius.yaml}): $M$ = \texttt{vehicle.mass\_kg}, $J_w$ = \texttt{wheel\_inertia\_kgm2},
$n_w$ = \texttt{n\_wheels}, $r_w$ = \texttt{wheel\_radius\_m}, $C_d$ = \texttt{drag\_coef}, $A$ = \texttt{frontal\_area\_m2},
$C_{rr}$ = \texttt{rr\_coef}, $\bar\theta$ = the approach's mean road grade (data \texttt{grade}; a model built for a flat
road has no \texttt{grade} and $\bar\theta = 0$), $\rho_a$ = \texttt{air\_density\_kgpm3}, $g$ = \texttt{gravity\_mps2}, $\eta_t$ = \texttt{trans\_eff},
$a_1, a_2$ = \texttt{engine.fuel\_a1}, \texttt{engine.fuel\_a2\_per\_w} (the no-load term $a_0$ is left out: the engine stops
when no traction is demanded); $\rho_c$ = minimum cruise fraction of the speed limit (0.7, paper \S IV-A).
"""


def grid_start(v0: float, d: float, t_arr: float, vp_bounds: tuple[float, float], lim: DrivingLimits,
                plant: PlantParams, n_grid: int = 25, grade_rad: float = 0.0) -> tuple[float, float, float] | None:
    """Starting point ``(v_p, m, n)`` for IPOPT: the cheapest feasible profile on a grid.

    The grid spans ``t_p`` and ``t_q - t_p`` geometrically over ``[0.25 s, t_arr]`` (the bounds
    of ``m`` and ``n``); ``v_p`` closes the distance (:func:`closing_vp_mps`), and every
    constraint of the fit and the cost (:func:`approach_cost_j`, exact positive parts, 10 samples
    per piece, on the approach's mean grade ``grade_rad`` [rad]) are evaluated in closed form,
    vectorised.  None if no grid point is feasible.
    """
    durations = np.geomspace(0.25, t_arr, n_grid)
    t_p, t_2 = np.meshgrid(durations, durations, indexing="ij")
    in_time = (t_p + t_2 <= t_arr).ravel()
    m, n = (0.5 * math.pi / t_p).ravel()[in_time], (0.5 * math.pi / t_2).ravel()[in_time]
    vp = closing_vp_mps(v0, d, t_arr, m, n)
    prof = ProfileParams(v0, vp, m, n, t_arr)
    acc = peak_accel_mps2(prof)
    j1, j2 = peak_jerks_mps3(prof)
    tol = 1e-9
    ok = ((vp >= vp_bounds[0] - tol) & (vp <= vp_bounds[1] + tol)
          & (acc <= lim.a_max_mps2) & (-acc <= lim.b_max_mps2)
          & (np.maximum(np.abs(j1), np.abs(j2)) <= lim.j_max_mps3)
          & (prof.v_cruise_mps >= lim.v_min_mps) & (prof.v_cruise_mps <= lim.v_limit_mps))
    if not ok.any():
        return None
    cost = np.where(ok, approach_cost_j(prof, plant, n_samples=MIN_ENERGY_SAMPLES, grade_rad=grade_rad), np.inf)
    k = int(np.argmin(cost))
    return float(vp[k]), float(m[k]), float(n[k])


def _fit_bounds(v0: float, t_arr: float, profile_type: str, lim: DrivingLimits) -> dict[str, tuple[float, float]]:
    """Bounds of the fit's decision variables ``vp``, ``m``, ``n`` for one approach."""
    if profile_type == "speed_up":
        vp_lo, vp_hi = v0, lim.v_limit_mps
    else:
        vp_lo, vp_hi = lim.v_min_mps, v0
    if vp_lo > vp_hi:
        raise ProfileInputError(f"v0_mps = {v0} m/s: a {profile_type} profile needs v0 >= the minimum cruise speed "
                         f"{lim.v_min_mps:.3f} m/s")
    rate = (0.5 * math.pi / t_arr, 2.0 * math.pi)   # t_p <= t_arr; quarter periods of at least 0.25 s
    return {"vp": (vp_lo, vp_hi), "m": rate, "n": rate}


def build_speed_fit_model(v0_mps: float = 10.0, d_stop_m: float = 300.0, t_arr_s: float = 22.0,
                          profile_type: str = "speed_up", v_limit_mps: float = 20.0,
                          a_max_mps2: float | None = None, b_max_mps2: float | None = None,
                          j_max_mps3: float | None = None, min_cruise_frac: float | None = None,
                          plant: PlantParams | None = None,
                          n_energy_samples: int | None = None,
                          fix_vp_to_mean: bool = False,
                          smooth_w: float = DEFAULT_SMOOTH_W, grade_rad: float | None = None) -> pyo.ConcreteModel:
    """Pyomo NLP fitting the Eq. (4) parameters ``(v_p, m, n)`` for one approach.

    Parameters
    ----------
    v0_mps : float
        Initial speed [m/s], in ``[0, v_limit]``.
    d_stop_m : float
        Distance to the stop bar [m], > 0.
    t_arr_s : float
        Arrival time at the stop bar, from now [s], > 0.
    profile_type : {"speed_up", "slow_down"}
        Direction of the speed change: ``v_p >= v0`` or ``v_p <= v0``.
    v_limit_mps, a_max_mps2, b_max_mps2, j_max_mps3, min_cruise_frac : float
        Speed limit [m/s], peak acceleration and deceleration [m/s^2], peak jerk [m/s^3],
        minimum cruise speed as a fraction of the limit [-] (see :class:`DrivingLimits`; the
        limits default to :func:`driving_limit_defaults`).
    plant : PlantParams, optional
        Default :func:`~hevptm.formulations.params.load_plant`.
    n_energy_samples : int, optional
        Energy samples per trigonometric piece (>= 1); default :func:`default_energy_samples`
        (each piece lasts at most ``t_arr``, so the step is at most 1 s).
    fix_vp_to_mean : bool
        Add the paper's ``v_p = d_stop / t_arr`` (see module notes).
    smooth_w : float
        Width of the smooth positive parts [W] (the kinetic-energy term uses it in [J]).
    grade_rad : float, optional
        The approach's mean road grade [rad], in ``[-0.3, 0.3]``
        (:mod:`~hevptm.formulations.speed_profile`, *Road grade*): the model gets the data variable
        ``grade`` (equal bounds, like the approach's other data).  None (default): a flat road, the
        model without it.

    Returns
    -------
    ConcreteModel with decision variables ``vp``, ``m``, ``n``; the approach's data as variables
    with equal bounds (``v0``, ``d_stop``, ``t_arr``, ``v_limit``, ``v_min``, ``a_max``,
    ``b_max``, ``j_max``: one compiled model serves every approach of the same structure, see
    :func:`set_speed_fit_data`); expressions ``t_p``, ``t_q``, ``v_c``, ``distance``,
    ``p_trac[s]`` (over the sample set ``S``), ``fuel_j``, ``exit_fuel_j``; objective ``cost``
    [kJ]; attributes ``profile`` (:class:`ProfileParams` of Pyomo expressions), ``latex``.

    Raises
    ------
    ValueError
        Invalid input, or bounds that leave no admissible ``v_p`` for the profile type.

    Notes
    -----
    See :data:`LATEX` and the module notes for the model and the derivation of the limits.
    """
    if profile_type not in FIT_TYPES:
        raise ProfileInputError(f"profile_type = {profile_type!r} is not fitted by the NLP; allowed: {FIT_TYPES}")
    check_value("smooth_w", smooth_w, 0.0, 1e4, "W", lo_open=True)
    plant = plant or load_plant()

    mdl = pyo.ConcreteModel(name="speed_fit", doc="Stage I: Eq. (4) speed-profile parameter fit")
    mdl.profile_type = profile_type
    for name, doc in (("v0", "initial speed v_0 [m/s]"), ("d_stop", "distance to the stop bar d_stop [m]"),
                      ("t_arr", "arrival time t_arr [s]"), ("v_limit", "speed limit v_lim [m/s]"),
                      ("v_min", "minimum cruise speed 0.7 v_lim [m/s]"), ("a_max", "peak acceleration limit [m/s^2]"),
                      ("b_max", "peak deceleration limit [m/s^2]"), ("j_max", "peak jerk limit [m/s^3]")):
        setattr(mdl, name, pyo.Var(initialize=1.0, doc=f"data: {doc}, fixed by equal bounds"))
    mdl.vp = pyo.Var(doc="speed level v_p reached at t_p [m/s]")
    mdl.m = pyo.Var(doc="angular rate m of piece 1 [rad/s]")
    mdl.n = pyo.Var(doc="angular rate n of piece 2 [rad/s]")
    prof = ProfileParams(mdl.v0, mdl.vp, mdl.m, mdl.n, mdl.t_arr)
    mdl.profile = prof
    if grade_rad is not None:
        mdl.grade = pyo.Var(initialize=0.0, doc="data: the approach's mean road grade [rad], fixed by equal bounds")
    grade = mdl.grade if grade_rad is not None else 0.0

    mdl.t_p = pyo.Expression(expr=prof.t_p_s, doc="end of piece 1, pi/(2m) [s]")
    mdl.t_q = pyo.Expression(expr=prof.t_q_s, doc="start of cruise, t_p + pi/(2n) [s]")
    mdl.v_c = pyo.Expression(expr=prof.v_cruise_mps, doc="cruise speed v_p + v_r m/n [m/s]")
    mdl.distance = pyo.Expression(expr=profile_distance(prof), doc="closed-form distance to t_arr [m]")
    n_samples = n_energy_samples if n_energy_samples is not None else default_energy_samples(
        check_value("t_arr_s", t_arr_s, 0.0, 3600.0, "s", lo_open=True))
    samples = energy_samples(prof, n_samples)
    mdl.n_energy_samples = n_samples
    mdl.S = pyo.Set(initialize=[key for key, *_ in samples], ordered=True,
                    doc="energy samples (piece, k): midpoints of pieces 1, 2 and the cruise piece 3")
    rows = {key: (v, a, dt) for key, v, a, dt in samples}
    mdl.p_trac = pyo.Expression(mdl.S, rule=lambda b, *key: smooth_traction_w(rows[key][0], rows[key][1], plant, smooth_w,
                                                                               grade),
                                doc="traction power at the energy samples [W]")
    mdl.fuel_j = pyo.Expression(expr=sum(smooth_fuel_w(mdl.p_trac[key], plant, smooth_w) * rows[key][2]
                                         for key in mdl.S),
                                doc="marginal traction fuel energy of the segment [J] (segment_fuel_j)")
    mdl.exit_fuel_j = pyo.Expression(expr=exit_energy_fuel_j(prof, plant, smooth_w),
                                     doc="fuel-equivalent of the kinetic energy lost at the stop bar [J]")

    mdl.close_distance = pyo.Constraint(expr=mdl.distance - mdl.d_stop == 0.0,
                                        doc="distance closes at the stop bar: D - d_stop = 0 [m]")
    mdl.cruise_in_time = pyo.Constraint(expr=mdl.t_q - mdl.t_arr <= 0.0, doc="cruise starts before arrival [s]")
    acc = peak_accel_mps2(prof)
    mdl.accel_max = pyo.Constraint(expr=acc - mdl.a_max <= 0.0, doc="peak acceleration v_r m <= a_max [m/s^2]")
    mdl.decel_max = pyo.Constraint(expr=acc + mdl.b_max >= 0.0, doc="peak deceleration -v_r m <= b_max [m/s^2]")
    j1, j2 = peak_jerks_mps3(prof)
    mdl.jerk1_max = pyo.Constraint(expr=j1 - mdl.j_max <= 0.0, doc="piece-1 jerk peak v_r m^2 <= j_max [m/s^3]")
    mdl.jerk1_min = pyo.Constraint(expr=j1 + mdl.j_max >= 0.0, doc="piece-1 jerk peak v_r m^2 >= -j_max [m/s^3]")
    mdl.jerk2_max = pyo.Constraint(expr=j2 - mdl.j_max <= 0.0, doc="piece-2 jerk peak v_r m n <= j_max [m/s^3]")
    mdl.jerk2_min = pyo.Constraint(expr=j2 + mdl.j_max >= 0.0, doc="piece-2 jerk peak v_r m n >= -j_max [m/s^3]")
    mdl.cruise_min = pyo.Constraint(expr=mdl.v_c - mdl.v_min >= 0.0, doc="cruise speed >= minimum cruise speed [m/s]")
    mdl.cruise_max = pyo.Constraint(expr=mdl.v_c - mdl.v_limit <= 0.0, doc="cruise speed <= speed limit [m/s]")
    if fix_vp_to_mean:
        mdl.paper_vp = pyo.Constraint(expr=mdl.vp * mdl.t_arr - mdl.d_stop == 0.0,
                                      doc="paper's v_p = d_stop / t_arr, as v_p t_arr - d_stop = 0 [m]")
    mdl.cost = pyo.Objective(expr=1e-3 * (mdl.fuel_j + mdl.exit_fuel_j), sense=pyo.minimize,
                             doc="marginal traction fuel + exit kinetic-energy fuel [kJ]")
    mdl.latex = LATEX
    set_speed_fit_data(mdl, v0_mps, d_stop_m, t_arr_s,
                       DrivingLimits(v_limit_mps, a_max_mps2, b_max_mps2, j_max_mps3, min_cruise_frac), plant,
                       grade_rad=grade_rad or 0.0)
    return mdl


def set_speed_fit_data(mdl: pyo.ConcreteModel, v0_mps: float, d_stop_m: float, t_arr_s: float,
                       lim: DrivingLimits, plant: PlantParams, grade_rad: float = 0.0) -> None:
    """Put one approach's data into a :func:`build_speed_fit_model` model and start it on the grid.

    The data variables get equal bounds, the decision variables their bounds of
    :func:`build_speed_fit_model` and the starting point of :func:`grid_start` (or, with no
    feasible grid point, ``t_q = t_arr / 2`` with ``m = n``).  ``t_arr_s`` must keep the model's
    number of energy samples meaningful (it was fixed when the model was built).  ``grade_rad``: the
    approach's mean grade [rad]; a model built flat (without ``grade``) takes only 0.

    Raises
    ------
    ValueError
        Invalid input (names the field and the range), or no admissible ``v_p``.
    """
    v0 = check_value("v0_mps", v0_mps, 0.0, lim.v_limit_mps, "m/s")
    d = check_value("d_stop_m", d_stop_m, 0.0, 1e5, "m", lo_open=True)
    t_arr = check_value("t_arr_s", t_arr_s, 0.0, 3600.0, "s", lo_open=True)
    grade = check_value("grade_rad", grade_rad, -GRADE_MAX_RAD, GRADE_MAX_RAD, "rad")
    if grade != 0.0 and not hasattr(mdl, "grade"):
        raise ProfileInputError(f"grade_rad = {grade_rad} rad: this fit model was built for a flat road "
                                "(build_speed_fit_model(..., grade_rad=...) makes one with a grade)")
    if hasattr(mdl, "grade"):
        mdl.grade.setlb(grade)
        mdl.grade.setub(grade)
        mdl.grade.set_value(grade)
    bounds = _fit_bounds(v0, t_arr, mdl.profile_type, lim)
    for name, value in (("v0", v0), ("d_stop", d), ("t_arr", t_arr), ("v_limit", lim.v_limit_mps),
                        ("v_min", lim.v_min_mps), ("a_max", lim.a_max_mps2), ("b_max", lim.b_max_mps2),
                        ("j_max", lim.j_max_mps3)):
        var = getattr(mdl, name)
        var.setlb(value)
        var.setub(value)
        var.set_value(value)
    start = grid_start(v0, d, t_arr, bounds["vp"], lim, plant, grade_rad=grade)
    if start is None:  # no feasible grid point: start at t_q = t_arr / 2 with m = n
        rate = 2.0 * math.pi / t_arr
        vp_lo, vp_hi = bounds["vp"]
        start = (min(max(closing_vp_mps(v0, d, t_arr, rate, rate), vp_lo), vp_hi), rate, rate)
    for name, value in zip(("vp", "m", "n"), start):
        var = getattr(mdl, name)
        var.setlb(bounds[name][0])
        var.setub(bounds[name][1])
        var.set_value(value)
