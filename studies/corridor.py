"""Stage I study: eco-driving co-simulation on the SUMO corridor and the 50-vehicle comparison.

``hevptm corridor --vehicles N --seed S --out DIR``

Each of the ``N`` eco vehicles is released at a random time and lane into the corridor's
background traffic (SUMO, :mod:`hevptm.solvers.traffic`) and has a **baseline twin**: the same
release time and lane in a separate run with the same SUMO seed, driven by SUMO's own driver
(no eco-driving).  An eco vehicle plans its approach to every stop bar in turn:

1. when it comes within ``comm_range_m`` (default 500 m) of the next stop bar, the queue ahead is
   predicted (:meth:`~hevptm.solvers.traffic.CorridorSimulation.predict_queue`, the modified
   shockwave profile model of the paper's §II), giving the green window ``[t3 + h, green end]``;
2. :func:`hevptm.formulations.speed_profile.plan_approach` picks the profile type (cruise, speed
   up, slow down, stop) and fits Eq. (4) to the window (§IV-A);
3. every 0.1 s step the plan's speed one step ahead is commanded
   (:meth:`~hevptm.solvers.traffic.CorridorSimulation.command_speed`).  The command is an upper
   bound: SUMO's safe-speed logic (leader, red light) may drive slower, and such overrides are
   logged (``override`` in the traces, ``overrides.csv``, counts in ``vehicles.csv``);
4. the plan is re-made (at most :data:`MAX_REPLANS` times per approach, at least
   :data:`REPLAN_MIN_GAP_S` apart) when the vehicle falls more than :data:`REPLAN_LAG_M` behind
   it, or when a ``stop`` plan is still running after its window has opened; once a plan has run
   out before the stop bar, or after the stop bar, SUMO drives (up to the speed limit as traffic
   allows) until the next range.

The vehicle never crosses on red: the plans aim at green windows only and SUMO's speed mode 31
keeps the red-light check, so a vehicle that cannot make its window stops at the bar.
``crossings.csv`` records the signal state of every stop-bar crossing to verify this.

Both trajectories (0.1 s, from insertion to the end of the route) are resampled to 1 s
(:func:`hevptm.formulations.cycles.resample_trace`), written to ``traces/``, read back and scored
by the plant simulator (:func:`hevptm.solvers.simulate.simulate` with ``ConstantSetpointAC()``
at 26 °C and ``RuleBasedSplit()``): the score is computed from exactly the saved file.

Communication range (design choice)
-----------------------------------
The paper does not state its range.  Links here are 520-560 m long, so the default 500 m lets the
plan cover nearly the whole link from the previous stop bar, as "planning from entry into range
to the stop bar, at each intersection in turn" intends.  With 300 m the vehicle drives about
240 m of every link with SUMO's driver (launching at its maximum acceleration up to the limit and
then braking into the planned approach), which eats much of the benefit: 50 vehicles, seed 0,
mean saving 9.5 % (18 worse, stops 2.76 -> 2.52 per vehicle) at 300 m vs 18.2 % (1 worse, stops
2.76 -> 0.74) at 500 m; ``--comm-range`` sets it.

Batching (design choice)
------------------------
libsumo runs one simulation per process, and a corridor run costs the same few seconds whether it
carries one eco vehicle or five.  So vehicles are simulated in **batches** of ``batch_size``
(default 5): one eco run carries the batch's eco vehicles, one baseline run (same SUMO seed) its
twins.  Within a batch the release times are ``warmup_s + j * spacing_s + U(0, jitter_s)``
(slot ``j``; defaults 300 s, 120 s, 60 s), i.e. at least one 100-s signal cycle apart, so two eco
vehicles of a batch rarely meet in the same queue; lanes are drawn at random.  Batch ``b`` uses
SUMO seed ``seed * 1000 + b``, so every batch sees a different sample of background traffic.  The
eco vehicles of a batch still influence each other a little (through the traffic they slow down);
their twins see the same effect from the other twins.

Resume granularity is the batch: when both runs of a batch have finished, each of its vehicles
is saved (``vehicles/veh_XXX.json`` and its two traces) and the tables are rewritten; a re-run
with the same arguments skips batches whose vehicles are all saved.  A run whose arguments differ
from ``config.json`` in ``DIR`` is refused (use a new ``--out``).  A batch whose SUMO run
gridlocks is recorded in ``failed_batches.json``, reported in the summary and skipped on resume
(delete that file to retry it).

Outputs in ``DIR``
------------------
``vehicles.csv`` (one row per vehicle), ``crossings.csv`` (one row per vehicle, run and stop
bar), ``overrides.csv`` (override episodes), ``plans.csv`` (every plan made),
``queue_predictions.csv`` (the first prediction of every approach against SUMO),
``summary.json``, ``report.md``, ``traces/veh_XXX_{eco,baseline}.csv`` (1 s) and the figures
``fig6_savings.png`` (saving per vehicle, as the paper's Fig. 6) and ``fig7_example.png``
(speed, SOC and engine speed of an example vehicle, baseline vs eco, as the paper's Fig. 7).
"""

from __future__ import annotations

import argparse
import json
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from hevptm.formulations.cycles import resample_trace
from hevptm.formulations.params import ParameterError, check_range
from hevptm.solvers.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.solvers.simulate import simulate
from hevptm.studies.io import atomic_write_text, markdown_table, write_csv, write_json

__all__ = [
    "CorridorConfig",
    "VehicleRun",
    "EcoDriver",
    "add_corridor_arguments",
    "run_corridor",
    "release_schedule",
    "simulate_batch",
    "one_vehicle_traces",
    "score_trace",
    "count_stops",
    "RUN_COUNTER",
]

#: Paper figures (§V, Fig. 6): mean and max saving of Stage I over 50 vehicles, vehicles worse.
PAPER = {"mean_saving_pct": 13.1, "max_saving_pct": 29.8, "n_negative": 2, "vehicles": 50}
#: Re-plan when the vehicle is this far behind its plan [m].
REPLAN_LAG_M = 10.0
#: Minimum time between two plans of one approach [s].
REPLAN_MIN_GAP_S = 3.0
#: Plans per approach at most (the first included).
MAX_REPLANS = 6
#: No planning closer than this to the stop bar [m].
MIN_PLAN_DIST_M = 15.0
#: Stop detection on the 0.1-s trajectory: a stop starts below ``STOP_SPEED_MPS`` and ends above
#: ``GO_SPEED_MPS`` (hysteresis) [m/s].
STOP_SPEED_MPS = 0.5
GO_SPEED_MPS = 2.0
#: Simulated corridor runs started by this process (mode, sumo_seed); tests use it to check resume.
RUN_COUNTER: list[tuple[str, int]] = []

