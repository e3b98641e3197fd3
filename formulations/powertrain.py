"""Powertrain physics: engine on its optimal operating line, motor/generator, battery SOC (Eq. 3).

Power-flow convention (paper §III): ``P_trac = P_eng + P_M/G``; the battery supplies
``P_bat = P_M/G + P_A/C`` (``P_M/G < 0`` charges).  ``P_M/G`` is the *mechanical* electric
propulsion power; Eq. (3) maps it to the SOC change with the motor, generator and battery losses
identified in the data, so motor efficiency enters only the reported electrical power.
"""

from __future__ import annotations

import numpy as np

from . import ops
from .params import AccountingParams, BatteryParams, EngineParams, MotorParams

RPM_TO_RADPS = 2.0 * np.pi / 60.0


# --------------------------------------------------------------------------------------- engine
def engine_fuel_power_w(p_eng_w, p: EngineParams, on=1.0):
    """Fuel power of the engine on its optimal operating line.

    Parameters
    ----------
    p_eng_w : float, array or Pyomo expression
        Engine output power [W], in ``[p_min_on_w, p_max_w]`` when on.
    p : EngineParams
    on : float, array or Pyomo expression
        Engine mode, 1 on / 0 off (a relaxation may pass values in between).

    Returns
    -------
    Fuel power [W]: ``on · (a0 + a1 P + a2 P²)``.

    Notes
    -----
    The quadratic (Willans-type) line is fitted to FASTSim's efficiency-versus-power curve of the
    2016 Prius (``data/prius.yaml``).  It is convex in ``P``; its perspective
    ``a0 on + a1 P + a2 P²/on`` is the convex hull of the on/off map used by the MIP.
    """
    return on * p.fuel_a0_w + p.fuel_a1 * p_eng_w + p.fuel_a2_per_w * p_eng_w * p_eng_w


def engine_fuel_rate_gps(p_eng_w, p: EngineParams, on=1.0):
    """Fuel mass rate [g/s] on the optimal operating line (see :func:`engine_fuel_power_w`)."""
    return engine_fuel_power_w(p_eng_w, p, on) * (1000.0 / p.fuel_lhv_jpkg)


def engine_speed_rpm(p_eng_w, p: EngineParams):
    """Engine speed on the optimal operating line [rpm].

    Linear from ``speed_idle_rpm`` at zero power to ``speed_max_rpm`` at ``p_max_w`` (a
    representative shape: 4th-gen Prius 2ZR-FXE, 71 kW at 5200 rpm).  Zero when off is applied by
    the caller.
    """
    return p.speed_idle_rpm + (p.speed_max_rpm - p.speed_idle_rpm) * p_eng_w / p.p_max_w


def engine_efficiency(p_eng_w, p: EngineParams):
    """Brake efficiency of the fitted line, ``P / P_fuel`` [-] (numeric inputs, on)."""
    pe = np.asarray(p_eng_w, dtype=float)
    return np.divide(pe, engine_fuel_power_w(pe, p), out=np.zeros_like(pe), where=pe > 0)


# ---------------------------------------------------------------------------------- motor / gen
def motor_efficiency(p_mg_w, p: MotorParams):
    """Motor/generator efficiency [-] at mechanical power ``p_mg_w`` [W] (FASTSim curve, numeric)."""
    frac = np.clip(np.abs(np.asarray(p_mg_w, dtype=float)) / p.p_max_w, 0.0, 1.0)
    return np.interp(frac, p.eff_curve_frac, p.eff_curve_eff)


def motor_electric_power_w(p_mg_w, p: MotorParams):
    """Electrical power of the M/G [W]: ``P/η`` motoring, ``P·η`` generating (numeric)."""
    pm = np.asarray(p_mg_w, dtype=float)
    eta = motor_efficiency(pm, p)
    return np.where(pm >= 0.0, pm / eta, pm * eta)


