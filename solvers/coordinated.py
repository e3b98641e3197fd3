"""A coordinated sequential chain: the three stages stay separate problems but exchange prices.

The sequential chain solves speed, then A/C, then power split, each blind to the others' costs.
Here each stage is priced by the power split's Stage III, iterated to a fixed point:

* the DP (:func:`hevptm.solvers.dp.solve_dp`) on the current speed and A/C plans gives the split,
  its engine modes, and the trip's **marginal value of SOC** ``λ`` [J of fuel per %] (minus the
  slope of its value function at the start SOC,
  :meth:`~hevptm.solvers.dp.DPSolution.marginal_soc_value_j_per_pct`);
* **Stage I** (speed) solves for the speed alone, the A/C commands held at Stage II's plan: its
  cost is the fuel of the split with the DP's engine modes plus the SOC it draws charged at ``λ``
  (``fuel + λ (SOC_0 − SOC_N)``; the terminal SOC is left to the DP), so electrical energy is
  charged at the DP's marginal value, and the A/C load follows the speed through η_AC;
* the DP is re-run on the new speed plan (new modes, new ``λ``);
* **Stage II** (A/C) solves for the A/C commands alone on that speed, with the same priced cost,
  the comfort band and the mean-cabin cap of the joint model (comfort matched, not traded);
* the DP is re-run on the new A/C plan; a round ends.

Each stage is the joint model of :func:`~hevptm.formulations.blocks.joint.build_joint_model` with
the other stage's decisions fixed (Stage I: the A/C inputs; Stage II: the speed's traction and
η_AC frozen) and the engine modes fixed at the DP's — a stage owns only its own decisions; the split
variables inside it are the price model of the DP's split, the DP re-decides the split.  The rounds
stop when the plant replay and ``λ`` have both settled (relative changes below
:data:`COORDINATION_REL_TOL` and :data:`PRICE_REL_TOL`) or after :data:`COORDINATION_MAX_ROUNDS`;
the best replay seen (the sequential plan included) is returned.  Every plan is scored by the
caller's plant replay, never by a stage's objective.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import pyomo.environ as pyo

from hevptm.formulations import cabin as cab
from hevptm.formulations.battery import SocWindowError
from hevptm.formulations.blocks import set_scaling
from hevptm.formulations.blocks.joint import JointScenario, build_joint_model
from hevptm.formulations.blocks.powersplit import POWER_SCALE
from hevptm.formulations.params import PlantParams
from hevptm.formulations.powertrain import InfeasibleDemandError
from hevptm.formulations.vehicle import step_kinematics, trace_traction
from hevptm.solvers.dp import TerminalInfeasibleError
from hevptm.solvers.joint import JointSolveError, NlpOutcome, engine_modes_of, solve_joint_model, warm_start_of

__all__ = ["Coordination", "coordinate", "speed_stage", "ac_stage", "hold_ac", "COORDINATION_MAX_ROUNDS",
           "COORDINATION_REL_TOL", "PRICE_REL_TOL"]

#: Rounds (Stage I, DP, Stage II, DP) at most (chosen).
COORDINATION_MAX_ROUNDS = 4
#: Relative change of the replayed energy below which the rounds have converged [-] (chosen: on
#: UDDS 0–100 s the replay settles to within about 1e-3 from round to round, the price to 1e-3).
COORDINATION_REL_TOL = 1e-3
#: Relative change of the DP's marginal value of SOC below which the price has converged [-] (chosen).
PRICE_REL_TOL = 1e-2


def _price(m, value_j_per_pct: float, soc0_pct: float, dt_s: float):
    """Replace the model's objective by the split's fuel plus the SOC drawn charged at the DP's
    marginal value ``value_j_per_pct`` [J/%], and leave the terminal SOC to the DP (its rows off)."""
    m.obj.deactivate()
    last = m.time.last()
    m.obj_priced = pyo.Objective(
        expr=dt_s * sum(m.split.fuel_w[k] for k in m.steps) + float(value_j_per_pct) * (soc0_pct - m.split.soc[last]),
        sense=pyo.minimize, doc="fuel + SOC drawn at the DP's marginal value of SOC [J]")
    set_scaling(m, m.obj_priced, POWER_SCALE)
    m.split.soc_term_lo.deactivate()
    m.split.soc_term_hi.deactivate()
    return m.obj_priced


def hold_ac(m, policy: dict) -> None:
    """Hold the A/C commands of a joint model at ``policy``'s (``w_bl_kgps``, ``t_evap_sp_c``): the
    cabin does not depend on the speed, so its comfort rows (the cabin states' bounds) and the
    mean-cabin cap are the A/C plan's and are left out."""
    w, sp = np.asarray(policy["w_bl_kgps"], float), np.asarray(policy["t_evap_sp_c"], float)
    for i, k in enumerate(m.steps):
        for var, val in ((m.cabin.w_bl[k], w[i]), (m.cabin.t_evap_sp[k], sp[i])):
            var.fix(float(np.clip(val, var.lb, var.ub)))   # a solver tolerance outside its bounds at most
    for t in m.time:
        for var in (m.cabin.t_cab[t], m.cabin.t_evap[t]):
            if not var.fixed:
                var.setlb(None)
                var.setub(None)
    if hasattr(m, "mean_cabin"):
        m.mean_cabin.deactivate()


def speed_stage(sc: JointScenario, plant: PlantParams, policy: dict, replay, value_j_per_pct: float,
                options: dict | None = None, mg_loss: str = "convex") -> NlpOutcome:
    """Stage I at the DP's price: the speed alone, the A/C commands of ``policy`` held (the cabin
    does not depend on the speed, so its comfort rows are Stage II's and are left out here), the
    engine modes of ``replay``'s DP repair fixed, electrical energy charged at ``value_j_per_pct``;
    ``mg_loss`` as in :func:`~hevptm.formulations.blocks.joint.build_joint_model` (the physical M/G
    loss's convex envelope by default: a stage is the price model of the split, the DP repair and
    the replay use the exact loss).

    Raises
    ------
    JointSolveError
        IPOPT did not converge.
    """
    t0 = time.perf_counter()
    m = build_joint_model(sc, plant, warm=warm_start_of(policy, replay), mg_loss=mg_loss,
                          engine_modes=engine_modes_of(replay), name="coordinated_speed")
    hold_ac(m, policy)
    obj = _price(m, value_j_per_pct, sc.soc0_pct, plant.battery.dt_s)
    return solve_joint_model(m, "coordinated Stage I (speed at the DP's SOC price)", objective=obj, options=options,
                             t0=t0)


def ac_stage(sc: JointScenario, plant: PlantParams, policy: dict, replay, value_j_per_pct: float,
             options: dict | None = None, mg_loss: str = "convex") -> NlpOutcome:
    """Stage II at the DP's price: the A/C commands alone on the speed of ``policy`` (its traction
    and η_AC frozen), the comfort band and the mean-cabin cap of ``sc``, the engine modes of
    ``replay``'s DP repair fixed, electrical energy charged at ``value_j_per_pct``.

    Raises
    ------
    JointSolveError
        IPOPT did not converge.
    """
    t0 = time.perf_counter()
    v = np.asarray(policy["v_mps"], float)
    frozen = {"speed_split": trace_traction(v, plant.vehicle, plant.motor, grade_rad=sc.task.steps_grade_rad())["p_trac_w"],
              "speed_ac": cab.eta_ac(step_kinematics(v)[0], plant.cabin)}
    m = build_joint_model(sc, plant, frozen=frozen, warm=warm_start_of(policy, replay), mg_loss=mg_loss,
                          engine_modes=engine_modes_of(replay), name="coordinated_ac")
    obj = _price(m, value_j_per_pct, sc.soc0_pct, plant.battery.dt_s)
    return solve_joint_model(m, "coordinated Stage II (A/C at the DP's SOC price)", objective=obj, options=options,
                             t0=t0)


@dataclass
class Coordination:
    """The coordinated chain's result (:func:`coordinate`).

    ``policy``, ``replay``, ``energy_mj``: the best plan seen (the start if no stage improved on
    it); ``rounds``: one row per stage solve (round, stage, replay energy [MJ], the DP's marginal
    value of SOC [J/%], iterations, time [s], status); ``converged``: the replay and the price
    settled before the round limit; ``solve_s``: the stages' NLP time [s]; ``wall_s``: the whole
    chain with its DP repairs and replays [s].
    """

    policy: dict
    replay: object                      # the plant replay (hevptm.sim.simulate.SimResult)
    energy_mj: float
    rounds: list
    converged: bool
    solve_s: float
    wall_s: float
    stop: str = ""

    @property
    def n_rounds(self) -> int:
        return max((r["round"] for r in self.rounds), default=0)

    @property
    def value_path_j_per_pct(self) -> list:
        return [r["value_j_per_pct"] for r in self.rounds]


def coordinate(sc: JointScenario, plant: PlantParams, policy: dict, replay, value_j_per_pct: float, score,
               *, max_rounds: int = COORDINATION_MAX_ROUNDS, rel_tol: float = COORDINATION_REL_TOL,
               price_tol: float = PRICE_REL_TOL, options: dict | None = None,
               stages: tuple = ("speed", "ac")) -> Coordination:
    """Iterate Stage I and Stage II at the DP's price to a fixed point (module notes).

    Parameters
    ----------
    sc : JointScenario
        The task, comfort band, mean-cabin cap, SOC window and terminal condition.
    plant : PlantParams
    policy : dict
        The start (the sequential chain's plan): ``v_mps``, ``w_bl_kgps``, ``t_evap_sp_c``.
    replay : hevptm.sim.simulate.SimResult
        Its plant replay (DP repair).
    value_j_per_pct : float
        Its DP's marginal value of SOC [J/%].
    score : callable
        ``score(policy) -> (SimResult, energy_mj, admissible, value_j_per_pct)``: the DP on the
        plan's loads and the plant replay; may raise the DP's infeasibility errors.
    stages : tuple
        The stages of a round, ``("speed", "ac")`` (default), or ``("speed",)`` with the A/C plan
        held (the global reference's comparison, :mod:`hevptm.solvers.reference_dp`).

    Returns
    -------
    Coordination
    """
    t_wall = time.perf_counter()
    e0 = float(replay.summary["energy_equiv_mj"])
    best = (policy, replay, e0)
    rows = [{"round": 0, "stage": "sequential", "energy_mj": e0, "value_j_per_pct": float(value_j_per_pct),
             "admissible": True, "iterations": 0, "solve_s": 0.0, "status": "start"}]
    cur, cur_res, cur_val, cur_e = policy, replay, float(value_j_per_pct), e0
    solve_s, converged, stop = 0.0, False, f"{max_rounds} rounds"
    for r in range(1, int(max_rounds) + 1):
        failed, val_start = False, cur_val
        for stage, fn in ((st, {"speed": speed_stage, "ac": ac_stage}[st]) for st in stages):
            try:
                out = fn(sc, plant, cur, cur_res, cur_val, options=options)
            except JointSolveError as exc:
                solve_s += exc.build_s + exc.solve_s
                rows.append({"round": r, "stage": stage, "energy_mj": None, "value_j_per_pct": None,
                             "admissible": False, "iterations": exc.iterations, "solve_s": exc.build_s + exc.solve_s,
                             "status": str(exc)})
                failed = True
                break
            solve_s += out.build_s + out.solve_s
            new = dict(cur, v_mps=out.policy["v_mps"]) if stage == "speed" else dict(
                cur, w_bl_kgps=out.policy["w_bl_kgps"], t_evap_sp_c=out.policy["t_evap_sp_c"])
            try:
                res, e, admissible, val = score(new)
            except (SocWindowError, TerminalInfeasibleError, InfeasibleDemandError) as exc:
                rows.append({"round": r, "stage": stage, "energy_mj": None, "value_j_per_pct": None,
                             "admissible": False, "iterations": out.iterations, "solve_s": out.build_s + out.solve_s,
                             "status": f"repair failed: {exc}"})
                failed = True
                break
            rows.append({"round": r, "stage": stage, "energy_mj": float(e), "value_j_per_pct": float(val),
                         "admissible": bool(admissible), "iterations": out.iterations,
                         "solve_s": out.build_s + out.solve_s, "status": out.status})
            if admissible and e < best[2]:
                best = (new, res, float(e))
            cur, cur_res, cur_val_new = new, res, float(val)
            if stage == stages[-1]:
                d_e = abs(float(e) - cur_e) / cur_e
                d_v = abs(cur_val_new - val_start) / max(abs(val_start), 1e-9)
                cur_e = float(e)
            cur_val = cur_val_new
        if failed:
            stop = f"round {r}: {rows[-1]['status']}"
            break
        if d_e < rel_tol and d_v < price_tol:
            converged, stop = True, f"converged in round {r} (replay change {d_e:.1e}, price change {d_v:.1e})"
            break
    return Coordination(best[0], best[1], best[2], rows, converged, solve_s, time.perf_counter() - t_wall, stop)