VEHICLE_COLUMNS = [
    "vehicle_id", "batch", "sumo_seed", "release_s", "lane", "depart_s",
    "baseline_fuel_g", "eco_fuel_g", "fuel_saving_pct",
    "baseline_energy_mj", "eco_energy_mj", "saving_pct",
    "baseline_soc_end_pct", "eco_soc_end_pct",
    "baseline_travel_time_s", "eco_travel_time_s", "travel_time_change_pct",
    "baseline_distance_m", "eco_distance_m",
    "baseline_stops", "eco_stops", "overrides", "override_s", "plans",
    "profiles", "eco_red_crossings", "baseline_red_crossings",
]
CROSSING_COLUMNS = ["vehicle_id", "run", "tls_id", "link_index", "t_cross_s", "v_cross_mps", "signal_state",
                    "profile_type", "window_start_s", "window_end_s", "planned_arrival_s", "sumo_drove"]
OVERRIDE_COLUMNS = ["vehicle_id", "t_start_s", "t_end_s", "duration_s", "max_deficit_mps", "tls_id"]
PLAN_COLUMNS = ["vehicle_id", "tls_id", "t_plan_s", "reason", "dist_m", "v0_mps", "window_start_s",
                "window_end_s", "queue_forms", "profile_type", "t_arr_s", "v_arrival_mps", "solver_status",
                "solve_time_s", "message"]
PREDICTION_COLUMNS = ["vehicle_id", "tls_id", "t0_s", "front_id", "queue_pred", "t3_pred_s",
                      "front_cross_pred_s", "front_cross_act_s", "status", "t3_err_s", "cross_err_s"]


# --------------------------------------------------------------------------------------------
# Configuration and release schedule
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CorridorConfig:
    """Settings of a corridor study (validated).

    Attributes
    ----------
    n_vehicles : int
        Eco vehicles (each with a twin) [-], in [1, 200].
    seed : int
        Study seed [-], in [0, 1e6]: draws release times and lanes; batch ``b`` runs SUMO with
        seed ``seed * 1000 + b``.
    batch_size : int
        Eco vehicles per pair of runs [-], in [1, 20].
    spacing_s : float
        Release spacing within a batch [s], in [30, 600].
    jitter_s : float
        Random release offset, uniform in ``[0, jitter_s)`` [s], in [0, 600].
    warmup_s : float
        Background traffic before the first release of a batch [s], in [0, 3600].
    comm_range_m : float
        V2I communication range: planning starts this far from the stop bar [m], in [50, 1000].
    demand_scale : float
        Background demand multiplier [-], in [0.1, 2].
    direction : str
        ``"eb"`` (peak direction) or ``"wb"``.
    trip_budget_s : float
        Simulated time allowed after the last release of a run [s], in [300, 7200].
    """

    n_vehicles: int = 50
    seed: int = 0
    batch_size: int = 5
    spacing_s: float = 120.0
    jitter_s: float = 60.0
    warmup_s: float = 300.0
    comm_range_m: float = 500.0
    demand_scale: float = 1.0
    direction: str = "eb"
    trip_budget_s: float = 1500.0

    def __post_init__(self):
        for name, lo, hi, unit in (("n_vehicles", 1, 200, "-"), ("seed", 0, 1_000_000, "-"),
                                   ("batch_size", 1, 20, "-")):
            val = getattr(self, name)
            if isinstance(val, bool) or int(val) != val:
                raise ParameterError(f"{name}: expected an integer, got {val!r}")
            check_range(name, int(val), lo, hi, unit)
            object.__setattr__(self, name, int(val))
        for name, lo, hi, unit in (("spacing_s", 30.0, 600.0, "s"), ("jitter_s", 0.0, 600.0, "s"),
                                   ("warmup_s", 0.0, 3600.0, "s"), ("comm_range_m", 50.0, 1000.0, "m"),
                                   ("demand_scale", 0.1, 2.0, "-"), ("trip_budget_s", 300.0, 7200.0, "s")):
            val = getattr(self, name)
            check_range(name, val, lo, hi, unit)
            object.__setattr__(self, name, float(val))
        if self.direction not in ("eb", "wb"):
            raise ParameterError(f"direction must be 'eb' or 'wb', got {self.direction!r}")

    def sumo_seed(self, batch: int) -> int:
        """SUMO seed of batch ``batch`` [-]."""
        return self.seed * 1000 + int(batch)


def release_schedule(cfg: CorridorConfig) -> pd.DataFrame:
    """Release time and lane of every vehicle.

    Returns
    -------
    pandas.DataFrame
        ``vehicle_id`` (``veh_000`` ...), ``index``, ``batch``, ``slot``, ``sumo_seed``,
        ``release_s`` (absolute time in its batch's runs) [s] and ``lane`` (0 right, 1 left).
        The first ``k`` rows are the same for every ``n_vehicles >= k``.
    """
    rng = np.random.default_rng(cfg.seed)
    rows = []
    for i in range(cfg.n_vehicles):
        b, j = divmod(i, cfg.batch_size)
        rel = cfg.warmup_s + j * cfg.spacing_s + float(rng.uniform(0.0, cfg.jitter_s)) if cfg.jitter_s > 0 else \
            cfg.warmup_s + j * cfg.spacing_s
        lane = int(rng.integers(0, 2))
        rows.append(dict(vehicle_id=f"veh_{i:03d}", index=i, batch=b, slot=j, sumo_seed=cfg.sumo_seed(b),
                         release_s=round(rel, 1), lane=lane))
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------------------------
# Co-simulation
# --------------------------------------------------------------------------------------------


