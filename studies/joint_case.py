"""The task both sides of ``hevptm joint`` solve (:class:`JointCase`: a drive-cycle window,
:func:`cycle_case`, or the corridor vehicle, :func:`corridor_case`), its joint scenario
(:func:`scenario_for`) and the trace a plan is scored on (:func:`drive`).

Driving through traffic
-----------------------
A plan that knows the green windows but not the vehicles around it is credited only with what the
traffic allows.  On the corridor every plan — Stage I's on the blocks, the joint model's, each
frozen-coupling solution — passes through :func:`drive`: it is driven through SUMO in the traffic
of Stage I's run of the vehicle (same SUMO seed, release time, lane and demand) by
:class:`~hevptm.sim.plan_follow.PlanFollower`, commanded the way the eco controller commands
its plans (comfort cap behind the leader, acceleration limit, SUMO's safety checks on, overrides
logged), and the **as-driven** 1-s trace is scored: the plan's A/C commands are replayed on it (the
cabin does not depend on the speed; the A/C power does, through η_AC) and the power split is
repaired by DP on its loads, for both sides alike.  The planned replays are reported beside them,
with how far each drive departs from its plan (:func:`hevptm.sim.plan_follow.plan_departure`:
RMS speed difference, arrival delay at every stop bar, seconds overridden by SUMO and capped behind
a leader).  Stage II plans on Stage I's plan (the preview it would have).  The joint model's start
is chosen by the planned replay, as a planner would.  The main study's sequential chain on the eco
controller's own as-driven trace (a controller that re-plans in the traffic) is reported beside it
for reference.  A drive-cycle window has no traffic: there the plans are scored as planned.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from hevptm.formulations import cabin as cab
from hevptm.formulations.battery import battery_model
from hevptm.formulations.blocks.joint import JointScenario
from hevptm.formulations.blocks.longitudinal import Arrival, DrivingTask
from hevptm.formulations.cycles import TraceError, load_trace
from hevptm.formulations.params import ComfortParams, ParameterError, PlantParams, check_range
from hevptm.formulations.scenario import Scenario
from hevptm.formulations.vehicle import step_kinematics
from hevptm.sim.plan_follow import PlanDrive, drive_plan, plan_departure

from .corridor import CorridorConfig, load_settings, one_vehicle_traces, trace_1s
from .progress import Steps
from .sequential import main_vehicle, traces_scenario

__all__ = ["JointCase", "read_windows", "cycle_case", "corridor_case", "DrivenPlan", "speed_trace", "drive",
           "cooldown_end_s", "scenario_for", "check_comfort_reachable", "say", "DRIVEN_NOTE", "PLANNED_NOTE"]

DRIVEN_NOTE = ("as-driven traces scored on the plant: each side's speed plan was driven through SUMO in the traffic of "
               "Stage I's run of the vehicle (same seed, release time and lane; commanded like the eco controller's plans, "
               "SUMO's safety checks on, overrides logged), its planned A/C commands replayed and the power split "
               "repaired by DP on the as-driven loads")
PLANNED_NOTE = "planned traces scored on the plant (a drive-cycle window has no traffic to drive through)"


@dataclass
class JointCase:
    """The task both sides solve, with where it came from."""

    name: str
    task: DrivingTask
    reference: pd.DataFrame            # the reference trace (cycle window, or Stage I's as-driven trace)
    info: dict = field(default_factory=dict)



# ------------------------------------------------------------------------------------ cases
def read_windows(path) -> tuple:
    """Green windows from a CSV with columns ``position_m, t_open_s, t_close_s`` (and optionally
    ``name``) [m], [s]; rows with a missing or non-numeric value are refused, naming the row."""
    p = Path(path)
    if not p.is_file():
        raise ParameterError(f"windows file not found: {p}")
    try:
        df = pd.read_csv(p, comment="#")
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise TraceError(f"{p}: cannot be read as CSV ({exc})") from exc
    df.columns = [str(c).strip() for c in df.columns]
    missing = [c for c in ("position_m", "t_open_s", "t_close_s") if c not in df.columns]
    if missing:
        raise ParameterError(f"{p}: missing column(s) {missing}; found {list(df.columns)}")
    out = []
    for i, row in df.iterrows():
        vals = pd.to_numeric(pd.Series([row["position_m"], row["t_open_s"], row["t_close_s"]]), errors="coerce")
        if not np.all(np.isfinite(vals.to_numpy(float))):
            raise ParameterError(f"{p}: row {i}: position_m, t_open_s, t_close_s must be numbers")
        out.append(Arrival(float(vals[0]), float(vals[1]), float(vals[2]), str(row.get("name", f"W{i + 1}"))))
    return tuple(out)


def cycle_case(cycle: str, start: int, duration: int, plant: PlantParams, windows=()) -> JointCase:
    """A drive-cycle window: the speed is free between the window's distance and time, its start
    and end speeds, its top speed as the speed limit, and optional green windows."""
    trace = load_trace(cycle, plant.vehicle.speed_limit_mps)
    n = len(trace)
    check_range("start", start, 0, n - 3, "s")
    duration = n - start if duration in (0, None) else duration
    check_range("duration", duration, 3, n - start, "s")
    win = trace.iloc[int(start):int(start) + int(duration)].reset_index(drop=True)
    win["t_s"] = np.arange(len(win), dtype=float)
    grade = win["grade_pct"].to_numpy() if "grade_pct" in win.columns else None  # the road's, on the window
    task = DrivingTask.from_trace(win["v_mps"].to_numpy(), arrivals=tuple(windows), grade_pct=grade)
    return JointCase(f"{cycle}[{start}:{start + duration}]", task, win,
                     {"source": "cycle", "cycle": str(cycle), "start_s": int(start), "duration_s": int(duration)})


def corridor_case(seed: int | None = None, release_s: float | None = None, lane: int | None = None, traces=None,
                  duration_s: int | None = None, vehicle: str | None = None,
                  network: dict | None = None) -> JointCase:
    """The main study's corridor vehicle: the same green windows, distance and time as Stage I
    (its traces planned on ``vehicle``'s plant when they are computed here, ``traces`` None).

    ``seed``, ``release_s`` and ``lane`` default to :func:`~hevptm.studies.sequential.main_vehicle`'s.

    The windows are those Stage I planned with (``window_start_s``, ``window_end_s`` of every eco
    stop-bar crossing recorded by :func:`hevptm.studies.corridor.one_vehicle_traces`); the stop-bar
    positions are where Stage I's as-driven trace crossed them (its distance at the crossing time,
    in the plant's convention), so that trace meets the task.  ``duration_s`` (default: the whole
    trip) keeps the first seconds of the trip, with the stop bars crossed in them.  ``network``: a
    user's network (:func:`~hevptm.studies.corridor_config.network_of`) instead of the built-in corridor.
    """
    mv = main_vehicle()
    seed = mv.seed if seed is None else seed
    release_s = mv.release_s if release_s is None else release_s
    lane = mv.lane if lane is None else lane
    if traces is None:
        traces = one_vehicle_traces(seed, release_s, lane, scenario=traces_scenario(vehicle), network=network)
    base, eco, info = traces
    n_trip = len(eco)
    if duration_s not in (None, 0):
        check_range("duration", duration_s, 3, n_trip, "s")
        eco = eco.iloc[:int(duration_s)].reset_index(drop=True)
    v = eco["v_mps"].to_numpy(float)
    t_abs = eco["t_abs_s"].to_numpy(float)
    v_mean, _ = step_kinematics(v)
    x_nodes = np.concatenate([[0.0], np.cumsum(v_mean)])
    arrivals = []
    for c in info["crossings"]:
        if c["run"] != "eco":
            continue
        t_rel = float(c["t_cross_s"] - t_abs[0])
        if t_rel > len(v) - 2.0:
            continue   # crossed after the window
        pos = float(np.interp(t_rel, np.arange(x_nodes.size, dtype=float), x_nodes))
        lo, hi = c.get("window_start_s"), c.get("window_end_s")
        if lo is None or hi is None or not (np.isfinite(lo) and np.isfinite(hi)):
            lo, hi = c["t_cross_s"] - 1.0, c["t_cross_s"] + 1.0   # no window recorded: the as-driven crossing
        lo_rel = min(max(float(lo) - t_abs[0], 0.0), t_rel)
        hi_rel = max(float(hi) - t_abs[0], t_rel)
        arrivals.append(Arrival(pos, lo_rel, min(hi_rel, float(len(v))), name=str(c["tls_id"])))
    grade = eco["grade_pct"].to_numpy(float) if "grade_pct" in eco.columns else None  # a user's network's road
    task = DrivingTask.from_trace(v, arrivals=arrivals, grade_pct=grade)
    ref = eco[["t_s", "v_mps"]].copy()
    window = "" if len(v) == n_trip else f" [0:{len(v)}]"
    return JointCase(f"corridor seed {seed} release {release_s:g} s lane {lane}{window}", task, ref,
                     {"source": "corridor", "seed": int(seed), "release_s": float(release_s), "lane": int(lane),
                      "t0_abs_s": float(t_abs[0]), "duration_s": len(v), "trip_s": n_trip,
                      "windows": [a.__dict__ for a in arrivals], "baseline_trace": base[["t_s", "v_mps"]].copy(),
                      **({"network": network} if network else {})})


@dataclass
class DrivenPlan:
    """A speed plan and the trace it is scored on.

    On the corridor the plan is driven through SUMO (:func:`hevptm.sim.plan_follow.drive_plan`)
    and ``trace`` is the as-driven 1-s trace; on a drive-cycle window there is no traffic and the
    trace is the plan (``drive`` None, ``departure`` empty).
    """

    plan_v_mps: np.ndarray
    trace: pd.DataFrame                 # t_s, v_mps (and on the corridor the columns of trace_1s)
    departure: dict = field(default_factory=dict)
    drive: PlanDrive | None = None

    @property
    def v_mps(self) -> np.ndarray:
        return self.trace["v_mps"].to_numpy(float)


def speed_trace(v_mps) -> pd.DataFrame:
    """A speed trace ``t_s, v_mps`` of ``v_mps`` [m/s] at 1 s."""
    v = np.asarray(v_mps, dtype=float)
    return pd.DataFrame({"t_s": np.arange(v.size, dtype=float), "v_mps": v})


def drive(v_mps, case: JointCase, memo: dict | None = None, label: str = "", progress: bool = False) -> DrivenPlan:
    """The trace a plan is scored on: on the corridor the plan driven through SUMO in the traffic of
    Stage I's run of the vehicle (same SUMO seed, release time, lane and demand; commanded like the
    eco controller's plans, SUMO's overrides logged; :mod:`hevptm.sim.plan_follow`), on a
    drive-cycle window the plan itself.  Both sides of the comparison pass through here.

    ``memo`` (a dict) reuses the drive of an identical plan.
    """
    v = np.clip(np.asarray(v_mps, dtype=float), 0.0, None)
    if case.info.get("source") != "corridor":
        return DrivenPlan(v, speed_trace(v))
    key = hashlib.sha1(np.round(v, 6).tobytes()).hexdigest()
    if memo is not None and key in memo:
        return memo[key]
    cfg = CorridorConfig.defaults(n_vehicles=1, direction=case.info.get("direction", "eb"))
    st = load_settings(direction=cfg.direction, network=case.info.get("network"))
    say(f"driving the {label or 'speed'} plan through SUMO (seed {case.info['seed']}, release "
           f"{case.info['release_s']:g} s, lane {case.info['lane']}) ...", progress)
    d = drive_plan(v, seed=case.info["seed"], release_s=case.info["release_s"], lane=case.info["lane"],
                   eco=st.ecodrive, limits=st.limits, t0_s=case.info["t0_abs_s"], direction=cfg.direction,
                   max_time_s=case.info["release_s"] + cfg.trip_budget_s, demand_scale=cfg.demand_scale,
                   files=st.files)
    tr = trace_1s(d.trajectory, st.files.eco_route)
    dep = plan_departure(v, d, case.task.arrivals, tr["v_mps"].to_numpy(float))
    out = DrivenPlan(v, tr, dep, d)
    if memo is not None:
        memo[key] = out
    return out



def say(msg: str, progress) -> None:
    """A progress line: a phase of the run's :class:`~hevptm.studies.progress.Steps` bar, or (``progress``
    True) a plain line."""
    if isinstance(progress, Steps):
        progress(msg)
    elif progress:
        print(f"  joint: {msg}", flush=True)



def cooldown_end_s(comfort: ComfortParams, t_cab0_c: float) -> int:
    """End of the cool-down [s]: when the comfort upper limit's ramp reaches T_UL (0 without a ramp)."""
    end = comfort.ramp_end_s(t_cab0_c)
    return 0 if end is None else int(np.ceil(end))


