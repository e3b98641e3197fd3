"""Joint co-optimization of speed, A/C and power split against the sequential chain, on one plant.

``hevptm joint --out DIR [--source cycle --cycle udds --start 0 --duration 300]``
``hevptm joint --out DIR --source corridor [--seed 1 --release 600 --lane 0] [--vehicle-run SEQ_DIR]``

Both sides solve the same task: the same distance and time (a drive-cycle window) or the same
green windows, distance and time as Stage I's eco vehicle on the corridor (taken from what
:func:`hevptm.studies.corridor.one_vehicle_traces` records for it), the same comfort band as
Stage II (``T_LL``, ``T_UL(t)`` with the cool-down ramp), the same start SOC and terminal SOC
(within ``--soc-tol``), the same ambient.

Sequential (on the blocks)
    I   speed: the longitudinal block alone, Stage I's traction-fuel proxy
        (:func:`hevptm.solvers.joint.solve_stage1`);
    II  A/C: the two-layer H-MPC in closed loop on that speed (:class:`hevptm.control.hmpc.HMPCController`);
    III power split: DP on the resulting loads, replayed on the plant.
Joint
    speed + A/C + power split in one Pyomo model (:func:`hevptm.formulations.blocks.joint.build_joint_model`)
    with the engine mode relaxed, solved by ``hevptm_ipopt``, its mean cabin temperature after the
    cool-down held at most at the sequential one (comfort is matched, not traded); the mode is
    repaired by DP on the joint's loads and the result replayed on the plant.  The model is
    nonconvex: it is solved from the sequential solution and (with the decomposition) from the
    solution with every coupling frozen, and the better replay is kept (both are reported).
    Then the best of every plan the procedure has — the sequential plan, the coupled NLP's, each
    frozen-coupling solution, the all-frozen one, the coordinated chain's — is refined with the
    engine modes of its DP repair fixed (the exact fuel line and battery, no relaxation;
    :func:`hevptm.solvers.joint.refine_fixed_modes`), the DP re-run on the new loads, while the
    replay improves.  The returned joint plan is the best of all of them by the score of the study
    (as driven on the corridor), so no decomposition and not the sequential chain beats it.
Coordinated
    the three stages as separate problems exchanging prices (:mod:`hevptm.solvers.coordinated`):
    Stage I and II charge the SOC they draw at the DP's marginal value of SOC, with its engine
    modes, the DP re-run after each stage, iterated to a fixed point.

On the corridor the vehicle's two SUMO runs (Stage I's eco run and its twin, with the stop-bar
crossings the task is built from) are the unit the main study saves
(:func:`hevptm.studies.sequential.vehicle_traces`): with ``--vehicle-run SEQ_DIR`` (a run directory
of ``hevptm sequential``, e.g. a demo's ``OUT/sequential``) the saved vehicle is reused when it was
made with the same seed, release time, lane, data and code, and computed and saved there
otherwise; without it both runs are simulated for this study alone.

On the corridor every plan is scored as driven through the traffic of Stage I's run of the vehicle
(:func:`~hevptm.studies.joint_case.drive`; see :mod:`hevptm.studies.joint_case`, which builds the task
both sides solve); the options are :mod:`hevptm.studies.joint_config`'s, the outputs
:mod:`hevptm.studies.joint_report`'s, the study on several corridor vehicles
:mod:`hevptm.studies.joint_fleet`'s.

Every figure is the plant's (both battery models, ``--battery``), never an optimizer's objective.
The gap is decomposed by freezing one coupling at a time (speed↔A/C through η_AC, A/C↔power split
through the battery, speed↔power split through the traction power).

Outputs in ``DIR``: ``summary.json`` (per battery: ``sequential_energy_mj``, ``joint_energy_mj``,
``joint_relaxed_objective_mj``, ``sequential_gap_pct``, SOC start/end, A/C energy and mean cabin
temperature of each, the fair-ranking figures and the decomposition; on the corridor as driven,
with ``planned`` and ``departure`` beside them), ``comparison.md``, ``joint_<battery>.png`` (speed,
A/C power, SOC, engine power of both), ``plan.csv`` (the plans), ``cases/<battery>/<case>/`` (time
series and summaries); on the corridor also ``drive_<battery>.png`` (plan against as-driven speed,
lag behind the plan) and ``driven/`` (each drive's 1-s trace, 0.1-s trajectory with commands and
overrides, and the follower's log).  Nothing is written unless every
case has finished.
"""

from __future__ import annotations

import contextlib
import time
from pathlib import Path

