"""Stage I study: eco-driving vehicles and their twins on the SUMO corridor, scored on the plant.

``hevptm corridor --vehicles N --seed S --out DIR [--design {isolated,batched}] [--comm-range R ...]
[--twin-driver {ideal,human} ...] [--workers N | --scheduler ADDRESS]``

Each of the ``N`` study vehicles is released at a random time and lane into the corridor's
background traffic.  Its saving compares two SUMO runs with the same seed: its **baseline** run
(SUMO's own driver — the *twin*) and its **eco** run (the eco-driving controller,
:class:`hevptm.control.ecodrive.EcoDriver`: an Eq. (4) approach plan from entry into communication
range to each stop bar, gentle Eq. (4) departures, cruise at the speed limit in between).  Both
trajectories (0.1 s) are resampled to 1 s, written to ``traces/`` and scored by the plant
simulator (:func:`hevptm.sim.simulate.simulate` with the constant set-point A/C at 26 °C and
the rule-based split of the settings' scenario, on the ``--battery`` model): the score is computed from exactly the saved
file's bytes.

Designs (``--design``)
----------------------
Vehicles are simulated in *batches* of ``batch_size`` that share a SUMO seed: release times
``warmup_s + j * spacing_s + U(0, jitter_s)`` (slot ``j``), at least one 100-s signal cycle apart;
lanes at random; batch ``b`` uses SUMO seed ``seed * 1000 + b``.

``isolated`` (default) — the counterfactual: the batch's **baseline run** carries all its vehicles
driven by SUMO (one run, shared by the batch); vehicle ``i``'s **eco run** is that same run with
only vehicle ``i`` switched to the controller (the other study vehicles drive as SUMO drives them,
in both runs), simulated until ``i`` leaves the corridor.  The two runs differ only in ``i``'s
controller, so its saving is its own.  A batch of ``B`` vehicles costs ``B + 1`` runs.  With the
null controller (``--controller sumo``: the "eco" vehicle keeps SUMO's driver) the eco run *is*
the baseline run and every saving is exactly 0.000 % (a test).

``batched`` — one eco run carries all the batch's eco vehicles, one run their twins (2 runs per
batch).  Cheaper, but the eco vehicles change the traffic for each other: a vehicle whose planner
never acted can still score several percent against its twin (README: both designs on 50
vehicles).

Twins' drivers (``--twin-driver``)
----------------------------------
``ideal`` (default): the eco vehicle type without driver imperfection, reacting every step.
``human``: SUMO's Krauss imperfection ``sigma`` and a longer action step (reaction time) and
headway, values and sources in ``study.yaml`` (``twin_human``).  Eco vehicles are the same in both.

Communication range (``--comm-range``)
--------------------------------------
The paper does not state its range.  Links here are 520-560 m long; 500 m (default) lets a plan
cover nearly the whole link.  Shorter ranges leave part of each link without signal information;
the vehicle then cruises at the speed limit and departs gently (it is never handed to SUMO's
maximum-acceleration launch).  A range shorter than the stopping distance at the speed limit is
refused.  Several ranges (and twin drivers) given at once run one study each, in
``DIR/<driver>_<range>m/``, on one engine, and write the comparison ``ranges.csv``, ``ranges.md``
and ``fig_ranges.png`` in ``DIR`` (``hevptm sweep`` generalizes this to any grid and seeds).

Tasks, retries, resume
----------------------
Every SUMO run and every vehicle's scoring is a task on the engine (:mod:`hevptm.studies.engine`:
this process, a ``LocalCluster`` of ``--workers`` processes, or ``--scheduler``); identical runs
(the same baseline run wanted by several studies, e.g. ranges of a sweep) run once.  Results do
not depend on where tasks run: a parallel run writes the same files as a serial one.

A run that gridlocks (or overruns its time budget) is tried again with seed
``seed * 1000 + b + 200 k`` (attempt ``k``, up to ``max_attempts``), for the vehicles it
concerns (isolated: a failed eco run retries that vehicle, a failed baseline run its batch); the
seed a vehicle was simulated with is in ``vehicles.csv``.  A vehicle that fails every attempt is
recorded as failed (``vehicles/veh_XXX.json``, the summary's ``failed_vehicles``); a re-run
reuses that outcome unless ``--retry-failed`` is given.  When a study has no finished vehicle,
the run fails with a one-line message.

Each vehicle is a *unit* of the run directory (:mod:`hevptm.studies.rundir`): its record
``vehicles/veh_XXX.json`` and two traces are saved when it is scored, keyed by everything that
determines it (the study's configuration, its batch's releases, the settings, the data files,
the code version).  A re-run reuses a vehicle only if its key matches and recomputes it
otherwise; the tables are rebuilt from the saved records, and files of vehicles no longer in the
study are removed, so a killed and re-run study ends with the same files as an uninterrupted one.

Outputs in ``DIR``
------------------
``vehicles.csv`` (one row per vehicle), ``crossings.csv`` (one row per vehicle, run and stop bar),
``overrides.csv`` (override episodes), ``plans.csv`` (every plan made), ``queue_predictions.csv``
(the prediction at the entry into range of every approach, with its error:
:func:`hevptm.formulations.queue.prediction_errors`), ``summary.json`` (mean saving with its 95 %
bootstrap interval, :mod:`hevptm.studies.uncertainty`), ``report.md``,
``traces/veh_XXX_{eco,baseline}.csv`` (1 s), the figures ``fig6_savings.png`` (as the paper's
Fig. 6) and ``fig7_example.png`` (speed, SOC, engine speed of an example vehicle, as Fig. 7),
and ``timings.json`` (wall-clock times and task costs: the only file that differs between two
identical runs).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import io as _text_io
import json
import math
import time
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

import numpy as np
import pandas as pd

from hevptm.formulations.cycles import resample_trace
from hevptm.formulations.params import (
    BATTERY_MODELS,
    ParameterError,
    Validated,
    build_section,
    check_range,
    data_path,
    param,
    read_param_file,
)
from hevptm.formulations.queue import (
    ERROR_COLUMNS,
    PREDICTION_COLUMNS,
    QueueModelParams,
    load_queue_params,
    prediction_errors,
    queue_error_summary,
)
from hevptm.formulations.scenario import Scenario, load_scenario
from hevptm.formulations.speed_profile import DrivingLimits, min_stopping_distance_m, read_limit_defaults
from hevptm.control.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.sim.corridor_network import (
    CORRIDOR_DIR,
    CorridorFiles,
    TrafficError,
    corridor_files,
    route_speed_limit_mps,
)
from hevptm.control.ecodrive import PLAN_COLUMNS, EcoDriveParams, EcoDriver, load_ecodrive_params
from hevptm.sim.simulate import simulate
from hevptm.sim.sumo import CorridorSimulation, DriverParams, GridlockError, SimulationTimeLimitError

from . import engine as engines
from . import io, progress, rundir
from .corridor_plots import plot_example, plot_ranges, plot_savings
from .options import add_battery_argument, integer
from .uncertainty import bootstrap_mean_ci

__all__ = [
    "CorridorConfig",
    "CorridorSettings",
    "CorridorRunFailed",
    "SavedStateError",
    "ScoringParams",
    "VehicleRun",
    "Study",
    "FleetResult",
    "load_settings",
    "check_inputs",
    "add_corridor_arguments",
    "run_corridor",
    "run_studies",
    "release_schedule",
    "simulate_run",
    "simulate_batch",
    "baseline_run",
    "eco_run",
    "score_vehicle",
    "vehicle_record",
    "one_vehicle_traces",
    "score_trace",
    "count_stops",
    "trace_1s",
    "trace_csv",
    "saving_summary",
    "RUN_COUNTER",
]

#: Paper figures (§V, Fig. 6): mean and max saving of Stage I over 50 vehicles, vehicles worse.
PAPER = {"mean_saving_pct": 13.1, "max_saving_pct": 29.8, "n_negative": 2, "vehicles": 50}
#: Defaults of the study and the twins' drivers (inside the ``hevptm.data`` package).
STUDY_FILE = "corridor/study.yaml"
TWIN_DRIVERS = ("ideal", "human")
#: Study designs (see the module docstring) and controllers of the "eco" vehicle.
DESIGNS = ("isolated", "batched")
CONTROLLERS = ("ecodrive", "sumo")
#: Seed offset between two attempts of a batch (more than the number of batches).
ATTEMPT_SEED_STRIDE = 200
#: Simulated corridor runs started by this process (mode, sumo_seed); tests use it to check resume.
RUN_COUNTER: list[tuple[str, int]] = []
#: Failures of a SUMO run that another seed may avoid (retried); anything else stops the run.
RUN_ERRORS = (GridlockError, SimulationTimeLimitError)

VEHICLE_COLUMNS = [
    "vehicle_id", "batch", "sumo_seed", "attempt", "release_s", "lane", "depart_s",
    "baseline_fuel_g", "eco_fuel_g", "fuel_saving_pct",
    "baseline_energy_mj", "eco_energy_mj", "saving_pct",
    "baseline_soc_end_pct", "eco_soc_end_pct",
    "baseline_travel_time_s", "eco_travel_time_s", "travel_time_change_pct",
    "baseline_distance_m", "eco_distance_m",
    "baseline_stops", "eco_stops", "overrides", "override_s", "plans",
    "profiles", "eco_red_crossings", "baseline_red_crossings",
]
CROSSING_COLUMNS = ["vehicle_id", "run", "tls_id", "lane_id", "link_index", "t_cross_s", "v_cross_mps",
                    "signal_state", "profile_type", "window_start_s", "window_end_s", "planned_arrival_s", "control"]
OVERRIDE_COLUMNS = ["vehicle_id", "t_start_s", "t_end_s", "duration_s", "max_deficit_mps", "tls_id"]
PREDICTION_RECORD_COLUMNS = PREDICTION_COLUMNS + ERROR_COLUMNS
#: Columns of ``plans.csv``: the plans without their wall-clock solve time (in ``timings.json``).
SAVED_PLAN_COLUMNS = [c for c in PLAN_COLUMNS if not io.is_timing_key(c)]
#: Files of one study (besides ``vehicles/`` and ``traces/``).
TABLE_FILES = ("vehicles.csv", "crossings.csv", "overrides.csv", "plans.csv", "queue_predictions.csv")


class CorridorRunFailed(TrafficError):
    """No vehicle of a study finished (every attempt failed); the message says why and what to do.

    A :class:`~hevptm.sim.corridor_network.TrafficError`, so a ``ValueError``: the command
    line prints its one line (a command line that tells failed runs apart can catch this class).
    """


class SavedStateError(ValueError):
    """A file of a previous run in the output directory cannot be read; the message names it."""


# --------------------------------------------------------------------------------------------
# Configuration and settings
# --------------------------------------------------------------------------------------------

_INT_FIELDS = {"n_vehicles": (1, 200), "seed": (0, 1_000_000), "batch_size": (1, 20), "max_attempts": (1, 5)}
_FLOAT_FIELDS = {"spacing_s": (30.0, 600.0, "s"), "jitter_s": (0.0, 600.0, "s"), "warmup_s": (0.0, 3600.0, "s"),
                 "comm_range_m": (50.0, 1000.0, "m"), "demand_scale": (0.1, 2.0, "-"),
                 "trip_budget_s": (300.0, 7200.0, "s")}


@dataclass(frozen=True)
class CorridorConfig:
    """Settings of one corridor study (validated); defaults in ``data/corridor/study.yaml``.

    Build with :meth:`defaults` (``CorridorConfig.defaults(n_vehicles=20)``).

    Attributes
    ----------
    n_vehicles : int
        Eco vehicles (each with a twin) [-], in [1, 200] (more: several seeds, e.g. a sweep).
    seed : int
        Study seed [-], in [0, 1e6]: draws release times and lanes; batch ``b`` runs SUMO with
        seed ``seed * 1000 + b`` (:meth:`sumo_seed`).
    batch_size : int
        Eco vehicles per pair of runs [-], in [1, 20].
    spacing_s : float
        Release spacing within a batch [s], in [30, 600].
    jitter_s : float
        Random release offset, uniform in ``[0, jitter_s)`` [s], in [0, 600].
    warmup_s : float
        Background traffic before the first release of a batch [s], in [0, 3600].
    comm_range_m : float
        V2I communication range: planning starts this far from the stop bar [m], in [50, 1000]
        and at least the stopping distance at the speed limit (:func:`check_inputs`).
    demand_scale : float
        Background demand multiplier [-], in [0.1, 2].
    direction : str
        ``"eb"`` (peak direction) or ``"wb"``.
    trip_budget_s : float
        Simulated time allowed after the last release of a run [s], in [300, 7200].
    twin_driver : str
        ``"ideal"`` or ``"human"``: the twins' SUMO driver (``study.yaml``).
    max_attempts : int
        SUMO seeds tried for a vehicle at most before it counts as failed [-], in [1, 5].
    design : str
        ``"isolated"`` (default): a vehicle's eco run is its batch's baseline run with only that
        vehicle switched to the controller; ``"batched"``: one eco run carries the whole batch
        (the eco vehicles change the traffic for each other).  See the module docstring.
    controller : str
        ``"ecodrive"`` (default): :class:`~hevptm.control.ecodrive.EcoDriver`; ``"sumo"``: the
        null controller — the "eco" vehicle keeps the twin's SUMO driver, so every saving of
        the isolated design is exactly 0 (a check of the design).
    battery : str
        The plant's battery model for scoring: ``"eq3"`` (default) or ``"physical"``.
    """

    n_vehicles: int
    seed: int
    batch_size: int
    spacing_s: float
    jitter_s: float
    warmup_s: float
    comm_range_m: float
    demand_scale: float
    direction: str
    trip_budget_s: float
    twin_driver: str
    max_attempts: int
    design: str
    controller: str
    battery: str

    def __post_init__(self):
        for name, (lo, hi) in _INT_FIELDS.items():
            val = getattr(self, name)
            if isinstance(val, bool) or not isinstance(val, (int, float, np.integer, np.floating)) \
                    or not math.isfinite(val) or int(val) != val:
                raise ParameterError(f"{name}: expected an integer in the allowed range [{lo}, {hi}], got {val!r}")
            check_range(name, int(val), lo, hi, "-")
            object.__setattr__(self, name, int(val))
        for name, (lo, hi, unit) in _FLOAT_FIELDS.items():
            val = getattr(self, name)
            check_range(name, val, lo, hi, unit)
            object.__setattr__(self, name, float(val))
        if self.direction not in ("eb", "wb"):
            raise ParameterError(f"direction must be 'eb' or 'wb', got {self.direction!r}")
        for name, allowed in (("twin_driver", TWIN_DRIVERS), ("design", DESIGNS), ("controller", CONTROLLERS),
                              ("battery", tuple(BATTERY_MODELS))):
            if getattr(self, name) not in allowed:
                raise ParameterError(f"{name} must be one of {', '.join(allowed)}, got {getattr(self, name)!r}")

    @classmethod
    def defaults(cls, path: str | Path | None = None, **overrides) -> "CorridorConfig":
        """The defaults of ``study.yaml`` (section ``study``), with ``overrides`` applied."""
        f = Path(path) if path else data_path(STUDY_FILE)
        section = read_param_file(f).get("study")
        names = [fl.name for fl in fields(cls)]
        if not isinstance(section, dict) or set(section) != set(names):
            raise ParameterError(f"{f}: section 'study' must hold exactly {', '.join(names)}")
        unknown = set(overrides) - set(names)
        if unknown:
            raise ParameterError(f"unknown corridor setting(s) {sorted(unknown)}; known: {', '.join(names)}")
        kw = {n: section[n]["value"] for n in names}
        kw.update(overrides)
        return cls(**kw)

    def replace(self, **changes) -> "CorridorConfig":
        """A copy with ``changes`` (validated)."""
        return dataclasses.replace(self, **changes)

    def sumo_seed(self, batch: int, attempt: int = 0) -> int:
        """SUMO seed of batch ``batch`` at attempt ``attempt`` (0 first) [-]."""
        return self.seed * 1000 + int(batch) + ATTEMPT_SEED_STRIDE * int(attempt)


@dataclass(frozen=True)
class ScoringParams(Validated):
    """Stop detection on the 0.1-s trajectories (``study.yaml``, section ``scoring``).

    A stop starts below ``stop_speed_mps`` and ends above ``go_speed_mps`` (hysteresis) [m/s].
    """

    SECTION = "scoring"
    stop_speed_mps: float = param(0.0, 5.0, "m/s")
    go_speed_mps: float = param(0.0, 10.0, "m/s")

    def _check(self) -> None:
        if not self.stop_speed_mps < self.go_speed_mps:
            raise ParameterError("scoring.stop_speed_mps must be below scoring.go_speed_mps (hysteresis)")


@dataclass(frozen=True)
class CorridorSettings:
    """Everything a corridor run needs besides its :class:`CorridorConfig`, built once from ``data/``.

    Attributes
    ----------
    ecodrive : EcoDriveParams
    queue : QueueModelParams
    limits : DrivingLimits
        Driving limits at the route's speed limit.
    scenario : Scenario
        Plant, ambient, initial state and controllers of the scoring (``scenario.plant`` is also
        the plant of the planner's fuel objective).
    twin_drivers : dict
        ``{"ideal": DriverParams, "human": DriverParams}``.
    scoring : ScoringParams
    speed_limit_mps : float
        Highest speed limit along the eco routes [m/s].
    files : CorridorFiles
        Network and routes (:func:`load_settings` builds or checks the network before any run).
    """

    ecodrive: EcoDriveParams
    queue: QueueModelParams
    limits: DrivingLimits
    scenario: Scenario
    twin_drivers: dict
    scoring: ScoringParams
    speed_limit_mps: float
    files: CorridorFiles | None = field(default=None)  # None: the default corridor

    def with_ecodrive(self, **changes) -> "CorridorSettings":
        """These settings with controller options changed (``EcoDriveParams`` fields, validated)."""
        return dataclasses.replace(self, ecodrive=self.ecodrive.replace(**changes)) if changes else self


def _driver(section, where: str) -> DriverParams:
    if not isinstance(section, dict) or set(section) != {"sigma", "action_step_s", "tau_s"}:
        raise ParameterError(f"{where}: a twin driver needs exactly sigma, action_step_s and tau_s")
    try:
        return DriverParams(**{k: float(v["value"]) for k, v in section.items()})
    except (TypeError, KeyError, ValueError) as exc:
        raise ParameterError(f"{where}: {exc}") from None


def load_settings(study_file: str | Path | None = None, plain_dir: Path | str = CORRIDOR_DIR,
                  files: CorridorFiles | None = None, direction: str = "eb") -> CorridorSettings:
    """Build :class:`CorridorSettings` from ``data/`` (or the files given)."""
    f = Path(study_file) if study_file else data_path(STUDY_FILE)
    doc = read_param_file(f)
    v_lim = route_speed_limit_mps(direction, plain_dir)
    lim = read_limit_defaults()
    return CorridorSettings(
        ecodrive=load_ecodrive_params(),
        queue=load_queue_params(),
        limits=DrivingLimits(v_lim, lim["a_max_mps2"], lim["b_max_mps2"], lim["j_max_mps3"], lim["min_cruise_frac"]),
        scenario=load_scenario(),
        twin_drivers={name: _driver(doc.get(f"twin_{name}"), f"{f}: twin_{name}") for name in TWIN_DRIVERS},
        scoring=build_section(ScoringParams, doc.get("scoring"), str(f)),
        speed_limit_mps=v_lim,
        files=files if files is not None else corridor_files(plain_dir),  # built (or checked) before any run
    )


def check_inputs(cfg: CorridorConfig, settings: CorridorSettings) -> None:
    """Refuse a communication range shorter than the stopping distance at the speed limit.

    Raises
    ------
    ParameterError
        Names ``comm_range_m``, the stopping distance and how it follows from the limits.
    """
    lim = settings.limits
    d_min = min_stopping_distance_m(settings.speed_limit_mps, lim.b_max_mps2, lim.j_max_mps3)
    if cfg.comm_range_m < d_min:
        raise ParameterError(
            f"comm_range_m = {cfg.comm_range_m:g} m is shorter than the stopping distance at the speed limit, "
            f"{d_min:.1f} m ({settings.speed_limit_mps:g} m/s within the deceleration limit {lim.b_max_mps2:g} m/s^2 "
            f"and jerk limit {lim.j_max_mps3:g} m/s^3): a vehicle entering range could not stop at a red; use at "
            f"least {math.ceil(d_min)} m")


def release_schedule(cfg: CorridorConfig) -> pd.DataFrame:
    """Release time and lane of every vehicle.

    Returns
    -------
    pandas.DataFrame
        ``vehicle_id`` (``veh_000`` ...), ``index``, ``batch``, ``slot``, ``sumo_seed`` (first
        attempt), ``release_s`` (absolute time in its batch's runs) [s] and ``lane`` (0 right,
        1 left).  The first ``k`` rows are the same for every ``n_vehicles >= k``.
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
# One SUMO run
# --------------------------------------------------------------------------------------------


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


def simulate_run(sumo_seed: int, releases, eco_ids=(), cfg: CorridorConfig | None = None,
                 settings: CorridorSettings | None = None) -> tuple[dict[str, VehicleRun], dict]:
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
    cfg : CorridorConfig, optional
        Direction, communication range, demand scale, trip budget, twin driver, controller.
    settings : CorridorSettings, optional
        Default :func:`load_settings`.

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
    cfg = cfg or CorridorConfig.defaults(n_vehicles=max(1, len(releases)))
    settings = settings or load_settings(direction=cfg.direction)
    t_wall = time.perf_counter()
    cap = max(r[1] for r in releases) + cfg.trip_budget_s
    RUN_COUNTER.append(("eco" if eco else "baseline", int(sumo_seed)))
    twin = settings.twin_drivers[cfg.twin_driver]
    driven = set(eco) if cfg.controller == "ecodrive" else set()
    watch = eco or ids
    with CorridorSimulation(seed=int(sumo_seed), max_time_s=cap, demand_scale=cfg.demand_scale,
                            files=settings.files, watch_directions=(cfg.direction,)) as sim:
        for vid, rel, lane in releases:
            sim.release_eco(vid, rel, lane=lane, direction=cfg.direction, driver=None if vid in driven else twin)
        driver = (EcoDriver(sim, cfg.comm_range_m, settings.ecodrive, settings.queue, settings.limits, settings.scenario.plant)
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


def simulate_batch(sumo_seed: int, releases: list[tuple[str, float, int]], mode: str,
                   cfg: CorridorConfig | None = None, settings: CorridorSettings | None = None,
                   progress: bool = False) -> tuple[dict[str, VehicleRun], dict]:
    """One run of the **batched** design: all of ``releases`` under the controller (``mode="eco"``)
    or all SUMO-driven (``mode="baseline"``, the twins); :func:`simulate_run` with ``eco_ids``
    all or none.  ``progress`` is accepted for compatibility and ignored."""
    if mode not in ("eco", "baseline"):
        raise ValueError(f"mode must be 'eco' or 'baseline', got {mode!r}")
    return simulate_run(sumo_seed, releases, [r[0] for r in releases] if mode == "eco" else (), cfg, settings)


# tasks (module-level functions, so they can run on a Dask worker)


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


def baseline_run(sumo_seed: int, releases, cfg: CorridorConfig, settings: CorridorSettings):
    """Task: the baseline run of a batch (every vehicle SUMO-driven); see :func:`simulate_run`.  An
    expected failure comes back as a :class:`RunFailed` record."""
    return _run_or_failure(sumo_seed, releases, (), cfg, settings)


def eco_run(sumo_seed: int, releases, eco_ids, cfg: CorridorConfig, settings: CorridorSettings):
    """Task: an eco run of a batch (``eco_ids`` under the controller); see :func:`simulate_run`.  An
    expected failure comes back as a :class:`RunFailed` record."""
    return _run_or_failure(sumo_seed, releases, eco_ids, cfg, settings)


def score_vehicle(meta: dict, eco_result, base_result, scoring: ScoringParams, scenario: Scenario) -> dict:
    """Task: one vehicle's record from the results of its eco and baseline runs (see
    :func:`vehicle_record`); the traces come back as CSV text (``trace_csv``) for the caller
    to save, byte for byte what was scored."""
    vid = meta["vehicle_id"]
    rec = vehicle_record(meta, eco_result[0][vid], base_result[0][vid], None, scoring, scenario, as_saved=True)
    rec.pop("traces")
    return rec


# --------------------------------------------------------------------------------------------
# Trace processing and scoring
# --------------------------------------------------------------------------------------------


def count_stops(v_mps, stop_mps: float, go_mps: float) -> int:
    """Number of stops in a speed series: drops below ``stop_mps`` after being above ``go_mps``.

    Parameters
    ----------
    v_mps : array
        Speeds [m/s] (any uniform step).
    stop_mps, go_mps : float
        Hysteresis thresholds [m/s], ``stop_mps < go_mps`` (:class:`ScoringParams`).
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


def trace_csv(trace: pd.DataFrame) -> str:
    """The CSV text a 1-s trace is saved as (6 significant digits, :func:`hevptm.studies.io.csv_text`)."""
    return io.csv_text(trace)


def _baseline_run(trace: pd.DataFrame, scenario: Scenario):
    return simulate(trace[["t_s", "v_mps"]], ConstantSetpointAC.from_scenario(scenario),
                    RuleBasedSplit.from_scenario(scenario), scenario)


def score_trace(trace: pd.DataFrame, scenario: Scenario) -> dict:
    """Score a 1-s speed trace with the plant simulator (Stage I setting of the paper §V).

    Runs :func:`hevptm.sim.simulate.simulate` on ``scenario`` with the constant set-point A/C
    (26 °C) and the rule-based split; returns the simulator's summary (``energy_equiv_mj`` [MJ],
    ``fuel_g`` [g], ``soc_end_pct`` [%], ...).
    """
    return _baseline_run(trace, scenario).summary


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


def vehicle_record(meta: dict, eco: VehicleRun, base: VehicleRun, out_dir: Path | None,
                   scoring: ScoringParams, scenario: Scenario, as_saved: bool | None = None) -> dict:
    """Resample, save (or render), read back and score one vehicle's pair of traces; its record.

    Parameters
    ----------
    meta : dict
        ``vehicle_id``, ``batch``, ``sumo_seed``, ``release_s``, ``lane`` and optionally
        ``attempt``.
    eco, base : VehicleRun
        The eco run and the twin's.
    out_dir : path or None
        Where ``traces/`` go (None: not saved here — the CSV text is returned to be saved).
    scoring : ScoringParams
    scenario : Scenario
        Of the scoring (:func:`score_trace`).
    as_saved : bool, optional
        Score the traces as parsed back from their CSV text (default: when ``out_dir`` is
        given); otherwise the in-memory 1-s traces are scored and returned.

    Returns
    -------
    dict
        ``row`` (:data:`VEHICLE_COLUMNS`), ``crossings``, ``overrides``, ``plans`` (without
        their wall-clock solve times), ``predictions``, ``plan_solve_s`` (IPOPT time of the
        vehicle's plans [s], a timing), ``traces`` (``{"eco", "baseline"}`` 1-s frames, the ones
        scored) and ``trace_csv`` (the CSV text of the traces).
    """
    vid = meta["vehicle_id"]
    as_saved = out_dir is not None if as_saved is None else bool(as_saved)
    traces, texts = {}, {}
    for run in (base, eco):
        tr = trace_1s(run.trajectory)
        text = trace_csv(tr)
        if out_dir is not None:
            io.atomic_write_text(Path(out_dir) / "traces" / f"{vid}_{run.mode}.csv", text)
        traces[run.mode] = pd.read_csv(_text_io.StringIO(text)) if as_saved else tr  # score what is saved
        texts[run.mode] = text
    sb, se = score_trace(traces["baseline"], scenario), score_trace(traces["eco"], scenario)
    tt_b = len(base.trajectory) * 0.1
    tt_e = len(eco.trajectory) * 0.1
    overrides = _override_episodes(vid, eco.trajectory, eco.crossings)
    stop, go = scoring.stop_speed_mps, scoring.go_speed_mps
    row = dict(
        vehicle_id=vid, batch=meta["batch"], sumo_seed=meta["sumo_seed"], attempt=int(meta.get("attempt", 0)),
        release_s=meta["release_s"], lane=meta["lane"], depart_s=float(eco.trajectory["t_s"].iloc[0]),
        baseline_fuel_g=sb["fuel_g"], eco_fuel_g=se["fuel_g"],
        fuel_saving_pct=100.0 * (sb["fuel_g"] - se["fuel_g"]) / sb["fuel_g"] if sb["fuel_g"] > 0 else math.nan,
        baseline_energy_mj=sb["energy_equiv_mj"], eco_energy_mj=se["energy_equiv_mj"],
        saving_pct=100.0 * (sb["energy_equiv_mj"] - se["energy_equiv_mj"]) / sb["energy_equiv_mj"],
        baseline_soc_end_pct=sb["soc_end_pct"], eco_soc_end_pct=se["soc_end_pct"],
        baseline_travel_time_s=round(tt_b, 1), eco_travel_time_s=round(tt_e, 1),
        travel_time_change_pct=100.0 * (tt_e - tt_b) / tt_b,
        baseline_distance_m=sb["distance_m"], eco_distance_m=se["distance_m"],
        baseline_stops=count_stops(base.trajectory["v_mps"], stop, go),
        eco_stops=count_stops(eco.trajectory["v_mps"], stop, go),
        overrides=len(overrides), override_s=round(sum(o["duration_s"] for o in overrides), 1),
        plans=len(eco.plans),
        profiles="/".join(c.get("profile_type") or "-" for c in eco.crossings),
        eco_red_crossings=sum(c["signal_state"] == "r" for c in eco.crossings),
        baseline_red_crossings=sum(c["signal_state"] == "r" for c in base.crossings),
    )
    plans = [{k: v for k, v in p.items() if not io.is_timing_key(k)} for p in eco.plans]
    return dict(row=row, crossings=base.crossings + eco.crossings, overrides=overrides, plans=plans,
                predictions=eco.predictions, plan_solve_s=float(sum(p.get("solve_time_s", 0.0) for p in eco.plans)),
                traces=traces, trace_csv=texts)


def one_vehicle_traces(seed: int, release_s: float, lane: int, direction: str = "eb",
                       comm_range_m: float | None = None, demand_scale: float | None = None,
                       twin_driver: str | None = None, engine: engines.Engine | None = None):
    """One eco vehicle and its twin, alone in the background traffic, at 1 s.

    Runs two corridor simulations with SUMO seed ``seed`` (eco and twin; two tasks on ``engine``
    if given, else one after the other here) and resamples both trajectories to 1 s.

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
    comm_range_m, demand_scale, twin_driver : optional
        Planning range [m], background demand multiplier [-] and the twin's driver; default the
        study's (``study.yaml``).
    engine : Engine, optional
        Where the two runs go (:mod:`hevptm.studies.engine`).

    Returns
    -------
    (baseline_trace, eco_trace, info)
        Two frames with ``t_s`` (from 0), ``v_mps`` and the extra columns of :func:`trace_1s`;
        ``info`` is the per-vehicle row of ``vehicles.csv`` plus ``crossings``, ``overrides``,
        ``plans`` and ``predictions`` (lists of dicts).
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise ParameterError(f"seed: expected an integer, got {seed!r}")
    check_range("seed", int(seed), 0, 2_000_000_000, "-")
    check_range("release_s", release_s, 0.0, 3600.0, "s")
    if lane not in (0, 1):
        raise ParameterError(f"lane must be 0 or 1, got {lane!r}")
    over = dict(n_vehicles=1, direction=direction)
    for k, v in (("comm_range_m", comm_range_m), ("demand_scale", demand_scale), ("twin_driver", twin_driver)):
        if v is not None:
            over[k] = v
    cfg = CorridorConfig.defaults(**over)
    settings = load_settings(direction=cfg.direction)
    check_inputs(cfg, settings)
    rel = [("veh", float(release_s), int(lane))]
    if engine is None:
        eco, base = eco_run(int(seed), rel, ("veh",), cfg, settings), baseline_run(int(seed), rel, cfg, settings)
    else:
        te = engine.submit(eco_run, int(seed), rel, ("veh",), cfg, settings, key=f"eco-veh-{seed}", meta={"kind": "eco"})
        tb = engine.submit(baseline_run, int(seed), rel, cfg, settings, key=f"baseline-veh-{seed}",
                           meta={"kind": "baseline"})
        done = {t.key: t.result() for t in engine.as_completed()}
        eco, base = done[te.key], done[tb.key]
    meta = dict(vehicle_id="veh", batch=0, sumo_seed=int(seed), release_s=float(release_s), lane=int(lane))
    rec = vehicle_record(meta, eco[0]["veh"], base[0]["veh"], None, settings.scoring, settings.scenario)
    info = dict(rec["row"], crossings=rec["crossings"], overrides=rec["overrides"], plans=rec["plans"],
                predictions=rec["predictions"])
    return rec["traces"]["baseline"], rec["traces"]["eco"], info


# --------------------------------------------------------------------------------------------
# The fleet: every study's vehicles as tasks on one engine
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Study:
    """One corridor study of a run: its configuration, its settings and where its files go.

    Attributes
    ----------
    name : str
        Its folder inside the run directory (``""``: the run directory itself), e.g.
        ``"ideal_500m"`` or ``"scenarios/comm_range_m-200_seed-0"``.
    cfg : CorridorConfig
    settings : CorridorSettings
    """

    name: str
    cfg: CorridorConfig
    settings: CorridorSettings

    def folder(self, root: Path) -> Path:
        """The study's folder under the run directory ``root``."""
        return Path(root) / self.name if self.name else Path(root)

    def unit(self, vid: str) -> str:
        """The unit name of vehicle ``vid`` (its record ``<unit>.json``)."""
        return f"{self.name}/vehicles/{vid}" if self.name else f"vehicles/{vid}"


@dataclass
class FleetResult:
    """What :func:`run_studies` did.

    Attributes
    ----------
    records : dict
        ``{study name: {vehicle_id: record}}`` — the saved records as read back (a failed vehicle's
        record has ``failed: true`` and its ``attempts``).
    reused : int
        Vehicles loaded from saved units.
    runs : dict
        SUMO runs simulated by kind (``baseline``, ``eco``), attempts that failed included.
    failed_runs : int
        SUMO runs that gridlocked or overran (retried with other seeds where attempts remain).
    run_stats : list of dict
        ``{kind, sim_time_s, wall_s, plans, plan_solve_s, control_s}`` of every finished run.
    plan_solve_s : float
        IPOPT time of the scored vehicles' plans [s].
    costs : pandas.DataFrame
        :meth:`~hevptm.studies.engine.Engine.costs` of the engine (empty when nothing ran).
    engine : str
        The engine's description (``""`` when nothing ran).
    """

    records: dict
    reused: int = 0
    runs: dict = field(default_factory=lambda: {"baseline": 0, "eco": 0})
    failed_runs: int = 0
    run_stats: list = field(default_factory=list)
    plan_solve_s: float = 0.0
    costs: pd.DataFrame | None = None
    engine: str = ""
    workers: int = 0


class _Vehicle:
    """Book-keeping of one vehicle to compute (in the process that holds the run directory)."""

    def __init__(self, study: Study, meta: dict, releases: tuple, unit: str, key: str):
        self.study, self.meta, self.releases, self.unit, self.key = study, meta, releases, unit, key
        self.vid = meta["vehicle_id"]
        self.attempt = 0
        self.errors: list[dict] = []
        self.eco = self.base = None
        self.seed = None


def _fp(*parts) -> str:
    return rundir.fingerprint(*parts)[:20]


def _baseline_inputs(cfg: CorridorConfig, settings: CorridorSettings) -> tuple:
    """What a baseline run depends on besides its seed and releases (not the controller's settings)."""
    return (cfg.direction, cfg.demand_scale, cfg.trip_budget_s, cfg.twin_driver, settings.twin_drivers,
            settings.files)


def _eco_inputs(cfg: CorridorConfig, settings: CorridorSettings) -> tuple:
    """What an eco run depends on besides its seed, releases and eco vehicles."""
    return (_baseline_inputs(cfg, settings), cfg.comm_range_m, cfg.controller, settings.ecodrive, settings.queue,
            settings.limits, settings.scenario.plant)


def _vehicle_inputs(study: Study, releases: tuple) -> tuple:
    """Everything a vehicle's record depends on (its unit key, with the data and code versions)."""
    cfg = {k: v for k, v in asdict(study.cfg).items() if k != "n_vehicles"}
    return ("corridor vehicle", cfg, [list(r) for r in releases], study.settings)


def _read_record(path: Path):
    """A saved vehicle record, or None (with a message naming the file) if it cannot be read."""
    try:
        rec = io.read_json(path, "saved vehicle")
    except FileNotFoundError:
        return None
    except io.ResultFileError as exc:
        progress.say(f"  corridor: {exc.args[0].split(';')[0]}; the vehicle is simulated again")
        return None
    if not isinstance(rec, dict) or not ("row" in rec or rec.get("failed")):
        progress.say(f"  corridor: saved vehicle {path} is not a vehicle record; the vehicle is simulated again")
        return None
    return rec


class _Fleet:
    """The dynamic task loop of :func:`run_studies` (see there)."""

    def __init__(self, rd: rundir.RunDir, studies: list[Study], make_engine, retry_failed: bool, quiet: bool):
        self.rd, self.studies, self.make_engine = rd, studies, make_engine
        self.retry_failed, self.quiet = retry_failed, quiet
        self.result = FleetResult(records={st.name: {} for st in studies})
        self._waiters: dict[int, list[_Vehicle]] = {}
        self._refs: dict[int, list] = {}
        self._status: dict[int, BaseException | None] = {}
        self._shared: dict[int, object] = {}
        self._scenarios: dict[tuple, Scenario] = {}
        self._fps: dict[tuple, str] = {}
        self.eng: engines.Engine | None = None
        self.pb = None
        self.n_todo = 0

    # -- planning ------------------------------------------------------------------------------
    def _todo(self) -> list[_Vehicle]:
        todo = []
        for st in self.studies:
            sched = release_schedule(st.cfg)
            for _, rows in sched.groupby("batch", sort=True):
                rel = tuple((str(r.vehicle_id), float(r.release_s), int(r.lane)) for r in rows.itertuples())
                for meta in rows.to_dict("records"):
                    unit = st.unit(meta["vehicle_id"])
                    v = _Vehicle(st, meta, rel, unit, self.rd.unit_key(unit, *_vehicle_inputs(st, rel)))
                    rec = self._load(v)
                    if rec is not None:
                        self.result.records[st.name][v.vid] = rec
                        self.result.reused += 1
                    else:
                        todo.append(v)
        return todo

    def _load(self, v: _Vehicle):
        if not self.rd.unit_done(v.unit, v.key):
            return None
        folder = v.study.folder(self.rd.path)
        rec = _read_record(folder / "vehicles" / f"{v.vid}.json")
        if rec is None:
            return None
        if rec.get("failed"):
            if not self.retry_failed:
                progress.say(f"  corridor: {v.unit} failed every attempt in an earlier run (recorded in its "
                             "vehicles/ file); it is reported as failed again, --retry-failed simulates it again",
                             quiet=self.quiet)
            return None if self.retry_failed else rec
        if not all((folder / "traces" / f"{v.vid}_{m}.csv").is_file() for m in ("eco", "baseline")):
            progress.say(f"  corridor: the traces of {v.unit} are missing; the vehicle is simulated again")
            return None
        return rec

    # -- submitting ------------------------------------------------------------------------------
    def _share(self, settings: CorridorSettings):
        h = self._shared.get(id(settings))
        if h is None:
            h = self._shared[id(settings)] = self.eng.share(settings)
        return h

    def _key(self, what: str, st: Study) -> str:
        k = (what, id(st.cfg), id(st.settings))
        if k not in self._fps:
            inputs = _baseline_inputs(st.cfg, st.settings) if what == "baseline" else _eco_inputs(st.cfg, st.settings)
            self._fps[k] = _fp(what, inputs)
        return self._fps[k]

    def _run_task(self, kind: str, key: str, fn, args, v: _Vehicle):
        task = self.eng.submit(fn, *args, key=key, meta={"kind": kind})
        if id(task) not in self._refs:
            self._refs[id(task)] = [task, 0]
            self.pb.total += 1
            self.pb.refresh()
        self._refs[id(task)][1] += 1
        self._waiters.setdefault(id(task), []).append(v)
        return task

    def _need(self, v: _Vehicle) -> None:
        st, cfg = v.study, v.study.cfg
        v.seed = cfg.sumo_seed(v.meta["batch"], v.attempt)
        sh = self._share(st.settings)
        rel = v.releases
        v.base = self._run_task("baseline", f"baseline-{_fp(self._key('baseline', st), v.seed, rel)}", baseline_run,
                                (v.seed, rel, cfg, sh), v)
        if cfg.design == "isolated":
            v.eco = self._run_task("eco", f"eco-{_fp(self._key('eco', st), v.seed, rel, v.vid)}", eco_run,
                                   (v.seed, rel, (v.vid,), cfg, sh), v)
        else:
            v.eco = self._run_task("eco", f"ecobatch-{_fp(self._key('eco', st), v.seed, rel)}", eco_run,
                                   (v.seed, rel, tuple(r[0] for r in rel), cfg, sh), v)

    def _unref(self, task) -> None:
        ref = self._refs.get(id(task))
        if ref is None:
            return
        ref[1] -= 1
        if ref[1] <= 0:
            del self._refs[id(task)]
            self._status.pop(id(task), None)
            self.eng.release(task)

    def _scenario(self, st: Study) -> Scenario:
        k = (id(st.settings), st.cfg.battery)
        if k not in self._scenarios:
            self._scenarios[k] = st.settings.scenario.updated(battery=st.cfg.battery)
        return self._scenarios[k]

    # -- consuming -------------------------------------------------------------------------------
    def _finished(self, task) -> None:
        kind = task.meta["kind"]
        if kind == "score":
            v = task.meta["vehicle"]
            self._save(v, task.result())  # an unexpected failure of scoring stops the run
            self._unref(v.eco)
            self._unref(v.base)
            return
        exc = task.exception()
        if exc is not None and not isinstance(exc, RUN_ERRORS):
            raise exc
        if exc is None and isinstance(task.result(), RunFailed):
            exc = task.result()
        self._status[id(task)] = exc
        self.result.runs[kind] += 1
        if exc is None:
            self.result.run_stats.append(dict(kind=kind, **task.result()[1]))
        else:
            self.result.failed_runs += 1
        for v in self._waiters.pop(id(task), []):
            self._check(v)

    def _check(self, v: _Vehicle) -> None:
        if id(v.eco) not in self._status or id(v.base) not in self._status:
            return
        errors = [(name, self._status[id(t)]) for name, t in (("eco", v.eco), ("baseline", v.base))
                  if self._status[id(t)] is not None]
        if not errors:
            meta = dict(v.meta, sumo_seed=v.seed, attempt=v.attempt)
            self.eng.submit(score_vehicle, meta, v.eco, v.base, v.study.settings.scoring, self._scenario(v.study),
                            key=f"score-{_fp(v.unit, v.key)}-{v.attempt}", meta={"kind": "score", "vehicle": v},
                            priority=1)
            self.pb.total += 1
            self.pb.refresh()
            return
        text = "; ".join(f"{name} run: {e.error if isinstance(e, RunFailed) else type(e).__name__}: {e}"
                         for name, e in errors)
        v.errors.append(dict(sumo_seed=v.seed, attempt=v.attempt, error=text))
        self._unref(v.eco)
        self._unref(v.base)
        more = v.attempt + 1 < v.study.cfg.max_attempts
        progress.say(f"  corridor: {v.unit} (SUMO seed {v.seed}): {text}"
                     + (f"; trying SUMO seed {v.study.cfg.sumo_seed(v.meta['batch'], v.attempt + 1)}" if more else
                        f"; FAILED after {v.study.cfg.max_attempts} attempt(s)"), quiet=self.quiet)
        if more:
            v.attempt += 1
            self._need(v)
        else:
            self._save_failed(v)

    def _save(self, v: _Vehicle, rec: dict) -> None:
        folder = v.study.folder(self.rd.path)
        files = [io.atomic_write_text(folder / "traces" / f"{v.vid}_{mode}.csv", rec["trace_csv"][mode])
                 for mode in ("baseline", "eco")]
        self.result.plan_solve_s += rec.get("plan_solve_s", 0.0)
        saved = {k: rec[k] for k in ("row", "crossings", "overrides", "plans", "predictions")}
        path = io.write_json(folder / "vehicles" / f"{v.vid}.json", saved)
        self.rd.finish_unit(v.unit, v.key, [*files, path])
        self.result.records[v.study.name][v.vid] = io.read_json(path)  # the same as a resumed run reads
        self.n_done += 1
        progress.say(f"  corridor: {v.unit} (SUMO seed {v.seed}): saving {rec['row']['saving_pct']:+.1f} %; "
                     f"{self.n_done}/{self.n_todo} computed", quiet=self.quiet)

    def _save_failed(self, v: _Vehicle) -> None:
        folder = v.study.folder(self.rd.path)
        path = io.write_json(folder / "vehicles" / f"{v.vid}.json",
                             dict(vehicle_id=v.vid, failed=True, attempts=v.errors))
        self.rd.finish_unit(v.unit, v.key, [path])
        self.result.records[v.study.name][v.vid] = io.read_json(path)
        self.n_done += 1

    def run(self) -> FleetResult:
        todo = self._todo()
        self.n_todo, self.n_done = len(todo), 0
        n_all = sum(len(r) for r in self.result.records.values()) + len(todo)
        progress.say(f"corridor: {n_all} vehicle(s) in {len(self.studies)} study(ies); {self.result.reused} "
                     f"already done in {self.rd.path}", quiet=self.quiet)
        if not todo:
            return self.result
        for v in todo:
            self.rd.start_unit(v.unit)
        with self.make_engine() as eng, progress.bar(total=0, desc="corridor tasks", quiet=self.quiet) as pb:
            self.eng, self.pb = eng, pb
            progress.say(f"corridor: {len(todo)} vehicle(s) to simulate on {eng.description}", quiet=self.quiet)
            for v in todo:
                self._need(v)
            for task in eng.as_completed():
                self._finished(task)
                pb.update()
            self.result.costs = eng.costs()
            self.result.engine, self.result.workers = eng.description, eng.n_workers
        return self.result


def run_studies(rd: rundir.RunDir, studies: list[Study], engine=None, *, retry_failed: bool = False,
                quiet: bool = False) -> FleetResult:
    """Compute (or reuse) every vehicle of ``studies`` as tasks on one engine; save each as it is scored.

    For each vehicle not saved with its present key: its batch's baseline run and its eco run
    (isolated design: the batch with only this vehicle under the controller; batched: the
    batch's eco run) are submitted as tasks — identical runs wanted by several vehicles or
    studies (the baseline run of a batch, the batched eco run) run once — and when both have
    finished, its scoring.  A failed run (gridlock, time budget) moves the vehicles it concerns
    to the next SUMO seed; a vehicle out of attempts is saved as failed.  Only this process
    writes the run directory: the records and traces come back from the tasks.

    Parameters
    ----------
    rd : RunDir
        The open run directory (this process holds its lock).
    studies : list of Study
        Distinct ``name``\\ s.
    engine : Engine or callable, optional
        An open :class:`~hevptm.studies.engine.Engine`, or a callable returning a context
        manager that yields one (opened only if something is to be computed); default serial.
    retry_failed : bool
        Compute again the vehicles saved as failed.
    quiet : bool
        No progress bar and no progress lines.
    """
    if len({st.name for st in studies}) != len(studies):
        raise ValueError("studies must have distinct names")
    if engine is None:
        make = engines.Engine
    elif isinstance(engine, engines.Engine):
        def make():
            return contextlib.nullcontext(engine)
    else:
        make = engine
    return _Fleet(rd, studies, make, retry_failed, quiet).run()


# --------------------------------------------------------------------------------------------
# A study's tables, summary, report and figures
# --------------------------------------------------------------------------------------------


def _ok(recs: dict) -> dict:
    return {v: r for v, r in sorted(recs.items()) if not r.get("failed")}


def vehicle_table(recs: dict) -> pd.DataFrame:
    """``vehicles.csv`` of a study's records (finished vehicles, in id order)."""
    ok = _ok(recs)
    return pd.DataFrame([r["row"] for r in ok.values()], columns=VEHICLE_COLUMNS)


def _write_tables(out: Path, recs: dict[str, dict]) -> tuple[pd.DataFrame, list[Path]]:
    ok = _ok(recs)
    veh = vehicle_table(recs)
    files = [io.write_csv(out / "vehicles.csv", veh)]
    for name, key, cols in (("crossings.csv", "crossings", CROSSING_COLUMNS),
                            ("overrides.csv", "overrides", OVERRIDE_COLUMNS),
                            ("plans.csv", "plans", SAVED_PLAN_COLUMNS),
                            ("queue_predictions.csv", "predictions", PREDICTION_RECORD_COLUMNS)):
        rows = [r for v in ok.values() for r in v[key]]
        files.append(io.write_csv(out / name, pd.DataFrame(rows, columns=cols)))
    return veh, files


def saving_summary(savings, groups=None) -> dict:
    """Mean saving and its 95 % bootstrap interval (over vehicles, and seeds when ``groups`` are
    given: :func:`~hevptm.studies.uncertainty.bootstrap_mean_ci`), and the vehicles worse."""
    s = np.asarray(savings, dtype=float)
    mean, lo, hi = bootstrap_mean_ci(s, groups)
    return {"mean_saving_pct": mean, "mean_saving_ci95_lo_pct": lo, "mean_saving_ci95_hi_pct": hi,
            "n_negative": int((s < 0).sum())}


def _summary(cfg: CorridorConfig, veh: pd.DataFrame, recs: dict) -> dict:
    ok = _ok(recs)
    crossings = pd.DataFrame([r for v in ok.values() for r in v["crossings"]], columns=CROSSING_COLUMNS)
    preds = pd.DataFrame([r for v in ok.values() for r in v["predictions"]], columns=PREDICTION_RECORD_COLUMNS)
    eco_x, base_x = crossings[crossings["run"] == "eco"], crossings[crossings["run"] == "baseline"]
    s = veh["saving_pct"]
    q = queue_error_summary(preds) if len(preds) else {}
    profiles = eco_x["profile_type"].replace("", "none").fillna("none").value_counts().to_dict()
    controls = eco_x["control"].replace("", "none").fillna("none").value_counts().to_dict()
    failed = {v: r["attempts"] for v, r in sorted(recs.items()) if r.get("failed")}
    return {
        "design": cfg.design,
        "controller": cfg.controller,
        "battery": cfg.battery,
        "vehicles": int(len(veh)),
        **saving_summary(s),
        "max_saving_pct": float(s.max()),
        "min_saving_pct": float(s.min()),
        "median_saving_pct": float(s.median()),
        "max_abs_saving_pct": float(s.abs().max()),
        "mean_fuel_saving_pct": float(veh["fuel_saving_pct"].mean()),
        "mean_travel_time_change_pct": float(veh["travel_time_change_pct"].mean()),
        "mean_stops_baseline": float(veh["baseline_stops"].mean()),
        "mean_stops_eco": float(veh["eco_stops"].mean()),
        "vehicles_fewer_stops": int((veh["eco_stops"] < veh["baseline_stops"]).sum()),
        "vehicles_more_stops": int((veh["eco_stops"] > veh["baseline_stops"]).sum()),
        "vehicles_retried": int((veh["attempt"] > 0).sum()),
        "eco_crossings": int(len(eco_x)),
        "eco_red_crossings": int((eco_x["signal_state"] == "r").sum()),
        "eco_yellow_crossings": int((eco_x["signal_state"] == "y").sum()),
        "baseline_red_crossings": int((base_x["signal_state"] == "r").sum()),
        "baseline_yellow_crossings": int((base_x["signal_state"] == "y").sum()),
        "eco_profiles_at_crossings": {str(k): int(v) for k, v in profiles.items()},
        "eco_control_at_crossings": {str(k): int(v) for k, v in controls.items()},
        "mean_overrides_per_vehicle": float(veh["overrides"].mean()),
        "mean_override_s_per_vehicle": float(veh["override_s"].mean()),
        "queue_predictions": int(q.get("n_predictions", 0)),
        "queue_predictions_resolved": int(q.get("n_resolved", 0)),
        "queue_t3_mae_s": q.get("t3_mae_s", math.nan),
        "queue_t3_p95_s": q.get("t3_p95_s", math.nan),
        "queue_cross_mae_s": q.get("cross_mae_s", math.nan),
        "queue_cross_p95_s": q.get("cross_p95_s", math.nan),
        "queue_front_match_rate": q.get("front_match_rate", math.nan),
        "failed_vehicles": failed,
        "paper": PAPER,
        "config": asdict(cfg),
    }


def _interval(s: dict) -> str:
    lo, hi = s["mean_saving_ci95_lo_pct"], s["mean_saving_ci95_hi_pct"]
    return "n/a" if lo is None or hi is None or not (math.isfinite(lo) and math.isfinite(hi)) else f"[{lo:.1f}, {hi:.1f}]"


def _report(summary: dict, veh: pd.DataFrame) -> str:
    p = summary["paper"]
    cmp = pd.DataFrame([
        dict(figure="mean saving [%]", this_study=summary["mean_saving_pct"], paper=p["mean_saving_pct"]),
        dict(figure="median saving [%]", this_study=summary["median_saving_pct"], paper=math.nan),
        dict(figure="max saving [%]", this_study=summary["max_saving_pct"], paper=p["max_saving_pct"]),
        dict(figure="vehicles worse", this_study=summary["n_negative"], paper=p["n_negative"]),
        dict(figure="vehicles", this_study=summary["vehicles"], paper=p["vehicles"]),
    ])
    cols = ["vehicle_id", "release_s", "lane", "baseline_energy_mj", "eco_energy_mj", "saving_pct",
            "baseline_travel_time_s", "eco_travel_time_s", "baseline_stops", "eco_stops", "overrides", "profiles"]
    failed = summary["failed_vehicles"]
    note = (f"\n**Failed vehicles** (not in the figures): "
            + "; ".join(f"{v}: {a[-1]['error']}" for v, a in failed.items()) + "\n" if failed else "")
    design = ("isolated (each vehicle's eco run differs from its baseline run only in its own controller)"
              if summary["design"] == "isolated" else
              "batched (one eco run per batch: the eco vehicles change the traffic for each other)")
    return ("# Corridor study (Stage I)\n\n"
            f"Design: {design}; controller: {summary['controller']}; battery: {summary['battery']}.\n\n"
            + io.markdown_table(cmp) +
            f"\nMean saving {summary['mean_saving_pct']:.1f} %, 95 % interval {_interval(summary)} % "
            f"(bootstrap over the vehicles); stops per vehicle: twin {summary['mean_stops_baseline']:.2f}, "
            f"eco {summary['mean_stops_eco']:.2f}; eco crossings on red: {summary['eco_red_crossings']} of "
            f"{summary['eco_crossings']}; mean travel-time change {summary['mean_travel_time_change_pct']:+.1f} %.\n"
            + note + "\n" + io.markdown_table(veh[cols]))


def _write_study(rd: rundir.RunDir, st: Study, recs: dict, no_plot: bool, scenario: Scenario) -> tuple[dict, list]:
    """Tables, summary, report and figures of one study from its records; returns the summary and
    the files written."""
    out = st.folder(rd.path)
    ok = _ok(recs)
    files = [out / "vehicles" / f"{v}.json" for v in sorted(recs)]
    files += [out / "traces" / f"{v}_{m}.csv" for v in ok for m in ("eco", "baseline")]
    if not ok:
        first = next(iter(recs.values()))["attempts"][-1]["error"] if recs else "no vehicle ran"
        raise CorridorRunFailed(
            f"corridor: no vehicle finished{' in ' + st.name if st.name else ''}: every attempt failed (e.g. "
            f"{first}); lower --demand-scale or change --seed; the failures are recorded in "
            f"{out / 'vehicles'} (--retry-failed tries them again)")
    veh, tables = _write_tables(out, recs)
    files += tables
    summary = _summary(st.cfg, veh, recs)
    if not no_plot:
        files.append(plot_savings(veh, out / "fig6_savings.png"))
        ex = veh.iloc[int((veh["saving_pct"] - summary["mean_saving_pct"]).abs().argmin())]
        vid = ex["vehicle_id"]
        ts = {m: _baseline_run(pd.read_csv(out / "traces" / f"{vid}_{m}.csv"), scenario).timeseries
              for m in ("baseline", "eco")}
        files.append(plot_example(ts["baseline"], ts["eco"], out / "fig7_example.png",
                                  title=f"{vid} (saving {ex['saving_pct']:.1f} %, closest to the mean): "
                                        "twin vs eco-driving"))
        summary["example_vehicle"] = vid
    files.append(io.write_json(out / "summary.json", summary))
    files.append(io.atomic_write_text(out / "report.md", _report(summary, veh)))
    return summary, files


def fleet_timings(fleet: FleetResult, wall_s: float) -> dict:
    """``timings.json`` of a fleet run: wall time, engine, task costs by kind, SUMO run statistics."""
    costs = fleet.costs if fleet.costs is not None else pd.DataFrame(columns=["kind", "wall_s", "ok"])
    by_kind = {}
    for kind, g in costs.groupby("kind"):
        w = g["wall_s"].dropna()
        by_kind[str(kind)] = dict(tasks=int(len(g)), failed=int((~g["ok"].astype(bool)).sum()),
                                  total_wall_s=float(w.sum()), mean_wall_s=float(w.mean()) if len(w) else None)
    runs = pd.DataFrame(fleet.run_stats)
    return dict(wall_s=wall_s, engine=fleet.engine or "nothing to compute", workers=fleet.workers,
                vehicles_reused=fleet.reused, sumo_runs=fleet.runs, failed_sumo_runs=fleet.failed_runs,
                tasks=by_kind, task_wall_s=float(costs["wall_s"].dropna().sum()) if len(costs) else 0.0,
                simulated_s=float(runs["sim_time_s"].sum()) if len(runs) else 0.0,
                plan_solve_s=fleet.plan_solve_s)


# --------------------------------------------------------------------------------------------
# Study
# --------------------------------------------------------------------------------------------


def add_corridor_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add the ``hevptm corridor`` options (``--out`` is added by the CLI)."""
    d = CorridorConfig.defaults()
    parser.add_argument("--vehicles", type=integer, default=d.n_vehicles,
                        help=f"study vehicles, 1-200 (default {d.n_vehicles})")
    parser.add_argument("--seed", type=integer, default=d.seed, help=f"study seed, 0-1e6 (default {d.seed})")
    parser.add_argument("--design", choices=DESIGNS, default=d.design,
                        help=f"isolated: each vehicle's eco run differs from its baseline run only in its own "
                             f"controller; batched: one eco run per batch (cheaper, the eco vehicles interact) "
                             f"(default {d.design})")
    parser.add_argument("--controller", choices=CONTROLLERS, default=d.controller,
                        help=f"ecodrive: the eco-driving controller; sumo: the null controller (SUMO's own driver, "
                             f"every isolated saving is 0) (default {d.controller})")
    parser.add_argument("--batch-size", type=integer, default=d.batch_size,
                        help=f"vehicles per batch (one SUMO seed and one baseline run) (default {d.batch_size})")
    parser.add_argument("--spacing", type=float, default=d.spacing_s,
                        help=f"release spacing within a batch [s] (default {d.spacing_s:g})")
    parser.add_argument("--jitter", type=float, default=d.jitter_s,
                        help=f"random release offset [s] (default {d.jitter_s:g})")
    parser.add_argument("--warmup", type=float, default=d.warmup_s,
                        help=f"background warm-up [s] (default {d.warmup_s:g})")
    parser.add_argument("--comm-range", type=float, nargs="+", default=[d.comm_range_m], metavar="M",
                        help=f"communication (planning) range [m] (default {d.comm_range_m:g}); several values "
                             "run one study each and compare them")
    parser.add_argument("--demand-scale", type=float, default=d.demand_scale,
                        help=f"background demand multiplier (default {d.demand_scale:g})")
    parser.add_argument("--direction", choices=("eb", "wb"), default=d.direction,
                        help=f"eco direction (default {d.direction})")
    parser.add_argument("--twin-driver", choices=TWIN_DRIVERS, nargs="+", default=[d.twin_driver],
                        help=f"the twins' SUMO driver: ideal (no imperfection) or human (imperfection and reaction "
                             f"time, data/corridor/study.yaml) (default {d.twin_driver}); both: one study each")
    add_battery_argument(parser)
    parser.add_argument("--retry-failed", action="store_true",
                        help="simulate again the vehicles that failed (gridlock) in an earlier run in --out")
    parser.add_argument("--no-plot", action="store_true", help="skip the figures")
    engines.add_engine_arguments(parser)
    return parser


_KEYMAP = dict(vehicles="n_vehicles", batch_size="batch_size", spacing="spacing_s", jitter="jitter_s",
               warmup="warmup_s", comm_range="comm_range_m", demand_scale="demand_scale", seed="seed",
               direction="direction", twin_driver="twin_driver", design="design", controller="controller",
               battery="battery")
#: Keys of ``args`` that are not study settings.
_RUN_KEYS = {"no_plot", "retry_failed", "out", "func", "command", "workers", "scheduler", "quiet"}


def _as_list(v) -> list:
    return list(v) if isinstance(v, (list, tuple)) else [v]


def _configs(args) -> tuple[list[CorridorConfig], dict]:
    """The study configurations of ``args`` (one per range and twin driver) and the run options
    (``no_plot``, ``retry_failed``, ``quiet``)."""
    a = vars(args) if isinstance(args, argparse.Namespace) else dict(args)
    names = {f.name for f in fields(CorridorConfig)}
    unknown = set(a) - set(_KEYMAP) - names - _RUN_KEYS
    kw = {_KEYMAP[k]: v for k, v in a.items() if k in _KEYMAP and v is not None}
    kw.update({k: v for k, v in a.items() if k in names and v is not None})
    if unknown and not isinstance(args, argparse.Namespace):
        raise ParameterError(f"unknown corridor setting(s) {sorted(unknown)}")
    ranges = _as_list(kw.pop("comm_range_m", [None]))
    drivers = _as_list(kw.pop("twin_driver", [None]))
    if len(set(ranges)) != len(ranges) or len(set(drivers)) != len(drivers):
        raise ParameterError("comm_range_m and twin_driver must not repeat a value")
    cfgs = []
    for drv in drivers:
        for r in ranges:
            extra = {k: v for k, v in (("comm_range_m", r), ("twin_driver", drv)) if v is not None}
            cfgs.append(CorridorConfig.defaults(**kw, **extra))
    opts = dict(no_plot=bool(a.get("no_plot", False)), retry_failed=bool(a.get("retry_failed", False)),
                quiet=bool(a.get("quiet", False)))
    return cfgs, opts


def engine_factory(args, default_workers: int | None = 1):
    """A callable that opens the engine of ``args`` (``workers``/``scheduler``) when called.

    In the command line ``--workers`` defaults to all cores; a dict without ``workers`` (the
    Python API) runs serially unless ``default_workers`` says otherwise.
    """
    a = vars(args) if isinstance(args, argparse.Namespace) else dict(args or {})
    workers = a["workers"] if "workers" in a else default_workers
    if workers is not None:
        engines.check_workers(workers)  # refused before anything is computed
    return lambda: engines.open_engine(workers, a.get("scheduler"))


def run_corridor(args, out_dir, engine: engines.Engine | None = None) -> dict:
    """Run (or resume) the corridor study; returns the summary written to ``summary.json``.

    Parameters
    ----------
    args : argparse.Namespace or dict
        From :func:`add_corridor_arguments` (``vehicles, seed, design, controller, batch_size,
        spacing, jitter, warmup, comm_range, demand_scale, direction, twin_driver, battery,
        retry_failed, no_plot, workers, scheduler, quiet``) or a dict of those keys (or of
        :class:`CorridorConfig` field names).  ``comm_range`` and ``twin_driver`` may be lists:
        one study per combination, compared in ``ranges.md``.  Without ``workers`` the tasks
        run in this process (the command line's default is all cores).
    out_dir : path
        Output folder (a run directory; see the module docstring).
    engine : Engine, optional
        An open engine to use instead of the one ``args`` describe.

    Returns
    -------
    dict
        One study: ``summary.json``'s content plus ``runs_simulated``, ``vehicles_resumed``
        and ``wall_s`` of this call.  Several: ``{"studies": [summary, ...], "table": [row, ...],
        "wall_s": ...}``.

    Raises
    ------
    ParameterError
        Out-of-range arguments (names the field and range) or a communication range shorter than
        the stopping distance.
    CorridorRunFailed
        A study has no finished vehicle (every attempt failed).
    """
    t_wall = time.perf_counter()
    cfgs, opts = _configs(args)
    make = (lambda: contextlib.nullcontext(engine)) if engine is not None else engine_factory(args)
    settings = load_settings(direction=cfgs[0].direction)
    for cfg in cfgs:
        check_inputs(cfg, settings)
    out = Path(out_dir)
    multi = len(cfgs) > 1
    studies = [Study(f"{c.twin_driver}_{c.comm_range_m:g}m" if multi else "", c, settings) for c in cfgs]
    config = dict(studies=[asdict(c) for c in cfgs], no_plot=opts["no_plot"])
    with rundir.open_run(out, "corridor", config=config) as rd:
        # the README's promise: a directory of other arguments is refused, not replaced
        rd.check_arguments(config["studies"][0] if not multi else {"studies": config["studies"]},
                           what="corridor study")
        fleet = run_studies(rd, studies, make, retry_failed=opts["retry_failed"], quiet=opts["quiet"])
        summaries, files = [], []
        for st in studies:
            s, f = _write_study(rd, st, fleet.records[st.name], opts["no_plot"], settings.scenario.updated(battery=st.cfg.battery))
            summaries.append(s)
            files += f
            _say_summary(s, st.name, opts["quiet"])
        wall = time.perf_counter() - t_wall
        if multi:
            table = pd.DataFrame([_range_row(s) for s in summaries])
            files.append(io.write_csv(out / "ranges.csv", table))
            files.append(io.atomic_write_text(out / "ranges.md", _ranges_markdown(table)))
            if not opts["no_plot"]:
                files.append(plot_ranges(table, out / "fig_ranges.png"))
            progress.say(_ranges_markdown(table), quiet=opts["quiet"])
        files.append(io.write_json(out / io.TIMINGS_FILE, fleet_timings(fleet, wall)))
        rd.prune(files, units={st.unit(v) for st in studies for v in fleet.records[st.name]})
    n_runs = sum(fleet.runs.values())
    if multi:
        return dict(studies=summaries, table=table.to_dict("records"), wall_s=wall, runs_simulated=n_runs,
                    vehicles_resumed=fleet.reused)
    return dict(summaries[0], runs_simulated=n_runs, vehicles_resumed=fleet.reused, wall_s=wall)


def _say_summary(s: dict, name: str, quiet: bool) -> None:
    progress.say(f"corridor{' ' + name if name else ''}: {s['vehicles']} vehicles ({s['design']}), saving mean "
                 f"{s['mean_saving_pct']:.1f} % (95 % interval {_interval(s)}), median {s['median_saving_pct']:.1f} %, "
                 f"min {s['min_saving_pct']:.1f} %, {s['n_negative']} worse; stops {s['mean_stops_baseline']:.2f} -> "
                 f"{s['mean_stops_eco']:.2f} ({s['vehicles_more_stops']} vehicle(s) more); eco red crossings "
                 f"{s['eco_red_crossings']}" + (f"; {len(s['failed_vehicles'])} vehicle(s) FAILED"
                                               if s["failed_vehicles"] else ""), quiet=quiet)


def _range_row(s: dict) -> dict:
    c = s["config"]
    return dict(twin_driver=c["twin_driver"], comm_range_m=c["comm_range_m"], vehicles=s["vehicles"],
                mean_saving_pct=s["mean_saving_pct"], mean_saving_ci95_lo_pct=s["mean_saving_ci95_lo_pct"],
                mean_saving_ci95_hi_pct=s["mean_saving_ci95_hi_pct"],
                median_saving_pct=s["median_saving_pct"], min_saving_pct=s["min_saving_pct"],
                n_negative=s["n_negative"], stops_twin=s["mean_stops_baseline"], stops_eco=s["mean_stops_eco"],
                vehicles_more_stops=s["vehicles_more_stops"], eco_red_crossings=s["eco_red_crossings"],
                travel_time_change_pct=s["mean_travel_time_change_pct"], failed_vehicles=len(s["failed_vehicles"]))


def _ranges_markdown(table: pd.DataFrame) -> str:
    t = table.copy()
    t["mean_saving_pct"] = [f"{m:.1f} [{lo:.1f}, {hi:.1f}]" for m, lo, hi in
                            zip(t["mean_saving_pct"], t["mean_saving_ci95_lo_pct"], t["mean_saving_ci95_hi_pct"])]
    t = t.drop(columns=["mean_saving_ci95_lo_pct", "mean_saving_ci95_hi_pct"]).rename(columns={
        "twin_driver": "twins", "comm_range_m": "range [m]", "mean_saving_pct": "mean saving [%] (95 % interval)",
        "median_saving_pct": "median [%]", "min_saving_pct": "min [%]", "n_negative": "worse",
        "stops_twin": "stops twin", "stops_eco": "stops eco", "vehicles_more_stops": "more stops",
        "eco_red_crossings": "red crossings", "travel_time_change_pct": "travel time [%]",
        "failed_vehicles": "failed vehicles"})
    return io.markdown_table(t, floatfmt=".3g")


if __name__ == "__main__":  # pragma: no cover
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_corridor_arguments(p)
    p.add_argument("--out", required=True)
    ns = p.parse_args()
    run_corridor(ns, ns.out)
