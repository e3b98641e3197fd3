"""Solver-formulation comparison: every stage through every formulation × solver that applies.

``hevptm solvers --stage {speed,ac,split,all} --cycle C --out DIR [--battery {eq3,physical}]
[--time-limit S] [--solvers KEY,...] [--convex-solver NAME]``

One scenario per stage, one row per formulation × solver, **every row scored by the same plant
replay** (:func:`hevptm.sim.simulate.simulate`), never by the optimizer's objective:

speed (Stage I)
    The Eq. (4) fit (:func:`hevptm.formulations.speed_profile.build_speed_fit_model`) for one
    speed-up approach (:data:`SPEED_SCENARIO`; the registry's export scenario), with free ``v_p``
    and with the paper's ``v_p = d/t_arr``, each through IPOPT on both back-ends (CasADi,
    cyipopt).  Replay: the profile at 1 s, then a common exit leg (constant acceleration
    :data:`EXIT_ACCEL_MPS2` to the speed limit, held to :data:`EXIT_LEG_S` s), so every row ends at
    the same speed; baseline A/C and rule-based split.
A/C (Stage II)
    One scheduling (Eq. 5) and one piloting (Eq. 6) problem from the baseline cabin state at
    :data:`AC_START_S` s of the cycle (after the cool-down), with the cycle's speed as preview:
    scheduling and piloting NLP on both IPOPT back-ends, and the piloting QP (its linearization
    about mid-range inputs) through OSQP directly and through cvxpy with OSQP and Clarabel — the
    same matrices (:meth:`hevptm.control.hmpc.PilotingQP.problem`).  The piloting reference is
    ``T_UL - 0.5 K``.  Replay: the open-loop commands over the horizon from that state.
split (Stage III)
    The loads of the baseline run (constant set-point A/C, rule split): the rule, ECMS and
    adaptive ECMS (:mod:`hevptm.solvers.ecms`, tuned by bisection to end charge-sustaining), the
    DP at three SOC grids, the MILP with perspective cuts and with big-M, the LP relaxation
    (:mod:`hevptm.solvers.mip`), the NLP on the power-split block (relaxed engine mode, rounded,
    fixed-mode re-solve; :mod:`hevptm.solvers.split_nlp`) and the convex formulation with the
    engine on/off sequence of the DP and of the rule (:mod:`hevptm.solvers.convex`).  Replay: the
    whole cycle.

Battery (``--battery``)
    Every row runs on the chosen plant: its optimizer sees that battery where it models one, and
    its replay is on that plant.  On the physical pack (:mod:`hevptm.formulations.battery`) the
    rows whose formulation is built on Eq. (3) say so in ``status`` (``not applicable: ...``)
    instead of running: the MILP and its LP relaxation (Eq. 3's tangent cuts) and the convex
    formulation (the pack's SOC-dependent open-circuit voltage and the M/G loss make the
    fixed-mode problem nonconvex).  ECMS uses the pack at the current SOC, the DP its
    state-dependent kernel, the NLP the pack's equation.

Columns (blank where a figure does not apply): ``stage, formulation, solver, status,
objective`` (the optimizer's own objective [MJ]; A/C and speed objectives are their kJ costs /
1000), ``replay_energy_mj`` (the simulator's equivalent energy: fuel plus the SOC change charged
as fuel), ``soc_end_pct``, ``solve_time_s`` (wall time of the solver call; NLP layers are compiled
beforehand, the speed fit's time includes its compilation; for ECMS the bisection),
``iterations`` (IPOPT/OSQP/Clarabel iterations, MILP branch-and-bound nodes — HiGHS's count, the
root node included once solved —, ECMS bisection steps), ``gap`` (MILP: the relative
incumbent/bound gap in HiGHS's definition, :func:`hevptm.solvers.mip.mip_gap`, the same number
its ``mip_rel_gap`` test uses; convex: the relative gap of its replay to the finest DP's), and two
more: ``vs_dp_pct`` (split rows: replay energy relative to the finest DP,
[%]) and ``note``.  A row whose solver fails or stops at a limit says so in ``status`` and the
table is still written — a MILP that stops at its time limit before reaching ``--mip-gap`` reads
``time_limit (S s; gap G, bound B MJ)``, one that reaches the gap ``optimal (gap G <= ...)``,
whatever else HiGHS reported —; ``table.csv`` and ``table.md`` are rewritten after every row, so a stopped
run keeps the finished rows.  ``summary.json`` holds the checks (ECMS vs DP, QP agreement, convex
gap) and the run's configuration; ``solvers.png`` plots objective, replay energy and time per row.
"""

from __future__ import annotations

import argparse
import hashlib
import math
import pickle
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd
import pyomo.environ as pyo

import hevptm.solvers  # noqa: F401  (registers hevptm_ipopt)
from hevptm.formulations import ac_mpc as am
from hevptm.formulations import speed_profile as sp
from hevptm.formulations.cabin import eta_ac
from hevptm.formulations.cycles import load_trace
from hevptm.formulations.params import BATTERY_MODELS, ParameterError, data_path, check_range
from hevptm.formulations.scenario import Scenario, load_scenario
from hevptm.solvers import convex, ecms
from hevptm.control.baseline import ConstantSetpointAC, ReplayAC, RuleBasedSplit, ScheduleController
from hevptm.solvers.dp import solve_dp
from hevptm.control.hmpc import PilotingNLP, PilotingQP, SchedulingNLP
from hevptm.solvers.ipopt_bridge import BACKENDS
from hevptm.solvers.mip import MIPSolveError, solve_mip
from hevptm.sim.replay import baseline_loads
from hevptm.sim.simulate import simulate
from hevptm.solvers.split_nlp import solve_split_nlp

