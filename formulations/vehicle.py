"""Longitudinal vehicle physics: road load, wheel power and traction power.

Conventions
-----------
A speed trace ``v[k]`` sampled every ``dt`` seconds defines, for step ``k`` (the interval
``[t_k, t_k+1)``), the mean speed ``(v[k] + v[k+1]) / 2`` and the acceleration
``(v[k+1] - v[k]) / dt``; the last sample holds its speed.  All powers of step ``k`` are
constant over that interval.

``p_trac_w`` is the mechanical power demanded at the power-split device,
``P_trac = P_eng + P_M/G`` (paper §III): wheel power divided by the driveline efficiency when
propelling, multiplied by it when braking.  Braking power beyond what the motor can regenerate
goes to the friction brakes.
"""

from __future__ import annotations

import numpy as np

from . import ops
from .cycles import trace_grade_rad, validate_trace
from .params import MotorParams, PlantParams, VehicleParams


def road_load_force_n(v_mps, a_mps2, p: VehicleParams, grade_rad=0.0):
    """Tractive force needed at the wheels.

    Parameters
    ----------
    v_mps : float, array or Pyomo expression
        Speed [m/s].
    a_mps2 : float, array or Pyomo expression
        Acceleration [m/s^2].
    p : VehicleParams
    grade_rad : float or array
        Road grade [rad] (small-angle: ``sin θ ≈ θ``, ``cos θ ≈ 1``).

    Returns
    -------
    Force [N].

    Notes
    -----
    ``F = m_eff a + ½ ρ C_d A v² + m g C_rr + m g θ`` with ``m_eff = m + n J / r²``.
    """
    aero = 0.5 * p.air_density_kgpm3 * p.drag_coef * p.frontal_area_m2 * v_mps * v_mps
    return p.mass_eff_kg * a_mps2 + aero + p.mass_kg * p.gravity_mps2 * (p.rr_coef + grade_rad)


def wheel_power_w(v_mps, a_mps2, p: VehicleParams, grade_rad=0.0):
    """Power at the wheels, ``F(v, a) v`` [W] (negative when the vehicle must brake)."""
    return road_load_force_n(v_mps, a_mps2, p, grade_rad) * v_mps


def step_kinematics(v_mps: np.ndarray, dt_s: float = 1.0):
    """Mean speed [m/s] and acceleration [m/s²] of each step of a speed trace (see module notes)."""
    v = np.asarray(v_mps, dtype=float)
    v_next = np.append(v[1:], v[-1])
    return 0.5 * (v + v_next), (v_next - v) / dt_s


def traction_power_w(p_wheel_w, p: VehicleParams, smooth_w: float | None = None):
    """Mechanical power demanded at the power-split device from the wheel power.

    ``P_trac = P_wheel / η_t`` when propelling, ``P_wheel · η_t`` when braking.

    Parameters
    ----------
    p_wheel_w : float, array or Pyomo expression
        Wheel power [W].
    smooth_w : float, optional
        For Pyomo models: width [W] of the smooth switch between the two branches
        (:func:`hevptm.formulations.ops.smooth_pos`).  Required for Pyomo expressions.
    """
    eta = p.trans_eff
    if ops.is_numeric(p_wheel_w) and smooth_w is None:
        pw = np.asarray(p_wheel_w, dtype=float)
        out = np.where(pw >= 0.0, pw / eta, pw * eta)
        return float(out) if out.ndim == 0 else out
    if smooth_w is None:
        raise ValueError("traction_power_w: smooth_w [W] is required for Pyomo expressions")
    pos = ops.smooth_pos(p_wheel_w, smooth_w)
    return pos / eta + (p_wheel_w - pos) * eta


def split_braking(p_trac_w: np.ndarray, motor: MotorParams):
    """Split a traction demand into the part the powertrain handles and the friction-brake part.

    Returns
    -------
    p_trac_pt_w : array
        Demand seen by engine + M/G [W]: ``max(P_trac, -P_regen_max)``.
    p_brake_w : array
        Friction-brake power [W], ``<= 0``.
    """
    p = np.asarray(p_trac_w, dtype=float)
    p_pt = np.maximum(p, -motor.p_regen_max_w)
    return p_pt, p - p_pt


def trace_traction(v_mps: np.ndarray, p: VehicleParams, motor: MotorParams, dt_s: float = 1.0,
                   grade_rad=0.0):
    """Traction power of every step of a speed trace.

    Returns
    -------
    dict with arrays ``p_wheel_w``, ``p_trac_w`` (powertrain side, regen-limited) and
    ``p_brake_w`` (friction brakes, ≤ 0), all [W].
    """
    v_mean, acc = step_kinematics(v_mps, dt_s)
    p_wheel = wheel_power_w(v_mean, acc, p, grade_rad)
    p_trac, p_brake = split_braking(traction_power_w(p_wheel, p), motor)
    return {"p_wheel_w": p_wheel, "p_trac_w": p_trac, "p_brake_w": p_brake}


def trace_loads(trace, plant: PlantParams) -> dict:
    """:func:`trace_traction` of a trace (``t_s``, ``v_mps`` and optionally ``grade_pct`` or ``z_m``,
    validated as the simulator validates it) on ``plant``, on the trace's road grade
    (:func:`hevptm.formulations.cycles.trace_grade_rad`): the traction loads the simulator sees,
    the input of the DP, the MILP and the other splits.  A flat trace gives ``trace_traction(v)``
    exactly."""
    tr = validate_trace(trace, v_max_mps=plant.vehicle.speed_limit_mps)
    return trace_traction(tr["v_mps"].to_numpy(dtype=float), plant.vehicle, plant.motor, grade_rad=trace_grade_rad(tr))
