"""Control-oriented A/C and cabin model: four thermal states, paper Eqs. (1)–(2).

States: cabin air ``T_cab``, interior mass ``T_int`` (seats, panels), body shell ``T_shell``, and
evaporator wall ``T_evap`` [°C].  Inputs: blower flow ``W_bl`` [kg/s] and evaporator wall
set-point ``T_evap^sp`` [°C].  Disturbances: ambient temperature ``T_amb`` [°C] and solar load
``Q_sol`` [W].  Every function accepts floats, NumPy arrays or Pyomo expressions.

Model
-----
Blower air is a mix of recirculated cabin air and fresh air, ``T_mix = r T_cab + (1-r) T_amb``,
cooled in the evaporator with effectiveness ``ε(W) = 1 - exp(-UA_e / (W c_p))`` to the supply
temperature ``T_sa = T_mix - ε (T_mix - T_evap)``.  Energy balances (explicit Euler, 1 s)::

    C_cab dT_cab/dt = W c_p (T_sa - T_cab) + UA_ci (T_int - T_cab) + UA_cs (T_shell - T_cab) + Q_occ
    C_int dT_int/dt = UA_ci (T_cab - T_int) + f_s Q_sol
    C_sh  dT_sh/dt  = UA_cs (T_cab - T_sh) + UA_sa (T_amb - T_sh) + (1 - f_s) Q_sol
    T_evap(k+1)     = T_evap(k) + (1 - exp(-dt/τ_e)) (T_evap^sp - T_evap(k))       (Eq. 2)

The evaporator duty is ``Q_e = L W c_p (T_mix - T_sa)`` with a latent factor ``L`` (1/SHR).  The
compressor power at standstill is ``P_comp = Q_e / COP`` with
``COP = κ (T_evap + 273.15) / (T_amb + ΔT_c - T_evap)`` (a fixed fraction κ of the Carnot COP
between evaporator wall and condensing temperature), so ``P_comp = f(W_bl, T_amb, T_evap)``
(and the cabin temperature through the recirculated air).  At speed ``V`` the condenser air flow
raises the A/C efficiency by ``η_AC(V)``, and the drawn power is ``P_comp / η_AC(V)``.  Blower
power follows the fan law, ``P_bl = p0 + k W³``.

Parameters and their sources are in ``data/cabin.yaml``.
"""

from __future__ import annotations

import math

from . import ops
from .params import CabinParams

KELVIN = 273.15
ETA_AC_REF_SPEED_MPS = 25.0  # speed at which eta_AC reaches 1 + eta_ac_gain (paper §IV-B)


def eta_ac(v_mps, p: CabinParams):
    """Speed-dependent A/C efficiency factor ``η_AC(V)`` [-].

    ``η_AC(V) = 1 + g (1 - exp(-V/v0)) / (1 - exp(-25/v0))``: 1 at standstill, ``1 + g`` at
    25 m/s (the paper reports about +30 %), saturating above.

    Parameters
    ----------
    v_mps : float, array or Pyomo expression
        Vehicle speed [m/s].
    """
    norm = 1.0 - math.exp(-ETA_AC_REF_SPEED_MPS / p.eta_ac_v0_mps)
    return 1.0 + p.eta_ac_gain * (1.0 - ops.exp(-v_mps / p.eta_ac_v0_mps)) / norm


def mixed_air_temp_c(t_cab_c, t_amb_c, p: CabinParams):
    """Evaporator inlet temperature ``r T_cab + (1 - r) T_amb`` [°C]."""
    return p.recirc_frac * t_cab_c + (1.0 - p.recirc_frac) * t_amb_c


def evap_effectiveness(w_bl_kgps, p: CabinParams):
    """Evaporator air-side effectiveness ``1 - exp(-UA_e / (W c_p))`` [-]."""
    return 1.0 - ops.exp(-p.ua_evap_wpk / (w_bl_kgps * p.cp_air_jpkgk))


def supply_air_temp_c(w_bl_kgps, t_cab_c, t_amb_c, t_evap_c, p: CabinParams):
    """Supply (evaporator outlet) air temperature [°C]."""
    t_mix = mixed_air_temp_c(t_cab_c, t_amb_c, p)
    return t_mix - evap_effectiveness(w_bl_kgps, p) * (t_mix - t_evap_c)


