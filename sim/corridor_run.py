"""One corridor simulation of a batch of study vehicles: SUMO drives the background traffic and the
twins, :class:`~hevptm.control.ecodrive.EcoDriver` the eco vehicles (:func:`simulate_run`); the
0.1-s trajectory, stop-bar crossings, plans and queue predictions of every watched vehicle come
back as :class:`VehicleRun`.

``cfg`` and ``settings`` are the corridor study's :class:`~hevptm.studies.corridor_config.CorridorConfig`
and :class:`~hevptm.studies.corridor_config.CorridorSettings` (read here by attribute: direction,
communication range, demand scale, trip budget, twin driver, controller; the twins' drivers, the
network files, the controller's, queue model's and driving limits' settings and the plant).
:func:`baseline_run` and :func:`eco_run` are the engine's tasks (module-level functions, so they
can run on a Dask worker).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import pandas as pd

from hevptm.formulations.queue_errors import ERROR_COLUMNS, PREDICTION_COLUMNS, prediction_errors
from hevptm.control.ecodrive import EcoDriver
from hevptm.control.information import information_view, planning_range_m
from .sumo import CorridorSimulation, GridlockError, SimulationTimeLimitError

__all__ = ["RUN_ERRORS", "RunFailed", "CROSSING_COLUMNS", "PREDICTION_RECORD_COLUMNS", "RUN_COUNTER", "VehicleRun", "simulate_run", "simulate_batch",
           "baseline_run", "eco_run"]

#: Simulated corridor runs started by this process (mode, sumo_seed); tests use it to check resume.
RUN_COUNTER: list[tuple[str, int]] = []
#: Columns of a crossing record (one per vehicle, run and stop bar).
CROSSING_COLUMNS = ["vehicle_id", "run", "tls_id", "lane_id", "link_index", "t_cross_s", "v_cross_mps",
                    "signal_state", "profile_type", "window_start_s", "window_end_s", "planned_arrival_s", "control"]
#: Columns of a queue-prediction record: the prediction and its error.
PREDICTION_RECORD_COLUMNS = PREDICTION_COLUMNS + ERROR_COLUMNS


@dataclass
class VehicleRun:
    """One vehicle's run (eco or twin) as recorded during the co-simulation.

    Attributes
    ----------
    vehicle_id : str
    mode : str
        ``"eco"`` or ``"baseline"`` (the twin).
    trajectory : pandas.DataFrame
        The 0.1-s frames of :meth:`CorridorSimulation.trajectory` (``t_s, pos_m, v_mps,
        v_cmd_mps, override, lane_id``).
    crossings : list of dict
        One per stop bar (:data:`CROSSING_COLUMNS`).
    plans, predictions : list of dict
        Plans made (:data:`~hevptm.control.ecodrive.PLAN_COLUMNS`) and the prediction at each
        entry into range with its error (:data:`PREDICTION_RECORD_COLUMNS`); eco runs only.
    """

    vehicle_id: str
    mode: str
    trajectory: pd.DataFrame
    crossings: list = field(default_factory=list)
    plans: list = field(default_factory=list)
    predictions: list = field(default_factory=list)


def simulate_run(sumo_seed: int, releases, eco_ids, cfg, settings) -> tuple[dict[str, VehicleRun], dict]:
    """One corridor simulation of a batch: ``eco_ids`` under the controller, the others SUMO-driven.

    Every vehicle of ``releases`` is released, in the order given, exactly as in the batch's
    baseline run (same SUMO seed, ids, times, lanes; twins with ``cfg.twin_driver``'s driver);
    the vehicles of ``eco_ids`` are the only difference: they are driven by
    :class:`~hevptm.control.ecodrive.EcoDriver` (``cfg.controller == "ecodrive"``) or keep the
    twin's SUMO driver (``"sumo"``, the null controller).

    Parameters
    ----------
    sumo_seed : int
        SUMO seed [-], >= 0.
    releases : sequence of (vehicle_id, release_s, lane)
        The batch: release times [s] and entry lanes (0, 1).
    eco_ids : sequence of str
        Vehicles under the controller; empty: the baseline run.
    cfg : CorridorConfig
        Direction, communication range, demand scale, trip budget, twin driver, controller and
        its information level (module notes).
    settings : CorridorSettings
        Twins' drivers, network files, controller, queue-model and driving-limit settings, plant.

    Returns
    -------
    (runs, stats)
        ``{vehicle_id: VehicleRun}`` of the ``eco_ids`` (mode ``"eco"``; the run ends when they
        have all left the corridor) or, for the baseline run, of every vehicle (mode
        ``"baseline"``; the run ends when all have left); ``stats`` is ``{sim_time_s, wall_s,
        plans, plan_solve_s, control_s}``.

    Raises
    ------
    hevptm.sim.sumo.GridlockError, SimulationTimeLimitError
        The run jammed, or a vehicle did not finish within ``trip_budget_s`` of the last release.
    """
    releases = [(str(v), float(r), int(lane)) for v, r, lane in releases]
    if not releases:
        raise ValueError("releases must name at least one vehicle")
    ids = [r[0] for r in releases]
    eco = [str(v) for v in eco_ids]
    unknown = sorted(set(eco) - set(ids))
    if unknown:
        raise ValueError(f"eco_ids {unknown} are not released in this run (released: {ids})")
    t_wall = time.perf_counter()
    cap = max(r[1] for r in releases) + cfg.trip_budget_s
    RUN_COUNTER.append(("eco" if eco else "baseline", int(sumo_seed)))
    twin = settings.twin_drivers[cfg.twin_driver]
    driven = set(eco) if cfg.controller == "ecodrive" else set()
    watch = eco or ids
    with CorridorSimulation(seed=int(sumo_seed), max_time_s=cap, demand_scale=cfg.demand_scale,
                            files=settings.files, watch_directions=(cfg.direction,), drivers=(twin,)) as sim:
        for vid, rel, lane in releases:
            sim.release_eco(vid, rel, lane=sim.entry_lane(lane), direction=cfg.direction, driver=None if vid in driven else twin)
        route = getattr(settings.files, "eco_route", None)  # a user's network: its road's elevation for Stage I
        driver = (EcoDriver(information_view(sim, cfg.info, settings.information),
                            planning_range_m(cfg.info, cfg.comm_range_m, settings.information), settings.ecodrive,
                            settings.queue, settings.limits, settings.scenario.plant, info=cfg.info,
                            elevation_m=route.elevation_m if route is not None and route.has_grade else None)
                  if driven else None)
        first = min(r[1] for r in releases)
        sim.run_until(math.floor(first / sim.step_s) * sim.step_s)
        while not all(sim.has_arrived(v) for v in watch):
            sim.step()
            if driver is not None:
                for vid in sim.eco_ids():
                    if vid in driven:
                        driver.update(vid, sim.eco_state(vid))
        crossings = sim.crossings()
        runs = {}
        for vid in watch:
            mode = "eco" if eco else "baseline"
            info = driver.crossing_info.get(vid, {}) if driver else {}
            rows = []
            for c in crossings[crossings["vehicle_id"] == vid].to_dict("records"):
                extra = info.get(c["tls_id"], {})
                rows.append({**{k: None for k in CROSSING_COLUMNS}, **c, "run": mode,
                             "profile_type": extra.get("profile_type", ""),
                             "window_start_s": extra.get("window_start_s", math.nan),
                             "window_end_s": extra.get("window_end_s", math.nan),
                             "planned_arrival_s": extra.get("planned_arrival_s", math.nan),
                             "control": extra.get("control", "sumo" if vid not in driven else "")})
            preds = []
            if driver is not None and driver.predictions.get(vid):
                preds = prediction_errors(pd.DataFrame(driver.predictions[vid], columns=PREDICTION_COLUMNS),
                                          crossings).to_dict("records")
            runs[vid] = VehicleRun(vid, mode, sim.trajectory(vid), rows,
                                   driver.plans.get(vid, []) if driver else [], preds)
        stats = dict(sim_time_s=sim.time_s, wall_s=time.perf_counter() - t_wall,
                     plans=driver.n_plans if driver else 0, plan_solve_s=driver.solve_time_s if driver else 0.0,
                     control_s=driver.control_s if driver else 0.0)
    return runs, stats


def simulate_batch(sumo_seed: int, releases: list[tuple[str, float, int]], mode: str, cfg, settings,
                   progress: bool = False) -> tuple[dict[str, VehicleRun], dict]:
    """One run of the **batched** design: all of ``releases`` under the controller (``mode="eco"``)
    or all SUMO-driven (``mode="baseline"``, the twins); :func:`simulate_run` with ``eco_ids``
    all or none.  ``progress`` is accepted for compatibility and ignored."""
    if mode not in ("eco", "baseline"):
        raise ValueError(f"mode must be 'eco' or 'baseline', got {mode!r}")
    return simulate_run(sumo_seed, releases, [r[0] for r in releases] if mode == "eco" else (), cfg, settings)


#: Failures of a SUMO run that another seed may avoid (retried); anything else stops the run.
RUN_ERRORS = (GridlockError, SimulationTimeLimitError)


@dataclass(frozen=True)
class RunFailed:
    """The result of a SUMO run that ended in an expected failure (:data:`RUN_ERRORS`: gridlock, time
    limit): returned by the run tasks rather than raised, so a Dask worker does not log an expected
    condition as a crashed task with its traceback."""

    error: str  # the exception's class name, e.g. "GridlockError"
    message: str

    def __str__(self) -> str:
        return self.message


def _run_or_failure(sumo_seed, releases, eco_ids, cfg, settings):
    try:
        return simulate_run(sumo_seed, releases, eco_ids, cfg, settings)
    except RUN_ERRORS as exc:
        return RunFailed(type(exc).__name__, str(exc))


def baseline_run(sumo_seed: int, releases, cfg, settings):
    """Task: the baseline run of a batch (every vehicle SUMO-driven); see :func:`simulate_run`.  An
    expected failure comes back as a :class:`RunFailed` record."""
    return _run_or_failure(sumo_seed, releases, (), cfg, settings)


def eco_run(sumo_seed: int, releases, eco_ids, cfg, settings):
    """Task: an eco run of a batch (``eco_ids`` under the controller); see :func:`simulate_run`.  An
    expected failure comes back as a :class:`RunFailed` record."""
    return _run_or_failure(sumo_seed, releases, eco_ids, cfg, settings)