@dataclass
class VehicleRun:
    """One vehicle's run (eco or baseline twin) as recorded during the co-simulation.

    Attributes
    ----------
    vehicle_id : str
    mode : str
        ``"eco"`` or ``"baseline"``.
    trajectory : pandas.DataFrame
        The 0.1-s frames of :meth:`CorridorSimulation.trajectory` (``t_s, pos_m, v_mps,
        v_cmd_mps, override, lane_id``).
    crossings : list of dict
        One per stop bar (:data:`CROSSING_COLUMNS`).
    plans, predictions : list of dict
        Plans made and first queue prediction per approach (eco runs only).
    """

    vehicle_id: str
    mode: str
    trajectory: pd.DataFrame
    crossings: list = field(default_factory=list)
    plans: list = field(default_factory=list)
    predictions: list = field(default_factory=list)


@dataclass
class _Approach:
    tls_id: str
    plan: object = None
    pos0_m: float = 0.0
    t_plan_s: float = -math.inf
    n_plans: int = 0
    window: tuple = (math.nan, math.nan)
    handed_over: bool = False


class _CrossingTracker:
    """Detects stop-bar crossings of tracked vehicles from the change of their next light."""

    def __init__(self, sim, mode: str):
        self.sim, self.mode = sim, mode
        self.last: dict[str, tuple] = {}
        self.rows: dict[str, list] = {}

    def update(self, vid: str, st, now: float, info: dict | None = None) -> None:
        prev = self.last.get(vid)
        cur = (st.tls_id, st.link_index, st.dist_to_stop_m, now)
        if prev is not None and prev[0] is not None and prev[0] != st.tls_id:
            tls, link, dist_prev, t_prev = prev
            # read after the step that moved the vehicle across: the state used in that step
            state = self.sim.signal_state(tls)[link]
            v = st.speed_mps
            t_cross = min(now, t_prev + dist_prev / max(v, 0.1))
            row = dict(vehicle_id=vid, run=self.mode, tls_id=tls, link_index=int(link), t_cross_s=round(t_cross, 2),
                       v_cross_mps=v, signal_state=state, profile_type="", window_start_s=math.nan,
                       window_end_s=math.nan, planned_arrival_s=math.nan, sumo_drove=True)
            if info and info.get(tls):
                row.update(info[tls])
            self.rows.setdefault(vid, []).append(row)
        self.last[vid] = cur