from . import io, plots
from .options import add_battery_argument, add_cycle_argument

__all__ = ["STAGES", "COLUMNS", "SOLVER_KEYS", "add_solvers_arguments", "run_solvers",
           "UnknownStageError", "UnknownSolverError"]

STAGES = ("speed", "ac", "split")
COLUMNS = ["stage", "formulation", "solver", "status", "objective", "replay_energy_mj", "soc_end_pct",
           "solve_time_s", "iterations", "gap", "vs_dp_pct", "note"]
#: Solver keys of the rows (``--solvers`` selects among them); ``numpy`` = rule, ECMS, DP.
SOLVER_KEYS = ("ipopt-casadi", "ipopt-cyipopt", "osqp", "cvxpy-osqp", "cvxpy-clarabel", "highs", "numpy",
               "cvxpy-ecos", "cvxpy-scs")
CONVEX_SOLVERS = ("clarabel", "ecos", "scs")

#: Stage I scenario: one speed-up approach (the export registry's speed_fit scenario).
SPEED_SCENARIO = {"v0_mps": 10.0, "d_stop_m": 300.0, "t_arr_s": 22.0, "profile_type": "speed_up", "v_limit_mps": 20.0}
EXIT_ACCEL_MPS2 = 1.0   # exit leg after the stop bar: constant acceleration to the speed limit [m/s^2]
EXIT_LEG_S = 30         # length of the exit leg [s]
AC_START_S = 200        # A/C scenario: the baseline cabin state at this time of the cycle [s]
PILOT_REF_BELOW_UL_K = 0.5  # piloting reference T_UL - 0.5 K [K]
DP_GRIDS_PCT = (0.2, 0.1, 0.05)  # DP SOC grid spacings [%]; the last is the reference of vs_dp_pct
HEARTBEAT_S = 15.0


class UnknownStageError(ParameterError):
    """``stage`` is not one of the stages (or ``all``)."""


class UnknownSolverError(ParameterError):
    """A solver key is not one of :data:`SOLVER_KEYS`."""


# ----------------------------------------------------------------------------------- options
@dataclass(frozen=True)
class Options:
    """Validated options of a comparison run."""

    stages: tuple[str, ...]
    cycle: str
    time_limit_s: float
    solvers: tuple[str, ...] | None
    convex_solver: str
    mip_gap: float
    progress: bool
    battery: str = "eq3"


def validate_options(stage: str = "all", cycle: str = "udds", time_limit_s: float = 60.0, solvers=None,
                     convex_solver: str = "clarabel", mip_gap: float = 0.005, progress: bool = True,
                     battery: str = "eq3") -> Options:
    """Check every option before anything runs; errors name the field and the allowed values."""
    allowed = STAGES + ("all",)
    if stage not in allowed:
        raise UnknownStageError(f"stage = {stage!r}; allowed: {', '.join(allowed)}")
    if battery not in BATTERY_MODELS:
        raise ParameterError(f"battery = {battery!r}; allowed: {', '.join(BATTERY_MODELS)}")
    if isinstance(time_limit_s, bool) or not isinstance(time_limit_s, (int, float)) or not math.isfinite(time_limit_s) \
            or not 0.0 < time_limit_s <= 1e5:
        raise ParameterError(f"time_limit_s = {time_limit_s!r} s is outside the allowed range (0, 100000] s")
    check_range("mip_gap", mip_gap, 0.0, 0.5, "-")
    if convex_solver.lower() not in CONVEX_SOLVERS:
        raise UnknownSolverError(f"convex_solver = {convex_solver!r}; allowed: {', '.join(CONVEX_SOLVERS)}")
    convex.check_cvxpy_solver(convex_solver, field_name="convex_solver")
    keys = None
    if solvers is not None:
        keys = tuple(s.strip().lower() for s in (solvers.split(",") if isinstance(solvers, str) else solvers) if s.strip())
        unknown = [k for k in keys if k not in SOLVER_KEYS]
        if unknown or not keys:
            raise UnknownSolverError(f"solvers = {solvers!r}: unknown {', '.join(map(repr, unknown)) or '(empty)'}; "
                                     f"allowed: {', '.join(SOLVER_KEYS)}")
        for k in keys:
            if k.startswith("cvxpy-"):
                convex.check_cvxpy_solver(k[len("cvxpy-"):], field_name="solvers")
    return Options(STAGES if stage == "all" else (stage,), str(cycle), float(time_limit_s), keys,
                   convex_solver.lower(), float(mip_gap), bool(progress), battery)


# --------------------------------------------------------------------------------------- rows
@dataclass
class Row:
    """One result row (see the module notes for the columns)."""

    stage: str
    formulation: str
    solver: str
    status: str = ""
    objective: float | None = None
    replay_energy_mj: float | None = None
    soc_end_pct: float | None = None
    solve_time_s: float | None = None
    iterations: int | None = None
    gap: float | None = None
    vs_dp_pct: float | None = None
    note: str = ""
    replay: object = field(default=None, repr=False)   # the SimResult of the replay (not a column)

    def record(self) -> dict:
        return {c: getattr(self, c) for c in COLUMNS}


