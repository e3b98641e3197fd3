"""Baseline ("non-CAV") controllers of the paper: constant set-point A/C, rule-based power split.

Both follow the simulator's controller protocol (:mod:`hevptm.sim.simulate`):

* A/C controllers: ``reset(plant, cabin_state)`` and ``act(k, obs) -> (w_bl_kgps, t_evap_sp_c)``.
* Power-split controllers: ``reset(plant, soc_pct)`` and ``act(k, obs) -> p_eng_w`` (0 = engine
  off), where ``obs`` carries ``p_trac_w, p_ac_w, soc_pct, v_mps``.

Each takes its settings explicitly; ``from_scenario(sc)`` takes them from a
:class:`~hevptm.formulations.scenario.Scenario` (the PI's set-point is the comfort band's ``T_sp``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hevptm.formulations.params import ACBaselineParams, PlantParams, RuleSplitParams
from hevptm.formulations.scenario import Scenario
from hevptm.formulations.powertrain import mg_power_bounds_w


def _clip(x: float, lo: float, hi: float) -> float:
    return lo if x < lo else hi if x > hi else x


class ConstantSetpointAC:
    """PI controller that tracks a constant cabin set-point within the actuator limits.

    One PI output ``u ∈ [0, 1]`` drives both actuators in sequence: for ``u ≤ 0.5`` the blower
    stays at its minimum and the evaporator set-point falls from its maximum to its minimum; for
    ``u > 0.5`` the set-point stays at its minimum and the blower rises to its maximum.  During
    cool-down the output saturates at full cooling; the integrator stops while saturated
    (anti-windup).
    """

    name = "constant"

    def __init__(self, params: ACBaselineParams, t_sp_c: float):
        """``params``: the PI gains; ``t_sp_c``: the cabin set-point [°C] (the comfort band's)."""
        self.params, self.t_sp_c = params, float(t_sp_c)
        self._i = 0.0

    @classmethod
    def from_scenario(cls, scenario: Scenario) -> "ConstantSetpointAC":
        """The PI of ``scenario.controllers.ac_baseline`` at the comfort band's set-point ``T_sp``."""
        return cls(scenario.controllers.ac_baseline, scenario.comfort.t_sp_c)

    def reset(self, plant: PlantParams, cabin_state=None) -> None:
        self.cab = plant.cabin
        self._i = 0.0

    def command(self, u: float) -> tuple[float, float]:
        """Actuator commands ``(W_bl [kg/s], T_evap^sp [°C])`` for a PI output ``u ∈ [0, 1]``."""
        c = self.cab
        if u <= 0.5:
            return c.w_bl_min_kgps, c.t_evap_sp_max_c - (c.t_evap_sp_max_c - c.t_evap_sp_min_c) * u / 0.5
        return c.w_bl_min_kgps + (c.w_bl_max_kgps - c.w_bl_min_kgps) * (u - 0.5) / 0.5, c.t_evap_sp_min_c

    def output_for(self, w_bl_kgps: float, t_evap_sp_c: float) -> float:
        """Inverse of :meth:`command`: the PI output ``u`` that yields these actuator commands."""
        c = self.cab
        if w_bl_kgps <= c.w_bl_min_kgps + 1e-9:
            return 0.5 * (c.t_evap_sp_max_c - t_evap_sp_c) / (c.t_evap_sp_max_c - c.t_evap_sp_min_c)
        return 0.5 + 0.5 * (w_bl_kgps - c.w_bl_min_kgps) / (c.w_bl_max_kgps - c.w_bl_min_kgps)

    def take_over(self, w_bl_kgps: float, t_evap_sp_c: float, t_cab_c: float) -> None:
        """Bumpless transfer: set the integrator so the next output repeats these commands."""
        u = self.output_for(w_bl_kgps, t_evap_sp_c)
        self._i = u - self.params.kp_per_k * (t_cab_c - self.t_sp_c)

    def act(self, k: int, obs: dict) -> tuple[float, float]:
        p = self.params
        e = obs["t_cab_c"] - self.t_sp_c
        u_raw = p.kp_per_k * e + self._i
        if 0.0 < u_raw < 1.0 or (u_raw >= 1.0 and e < 0) or (u_raw <= 0.0 and e > 0):
            self._i += p.ki_per_ks * e
        return self.command(_clip(p.kp_per_k * e + self._i, 0.0, 1.0))


@dataclass
class _RuleState:
    engine_on: bool = False
    on_time_s: float = 0.0


class RuleBasedSplit:
    """Rule-based, load-leveling, charge-sustaining power split.

    Rules (thresholds in ``data/controllers.yaml``):

    * the engine starts when the traction demand exceeds ``p_on_w``, the speed exceeds
      ``v_ev_max_mps``, the SOC falls ``soc_on_band_pct`` below its reference while moving (or
      ``soc_idle_on_band_pct`` below it at standstill, up to ``v_standstill_mps``: a long idle with
      the A/C on charges with the engine), or the electric path cannot meet the demand; it stops (after running ``min_on_s``) when braking, or
      when the demand is below ``p_off_w``, the speed below ``v_ev_max_mps`` and the SOC less than
      ``soc_off_band_pct`` below its reference;
    * when on, it delivers the traction demand and the A/C load plus a charging share
      ``k_charge (SOC_ref(v) - SOC)`` (within ``±p_charge_max_w``; negative above the target) —
      load leveling: the battery absorbs the transients, the engine the mean load; the reference
      SOC is lowered at speed by the kinetic energy regenerative braking will return
      (:meth:`soc_reference_pct`), which keeps the cycle charge-sustaining;
    * engine power is kept in ``[p_min_on_w, p_max_w]`` and so that ``P_M/G`` respects the motor and
      battery limits.
    """

    name = "rule"

    def __init__(self, params: RuleSplitParams):
        self.params = params
        self.s = _RuleState()

    @classmethod
    def from_scenario(cls, scenario: Scenario) -> "RuleBasedSplit":
        """The rule of ``scenario.controllers.rule_split``."""
        return cls(scenario.controllers.rule_split)

    def reset(self, plant: PlantParams, soc_pct: float) -> None:
        self.plant = plant
        self.s = _RuleState()

    def soc_reference_pct(self, v_mps: float) -> float:
        """Speed-dependent SOC target [%]: the target less a buffer for the kinetic energy that
        regenerative braking will return, ``f_ke · ½ m v² / E_%`` (as FASTSim's regen buffer)."""
        veh, bat = self.plant.vehicle, self.plant.battery
        return self.params.soc_target_pct - self.params.ke_buffer_frac * 0.5 * veh.mass_eff_kg * v_mps**2 / bat.energy_per_pct_j

    def act(self, k: int, obs: dict) -> float:
        p, eng, s = self.params, self.plant.engine, self.s
        p_trac, soc, v = obs["p_trac_w"], obs["soc_pct"], obs["v_mps"]
        soc_ref = self.soc_reference_pct(v)
        lo, hi = mg_power_bounds_w(obs["p_ac_w"], self.plant.motor, self.plant.battery)
        band = p.soc_on_band_pct if v > p.v_standstill_mps else p.soc_idle_on_band_pct
        must_on = p_trac > hi or soc < soc_ref - band
        if not s.engine_on:
            if must_on or p_trac > p.p_on_w or v > p.v_ev_max_mps:
                s.engine_on, s.on_time_s = True, 0.0
        elif s.on_time_s >= p.min_on_s and not must_on and (
                p_trac < 0.0 or (p_trac < p.p_off_w and v <= p.v_ev_max_mps and soc > soc_ref - p.soc_off_band_pct)):
            s.engine_on = False
        if not s.engine_on:
            return 0.0
        s.on_time_s += 1.0
        charge = _clip(p.k_charge_w_per_pct * (self.soc_reference_pct(v) - soc), -p.p_charge_max_w, p.p_charge_max_w)
        p_eng = max(p_trac, 0.0) + obs["p_ac_w"] + charge
        # P_M/G = P_trac - P_eng must lie in [lo, hi]
        p_eng = _clip(p_eng, p_trac - hi, p_trac - lo)
        return float(np.clip(p_eng, eng.p_min_on_w, eng.p_max_w))


class ScheduleController:
    """Open-loop engine-power schedule for the simulator: ``p_eng_w[k]`` (0 = off), e.g. an
    optimizer's schedule replayed on the plant."""

    name = "schedule"

    def __init__(self, p_eng_w):
        self.p_eng_w = np.asarray(p_eng_w, float)

    @classmethod
    def of(cls, solution, **kwargs) -> "ScheduleController":
        """The schedule of an optimizer's solution, its ``engine_schedule_w(**kwargs)`` [W] (the
        MILP's, the convex formulation's, the power-split NLP's)."""
        return cls(solution.engine_schedule_w(**kwargs))

    def reset(self, plant: PlantParams, soc_pct: float) -> None:
        pass

    def act(self, k: int, obs: dict) -> float:
        return float(self.p_eng_w[k])


class ReplayAC:
    """Open-loop A/C controller that replays logged commands (``w_bl_kgps``, ``t_evap_sp_c``).

    The cabin model does not depend on the powertrain, so replaying a closed-loop A/C run's
    commands on the same speed trace reproduces its cabin states and A/C power exactly; later
    stages (the power split) then see identical loads without re-solving the A/C MPC.
    """

    name = "replay"

    def __init__(self, timeseries):
        self.w = timeseries["w_bl_kgps"].to_numpy(dtype=float)
        self.sp = timeseries["t_evap_sp_c"].to_numpy(dtype=float)

    def reset(self, plant: PlantParams, cabin_state=None) -> None:
        pass

    def act(self, k: int, obs: dict) -> tuple[float, float]:
        if k >= len(self.w):
            raise IndexError(f"ReplayAC: step {k} beyond the {len(self.w)} logged commands")
        return float(self.w[k]), float(self.sp[k])