class EcoDriver:
    """Plans and commands the eco vehicles' approaches (paper §II + §IV-A) inside a running sim.

    Parameters
    ----------
    sim : CorridorSimulation
        The running simulation.
    comm_range_m : float
        Planning starts at this distance from the stop bar [m].
    queue_params : QueueModelParams, optional
        Queue predictor parameters; ``sat_headway_s`` is the headway ``h`` of the plan.
    """

    def __init__(self, sim, comm_range_m: float = 500.0, queue_params=None):
        from hevptm.formulations.params import load_plant
        from hevptm.solvers.traffic import QueueModelParams

        self.sim = sim
        self.comm_range_m = float(comm_range_m)
        self.qp = queue_params or QueueModelParams()
        self.plant = load_plant()
        self.active: dict[str, _Approach] = {}
        self.done: set[tuple[str, str]] = set()
        self.plans: dict[str, list] = {}
        self.predictions: dict[str, list] = {}
        self.crossing_info: dict[str, dict] = {}
        self.commanded: dict[str, float | None] = {}
        self._watch: list[dict] = []
        self.solve_time_s = 0.0
        self.n_plans = 0

    # -- commands --------------------------------------------------------------------------------
    def _command(self, vid: str, v: float | None) -> None:
        if v is None and self.commanded.get(vid) is None:
            return
        if v is not None:
            v = round(float(min(max(v, 0.0), 40.0)), 3)
            if self.commanded.get(vid) == v:
                return
        self.sim.command_speed(vid, v)
        self.commanded[vid] = v

    def _handover(self, vid: str, ap: _Approach) -> None:
        """End the approach's plan before the stop bar: SUMO drives until the next range."""
        ap.handed_over, ap.plan = True, None
        info = self.crossing_info.get(vid, {}).get(ap.tls_id)
        if info is not None:
            info["sumo_drove"] = True
        self._command(vid, None)

    def _plan(self, vid: str, st, ap: _Approach, reason: str) -> None:
        from hevptm.formulations.speed_profile import plan_approach

        import libsumo

        sim, now = self.sim, st.t_s
        v_lim = float(libsumo.lane.getMaxSpeed(st.lane_id))
        h = self.qp.sat_headway_s
        try:
            pred = sim.predict_queue(vid, self.qp)
            plan = plan_approach(min(max(st.speed_mps, 0.0), v_lim), st.dist_to_stop_m,
                                 pred.window_start_s - h, max(pred.window_end_s, pred.window_start_s - h),
                                 now, v_lim, h, plant=self.plant)
        except ValueError as exc:  # SPaT horizon or planner input: hand the approach to SUMO
            self.crossing_info.setdefault(vid, {})[st.tls_id] = dict(profile_type="none", sumo_drove=True)
            self._handover(vid, ap)
            self.plans.setdefault(vid, []).append(dict(
                vehicle_id=vid, tls_id=st.tls_id, t_plan_s=now, reason=reason, dist_m=st.dist_to_stop_m,
                v0_mps=st.speed_mps, profile_type="none", message=f"no plan, SUMO drives: {exc}"))
            return
        self.n_plans += 1
        self.solve_time_s += plan.solve_time_s
        ap.plan, ap.pos0_m, ap.t_plan_s, ap.n_plans = plan, st.pos_route_m, now, ap.n_plans + 1
        ap.window = (pred.window_start_s, pred.window_end_s)
        self.plans.setdefault(vid, []).append(dict(
            vehicle_id=vid, tls_id=st.tls_id, t_plan_s=now, reason=reason, dist_m=st.dist_to_stop_m,
            v0_mps=st.speed_mps, window_start_s=pred.window_start_s, window_end_s=pred.window_end_s,
            queue_forms=pred.queue_forms, profile_type=plan.profile_type, t_arr_s=now + plan.t_arr_s,
            v_arrival_mps=plan.v_arrival_mps, solver_status=plan.solver_status, solve_time_s=plan.solve_time_s,
            message=plan.message))
        self.crossing_info.setdefault(vid, {})[st.tls_id] = dict(
            profile_type=plan.profile_type, window_start_s=pred.window_start_s, window_end_s=pred.window_end_s,
            planned_arrival_s=now + plan.t_arr_s, sumo_drove=False)
        if reason == "range":
            row = dict(vehicle_id=vid, tls_id=st.tls_id, t0_s=now, front_id=pred.front_id,
                       queue_pred=pred.queue_forms, t3_pred_s=pred.t3_s, front_cross_pred_s=pred.front_cross_s,
                       front_cross_act_s=math.nan, status="no_front" if pred.front_id is None else "unresolved")
            self.predictions.setdefault(vid, []).append(row)
            if pred.front_id is not None:
                self._watch.append(row)

    @staticmethod
    def _v_min(st) -> float:
        """Minimum cruise speed on the vehicle's lane (paper §IV-A: 70 % of the limit) [m/s]."""
        import libsumo

        from hevptm.formulations.speed_profile import MIN_CRUISE_FRAC

        return MIN_CRUISE_FRAC * float(libsumo.lane.getMaxSpeed(st.lane_id))

    # -- per step -------------------------------------------------------------------------------
    def update(self, vid: str, st) -> None:
        """Plan/command one eco vehicle for the next step, given its :class:`EcoState` ``st``."""
        now = st.t_s
        ap = self.active.get(vid)
        if ap is not None and ap.tls_id != st.tls_id:  # crossed the stop bar
            del self.active[vid]
            ap = None
            self._command(vid, None)
        if st.tls_id is None:
            self._command(vid, None)
            return
        if ap is None:
            key = (vid, st.tls_id)
            if (key in self.done or st.dist_to_stop_m > self.comm_range_m or st.lane_id.startswith(":")
                    or st.dist_to_stop_m < MIN_PLAN_DIST_M):
                return
            self.done.add(key)
            ap = self.active[vid] = _Approach(st.tls_id)
            self._plan(vid, st, ap, "range")
        if ap.handed_over or ap.plan is None:
            return
        plan = ap.plan
        t_rel = now - plan.t_start_s
        if t_rel >= plan.t_arr_s - 1e-9:
            self._handover(vid, ap)  # plan ran out before the stop bar
            return
        v_min = self._v_min(st)
        can_replan = (ap.n_plans < MAX_REPLANS and now - ap.t_plan_s >= REPLAN_MIN_GAP_S
                      and st.dist_to_stop_m > MIN_PLAN_DIST_M and st.speed_mps >= v_min
                      and not st.lane_id.startswith(":"))
        if plan.profile_type == "stop":
            # A stop ends when the vehicle stands (behind the queue or at the bar) or the window
            # opens; then SUMO drives (waits for green, follows the discharging queue), unless the
            # vehicle is still fast enough to re-plan an approach without stopping.
            if st.speed_mps < STOP_SPEED_MPS or now >= ap.window[0]:
                if can_replan and now >= ap.window[0]:
                    self._plan(vid, st, ap, "window open")
                    if ap.plan is not None and ap.plan.profile_type == "stop":
                        ap.plan = None
                else:
                    ap.plan = None
                if ap.plan is None:
                    self._handover(vid, ap)
                    return
        elif can_replan:
            from hevptm.formulations.speed_profile import profile_distance

            lag = float(profile_distance(plan.params, t_rel)) - (st.pos_route_m - ap.pos0_m)
            if lag > REPLAN_LAG_M:
                self._plan(vid, st, ap, f"lag {lag:.0f} m")
                if ap.plan is None:
                    return
        plan = ap.plan
        t_rel = now - plan.t_start_s
        self._command(vid, float(plan.speed_mps(t_rel + self.sim.step_s)))

    def watch_fronts(self, now: float) -> None:
        """Follow the front vehicles of the first predictions until they cross their stop bar."""
        import libsumo

        still = []
        for row in self._watch:
            try:
                nxt = libsumo.vehicle.getNextTLS(row["front_id"])
            except libsumo.TraCIException:
                row["status"] = "front_lost"
                continue
            if not nxt or nxt[0][0] != row["tls_id"]:
                row["status"], row["front_cross_act_s"] = "ok", now
                continue
            still.append(row)
        self._watch = still


def simulate_batch(sumo_seed: int, releases: list[tuple[str, float, int]], mode: str,
                   cfg: CorridorConfig | None = None, progress: bool = False) -> tuple[dict[str, VehicleRun], dict]:
    """Run one corridor simulation with a batch of eco vehicles (``mode="eco"``) or their twins.

    Parameters
    ----------
    sumo_seed : int
        SUMO seed [-], >= 0.
    releases : list of (vehicle_id, release_s, lane)
        Release times [s] and entry lanes (0, 1).
    mode : {"eco", "baseline"}
        ``"eco"``: vehicles follow their plans (:class:`EcoDriver`); ``"baseline"``: SUMO drives.
    cfg : CorridorConfig, optional
        Direction, communication range, demand scale, warm-up and trip budget.

    Returns
    -------
    (runs, stats)
        ``{vehicle_id: VehicleRun}`` and ``{sim_time_s, wall_s, plans, plan_solve_s}``.

    Raises
    ------
    hevptm.solvers.traffic.GridlockError, SimulationTimeLimitError
        The run jammed, or a vehicle did not finish within ``trip_budget_s`` of the last release.
    """
    from hevptm.solvers.traffic import CorridorSimulation

    if mode not in ("eco", "baseline"):
        raise ValueError(f"mode must be 'eco' or 'baseline', got {mode!r}")
    cfg = cfg or CorridorConfig(n_vehicles=max(1, len(releases)))
    t_wall = time.perf_counter()
    cap = max(r[1] for r in releases) + cfg.trip_budget_s
    RUN_COUNTER.append((mode, int(sumo_seed)))
    with CorridorSimulation(seed=int(sumo_seed), max_time_s=cap, demand_scale=cfg.demand_scale) as sim:
        for vid, rel, lane in releases:
            sim.release_eco(vid, float(rel), lane=int(lane), direction=cfg.direction)
        driver = EcoDriver(sim, cfg.comm_range_m) if mode == "eco" else None
        tracker = _CrossingTracker(sim, mode)
        ids = [r[0] for r in releases]
        first = min(r[1] for r in releases)
        sim.run_until(math.floor(first / sim.step_s) * sim.step_s)
        while not all(sim.has_arrived(v) for v in ids):
            sim.step()
            now = sim.time_s
            for vid in sim.eco_ids():
                st = sim.eco_state(vid)
                tracker.update(vid, st, now, driver.crossing_info.get(vid) if driver else None)
                if driver is not None:
                    driver.update(vid, st)
            if driver is not None:
                driver.watch_fronts(now)
            if progress and int(now * 10) % 3000 == 0:
                print(f"  {mode} seed {sumo_seed}: t = {now:.0f} s", flush=True)
        runs = {}
        for vid in ids:
            runs[vid] = VehicleRun(
                vid, mode, sim.trajectory(vid), tracker.rows.get(vid, []),
                driver.plans.get(vid, []) if driver else [], driver.predictions.get(vid, []) if driver else [])
        stats = dict(sim_time_s=sim.time_s, wall_s=time.perf_counter() - t_wall,
                     plans=driver.n_plans if driver else 0, plan_solve_s=driver.solve_time_s if driver else 0.0)
    return runs, stats