import numpy as np
import pandas as pd

from hevptm.formulations import cabin as cab
from hevptm.formulations.blocks.joint import COUPLINGS
from hevptm.formulations.blocks.longitudinal import check_task
from hevptm.formulations.params import ComfortParams, ParameterError, check_range, terminal_soc_tol_pct
from hevptm.formulations.scenario import Scenario
from hevptm.formulations.vehicle import step_kinematics, trace_traction
from hevptm.control.baseline import RuleBasedSplit
from hevptm.control.hmpc import HMPCController, check_mpc_comfort
from hevptm.sim.replay import repair_and_replay
from hevptm.sim.simulate import SimResult, simulate
from hevptm.solvers.coordinated import coordinate
from hevptm.solvers.joint import refine_fixed_modes, solve_joint, solve_stage1, warm_start_of

from . import engine as engines
from . import rundir
from .joint_case import (DRIVEN_NOTE, PLANNED_NOTE, DrivenPlan, JointCase, check_comfort_reachable, cooldown_end_s,
                         corridor_case, cycle_case, drive, read_windows, say, scenario_for, speed_trace)
from .joint_config import SOURCES, Config, add_joint_arguments
from .joint_report import write_run
from .options import batteries_of, scenario_from_args, vehicle_battery
from .progress import Steps
from .protocol import Summary
from .ranking import marginal_figures, rank_runs
from .sequential import traces_scenario, vehicle_store, vehicle_traces

__all__ = ["Config", "run", "add_joint_arguments", "run_joint", "JointCase", "cycle_case", "corridor_case", "drive",
           "scenario_for", "stage2_ac", "cooldown_end_s", "check_comfort_reachable", "DrivenPlan", "DRIVEN_NOTE", "PLANNED_NOTE"]

COORDINATED_NOTE = ("the stages stay separate problems: the DP on the speed and A/C plans gives the split's engine modes "
                    "and the trip's marginal value of SOC; Stage I (speed, the A/C commands held) and Stage II (A/C, "
                    "the speed held, the same comfort band and mean-cabin cap) charge the SOC they draw at that "
                    "value, the DP is re-run after each; iterated until the replay and the price settle; the best "
                    "replay seen is the chain's plan, scored like every other plan")
JOINT_PLAN_NOTE = ("the returned joint plan is the best, by the plant replay the study scores (as driven on the corridor), "
                   "of every plan the joint procedure produced: the sequential plan, the coupled NLP's, each "
                   "frozen-coupling solution, the all-frozen one, the coordinated chain's and the fixed-mode refinement of the best "
                   "of them")
RELAXATION_NOTE = ("the relaxation (engine mode in [0, 1], perspective fuel model; on the physical battery the M/G loss "
                   "by default its convex envelope, an under-estimate, while the repair and the replay use the exact loss) "
                   "is a nonconvex NLP (cubic road load, bilinear cabin dynamics, the battery model), so its local "
                   "optimum is not a bound on the joint problem")


def _fit(x, n: int) -> np.ndarray:
    """``x`` cut to ``n`` values or extended by holding its last value (commands and limits of a plan
    applied to an as-driven trace of another length)."""
    x = np.asarray(x, dtype=float)
    return x[:n] if x.size >= n else np.append(x, np.full(n - x.size, x[-1]))


def _gap(seq: float, joint: float) -> float:
    return 100.0 * (seq - joint) / seq


def _admissible(fig: dict) -> bool:
    """A replay that meets the task: SOC window held, terminal SOC within its tolerance, comfort band
    held (0.05 K)."""
    return bool(fig["feasible"] and fig["terminal_soc_ok"] and fig["comfort_max_excess_c"] <= 0.05)


def _best_candidate(cands: dict) -> str:
    """The name of the plan with the lowest planned replay energy among the admissible ones (the
    sequential plan, the reference, always counts)."""
    ok = [n for n, (_, _, fig) in cands.items() if n == "sequential" or _admissible(fig)]
    return min(ok, key=lambda n: cands[n][2]["energy_equiv_mj"])