@dataclass
class Case:
    """A row to run: its labels and the function that fills it (``fill(row)``)."""

    stage: str
    formulation: str
    solver: str
    fill: Callable[[Row], None]


def _replay(row: Row, trace, ac, split, scenario: Scenario):
    # a replay that leaves the SOC window finishes and is flagged in the note (_replay_checks)
    res = simulate(trace, ac, split, scenario, soc_window="flag")
    row.replay_energy_mj = res.summary["energy_equiv_mj"]
    row.soc_end_pct = res.summary["soc_end_pct"]
    row.replay = res
    return res


def _isolated_child() -> None:
    """Entry of the child process of :func:`run_isolated`: payload from stdin, result to a file."""
    target, args, kwargs, result_path = pickle.load(sys.stdin.buffer)
    try:
        out = ("ok", target(*args, **kwargs))
    except BaseException as exc:  # noqa: BLE001 - handed to the parent
        out = ("err", exc)
    try:
        data = pickle.dumps(out)
    except Exception:  # noqa: BLE001 - a result or exception that does not pickle
        data = pickle.dumps(("err", RuntimeError(f"{type(out[1]).__name__}: {out[1]}")))
    Path(result_path).write_bytes(data)  # not a result: the child's reply in the parent's temporary folder


def run_isolated(target: Callable, args: tuple = (), kwargs: dict | None = None, *, label: str, progress: bool,
                 wall_limit_s: float):
    """``target(*args, **kwargs)`` in a fresh Python process, with a heartbeat line every
    :data:`HEARTBEAT_S` s; returns its result or raises its exception.

    Solvers in compiled code (HiGHS) hold the interpreter while they run, so a thread could not
    report progress; the child also lets the parent stop a solve that overruns ``wall_limit_s``
    (:class:`TimeoutError`).  The child is a new interpreter, not a fork (a fork would inherit
    HiGHS's thread pool without its threads) and not ``multiprocessing``'s spawn (which re-runs
    the caller's main script).  ``target`` and its arguments must pickle.
    """
    with tempfile.TemporaryDirectory(prefix="hevptm-isolated-") as tmp:
        result = Path(tmp) / "result.pkl"
        proc = subprocess.Popen([sys.executable, "-c", "from hevptm.studies.solvers import _isolated_child; "
                                 "_isolated_child()"], stdin=subprocess.PIPE)
        t0 = time.perf_counter()
        try:
            proc.stdin.write(pickle.dumps((target, args, kwargs or {}, str(result))))
            proc.stdin.close()
            beat = HEARTBEAT_S
            while True:
                try:
                    proc.wait(timeout=1.0)
                    break
                except subprocess.TimeoutExpired:
                    elapsed = time.perf_counter() - t0
                    if elapsed > wall_limit_s:
                        raise TimeoutError(f"no answer within {wall_limit_s:g} s; the solver process was stopped") \
                            from None
                    if progress and elapsed >= beat:
                        print(f"    ... {label}: still running ({elapsed:.0f} s)", flush=True)
                        beat += HEARTBEAT_S
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
        if not result.exists():
            raise RuntimeError(f"the solver process ended without an answer (exit code {proc.returncode})")
        kind, value = pickle.loads(result.read_bytes())
    if kind == "err":
        raise value
    return value


def _replay_checks(row: Row, res, plant, soc0: float, soc_tol_pct: float = 0.1) -> None:
    """Flag a replay that leaves the SOC window or ends outside the terminal window."""
    bat = plant.battery
    soc = res.timeseries["soc_pct"].to_numpy()
    soc_end = res.summary["soc_end_pct"]
    flags = []
    if soc.min() < bat.soc_min_pct - 1e-9 or max(soc.max(), soc_end) > bat.soc_max_pct + 1e-9:
        flags.append(f"replay leaves the SOC window [{bat.soc_min_pct:g}, {bat.soc_max_pct:g}] % "
                     f"(min {min(soc.min(), soc_end):.2f} %, max {max(soc.max(), soc_end):.2f} %)")
    if abs(soc_end - soc0) > soc_tol_pct + 1e-9:
        flags.append(f"replay ends outside the terminal window {soc0:g} ± {soc_tol_pct:g} %")
    if flags:
        row.note = "; ".join(flags + ([row.note] if row.note else []))


# ------------------------------------------------------------------------------------- speed
def _speed_trace(params: sp.ProfileParams, v_limit: float) -> pd.DataFrame:
    """1-s speed trace of a fitted approach followed by the common exit leg."""
    t_arr = int(math.ceil(params.t_arr_s - 1e-9))
    t = np.arange(t_arr + EXIT_LEG_S + 1, dtype=float)
    v = np.asarray(sp.profile_speed(np.minimum(t, params.t_arr_s), params), float)
    after = t > params.t_arr_s
    v[after] = np.minimum(v_limit, params.v_cruise_mps + EXIT_ACCEL_MPS2 * (t[after] - params.t_arr_s))
    return pd.DataFrame({"t_s": t, "v_mps": v})