# --------------------------------------------------------------------------------------------
# Trace processing and scoring
# --------------------------------------------------------------------------------------------


def count_stops(v_mps, stop_mps: float = STOP_SPEED_MPS, go_mps: float = GO_SPEED_MPS) -> int:
    """Number of stops in a speed series: drops below ``stop_mps`` after being above ``go_mps``.

    Parameters
    ----------
    v_mps : array
        Speeds [m/s] (any uniform step).
    stop_mps, go_mps : float
        Hysteresis thresholds [m/s], ``stop_mps < go_mps``.
    """
    stopped, n = False, 0
    for v in np.asarray(v_mps, dtype=float):
        if not stopped and v < stop_mps:
            stopped, n = True, n + 1
        elif stopped and v > go_mps:
            stopped = False
    return n


def trace_1s(traj: pd.DataFrame) -> pd.DataFrame:
    """1-s trace of a 0.1-s trajectory, for scoring and saving.

    Returns
    -------
    pandas.DataFrame
        ``t_s`` (from 0) [s] and ``v_mps`` [m/s] from :func:`resample_trace` (linear), plus
        ``t_abs_s`` (simulation time) [s], ``pos_m`` [m], ``v_cmd_mps`` (command at that second,
        NaN when SUMO drives) [m/s] and ``override`` (any override in the following second).
    """
    t = traj["t_s"].to_numpy(float)
    tr = resample_trace(t, traj["v_mps"].to_numpy(float))
    t_abs = tr["t_s"].to_numpy() + t[0]
    tr["t_abs_s"] = t_abs
    tr["pos_m"] = np.interp(t_abs, t, traj["pos_m"].to_numpy(float))
    idx = np.clip(np.searchsorted(t, t_abs - 1e-6), 0, len(t) - 1)
    tr["v_cmd_mps"] = traj["v_cmd_mps"].to_numpy(float)[idx]
    sec = np.floor((t - t[0]) + 1e-6).astype(int)
    ov = pd.Series(traj["override"].to_numpy(bool)).groupby(sec).any()
    tr["override"] = ov.reindex(range(len(tr)), fill_value=False).to_numpy().astype(int)
    return tr


def score_trace(trace: pd.DataFrame) -> dict:
    """Score a 1-s speed trace with the plant simulator (Stage I setting of the paper §V).

    Runs :func:`hevptm.solvers.simulate.simulate` with ``ConstantSetpointAC()`` (26 °C) and
    ``RuleBasedSplit()``; returns the simulator's summary (``energy_equiv_mj`` [MJ],
    ``fuel_g`` [g], ``soc_end_pct`` [%], ...).
    """
    res = simulate(trace[["t_s", "v_mps"]], ConstantSetpointAC(), RuleBasedSplit())
    return res.summary


def _override_episodes(vid: str, traj: pd.DataFrame, crossings: list) -> list[dict]:
    """Contiguous runs of overridden 0.1-s frames, with the largest speed deficit and the light."""
    ov = traj["override"].to_numpy(bool)
    if not ov.any():
        return []
    t = traj["t_s"].to_numpy(float)
    deficit = (traj["v_cmd_mps"] - traj["v_mps"]).to_numpy(float)
    edges = np.flatnonzero(np.diff(np.r_[0, ov.astype(int), 0]))
    cross_t = [(c["t_cross_s"], c["tls_id"]) for c in crossings]
    out = []
    for a, b in zip(edges[::2], edges[1::2]):
        tls = next((k for tc, k in cross_t if tc >= t[a]), "")
        out.append(dict(vehicle_id=vid, t_start_s=t[a], t_end_s=t[b - 1], duration_s=round((b - a) * 0.1, 1),
                        max_deficit_mps=float(np.nanmax(deficit[a:b])), tls_id=tls))
    return out