# ------------------------------------------------------------------------------------ helpers
def _run_figures(res: SimResult, t_ul: np.ndarray, comfort: ComfortParams, value_j_per_pct: float, k_cool: int,
                 soc_tol_pct: float) -> dict:
    s, ts = res.summary, res.timeseries
    t_cab = ts["t_cab_c"].to_numpy()
    n = len(t_cab)
    over = np.maximum(t_cab - t_ul[:n], 0.0)
    under = np.maximum(comfort.t_ll_c - t_cab, 0.0)
    out = {k: s[k] for k in ("energy_equiv_mj", "fuel_g", "fuel_mj", "soc_start_pct", "soc_end_pct", "soc_min_pct",
                             "soc_max_pct", "ac_energy_mj", "mean_cabin_c", "distance_m", "duration_s", "feasible",
                             "engine_starts", "friction_brake_mj")}
    out.update(marginal_figures(s, value_j_per_pct))
    out["mean_cabin_after_cooldown_c"] = float(t_cab[k_cool:].mean()) if k_cool < n else float("nan")
    out["terminal_soc_ok"] = bool(abs(s["soc_end_pct"] - s["soc_start_pct"]) <= soc_tol_pct + 1e-6)
    out["comfort_max_excess_c"] = float(max(over.max(), under.max()))
    out["comfort_excess_c_s"] = float(over.sum() + under.sum())
    if "eq3_out_of_domain_s" in s:
        out["eq3_out_of_domain_s"] = s["eq3_out_of_domain_s"]
    return out



def _estimated_steps(a: dict, corridor: bool) -> int:
    """The number of progress lines a run prints (the bar's total): Stage I and II, then per battery the
    DP, the joint solve(s) and the frozen-coupling solves; on the corridor the SUMO drives too."""
    per_battery = (4 if a["no_decomposition"] else 9) + (0 if a["no_coordinated"] else 1)
    if corridor:
        per_battery += (2 if a["no_decomposition"] else 6) + (0 if a["no_coordinated"] else 1)
    return 2 + (4 if corridor else 0) + per_battery * len(batteries_of(a["battery"]))



def stage2_ac(trace: pd.DataFrame, scenario: Scenario):
    """Stage II on a speed trace: the H-MPC in closed loop (the A/C does not depend on the split)."""
    ctrl = HMPCController.from_scenario(trace, scenario)
    res = simulate(trace, ctrl, RuleBasedSplit.from_scenario(scenario), scenario, soc_window="flag")
    log = ctrl.log_frame()
    failed = int((~log["sched_ok"].astype(bool)).sum() + (~log["pilot_ok"].astype(bool)).sum())
    return res.timeseries, failed


# ------------------------------------------------------------------------------------ study
def run_joint(args, out_dir, case: JointCase | None = None, progress: bool = True) -> Summary:
    """Run the study (see the module notes) on the options ``args`` (``Config.from_args``: a namespace
    or a mapping) into the folder ``out_dir`` (a task of the joint fleet writes its vehicle's folder
    so; :func:`run` is the protocol's entry), or on ``case`` instead of the one they describe;
    returns the summary written to ``summary.json``.

    ``progress`` (and not ``--quiet``) shows a bar over the run's phases with a line per phase."""
    return study(Config.from_args(args), out_dir, None, case, progress)


def run(config: Config, rd: rundir.RunDir, engine: engines.Engine) -> Summary:
    """The joint study into ``rd.work`` (the study protocol, :mod:`~hevptm.studies.protocol`)."""
    return study(config, rd.work, engine)


def study(config: Config, out_dir, engine: engines.Engine | None = None, case: JointCase | None = None,
          progress: bool = True) -> Summary:
    """The study of ``config`` written into ``out_dir`` (on ``case`` if given); see :func:`run_joint`."""
    a = dict(config.as_dict(), network=config.network())
    corridor = (case.info.get("source") if case is not None else a["source"]) == "corridor"
    with Steps(_estimated_steps(a, corridor), "joint", quiet=bool(a["quiet"]) or not progress,
               prefix="  joint: ") as steps:
        return Summary(_run_joint(a, out_dir, case, steps, engine))


def _corridor_traces(a: dict, engine: engines.Engine | None, progress: Steps):
    """The corridor vehicle's traces: the unit saved in ``--vehicle-run`` (reused or computed there),
    or None (:func:`corridor_case` simulates both runs)."""
    where = a["vehicle_run"]
    say(f"corridor vehicle (seed {a['seed']}, release {a['release']:g} s, lane {a['lane']}) "
           + (f"from the run directory {where} ..." if where else "in SUMO ..."), progress)
    if not where:
        return None
    with vehicle_store(where) as vrd:
        with engines.Engine() if engine is None else contextlib.nullcontext(engine) as eng:
            return vehicle_traces(vrd, a["seed"], a["release"], a["lane"], eng, quiet=True,
                                  scenario=traces_scenario(a["vehicle"]), network=a.get("network"))