def speed_cases(opts: Options, scenario: Scenario) -> list[Case]:
    sc, plant = SPEED_SCENARIO, scenario.plant

    def make(fix_vp: bool, backend: str):
        def fill(row: Row):
            mdl = sp.build_speed_fit_model(plant=plant, fix_vp_to_mean=fix_vp, **sc)
            opt = pyo.SolverFactory("hevptm_ipopt")
            opt.options.update({"tol": 1e-9, "max_iter": 300, "print_level": 0, "backend": backend,
                                "max_wall_time": opts.time_limit_s})
            res = opt.solve(mdl, load_solutions=False)
            row.solve_time_s = float(res.solver.wallclock_time)
            row.iterations = int(res.solver.iterations or 0)
            cond = str(res.solver.termination_condition)
            row.status = "optimal" if cond == "optimal" else ("time_limit" if cond == "maxTimeLimit" else cond)
            if cond != "optimal":
                row.note = str(res.solver.message)
                return
            res.solution_loader.load()
            row.objective = float(pyo.value(mdl.cost)) / 1e3
            m, n = float(pyo.value(mdl.m)), float(pyo.value(mdl.n))
            vp = sp.closing_vp_mps(sc["v0_mps"], sc["d_stop_m"], sc["t_arr_s"], m, n)
            params = sp.ProfileParams(sc["v0_mps"], vp, m, n, sc["t_arr_s"])
            _replay(row, _speed_trace(params, sc["v_limit_mps"]), ConstantSetpointAC.from_scenario(scenario),
                    RuleBasedSplit.from_scenario(scenario), scenario)
            row.note = f"v_p {vp:.3f} m/s, m {m:.4f}, n {n:.4f} rad/s, arrival {float(params.v_cruise_mps):.2f} m/s"
        return fill

    out = []
    for fix_vp, label in ((False, "Eq. (4) fit, free v_p (NLP)"), (True, "Eq. (4) fit, paper v_p = d/t_arr (NLP)")):
        for backend in BACKENDS:
            out.append(Case("speed", label, f"ipopt-{backend}", make(fix_vp, backend)))
    return out


# ---------------------------------------------------------------------------------------- A/C
@dataclass
class ACScenario:
    trace: pd.DataFrame      # the cycle from AC_START_S, t_s from 0
    x0: dict
    soc0_pct: float
    t0_s: int
    scenario: Scenario       # the run's scenario from that state


def ac_scenario(trace: pd.DataFrame, base_ts: pd.DataFrame, scenario: Scenario) -> ACScenario:
    mp = scenario.controllers.ac_mpc
    n = len(trace)
    need = int(round(mp.h_long_s)) + 1
    if n < need:
        raise ParameterError(f"cycle: {n} s is too short for the A/C scenario (needs at least {need} s, the "
                             f"scheduling horizon H_l = {mp.h_long_s:g} s plus one)")
    t0 = min(AC_START_S, n - need)
    seg = trace.iloc[t0:].reset_index(drop=True).copy()
    seg["t_s"] = seg["t_s"] - seg["t_s"].iloc[0]
    x0 = {k: float(base_ts[k].iloc[t0]) for k in ("t_cab_c", "t_int_c", "t_shell_c", "t_evap_c")}
    soc0 = float(base_ts["soc_pct"].iloc[t0])
    return ACScenario(seg, x0, soc0, t0, scenario.updated(soc_pct=soc0, **x0))


def _ac_replay(row: Row, sc: ACScenario, w_bl, t_sp):
    n = len(w_bl)
    cmds = pd.DataFrame({"w_bl_kgps": w_bl, "t_evap_sp_c": t_sp})
    res = _replay(row, sc.trace.iloc[:n].reset_index(drop=True), ReplayAC(cmds),
                  RuleBasedSplit.from_scenario(sc.scenario), sc.scenario)
    s = res.summary
    row.note = (f"{n} s from t = {sc.t0_s} s: A/C {s['ac_energy_mj'] * 1e3:.1f} kJ, mean cabin "
                f"{s['mean_cabin_c']:.2f} °C" + (f"; {row.note}" if row.note else ""))


def ac_cases(opts: Options, scenario: Scenario, trace, base_ts) -> list[Case]:
    cab, mp, comfort = scenario.plant.cabin, scenario.controllers.ac_mpc, scenario.comfort
    sc = ac_scenario(trace, base_ts, scenario)
    t_amb, q_sol = scenario.ambient.t_amb_c, scenario.ambient.q_solar_w
    v_mean = am.eta_preview(sc.trace["v_mps"].to_numpy())
    ipopt_opts = {"max_wall_time": opts.time_limit_s}

    def sched(backend):
        def fill(row: Row):
            layer = SchedulingNLP(cab, mp, comfort, ipopt_opts, backend)
            block = int(round(mp.dt_sched_s))
            eta = am.block_means(eta_ac(v_mean, cab), 0, mp.n_sched, block)
            r = layer.solve(sc.x0, eta, t_amb, q_sol, np.full(mp.n_sched + 1, comfort.t_ul_c))
            _layer_row(row, r, layer.m)
            if r.ok:
                _ac_replay(row, sc, np.repeat(r.plan["w_bl_kgps"], block), np.repeat(r.plan["t_evap_sp_c"], block))
        return fill

    t_ref = np.full(mp.n_pilot + 1, comfort.t_ul_c - PILOT_REF_BELOW_UL_K)
    eta_p = eta_ac(v_mean[:mp.n_pilot], cab)

    def pilot_nlp(backend):
        def fill(row: Row):
            layer = PilotingNLP(cab, mp, ipopt_opts, backend)
            r = layer.solve(sc.x0, eta_p, t_amb, q_sol, t_ref)
            _layer_row(row, r, layer.m)
            if r.ok:
                _ac_replay(row, sc, r.plan["u"][:, 0], r.plan["u"][:, 1])
        return fill

    def pilot_qp(solver):
        def fill(row: Row):
            layer = PilotingQP(cab, mp, solver=solver, time_limit_s=opts.time_limit_s)
            r = layer.solve(sc.x0, eta_p, t_amb, q_sol, t_ref)
            _layer_row(row, r, None)
            if r.ok:
                row.objective = r.plan["objective_kj"] / 1e3
                _ac_replay(row, sc, r.plan["u"][:, 0], r.plan["u"][:, 1])
        return fill

    out = [Case("ac", "scheduling, Eq. (5) (NLP)", f"ipopt-{b}", sched(b)) for b in BACKENDS]
    out += [Case("ac", "piloting, Eq. (6) (NLP)", f"ipopt-{b}", pilot_nlp(b)) for b in BACKENDS]
    out += [Case("ac", "piloting, linearized (QP)", s, pilot_qp(s)) for s in ("osqp", "cvxpy-osqp", "cvxpy-clarabel")]
    return out