def scenario_for(case: JointCase, scenario: Scenario, soc_tol: float, mean_cabin_max_c: float | None,
                 p_ac_seq_w=None) -> tuple[JointScenario, np.ndarray, int]:
    """The joint scenario of a case on ``scenario`` (plant, ambient, initial state, comfort band):
    the comfort band with Stage II's cool-down ramp, the mean-cabin cap after the cool-down, and
    (Eq. 3) the A/C range Eq. (3) is used on, widened per second to the sequential solution's A/C
    power ``p_ac_seq_w`` so that it stays a feasible point."""
    plant, comfort = scenario.plant, scenario.comfort
    x0 = scenario.initial.cabin
    n = case.task.duration_s
    t_cab0 = max(x0["t_cab_c"], comfort.t_ul_c)
    t_ul = comfort.upper_limit_c(np.arange(n + 1, dtype=float), t_cab0)
    k_cool = min(cooldown_end_s(comfort, t_cab0), n - 1)
    cap = None
    if plant.battery_model == "eq3" and p_ac_seq_w is not None:
        cap = tuple(float(x) for x in np.maximum(battery_model(plant).p_ac_max_w, np.asarray(p_ac_seq_w, float) + 1.0))
    sc = JointScenario(case.task, tuple(float(x) for x in t_ul), comfort.t_ll_c, x0, scenario.ambient.t_amb_c,
                       scenario.ambient.q_solar_w, scenario.initial.soc_pct, soc_tol, mean_cabin_max_c, k_cool, cap)
    return sc, t_ul, k_cool


