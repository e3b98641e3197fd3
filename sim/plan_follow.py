"""Driving a given speed plan through the corridor's traffic, and how far the drive departs from it.

A plan made off-line (Stage I on the longitudinal block, the joint model's speed) knows the
green windows but not the vehicles around it.  :class:`PlanFollower` drives such a plan in a
running :class:`~hevptm.sim.sumo.CorridorSimulation` the way the eco-driving controller
(:class:`~hevptm.control.ecodrive.EcoDriver`) drives its own plans, so that a plan is credited
only with the speed the traffic allows:

* every step it commands the plan's speed one step ahead, shaped by the same
  :func:`~hevptm.control.ecodrive.shaped_command` — at most the comfort cap of stopping behind the
  leader at ``follow_decel_mps2`` (:func:`~hevptm.control.ecodrive.follow_cap_mps`), rising at
  most at the acceleration limit;
* the command is an upper bound for SUMO, whose safety checks stay on (speed mode 31): the vehicle
  follows its leader and stops at a red; SUMO's overrides are logged in the trajectory
  (:meth:`~hevptm.sim.sumo.CorridorSimulation.trajectory`, column ``override``);
* where the eco controller re-plans when it falls behind, the follower (whose plan is fixed)
  adds a bounded catch-up to the plan's speed: ``position_gain_per_s`` times the position lag
  beyond ``position_deadband_m``, at most ``max_correction_mps``, never above the lane's speed
  limit (:class:`PlanFollowParams`, ``data/corridor/ecodrive.yaml``);
* after the plan's last second it holds the plan's end speed until the route ends.

A plan is a 1-s speed trace ``v_0 … v_{N-1}`` from its start time ``t0_s`` [s] (absolute
simulation time), linear between the samples and holding ``v_{N-1}`` over the last second — the
longitudinal block's and the plant's convention (:mod:`hevptm.formulations.vehicle`): its
position is the trapezoidal integral.

:func:`drive_plan` runs one corridor simulation with one vehicle driven this way (the same
simulation settings as a Stage I run of that vehicle: SUMO seed, release time, lane, demand), and
:func:`plan_departure` measures how far the drive departs from the plan (RMS speed difference,
arrival time at each stop bar, seconds overridden by SUMO and capped behind a leader).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from hevptm.formulations.params import Validated, load_section, param
from hevptm.formulations.speed_profile import ECODRIVE_FILE, DrivingLimits

from hevptm.control.ecodrive import EcoDriveParams, follow_cap_mps, shaped_command
from .sumo import CorridorSimulation

__all__ = ["PlanFollowParams", "load_plan_follow_params", "SpeedPlanTrace", "PlanFollower", "PlanDrive", "drive_plan",
           "plan_departure", "FOLLOW_LOG_COLUMNS"]

#: One row per step of :class:`PlanFollower` (``log_frame``).
FOLLOW_LOG_COLUMNS = ["t_s", "t_plan_s", "v_plan_mps", "x_plan_m", "pos_m", "lag_m", "v_wanted_mps", "cap_mps",
                      "v_cmd_mps", "capped"]
#: A command counts as capped when it is this far below the wanted speed [m/s] (the command's rounding is 1 mm/s).
_CAPPED_TOL_MPS = 0.05


@dataclass(frozen=True)
class PlanFollowParams(Validated):
    """Settings of the plan follower (``data/corridor/ecodrive.yaml``, section ``plan_follow``).

    Attributes
    ----------
    position_gain_per_s : float
        Catch-up gain: speed added per metre of lag behind the plan [1/s].
    max_correction_mps : float
        Largest catch-up (or slow-down when ahead) added to the plan's speed [m/s].
    position_deadband_m : float
        Lags (or leads) within this distance are not corrected [m].
    """

    SECTION = "plan_follow"
    position_gain_per_s: float = param(0.0, 5.0, "1/s")
    max_correction_mps: float = param(0.0, 10.0, "m/s")
    position_deadband_m: float = param(0.0, 20.0, "m")


def load_plan_follow_params(path: str | Path | None = None, **overrides) -> PlanFollowParams:
    """Read :class:`PlanFollowParams` (default ``data/corridor/ecodrive.yaml``); ``overrides`` replace values."""
    return load_section(PlanFollowParams, path, ECODRIVE_FILE, **overrides)


class SpeedPlanTrace:
    """A 1-s speed plan as a function of time: speed and position at any time from its start.

    Parameters
    ----------
    v_mps : array (N,)
        Speeds at the 1-s nodes [m/s], ``N >= 2``; the last is held over the last second.
    dt_s : float
        Sample step [s].
    """

    def __init__(self, v_mps, dt_s: float = 1.0):
        v = np.asarray(v_mps, dtype=float)
        if v.ndim != 1 or v.size < 2 or not np.all(np.isfinite(v)) or v.min() < 0.0:
            raise ValueError(f"a speed plan needs at least 2 finite speeds >= 0 m/s, got shape {v.shape}")
        self.dt_s = float(dt_s)
        self.v = np.append(v, v[-1])                      # nodes 0..N (hold of the last step)
        self.x = np.concatenate([[0.0], np.cumsum(0.5 * (self.v[:-1] + self.v[1:]) * self.dt_s)])
        self.duration_s = v.size * self.dt_s
        self.distance_m = float(self.x[-1])
        #: Position of the last sample [m]: a 1-s trace of a drive that ends there, with the plant's hold of
        #: its last second, covers the plan's distance.
        self.end_position_m = float(self.x[-2])

    def speed(self, t_s):
        """Speed [m/s] at ``t_s`` [s] from the start (the end speed after the end, the start speed before)."""
        return np.interp(t_s, np.arange(self.v.size) * self.dt_s, self.v)

    def position(self, t_s):
        """Position [m] at ``t_s`` [s] from the start (exact for speeds linear within a step; the end
        speed is held after the end)."""
        t = np.clip(np.asarray(t_s, dtype=float), 0.0, None)
        k = np.minimum(np.floor(t / self.dt_s).astype(int), self.v.size - 2)
        tau = np.minimum(t - k * self.dt_s, self.dt_s)
        a = (self.v[k + 1] - self.v[k]) / self.dt_s
        x = self.x[k] + self.v[k] * tau + 0.5 * a * tau * tau
        x = x + self.v[-1] * np.maximum(t - self.duration_s, 0.0)
        return float(x) if x.ndim == 0 else x

    def time_at(self, position_m: float) -> float:
        """First time [s] at which the plan reaches ``position_m`` [m] (NaN beyond its distance)."""
        if position_m > self.distance_m + 1e-9:
            return math.nan
        k = int(np.searchsorted(self.x, position_m, side="left"))
        if k == 0:
            return 0.0
        k -= 1
        v0, a = self.v[k], (self.v[k + 1] - self.v[k]) / self.dt_s
        d = position_m - self.x[k]
        if abs(a) < 1e-12:
            tau = d / v0 if v0 > 0 else 0.0
        else:
            disc = max(v0 * v0 + 2.0 * a * d, 0.0)
            tau = (-v0 + math.sqrt(disc)) / a
        return k * self.dt_s + float(min(max(tau, 0.0), self.dt_s))


class PlanFollower:
    """Commands one vehicle along a fixed speed plan inside a running simulation (module notes).

    Parameters
    ----------
    sim : CorridorSimulation (or a stand-in with ``step_s``, ``command_speed`` and ``leader_gap_m``)
    vehicle_id : str
    plan : SpeedPlanTrace
    params : PlanFollowParams
    eco : EcoDriveParams
        Its ``follow_decel_mps2`` sets the comfort cap, as for the eco controller.
    limits : DrivingLimits
        Its ``a_max_mps2`` bounds how fast a command rises.
    t0_s : float, optional
        Absolute time of the plan's start [s]; default the time of the first :meth:`update`
        (the vehicle's insertion).
    """

    def __init__(self, sim, vehicle_id: str, plan: SpeedPlanTrace, params: PlanFollowParams, eco: EcoDriveParams,
                 limits: DrivingLimits, t0_s: float | None = None):
        self.sim, self.vehicle_id, self.plan = sim, vehicle_id, plan
        self.p, self.eco, self.limits = params, eco, limits
        self.t0_s = None if t0_s is None else float(t0_s)
        self.command: float | None = None
        self.rows: list[tuple] = []

    def update(self, st) -> None:
        """Command the vehicle for the next step, given its :class:`~hevptm.sim.sumo.EcoState` ``st``."""
        if self.t0_s is None:
            self.t0_s = float(st.t_s)
        p = self.p
        t_rel = st.t_s - self.t0_s
        x_plan = float(self.plan.position(t_rel))
        lag = x_plan - st.pos_route_m
        excess = abs(lag) - p.position_deadband_m
        corr = 0.0 if excess <= 0.0 else math.copysign(min(p.position_gain_per_s * excess, p.max_correction_mps), lag)
        v_plan = float(self.plan.speed(t_rel + self.sim.step_s))
        wanted = min(max(v_plan + corr, 0.0), st.speed_limit_mps)
        cap = follow_cap_mps(self.sim, self.vehicle_id, st.speed_mps, self.eco.follow_decel_mps2)
        v = shaped_command(wanted, cap, st.speed_mps, self.command, self.limits.a_max_mps2, self.sim.step_s)
        if v != self.command:
            self.sim.command_speed(self.vehicle_id, v)
            self.command = v
        self.rows.append((st.t_s, t_rel, v_plan, x_plan, st.pos_route_m, lag, wanted, cap, v,
                          bool(cap < wanted - _CAPPED_TOL_MPS)))

    def log_frame(self) -> pd.DataFrame:
        """Every step's plan, lag, wanted speed, cap and command (:data:`FOLLOW_LOG_COLUMNS`)."""
        return pd.DataFrame(self.rows, columns=FOLLOW_LOG_COLUMNS)


@dataclass
class PlanDrive:
    """One plan driven through SUMO.

    Attributes
    ----------
    trajectory : pandas.DataFrame
        The 0.1-s frames of :meth:`~hevptm.sim.sumo.CorridorSimulation.trajectory`
        (``t_s, pos_m, v_mps, v_cmd_mps, override, lane_id``), from the insertion.
    crossings : pandas.DataFrame
        The vehicle's stop-bar crossings (:meth:`~hevptm.sim.sumo.CorridorSimulation.crossings`).
    log : pandas.DataFrame
        The follower's log (:data:`FOLLOW_LOG_COLUMNS`).
    t0_s : float
        Absolute start time of the plan [s].
    inserted_s : float
        Insertion time of the vehicle [s].
    """

    trajectory: pd.DataFrame
    crossings: pd.DataFrame
    log: pd.DataFrame
    t0_s: float
    inserted_s: float
    info: dict = field(default_factory=dict)


def drive_plan(v_mps, *, seed: int, release_s: float, lane: int, eco: EcoDriveParams, limits: DrivingLimits,
               params: PlanFollowParams | None = None, t0_s: float | None = None, direction: str = "eb",
               max_time_s: float | None = None, demand_scale: float = 1.0, files=None,
               vehicle_id: str = "veh") -> PlanDrive:
    """Drive a 1-s speed plan through the corridor in one SUMO run (one vehicle, background traffic).

    The run is set up as a Stage I run of the same vehicle is (SUMO seed, release time and lane,
    demand scale, network, the stop bars of ``direction`` watched; stepping from the release), so
    the traffic is the same until the vehicle's own driving differs.  It ends when the vehicle
    reaches the end of its route or the position of the plan's last sample
    (:attr:`SpeedPlanTrace.end_position_m`; a plan for the first part of the route).

    Parameters
    ----------
    v_mps : array (N,)
        The plan [m/s] (:class:`SpeedPlanTrace`).
    seed : int
        SUMO seed [-].
    release_s : float
        Release time [s].
    lane : int
        Entry lane, 0 or 1.
    eco : EcoDriveParams
    limits : DrivingLimits
    params : PlanFollowParams, optional
        Default :func:`load_plan_follow_params`.
    t0_s : float, optional
        Absolute start time of the plan [s]; default the insertion.
    direction : str
    max_time_s : float, optional
        Hard cap on simulated time [s]; default the release plus the plan's duration plus 600 s.
    demand_scale : float
    files : CorridorFiles, optional
    vehicle_id : str

    Returns
    -------
    PlanDrive

    Raises
    ------
    hevptm.sim.sumo.GridlockError, SimulationTimeLimitError
        The run jammed, or the vehicle did not reach the end of its route in time.
    """
    plan = SpeedPlanTrace(v_mps)
    params = params if params is not None else load_plan_follow_params()
    cap = max_time_s if max_time_s is not None else float(release_s) + plan.duration_s + 600.0
    with CorridorSimulation(seed=int(seed), max_time_s=cap, demand_scale=demand_scale, files=files,
                            watch_directions=(direction,)) as sim:
        sim.release_eco(vehicle_id, float(release_s), lane=sim.entry_lane(int(lane)), direction=direction)
        follower = PlanFollower(sim, vehicle_id, plan, params, eco, limits, t0_s)
        sim.run_until(math.floor(float(release_s) / sim.step_s) * sim.step_s)
        while not sim.has_arrived(vehicle_id):
            sim.step()
            if vehicle_id in sim.eco_ids():
                st = sim.eco_state(vehicle_id)
                if st.pos_route_m >= plan.end_position_m:
                    break   # the plan's distance is driven (a plan for part of the route)
                follower.update(st)
        traj = sim.trajectory(vehicle_id)
        crossings = sim.crossings([vehicle_id])
    return PlanDrive(traj, crossings, follower.log_frame(), float(follower.t0_s), float(traj["t_s"].iloc[0]))


def plan_departure(v_plan_mps, drive: PlanDrive, arrivals=(), driven_v_mps=None) -> dict:
    """How far a drive departs from its plan.

    Parameters
    ----------
    v_plan_mps : array (N,)
        The plan [m/s].
    drive : PlanDrive
    arrivals : sequence of Arrival
        The task's stop bars (``position_m`` from the plan's start, ``name`` = the light's id).
    driven_v_mps : array, optional
        The as-driven 1-s trace that is scored (from the insertion); its RMS difference to the plan
        over their common seconds is reported beside the 0.1-s figure.

    Returns
    -------
    dict
        ``rms_speed_diff_mps`` and ``max_abs_speed_diff_mps`` (0.1-s frames against the plan at the
        same time, over the plan's duration), ``rms_speed_diff_1s_mps`` (the scored trace),
        ``override_s`` (SUMO drove slower than the command allowed), ``capped_s`` (the comfort cap
        behind a leader held the command below the plan), ``lag_max_m`` (largest position lag
        behind the plan), ``duration_planned_s``/``duration_driven_s``, ``distance_planned_m``/
        ``distance_driven_m`` (of the scored 1-s trace, in the plan's convention, when it is given;
        else of the 0.1-s frames by SUMO's odometer), ``start_offset_s`` (insertion minus the plan's
        start),
        ``red_crossings`` and ``stop_bars``: per bar ``tls_id``, ``t_planned_s``, ``t_driven_s``
        (from the plan's start) and ``delay_s`` = driven − planned.
    """
    plan = SpeedPlanTrace(v_plan_mps)
    tr, log = drive.trajectory, drive.log
    t_rel = tr["t_s"].to_numpy(float) - drive.t0_s
    inside = t_rel <= plan.duration_s + 1e-9
    dv = tr["v_mps"].to_numpy(float)[inside] - plan.speed(t_rel[inside])
    step = float(np.median(np.diff(tr["t_s"]))) if len(tr) > 1 else 0.1
    out = {
        "rms_speed_diff_mps": float(np.sqrt(np.mean(dv * dv))) if dv.size else math.nan,
        "max_abs_speed_diff_mps": float(np.max(np.abs(dv))) if dv.size else math.nan,
        "override_s": round(float(tr["override"].astype(bool).sum()) * step, 1),
        "capped_s": round(float(log["capped"].astype(bool).sum()) * step, 1) if len(log) else 0.0,
        "lag_max_m": float(log["lag_m"].max()) if len(log) else math.nan,
        "duration_planned_s": float(plan.duration_s),
        "duration_driven_s": round(float(len(tr)) * step, 1),
        "distance_planned_m": plan.distance_m,
        "distance_driven_m": float(tr["pos_m"].iloc[-1]) if len(tr) else math.nan,
        "start_offset_s": round(drive.inserted_s - drive.t0_s, 3),
        "red_crossings": int((drive.crossings["signal_state"] == "r").sum()),
    }
    if driven_v_mps is not None:
        vd = np.asarray(driven_v_mps, dtype=float)
        n = min(vd.size, len(v_plan_mps))
        d1 = vd[:n] - np.asarray(v_plan_mps, float)[:n]
        out["rms_speed_diff_1s_mps"] = float(np.sqrt(np.mean(d1 * d1)))
        # the scored trace in the plan's convention (1-s samples, the last second held)
        out["duration_driven_s"] = float(vd.size)
        out["distance_driven_m"] = SpeedPlanTrace(vd).distance_m
    bars = []
    cross = drive.crossings
    for arr in arrivals:
        rows = cross[cross["tls_id"] == arr.name]
        t_d = float(rows["t_cross_s"].iloc[0]) - drive.t0_s if len(rows) else math.nan
        t_p = plan.time_at(arr.position_m)
        bars.append({"tls_id": arr.name, "t_planned_s": t_p, "t_driven_s": t_d, "delay_s": t_d - t_p,
                     "t_open_s": arr.t_open_s, "t_close_s": arr.t_close_s})
    out["stop_bars"] = bars
    delays = [b["delay_s"] for b in bars if np.isfinite(b["delay_s"])]
    out["max_abs_arrival_delay_s"] = float(max(map(abs, delays))) if delays else math.nan
    return out