# ---------------------------------------------------------------------------------------- battery
def soc_increment_pct(p_mg_w, p_ac_w, p: BatteryParams, ac_on=None):
    """SOC change over one 1-s step, the paper's switching model, Eq. (3).

    Parameters
    ----------
    p_mg_w : float, array or Pyomo expression
        Electric propulsion power ``P_M/G`` [W].
    p_ac_w : float, array or Pyomo expression
        A/C power ``P_A/C = P_comp + P_bl`` [W].
    p : BatteryParams
    ac_on : bool/array, optional
        A/C mode.  Default: on where ``p_ac_w > 0`` (numeric inputs); Pyomo expressions use the
        A/C-on branch unless ``ac_on=False`` is given.

    Returns
    -------
    ``SOC(k+1) - SOC(k)`` [%].

    Notes
    -----
    A/C on:  ``ξ1 P + ξ2 P² + ξ3 P P_AC + ξ4 P_AC + ξ5 P_AC² + ξ6``;
    A/C off: ``ξ7 P + ξ8 P² + ξ9``, with ``P = P_M/G`` [W], ``ξ`` from the paper.
    """
    x1, x2, x3, x4, x5, x6, x7, x8, x9 = p.xi
    on_branch = x1 * p_mg_w + x2 * p_mg_w * p_mg_w + x3 * p_mg_w * p_ac_w + x4 * p_ac_w \
        + x5 * p_ac_w * p_ac_w + x6
    off_branch = x7 * p_mg_w + x8 * p_mg_w * p_mg_w + x9
    if not (ops.is_numeric(p_mg_w) and ops.is_numeric(p_ac_w)):
        return off_branch if ac_on is False else on_branch
    if ac_on is None:
        ac_on = np.asarray(p_ac_w) > 0.0
    out = np.where(ac_on, on_branch, off_branch)
    return float(out) if out.ndim == 0 else out


def soc_trajectory_pct(soc0_pct: float, p_mg_w, p_ac_w, p: BatteryParams, ac_on=None) -> np.ndarray:
    """SOC at the start of every step and after the last, by Eq. (3) [%] (length n + 1)."""
    inc = np.atleast_1d(soc_increment_pct(np.asarray(p_mg_w, float), np.asarray(p_ac_w, float), p, ac_on))
    return soc0_pct + np.concatenate([[0.0], np.cumsum(inc)])


def battery_power_w(p_mg_w, p_ac_w):
    """Battery terminal load ``P_bat = P_M/G + P_A/C`` [W] (paper §IV-C)."""
    return p_mg_w + p_ac_w


# ------------------------------------------------------------------------------------- accounting
def fuel_energy_j(fuel_g, p: EngineParams):
    """Fuel energy [J] of a fuel mass [g] at the lower heating value."""
    return np.asarray(fuel_g) * 1e-3 * p.fuel_lhv_jpkg


def battery_energy_j(soc_start_pct, soc_end_pct, p: BatteryParams):
    """Battery energy drawn [J] between two SOC values (positive when SOC fell), 1 % = 1/|ξ7| J."""
    return (np.asarray(soc_start_pct) - np.asarray(soc_end_pct)) * p.energy_per_pct_j


def equivalent_energy_j(fuel_g, soc_start_pct, soc_end_pct, eng: EngineParams, bat: BatteryParams,
                        acc: AccountingParams):
    """Equivalent energy [J]: fuel energy plus the fuel energy that restores a net SOC deficit.

    Notes
    -----
    ``E_eq = m_f LHV + ΔE_bat / (η_eng,ref η_eng→bat)``, with ``ΔE_bat`` from
    :func:`battery_energy_j`; a SOC surplus (``ΔE_bat < 0``) is credited at the same rate, as in
    the paper's accounting of the net SOC change.
    """
    return fuel_energy_j(fuel_g, eng) + battery_energy_j(soc_start_pct, soc_end_pct, bat) / (
        acc.eta_engine_ref * acc.eta_engine_to_battery)


# ------------------------------------------------------------------------------------- limits
def mg_power_bounds_w(p_ac_w, motor: MotorParams, battery: BatteryParams):
    """Admissible electric propulsion power ``P_M/G`` [W] given the A/C load ``P_A/C`` [W].

    ``max(-P_regen,max, -P_chg,max - P_A/C) <= P_M/G <= min(P_mot,max, P_dis,max - P_A/C)``: the
    M/G ratings and the battery power limits on ``P_bat = P_M/G + P_A/C``.

    Returns
    -------
    (lo, hi) : floats or arrays [W]
    """
    p_ac = np.asarray(p_ac_w, dtype=float)
    lo = np.maximum(-motor.p_regen_max_w, -battery.p_chg_max_w - p_ac)
    hi = np.minimum(motor.p_max_w, battery.p_dis_max_w - p_ac)
    if lo.ndim == 0:
        return float(lo), float(hi)
    return lo, hi