def check_comfort_reachable(sc: JointScenario, plant: PlantParams) -> None:
    """Reject a comfort band the cabin cannot follow even at full cooling (names the second)."""
    c = plant.cabin
    x = [sc.cabin_x0[k] for k in ("t_cab_c", "t_int_c", "t_shell_c", "t_evap_c")]
    t_ul = np.asarray(sc.t_ul_c, dtype=float)
    if sc.t_ll_c > float(t_ul.min()):
        raise ParameterError(f"comfort band: T_LL = {sc.t_ll_c:g} °C lies above T_UL = {t_ul.min():g} °C")
    for k in range(sc.n_steps):
        tc, ti, ts = cab.cabin_step(*x, c.w_bl_max_kgps, sc.t_amb_c, sc.q_solar_w, c)
        x = [tc, ti, ts, cab.evap_step_c(x[3], c.t_evap_sp_min_c, c)]
        if x[0] > t_ul[k + 1] + 1e-9:
            raise ParameterError(
                f"comfort band unreachable: T_UL(t = {k + 1} s) = {t_ul[k + 1]:.2f} °C but full cooling (blower "
                f"{c.w_bl_max_kgps:g} kg/s, evaporator {c.t_evap_sp_min_c:g} °C) leaves the cabin at {x[0]:.2f} °C")

