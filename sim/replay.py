"""Optimizers' solutions replayed on the plant: the glue between :mod:`hevptm.solvers` and the
simulator (:func:`hevptm.sim.simulate.simulate`), which scores every policy.

* :func:`baseline_loads` — the loads of the power-split problem from the baseline run (constant
  set-point A/C, rule split), the input of the DP, MILP, ECMS, convex and NLP splits;
* :func:`repair_and_replay` — a (speed, A/C commands) policy, e.g. the joint NLP's
  (:func:`hevptm.solvers.joint.solve_joint`), with its power split repaired by DP on the plant's
  loads and replayed on the plant.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from hevptm.control.baseline import ConstantSetpointAC, ReplayAC, RuleBasedSplit
from hevptm.formulations.battery import SocWindowError
from hevptm.formulations.scenario import Scenario
from hevptm.formulations.cycles import grade_along, validate_trace
from hevptm.formulations.vehicle import trace_loads
from hevptm.solvers.dp import DPSolution, solve_dp

from .simulate import SimResult, simulate

__all__ = ["baseline_loads", "repair_and_replay"]


def baseline_loads(trace: pd.DataFrame, scenario: Scenario, ac_controller=None, **sim_kw) -> dict:
    """Loads of the power-split problem from the baseline run of ``scenario`` (constant set-point
    A/C unless ``ac_controller`` is given, rule split).

    Returns dict with arrays ``t_s``, ``p_trac_w``, ``p_ac_w`` [W] and the baseline ``result``.
    ``p_trac_w`` is the regen-limited demand the simulator passes to the split controller (the
    logged ``p_trac_w`` after brake blending may differ where the battery limits braking).
    """
    plant = scenario.plant
    ac = ac_controller or ConstantSetpointAC.from_scenario(scenario)
    res = simulate(trace, ac, RuleBasedSplit.from_scenario(scenario), scenario, **sim_kw)
    tr = trace_loads(trace, plant)  # on the trace's grade, as the simulator sees it
    return {"t_s": res.timeseries["t_s"].to_numpy(), "p_trac_w": tr["p_trac_w"],
            "p_ac_w": res.timeseries["p_ac_w"].to_numpy(), "result": res}


def repair_and_replay(v_mps, w_bl_kgps, t_evap_sp_c, scenario: Scenario,
                      dp_kwargs: dict | None = None, road: pd.DataFrame | None = None) -> tuple[SimResult, DPSolution]:
    """Score a (speed, A/C commands) policy on the plant of ``scenario`` (from its ambient and
    initial state) with the power split repaired by DP.

    ``road``: a trace whose road grade the policy drives on (placed by distance,
    :func:`hevptm.formulations.cycles.grade_along`); default flat.

    The A/C commands are replayed on the plant (cabin states and A/C load as the plant computes
    them), the DP is solved on the plant's traction and A/C loads (charge-sustaining within its
    terminal tolerance), and the run is replayed with the DP's closed-loop policy.

    Returns
    -------
    (SimResult of the replay, DPSolution)

    Raises
    ------
    TerminalInfeasibleError, InfeasibleDemandError
        The DP finds no admissible split that holds the SOC window/terminal condition.
    SocWindowError
        The DP's replay leaves the SOC window (names the second, the SOC and the limit): the window
        cannot be held on this task.
    """
    v = np.asarray(v_mps, dtype=float)
    trace = (pd.DataFrame({"t_s": np.arange(v.size, dtype=float), "v_mps": v}) if road is None
             else grade_along(validate_trace(road), v))
    cmds = pd.DataFrame({"w_bl_kgps": np.asarray(w_bl_kgps, float), "t_evap_sp_c": np.asarray(t_evap_sp_c, float)})
    plant = scenario.plant
    ac_only = simulate(trace, ReplayAC(cmds), _HoldCharge(), scenario, soc_window="flag")
    loads = trace_loads(trace, plant)
    p_ac = ac_only.timeseries["p_ac_w"].to_numpy()
    sol = solve_dp(loads["p_trac_w"], p_ac, plant, scenario.initial.soc_pct, **(dp_kwargs or {}))
    ctl = sol.controller()
    res = simulate(trace, ReplayAC(cmds), ctl, scenario, soc_window="flag")
    v = res.summary["soc_window_violation"]
    if v is not None:
        b = plant.battery
        raise SocWindowError(v["step"], v["t_s"], v["soc_pct"], v["limit"], v["limit_pct"], context=(
            f"the SOC window [{b.soc_min_pct:g}, {b.soc_max_pct:g}] % cannot be held on this task "
            f"({len(ctl.infeasible_steps)} s without an admissible control in the DP's replay)"))
    return res, sol


class _HoldCharge:
    """Engine covers the positive demand (any admissible split; only the A/C loads are wanted)."""

    name = "hold"

    def reset(self, plant, soc_pct):
        pass

    def act(self, k, obs):
        return max(obs["p_trac_w"], 0.0) + obs["p_ac_w"]