def _layer_row(row: Row, r, model) -> None:
    row.solve_time_s = r.solve_s
    row.iterations = r.iterations
    ok_status = {"Solve_Succeeded": "optimal", "solved": "optimal", "optimal": "optimal"}
    row.status = ok_status.get(r.status, "optimal" if r.ok else r.status)
    if "time" in r.status.lower() and not r.ok:
        row.status = f"time_limit ({r.status})"
    if r.ok and model is not None:
        row.objective = float(pyo.value(model.obj)) / 1e3


# -------------------------------------------------------------------------------------- split
NOT_APPLICABLE_MIP = ("not applicable: the MILP relaxes Eq. (3) by tangent cuts; the physical battery's "
                      "SOC-dependent pack is not in its formulation")
NOT_APPLICABLE_CONVEX = ("not applicable: with the physical battery (SOC-dependent open-circuit voltage, M/G "
                         "loss) the fixed-mode problem is not convex")


def mip_row(row: Row, r) -> None:
    """Fill a MILP / LP-relaxation row from a :class:`hevptm.solvers.mip.MIPResult` (not the replay):
    status from the one gap definition (a time limit that is hit before the gap is reached says so
    with its gap and bound), the bound, HiGHS's node count and the correction in the note."""
    relax = bool(r.info.get("relax"))
    row.solve_time_s = r.total_time_s
    row.objective = r.incumbent_j / 1e6
    row.iterations = r.nodes
    row.status = r.outcome()
    times = f"build {r.build_time_s:.1f} s, HiGHS {r.solve_time_s:.1f} s"
    if relax:
        row.note = f"bound {r.incumbent_j / 1e6:.4f} MJ; {times}; replay rounds the engine mode at 0.5"
        return
    row.gap = r.gap
    nodes = ("stopped inside the root node" if r.nodes == 0 else
             f"{r.nodes} branch-and-bound node{'s' if r.nodes != 1 else ''}" if r.nodes is not None else "nodes unknown")
    parts = [f"bound {r.bound_j / 1e6:.4f} MJ", nodes, times]
    c = r.info.get("correction")
    if c:
        if c.get("status") == "ok":
            parts.append(f"exact correction {r.correction_time_s:.2f} s: SOC end of the MILP's own schedule "
                         f"{c['soc_end_exact_before_pct']:.3f} % (model {r.soc_model_pct[-1]:.3f} %) -> "
                         f"{c['soc_end_exact_after_pct']:.3f} %")
        else:
            parts.append(f"exact correction {c.get('status')}")
    row.note = "; ".join(parts)