def _vehicle_record(meta: dict, eco: VehicleRun, base: VehicleRun, out_dir: Path | None) -> dict:
    """Resample, save, read back and score one vehicle's pair of traces; the per-vehicle record."""
    vid = meta["vehicle_id"]
    traces = {}
    for run in (base, eco):
        tr = trace_1s(run.trajectory)
        if out_dir is not None:
            path = out_dir / "traces" / f"{vid}_{run.mode}.csv"
            write_csv(path, tr)
            tr = pd.read_csv(path)  # score exactly what is saved
        traces[run.mode] = tr
    sb, se = score_trace(traces["baseline"]), score_trace(traces["eco"])
    tt_b = len(base.trajectory) * 0.1
    tt_e = len(eco.trajectory) * 0.1
    overrides = _override_episodes(vid, eco.trajectory, eco.crossings)
    row = dict(
        vehicle_id=vid, batch=meta["batch"], sumo_seed=meta["sumo_seed"], release_s=meta["release_s"],
        lane=meta["lane"], depart_s=float(eco.trajectory["t_s"].iloc[0]),
        baseline_fuel_g=sb["fuel_g"], eco_fuel_g=se["fuel_g"],
        fuel_saving_pct=100.0 * (sb["fuel_g"] - se["fuel_g"]) / sb["fuel_g"] if sb["fuel_g"] > 0 else math.nan,
        baseline_energy_mj=sb["energy_equiv_mj"], eco_energy_mj=se["energy_equiv_mj"],
        saving_pct=100.0 * (sb["energy_equiv_mj"] - se["energy_equiv_mj"]) / sb["energy_equiv_mj"],
        baseline_soc_end_pct=sb["soc_end_pct"], eco_soc_end_pct=se["soc_end_pct"],
        baseline_travel_time_s=round(tt_b, 1), eco_travel_time_s=round(tt_e, 1),
        travel_time_change_pct=100.0 * (tt_e - tt_b) / tt_b,
        baseline_distance_m=sb["distance_m"], eco_distance_m=se["distance_m"],
        baseline_stops=count_stops(base.trajectory["v_mps"]), eco_stops=count_stops(eco.trajectory["v_mps"]),
        overrides=len(overrides), override_s=round(sum(o["duration_s"] for o in overrides), 1),
        plans=len(eco.plans),
        profiles="/".join(c.get("profile_type") or "-" for c in eco.crossings),
        eco_red_crossings=sum(c["signal_state"] == "r" for c in eco.crossings),
        baseline_red_crossings=sum(c["signal_state"] == "r" for c in base.crossings),
    )
    preds = []
    for p in eco.predictions:
        p = dict(p)
        ok = p["status"] == "ok"
        p["t3_err_s"] = p["t3_pred_s"] - p["front_cross_act_s"] if ok and p["queue_pred"] else math.nan
        p["cross_err_s"] = p["front_cross_pred_s"] - p["front_cross_act_s"] if ok else math.nan
        preds.append(p)
    return dict(row=row, crossings=base.crossings + eco.crossings, overrides=overrides, plans=eco.plans,
                predictions=preds, traces=traces)


def one_vehicle_traces(seed: int, release_s: float, lane: int, direction: str = "eb",
                       comm_range_m: float = 500.0, demand_scale: float = 1.0):
    """One eco vehicle and its baseline twin, alone in the background traffic, at 1 s.

    Runs two corridor simulations with SUMO seed ``seed`` (eco, then baseline) and resamples both
    trajectories to 1 s.

    Parameters
    ----------
    seed : int
        SUMO seed [-], >= 0.
    release_s : float
        Release time [s], in [0, 3600] (>= 300 s lets the background traffic build up).
    lane : int
        Entry lane, 0 (right) or 1 (left).
    direction : str
        ``"eb"`` or ``"wb"``.
    comm_range_m : float
        Planning range [m].
    demand_scale : float
        Background demand multiplier [-].

    Returns
    -------
    (baseline_trace, eco_trace, info)
        Two frames with ``t_s`` (from 0), ``v_mps`` and the extra columns of :func:`trace_1s`;
        ``info`` is the per-vehicle row of ``vehicles.csv`` plus ``crossings``, ``overrides``,
        ``plans`` and ``predictions`` (lists of dicts).
    """
    if isinstance(seed, bool) or int(seed) != seed:
        raise ParameterError(f"seed: expected an integer, got {seed!r}")
    check_range("seed", int(seed), 0, 2_000_000_000, "-")
    check_range("release_s", release_s, 0.0, 3600.0, "s")
    if lane not in (0, 1):
        raise ParameterError(f"lane must be 0 or 1, got {lane!r}")
    cfg = CorridorConfig(n_vehicles=1, direction=direction, comm_range_m=comm_range_m, demand_scale=demand_scale)
    rel = [("veh", float(release_s), int(lane))]
    eco, _ = simulate_batch(int(seed), rel, "eco", cfg)
    base, _ = simulate_batch(int(seed), rel, "baseline", cfg)
    meta = dict(vehicle_id="veh", batch=0, sumo_seed=int(seed), release_s=float(release_s), lane=int(lane))
    rec = _vehicle_record(meta, eco["veh"], base["veh"], None)
    info = dict(rec["row"], crossings=rec["crossings"], overrides=rec["overrides"], plans=rec["plans"],
                predictions=rec["predictions"])
    return rec["traces"]["baseline"], rec["traces"]["eco"], info


# --------------------------------------------------------------------------------------------
# Study
# --------------------------------------------------------------------------------------------


