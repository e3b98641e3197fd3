"""Stage I planner: solve the Eq. (4) speed-profile fit and choose the profile of an approach (§IV-A).

:func:`solve_speed_fit` solves :func:`~hevptm.formulations.speed_fit.build_speed_fit_model`
with IPOPT (``SolverFactory("hevptm_ipopt")``) and polishes the distance closure;
:func:`plan_approach` picks the paper's profile type — ``cruise``, ``speed_up``, ``slow_down``
or ``stop`` — for the arrival windows of the queue model
(:func:`hevptm.formulations.queue.arrival_windows`: the predicted green window, then later
greens), trying the later ones when the first cannot be made, and returns a checked
:class:`~hevptm.formulations.speed_profile.SpeedPlan`.  Bad input raises
:class:`~hevptm.formulations.speed_profile.ProfileInputError` (a ``ParameterError``).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections import OrderedDict
from typing import Sequence

import numpy as np
import pyomo.environ as pyo

from hevptm.formulations.params import PlantParams
from hevptm.formulations.speed_fit import GRADE_MAX_RAD, build_speed_fit_model, grid_start, set_speed_fit_data
from hevptm.formulations.speed_profile import (
    FIT_TYPES,
    DrivingLimits,
    ProfileInputError,
    ProfileParams,
    SpeedPlan,
    check_value,
    closing_vp_mps,
    default_energy_samples,
    make_plan,
    profile_speed,
    stop_params,
)

from hevptm.solvers.ipopt_bridge import PersistentIpopt
from hevptm.solvers.nlp import nlp_options

__all__ = ["SpeedFitError", "solve_speed_fit", "plan_approach", "N_ARRIVAL_CANDIDATES", "HOLD_SPEED_MPS"]

#: Speed-up arrival times tried per window by :func:`plan_approach` (numerical choice).
N_ARRIVAL_CANDIDATES = 6
#: Below this speed a vehicle that must stop holds at rest instead of creeping to the bar [m/s]
#: (the queue model's standing speed).
HOLD_SPEED_MPS = 0.5


class SpeedFitError(RuntimeError):
    """IPOPT did not return an optimal fit; ``status`` is its termination condition.

    ``solve_time_s`` is the wall time the attempt took [s].
    """

    def __init__(self, status: str, msg: str, solve_time_s: float = 0.0):
        super().__init__(msg)
        self.status = status
        self.solve_time_s = float(solve_time_s)


#: Compiled fit instances, one per model structure (see :func:`solve_speed_fit`).
_FIT_CACHE: "OrderedDict[tuple, tuple[pyo.ConcreteModel, PersistentIpopt, PlantParams]]" = OrderedDict()
_FIT_CACHE_SIZE = 64


def _fit_instance(profile_type: str, n_samples: int, fix_vp: bool, plant: PlantParams, v0, d, t_arr, lim,
                  grade_rad: float = 0.0):
    """The compiled fit model of this structure with the approach's data set (compiled on first use;
    a graded approach has a model of its own, with the grade as data: a flat one keeps today's)."""
    graded = grade_rad != 0.0
    key = (profile_type, n_samples, bool(fix_vp), id(plant)) + (("graded",) if graded else ())
    hit = _FIT_CACHE.get(key)
    if hit is None:
        mdl = build_speed_fit_model(v0, d, t_arr, profile_type, lim.v_limit_mps, lim.a_max_mps2, lim.b_max_mps2,
                                    lim.j_max_mps3, lim.min_cruise_frac, plant, n_samples, fix_vp,
                                    grade_rad=grade_rad if graded else None)
        opt = PersistentIpopt(options=nlp_options("speed_fit"))
        opt.set_instance(mdl)
        hit = _FIT_CACHE[key] = (mdl, opt, plant)
        while len(_FIT_CACHE) > _FIT_CACHE_SIZE:
            _FIT_CACHE.popitem(last=False)
    else:
        _FIT_CACHE.move_to_end(key)
        set_speed_fit_data(hit[0], v0, d, t_arr, lim, plant, grade_rad=grade_rad)
    return hit[0], hit[1]


