"""Stage I: eco-driving speed profile to a signalized stop bar, paper §IV-A, Eq. (4).

The approach to an intersection is planned as the trigonometric speed profile of Barth et al.
(2011), used by the paper::

    V(t) = v_p - v_r cos(m t)                               t in [0, t_p)
    V(t) = v_p - v_r (m/n) cos[n (t + pi/(2n) - t_p)]       t in [t_p, t_q)        (Eq. 4)
    V(t) = v_p + v_r m/n                                    t in [t_q, t_arr]

with ``v_r = v_p - v0``.  Its parameters ``(v_p, m, n)`` are fitted by a small NLP
(:func:`hevptm.formulations.speed_fit.build_speed_fit_model`) that closes the distance to the stop bar exactly, respects
acceleration, deceleration, jerk and speed limits, and minimises the traction fuel of the
segment computed by the plant physics.  The closed forms here give the profile's speed,
distance, peaks and cost, the ``stop`` and ``departure`` members of the family
(:func:`stop_params`, :func:`departure_params`) and a checked :class:`SpeedPlan`
(:func:`make_plan`).  Solving the fit and choosing among the paper's four profile types —
``cruise``, ``speed_up``, ``slow_down`` and ``stop`` — is the planner's job
(:mod:`hevptm.control.speed_plan`).  The driving limits' defaults are read from
``data/corridor/ecodrive.yaml``.

Continuity (derived here; the paper states the profile only)
------------------------------------------------------------
* Piece 1 reaches ``v_p`` at ``t_p`` only if ``cos(m t_p) = 0``: ``t_p = pi / (2 m)``.  There its
  acceleration ``v_r m sin(m t)`` peaks at ``v_r m``.
* Piece 2 is ``v_p + v_r (m/n) sin(n (t - t_p))``: it starts at ``v_p`` with acceleration
  ``v_r m`` (speed and acceleration continuous at ``t_p``) and must end at its extremum, where the
  acceleration is zero, to join the constant piece smoothly: ``n (t_q - t_p) = pi/2``, i.e.
  ``t_q = t_p + pi / (2 n)``.  The cruise speed is then ``v_c = v_p + v_r m / n``.
* Jerk is ``v_r m^2 cos(m t)`` on piece 1 (peak ``|v_r| m^2`` at ``t = 0``) and
  ``-v_r m n sin(n (t - t_p))`` on piece 2 (peak ``|v_r| m n`` at ``t_q``); it is continuous at
  ``t_p`` (zero on both sides) and jumps at ``0`` and ``t_q``.
* The profile is monotone: ``v_c - v_p`` has the sign of ``v_r = v_p - v0``, so ``v_p`` lies
  between ``v0`` and ``v_c``; its extreme speeds are ``v0`` and ``v_c``.

The short first piece of an optimal fit
---------------------------------------
Optimal speed-up and slow-down fits often have a short first piece (``t_p`` of 0.4-1.5 s).  It is
not degenerate: piece 1 is where the acceleration builds up from zero to its peak ``v_r m``, and
the fit makes that build-up as fast as the jerk limit allows.  With the peak ``A = |v_r| m`` the
piece-1 jerk peak is ``|v_r| m^2 = A m <= j_max``, i.e. ``t_p = pi/(2m) >= pi A / (2 j_max)``
(0.39 s for ``A = 0.5 m/s^2``, ``j_max = 2 m/s^3``), and the optimum sits on that bound
(``jerk1_max`` active).  The reason is the convex fuel map: with the distance and the arrival time
fixed, a slow build-up leaves the vehicle slower early on and needs a higher acceleration — a
higher, dearer traction power — later; spreading the speed change over the long second piece
(acceleration decaying as a cosine) keeps the power low.  ``tests/test_speed_profile.py`` checks
that the optimum's piece 1 is this jerk-limited build-up.

Deviation from the paper: the speed level ``v_p``
-------------------------------------------------
The paper sets ``v_p = d_stop / t_arr``.  Integrating Eq. (4) (:func:`profile_distance`) gives::

    D = v_p t_q - v_r/m + v_r m/n^2 + v_c (t_arr - t_q)

which equals ``v_p t_arr = d_stop`` only on a one-parameter curve of ``(m, n)``; for other
``(m, n)`` the vehicle misses the stop bar.  Here ``v_p`` is a **decision variable** and the
distance closure ``D = d_stop`` is an equality constraint of the fit (``D`` is linear in ``v_p``,
so ``v_p`` is determined by ``(m, n)`` and the fit has two degrees of freedom).  The paper's choice
is the special case ``fix_vp_to_mean=True`` of :func:`~hevptm.formulations.speed_fit.build_speed_fit_model`, which adds
``v_p = d_stop / t_arr`` and keeps the closure; the free fit is a relaxation of it and is never
worse.

Objective (a Stage I proxy)
---------------------------
The power split is decided later (Stage III), so the fit minimises the fuel that the engine on its
optimal operating line would burn to supply the **positive** traction power, plus the
fuel-equivalent of the change in kinetic energy at the stop bar (a profile that sheds speed must
regain it after the intersection; one that arrives faster carries energy onward)::

    J = sum_pieces sum_k  P_f,marg( [P_trac(V_k, a_k)]^+ ) dt_k  +  a1 * P_trac( ½ m_eff (v0² - v_c²) )

``P_trac`` is :func:`hevptm.formulations.vehicle.traction_power_w` of
:func:`~hevptm.formulations.vehicle.wheel_power_w`; ``P_f,marg`` is
:func:`hevptm.formulations.powertrain.engine_fuel_power_w` with ``on = 0`` (``a1 P + a2 P^2``:
the no-load term ``a0`` is left out because the hybrid stops its engine when no traction is
demanded, and over a fixed horizon it would be a constant anyway).  Pieces 1 and 2 are sampled at
``n_energy_samples`` midpoints each *in their own phase* (``m t`` resp. ``n (t - t_p)`` in
``[0, pi/2]``), so the samples are smooth functions of the decision variables while the piece
durations change; the cruise piece is constant and integrated exactly.

References
----------
M. Barth, S. Mandava, K. Boriboonsomsin, H. Xia, "Dynamic ECO-driving for arterial corridors",
IEEE Forum on Integrated and Sustainable Transportation Systems, 2011.
Paper: shared/reference/sequential-ptm-paper.tex, §IV-A, Eq. (4).

Road grade
----------
On a graded road (a user's network with elevation) the fit takes the approach's **mean grade**
``θ̄ = (z(s_bar) - z(s_0)) / d_stop`` [rad] (the rise of the route's smoothed elevation from the
vehicle to the stop bar over that distance), passed to the one road-load function
(:func:`hevptm.formulations.vehicle.wheel_power_w`) at every energy sample.  The profile's
position at a sample is a function of the fitted parameters, so a grade varying along the approach
would make the fit's data depend on its own solution; the mean grade keeps the fit's structure and
charges the approach's potential energy exactly: the grade's work over the samples is
``M g θ̄ Σ V_s Δt_s = M g θ̄ D = M g Δz`` at the distance closure ``D = d_stop`` (to the midpoint
rule's error of ``D``).  The plant scores the driven trace on the grade placed by distance, as every
policy.  A flat road is ``θ̄ = 0`` and leaves the fit as it was (the same model, the same numbers).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field, fields

import numpy as np
import pandas as pd

from . import ops
from .params import ParameterError, PlantParams, Validated, load_section, param
from .powertrain import engine_fuel_power_w
from .vehicle import traction_power_w, wheel_power_w

# ---------------------------------------------------------------------------------- validation
class ProfileInputError(ParameterError):
    """An input of a speed profile, its fit or a plan is outside its allowed range (the message
    names the field and the range)."""


def check_value(name: str, value, lo: float, hi: float, unit: str, lo_open: bool = False) -> float:
    """Return ``value`` as float or raise :class:`ProfileInputError` naming ``name`` and the allowed range."""
    lo_b, u = ("(" if lo_open else "["), (f" {unit}" if unit else "")
    rng = f"{lo_b}{lo}, {hi}]{u}"
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ProfileInputError(f"{name}: expected a finite number in the allowed range {rng}, got {value!r}")
    v = float(value)
    if not math.isfinite(v) or v < lo or v > hi or (lo_open and v == lo):
        raise ProfileInputError(f"{name} = {value}{u} is outside the allowed range {rng}")
    return v


PROFILE_TYPES = ("cruise", "speed_up", "slow_down", "stop")
FIT_TYPES = ("speed_up", "slow_down")

#: File of the driving limits (section ``driving_limits``, inside the ``hevptm.data`` package).
ECODRIVE_FILE = "corridor/ecodrive.yaml"
DEFAULT_SMOOTH_W = 20.0      # width of the smooth positive parts in the NLP [W] (numerical choice)
MIN_ENERGY_SAMPLES = 10      # energy samples per trigonometric piece, at least (numerical choice)


@dataclass(frozen=True)
class LimitDefaults(Validated):
    """The default driving limits (``data/corridor/ecodrive.yaml``, section ``driving_limits``);
    the lower bounds stand for "positive"."""

    SECTION = "driving_limits"
    a_max_mps2: float = param(1e-3, 10.0, "m/s^2", "peak acceleration")
    b_max_mps2: float = param(1e-3, 10.0, "m/s^2", "peak deceleration")
    j_max_mps3: float = param(1e-3, 50.0, "m/s^3", "peak jerk")
    min_cruise_frac: float = param(1e-3, 1.0, "-", "minimum cruise speed / speed limit")


def read_limit_defaults(path=None) -> dict[str, float]:
    """The driving limits of ``data/corridor/ecodrive.yaml`` (section ``driving_limits``).

    Returns ``{a_max_mps2, b_max_mps2, j_max_mps3, min_cruise_frac}``, read and checked by
    :class:`LimitDefaults`.
    """
    lim = load_section(LimitDefaults, path, ECODRIVE_FILE)
    return {f.name: float(getattr(lim, f.name)) for f in fields(LimitDefaults)}


@functools.lru_cache(maxsize=1)
def driving_limit_defaults() -> dict[str, float]:
    """The default driving limits, :func:`read_limit_defaults` of ``data/corridor/ecodrive.yaml``
    (comfortable-driving values, chosen; the paper's 70 % minimum cruise speed), read at the first
    call: peak acceleration ``a_max_mps2`` and deceleration ``b_max_mps2`` [m/s^2], peak jerk
    ``j_max_mps3`` [m/s^3], ``min_cruise_frac`` (minimum cruise speed / speed limit) [-]."""
    return read_limit_defaults()


def limits_or_defaults(**given) -> tuple[float, ...]:
    """The driving limits named in ``given`` (``a_max_mps2=...``, ...), each ``None`` replaced by
    its :func:`driving_limit_defaults` value, in the order given."""
    d = driving_limit_defaults()
    return tuple(d[k] if v is None else v for k, v in given.items())


def default_energy_samples(t_arr_s: float) -> int:
    """Samples per trigonometric piece giving a step of at most 1 s: ``max(10, ceil(t_arr / 1 s))``."""
    return max(MIN_ENERGY_SAMPLES, int(math.ceil(t_arr_s)))


# ------------------------------------------------------------------------------------- profile
@dataclass(frozen=True)
class ProfileParams:
    """Parameters of the Eq. (4) profile; fields may be numbers or Pyomo expressions.

    Attributes
    ----------
    v0_mps : initial speed [m/s]
    vp_mps : speed level ``v_p`` reached at ``t_p`` [m/s]
    m_radps, n_radps : angular rates ``m``, ``n`` of pieces 1 and 2 [rad/s]
    t_arr_s : arrival time at the stop bar, relative to the start of the plan [s]
    """

    v0_mps: float
    vp_mps: float
    m_radps: float
    n_radps: float
    t_arr_s: float

    @property
    def vr_mps(self):
        """``v_r = v_p - v0`` [m/s]."""
        return self.vp_mps - self.v0_mps

    @property
    def t_p_s(self):
        """End of piece 1, ``pi / (2 m)`` [s]."""
        return 0.5 * math.pi / self.m_radps

    @property
    def t_q_s(self):
        """End of piece 2 (start of cruise), ``t_p + pi / (2 n)`` [s]."""
        return self.t_p_s + 0.5 * math.pi / self.n_radps

    @property
    def v_cruise_mps(self):
        """Cruise (final) speed ``v_c = v_p + v_r m / n`` [m/s]."""
        return self.vp_mps + self.vr_mps * self.m_radps / self.n_radps


def piece_kinematics(piece: int, phase_rad, p: ProfileParams):
    """Speed and acceleration on piece 1 or 2 of Eq. (4) at a given phase.

    Parameters
    ----------
    piece : {1, 2}
    phase_rad : float or array
        ``m t`` on piece 1, ``n (t - t_p)`` on piece 2, each in ``[0, pi/2]`` [rad].  Numeric
        (the phases are fixed sample points in the NLP).
    p : ProfileParams
        Numbers or Pyomo expressions.

    Returns
    -------
    (v_mps, a_mps2) : speed [m/s] and acceleration [m/s^2].

    Notes
    -----
    Piece 1: ``V = v_p - v_r cos(phase)``, ``a = v_r m sin(phase)``.
    Piece 2: ``V = v_p - v_r (m/n) cos(phase + pi/2)``, ``a = v_r m sin(phase + pi/2)``
    (Eq. 4 with ``n (t + pi/(2n) - t_p) = phase + pi/2``).
    """
    if piece == 1:
        return p.vp_mps - p.vr_mps * np.cos(phase_rad), p.vr_mps * p.m_radps * np.sin(phase_rad)
    if piece == 2:
        arg = phase_rad + 0.5 * math.pi
        return (p.vp_mps - p.vr_mps * (p.m_radps / p.n_radps) * np.cos(arg),
                p.vr_mps * p.m_radps * np.sin(arg))
    raise ValueError(f"piece = {piece!r} is not a trigonometric piece; allowed: 1, 2")


def _profile_kinematics(t_s, p: ProfileParams):
    """Speed [m/s] and acceleration [m/s^2] of a numeric profile at times ``t_s`` [s]."""
    t = np.asarray(t_s, dtype=float)
    tp, tq = p.t_p_s, p.t_q_s
    ph1 = np.clip(p.m_radps * t, 0.0, 0.5 * math.pi)
    ph2 = np.clip(p.n_radps * (t - tp), 0.0, 0.5 * math.pi)
    v1, a1 = piece_kinematics(1, ph1, p)
    v2, a2 = piece_kinematics(2, ph2, p)
    v = np.where(t < tp, v1, np.where(t < tq, v2, p.v_cruise_mps))
    a = np.where(t < tp, a1, np.where(t < tq, a2, 0.0))
    return v, a


def profile_speed(t_s, p: ProfileParams):
    """Speed of the Eq. (4) profile [m/s] at times ``t_s`` [s] (numeric parameters).

    Times before 0 give ``v0``; times after ``t_q`` (also after ``t_arr``) the cruise speed.  Pyomo models use :func:`piece_kinematics` at fixed phases instead, because
    the piece boundaries ``t_p``, ``t_q`` are themselves variables there.
    """
    if np.ndim(t_s) == 0:  # one time (the co-simulation's per-step command): the same pieces, no arrays
        t = float(t_s)
        if t < p.t_p_s:
            return float(piece_kinematics(1, min(max(p.m_radps * t, 0.0), 0.5 * math.pi), p)[0])
        if t < p.t_q_s:
            return float(piece_kinematics(2, min(p.n_radps * (t - p.t_p_s), 0.5 * math.pi), p)[0])
        return float(p.v_cruise_mps)
    v, _ = _profile_kinematics(t_s, p)
    return v


def profile_accel(t_s, p: ProfileParams):
    """Acceleration of the Eq. (4) profile [m/s^2] at times ``t_s`` [s] (numeric parameters)."""
    _, a = _profile_kinematics(t_s, p)
    return float(a) if np.ndim(a) == 0 else a


def _piece_distance_m(piece: int, elapsed_s, phase_rad, p: ProfileParams):
    """Distance [m] covered ``elapsed_s`` [s] into piece 1 or 2, whose phase is then ``phase_rad``.

    ``D1 = v_p t - (v_r/m) sin(phase)``, ``D2 = v_p t + (v_r m/n^2) (1 - cos(phase))``; the
    phase is numeric (``pi/2`` at the end of a piece), the rest numbers or Pyomo expressions.
    """
    if piece == 1:
        return p.vp_mps * elapsed_s - p.vr_mps / p.m_radps * np.sin(phase_rad)
    return p.vp_mps * elapsed_s + p.vr_mps * p.m_radps / (p.n_radps * p.n_radps) * (1.0 - np.cos(phase_rad))


def profile_distance(p: ProfileParams, t_s=None):
    """Distance travelled by the Eq. (4) profile from 0 to ``t_s`` [m], in closed form.

    Parameters
    ----------
    p : ProfileParams
        Numbers, or Pyomo expressions when ``t_s`` is None.
    t_s : float or array, optional
        End time(s) [s] (numeric parameters).  Default: ``t_arr`` (total distance).

    Notes
    -----
    ``D1(t) = v_p t - (v_r/m) sin(m t)`` for ``t <= t_p`` (``D1(t_p) = v_p t_p - v_r/m``);
    ``D2(t) = v_p (t - t_p) + (v_r m / n^2) (1 - cos(n (t - t_p)))`` for ``t_p < t <= t_q``
    (``D2(t_q) = v_p (t_q - t_p) + v_r m / n^2``);
    ``D3(t) = v_c (t - t_q)`` afterwards.  Total
    ``D = v_p t_q - v_r/m + v_r m/n^2 + v_c (t_arr - t_q)``.
    """
    half_pi = 0.5 * math.pi
    if t_s is None:
        return (_piece_distance_m(1, p.t_p_s, half_pi, p) + _piece_distance_m(2, p.t_q_s - p.t_p_s, half_pi, p)
                + p.v_cruise_mps * (p.t_arr_s - p.t_q_s))
    if np.ndim(t_s) == 0:  # one time (the co-simulation's per-step check): the same pieces, no arrays
        t = float(t_s)
        t1 = min(max(t, 0.0), p.t_p_s)
        t2 = min(max(t - p.t_p_s, 0.0), p.t_q_s - p.t_p_s)
        return float(_piece_distance_m(1, t1, p.m_radps * t1, p) + _piece_distance_m(2, t2, p.n_radps * t2, p)
                     + p.v_cruise_mps * max(t - p.t_q_s, 0.0))
    t = np.asarray(t_s, dtype=float)
    t1 = np.clip(t, 0.0, p.t_p_s)
    t2 = np.clip(t - p.t_p_s, 0.0, p.t_q_s - p.t_p_s)
    out = (_piece_distance_m(1, t1, p.m_radps * t1, p) + _piece_distance_m(2, t2, p.n_radps * t2, p)
           + p.v_cruise_mps * np.maximum(t - p.t_q_s, 0.0))
    return float(out) if out.ndim == 0 else out


def peak_accel_mps2(p: ProfileParams):
    """Signed peak acceleration ``v_r m`` [m/s^2], reached at ``t_p`` (numbers or Pyomo).

    Positive for a speed-up profile (peak acceleration), negative for a slow-down or stop profile
    (its magnitude is the peak deceleration).
    """
    return p.vr_mps * p.m_radps


def peak_jerks_mps3(p: ProfileParams):
    """Signed jerk peaks ``(v_r m^2, v_r m n)`` [m/s^3] of pieces 1 (at 0) and 2 (at ``t_q``).

    Notes
    -----
    Piece 1: ``j = v_r m^2 cos(m t)``; piece 2: ``j = -v_r m n sin(n (t - t_p))``.  The peak
    magnitude of the profile is ``|v_r| m max(m, n)``.
    """
    return p.vr_mps * p.m_radps * p.m_radps, p.vr_mps * p.m_radps * p.n_radps


def closing_vp_mps(v0_mps: float, d_stop_m: float, t_arr_s: float, m_radps: float, n_radps: float) -> float:
    """The speed level ``v_p`` [m/s] for which the profile with rates ``m, n`` closes ``d_stop``.

    :func:`profile_distance` is affine in ``v_p`` for fixed ``(v0, m, n, t_arr)``, so two
    evaluations of it give the root.
    """
    def dist(vp):
        return profile_distance(ProfileParams(v0_mps, vp, m_radps, n_radps, t_arr_s))

    d0 = dist(0.0)
    return (d_stop_m - d0) / (dist(1.0) - d0)


# ------------------------------------------------------------------------------------ energy
def _positive(x, smooth_w):
    """``max(x, 0)``: exact for numbers when ``smooth_w`` is None, else smooth (``ops.smooth_pos``)."""
    if smooth_w is None:
        return np.maximum(x, 0.0)
    return ops.smooth_pos(x, smooth_w)


def smooth_traction_w(v_mps, a_mps2, plant: PlantParams, smooth_w, grade_rad=0.0):
    """Traction power [W] at speed ``v`` [m/s] and acceleration ``a`` [m/s^2] on the road grade
    ``grade_rad`` [rad] (vehicle physics, the one road-load function; module notes, *Road grade*)."""
    return traction_power_w(wheel_power_w(v_mps, a_mps2, plant.vehicle, grade_rad), plant.vehicle, smooth_w=smooth_w)


def smooth_fuel_w(p_trac_w, plant: PlantParams, smooth_w):
    """Marginal fuel power [W] of the positive part of a traction power [W]."""
    return engine_fuel_power_w(_positive(p_trac_w, smooth_w), plant.engine, on=0.0)


def energy_samples(p: ProfileParams, n_samples: int | None = None):
    """Quadrature samples of the profile: ``(key, v_mps, a_mps2, dt_s)`` per sample.

    ``key`` is ``(piece, k)`` for the midpoint samples ``k = 0..N-1`` of pieces 1 and 2 (phase
    ``(pi/2)(k + 1/2)/N``, weight ``T_piece / N``) and ``(3, 0)`` for the cruise piece (weight
    ``t_arr - t_q``).  Values are numbers or Pyomo expressions, as the fields of ``p``.
    ``n_samples`` None: :func:`default_energy_samples` of ``t_arr`` (a step of at most 1 s).
    """
    if n_samples is None:
        n_samples = default_energy_samples(float(p.t_arr_s))
    if isinstance(n_samples, bool) or not isinstance(n_samples, (int, np.integer)) or n_samples < 1:
        raise ProfileInputError(f"n_energy_samples = {n_samples!r} is outside the allowed range [1, inf) (integer)")
    phases = 0.5 * math.pi * (np.arange(n_samples) + 0.5) / n_samples
    out = []
    for piece, dur in ((1, p.t_p_s), (2, p.t_q_s - p.t_p_s)):
        for k, ph in enumerate(phases):
            v, a = piece_kinematics(piece, float(ph), p)
            out.append(((piece, k), v, a, dur / n_samples))
    out.append(((3, 0), p.v_cruise_mps, 0.0, p.t_arr_s - p.t_q_s))
    return out


def segment_fuel_j(p: ProfileParams, plant: PlantParams, n_samples: int | None = None,
                   smooth_w: float | None = None, grade_rad=0.0):
    """Marginal traction fuel energy [J] of the profile from 0 to ``t_arr``.

    Parameters
    ----------
    p : ProfileParams
        Numbers or Pyomo expressions.
    plant : PlantParams
    n_samples : int, optional
        Midpoint samples per trigonometric piece (in phase; :func:`energy_samples`); default
        :func:`default_energy_samples`.
    smooth_w : float, optional
        Width [W] of the smooth positive parts; required for Pyomo expressions.  None (numbers
        only) uses exact positive parts.
    grade_rad : float or Pyomo expression
        The approach's mean road grade [rad] (module notes, *Road grade*); default 0 (flat).

    Notes
    -----
    ``E_f = sum_{j=1,2} (T_j/N) sum_k P_f([P_trac(V_jk, a_jk)]^+) + P_f([P_trac(v_c, 0)]^+) (t_arr - t_q)``
    with ``T_1 = t_p``, ``T_2 = t_q - t_p``, midpoint phases ``phi_k = (pi/2)(k + 1/2)/N`` and
    ``P_f(P) = a1 P + a2 P^2`` (:func:`~hevptm.formulations.powertrain.engine_fuel_power_w`,
    ``on = 0``).  The midpoint rule in phase is the midpoint rule in time on each piece.
    The NLP evaluates the same sum with the traction powers as named expressions.
    """
    return sum(smooth_fuel_w(smooth_traction_w(v, a, plant, smooth_w, grade_rad), plant, smooth_w) * dt
               for _, v, a, dt in energy_samples(p, n_samples))


def exit_energy_fuel_j(p: ProfileParams, plant: PlantParams, smooth_w: float | None = None):
    """Fuel-equivalent [J] of the kinetic energy lost between the start and the stop bar.

    Notes
    -----
    ``E_ke = a1 · P_trac(½ m_eff (v0² - v_c²))``: the lost kinetic energy must be supplied again
    through the driveline (``/ η_t``) at the engine's marginal fuel rate ``a1`` at low power; a
    gain is credited as recoverable through the driveline (``· η_t``).  ``traction_power_w`` is
    applied to an energy here, so ``smooth_w`` is a width in [J].
    """
    dke = 0.5 * plant.vehicle.mass_eff_kg * (p.v0_mps**2 - p.v_cruise_mps**2)
    return plant.engine.fuel_a1 * traction_power_w(dke, plant.vehicle, smooth_w=smooth_w)


def approach_cost_j(p: ProfileParams, plant: PlantParams, n_samples: int | None = None,
                    smooth_w: float | None = None, grade_rad=0.0):
    """Stage I objective [J]: :func:`segment_fuel_j` (on the approach's mean grade ``grade_rad``
    [rad]) + :func:`exit_energy_fuel_j`."""
    return segment_fuel_j(p, plant, n_samples, smooth_w, grade_rad) + exit_energy_fuel_j(p, plant, smooth_w)


@dataclass(frozen=True)
class DrivingLimits:
    """Limits of a fit: speed limit [m/s], peak acceleration/deceleration [m/s^2], jerk [m/s^3]."""

    v_limit_mps: float
    a_max_mps2: float | None = None      # default: driving_limit_defaults()
    b_max_mps2: float | None = None
    j_max_mps3: float | None = None
    min_cruise_frac: float | None = None

    def __post_init__(self):
        names = ("a_max_mps2", "b_max_mps2", "j_max_mps3", "min_cruise_frac")
        for name, value in zip(names, limits_or_defaults(**{k: getattr(self, k) for k in names})):
            object.__setattr__(self, name, value)
        check_value("v_limit_mps", self.v_limit_mps, 0.0, 100.0, "m/s", lo_open=True)
        check_value("a_max_mps2", self.a_max_mps2, 0.0, 10.0, "m/s^2", lo_open=True)
        check_value("b_max_mps2", self.b_max_mps2, 0.0, 10.0, "m/s^2", lo_open=True)
        check_value("j_max_mps3", self.j_max_mps3, 0.0, 50.0, "m/s^3", lo_open=True)
        check_value("min_cruise_frac", self.min_cruise_frac, 0.0, 1.0, "", lo_open=True)

    @property
    def v_min_mps(self) -> float:
        """Minimum cruise speed ``min_cruise_frac * v_limit`` [m/s] (paper: 70 %)."""
        return self.min_cruise_frac * self.v_limit_mps


# ----------------------------------------------------------------------------------- the plan
@dataclass(frozen=True)
class SpeedPlan:
    """A planned approach to the stop bar (times relative to ``t_start_s``).

    Attributes
    ----------
    profile_type : one of :data:`PROFILE_TYPES`
    params : ProfileParams (numbers)
    t_start_s : absolute time of the plan's ``t = 0`` [s]
    t_arr_s : end of the plan (arrival at the stop bar, or end of waiting for ``stop``) [s]
    t_fine_s, v_fine_mps : profile sampled every 0.1 s on ``[0, t_arr]`` (last sample at
        ``t_arr``) [s], [m/s]
    t_1s_s, v_1s_mps : the same every 1 s [s], [m/s]
    distance_m : closed-form distance over ``[0, t_arr]`` [m]
    distance_error_m : ``distance_m - d_stop`` [m]
    max_accel_mps2, max_decel_mps2, max_jerk_mps3 : closed-form peaks [m/s^2], [m/s^2], [m/s^3]
    fuel_j, exit_fuel_j : :func:`segment_fuel_j` and :func:`exit_energy_fuel_j`, exact positive
        parts [J]
    limits_ok : all driving limits and the distance closure hold (to 1e-6)
    solver_status : IPOPT termination condition, or ``"closed_form"``
    solve_time_s : wall time of the IPOPT call (0 for closed forms) [s]
    message : why this profile was chosen (and any fallback)
    """

    profile_type: str
    params: ProfileParams
    t_start_s: float
    t_arr_s: float
    t_fine_s: np.ndarray = field(repr=False)
    v_fine_mps: np.ndarray = field(repr=False)
    t_1s_s: np.ndarray = field(repr=False)
    v_1s_mps: np.ndarray = field(repr=False)
    distance_m: float
    distance_error_m: float
    max_accel_mps2: float
    max_decel_mps2: float
    max_jerk_mps3: float
    fuel_j: float
    exit_fuel_j: float
    limits_ok: bool
    solver_status: str
    solve_time_s: float
    message: str

    @property
    def cost_j(self) -> float:
        """Stage I objective, ``fuel_j + exit_fuel_j`` [J]."""
        return self.fuel_j + self.exit_fuel_j

    @property
    def v_arrival_mps(self) -> float:
        """Speed at the stop bar [m/s]."""
        return float(self.params.v_cruise_mps)

    def speed_mps(self, t_s):
        """Planned speed [m/s] at times ``t_s`` relative to ``t_start_s`` [s]."""
        return profile_speed(t_s, self.params)

    def timeseries(self, dt_s: float = 1.0) -> pd.DataFrame:
        """The plan on a grid of step ``dt_s`` [s] over ``[0, t_arr]`` (last row at ``t_arr``).

        Columns ``t_s`` (relative), ``t_abs_s``, ``v_mps``, ``a_mps2`` and ``x_m`` (distance
        travelled, closed form).
        """
        check_value("dt_s", dt_s, 0.0, 60.0, "s", lo_open=True)
        t = _time_grid(self.t_arr_s, dt_s)
        return pd.DataFrame({"t_s": t, "t_abs_s": self.t_start_s + t, "v_mps": profile_speed(t, self.params),
                             "a_mps2": profile_accel(t, self.params), "x_m": profile_distance(self.params, t)})


def _time_grid(t_end_s: float, dt_s: float) -> np.ndarray:
    """``0, dt, 2 dt, ... < t_end`` and ``t_end`` itself [s]."""
    t = np.arange(0.0, t_end_s - 1e-9, dt_s)
    return np.append(t, t_end_s)


def make_plan(profile_type: str, params: ProfileParams, d_stop_m: float, lim: DrivingLimits,
               plant: PlantParams, n_samples: int | None, t_start_s: float, status: str, solve_time_s: float,
               message: str, check_distance: bool = True, grade_rad: float = 0.0) -> SpeedPlan:
    """Sample, measure and check a numeric profile (closed forms throughout; ``fuel_j`` on the
    approach's mean grade ``grade_rad`` [rad])."""
    acc = float(peak_accel_mps2(params))
    j1, j2 = peak_jerks_mps3(params)
    jerk = max(abs(float(j1)), abs(float(j2)))
    dist = float(profile_distance(params))
    tol = 1e-6
    v_lo, v_hi = sorted((params.v0_mps, float(params.v_cruise_mps)))
    ok = (acc <= lim.a_max_mps2 + tol and -acc <= lim.b_max_mps2 + tol and jerk <= lim.j_max_mps3 + tol
          and v_lo >= -tol and v_hi <= lim.v_limit_mps + tol and params.t_q_s <= params.t_arr_s + tol)
    if check_distance:
        ok = ok and abs(dist - d_stop_m) <= tol
    t_fine, t_1s = _time_grid(params.t_arr_s, 0.1), _time_grid(params.t_arr_s, 1.0)
    return SpeedPlan(profile_type=profile_type, params=params, t_start_s=t_start_s, t_arr_s=params.t_arr_s,
                     t_fine_s=t_fine, v_fine_mps=profile_speed(t_fine, params),
                     t_1s_s=t_1s, v_1s_mps=profile_speed(t_1s, params),
                     distance_m=dist, distance_error_m=dist - d_stop_m,
                     max_accel_mps2=max(acc, 0.0) + 0.0, max_decel_mps2=max(-acc, 0.0) + 0.0, max_jerk_mps3=jerk,
                     fuel_j=float(segment_fuel_j(params, plant, n_samples, grade_rad=grade_rad)),
                     exit_fuel_j=float(exit_energy_fuel_j(params, plant)),
                     limits_ok=bool(ok), solver_status=status, solve_time_s=solve_time_s, message=message)


def stop_params(v0_mps: float, d_stop_m: float, t_end_s: float | None = None) -> ProfileParams:
    """Eq. (4) parameters of the stop profile: a cosine from ``v0`` to standstill at the stop bar.

    Parameters
    ----------
    v0_mps : float
        Initial speed [m/s], > 0.
    d_stop_m : float
        Distance to the stop bar [m], > 0.
    t_end_s : float, optional
        End of the plan (standing at the bar until then) [s]; default: the arrival time.

    Notes
    -----
    With ``m = n`` and ``v_c = v_p + v_r = 0`` (``v_p = v0/2``) Eq. (4) is the single cosine
    ``V = (v0/2)(1 + cos(m t))`` on ``[0, pi/m]``; its distance ``v0 pi / (2 m)`` closes
    ``d_stop`` for ``m = pi v0 / (2 d_stop)``, so the vehicle stops at the bar at
    ``t_q = 2 d_stop / v0`` with peak deceleration ``pi v0^2 / (4 d_stop)`` and peak jerk
    ``(v0/2) m^2``.
    """
    rate = math.pi * v0_mps / (2.0 * d_stop_m)
    t_q = math.pi / rate
    return ProfileParams(v0_mps, 0.5 * v0_mps, rate, rate, max(t_q, t_end_s or 0.0))




def departure_params(v0_mps: float, v_target_mps: float, a_peak_mps2: float, j_max_mps3: float,
                     t_end_s: float | None = None) -> ProfileParams:
    """Eq. (4) parameters of a departure: a speed-up from ``v0`` to ``v_target`` with a given peak.

    Parameters
    ----------
    v0_mps : float
        Initial speed [m/s], >= 0.
    v_target_mps : float
        Final (cruise) speed [m/s], > ``v0``.
    a_peak_mps2 : float
        Peak acceleration [m/s^2], > 0 (lowered when the speed change is too small for it).
    j_max_mps3 : float
        Jerk limit [m/s^3], > 0.
    t_end_s : float, optional
        End of the plan (cruising at ``v_target`` until then) [s]; default: end of the speed-up.

    Notes
    -----
    The acceleration builds up at the jerk limit on piece 1 and decays on piece 2.  With the
    peak ``A``, ``v_r m = A`` and ``v_r m^2 = A m = j_max`` give ``m = j_max / A`` and
    ``v_r = A^2 / j_max``; the cruise speed ``v_c = v0 + v_r + v_r m / n = v_target`` gives
    ``n = A / (Δv - v_r)`` with ``Δv = v_target - v0``.  The piece-2 jerk peak ``A n`` stays
    within ``j_max`` while ``Δv >= 2 A^2 / j_max``; for a smaller speed change
    ``A = sqrt(Δv j_max / 2)`` (then ``m = n``).  Duration ``pi/(2m) + pi/(2n)``.
    """
    dv = float(v_target_mps) - float(v0_mps)
    if not dv > 0.0:
        raise ProfileInputError(f"v_target_mps = {v_target_mps} m/s must exceed v0_mps = {v0_mps} m/s for a departure")
    check_value("a_peak_mps2", a_peak_mps2, 0.0, 10.0, "m/s^2", lo_open=True)
    check_value("j_max_mps3", j_max_mps3, 0.0, 50.0, "m/s^3", lo_open=True)
    a = min(float(a_peak_mps2), math.sqrt(dv * j_max_mps3 / 2.0))
    m = j_max_mps3 / a
    vr = a * a / j_max_mps3
    n = min(a / (dv - vr), m) if dv > vr else m
    t_q = 0.5 * math.pi / m + 0.5 * math.pi / n
    return ProfileParams(float(v0_mps), float(v0_mps) + vr, m, n, max(t_q, t_end_s or 0.0))


def min_stopping_distance_m(v_mps: float, b_max_mps2: float | None = None,
                            j_max_mps3: float | None = None) -> float:
    """Shortest stop profile (:func:`stop_params`) from ``v`` within the deceleration and jerk limits [m].

    Notes
    -----
    The stop cosine over ``d`` has peak deceleration ``pi v^2 / (4 d)`` and peak jerk
    ``(v/2) (pi v / (2 d))^2``, so ``d >= max(pi v^2 / (4 b_max), (pi v / 2) sqrt(v / (2 j_max)))``.
    """
    b_max_mps2, j_max_mps3 = limits_or_defaults(b_max_mps2=b_max_mps2, j_max_mps3=j_max_mps3)
    v = check_value("v_mps", v_mps, 0.0, 100.0, "m/s")
    b = check_value("b_max_mps2", b_max_mps2, 0.0, 10.0, "m/s^2", lo_open=True)
    j = check_value("j_max_mps3", j_max_mps3, 0.0, 50.0, "m/s^3", lo_open=True)
    return max(math.pi * v * v / (4.0 * b), 0.5 * math.pi * v * math.sqrt(v / (2.0 * j)))
