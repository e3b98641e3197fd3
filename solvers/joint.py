"""Solving the joint model and its Stage I companion on the blocks; the relaxed engine mode is
repaired by DP on the plant's loads and scored on the plant by
:func:`hevptm.sim.replay.repair_and_replay`.

Data flow (model → optimizer → simulator):

1. :func:`solve_stage1` — Stage I on the longitudinal block alone (Stage I's fuel proxy), the
   speed the sequential chain starts from when the speed is free between given windows;
2. :func:`solve_joint` — the joint NLP (:func:`hevptm.formulations.blocks.joint.build_joint_model`)
   through ``SolverFactory("hevptm_ipopt")``, scaled at the solver interface
   (:mod:`hevptm.solvers.scaling`); returns its speed trace, A/C commands and relaxed split;
3. :func:`hevptm.sim.replay.repair_and_replay` — the A/C commands replayed on the plant give the
   exact loads, the DP on them repairs the engine mode (the relaxed ``u`` is not used), and the
   plant scores the result.  Nothing is scored by an optimizer's objective.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import pyomo.environ as pyo
from pyomo.opt import TerminationCondition

from hevptm.solvers import ipopt_bridge  # noqa: F401  (registers SolverFactory("hevptm_ipopt"))

from hevptm.formulations.blocks import add_horizon, set_scaling
from hevptm.formulations.blocks.joint import JointScenario, build_joint_model
from hevptm.formulations.blocks.longitudinal import DrivingTask, add_longitudinal_block, speed_trace
from hevptm.formulations.params import PlantParams
from hevptm.solvers.scaling import factor, scale_in_place

__all__ = ["JointSolveError", "NlpOutcome", "solve_stage1", "solve_joint", "IPOPT_OPTIONS",
           "CONVEX_MAX_ITER"]

#: IPOPT options of the joint and Stage I solves (chosen: tolerances of a planning problem).
IPOPT_OPTIONS = {"print_level": 0, "max_iter": 3000, "tol": 1e-6, "acceptable_tol": 1e-4}
#: Iterations allowed to the joint model with the convex M/G-loss envelope before the exact loss is
#: solved instead (chosen: where the envelope converges it takes far fewer, 56 on the full UDDS).
CONVEX_MAX_ITER = 400


class JointSolveError(RuntimeError):
    """IPOPT did not solve a joint or Stage I model (the status is in the message; ``status``,
    ``iterations`` and the times ``build_s``, ``solve_s`` [s] are attributes)."""

    def __init__(self, message: str, *, status: str = "", iterations: int = 0, build_s: float = 0.0,
                 solve_s: float = 0.0):
        super().__init__(message)
        self.status, self.iterations, self.build_s, self.solve_s = status or message, iterations, build_s, solve_s


@dataclass
class NlpOutcome:
    """One NLP solve: status, iterations, times [s], objective [J] and the solution's policy."""

    status: str
    termination: str
    iterations: int
    build_s: float
    solve_s: float
    objective_j: float
    policy: dict
    n_vars: int = 0
    n_cons: int = 0
    info: dict = field(default_factory=dict)


def _solve(m, options: dict | None, tee: bool) -> tuple[pyo.SolverResults, float]:
    opts = dict(IPOPT_OPTIONS)
    opts.update(options or {})
    t0 = time.perf_counter()
    res = pyo.SolverFactory("hevptm_ipopt").solve(m, options=opts, tee=tee)
    return res, time.perf_counter() - t0


def _ok(res) -> bool:
    return res.solver.termination_condition in (TerminationCondition.optimal, TerminationCondition.locallyOptimal)


def solve_stage1(task: DrivingTask, plant: PlantParams, *, options: dict | None = None, tee: bool = False) -> NlpOutcome:
    """Stage I on the blocks: the speed between the task's windows that minimizes Stage I's
    traction-fuel proxy (:attr:`stage1_cost_j` of the longitudinal block).

    Returns
    -------
    NlpOutcome whose ``policy`` has ``v_mps`` (a 1-s trace of ``task.duration_s`` samples).

    Raises
    ------
    TaskInfeasibleError
        The task cannot be met (checked before solving).
    JointSolveError
        IPOPT failed (status named).
    """
    t0 = time.perf_counter()
    m = pyo.ConcreteModel(name="stage1_speed")
    horizon = add_horizon(m, task.duration_s, 1.0)
    m.speed = pyo.Block()
    add_longitudinal_block(m.speed, horizon, plant, task)
    m.obj = pyo.Objective(expr=m.speed.stage1_cost_j, doc="Stage I proxy [J]")
    set_scaling(m, m.obj, 1e-3)
    scale_in_place(m)
    build_s = time.perf_counter() - t0
    res, solve_s = _solve(m, options, tee)
    if not _ok(res):
        raise JointSolveError(f"Stage I speed on the blocks: IPOPT returned {res.solver.return_status} "
                              f"({res.solver.termination_condition}) after {res.solver.iterations} iterations")
    return NlpOutcome(str(res.solver.return_status), str(res.solver.termination_condition), int(res.solver.iterations),
                      build_s, solve_s, pyo.value(m.obj) / factor(m, m.obj), {"v_mps": speed_trace(m.speed)},
                      res.problem.number_of_variables, res.problem.number_of_constraints)