def solve_speed_fit(v0_mps: float, d_stop_m: float, t_arr_s: float, profile_type: str,
                    v_limit_mps: float, a_max_mps2: float | None = None,
                    b_max_mps2: float | None = None, j_max_mps3: float | None = None,
                    min_cruise_frac: float | None = None, *, plant: PlantParams,
                    n_energy_samples: int | None = None, fix_vp_to_mean: bool = False,
                    solver_options: dict | None = None, t_start_s: float = 0.0,
                    message: str = "", grade_rad: float = 0.0) -> SpeedPlan:
    """Solve :func:`build_speed_fit_model` for one approach with IPOPT (``hevptm_ipopt_persistent``).

    Parameters are those of :func:`build_speed_fit_model`, plus ``solver_options`` (IPOPT options),
    ``t_start_s`` (absolute time of the plan start [s]), ``message`` (recorded in the plan) and
    ``grade_rad``, the approach's mean road grade [rad] (default 0: flat;
    :mod:`~hevptm.formulations.speed_profile`, *Road grade*).

    Returns
    -------
    SpeedPlan with ``solver_status`` "optimal"; ``solve_time_s`` is the wall time of this call
    (including the compilation when this model structure is met for the first time).

    Raises
    ------
    ProfileInputError
        Invalid input.
    SpeedFitError
        IPOPT did not converge to an optimum (e.g. the limits leave no profile), or the polished
        solution violates a limit; carries the status.

    Notes
    -----
    The fit model carries the approach's data as equal-bound variables, so one compiled model
    serves every approach of the same structure (profile type, number of energy samples, paper
    ``v_p``, plant): it is compiled once per process and re-solved with new bounds, cold-started
    from the grid point of :func:`~hevptm.formulations.speed_fit.grid_start` each time.

    Polish: after the solve, ``v_p`` is recomputed from the optimal ``(m, n)`` with
    :func:`closing_vp_mps`, so the distance closes to rounding error rather than to IPOPT's
    constraint tolerance (the change in ``v_p`` is of that tolerance's order).
    """
    lim = DrivingLimits(v_limit_mps, a_max_mps2, b_max_mps2, j_max_mps3, min_cruise_frac)
    if profile_type not in FIT_TYPES:
        raise ProfileInputError(f"profile_type = {profile_type!r} is not fitted by the NLP; allowed: {FIT_TYPES}")
    t_arr = check_value("t_arr_s", t_arr_s, 0.0, 3600.0, "s", lo_open=True)
    n_samples = n_energy_samples if n_energy_samples is not None else default_energy_samples(t_arr)
    t0 = time.perf_counter()
    mdl, opt = _fit_instance(profile_type, n_samples, fix_vp_to_mean, plant, v0_mps, d_stop_m, t_arr, lim, grade_rad)
    res = opt.solve(load_solutions=False, warmstart=False, options=solver_options or None)
    solve_s = time.perf_counter() - t0
    cond = str(res.solver.termination_condition)
    if cond != "optimal":
        raise SpeedFitError(cond, f"speed fit ({profile_type}, v0={v0_mps} m/s, d={d_stop_m} m, "
                                  f"t_arr={t_arr_s} s): IPOPT returned {cond} ({res.solver.message})", solve_s)
    res.solution_loader.load()
    m, n = float(pyo.value(mdl.m)), float(pyo.value(mdl.n))
    vp = closing_vp_mps(float(v0_mps), float(d_stop_m), t_arr, m, n)
    params = ProfileParams(float(v0_mps), vp, m, n, t_arr)
    plan = make_plan(profile_type, params, float(d_stop_m), lim, plant, n_energy_samples, t_start_s,
                     cond, solve_s, message or f"{profile_type} fit by IPOPT", grade_rad=grade_rad)
    if not plan.limits_ok:
        raise SpeedFitError("limits_violated", f"speed fit ({profile_type}): the polished optimum violates a "
                                               f"limit (accel {plan.max_accel_mps2:.4g}, decel "
                                               f"{plan.max_decel_mps2:.4g}, jerk {plan.max_jerk_mps3:.4g}, "
                                               f"distance error {plan.distance_error_m:.3g} m)", solve_s)
    return plan