def split_cases(opts: Options, scenario: Scenario, trace, loads) -> tuple[list[Case], dict]:
    p_trac, p_ac = loads["p_trac_w"], loads["p_ac_w"]
    plant, soc0 = scenario.plant, scenario.initial.soc_pct
    shared: dict = {}

    def replay_split(row: Row, controller):
        return _replay(row, trace, ConstantSetpointAC.from_scenario(scenario), controller, scenario)

    def rule(row: Row):
        s = loads["result"].summary
        row.status, row.solve_time_s = "ok", 0.0
        row.replay_energy_mj, row.soc_end_pct = s["energy_equiv_mj"], s["soc_end_pct"]
        row.replay = loads["result"]
        shared["rule_on"] = loads["result"].timeseries["p_eng_w"].to_numpy() > 0
        row.note = "baseline: load-leveling, charge-sustaining rules (data/controllers.yaml)"

    def ecms_row(k_p):
        def fill(row: Row):
            t0 = time.perf_counter()
            tu = ecms.tune_ecms(p_trac, p_ac, plant, soc0, k_p_per_pct=k_p)
            row.solve_time_s = time.perf_counter() - t0
            row.iterations = tu.iterations
            row.status = "ok" if tu.converged else f"not charge-sustaining (rollout SOC end {tu.soc_end_pct:.3f} %)"
            replay_split(row, tu.controller())
            row.note = f"equivalence factor s{'_0' if k_p else ''} = {tu.s:.6f}" + (f", k_p = {k_p:g} /%" if k_p else "")
        return fill

    def dp(h):
        def fill(row: Row):
            sol = solve_dp(p_trac, p_ac, plant, soc0, soc_step_pct=h, t_s=loads["t_s"])
            row.solve_time_s = sol.solve_time_s
            row.objective = sol.objective_j / 1e6
            row.status = "optimal (on its grid)"
            res = replay_split(row, sol.controller())
            if h == DP_GRIDS_PCT[-1]:
                shared["dp_on"] = res.timeseries["p_eng_w"].to_numpy() > 0
                shared["dp_ref_mj"] = row.replay_energy_mj
            row.note = f"{sol.soc_grid_pct.size} SOC points, {sol.control_grid} controls"
        return fill

    def mip(label, **kw):
        def fill(row: Row):
            if plant.battery_model != "eq3":
                row.status = NOT_APPLICABLE_MIP
                return
            relax = kw.get("relax", False)
            try:
                r = run_isolated(solve_mip, (p_trac, p_ac, plant, soc0),
                                 dict(rel_gap=opts.mip_gap, time_limit_s=opts.time_limit_s, **kw),
                                 label=f"{label} MILP" if not relax else "LP relaxation", progress=opts.progress,
                                 wall_limit_s=2.0 * opts.time_limit_s + 120.0)
            except MIPSolveError as exc:
                row.status = (f"time_limit ({opts.time_limit_s:g} s; no feasible point found)"
                              if "maxTimeLimit" in str(exc) else f"failed: {exc}")
                return
            mip_row(row, r)
            replay_split(row, ScheduleController.of(r))
        return fill

    def nlp_row(row: Row):
        r = solve_split_nlp(p_trac, p_ac, plant, soc0, time_limit_s=opts.time_limit_s)
        row.solve_time_s, row.iterations = r.solve_time_s, r.iterations
        row.objective = r.objective_j / 1e6
        row.status = "optimal (local; modes rounded)"
        replay_split(row, ScheduleController.of(r))
        i = r.info
        row.note = (f"relaxed NLP {r.objective_relaxed_j / 1e6:.4f} MJ ({i['iterations_relaxed']} it., "
                    f"{i['fractional_modes']} fractional modes), rounded at 0.5 and re-solved with the modes fixed "
                    f"({i['iterations_fixed']} it.); build {r.build_time_s:.2f} s")

    def convex_row(source):
        def fill(row: Row):
            if plant.battery_model != "eq3":
                row.status = NOT_APPLICABLE_CONVEX
                return
            on = shared.get(f"{source}_on")
            if on is None:
                row.status = f"skipped: the {source} row did not run"
                return
            r = convex.solve_convex_split(p_trac, p_ac, on, plant, soc0, solver=opts.convex_solver,
                                          time_limit_s=opts.time_limit_s)
            row.solve_time_s, row.iterations = r.solve_time_s, r.iterations
            row.objective = r.objective_j / 1e6
            row.status = "optimal" if r.status == "optimal" else r.status
            replay_split(row, ScheduleController.of(r))
            row.note = (f"{r.info['n_on']} engine-on steps, {r.info['mode_changes']} mode changes; Eq. (3) relaxation "
                        f"slack {r.info['relaxation_slack_pct']:.2e} %")
        return fill

    cvx = f"cvxpy-{opts.convex_solver}"
    cases = [Case("split", "rule-based (load leveling)", "numpy", rule),
             Case("split", "ECMS, constant s (bisection)", "numpy", ecms_row(0.0)),
             Case("split", "adaptive ECMS, SOC feedback (bisection on s_0)", "numpy", ecms_row(ecms.DEFAULT_KP_PER_PCT))]
    cases += [Case("split", f"DP, SOC grid {h:g} %", "numpy", dp(h)) for h in DP_GRIDS_PCT]
    cases += [Case("split", "MILP, perspective cuts", "highs", mip("perspective", fuel="perspective")),
              Case("split", "MILP, big-M", "highs", mip("bigm", fuel="bigm")),
              Case("split", "LP relaxation (perspective)", "highs", mip("relaxed", relax=True, fuel="perspective")),
              Case("split", "NLP on the block, relaxed mode, rounded + fixed-mode re-solve", "ipopt-casadi", nlp_row),
              Case("split", "convex, on/off from DP (SOCP)", cvx, convex_row("dp")),
              Case("split", "convex, on/off from rule (SOCP)", cvx, convex_row("rule"))]
    return cases, shared


# ----------------------------------------------------------------------------------- running
def _failed_status(exc: BaseException) -> str:
    msg = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
    return f"failed: {type(exc).__name__}" + (f": {msg}" if msg else "")


def _fmt(v, spec=".6g"):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return format(v, spec) if isinstance(v, (float, np.floating)) else str(v)