def add_corridor_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add the ``hevptm corridor`` options (``--out`` is added by the CLI)."""
    d = CorridorConfig()
    parser.add_argument("--vehicles", type=int, default=d.n_vehicles, help="eco vehicles, 1-200 (default 50)")
    parser.add_argument("--seed", type=int, default=d.seed, help="study seed, 0-1e6 (default 0)")
    parser.add_argument("--batch-size", type=int, default=d.batch_size,
                        help="eco vehicles per pair of SUMO runs (default 5)")
    parser.add_argument("--spacing", type=float, default=d.spacing_s,
                        help="release spacing within a batch [s] (default 120)")
    parser.add_argument("--jitter", type=float, default=d.jitter_s, help="random release offset [s] (default 60)")
    parser.add_argument("--warmup", type=float, default=d.warmup_s, help="background warm-up [s] (default 300)")
    parser.add_argument("--comm-range", type=float, default=d.comm_range_m,
                        help="communication (planning) range [m] (default 500)")
    parser.add_argument("--demand-scale", type=float, default=d.demand_scale,
                        help="background demand multiplier (default 1)")
    parser.add_argument("--direction", choices=("eb", "wb"), default=d.direction, help="eco direction (default eb)")
    parser.add_argument("--no-plot", action="store_true", help="skip the figures")
    return parser


def _config(args) -> tuple[CorridorConfig, bool]:
    a = vars(args) if isinstance(args, argparse.Namespace) else dict(args)
    keymap = dict(vehicles="n_vehicles", batch_size="batch_size", spacing="spacing_s", jitter="jitter_s",
                  warmup="warmup_s", comm_range="comm_range_m", demand_scale="demand_scale", seed="seed",
                  direction="direction")
    kw = {keymap[k]: v for k, v in a.items() if k in keymap and v is not None}
    kw.update({k: v for k, v in a.items() if k in CorridorConfig.__dataclass_fields__ and v is not None})
    return CorridorConfig(**kw), bool(a.get("no_plot", False))


def _load_records(out: Path, ids) -> dict[str, dict]:
    recs = {}
    for vid in ids:
        p = out / "vehicles" / f"{vid}.json"
        if p.exists():
            recs[vid] = json.loads(p.read_text())
    return recs


def _write_tables(out: Path, recs: dict[str, dict]) -> pd.DataFrame:
    order = sorted(recs)
    veh = pd.DataFrame([recs[v]["row"] for v in order], columns=VEHICLE_COLUMNS)
    write_csv(out / "vehicles.csv", veh)
    for name, key, cols in (("crossings.csv", "crossings", CROSSING_COLUMNS),
                            ("overrides.csv", "overrides", OVERRIDE_COLUMNS),
                            ("plans.csv", "plans", PLAN_COLUMNS),
                            ("queue_predictions.csv", "predictions", PREDICTION_COLUMNS)):
        rows = [r for v in order for r in recs[v][key]]
        write_csv(out / name, pd.DataFrame(rows, columns=cols))
    return veh


def _summary(cfg: CorridorConfig, veh: pd.DataFrame, recs: dict, failed: dict) -> dict:
    crossings = pd.DataFrame([r for v in recs.values() for r in v["crossings"]], columns=CROSSING_COLUMNS)
    preds = pd.DataFrame([r for v in recs.values() for r in v["predictions"]], columns=PREDICTION_COLUMNS)
    eco_x, base_x = crossings[crossings["run"] == "eco"], crossings[crossings["run"] == "baseline"]
    s = veh["saving_pct"]
    t3 = preds["t3_err_s"].dropna().abs()
    cr = preds["cross_err_s"].dropna().abs()
    profiles = eco_x["profile_type"].replace("", "none").value_counts().to_dict()
    return {
        "vehicles": int(len(veh)),
        "mean_saving_pct": float(s.mean()),
        "max_saving_pct": float(s.max()),
        "min_saving_pct": float(s.min()),
        "median_saving_pct": float(s.median()),
        "n_negative": int((s < 0).sum()),
        "mean_fuel_saving_pct": float(veh["fuel_saving_pct"].mean()),
        "mean_travel_time_change_pct": float(veh["travel_time_change_pct"].mean()),
        "mean_stops_baseline": float(veh["baseline_stops"].mean()),
        "mean_stops_eco": float(veh["eco_stops"].mean()),
        "vehicles_fewer_stops": int((veh["eco_stops"] < veh["baseline_stops"]).sum()),
        "vehicles_more_stops": int((veh["eco_stops"] > veh["baseline_stops"]).sum()),
        "eco_crossings": int(len(eco_x)),
        "eco_red_crossings": int((eco_x["signal_state"] == "r").sum()),
        "eco_yellow_crossings": int((eco_x["signal_state"] == "y").sum()),
        "baseline_red_crossings": int((base_x["signal_state"] == "r").sum()),
        "baseline_yellow_crossings": int((base_x["signal_state"] == "y").sum()),
        "eco_profiles_at_crossings": {str(k): int(v) for k, v in profiles.items()},
        "mean_overrides_per_vehicle": float(veh["overrides"].mean()),
        "mean_override_s_per_vehicle": float(veh["override_s"].mean()),
        "queue_predictions": int(len(preds)),
        "queue_predictions_resolved": int((preds["status"] == "ok").sum()),
        "queue_t3_mae_s": float(t3.mean()) if len(t3) else math.nan,
        "queue_t3_p95_s": float(t3.quantile(0.95)) if len(t3) else math.nan,
        "queue_cross_mae_s": float(cr.mean()) if len(cr) else math.nan,
        "queue_cross_p95_s": float(cr.quantile(0.95)) if len(cr) else math.nan,
        "failed_batches": {str(k): v for k, v in failed.items()},
        "paper": PAPER,
        "config": asdict(cfg),
    }


def plot_savings(veh: pd.DataFrame, path: Path) -> Path:
    """Bar chart of the equivalent-energy saving per vehicle (as the paper's Fig. 6)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(10, 3.6))
    s = veh["saving_pct"].to_numpy()
    x = np.arange(1, len(s) + 1)
    ax.bar(x, s, color=np.where(s >= 0, "tab:gray", "tab:red"), width=0.8)
    ax.axhline(float(np.mean(s)), color="tab:blue", lw=1.2, ls="--", label=f"mean {np.mean(s):.1f} %")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("vehicle")
    ax.set_ylabel("energy saving [%]")
    ax.set_title("Stage I: equivalent-energy saving of eco-driving vs baseline twin "
                 "(A/C 26 °C set-point, rule-based split)")
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_example(base_tr: pd.DataFrame, eco_tr: pd.DataFrame, path: Path, title: str = "") -> Path:
    """Speed, SOC and engine speed of one vehicle, baseline vs eco (as the paper's Fig. 7)."""
    from hevptm.studies.plots import plot_timeseries

    runs = {}
    for name, tr in (("baseline (SUMO driver)", base_tr), ("eco-driving (Stage I)", eco_tr)):
        runs[name] = simulate(tr[["t_s", "v_mps"]], ConstantSetpointAC(), RuleBasedSplit()).timeseries
    panels = [("v_mps", "speed [m/s]"), ("soc_pct", "SOC [%]"), ("eng_speed_rpm", "engine speed [rpm]")]
    return plot_timeseries(runs, path, title=title, panels=panels)


def _report(summary: dict, veh: pd.DataFrame) -> str:
    p = summary["paper"]
    cmp = pd.DataFrame([
        dict(figure="mean saving [%]", this_study=summary["mean_saving_pct"], paper=p["mean_saving_pct"]),
        dict(figure="max saving [%]", this_study=summary["max_saving_pct"], paper=p["max_saving_pct"]),
        dict(figure="vehicles worse", this_study=summary["n_negative"], paper=p["n_negative"]),
        dict(figure="vehicles", this_study=summary["vehicles"], paper=p["vehicles"]),
    ])
    cols = ["vehicle_id", "release_s", "lane", "baseline_energy_mj", "eco_energy_mj", "saving_pct",
            "baseline_travel_time_s", "eco_travel_time_s", "baseline_stops", "eco_stops", "overrides", "profiles"]
    return ("# Corridor study (Stage I)\n\n" + markdown_table(cmp) +
            f"\nStops per vehicle: baseline {summary['mean_stops_baseline']:.2f}, eco {summary['mean_stops_eco']:.2f}; "
            f"eco crossings on red: {summary['eco_red_crossings']} of {summary['eco_crossings']}; "
            f"mean travel-time change {summary['mean_travel_time_change_pct']:+.1f} %.\n\n"
            + markdown_table(veh[cols]))


def run_corridor(args, out_dir) -> dict:
    """Run (or resume) the corridor study; returns the summary written to ``summary.json``.

    Parameters
    ----------
    args : argparse.Namespace or dict
        From :func:`add_corridor_arguments` (``vehicles, seed, batch_size, spacing, jitter,
        warmup, comm_range, demand_scale, direction, no_plot``) or a dict of those keys (or of
        :class:`CorridorConfig` field names).
    out_dir : path
        Output folder (see the module docstring).

    Returns
    -------
    dict
        ``summary.json``'s content plus ``batches_simulated``, ``vehicles_resumed`` and
        ``wall_s`` of this call.

    Raises
    ------
    ParameterError
        Out-of-range arguments (names the field and range), or ``out_dir`` holds a run with
        different arguments.
    """
    cfg, no_plot = _config(args)
    out = Path(out_dir)
    t_wall = time.perf_counter()
    cfg_path = out / "config.json"
    if cfg_path.exists():
        old = json.loads(cfg_path.read_text())
        if old != json.loads(json.dumps(asdict(cfg))):
            diff = {k: (old.get(k), v) for k, v in asdict(cfg).items() if old.get(k) != v}
            raise ParameterError(f"out_dir {out} holds a corridor run with different arguments {diff} "
                                 "(old, new); use another --out")
    out.mkdir(parents=True, exist_ok=True)
    write_json(cfg_path, asdict(cfg))
    sched = release_schedule(cfg)
    recs = _load_records(out, sched["vehicle_id"])
    failed_path = out / "failed_batches.json"
    failed = json.loads(failed_path.read_text()) if failed_path.exists() else {}
    n_batches = int(sched["batch"].max()) + 1
    resumed = len(recs)
    simulated = 0
    print(f"corridor: {cfg.n_vehicles} eco vehicles + twins in {n_batches} batch(es) of <= {cfg.batch_size}, "
          f"seed {cfg.seed}; {resumed} vehicle(s) already done in {out}", flush=True)
    from hevptm.solvers.traffic import TrafficError

    for b in range(n_batches):
        rows = sched[sched["batch"] == b]
        if all(v in recs for v in rows["vehicle_id"]) or str(b) in failed:
            continue
        seed_b = cfg.sumo_seed(b)
        rel = list(zip(rows["vehicle_id"], rows["release_s"], rows["lane"]))
        t_b = time.perf_counter()
        try:
            eco, st_e = simulate_batch(seed_b, rel, "eco", cfg)
            base, st_b = simulate_batch(seed_b, rel, "baseline", cfg)
        except TrafficError as exc:
            failed[str(b)] = f"{type(exc).__name__}: {exc}"
            write_json(failed_path, failed)
            print(f"  batch {b + 1}/{n_batches}: FAILED ({failed[str(b)]})", flush=True)
            continue
        simulated += 1
        for meta in rows.to_dict("records"):
            vid = meta["vehicle_id"]
            rec = _vehicle_record(meta, eco[vid], base[vid], out)
            rec.pop("traces")
            path = out / "vehicles" / f"{vid}.json"
            write_json(path, rec)
            recs[vid] = json.loads(path.read_text())  # the same as a resumed run reads
        veh = _write_tables(out, recs)
        done = veh[veh["vehicle_id"].isin(rows["vehicle_id"])]
        print(f"  batch {b + 1}/{n_batches} (SUMO seed {seed_b}): {len(done)} vehicle(s), saving "
              + ", ".join(f"{s:+.1f}" for s in done["saving_pct"]) + " %; "
              f"{st_e['sim_time_s']:.0f} s simulated twice in {time.perf_counter() - t_b:.1f} s wall "
              f"({st_e['plans']} plans, {st_e['plan_solve_s']:.1f} s IPOPT); "
              f"{len(recs)}/{cfg.n_vehicles} done", flush=True)
    if not recs:
        raise RuntimeError(f"corridor: no vehicle finished (failed batches: {failed})")
    veh = _write_tables(out, recs)
    summary = _summary(cfg, veh, recs, failed)
    if not no_plot:
        plot_savings(veh, out / "fig6_savings.png")
        ex = veh.iloc[int((veh["saving_pct"] - summary["mean_saving_pct"]).abs().argmin())]
        vid = ex["vehicle_id"]
        plot_example(pd.read_csv(out / "traces" / f"{vid}_baseline.csv"), pd.read_csv(out / "traces" / f"{vid}_eco.csv"),
                     out / "fig7_example.png",
                     title=f"{vid} (saving {ex['saving_pct']:.1f} %, closest to the mean): baseline vs eco-driving")
        summary["example_vehicle"] = vid
    write_json(out / "summary.json", summary)
    atomic_write_text(out / "report.md", _report(summary, veh))
    wall = time.perf_counter() - t_wall
    print(f"corridor: {summary['vehicles']} vehicles, saving mean {summary['mean_saving_pct']:.1f} %, "
          f"max {summary['max_saving_pct']:.1f} %, min {summary['min_saving_pct']:.1f} %, "
          f"{summary['n_negative']} worse; stops {summary['mean_stops_baseline']:.2f} -> {summary['mean_stops_eco']:.2f}; "
          f"eco red crossings {summary['eco_red_crossings']}; {wall:.0f} s wall", flush=True)
    return dict(summary, batches_simulated=simulated, vehicles_resumed=resumed, wall_s=wall)


if __name__ == "__main__":  # pragma: no cover
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_corridor_arguments(p)
    p.add_argument("--out", required=True)
    ns = p.parse_args()
    run_corridor(ns, ns.out)