def plan_approach(v0_mps: float, d_stop_m: float, window_start_s: float, window_end_s: float, now_s: float,
                  v_limit_mps: float, h_sat_s: float, a_max_mps2: float | None = None,
                  b_max_mps2: float | None = None, j_max_mps3: float | None = None,
                  min_cruise_frac: float | None = None, *, plant: PlantParams,
                  n_energy_samples: int | None = None, solver_options: dict | None = None,
                  later_windows: Sequence[tuple[float, float]] = (), stop_dist_m: float | None = None,
                  relax_rolling_stops: bool = False, grade_rad: float = 0.0) -> SpeedPlan:
    """Choose the profile type for an approach and plan it (paper §IV-A).

    Parameters
    ----------
    v0_mps : float
        Current speed [m/s], in ``[0, v_limit]``.
    d_stop_m : float
        Distance to the stop bar [m], in ``(0, 1e5]``.
    window_start_s, window_end_s : float
        The first arrival window, absolute [s]: the earliest arrival (``t3 + h`` behind a queue,
        paper §II; the first element of :func:`hevptm.formulations.queue.arrival_windows`) and the
        latest; ``window_end_s >= window_start_s``.
    now_s : float
        Current absolute time [s].
    v_limit_mps : float
        Speed limit [m/s].
    h_sat_s : float
        Saturation headway ``h`` [s], in ``[0, 60]``: a speed-up aims one headway before a window
        closes (the windows already include it at their start).
    a_max_mps2, b_max_mps2, j_max_mps3, min_cruise_frac : float
        Limits (see :class:`~hevptm.formulations.speed_profile.DrivingLimits`).
    plant, n_energy_samples, solver_options
        As in :func:`solve_speed_fit`.
    later_windows : sequence of (float, float)
        Later arrival windows ``(earliest, latest)``, absolute [s], in time order (e.g. the next
        greens, :func:`hevptm.formulations.queue.arrival_windows`); tried in turn when the first
        window cannot be made.
    stop_dist_m : float, optional
        Where a ``stop`` profile ends: the distance to the predicted stop position (the queue
        tail), in ``(0, d_stop_m]`` [m]; default the stop bar.
    relax_rolling_stops : bool
        Replace a stop that would still be rolling when the window opens by a slow-down below
        the minimum cruise speed (see Notes); default False: the paper's rule.
    grade_rad : float
        The approach's mean road grade to the stop bar [rad], in ``[-0.3, 0.3]``: the fits and the
        plans' costs take it (:mod:`~hevptm.formulations.speed_profile`, *Road grade*); default 0
        (flat; the plans are then exactly those of a road without grade).

    Returns
    -------
    SpeedPlan (``t_start_s = now_s``; ``solve_time_s`` counts every IPOPT attempt made for it,
    the failed ones included).  Never raises for valid inputs: whenever no admissible
    cruise/speed-up/slow-down profile exists for any window, the stop profile is returned, and
    ``message`` says why.

    Raises
    ------
    ProfileInputError
        Invalid input (the message names the field and the allowed range).

    Notes
    -----
    For each window in turn, with ``t_lo`` (earliest arrival, from now), ``t_hi`` (latest) and
    ``t_c = d_stop / v0`` (arrival at the current speed), ``v_min = 0.7 v_limit``:

    * window over (``t_hi <= 0``) → next window;
    * ``v0 >= v_min`` and ``t_lo <= t_c <= t_hi`` → **cruise** at ``v0``;  with ``v0 < v_min`` a
      speed-up is tried first and cruise is the fallback (deviation from the paper's "stop when
      the minimum cruise speed cannot be kept": stopping a vehicle that passes on green at its
      own speed would be more disruptive than the slow cruise the rule is meant to prevent) —
      for the first window only (no crawl into a later green);
    * ``t_c > t_hi``, or ``v0 < v_min`` with ``t_c >= t_lo`` → **speed up**, trying
      :data:`N_ARRIVAL_CANDIDATES` arrival times from ``min(max(t_lo, t_hi - h), t_c)`` (one
      headway before the window closes: the least acceleration that keeps a headway of margin)
      down to ``t_lo``, among those with an average speed up to ``v_limit``; the first feasible
      fit is returned (every candidate is first screened by the closed-form grid of the IPOPT
      start and skipped when no grid point is feasible, which spares IPOPT most infeasible
      problems);
    * ``t_c < t_lo`` → **slow down**, arriving at ``t_arr = t_lo`` (the window's start, ``t3 + h``:
      the paper's arrival time) if ``v0 >= v_min`` and ``d_stop / t_lo >= v_min`` (the average, and so the
      cruise speed, keeps the minimum cruise speed).  Deviation (``relax_rolling_stops``): when
      the average falls below ``v_min`` but the paper's stop profile would not have come to
      rest by ``t_lo`` (``2 d_stop / v0 > t_lo``: the "stop" is a glide that is still rolling,
      below ``v_min``, when the window opens), a slow-down is planned instead whose cruise
      speed may fall below ``v_min`` but not below the speed the stop profile would still have
      at ``t_lo`` — it reaches the bar at ``t_lo`` at least as fast as the stop would then still
      be rolling short of it, and passes instead of stopping;
    * no admissible profile in any window → **stop**
      (:func:`~hevptm.formulations.speed_profile.stop_params`, at ``stop_dist_m``;
      ``limits_ok`` is False if even that exceeds the deceleration or jerk limit).  A vehicle
      slower than :data:`HOLD_SPEED_MPS` holds at rest rather than creeping to the bar (the
      distance is not closed: the queue's car-following takes over).

    Trying later greens is what keeps a slow vehicle (just launched from the previous stop bar,
    say) from a creeping stop: a gentle speed-up into the next green replaces it.
    """
    lim = DrivingLimits(v_limit_mps, a_max_mps2, b_max_mps2, j_max_mps3, min_cruise_frac)
    v0 = check_value("v0_mps", v0_mps, 0.0, lim.v_limit_mps, "m/s")
    d = check_value("d_stop_m", d_stop_m, 0.0, 1e5, "m", lo_open=True)
    now = check_value("now_s", now_s, -1e9, 1e9, "s")
    g0 = check_value("window_start_s", window_start_s, -1e9, 1e9, "s")
    g1 = check_value("window_end_s", window_end_s, -1e9, 1e9, "s")
    if g1 < g0:
        raise ProfileInputError(f"window_end_s = {window_end_s} s is outside the allowed range [window_start_s = "
                                f"{g0}, 1e9] s (the window must not end before it starts)")
    h = check_value("h_sat_s", h_sat_s, 0.0, 60.0, "s")
    grade = check_value("grade_rad", grade_rad, -GRADE_MAX_RAD, GRADE_MAX_RAD, "rad")
    d_stop = d if stop_dist_m is None else check_value("stop_dist_m", stop_dist_m, 0.0, d, "m", lo_open=True)
    windows = [(g0, g1)]
    for k, (lo, hi) in enumerate(later_windows):
        check_value(f"later_windows[{k}] start", lo, -1e9, 1e9, "s")
        check_value(f"later_windows[{k}] end", hi, lo, 1e9, "s")
        windows.append((float(lo), float(hi)))
    common = dict(v_limit_mps=lim.v_limit_mps, a_max_mps2=lim.a_max_mps2, b_max_mps2=lim.b_max_mps2,
                  j_max_mps3=lim.j_max_mps3, min_cruise_frac=lim.min_cruise_frac, plant=plant,
                  n_energy_samples=n_energy_samples, solver_options=solver_options, t_start_s=now, grade_rad=grade)
    t_c = d / v0 if v0 > 0.0 else math.inf

    def stop(reason: str, t_open: float) -> SpeedPlan:
        if v0 < HOLD_SPEED_MPS:
            t_hold = max(t_open, 1.0)
            hold = ProfileParams(0.0, 0.0, math.pi / t_hold, math.pi / t_hold, t_hold)
            return make_plan("stop", hold, d, lim, plant, n_energy_samples, now, "closed_form", 0.0,
                             f"stop (hold at rest): {reason}", check_distance=False, grade_rad=grade)
        params = stop_params(v0, d_stop, t_open if t_open > 0.0 else None)
        plan = make_plan("stop", params, d_stop, lim, plant, n_energy_samples, now, "closed_form", 0.0,
                         f"stop: {reason}", grade_rad=grade)
        if not plan.limits_ok:
            return make_plan("stop", params, d_stop, lim, plant, n_energy_samples, now, "closed_form", 0.0,
                             f"stop: {reason}; the stop itself exceeds a limit (peak decel "
                             f"{plan.max_decel_mps2:.2f} m/s^2, jerk {plan.max_jerk_mps3:.2f} m/s^3)", grade_rad=grade)
        return plan

    reasons = []
    first_open = None
    failed_s = [0.0]  # IPOPT time of the attempts that failed

    def done(plan: SpeedPlan) -> SpeedPlan:
        return dataclasses.replace(plan, solve_time_s=plan.solve_time_s + failed_s[0])

    for k, (w_lo, w_hi) in enumerate(windows):
        t_lo, t_hi = max(w_lo - now, 0.0), w_hi - now
        tag = "window" if k == 0 else f"later window {k}"
        if t_hi <= 0.0 or t_hi < t_lo:
            reasons.append(f"{tag} unreachable (earliest arrival {t_lo:.2f} s, end {t_hi:.2f} s from now)")
            continue
        if first_open is None:
            first_open = t_lo
        plan, why = _plan_in_window(v0, d, t_lo, t_hi, t_c, h, lim, common,
                                    note="" if k == 0 else f" ({tag} [{t_lo:.2f}, {t_hi:.2f}] s)",
                                    relax_rolling_stops=relax_rolling_stops, slow_cruise=k == 0, failed_s=failed_s)
        if plan is not None:
            return done(plan)
        reasons.append(f"{tag}: {why}")
    return done(stop("; ".join(reasons), first_open if first_open is not None else 0.0))