def table_markdown(df: pd.DataFrame, checks: dict) -> str:
    cols = [c for c in COLUMNS]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for rec in df.to_dict("records"):
        cells = []
        for c in cols:
            v = rec[c]
            if c == "gap" and v is not None and not (isinstance(v, float) and math.isnan(v)):
                cells.append(f"{v:.3%}")
            elif c in ("solve_time_s",):
                cells.append(_fmt(v, ".3g"))
            elif c == "iterations":
                cells.append("" if v is None or (isinstance(v, float) and math.isnan(v)) else str(int(v)))
            else:
                cells.append(_fmt(v).replace("|", "\\|"))
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "objective: the optimizer's own objective [MJ] (speed, A/C: the kJ costs / 1000); "
              "replay_energy_mj: equivalent energy of the plant replay (fuel + SOC change charged as fuel); "
              "iterations: IPOPT/OSQP/Clarabel iterations, MILP branch-and-bound nodes (HiGHS's count), ECMS bisection "
              "steps; gap: MILP incumbent-bound gap in HiGHS's definition (the status says whether it reached "
              "--mip-gap), convex: replay gap to the finest DP; vs_dp_pct: replay energy relative to the finest DP [%]; "
              "solve_time_s of a MILP row: model build, HiGHS and the exact correction."]
    if checks:
        lines += ["", "Checks:", ""] + [f"- {k}: {_fmt(v)}" for k, v in checks.items()]
    return "\n".join(lines) + "\n"


def compute_checks(df: pd.DataFrame) -> dict:
    """ECMS vs DP [%], OSQP-direct vs cvxpy QP objectives (relative), convex gap to DP [%]."""
    out = {}
    split = df[df["stage"] == "split"]
    for label, key in (("ECMS, constant s", "ecms_vs_dp_pct"), ("adaptive ECMS", "adaptive_ecms_vs_dp_pct")):
        r = split[split["formulation"].str.startswith(label)]
        if len(r) and pd.notna(r["vs_dp_pct"].iloc[0]):
            out[key] = float(r["vs_dp_pct"].iloc[0])
    qp = df[(df["stage"] == "ac") & df["formulation"].str.contains("QP")].set_index("solver")["objective"]
    if "osqp" in qp and pd.notna(qp["osqp"]):
        for s in ("cvxpy-osqp", "cvxpy-clarabel"):
            if s in qp and pd.notna(qp[s]):
                out[f"qp_objective_rel_diff_osqp_vs_{s}"] = float(abs(qp[s] - qp["osqp"]) / max(abs(qp["osqp"]), 1e-12))
    cv = split[split["formulation"].str.startswith("convex")]
    for rec in cv.to_dict("records"):
        if rec["gap"] is not None and pd.notna(rec["gap"]):
            src = "dp" if "from DP" in rec["formulation"] else "rule"
            out[f"convex_{src}_onoff_gap_to_dp_pct"] = 100.0 * float(rec["gap"])
    return out


def _file_digest(name: str) -> str:
    return hashlib.sha256(Path(data_path(name)).read_bytes()).hexdigest()[:16]


def _config(opts: Options) -> dict:
    try:
        ver = version("hevptm")
    except PackageNotFoundError:
        ver = "unknown"
    files = ("prius.yaml", "cabin.yaml", "scenario.yaml", "controllers.yaml", "ac_mpc.yaml") + \
        (("battery_ecm.yaml",) if opts.battery == "physical" else ())
    return {"stages": list(opts.stages), "cycle": opts.cycle, "battery": opts.battery,
            "time_limit_s": opts.time_limit_s, "solvers": list(opts.solvers) if opts.solvers else "all",
            "convex_solver": opts.convex_solver, "mip_gap": opts.mip_gap, "hevptm_version": ver,
            "data_sha256": {f: _file_digest(f) for f in files}}


def _write_tables(out: Path, rows: list[Row], checks: dict | None = None) -> pd.DataFrame:
    df = pd.DataFrame([r.record() for r in rows], columns=COLUMNS)
    io.write_csv(out / "table.csv", df, float_format="%.10g")
    io.atomic_write_text(out / "table.md", table_markdown(df, checks or {}))
    return df


def run_solvers(stage: str = "all", cycle: str = "udds", out: str | Path = "results/solvers", *,
                time_limit_s: float = 60.0, solvers=None, convex_solver: str = "clarabel", mip_gap: float = 0.005,
                progress: bool = True, battery: str = "eq3") -> dict:
    """Run the comparison; returns the summary (``rows``, ``checks``, ``config``) and writes ``out``.

    ``battery`` (``"eq3"`` or ``"physical"``) is the plant's battery model for every row (module notes).

    Raises
    ------
    UnknownStageError, UnknownSolverError, SolverNotInstalledError, ParameterError
        Before anything runs, for a bad option (each names the field and the allowed values).
    """
    opts = validate_options(stage, cycle, time_limit_s, solvers, convex_solver, mip_gap, progress, battery)
    out = Path(out)
    scenario = load_scenario(opts.battery)
    say = print if opts.progress else (lambda *a, **k: None)
    trace = None
    if "ac" in opts.stages or "split" in opts.stages:
        trace = load_trace(opts.cycle, scenario.plant.vehicle.speed_limit_mps)
    io.write_json(out / "config.json", _config(opts))
    cases: list[Case] = []
    shared: dict = {}
    if "speed" in opts.stages:
        cases += speed_cases(opts, scenario)
    if trace is not None:
        say(f"solvers: cycle {opts.cycle} ({len(trace)} s), {opts.battery} battery, baseline loads ...", flush=True)
        loads = baseline_loads(trace, scenario)
        if "ac" in opts.stages:
            cases += ac_cases(opts, scenario, trace, loads["result"].timeseries)
        if "split" in opts.stages:
            sc, shared = split_cases(opts, scenario, trace, loads)
            cases += sc
    if opts.solvers:
        cases = [c for c in cases if c.solver in opts.solvers]
    rows: list[Row] = []
    t_all = time.perf_counter()
    for i, case in enumerate(cases, 1):
        row = Row(case.stage, case.formulation, case.solver)
        label = f"[{case.stage} {i}/{len(cases)}] {case.formulation} / {case.solver}"
        say(label + " ...", flush=True)
        t0 = time.perf_counter()
        try:
            case.fill(row)
        except Exception as exc:  # noqa: BLE001 - a failing solver is a row, not the end of the run
            row.status = _failed_status(exc)
        if row.stage == "split" and row.replay is not None:
            _replay_checks(row, row.replay, scenario.plant, scenario.initial.soc_pct)
        row.replay = None
        say(f"    {row.status}; objective {_fmt(row.objective)}, replay {_fmt(row.replay_energy_mj)} MJ, "
            f"SOC end {_fmt(row.soc_end_pct, '.4g')} %, {time.perf_counter() - t0:.1f} s", flush=True)
        rows.append(row)
        _write_tables(out, rows)
    ref = shared.get("dp_ref_mj")
    for r in rows:
        if r.stage == "split" and ref and r.replay_energy_mj is not None:
            r.vs_dp_pct = 100.0 * (r.replay_energy_mj / ref - 1.0)
            if r.formulation.startswith("convex"):
                r.gap = r.replay_energy_mj / ref - 1.0
    df = pd.DataFrame([r.record() for r in rows], columns=COLUMNS)
    checks = compute_checks(df)
    df = _write_tables(out, rows, checks)
    plot_table(df, out / "solvers.png", title=f"hevptm solvers, cycle {opts.cycle}, {opts.battery} battery")
    summary = {"config": _config(opts), "wall_time_s": time.perf_counter() - t_all, "checks": checks,
               "rows": df.to_dict("records")}
    io.write_json(out / "summary.json", summary)
    return summary


