"""Stage I eco-driving controller over the whole corridor (paper §II + §IV-A, extended).

:class:`EcoDriver` drives the eco vehicles of a running
:class:`~hevptm.sim.sumo.CorridorSimulation` by commanding their speed every step.  It never
hands a vehicle back to SUMO's driver (which launches at its maximum acceleration): every moment
of the trip is one of

``approach``
    From entry into communication range (``comm_range_m`` before a stop bar, as in the paper):
    the queue ahead is predicted (:func:`~hevptm.formulations.queue.predict_queue`), the planner
    (:func:`~hevptm.control.speed_plan.plan_approach`) fits an Eq. (4) profile into the green
    window — earliest arrival ``t3 + h``, or the green's start plus ``h`` without a queue — or
    into a later green, and the plan's speed one step ahead is commanded.  A stop that would
    still be rolling when its window opens is planned as a slow-down no slower than that stop
    (``relax_rolling_stops``).  The plan is re-made when the vehicle falls behind it, when another
    vehicle comes to be ahead of it before the bar (a lane change: one cut in, or the front
    vehicle left), or when a ``stop`` is still running after its window has opened (or the queue
    ahead is seen moving on green).
``wait``
    Standing (after a stop, or held in a queue) while the movement shows red.
``depart``
    After a stop bar, after a stop, and whenever no plan runs (out of range, a plan that ended
    before the bar): an Eq. (4) departure profile
    (:func:`~hevptm.formulations.speed_profile.departure_params`) from the current speed to the
    cruise speed with the departure peak acceleration, then cruise; the cruise speed is capped
    by a slower leader close ahead.  A departure from a queue that would not reach the stop bar
    before the green ends uses a higher peak (up to the acceleration limit).  When traffic holds
    the vehicle below the profile, the profile restarts from the actual speed.

Every command is capped by the speed from which the vehicle can stop behind its leader at
``follow_decel_mps2`` (about the regeneration limit), rises at most at the acceleration limit,
and is an upper bound for SUMO, which keeps its safety checks (speed mode 31): the vehicle
follows its leader and **never crosses on red** — the plans aim at green windows only, and the
red-light check stops a vehicle that cannot make its window.

A stop that would creep (a slow vehicle far from its stop position, with no green it can reach)
is deferred: the vehicle departs towards the cruise speed and plans again every
``replan_min_gap_s`` until a normal stop — or a window — remains.

The settings are :class:`EcoDriveParams` (``data/corridor/ecodrive.yaml``), passed in by the
caller together with the queue-model constants, the driving limits and the plant.  The
controller talks to the simulation only through the methods of
:class:`~hevptm.sim.sumo.CorridorSimulation` it uses (``step_s``, ``command_speed``,
``predict_queue``, ``spat_for_vehicle``, ``leader_gap_m``), so a stand-in can drive it in tests.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path

from hevptm.formulations.params import PlantParams, Validated, load_section, param
from hevptm.formulations.queue import QueueModelParams, SpatHorizonError, arrival_windows
from hevptm.formulations.queue_errors import prediction_row
from hevptm.formulations.speed_profile import (
    ECODRIVE_FILE,
    DrivingLimits,
    ProfileInputError,
    ProfileParams,
    SpeedPlan,
    departure_params,
    min_stopping_distance_m,
    profile_distance,
    profile_speed,
)

from .information import check_info
from .speed_plan import HOLD_SPEED_MPS, plan_approach

__all__ = ["EcoDriveParams", "load_ecodrive_params", "EcoDriver", "approach_grade_rad", "PLAN_COLUMNS", "CONTROL_MODES", "follow_cap_mps",
           "shaped_command"]

#: One row per plan made (``EcoDriver.plans``).
PLAN_COLUMNS = ["vehicle_id", "tls_id", "t_plan_s", "reason", "dist_m", "v0_mps", "window_start_s",
                "window_end_s", "queue_forms", "profile_type", "t_arr_s", "v_arrival_mps", "solver_status",
                "solve_time_s", "message"]
#: What the controller does at a moment (recorded at every stop-bar crossing).
CONTROL_MODES = ("approach", "wait", "depart")
#: Car following of the comfort cap: standstill gap [m] (the vehicle type's minGap) and time gap [s]
#: (its tau).
_FOLLOW_MIN_GAP_M, _FOLLOW_TAU_S = 2.5, 1.0
#: Peak accelerations tried, as fractions between the departure peak and the limit, for a
#: departure that must clear the stop bar within its green.
_DEPARTURE_STEPS = (0.0, 0.25, 0.5, 0.75, 1.0)


@dataclass(frozen=True)
class EcoDriveParams(Validated):
    """Settings of the eco-driving controller (``data/corridor/ecodrive.yaml``, section ``ecodrive``).

    Attributes
    ----------
    cruise_speed_frac : float
        Cruise speed as a fraction of the lane's speed limit [-].
    departure_accel_mps2 : float
        Peak acceleration of a departure profile [m/s²].
    reanchor_tol_mps : float
        A departure profile restarts from the actual speed when the vehicle is held this far
        below it [m/s].
    replan_lag_m : float
        Re-plan an approach when the vehicle is this far behind its plan [m].
    replan_min_gap_s : float
        Minimum time between two plans of one approach [s].
    max_replans : int
        Plans per approach at most, the first included [-].
    min_plan_dist_m : float
        No planning closer than this to the stop bar [m].
    n_later_windows : int
        Later greens the planner tries when the predicted window cannot be made [-].
    energy_samples : int
        Fuel samples per trigonometric piece of a plan's fit [-].
    follow_gap_s : float
        A slower leader within this time gap caps the cruise speed [s].
    replan_window_shift_s : float
        When another vehicle comes to be ahead (a lane change), the approach is re-planned if the
        predicted window start moved by more than this [s].
    follow_decel_mps2 : float
        Deceleration with which the vehicle plans to stop behind its leader; its commands never
        exceed the speed that allows it (a comfort cap on every command) [m/s²].
    """

    SECTION = "ecodrive"
    cruise_speed_frac: float = param(0.5, 1.0, "-")
    departure_accel_mps2: float = param(0.1, 10.0, "m/s^2")
    reanchor_tol_mps: float = param(0.01, 5.0, "m/s")
    replan_lag_m: float = param(0.1, 1000.0, "m")
    replan_min_gap_s: float = param(0.1, 600.0, "s")
    max_replans: int = param(1, 100, "-")
    min_plan_dist_m: float = param(0.0, 1000.0, "m")
    n_later_windows: int = param(0, 10, "-")
    energy_samples: int = param(1, 1000, "-")
    follow_gap_s: float = param(0.0, 60.0, "s")
    follow_decel_mps2: float = param(0.1, 10.0, "m/s^2")
    replan_window_shift_s: float = param(0.0, 60.0, "s")


def load_ecodrive_params(path: str | Path | None = None, **overrides) -> EcoDriveParams:
    """Read :class:`EcoDriveParams` (default ``data/corridor/ecodrive.yaml``); ``overrides`` replace values."""
    return load_section(EcoDriveParams, path, ECODRIVE_FILE, **overrides)


def follow_cap_mps(sim, vehicle_id: str, speed_mps: float, decel_mps2: float) -> float:
    """Highest speed from which a vehicle stops behind its leader braking at ``decel_mps2`` [m/s].

    ``v² = v_lead² + 2 b (gap - s0 - tau v)`` with the leader's speed ``v_lead`` and the gap: the
    vehicle slows early and gently behind a slower vehicle (regenerating) instead of leaving the
    braking to SUMO's safe speed at its maximum deceleration.  ``inf`` without a leader in sight.

    Parameters
    ----------
    sim : CorridorSimulation (or a stand-in with ``leader_gap_m``)
    vehicle_id : str
    speed_mps : float
        The vehicle's speed [m/s].
    decel_mps2 : float
        Planned deceleration ``b`` [m/s²] (``EcoDriveParams.follow_decel_mps2``).
    """
    b = decel_mps2
    look = max(50.0, speed_mps ** 2 / (2.0 * b) + _FOLLOW_TAU_S * speed_mps + 30.0)
    lead, gap, v_lead = sim.leader_gap_m(vehicle_id, look)
    if lead is None:
        return math.inf
    room = gap - _FOLLOW_MIN_GAP_M - _FOLLOW_TAU_S * speed_mps
    return math.sqrt(max(v_lead * v_lead + 2.0 * b * max(room, 0.0), 0.0))


def shaped_command(v_mps: float, cap_mps: float, speed_mps: float, last_command_mps: float | None,
                   a_max_mps2: float, step_s: float) -> float:
    """The speed actually commanded for a wanted speed ``v_mps`` [m/s]: at most the comfort cap
    ``cap_mps`` (:func:`follow_cap_mps`), rising at most at ``a_max_mps2`` from the higher of the
    speed and the last command, within [0, 40] m/s, rounded to 1 mm/s (commands that do not change
    are not re-sent)."""
    rise = max(speed_mps, last_command_mps if last_command_mps is not None else speed_mps) + a_max_mps2 * step_s
    return round(float(min(max(min(v_mps, cap_mps, rise), 0.0), 40.0)), 3)


@dataclass
class _Vehicle:
    """Controller state of one eco vehicle."""

    tls_id: str | None = None          # light of the current approach (None: none yet / after the last)
    mode: str = "depart"
    plan: SpeedPlan | None = None
    pos0_m: float = 0.0
    t_plan_s: float = -math.inf
    n_plans: int = 0
    window: tuple = (math.nan, math.nan)
    planned: set = field(default_factory=set)   # lights whose approach was planned at range entry
    next_try_s: float = math.inf                # deferred stop: plan again at this time
    ramp: ProfileParams | None = None
    ramp_t0: float = 0.0
    ramp_target: float = math.nan
    ramp_peak: float | None = None               # departure peak for the current link (None: default)
    front_id: str | None = None                  # the front vehicle of the plan's prediction
    seen_green: bool | None = None               # info "none": the colour last seen (None: no signal seen)
    command: float | None = None
    cap: float = math.inf                        # comfortable car-following cap of this step
    speed: float = 0.0                           # speed at this step [m/s]


def approach_grade_rad(elevation_m, pos_m: float, d_stop_m: float) -> float:
    """The approach's mean road grade [rad]: the rise of the road from route distance ``pos_m`` [m] to
    the stop bar ``d_stop_m`` [m] ahead, over that distance (``elevation_m``: the road's elevation [m]
    at route distances [m]); what Stage I's fit takes (:mod:`~hevptm.formulations.speed_profile`,
    *Road grade*)."""
    if d_stop_m <= 0.0:
        return 0.0
    return (float(elevation_m(pos_m + d_stop_m)) - float(elevation_m(pos_m))) / d_stop_m


class EcoDriver:
    """Plans and commands the eco vehicles' speeds inside a running simulation.

    Parameters
    ----------
    sim : CorridorSimulation
        The running simulation.
    comm_range_m : float
        Planning of an approach starts at this distance from the stop bar [m].
    params : EcoDriveParams
        Controller settings.
    queue_params : QueueModelParams
        Queue predictor constants; ``sat_headway_s`` is the headway ``h`` of the plan.
    limits : DrivingLimits
        Acceleration, deceleration, jerk and minimum-cruise limits of every profile; its speed
        limit is replaced by each lane's.
    plant : PlantParams
        Plant of the planner's fuel objective.
    info : str
        Information level (:data:`~hevptm.control.information.INFO_LEVELS`): ``"full"`` (default)
        re-plans when the vehicle ahead changes (the queue prediction's front vehicle); ``"spat"``
        and ``"none"`` have no queue prediction and do not; ``"none"`` re-plans when the colour it
        sees turns from green while the vehicle can still stop.  What the controller is told comes
        from ``sim`` (:func:`~hevptm.control.information.information_view`).
    elevation_m : callable, optional
        The road's elevation [m] at route distances [m] (a user's network with grade:
        :meth:`hevptm.sim.network.EcoRoute.elevation_m`); each plan then takes the approach's mean
        grade to the stop bar (:func:`approach_grade_rad`).  None (default): a flat road, the plans
        of today.

    Attributes
    ----------
    plans : dict
        ``{vehicle_id: [row, ...]}`` (:data:`PLAN_COLUMNS`), every plan made.
    predictions : dict
        ``{vehicle_id: [row, ...]}`` (:data:`~hevptm.formulations.queue_errors.PREDICTION_COLUMNS`),
        the prediction made at the entry into range of each light.
    crossing_info : dict
        ``{vehicle_id: {tls_id: {...}}}``: the plan and control mode in force at each stop bar.
    control_s : float
        Wall time spent in :meth:`update` [s] (planning and commands).
    solve_time_s, n_plans : float, int
        Time in IPOPT [s] and plans made.
    """

    def __init__(self, sim, comm_range_m: float, params: EcoDriveParams, queue_params: QueueModelParams,
                 limits: DrivingLimits, plant: PlantParams, info: str = "full", elevation_m=None):
        self.sim = sim
        self.elevation_m = elevation_m
        self.info = check_info(info)
        self.comm_range_m = float(comm_range_m)
        self.p = params
        self.qp = queue_params
        self.limits = limits
        self.plant = plant
        self.state: dict[str, _Vehicle] = {}
        self.plans: dict[str, list] = {}
        self.predictions: dict[str, list] = {}
        self.crossing_info: dict[str, dict] = {}
        self.solve_time_s = 0.0
        self.control_s = 0.0
        self.n_plans = 0

    # -- commands --------------------------------------------------------------------------------
    def _follow_cap(self, vid: str, st) -> float:
        return follow_cap_mps(self.sim, vid, st.speed_mps, self.p.follow_decel_mps2)

    def _command(self, vid: str, v: float) -> None:
        """Command ``v``, within the comfort cap and rising at most at the acceleration limit."""
        vs = self.state[vid]
        v = shaped_command(v, vs.cap, vs.speed, vs.command, self.limits.a_max_mps2, self.sim.step_s)
        if vs.command != v:
            self.sim.command_speed(vid, v)
            vs.command = v

    def _limits(self, st) -> DrivingLimits:
        lim = self.limits
        return DrivingLimits(st.speed_limit_mps, lim.a_max_mps2, lim.b_max_mps2, lim.j_max_mps3, lim.min_cruise_frac)

    def _info(self, vid: str, tls: str | None, **kw) -> None:
        if tls is not None:
            self.crossing_info.setdefault(vid, {}).setdefault(tls, {}).update(kw)

    # -- departure and cruise ---------------------------------------------------------------------
    def _cruise_target(self, vid: str, st) -> float:
        """Cruise speed, capped by a slower leader within ``follow_gap_s`` (never below the current speed)."""
        target = self.p.cruise_speed_frac * st.speed_limit_mps
        look = max(self.p.follow_gap_s * max(st.speed_mps, 1.0), 20.0)
        lead, gap, v_lead = self.sim.leader_gap_m(vid, look)
        if lead is not None and v_lead < target:
            target = max(v_lead, min(st.speed_mps, target))
        return target

    def _depart(self, vid: str, st, a_peak: float | None = None) -> None:
        """Follow (or start) the departure profile to the cruise speed; cruise once there.

        The cruise speed is capped by a slower leader close ahead: the vehicle does not speed up
        only to brake behind it (SUMO's car following keeps the gap).
        """
        vs = self.state[vid]
        if vs.mode != "depart":
            vs.mode, vs.ramp = "depart", None
            self._info(vid, vs.tls_id, control="depart")
        now, target = st.t_s, self._cruise_target(vid, st)
        held = vs.command is not None and st.speed_mps < vs.command - self.p.reanchor_tol_mps
        if a_peak is not None:
            vs.ramp_peak = a_peak
        if vs.ramp is not None and (held or abs(target - vs.ramp_target) > self.p.reanchor_tol_mps
                                    or a_peak is not None):
            vs.ramp = None
        if vs.ramp is None:
            if st.speed_mps >= target - self.p.reanchor_tol_mps:
                self._command(vid, max(target, min(st.speed_mps, self.p.cruise_speed_frac * st.speed_limit_mps)))
                return
            vs.ramp = departure_params(st.speed_mps, target, vs.ramp_peak or self.p.departure_accel_mps2,
                                       self.limits.j_max_mps3)
            vs.ramp_t0, vs.ramp_target = now, target
        t_rel = now - vs.ramp_t0 + self.sim.step_s
        if t_rel >= vs.ramp.t_q_s:
            vs.ramp = None
            self._command(vid, target)
            return
        self._command(vid, float(profile_speed(t_rel, vs.ramp)))

    def _queue_moving(self, vid: str, st) -> bool:
        """The movement shows green and the vehicle ahead (if any before the stop bar) drives away."""
        spat = self.sim.spat_for_vehicle(vid)
        if spat is None or not spat.is_green:
            return False
        lead, gap, v_lead = self.sim.leader_gap_m(vid, max(st.dist_to_stop_m, 1.0))
        return lead is None or v_lead > st.speed_mps + self.p.reanchor_tol_mps

    def _launch_peak(self, vid: str, st) -> float | None:
        """Peak acceleration for a departure from a queue that must clear the bar in this green."""
        spat = self.sim.spat_for_vehicle(vid)
        if spat is None or not spat.is_green or not math.isfinite(st.dist_to_stop_m):
            return None
        _, g_end = spat.green_at_or_after(st.t_s)
        available = g_end - st.t_s - self.qp.sat_headway_s
        target = self.p.cruise_speed_frac * st.speed_limit_mps
        if available <= 0.0 or st.speed_mps >= target - 1e-3:
            return None
        lo, hi = self.p.departure_accel_mps2, max(self.limits.a_max_mps2, self.p.departure_accel_mps2)
        for frac in _DEPARTURE_STEPS:
            a = lo + frac * (hi - lo)
            ramp = departure_params(st.speed_mps, target, a, self.limits.j_max_mps3)
            if profile_distance(ramp, available) >= st.dist_to_stop_m:
                return a
        return hi

    # -- planning ---------------------------------------------------------------------------------
    def _plan(self, vid: str, st, reason: str) -> None:
        vs = self.state[vid]
        now, sim = st.t_s, self.sim
        lim = self._limits(st)
        h = self.qp.sat_headway_s
        row = dict(vehicle_id=vid, tls_id=st.tls_id, t_plan_s=now, reason=reason, dist_m=st.dist_to_stop_m,
                   v0_mps=st.speed_mps)
        try:
            pred = sim.predict_queue(vid, self.qp)
            spat = sim.spat_for_vehicle(vid)
            windows = arrival_windows(pred, spat, h, self.p.n_later_windows)  # h enters here, once
            v0 = min(max(st.speed_mps, 0.0), lim.v_limit_mps)
            # stop at the queue tail if the vehicle gets there before the queue starts moving, else at the bar
            x_tail = pred.eco_stop_pos_m
            reach_tail = now + 2.0 * (st.dist_to_stop_m - x_tail) / v0 if v0 > 0.0 else math.inf
            stop_at = st.dist_to_stop_m - x_tail if reach_tail < pred.eco_release_s else st.dist_to_stop_m
            stop_at = max(stop_at, min(st.dist_to_stop_m, self.p.min_plan_dist_m))
            grade = (0.0 if self.elevation_m is None else
                     approach_grade_rad(self.elevation_m, st.pos_route_m, st.dist_to_stop_m))
            plan = plan_approach(v0, st.dist_to_stop_m, *windows[0],
                                 now, lim.v_limit_mps, h, lim.a_max_mps2, lim.b_max_mps2, lim.j_max_mps3,
                                 lim.min_cruise_frac, plant=self.plant, n_energy_samples=self.p.energy_samples,
                                 later_windows=windows[1:],
                                 stop_dist_m=stop_at, relax_rolling_stops=True, grade_rad=grade)
        except (SpatHorizonError, ProfileInputError) as exc:  # depart/cruise, SUMO's checks keep it safe
            self.plans.setdefault(vid, []).append(dict(row, profile_type="none", message=f"no plan, departs: {exc}"))
            vs.plan = None
            self._info(vid, st.tls_id, profile_type="none")
            return
        if reason == "range":
            self.predictions.setdefault(vid, []).append(
                prediction_row(vid, st.lane_id, st.dist_to_stop_m, st.speed_mps, pred))
        self.n_plans += 1
        self.solve_time_s += plan.solve_time_s
        vs.n_plans += 1
        vs.t_plan_s = now
        row.update(window_start_s=pred.window_start_s, window_end_s=pred.window_end_s, queue_forms=pred.queue_forms,
                   profile_type=plan.profile_type, t_arr_s=now + plan.t_arr_s, v_arrival_mps=plan.v_arrival_mps,
                   solver_status=plan.solver_status, solve_time_s=plan.solve_time_s, message=plan.message)
        creeping = (plan.profile_type == "stop" and HOLD_SPEED_MPS <= st.speed_mps < lim.v_min_mps
                    and stop_at > 2.0 * min_stopping_distance_m(self.p.cruise_speed_frac * lim.v_limit_mps,
                                                                lim.b_max_mps2, lim.j_max_mps3))
        if creeping:
            row["message"] = f"deferred (would creep to the stop): {plan.message}"
            row["profile_type"] = "deferred"
            vs.plan, vs.next_try_s = None, now + self.p.replan_min_gap_s
        else:
            vs.plan, vs.pos0_m, vs.mode, vs.next_try_s = plan, st.pos_route_m, "approach", math.inf
            vs.window, vs.front_id = (pred.window_start_s, pred.window_end_s), pred.front_id
            self._info(vid, st.tls_id, profile_type=plan.profile_type, window_start_s=pred.window_start_s,
                       window_end_s=pred.window_end_s, planned_arrival_s=now + plan.t_arr_s, control="approach")
        self.plans.setdefault(vid, []).append(row)

    # -- per step -------------------------------------------------------------------------------
    def update(self, vid: str, st) -> None:
        """Plan/command one eco vehicle for the next step, given its :class:`EcoState` ``st``."""
        t0 = time.perf_counter()
        try:
            self._update(vid, st)
        finally:
            self.control_s += time.perf_counter() - t0

    def _update(self, vid: str, st) -> None:
        vs = self.state.setdefault(vid, _Vehicle())
        now = st.t_s
        vs.cap, vs.speed = self._follow_cap(vid, st), st.speed_mps
        if st.tls_id != vs.tls_id:  # crossed a stop bar (or first step): a new link
            vs.tls_id, vs.plan, vs.n_plans, vs.next_try_s, vs.ramp_peak = st.tls_id, None, 0, math.inf, None
            vs.seen_green = None
            if vs.mode != "depart":
                vs.mode, vs.ramp = "depart", None
            self._info(vid, st.tls_id, control="depart")
        if st.tls_id is not None and not st.on_junction and st.dist_to_stop_m >= self.p.min_plan_dist_m:
            if st.tls_id not in vs.planned and st.dist_to_stop_m <= self.comm_range_m:
                vs.planned.add(st.tls_id)
                self._plan(vid, st, "range")
            elif vs.plan is None and now >= vs.next_try_s:
                self._plan(vid, st, "deferred stop")
        if self.info == "none" and vs.mode == "approach" and vs.plan is not None and self._turned_from_green(vid, st):
            self._plan(vid, st, "signal turned")
        if vs.mode == "approach" and vs.plan is not None:
            if self._follow(vid, st):
                return
        if st.speed_mps < HOLD_SPEED_MPS and st.tls_id is not None and not st.on_junction:
            spat = self.sim.spat_for_vehicle(vid)
            if spat is not None and not spat.is_green:
                if vs.mode != "wait":
                    vs.mode, vs.plan = "wait", None
                    self._info(vid, st.tls_id, control="wait")
                self._command(vid, 0.0)
                return
        launching = vs.mode in ("approach", "wait")
        self._depart(vid, st, self._launch_peak(vid, st) if launching else None)

    def _follow(self, vid: str, st) -> bool:
        """Command the approach plan; False when it has ended (the caller takes over)."""
        vs = self.state[vid]
        now, plan = st.t_s, vs.plan
        t_rel = now - plan.t_start_s
        if t_rel >= plan.t_arr_s - 1e-9:
            vs.plan = None  # plan ran out before the stop bar
            return False
        lim_v_min = self.limits.min_cruise_frac * st.speed_limit_mps
        may_replan = (vs.n_plans < self.p.max_replans and now - vs.t_plan_s >= self.p.replan_min_gap_s
                      and st.dist_to_stop_m > self.p.min_plan_dist_m and not st.on_junction)
        can_replan = may_replan and st.speed_mps >= lim_v_min
        if may_replan and self.info == "full":
            # lane changes: another vehicle is now ahead before the stop bar (one cut in, or the predicted
            # front vehicle left the lane) - predict the window again
            lead, _, _ = self.sim.leader_gap_m(vid, st.dist_to_stop_m)
            if lead is not None and lead != vs.front_id:
                pred = self.sim.predict_queue(vid, self.qp)
                vs.front_id = pred.front_id
                if abs(pred.window_start_s - vs.window[0]) > self.p.replan_window_shift_s:
                    self._plan(vid, st, "front changed")
                    return self._command_plan(vid, st)
        if plan.profile_type == "stop":
            # A stop ends when the vehicle stands (behind the queue or at the bar), when the window
            # opens, or when the queue ahead is seen moving on green (the window opened earlier than
            # predicted); a vehicle still fast enough re-plans an approach without stopping.
            opened = now >= vs.window[0] or self._queue_moving(vid, st)
            if st.speed_mps < HOLD_SPEED_MPS or opened:
                if can_replan and opened:
                    self._plan(vid, st, "window open")
                    if vs.plan is not None and vs.plan.profile_type != "stop":
                        return self._follow(vid, st)
                vs.plan = None
                return False
        elif can_replan:
            lag = float(profile_distance(plan.params, t_rel)) - (st.pos_route_m - vs.pos0_m)
            if lag > self.p.replan_lag_m:
                self._plan(vid, st, f"lag {lag:.0f} m")
        return self._command_plan(vid, st)

    def _turned_from_green(self, vid: str, st) -> bool:
        """Info ``"none"``: the signal seen turned from green, the plan is not a stop, and the vehicle
        can still stop before the bar within the deceleration and jerk limits."""
        vs = self.state[vid]
        spat = self.sim.spat_for_vehicle(vid)
        green = None if spat is None else spat.is_green
        turned = vs.seen_green is True and green is False
        vs.seen_green = green
        return (turned and vs.plan.profile_type != "stop" and not st.on_junction
                and min_stopping_distance_m(st.speed_mps, self.limits.b_max_mps2, self.limits.j_max_mps3)
                <= st.dist_to_stop_m)

    def _command_plan(self, vid: str, st) -> bool:
        """Command the approach plan's speed one step ahead; False if no plan runs."""
        plan = self.state[vid].plan
        if plan is None:
            return False
        self._command(vid, float(plan.speed_mps(st.t_s - plan.t_start_s + self.sim.step_s)))
        return True
