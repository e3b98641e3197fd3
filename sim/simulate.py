"""Forward simulation of the plant at 1 s: speed trace → controllers → physics → time series.

This is the one scorer of every policy, baseline or optimized: each stage's result is replayed
here and judged by the energy this simulator reports, never by an optimizer's objective.

Per step ``k`` (interval ``[t_k, t_k+1)``):

1. traction demand from the speed trace (:func:`hevptm.formulations.vehicle.trace_traction`);
2. the A/C controller sets ``W_bl, T_evap^sp``; the A/C power follows from the current cabin
   state and the step's mean speed, then the cabin states advance (Eqs. 1–2);
3. the power-split controller sets the engine power (0 = off); the plant keeps ``P_M/G`` within
   the motor and battery limits by moving engine power (engine on) or friction braking (braking)
   (:func:`hevptm.formulations.powertrain.apply_split`, the one definition of the admissible
   split), and raises :class:`InfeasibleDemandError` when no admissible split exists;
4. SOC advances by the plant's battery model (``plant.battery_model``: Eq. (3) or the
   equivalent-circuit pack, :mod:`hevptm.formulations.battery`) and fuel accumulates.

Row ``k`` of the time series holds the states at ``t_k`` and the powers of step ``k``;
``soc_pct`` at row ``k+1`` follows from row ``k`` by the battery model.

Invariants
----------
* Energy is conserved at every step: ``P_wheel + P_driveline_loss = P_eng + P_M/G + P_brake`` with
  friction braking ``P_brake <= 0`` and driveline loss ``>= 0`` (columns ``p_wheel_w``,
  ``p_driveline_loss_w``, ``p_eng_w``, ``p_mg_w``, ``p_brake_w``).
* The SOC window is checked after every step.  ``soc_window="raise"`` (default) stops the run with
  a :class:`~hevptm.formulations.battery.SocWindowError` naming the second, the SOC and the limit;
  ``soc_window="flag"`` finishes the run and marks it infeasible (``summary["feasible"] = False``,
  ``soc_window_violation``), so that no study ranks it.  The summary always reports
  ``soc_min_pct`` and ``soc_max_pct``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from hevptm.formulations import cabin as cab
from hevptm.formulations import powertrain as pt
from hevptm.formulations.battery import SocWindowError, battery_model
from hevptm.formulations.cycles import validate_trace
from hevptm.formulations.params import ParameterError, PlantParams
from hevptm.formulations.scenario import Scenario
from hevptm.formulations.powertrain import InfeasibleDemandError, apply_split, demand_exceeds_message
from hevptm.formulations.vehicle import step_kinematics, trace_traction

__all__ = ["simulate", "summarize", "SimResult", "InfeasibleDemandError", "SocWindowError",
           "split_step", "demand_exceeds_message", "TIMESERIES_COLUMNS", "SOC_WINDOW_MODES"]

TIMESERIES_COLUMNS = [
    "t_s", "v_mps", "p_wheel_w", "p_trac_w", "p_brake_w", "p_eng_w", "p_mg_w", "p_mg_elec_w", "p_bat_w",
    "p_comp_w", "p_bl_w", "p_ac_w", "soc_pct", "fuel_rate_gps", "eng_speed_rpm", "engine_on",
    "t_cab_c", "t_int_c", "t_shell_c", "t_evap_c", "t_evap_sp_c", "w_bl_kgps", "eta_ac", "p_driveline_loss_w",
]
SOC_WINDOW_MODES = ("raise", "flag")


@dataclass
class SimResult:
    """Simulation output: the 1-s time series and its summary."""

    timeseries: pd.DataFrame
    summary: dict = field(default_factory=dict)


def split_step(k: int, t_s: float, p_trac_w: float, p_ac_w: float, p_eng_cmd_w: float, plant: PlantParams):
    """Apply the plant's limits to one power-split command (:func:`hevptm.formulations.powertrain.apply_split`).

    Returns
    -------
    (p_eng_w, p_mg_w, p_brake_extra_w): engine power, electric propulsion power and additional
    friction braking (≤ 0) [W].
    """
    return apply_split(k, t_s, p_trac_w, p_ac_w, p_eng_cmd_w, plant)


def simulate(trace: pd.DataFrame, ac_controller, split_controller, scenario: Scenario, *,
             progress: bool = False, soc_window: str = "raise") -> SimResult:
    """Run a speed trace through the A/C and power-split controllers and the plant.

    Parameters
    ----------
    trace : DataFrame
        Columns ``t_s`` [s] and ``v_mps`` [m/s], uniform 1 s (validated).
    ac_controller, split_controller
        Controller objects (see :mod:`hevptm.control.baseline`).
    scenario : Scenario
        The plant (``scenario.plant``), the ambient (``scenario.ambient``) and the initial SOC and
        cabin states (``scenario.initial``) of the run
        (:func:`hevptm.formulations.scenario.load_scenario`).
    soc_window : {"raise", "flag"}
        What happens when SOC leaves ``[soc_min_pct, soc_max_pct]``: stop with
        :class:`~hevptm.formulations.battery.SocWindowError`, or finish and mark the run infeasible.

    Returns
    -------
    SimResult

    Raises
    ------
    InfeasibleDemandError
        No admissible split meets the demand at some second.
    SocWindowError
        With ``soc_window="raise"``, when SOC leaves the window.
    """
    if not isinstance(scenario, Scenario):
        raise TypeError(f"simulate: scenario must be a Scenario (load_scenario()), got {type(scenario).__name__}")
    if soc_window not in SOC_WINDOW_MODES:
        raise ParameterError(f"soc_window = {soc_window!r}; allowed {list(SOC_WINDOW_MODES)}")
    plant = scenario.plant
    batt = battery_model(plant)
    trace = validate_trace(trace, v_max_mps=plant.vehicle.speed_limit_mps)
    c, bat = plant.cabin, plant.battery
    t_amb, q_sol = scenario.ambient.t_amb_c, scenario.ambient.q_solar_w
    soc = scenario.initial.soc_pct
    x = {k: float(v) for k, v in scenario.initial.cabin.items()}

    t = trace["t_s"].to_numpy()
    v = trace["v_mps"].to_numpy()
    n = len(t)
    v_mean, _ = step_kinematics(v)
    tr = trace_traction(v, plant.vehicle, plant.motor)
    ac_controller.reset(plant, dict(x))
    split_controller.reset(plant, soc)

    cols = {name: np.zeros(n) for name in TIMESERIES_COLUMNS}
    cols["t_s"], cols["v_mps"], cols["p_wheel_w"] = t, v, tr["p_wheel_w"]
    soc_lo, soc_hi, violation = soc, soc, None
    t0, last = time.perf_counter(), 0.0
    for k in range(n):
        obs = dict(x, k=k, t_s=t[k], v_mps=v_mean[k], soc_pct=soc, t_amb_c=t_amb, q_solar_w=q_sol)
        w_bl, t_sp = ac_controller.act(k, obs)
        w_bl = min(max(w_bl, c.w_bl_min_kgps), c.w_bl_max_kgps)
        t_sp = min(max(t_sp, c.t_evap_sp_min_c), c.t_evap_sp_max_c)
        eta = cab.eta_ac(v_mean[k], c)
        p_comp = cab.compressor_power_w(w_bl, x["t_cab_c"], t_amb, x["t_evap_c"], c) / eta
        p_comp = max(p_comp, 0.0)
        p_bl = cab.blower_power_w(w_bl, c)
        p_ac = p_comp + p_bl
        p_trac = tr["p_trac_w"][k]
        obs.update(p_trac_w=p_trac, p_ac_w=p_ac)
        p_eng, p_mg, extra = split_step(k, t[k], p_trac, p_ac, split_controller.act(k, obs), plant)
        for key, val in x.items():
            cols[key][k] = val
        cols["t_evap_sp_c"][k], cols["w_bl_kgps"][k], cols["eta_ac"][k] = t_sp, w_bl, eta
        cols["p_comp_w"][k], cols["p_bl_w"][k], cols["p_ac_w"][k] = p_comp, p_bl, p_ac
        cols["p_trac_w"][k], cols["p_brake_w"][k] = p_trac - extra, tr["p_brake_w"][k] + extra
        cols["p_eng_w"][k], cols["p_mg_w"][k], cols["soc_pct"][k] = p_eng, p_mg, soc
        # advance the states
        t_cab, t_int, t_sh = cab.cabin_step(x["t_cab_c"], x["t_int_c"], x["t_shell_c"], x["t_evap_c"], w_bl,
                                            t_amb, q_sol, c)
        x = {"t_cab_c": t_cab, "t_int_c": t_int, "t_shell_c": t_sh, "t_evap_c": cab.evap_step_c(x["t_evap_c"], t_sp, c)}
        soc = soc + batt.soc_increment_pct(p_mg, p_ac, soc)
        soc_lo, soc_hi = min(soc_lo, soc), max(soc_hi, soc)
        if violation is None and not (bat.soc_min_pct - 1e-9 <= soc <= bat.soc_max_pct + 1e-9):
            name = "soc_min_pct" if soc < bat.soc_min_pct else "soc_max_pct"
            err = SocWindowError(k, float(t[k]), float(soc), name, getattr(bat, name))
            if soc_window == "raise":
                raise err
            violation = {"t_s": float(t[k]), "step": k, "soc_pct": float(soc), "limit": name,
                         "limit_pct": float(getattr(bat, name)), "message": str(err)}
        if progress and time.perf_counter() - last > 2.0:
            last = time.perf_counter()
            print(f"  simulate: {k + 1}/{n} s", flush=True)
    on = cols["p_eng_w"] > 0.0
    cols["p_trac_w"] = cols["p_eng_w"] + cols["p_mg_w"]  # after brake blending: P_trac = P_eng + P_M/G
    cols["engine_on"] = on.astype(int)
    cols["fuel_rate_gps"] = np.where(on, pt.engine_fuel_rate_gps(cols["p_eng_w"], plant.engine), 0.0)
    cols["eng_speed_rpm"] = np.where(on, pt.engine_speed_rpm(cols["p_eng_w"], plant.engine), 0.0)
    cols["p_mg_elec_w"] = pt.motor_electric_power_w(cols["p_mg_w"], plant.motor)
    cols["p_bat_w"] = pt.battery_power_w(cols["p_mg_w"], cols["p_ac_w"])
    cols["p_driveline_loss_w"] = tr["p_trac_w"] + tr["p_brake_w"] - tr["p_wheel_w"]
    ts = pd.DataFrame(cols)[TIMESERIES_COLUMNS]
    summary = summarize(ts, soc_end_pct=soc, plant=plant, t_amb_c=t_amb, q_solar_w=q_sol)
    summary.update(soc_min_pct=float(soc_lo), soc_max_pct=float(soc_hi), soc_window_ok=violation is None,
                   feasible=violation is None, soc_window_violation=violation)
    summary["sim_wall_s"] = time.perf_counter() - t0
    return SimResult(ts, summary)


def summarize(ts: pd.DataFrame, soc_end_pct: float, plant: PlantParams, **extra) -> dict:
    """Summary figures of a simulated time series (units in the key names)."""
    eng, acc = plant.engine, plant.accounting
    bat = battery_model(plant)
    dt = 1.0
    fuel_g = float(ts["fuel_rate_gps"].sum() * dt)
    dist_m = float(np.sum(step_kinematics(ts["v_mps"].to_numpy())[0]) * dt)
    soc0 = float(ts["soc_pct"].iloc[0])
    e_eq = float(pt.equivalent_energy_j(fuel_g, soc0, soc_end_pct, eng, bat, acc))
    fuel_l = fuel_g / 1000.0 / eng.fuel_density_kgpl
    bat_j = float(pt.battery_energy_j(soc0, soc_end_pct, bat))
    # fuel economy with the SOC change charged as fuel (SAE J1711-style correction)
    fuel_eq_l = e_eq / eng.fuel_lhv_jpkg / eng.fuel_density_kgpl
    out = {
        "distance_m": dist_m,
        "duration_s": float(len(ts) * dt),
        "fuel_g": fuel_g,
        "fuel_mj": fuel_g * 1e-3 * eng.fuel_lhv_jpkg / 1e6,
        "fuel_l": fuel_l,
        "soc_start_pct": soc0,
        "soc_end_pct": float(soc_end_pct),
        "battery_energy_mj": bat_j / 1e6,
        "energy_equiv_mj": e_eq / 1e6,
        "fuel_economy_l_per_100km": 100.0 * fuel_eq_l / (dist_m / 1000.0) if dist_m > 0 else float("nan"),
        "fuel_economy_mpg": (dist_m / 1609.344) / (fuel_eq_l / 3.785411784) if fuel_eq_l > 0 else float("inf"),
        "ac_energy_mj": float(ts["p_ac_w"].sum() * dt / 1e6),
        "mean_cabin_c": float(ts["t_cab_c"].mean()),
        "engine_starts": int(np.sum(np.diff(ts["engine_on"].to_numpy()) > 0) + ts["engine_on"].iloc[0]),
        "friction_brake_mj": float(-ts["p_brake_w"].sum() * dt / 1e6),
        "battery": bat.name,
    }
    if bat.name == "eq3":
        # seconds whose A/C load lies outside the range over which Eq. (3) is trusted
        out["eq3_out_of_domain_s"] = int(np.sum(bat.out_of_domain(ts["p_ac_w"].to_numpy())))
    out.update(extra)
    return out