def plot_table(df: pd.DataFrame, path: Path, title: str = "") -> Path:
    """Per stage: objective and replay energy [MJ] per row, and solve time [s] (log scale)."""
    plt = plots.plt
    stages = [s for s in STAGES if (df["stage"] == s).any()]
    heights = [max(1.5, 0.45 * (df["stage"] == s).sum() + 0.8) for s in stages]
    fig, axes = plt.subplots(len(stages), 2, figsize=(13, sum(heights) + 0.8), squeeze=False,
                             gridspec_kw={"height_ratios": heights})
    for (ax_e, ax_t), s in zip(axes, stages):
        d = df[df["stage"] == s].reset_index(drop=True)
        y = np.arange(len(d))
        labels = [f"{f} / {sv}" for f, sv in zip(d["formulation"], d["solver"])]
        obj = pd.to_numeric(d["objective"], errors="coerce").to_numpy(float)
        rep = pd.to_numeric(d["replay_energy_mj"], errors="coerce").to_numpy(float)
        ax_e.barh(y - 0.2, np.nan_to_num(obj), 0.4, label="objective")
        ax_e.barh(y + 0.2, np.nan_to_num(rep), 0.4, label="replay energy")
        finite = np.concatenate([obj[np.isfinite(obj) & (obj > 0)], rep[np.isfinite(rep) & (rep > 0)]])
        if finite.size and s == "split":
            lo = finite.min()
            ax_e.set_xlim(0.97 * lo, 1.01 * finite.max())
        ax_e.set_yticks(y, labels, fontsize=7)
        ax_e.invert_yaxis()
        ax_e.set_xlabel("MJ")
        ax_e.set_title(f"{s}: objective and replayed equivalent energy", fontsize=9)
        ax_e.legend(fontsize=7, loc="lower right")
        t = pd.to_numeric(d["solve_time_s"], errors="coerce").to_numpy(float)
        ax_t.barh(y, np.where(np.isfinite(t) & (t > 0), t, np.nan), 0.6, color="C2")
        ax_t.set_xscale("log")
        ax_t.set_yticks(y, [str(st)[:28] for st in d["status"]], fontsize=7)
        ax_t.invert_yaxis()
        ax_t.set_xlabel("solve time [s]")
        ax_t.set_title(f"{s}: solve time (status at left)", fontsize=9)
        for a in (ax_e, ax_t):
            a.grid(alpha=0.3, axis="x")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    plots.save_figure(fig, path, dpi=110)
    return Path(path)


# --------------------------------------------------------------------------------------- CLI
def add_solvers_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Options of ``hevptm solvers`` (``--out`` is added by the command line)."""
    parser.add_argument("--stage", choices=STAGES + ("all",), default="all", help="stage to compare (default all)")
    add_cycle_argument(parser)  # of the A/C and power-split scenarios
    parser.add_argument("--time-limit", type=float, default=60.0,
                        help="time limit of every solver call [s] (MILP, IPOPT, OSQP, Clarabel; default 60)")
    parser.add_argument("--solvers", default=None,
                        help=f"comma-separated subset of the solver keys {', '.join(SOLVER_KEYS)} (default all)")
    parser.add_argument("--convex-solver", default="clarabel", help="cvxpy solver of the convex power split: "
                        f"{', '.join(CONVEX_SOLVERS)} (default clarabel; must be installed)")
    parser.add_argument("--mip-gap", type=float, default=0.005, help="MILP relative gap (default 0.005)")
    add_battery_argument(parser)
    parser.add_argument("--quiet", action="store_true", help="no progress output")
    return parser