def _run_joint(a: dict, out_dir, case: JointCase | None, progress: Steps, engine: engines.Engine | None = None) -> dict:
    out = Path(out_dir)
    t_start = time.perf_counter()
    # comfort band from --t-ul, --cooldown-rate; Stages I and II on the Prius's Eq. (3) plant, another vehicle's physical one
    base = scenario_from_args(dict(a, battery=vehicle_battery(a["vehicle"])))
    a["soc_tol"] = terminal_soc_tol_pct(base.plant, a["soc_tol"])
    check_range("soc_tol", a["soc_tol"], 0.01, 5.0, "%")
    try:
        check_mpc_comfort(base.comfort)  # Stage II's range of T_UL, before anything is computed
    except ParameterError as exc:
        if a["t_ul"] is None:
            raise
        raise ParameterError(f"--t-ul {float(a['t_ul']):g}: {exc}") from None
    if a["soc_window"] is not None:
        lo, hi = (float(x) for x in a["soc_window"])
        check_range("soc_window[0]", lo, 0.0, 100.0, "%")
        check_range("soc_window[1]", hi, lo, 100.0, "%")
        bp = base.plant
        base = base.replace(plant=bp.replace(battery=bp.battery.replace(soc_min_pct=lo, soc_max_pct=hi)))
    base_plant, comfort = base.plant, base.comfort
    if case is None:
        if a["source"] == "cycle":
            windows = read_windows(a["windows"]) if a["windows"] else ()
            case = cycle_case(a["cycle"], a["start"], 300 if a["duration"] is None else a["duration"], base_plant,
                              windows)
        elif a["source"] == "corridor":
            case = corridor_case(a["seed"], a["release"], a["lane"], traces=_corridor_traces(a, engine, progress),
                                 duration_s=a["duration"], vehicle=a["vehicle"], network=a.get("network"))
        else:
            raise ParameterError(f"source = {a['source']!r}; allowed {list(SOURCES)}")
    check_task(case.task)
    if case.task.distance_m < 1.0:
        raise ParameterError(f"the window of {case.name} is a standstill ({case.task.distance_m:.1f} m driven in "
                             f"{case.task.duration_s:g} s): the joint model optimizes a drive; choose --start/--duration "
                             "where the vehicle moves")
    soc0 = base.initial.soc_pct
    sc0, t_ul, k_cool = scenario_for(case, base, a["soc_tol"], None)
    check_comfort_reachable(sc0, base_plant)
    if k_cool >= case.task.duration_s - 1:
        raise ParameterError(f"--duration {case.task.duration_s:g} s leaves no time after the cabin cool-down, which ends "
                             f"at {k_cool} s (the last step is at {case.task.duration_s - 1:g} s): choose --duration "
                             f"{k_cool + 2} s or more so that comfort after the cool-down can be matched")

    # ---- sequential I and II (battery-independent); Stage II plans on Stage I's plan (its preview)
    say(f"{case.name}: Stage I speed on the blocks ({case.task.duration_s} s, {case.task.distance_m:.0f} m, "
           f"{len(case.task.arrivals)} windows) ...", progress)
    s1 = solve_stage1(case.task, base_plant)
    v1 = s1.policy["v_mps"]
    say(f"Stage I solved ({s1.iterations} iterations, {s1.solve_s:.1f} s); Stage II H-MPC ...", progress)
    t0 = time.perf_counter()
    ac_ts, ac_failed = stage2_ac(speed_trace(v1), base)
    stage2_s = time.perf_counter() - t0
    ac_cmds = {"w_bl_kgps": ac_ts["w_bl_kgps"].to_numpy(), "t_evap_sp_c": ac_ts["t_evap_sp_c"].to_numpy()}
    eta_seq = cab.eta_ac(step_kinematics(v1)[0], base_plant.cabin)
    p_trac_seq = trace_traction(v1, base_plant.vehicle, base_plant.motor, grade_rad=case.task.steps_grade_rad())["p_trac_w"]
    p_ac_seq = ac_ts["p_ac_w"].to_numpy()
    memo: dict = {}
    seq_drv = drive(v1, case, memo=memo, label="sequential", progress=progress)

    stage1_ctl = driven_check = None
    if case.info.get("source") == "corridor":
        # for reference: the main study's chain on the eco controller's own as-driven SUMO trace (H-MPC, then DP)
        say("Stage II H-MPC on the eco controller's as-driven trace (reference) ...", progress)
        ref_ac, _ = stage2_ac(case.reference, base)
        stage1_ctl = (case.reference["v_mps"].to_numpy(), ref_ac["w_bl_kgps"].to_numpy(), ref_ac["t_evap_sp_c"].to_numpy())
        # the follower's own error: the eco controller's as-driven trace, driven again as a plan in the same traffic
        driven_check = drive(stage1_ctl[0], case, memo=memo, label="eco_controller", progress=progress)
    results, runs, plans = {}, {}, {"t_s": np.arange(case.task.duration_s, dtype=float), "v_sequential_mps": v1}
    driven = {"sequential": seq_drv}
    if driven_check is not None:
        driven["eco_controller"] = driven_check
    for bname in batteries_of(a["battery"]):
        scn = base.updated(battery=bname)
        plant = scn.plant
        dp_kw = {"soc_tol_pct": a["soc_tol"]}

        def score(v, cmds):
            """Repair by DP and replay a speed trace with A/C commands on the plant (commands cut or held
            to the trace's length)."""
            n = len(v)
            res_, sol_ = repair_and_replay(v, _fit(cmds["w_bl_kgps"], n), _fit(cmds["t_evap_sp_c"], n), scn,
                                           dp_kwargs=dp_kw, road=case.reference)
            return res_, _run_figures(res_, _fit(t_ul, n + 1), comfort, sol_.marginal_soc_value_j_per_pct(), k_cool,
                                      plant.accounting.soc_tol_pct)

        def score_driven(drv: DrivenPlan, cmds, planned):
            """The as-driven trace's replay (the planned one when the plan was not driven through traffic)."""
            return planned if drv.drive is None else score(drv.v_mps, cmds)

        say(f"[{bname}] Stage III DP on the sequential loads ...", progress)
        t0 = time.perf_counter()
        seq_plan_res, seq_plan_fig = score(v1, ac_cmds)
        seq_dp_s = time.perf_counter() - t0
        seq_res, seq_fig = score_driven(seq_drv, ac_cmds, (seq_plan_res, seq_plan_fig))
        sc, _, _ = scenario_for(case, scn, a["soc_tol"], seq_plan_fig["mean_cabin_after_cooldown_c"],
                                seq_plan_res.timeseries["p_ac_w"].to_numpy())
        seq_policy = {"v_mps": v1, **ac_cmds}
        warm = warm_start_of(seq_policy, seq_plan_res)

        def planned(outcome):
            """Repair by DP and replay a joint-model solution's plan on the plant."""
            return score(outcome.policy["v_mps"], outcome.policy)

        def as_driven(policy, label, planned_run):
            drv_ = drive(policy["v_mps"], case, memo=memo, label=label, progress=progress)
            return drv_, score_driven(drv_, policy, planned_run)

        def warm_of(outcome, res_):
            return warm_start_of(outcome.policy, res_)

        frozen_data = {"speed_ac": eta_seq, "ac_split": p_ac_seq, "speed_split": p_trac_seq}
        frozen_runs = {}
        starts = [("sequential", warm)]
        if not a["no_decomposition"]:
            # every coupling frozen first: its solution is a second start of the full joint model
            say(f"[{bname}] joint with every coupling frozen ...", progress)
            fo = solve_joint(sc, plant, mg_loss=a["mg_loss"], frozen=dict(frozen_data), warm=warm)
            f_plan = planned(fo)
            frozen_runs["all"] = (fo, f_plan)
            starts.append(("all couplings frozen", warm_of(fo, f_plan[0])))
        best = None
        tried = []
        for start_name, w in starts:
            say(f"[{bname}] joint NLP ({case.task.duration_s} s) from the {start_name} solution ...", progress)
            jo_ = solve_joint(sc, plant, mg_loss=a["mg_loss"], warm=w)
            t0 = time.perf_counter()
            res_, fig_ = planned(jo_)
            dp_s = time.perf_counter() - t0
            tried.append({"start": start_name, "planned_energy_mj": fig_["energy_equiv_mj"], "iterations": jo_.iterations,
                          "solve_s": jo_.build_s + jo_.solve_s, "status": jo_.status,
                          "relaxed_objective_mj": jo_.objective_j / 1e6})
            # the start is chosen as a planner would, by its planned replay
            if best is None or (_admissible(fig_) and fig_["energy_equiv_mj"] < best[2]["energy_equiv_mj"]):
                best = (jo_, res_, fig_, dp_s, start_name)
        jo, jo_plan_res, jo_plan_fig, j_dp_s, j_start = best
        if not a["no_decomposition"]:
            for cpl in COUPLINGS:
                say(f"[{bname}] joint with the {cpl} coupling frozen ...", progress)
                fo = solve_joint(sc, plant, mg_loss=a["mg_loss"], frozen={cpl: frozen_data[cpl]},
                                 warm=warm_of(jo, jo_plan_res))
                frozen_runs[cpl] = (fo, planned(fo))

        # ---- every plan the procedure produced, on the same plant; the best one is refined with the
        # engine modes of its DP repair fixed (exact fuel line and battery), and the best replay seen is returned
        cands = {"sequential": (seq_policy, seq_plan_res, seq_plan_fig), "coupled": (jo.policy, jo_plan_res, jo_plan_fig)}
        for cpl in COUPLINGS + ("all",):
            if cpl in frozen_runs:
                fo, (fp_res, fp_fig) = frozen_runs[cpl]
                cands[f"{cpl} frozen"] = (fo.policy, fp_res, fp_fig)
        figs_seen = {id(seq_plan_res): seq_plan_fig}

        def score_policy(policy):
            res_, fig_ = score(policy["v_mps"], policy)
            figs_seen[id(res_)] = fig_
            return res_, fig_["energy_equiv_mj"], _admissible(fig_), fig_["soc_value_j_per_pct"]

        co = None
        if not a["no_coordinated"]:
            say(f"[{bname}] coordinated chain (Stage I and II at the DP's marginal value of SOC) ...", progress)
            co = coordinate(sc, plant, seq_policy, seq_plan_res, seq_plan_fig["soc_value_j_per_pct"], score_policy)
            cands["coordinated"] = (co.policy, co.replay, figs_seen[id(co.replay)])
        ref_start = _best_candidate(cands)

        say(f"[{bname}] refining the {ref_start} plan with the engine modes fixed ...", progress)
        ref = refine_fixed_modes(sc, plant, cands[ref_start][0], cands[ref_start][1], lambda p_: score_policy(p_)[:3])
        if ref.improved:
            cands["refined"] = (ref.policy, ref.replay, figs_seen[id(ref.replay)])
        j_plan_name = _best_candidate(cands)
        _, j_plan_res, j_plan_fig = cands[j_plan_name]
        # each plan scored as the study scores it (driven through the traffic on the corridor); the returned
        # plan is the best of them by that score, so no decomposition and not the sequential plan beats it
        scored = {"sequential": (seq_drv, (seq_res, seq_fig))}
        for name, (pol, p_res, p_fig) in cands.items():
            if name != "sequential":
                scored[name] = as_driven(pol, f"joint_{bname}_{name.replace(' ', '_')}", (p_res, p_fig))
        j_name = min((nm for nm in scored if nm == "sequential" or _admissible(scored[nm][1][1])),
                     key=lambda nm: scored[nm][1][1]["energy_equiv_mj"])
        j_drv, (j_res, j_fig) = scored[j_name]
        j_policy = cands[j_name][0]
        driven[f"joint_{bname}"] = j_drv
        say(f"[{bname}] joint: coupled NLP {jo.iterations} iterations ({jo.build_s + jo.solve_s:.1f} s, start: "
               f"{j_start}), refinement from the {ref_start} plan {ref.rounds} round(s), returned: the {j_name} plan; "
               f"planned: sequential {seq_plan_fig['energy_equiv_mj']:.4f} MJ, joint {j_plan_fig['energy_equiv_mj']:.4f} MJ"
               + ("" if j_drv.drive is None else f"; as driven: sequential {seq_fig['energy_equiv_mj']:.4f} MJ, joint "
                                                 f"{j_fig['energy_equiv_mj']:.4f} MJ"), progress)
        gap = _gap(seq_fig["energy_equiv_mj"], j_fig["energy_equiv_mj"])
        gap_m = _gap(seq_fig["energy_marginal_mj"], j_fig["energy_marginal_mj"])
        gap_plan = _gap(seq_plan_fig["energy_equiv_mj"], j_plan_fig["energy_equiv_mj"])
        decomposition = {}
        for cpl in COUPLINGS + ("all",):
            if cpl not in frozen_runs:
                continue
            fo, (fp_res, fp_fig) = frozen_runs[cpl]
            f_drv, (f_res, f_fig) = scored[f"{cpl} frozen"]
            gap_c = _gap(seq_fig["energy_equiv_mj"], f_fig["energy_equiv_mj"])
            gap_cp = _gap(seq_plan_fig["energy_equiv_mj"], fp_fig["energy_equiv_mj"])
            decomposition[cpl] = {
                "energy_mj": f_fig["energy_equiv_mj"], "energy_marginal_mj": f_fig["energy_marginal_mj"],
                "gap_pct": gap_c, "gap_lost_pct_points": gap - gap_c,
                "planned_energy_mj": fp_fig["energy_equiv_mj"], "planned_gap_pct": gap_cp,
                "planned_gap_lost_pct_points": gap_plan - gap_cp,
                "feasible": f_fig["feasible"], "terminal_soc_ok": f_fig["terminal_soc_ok"],
                "admissible": _admissible(f_fig), "mean_cabin_c": f_fig["mean_cabin_c"], "iterations": fo.iterations,
                "solve_s": fo.build_s + fo.solve_s,
                "rms_speed_diff_mps": f_drv.departure.get("rms_speed_diff_mps")}
            runs[(bname, f"joint, {cpl} frozen")] = f_res
        adm = [d for d in decomposition.values() if d["admissible"]]
        table = rank_runs(pd.DataFrame([dict(case="sequential", **seq_fig), dict(case="joint", **j_fig)]),
                          plant.accounting.soc_tol_pct)
        last = [s_ for s_ in ref.steps if s_["accepted"]][-1]
        joint_nlp_s = sum(t_["solve_s"] for t_ in tried) + ref.solve_s
        coordinated = None
        if co is not None:
            c_fig = scored["coordinated"][1][1]
            c_gap = seq_fig["energy_equiv_mj"] - j_fig["energy_equiv_mj"]
            coordinated = {
                "energy_mj": c_fig["energy_equiv_mj"], "planned_energy_mj": cands["coordinated"][2]["energy_equiv_mj"],
                "gap_recovered_pct": (None if c_gap <= 1e-12 else
                                      100.0 * (seq_fig["energy_equiv_mj"] - c_fig["energy_equiv_mj"]) / c_gap),
                "admissible": _admissible(c_fig), "rounds": co.n_rounds, "converged": co.converged, "stop": co.stop,
                "value_path_j_per_pct": co.value_path_j_per_pct, "stages": co.rounds,
                "nlp_s": co.solve_s, "wall_s": co.wall_s, "joint_nlp_s": joint_nlp_s,
                "nlp_time_ratio_to_joint": co.solve_s / joint_nlp_s if joint_nlp_s > 0 else None,
                "note": COORDINATED_NOTE}
        results[bname] = {
            "sequential_energy_mj": seq_fig["energy_equiv_mj"],
            "coordinated_energy_mj": None if coordinated is None else coordinated["energy_mj"],
            "coordinated_gap_recovered_pct": None if coordinated is None else coordinated["gap_recovered_pct"],
            "coordinated": coordinated,
            "joint_energy_mj": j_fig["energy_equiv_mj"],
            "joint_plan": j_name,
            "joint_plan_note": JOINT_PLAN_NOTE,
            "candidates_energy_mj": {nm: scored[nm][1][1]["energy_equiv_mj"] for nm in scored},
            "candidates_admissible": {nm: _admissible(scored[nm][1][1]) for nm in scored},
            "coupled_energy_mj": scored["coupled"][1][1]["energy_equiv_mj"],
            "decomposition_best_energy_mj": min((d["energy_mj"] for d in adm), default=None),
            "decomposition_best": min(((c, d["energy_mj"]) for c, d in decomposition.items() if d["admissible"]),
                                      key=lambda x: x[1], default=(None,))[0],
            "joint_relaxed_objective_mj": jo.objective_j / 1e6,
            "joint_relaxation_mismatch_mj": jo_plan_fig["energy_equiv_mj"] - jo.objective_j / 1e6,
            "joint_relaxation_is_bound": False,
            "joint_mg_loss": jo.info["mg_loss"],
            "sequential_gap_pct": gap,
            "sequential_gap_marginal_pct": gap_m,
            "joint_replay_ok": bool(j_fig["feasible"] and j_fig["terminal_soc_ok"] and j_fig["comfort_max_excess_c"] <= 0.05),
            "sequential": seq_fig, "joint": j_fig,
            "refinement": {"start": ref_start, "rounds": ref.rounds, "improved": ref.improved,
                           "energy_path_mj": ref.energy_path_mj, "steps": ref.steps, "solve_s": ref.solve_s,
                           "final_mismatch_mj": last["mismatch_mj"],
                           "note": ("planned replays; each round fixes the engine modes of the best plan's DP repair and "
                                    "solves the joint NLP with the exact fuel line and battery equations; mismatch = "
                                    "replay - NLP objective of the last accepted round")},
            "planned": {"sequential_energy_mj": seq_plan_fig["energy_equiv_mj"],
                        "joint_energy_mj": j_plan_fig["energy_equiv_mj"], "joint_plan": j_plan_name,
                        "decomposition_best_energy_mj": min((d["planned_energy_mj"] for c_, d in decomposition.items()
                                                             if _admissible(cands[f"{c_} frozen"][2])), default=None),
                        "sequential_gap_pct": gap_plan, "sequential": seq_plan_fig, "joint": j_plan_fig},
            "departure": {"sequential": seq_drv.departure, "joint": j_drv.departure},
            "ranking": table[["case", "rank_fixed", "rank_marginal", "rank_flip", "same_soc"]].to_dict(orient="records"),
            "decomposition": decomposition,
            "joint_start": j_start, "joint_starts_tried": tried,
            "stage1_controller_energy_mj": (None if stage1_ctl is None else repair_and_replay(
                *stage1_ctl, scn, dp_kwargs=dp_kw, road=case.reference)[0].summary["energy_equiv_mj"]),
            "solve": {"stage1_iterations": s1.iterations, "stage1_s": s1.build_s + s1.solve_s, "stage2_s": stage2_s,
                      "stage2_failed_solves": ac_failed, "sequential_dp_s": seq_dp_s, "joint_iterations": jo.iterations,
                      "joint_build_s": jo.build_s, "joint_solve_s": jo.solve_s, "joint_dp_s": j_dp_s,
                      "joint_vars": jo.n_vars, "joint_cons": jo.n_cons, "refine_s": ref.solve_s},
        }
        runs[(bname, "sequential")] = seq_res
        runs[(bname, "joint")] = j_res
        if seq_drv.drive is not None:
            runs[(bname, "sequential, planned")] = seq_plan_res
            runs[(bname, "joint, planned")] = j_plan_res
        plans[f"v_joint_{bname}_mps"] = j_policy["v_mps"]
        plans[f"w_bl_joint_{bname}_kgps"] = j_policy["w_bl_kgps"]
        plans[f"t_evap_sp_joint_{bname}_c"] = j_policy["t_evap_sp_c"]
        plans[f"u_relaxed_{bname}"] = jo.policy["u"]

    is_driven = seq_drv.drive is not None
    summary = {
        "case": case.name, "source": case.info.get("source"),
        "task": {"duration_s": case.task.duration_s, "distance_m": case.task.distance_m, "v0_mps": case.task.v0_mps,
                 "v_end_mps": case.task.v_end_mps, "v_max_mps": case.task.v_max_mps,
                 "windows": [a_.__dict__ for a_ in case.task.arrivals]},
        "comfort": {"t_ll_c": comfort.t_ll_c, "t_ul_c": comfort.t_ul_c, "cooldown_rate_c_per_s": comfort.cooldown_rate_c_per_s,
                    "cooldown_end_s": k_cool,
                    "matched": "the joint's mean cabin temperature after the cool-down is held at most at the sequential one"},
        "soc_start_pct": soc0, "soc_tol_pct": a["soc_tol"],
        "soc_window_pct": [base_plant.battery.soc_min_pct, base_plant.battery.soc_max_pct],
        "driven": DRIVEN_NOTE if is_driven else PLANNED_NOTE, "relaxation": RELAXATION_NOTE,
        "batteries": results,
        "agree_in_sign": (None if len(results) < 2 else
                          bool(np.sign(results["eq3"]["sequential_gap_pct"]) == np.sign(results["physical"]["sequential_gap_pct"]))),
        "agree_in_sign_planned": (None if len(results) < 2 else bool(
            np.sign(results["eq3"]["planned"]["sequential_gap_pct"])
            == np.sign(results["physical"]["planned"]["sequential_gap_pct"]))),
        "wall_s": time.perf_counter() - t_start,
    }
    if is_driven:
        summary["drive"] = {"seed": case.info["seed"], "release_s": case.info["release_s"], "lane": case.info["lane"],
                            "plan_start_s": case.info["t0_abs_s"], "sumo_runs": len(memo),
                            "follower_check": driven_check.departure,
                            "follower_check_note": ("the eco controller's own as-driven trace driven again as a plan by "
                                                    "the same follower in the same traffic: how far the follower alone "
                                                    "departs from a plan the traffic allowed")}
        summary["stage1_controller_note"] = (
            "stage1_controller_energy_mj: the chain (H-MPC, DP) on the eco controller's own as-driven SUMO trace, as the "
            "main study (hevptm sequential) scores it; that controller re-plans in the traffic, the plans here do not")
    write_run(out, summary, runs, plans, case, driven, no_plot=a["no_plot"])
    return summary