def evaporator_duty_w(w_bl_kgps, t_cab_c, t_amb_c, t_evap_c, p: CabinParams):
    """Heat removed by the evaporator, sensible times the latent factor [W]."""
    t_mix = mixed_air_temp_c(t_cab_c, t_amb_c, p)
    return p.latent_factor * w_bl_kgps * p.cp_air_jpkgk * evap_effectiveness(w_bl_kgps, p) * (t_mix - t_evap_c)


def cop(t_amb_c, t_evap_c, p: CabinParams):
    """Refrigerant-cycle coefficient of performance [-] (fraction of Carnot)."""
    return p.carnot_frac * (t_evap_c + KELVIN) / (t_amb_c + p.dt_cond_k - t_evap_c)


def compressor_power_w(w_bl_kgps, t_cab_c, t_amb_c, t_evap_c, p: CabinParams):
    """Compressor power at standstill, ``Q_e / COP`` [W] (divide by :func:`eta_ac` at speed)."""
    return evaporator_duty_w(w_bl_kgps, t_cab_c, t_amb_c, t_evap_c, p) / cop(t_amb_c, t_evap_c, p)


def blower_power_w(w_bl_kgps, p: CabinParams):
    """Blower power ``p0 + k W³`` [W]."""
    return p.bl_p0_w + p.bl_k_w_per_kgps3 * w_bl_kgps * w_bl_kgps * w_bl_kgps


def ac_power_w(w_bl_kgps, t_cab_c, t_amb_c, t_evap_c, v_mps, p: CabinParams):
    """Electrical A/C load ``P_A/C = P_comp / η_AC(V) + P_bl`` [W]."""
    return ac_power_at_eta_w(w_bl_kgps, t_cab_c, t_amb_c, t_evap_c, eta_ac(v_mps, p), p)


def ac_power_at_eta_w(w_bl_kgps, t_cab_c, t_amb_c, t_evap_c, eta, p: CabinParams):
    """Electrical A/C load for a given A/C efficiency factor ``η`` [-]: ``P_comp / η + P_bl`` [W]."""
    return compressor_power_w(w_bl_kgps, t_cab_c, t_amb_c, t_evap_c, p) / eta + blower_power_w(w_bl_kgps, p)


def evap_step_c(t_evap_c, t_evap_sp_c, p: CabinParams, dt_s: float = 1.0):
    """Evaporator wall temperature after one step, Eq. (2) [°C] (first-order lag, exact in dt)."""
    alpha = 1.0 - math.exp(-dt_s / p.tau_evap_s)
    return t_evap_c + alpha * (t_evap_sp_c - t_evap_c)


def cabin_step(t_cab_c, t_int_c, t_shell_c, t_evap_c, w_bl_kgps, t_amb_c, q_solar_w, p: CabinParams,
               dt_s: float = 1.0):
    """Cabin air, interior and shell temperatures after one step, Eq. (1) [°C].

    Returns
    -------
    (T_cab, T_int, T_shell) at ``k + 1`` [°C].  The evaporator wall follows :func:`evap_step_c`.
    """
    t_sa = supply_air_temp_c(w_bl_kgps, t_cab_c, t_amb_c, t_evap_c, p)
    q_ci = p.ua_cab_int_wpk * (t_int_c - t_cab_c)
    q_cs = p.ua_cab_shell_wpk * (t_shell_c - t_cab_c)
    q_sup = w_bl_kgps * p.cp_air_jpkgk * (t_sa - t_cab_c)
    t_cab_n = t_cab_c + dt_s * (q_sup + q_ci + q_cs + p.q_occupant_w) / p.c_cab_jpk
    t_int_n = t_int_c + dt_s * (-q_ci + p.solar_frac_int * q_solar_w) / p.c_int_jpk
    t_sh_n = t_shell_c + dt_s * (-q_cs + p.ua_shell_amb_wpk * (t_amb_c - t_shell_c)
                                 + (1.0 - p.solar_frac_int) * q_solar_w) / p.c_shell_jpk
    return t_cab_n, t_int_n, t_sh_n
