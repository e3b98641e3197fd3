"""Powertrain physics: engine on its optimal operating line, motor/generator, battery SOC (Eq. 3).

Power-flow convention (paper §III): ``P_trac = P_eng + P_M/G``; the battery supplies
``P_bat = P_M/G + P_A/C`` (``P_M/G < 0`` charges).  ``P_M/G`` is the *mechanical* electric
propulsion power; Eq. (3) maps it to the SOC change with the motor, generator and battery losses
identified in the data, so motor efficiency enters only the reported electrical power.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import nnls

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


def engine_fuel_power_perspective_w(p_eng_w, on, p: EngineParams, eps: float = 1e-4):
    """Perspective of the fuel line for a relaxed engine mode ``on ∈ [0, 1]`` [W].

    ``a0 on + a1 P + a2 P² / (on + eps)``: equal to :func:`engine_fuel_power_w` at ``on = 1`` (up
    to ``eps``) and 0 at ``on = P = 0``, and the convex hull of the on/off fuel map in between
    (time-sharing of the engine at its best-efficiency power).  Convex and smooth for ``on >= 0``,
    so an NLP with a relaxed mode sees the tightest convex fuel model (numbers or Pyomo).
    """
    return p.fuel_a0_w * on + p.fuel_a1 * p_eng_w + p.fuel_a2_per_w * p_eng_w * p_eng_w / (on + eps)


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


def fit_engine_fuel_line(p_max_w: float, p_min_w: float, eff_frac, eff_curve, n: int = 300):
    """Fit the fuel line ``a0 + a1 P + a2 P²`` of :func:`engine_fuel_power_w` to an efficiency curve.

    Non-negative least squares on the *relative* error of ``P / eff(P / P_max)`` at ``n`` points
    evenly spaced over ``P`` in ``[p_min_w, p_max_w]`` (each row ``[1, P, P²] / P_fuel(P)``, right-hand
    side 1; the fit of ``data/prius.yaml``, described in ``data/README.md``).

    Parameters
    ----------
    p_max_w, p_min_w : float
        Engine rating and lowest engine-on power [W].
    eff_frac, eff_curve : array
        Efficiency curve [-] over output power as a fraction of ``p_max_w`` [-].

    Returns
    -------
    (a0 [W], a1 [-], a2 [1/W], largest relative error of the fitted fuel power [-])
    """
    p = np.linspace(p_min_w, p_max_w, n)
    p_fuel = p / np.interp(p / p_max_w, eff_frac, eff_curve)
    a = np.column_stack([np.ones_like(p), p, p * p]) / p_fuel[:, None]
    coef, _ = nnls(a, np.ones_like(p))
    fit = coef[0] + coef[1] * p + coef[2] * p * p
    return float(coef[0]), float(coef[1]), float(coef[2]), float(np.max(np.abs(fit / p_fuel - 1.0)))


# ---------------------------------------------------------------------------------- motor / gen
def motor_loss_w(p_mg_w, p: MotorParams):
    """Electrical losses of the motor/generator and inverter at mechanical power ``p_mg_w`` [W].

    Parameters
    ----------
    p_mg_w : float, array or Pyomo expression
        Mechanical electric-propulsion power ``P_M/G`` [W] (> 0 motoring, < 0 generating).
    p : MotorParams

    Returns
    -------
    Loss [W], ``>= 0``: ``c0 s / (s + P_knee) + c1 s + c2 P²`` with the smooth magnitude
    ``s = sqrt(P² + w²) - w``.

    Notes
    -----
    One smooth expression for NumPy and Pyomo.  The coefficients are a fit to FASTSim's efficiency
    curve of the 2016 Prius M/G (``data/prius.yaml``; :func:`fit_motor_loss` reproduces them); the
    loss is the same for motoring and generating at equal ``|P|`` (FASTSim's curve is one curve
    for both directions).
    """
    s = ops.sqrt(p_mg_w * p_mg_w + p.loss_smooth_w**2) - p.loss_smooth_w
    return p.loss_c0_w * s / (s + p.loss_knee_w) + p.loss_c1 * s + p.loss_c2_per_w * p_mg_w * p_mg_w


def motor_electric_power_w(p_mg_w, p: MotorParams):
    """Electrical power of the M/G [W]: ``P_M/G + loss(P_M/G)`` (:func:`motor_loss_w`).

    Positive when the M/G draws from the bus (motoring, or idle losses), negative when it feeds it.
    """
    return p_mg_w + motor_loss_w(p_mg_w, p)


def motor_efficiency(p_mg_w, p: MotorParams):
    """Efficiency [-] of the M/G at mechanical power ``p_mg_w`` [W] implied by :func:`motor_loss_w`
    (``P / P_elec`` motoring, ``P_elec / P`` generating; numeric inputs, 1 at zero power)."""
    pm = np.asarray(p_mg_w, dtype=float)
    pe = motor_electric_power_w(pm, p)
    with np.errstate(divide="ignore", invalid="ignore"):
        eta = np.where(pm > 0.0, pm / pe, np.where(pm < 0.0, pe / np.where(pm == 0, 1.0, pm), 1.0))
    return float(eta) if eta.ndim == 0 else eta


def fit_motor_loss(p: MotorParams, n: int = 400, frac_min: float = 0.005) -> tuple[float, float, float]:
    """Least-squares fit of ``(c0, c1, c2)`` of :func:`motor_loss_w` to the tabulated efficiency curve.

    The target loss at each power is the mean of the motoring loss ``P (1/η - 1)`` and the
    generating loss ``P (1 - η)``; the residual is weighted by ``1/P`` (relative loss), with
    non-negative coefficients, on ``[frac_min, 1]`` of the rating (``knee`` and ``w`` as given).
    """

    pw = np.linspace(frac_min, 1.0, n) * p.p_max_w
    eta = np.interp(pw / p.p_max_w, p.eff_curve_frac, p.eff_curve_eff)
    target = 0.5 * (pw * (1.0 / eta - 1.0) + pw * (1.0 - eta))
    s = np.sqrt(pw**2 + p.loss_smooth_w**2) - p.loss_smooth_w
    a = np.column_stack([s / (s + p.loss_knee_w), s, pw**2])
    coef, _ = nnls(a / pw[:, None], target / pw)
    return float(coef[0]), float(coef[1]), float(coef[2])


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


def battery_energy_j(soc_start_pct, soc_end_pct, p):
    """Battery energy drawn [J] between two SOC values (positive when SOC fell).

    ``p`` is the Eq. (3) :class:`BatteryParams` (1 % = ``1/|ξ7|`` J) or a battery model of
    :mod:`hevptm.formulations.battery` (its own ``energy_drawn_j``, e.g. the OCV integral).
    """
    if hasattr(p, "energy_drawn_j"):
        return p.energy_drawn_j(soc_start_pct, soc_end_pct)
    return (np.asarray(soc_start_pct) - np.asarray(soc_end_pct)) * p.energy_per_pct_j


def fuel_per_battery_energy(acc: AccountingParams) -> float:
    """Fixed factor [J fuel / J battery] charging a net SOC change: ``1 / (η_eng,ref η_eng→bat)``."""
    return 1.0 / (acc.eta_engine_ref * acc.eta_engine_to_battery)


def equivalent_energy_j(fuel_g, soc_start_pct, soc_end_pct, eng: EngineParams, bat,
                        acc: AccountingParams):
    """Equivalent energy [J]: fuel energy plus the fuel energy that restores a net SOC deficit.

    Notes
    -----
    ``E_eq = m_f LHV + ΔE_bat / (η_eng,ref η_eng→bat)``, with ``ΔE_bat`` from
    :func:`battery_energy_j` (``bat``: Eq. (3) parameters or a battery model); a SOC surplus
    (``ΔE_bat < 0``) is credited at the same rate, as in the paper's accounting of the net SOC
    change.  The fixed factor is the figure every table shows; studies also give the trip's own
    marginal value of SOC beside it (:func:`hevptm.formulations.battery.marginal_equivalent_energy_j`).
    """
    return fuel_energy_j(fuel_g, eng) + battery_energy_j(soc_start_pct, soc_end_pct, bat) * fuel_per_battery_energy(acc)


# ------------------------------------------------------------------------------------- limits
class InfeasibleDemandError(ValueError):
    """No admissible engine/battery split meets the demand at some second."""

    def __init__(self, k: int, t_s: float, message: str):
        super().__init__(f"infeasible power demand at t = {t_s:g} s (step {k}): {message}")
        self.k, self.t_s = k, t_s


def mg_power_limits_w(p_ac_w, motor: MotorParams, battery: BatteryParams):
    """The affine limits on ``P_M/G`` [W] given the A/C load ``P_A/C`` [W] (numbers or Pyomo).

    Returns
    -------
    (lower, upper) : two lists of limits; ``P_M/G`` must be ``>=`` every lower and ``<=`` every
    upper one: the M/G generating rating and the battery charge limit on ``P_bat = P_M/G + P_A/C``
    (lower), the M/G motoring rating and the battery discharge limit (upper).  Both battery models
    share these limits on the paper's ``P_bat``, so the admissible split is one set.
    """
    return ([-motor.p_regen_max_w, -battery.p_chg_max_w - p_ac_w],
            [motor.p_max_w, battery.p_dis_max_w - p_ac_w])


def mg_power_bounds_w(p_ac_w, motor: MotorParams, battery: BatteryParams):
    """Admissible electric propulsion power ``P_M/G`` [W] given the A/C load ``P_A/C`` [W].

    ``max(-P_regen,max, -P_chg,max - P_A/C) <= P_M/G <= min(P_mot,max, P_dis,max - P_A/C)``
    (:func:`mg_power_limits_w`).

    Returns
    -------
    (lo, hi) : floats or arrays [W]
    """
    lower, upper = mg_power_limits_w(np.asarray(p_ac_w, dtype=float), motor, battery)
    lo, hi = np.maximum(*lower), np.minimum(*upper)
    if lo.ndim == 0:
        return float(lo), float(hi)
    return lo, hi


def demand_exceeds_message(p_trac_w: float, p_mg_hi_w: float, p_ac_w: float, plant) -> str:
    """Why a traction demand cannot be met: the binding engine, motor and battery limits."""
    return (f"traction {p_trac_w / 1e3:.1f} kW exceeds engine max {plant.engine.p_max_w / 1e3:.1f} kW + "
            f"electric max {p_mg_hi_w / 1e3:.1f} kW (min of motor {plant.motor.p_max_w / 1e3:.1f} kW and battery "
            f"discharge {plant.battery.p_dis_max_w / 1e3:.1f} kW less A/C {p_ac_w / 1e3:.2f} kW)")


def split_limits(p_trac_w, p_ac_w, plant) -> dict:
    """The admissible power split of every step: the one definition that the simulator, the DP,
    the MIP and the Pyomo blocks use.

    Parameters
    ----------
    p_trac_w, p_ac_w : float or array
        Traction demand at the power-split device (regen-limited, :func:`hevptm.formulations.
        vehicle.split_braking`) and A/C load [W].
    plant : PlantParams

    Returns
    -------
    dict of arrays [W] (booleans for ``*_ok``):

    ``mg_lo, mg_hi``
        ``P_M/G`` limits (:func:`mg_power_bounds_w`).
    ``on_lo, on_hi``
        Engine-on range ``L = max(P_eng,min,on, P_trac - mg_hi)``,
        ``U = min(P_eng,max, P_trac - mg_lo)``; ``on_ok = L <= U``.
    ``off_ok``
        Engine off is admissible: ``P_trac <= mg_hi``.
    ``p_pt_off``
        Demand the M/G takes with the engine off, ``max(P_trac, mg_lo)``; the friction brakes take
        ``min(P_trac - mg_lo, 0)`` (``brake_off``).
    """
    eng = plant.engine
    p_trac = np.asarray(p_trac_w, dtype=float)
    lo, hi = mg_power_bounds_w(np.asarray(p_ac_w, dtype=float), plant.motor, plant.battery)
    lo, hi = np.asarray(lo), np.asarray(hi)
    on_lo = np.maximum(eng.p_min_on_w, p_trac - hi)
    on_hi = np.minimum(eng.p_max_w, p_trac - lo)
    return {"mg_lo": lo, "mg_hi": hi, "on_lo": on_lo, "on_hi": on_hi, "on_ok": on_lo <= on_hi,
            "off_ok": p_trac <= hi, "p_pt_off": np.maximum(p_trac, lo), "brake_off": np.minimum(p_trac - lo, 0.0)}


def apply_split(k: int, t_s: float, p_trac_w: float, p_ac_w: float, p_eng_cmd_w: float, plant):
    """The plant's response to one power-split command: the admissible split nearest to it.

    An engine command ``<= 0`` means off.  With the engine on, its power is kept in the engine-on
    range ``[L, U]`` of :func:`split_limits` (so ``P_M/G`` respects the motor and battery limits);
    if that range is empty because even the engine's minimum would overcharge, the engine stops.
    With the engine off, a demand above the electric limit starts the engine at ``L``; a braking
    demand beyond the charging limit goes to the friction brakes.

    Returns
    -------
    (p_eng_w, p_mg_w, p_brake_extra_w): engine power, electric propulsion power and additional
    friction braking (``<= 0``) [W]; ``p_eng + p_mg + p_brake_extra = p_trac``.

    Raises
    ------
    InfeasibleDemandError
        When no admissible split meets the demand (names the second and the binding limit).
    """
    d = split_limits(p_trac_w, p_ac_w, plant)
    lo, hi = float(d["mg_lo"]), float(d["mg_hi"])
    L, U, on_ok, off_ok = float(d["on_lo"]), float(d["on_hi"]), bool(d["on_ok"]), bool(d["off_ok"])
    eng = plant.engine
    on = p_eng_cmd_w > 0.0
    if on and not on_ok and off_ok:
        on = False                     # even the engine's minimum would overcharge: run electric
    if not on and not off_ok:
        on = True                      # the electric path cannot meet the demand alone
    if on:
        if not on_ok:
            if p_trac_w - hi > eng.p_max_w:
                raise InfeasibleDemandError(k, t_s, demand_exceeds_message(p_trac_w, hi, p_ac_w, plant))
            raise InfeasibleDemandError(k, t_s, f"charging power {-(p_trac_w - eng.p_min_on_w) / 1e3:.1f} kW "
                                        f"exceeds the limit {-lo / 1e3:.1f} kW")
        p_eng = min(max(p_eng_cmd_w, L), U)
        return p_eng, p_trac_w - p_eng, 0.0
    return 0.0, float(d["p_pt_off"]), float(d["brake_off"])