def solve_joint(scenario: JointScenario, plant: PlantParams, *, frozen: dict | None = None, warm: dict | None = None,
                options: dict | None = None, tee: bool = False, mg_loss: str = "convex") -> NlpOutcome:
    """Build, scale and solve the joint NLP (relaxed engine mode).

    With the physical battery and ``mg_loss="convex"`` the model with the M/G loss's convex envelope
    is solved first, with at most :data:`CONVEX_MAX_ITER` iterations; if IPOPT does not converge on
    it, the model with the exact loss is solved from the same start, and ``info["mg_loss"]`` says so
    (the failed attempt's time is counted in ``solve_s``).

    Parameters
    ----------
    scenario : JointScenario
    plant : PlantParams
    frozen : dict, optional
        Couplings to freeze (:func:`~hevptm.formulations.blocks.joint.build_joint_model`).
    warm : dict, optional
        Starting point (``v_mps``, ``w_bl_kgps``, ``t_evap_sp_c``), e.g. the sequential solution.
    options : dict, optional
        Extra IPOPT options.
    mg_loss : {"convex", "exact"}
        Physical battery: the M/G loss the model sees (its convex envelope by default, see
        :func:`~hevptm.formulations.blocks.joint.convex_mg_loss`, with the exact loss as the fallback
        above); the repair and replay always use the exact loss.  ``info["mg_loss"]`` names the form
        the returned solution was solved with.

    Returns
    -------
    NlpOutcome with ``objective_j`` (the relaxation's fuel + terminal SOC charge [J]) and
    ``policy``: ``v_mps`` (trace), ``w_bl_kgps``, ``t_evap_sp_c``, ``p_eng_w``, ``u``, ``soc_pct``,
    ``p_ac_w`` (model), ``p_trac_w`` (model).

    Raises
    ------
    JointSolveError
        IPOPT did not converge (status, iterations in the message); nothing is returned.
    """
    if mg_loss == "convex" and plant.battery_model != "eq3":
        opts = dict(options or {})
        opts["max_iter"] = min(int(opts.get("max_iter", IPOPT_OPTIONS["max_iter"])), CONVEX_MAX_ITER)
        try:
            return _solve_joint(scenario, plant, frozen, warm, opts, tee, "convex")
        except JointSolveError as exc:
            out = _solve_joint(scenario, plant, frozen, warm, options, tee, "exact")
            out.build_s += exc.build_s
            out.solve_s += exc.solve_s
            out.info.update(mg_loss=f"exact (the convex envelope did not converge: {exc.status})",
                            convex_attempt_s=exc.build_s + exc.solve_s, convex_attempt_iterations=exc.iterations)
            return out
    return _solve_joint(scenario, plant, frozen, warm, options, tee, mg_loss)


def _solve_joint(scenario, plant, frozen, warm, options, tee, mg_loss) -> NlpOutcome:
    t0 = time.perf_counter()
    m = build_joint_model(scenario, plant, frozen=frozen, warm=warm, mg_loss=mg_loss)
    scale_in_place(m)
    build_s = time.perf_counter() - t0
    res, solve_s = _solve(m, options, tee)
    if not _ok(res):
        status = (f"IPOPT returned {res.solver.return_status} ({res.solver.termination_condition}) after "
                  f"{res.solver.iterations} iterations")
        raise JointSolveError(
            f"joint model{' (frozen: ' + ', '.join(sorted(frozen)) + ')' if frozen else ''}: {status}",
            status=status, iterations=int(res.solver.iterations), build_s=build_s, solve_s=solve_s)
    K, T = list(m.steps), list(m.time)
    fs = factor
    policy = {
        "v_mps": speed_trace(m.speed),
        "w_bl_kgps": np.array([pyo.value(m.cabin.w_bl[k]) for k in K]),
        "t_evap_sp_c": np.array([pyo.value(m.cabin.t_evap_sp[k]) for k in K]),
        "p_eng_w": np.array([pyo.value(m.split.p_eng[k]) / fs(m, m.split.p_eng[k]) for k in K]),
        "u": np.array([pyo.value(m.split.u[k]) for k in K]),
        "soc_pct": np.array([pyo.value(m.split.soc[t]) for t in T]),
        "p_ac_w": np.array([pyo.value(m.cabin.p_ac_w[k]) for k in K]),
        "t_cab_c": np.array([pyo.value(m.cabin.t_cab[t]) for t in T]),
    }
    return NlpOutcome(str(res.solver.return_status), str(res.solver.termination_condition), int(res.solver.iterations),
                      build_s, solve_s, pyo.value(m.obj) / fs(m, m.obj), policy,
                      res.problem.number_of_variables, res.problem.number_of_constraints,
                      info={"setup_s": float(res.solver.setup_time), "ipopt_s": float(res.solver.ipopt_time),
                            "mg_loss": m.mg_loss})