def _plan_in_window(v0: float, d: float, t_lo: float, t_hi: float, t_c: float, h: float, lim: DrivingLimits,
                    common: dict, note: str, relax_rolling_stops: bool = False,
                    slow_cruise: bool = True, failed_s: list | None = None) -> tuple[SpeedPlan | None, str]:
    """Cruise, speed-up or slow-down plan arriving in ``[t_lo, t_hi]`` (from now), or None and why."""
    plant, now, grade = common["plant"], common["t_start_s"], common["grade_rad"]
    in_window = t_lo <= t_c <= t_hi

    def cruise(extra: str = "") -> SpeedPlan:
        params = ProfileParams(v0, v0, math.pi / t_c, math.pi / t_c, t_c)
        return make_plan("cruise", params, d, lim, plant, common["n_energy_samples"], now, "closed_form", 0.0,
                         f"cruise: arrival at the current speed ({t_c:.2f} s) is inside the window "
                         f"[{t_lo:.2f}, {t_hi:.2f}] s{note}{extra}", grade_rad=grade)

    if v0 >= lim.v_min_mps and in_window:
        return cruise(), ""
    if t_c > t_hi or (v0 < lim.v_min_mps and t_c >= t_lo):
        why = (f"arrival at the current speed ({t_c:.2f} s) misses the window [{t_lo:.2f}, {t_hi:.2f}] s"
               if t_c > t_hi else f"the current speed is below the minimum cruise speed {lim.v_min_mps:.2f} m/s")
        latest = min(max(t_lo, t_hi - h), t_c * (1.0 - 1e-6))
        candidates = [t for t in np.linspace(latest, t_lo, N_ARRIVAL_CANDIDATES)
                      if t > 0.0 and d / t <= lim.v_limit_mps]
        failures = []
        for i, t_arr in enumerate(candidates):
            t_arr = float(t_arr)
            if grid_start(v0, d, t_arr, (v0, lim.v_limit_mps), lim, plant, grade_rad=grade) is None:
                failures.append(f"{t_arr:.2f} s (no feasible grid point)")
                continue
            try:
                return solve_speed_fit(v0, d, t_arr, "speed_up",
                                       message=f"speed_up: {why}; t_arr = {t_arr:.2f} s{note}", **common), ""
            except SpeedFitError as err:
                failures.append(f"{t_arr:.2f} s ({err.status})")
                if failed_s is not None:
                    failed_s[0] += err.solve_time_s
        reason = (f"no feasible speed_up fit for t_arr in {', '.join(failures)}" if failures else
                  f"speed_up infeasible: no arrival in [{t_lo:.2f}, {t_hi:.2f}] s has an average speed "
                  f"in ({v0:.2f}, {lim.v_limit_mps:.2f}] m/s")
        if in_window and slow_cruise:
            return cruise(f", below the minimum cruise speed {lim.v_min_mps:.2f} m/s ({reason})"), ""
        return None, reason
    # t_c < t_lo: the vehicle would arrive before the window opens
    if v0 < lim.v_min_mps or d / t_lo < lim.v_min_mps:
        why = (f"slowing down to arrive at {t_lo:.2f} s needs an average {d / t_lo:.2f} m/s "
               f"below the minimum cruise speed {lim.v_min_mps:.2f} m/s")
        # the paper's stop profile to the bar: still rolling at t_lo, at v_glide
        v_glide = profile_speed(t_lo, stop_params(v0, d)) if v0 > 0.0 and 2.0 * d / v0 > t_lo else 0.0
        v_floor = max(v_glide, HOLD_SPEED_MPS)
        if not relax_rolling_stops or v_glide < HOLD_SPEED_MPS or not (v0 > v_floor and d / t_lo >= v_floor):
            return None, why
        frac = min(v_floor / lim.v_limit_mps, lim.min_cruise_frac)
        relaxed = dict(common, min_cruise_frac=frac)
        lim_r = DrivingLimits(lim.v_limit_mps, lim.a_max_mps2, lim.b_max_mps2, lim.j_max_mps3, frac)
        if grid_start(v0, d, t_lo, (lim_r.v_min_mps, v0), lim_r, plant, grade_rad=grade) is None:
            return None, f"{why}; no feasible slow_down grid point down to {v_floor:.2f} m/s"
        try:
            return solve_speed_fit(v0, d, t_lo, "slow_down", message=(
                f"slow_down below the minimum cruise speed ({why}): a stop would still be rolling at "
                f"{v_glide:.2f} m/s when the window opens{note}"), **relaxed), ""
        except SpeedFitError as err:
            if failed_s is not None:
                failed_s[0] += err.solve_time_s
            return None, f"{why}; no feasible slow_down fit down to {v_floor:.2f} m/s ({err.status})"
    if grid_start(v0, d, t_lo, (lim.v_min_mps, v0), lim, plant, grade_rad=grade) is None:
        return None, f"no feasible slow_down grid point for t_arr = {t_lo:.2f} s"
    try:
        return solve_speed_fit(v0, d, t_lo, "slow_down", message=f"slow_down: arrival at the current speed "
                               f"({t_c:.2f} s) is before the window opens ({t_lo:.2f} s){note}", **common), ""
    except SpeedFitError as err:
        if failed_s is not None:
            failed_s[0] += err.solve_time_s
        return None, f"no feasible slow_down fit for t_arr = {t_lo:.2f} s ({err.status})"
