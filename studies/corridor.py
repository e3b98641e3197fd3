"""Stage I study: eco-driving vehicles and their twins on the SUMO corridor, scored on the plant.

``hevptm corridor --vehicles N --seed S --out DIR [--comm-range R ...] [--twin-driver {ideal,human} ...]``

Each of the ``N`` eco vehicles is released at a random time and lane into the corridor's
background traffic and has a **twin**: the same release time and lane in a separate run with the
same SUMO seed, driven by SUMO's own driver (no eco-driving).  The eco vehicles are driven by
:class:`hevptm.solvers.ecodrive.EcoDriver` over the whole trip: an Eq. (4) approach plan from
entry into communication range to each stop bar (queue prediction, green window, planner), gentle
Eq. (4) departures after every stop bar and stop, and cruise at the speed limit in between.  Both
trajectories (0.1 s) are resampled to 1 s, written to ``traces/``, read back and scored by the
plant simulator (:func:`hevptm.solvers.simulate.simulate` with the constant set-point A/C at 26 °C
and the rule-based split of the settings' scenario): the score is computed from exactly the saved file.

Layers (each a plain function of its inputs, so it can run as a task):

* :func:`simulate_batch` — one SUMO run carrying a batch of eco vehicles or their twins;
* :func:`vehicle_record` — one vehicle's pair of traces resampled, saved and scored;
* :func:`run_corridor` — configuration, batches, retries, resume, summary, report and figures.

The settings come from ``data/``: the study defaults and the twins' drivers from
``data/corridor/study.yaml``, the controller and driving limits from
``data/corridor/ecodrive.yaml``, the queue model from ``data/corridor/queue_model.yaml``
(:func:`load_settings`).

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
``DIR/<driver>_<range>m/``, and write the comparison ``ranges.csv``, ``ranges.md`` and
``fig_ranges.png`` in ``DIR``.

Batching, retries and resume
----------------------------
libsumo runs one simulation per process, and a corridor run costs the same few seconds whether it
carries one eco vehicle or five, so vehicles are simulated in batches of ``batch_size``: one eco
run carries the batch's eco vehicles, one run with the same SUMO seed its twins.  Within a batch
the release times are ``warmup_s + j * spacing_s + U(0, jitter_s)`` (slot ``j``), at least one
100-s signal cycle apart; lanes are drawn at random.  Batch ``b`` uses SUMO seed
``seed * 1000 + b``.  A batch whose SUMO run gridlocks (or overruns its time budget) is tried
again with seed ``seed * 1000 + b + 200 k`` (attempt ``k``, up to ``max_attempts``); the seed a
vehicle was simulated with is in ``vehicles.csv``.  A batch that fails every attempt is recorded
in ``failed_batches.json`` and in the summary; a re-run says so and skips it unless
``--retry-failed`` is given.  When no vehicle finishes, the run fails with a one-line message.

Resume granularity is the batch: when both runs of a batch have finished, each of its vehicles is
saved (``vehicles/veh_XXX.json`` and its two traces) and the tables are rewritten; a re-run with
the same arguments skips batches whose vehicles are all saved.  A run whose arguments differ from
``config.json`` in ``DIR`` is refused (use a new ``--out``); a corrupted saved file is named.

Outputs in ``DIR``
------------------
``vehicles.csv`` (one row per vehicle), ``crossings.csv`` (one row per vehicle, run and stop bar),
``overrides.csv`` (override episodes), ``plans.csv`` (every plan made), ``queue_predictions.csv``
(the prediction at the entry into range of every approach, with its error:
:func:`hevptm.formulations.queue.prediction_errors`), ``summary.json``, ``report.md``,
``traces/veh_XXX_{eco,baseline}.csv`` (1 s) and the figures ``fig6_savings.png`` (as the
paper's Fig. 6) and ``fig7_example.png`` (speed, SOC, engine speed of an example vehicle, as
Fig. 7).
"""

from __future__ import annotations

import argparse
import json
import math
import time
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from hevptm.formulations.cycles import resample_trace
from hevptm.formulations.params import (
    ParameterError,
    _build,
    _data_path,
    _p,
    _Validated,
    check_range,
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
from hevptm.solvers.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.solvers.corridor_network import (
    CORRIDOR_DIR,
    CorridorFiles,
    TrafficError,
    corridor_files,
    route_speed_limit_mps,
)
from hevptm.solvers.ecodrive import PLAN_COLUMNS, EcoDriveParams, EcoDriver, load_ecodrive_params
from hevptm.solvers.simulate import simulate
from hevptm.solvers.sumo import CorridorSimulation, DriverParams, GridlockError, SimulationTimeLimitError

from .corridor_plots import plot_example, plot_ranges, plot_savings
from .io import atomic_write_text, markdown_table, write_csv, write_json

__all__ = [
    "CorridorConfig",
    "CorridorSettings",
    "CorridorRunFailed",
    "SavedStateError",
    "ScoringParams",
    "VehicleRun",
    "load_settings",
    "check_inputs",
    "add_corridor_arguments",
    "run_corridor",
    "release_schedule",
    "simulate_batch",
    "vehicle_record",
    "one_vehicle_traces",
    "score_trace",
    "count_stops",
    "trace_1s",
    "RUN_COUNTER",
]

#: Paper figures (§V, Fig. 6): mean and max saving of Stage I over 50 vehicles, vehicles worse.
PAPER = {"mean_saving_pct": 13.1, "max_saving_pct": 29.8, "n_negative": 2, "vehicles": 50}
#: Defaults of the study and the twins' drivers (inside the ``hevptm.data`` package).
STUDY_FILE = "corridor/study.yaml"
TWIN_DRIVERS = ("ideal", "human")
#: Seed offset between two attempts of a batch (more than the number of batches).
ATTEMPT_SEED_STRIDE = 200
#: Simulated corridor runs started by this process (mode, sumo_seed); tests use it to check resume.
RUN_COUNTER: list[tuple[str, int]] = []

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


class CorridorRunFailed(TrafficError):
    """No vehicle of the study finished (every batch failed); the message says why and what to do.

    A :class:`~hevptm.solvers.corridor_network.TrafficError`, so a ``ValueError``: the command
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
        Eco vehicles (each with a twin) [-], in [1, 200].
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
        SUMO runs of a batch at most before it counts as failed [-], in [1, 5].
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
        if self.twin_driver not in TWIN_DRIVERS:
            raise ParameterError(f"twin_driver must be one of {', '.join(TWIN_DRIVERS)}, got {self.twin_driver!r}")

    @classmethod
    def defaults(cls, path: str | Path | None = None, **overrides) -> "CorridorConfig":
        """The defaults of ``study.yaml`` (section ``study``), with ``overrides`` applied."""
        f = Path(path) if path else _data_path(STUDY_FILE)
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

    def sumo_seed(self, batch: int, attempt: int = 0) -> int:
        """SUMO seed of batch ``batch`` at attempt ``attempt`` (0 first) [-]."""
        return self.seed * 1000 + int(batch) + ATTEMPT_SEED_STRIDE * int(attempt)


@dataclass(frozen=True)
class ScoringParams(_Validated):
    """Stop detection on the 0.1-s trajectories (``study.yaml``, section ``scoring``).

    A stop starts below ``stop_speed_mps`` and ends above ``go_speed_mps`` (hysteresis) [m/s].
    """

    SECTION = "scoring"
    stop_speed_mps: float = _p(0.0, 5.0, "m/s")
    go_speed_mps: float = _p(0.0, 10.0, "m/s")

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
    f = Path(study_file) if study_file else _data_path(STUDY_FILE)
    doc = read_param_file(f)
    v_lim = route_speed_limit_mps(direction, plain_dir)
    lim = read_limit_defaults()
    return CorridorSettings(
        ecodrive=load_ecodrive_params(),
        queue=load_queue_params(),
        limits=DrivingLimits(v_lim, lim["a_max_mps2"], lim["b_max_mps2"], lim["j_max_mps3"], lim["min_cruise_frac"]),
        scenario=load_scenario(),
        twin_drivers={name: _driver(doc.get(f"twin_{name}"), f"{f}: twin_{name}") for name in TWIN_DRIVERS},
        scoring=_build(ScoringParams, doc.get("scoring"), str(f)),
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
        Plans made (:data:`~hevptm.solvers.ecodrive.PLAN_COLUMNS`) and the prediction at each
        entry into range with its error (:data:`PREDICTION_RECORD_COLUMNS`); eco runs only.
    """

    vehicle_id: str
    mode: str
    trajectory: pd.DataFrame
    crossings: list = field(default_factory=list)
    plans: list = field(default_factory=list)
    predictions: list = field(default_factory=list)


def simulate_batch(sumo_seed: int, releases: list[tuple[str, float, int]], mode: str,
                   cfg: CorridorConfig | None = None, settings: CorridorSettings | None = None,
                   progress: bool = False) -> tuple[dict[str, VehicleRun], dict]:
    """Run one corridor simulation with a batch of eco vehicles (``mode="eco"``) or their twins.

    Parameters
    ----------
    sumo_seed : int
        SUMO seed [-], >= 0.
    releases : list of (vehicle_id, release_s, lane)
        Release times [s] and entry lanes (0, 1).
    mode : {"eco", "baseline"}
        ``"eco"``: vehicles are driven by :class:`~hevptm.solvers.ecodrive.EcoDriver`;
        ``"baseline"``: SUMO drives them (the twins, with ``cfg.twin_driver``'s driver).
    cfg : CorridorConfig, optional
        Direction, communication range, demand scale, trip budget, twin driver.
    settings : CorridorSettings, optional
        Default :func:`load_settings`.

    Returns
    -------
    (runs, stats)
        ``{vehicle_id: VehicleRun}`` and ``{sim_time_s, wall_s, plans, plan_solve_s, control_s}``.

    Raises
    ------
    hevptm.solvers.sumo.GridlockError, SimulationTimeLimitError
        The run jammed, or a vehicle did not finish within ``trip_budget_s`` of the last release.
    """
    if mode not in ("eco", "baseline"):
        raise ValueError(f"mode must be 'eco' or 'baseline', got {mode!r}")
    if not releases:
        raise ValueError("releases must name at least one vehicle")
    cfg = cfg or CorridorConfig.defaults(n_vehicles=max(1, len(releases)))
    settings = settings or load_settings(direction=cfg.direction)
    t_wall = time.perf_counter()
    cap = max(r[1] for r in releases) + cfg.trip_budget_s
    RUN_COUNTER.append((mode, int(sumo_seed)))
    ids = [r[0] for r in releases]
    with CorridorSimulation(seed=int(sumo_seed), max_time_s=cap, demand_scale=cfg.demand_scale,
                            files=settings.files, watch_directions=(cfg.direction,)) as sim:
        twin = settings.twin_drivers[cfg.twin_driver] if mode == "baseline" else None
        for vid, rel, lane in releases:
            sim.release_eco(vid, float(rel), lane=int(lane), direction=cfg.direction, driver=twin)
        driver = (EcoDriver(sim, cfg.comm_range_m, settings.ecodrive, settings.queue, settings.limits, settings.scenario.plant)
                  if mode == "eco" else None)
        first = min(r[1] for r in releases)
        sim.run_until(math.floor(first / sim.step_s) * sim.step_s)
        while not all(sim.has_arrived(v) for v in ids):
            sim.step()
            if driver is not None:
                for vid in sim.eco_ids():
                    driver.update(vid, sim.eco_state(vid))
            if progress and int(sim.time_s * 10) % 3000 == 0:
                print(f"  {mode} seed {sumo_seed}: t = {sim.time_s:.0f} s", flush=True)
        crossings = sim.crossings()
        runs = {}
        for vid in ids:
            info = driver.crossing_info.get(vid, {}) if driver else {}
            rows = []
            for c in crossings[crossings["vehicle_id"] == vid].to_dict("records"):
                extra = info.get(c["tls_id"], {})
                rows.append({**{k: None for k in CROSSING_COLUMNS}, **c, "run": mode,
                             "profile_type": extra.get("profile_type", ""),
                             "window_start_s": extra.get("window_start_s", math.nan),
                             "window_end_s": extra.get("window_end_s", math.nan),
                             "planned_arrival_s": extra.get("planned_arrival_s", math.nan),
                             "control": extra.get("control", "sumo" if driver is None else "")})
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


def _baseline_run(trace: pd.DataFrame, scenario: Scenario):
    return simulate(trace[["t_s", "v_mps"]], ConstantSetpointAC.from_scenario(scenario),
                    RuleBasedSplit.from_scenario(scenario), scenario)


def score_trace(trace: pd.DataFrame, scenario: Scenario) -> dict:
    """Score a 1-s speed trace with the plant simulator (Stage I setting of the paper §V).

    Runs :func:`hevptm.solvers.simulate.simulate` on ``scenario`` with the constant set-point A/C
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
                   scoring: ScoringParams, scenario: Scenario) -> dict:
    """Resample, save, read back and score one vehicle's pair of traces; the per-vehicle record.

    Parameters
    ----------
    meta : dict
        ``vehicle_id``, ``batch``, ``sumo_seed``, ``release_s``, ``lane`` and optionally
        ``attempt``.
    eco, base : VehicleRun
        The eco run and the twin's.
    out_dir : path or None
        Where ``traces/`` go (None: not saved; scored from memory).
    scoring : ScoringParams
    scenario : Scenario
        Of the scoring (:func:`score_trace`).

    Returns
    -------
    dict
        ``row`` (:data:`VEHICLE_COLUMNS`), ``crossings``, ``overrides``, ``plans``,
        ``predictions`` and ``traces`` (``{"eco", "baseline"}`` 1-s frames).
    """
    vid = meta["vehicle_id"]
    traces = {}
    for run in (base, eco):
        tr = trace_1s(run.trajectory)
        if out_dir is not None:
            path = Path(out_dir) / "traces" / f"{vid}_{run.mode}.csv"
            write_csv(path, tr)
            tr = pd.read_csv(path)  # score exactly what is saved
        traces[run.mode] = tr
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
    return dict(row=row, crossings=base.crossings + eco.crossings, overrides=overrides, plans=eco.plans,
                predictions=eco.predictions, traces=traces)


def one_vehicle_traces(seed: int, release_s: float, lane: int, direction: str = "eb",
                       comm_range_m: float | None = None, demand_scale: float | None = None,
                       twin_driver: str | None = None):
    """One eco vehicle and its twin, alone in the background traffic, at 1 s.

    Runs two corridor simulations with SUMO seed ``seed`` (eco, then twin) and resamples both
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
    comm_range_m, demand_scale, twin_driver : optional
        Planning range [m], background demand multiplier [-] and the twin's driver; default the
        study's (``study.yaml``).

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
    eco, _ = simulate_batch(int(seed), rel, "eco", cfg, settings)
    base, _ = simulate_batch(int(seed), rel, "baseline", cfg, settings)
    meta = dict(vehicle_id="veh", batch=0, sumo_seed=int(seed), release_s=float(release_s), lane=int(lane))
    rec = vehicle_record(meta, eco["veh"], base["veh"], None, settings.scoring, settings.scenario)
    info = dict(rec["row"], crossings=rec["crossings"], overrides=rec["overrides"], plans=rec["plans"],
                predictions=rec["predictions"])
    return rec["traces"]["baseline"], rec["traces"]["eco"], info


# --------------------------------------------------------------------------------------------
# Study
# --------------------------------------------------------------------------------------------


def add_corridor_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add the ``hevptm corridor`` options (``--out`` is added by the CLI)."""
    d = CorridorConfig.defaults()
    parser.add_argument("--vehicles", type=int, default=d.n_vehicles,
                        help=f"eco vehicles, 1-200 (default {d.n_vehicles})")
    parser.add_argument("--seed", type=int, default=d.seed, help=f"study seed, 0-1e6 (default {d.seed})")
    parser.add_argument("--batch-size", type=int, default=d.batch_size,
                        help=f"eco vehicles per pair of SUMO runs (default {d.batch_size})")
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
    parser.add_argument("--retry-failed", action="store_true",
                        help="simulate again the batches that failed (gridlock) in an earlier run in --out")
    parser.add_argument("--no-plot", action="store_true", help="skip the figures")
    return parser


_KEYMAP = dict(vehicles="n_vehicles", batch_size="batch_size", spacing="spacing_s", jitter="jitter_s",
               warmup="warmup_s", comm_range="comm_range_m", demand_scale="demand_scale", seed="seed",
               direction="direction", twin_driver="twin_driver")


def _as_list(v) -> list:
    return list(v) if isinstance(v, (list, tuple)) else [v]


def _configs(args) -> tuple[list[CorridorConfig], bool, bool]:
    """The study configurations of ``args`` (one per range and twin driver), ``no_plot``, ``retry_failed``."""
    a = vars(args) if isinstance(args, argparse.Namespace) else dict(args)
    names = {f.name for f in fields(CorridorConfig)}
    unknown = set(a) - set(_KEYMAP) - names - {"no_plot", "retry_failed", "out", "func", "command"}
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
    return cfgs, bool(a.get("no_plot", False)), bool(a.get("retry_failed", False))


def _read_json(path: Path, what: str, fix: str):
    """JSON content of ``path``; :class:`SavedStateError` naming the file if it cannot be read."""
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise SavedStateError(f"{path} ({what}) is corrupted ({type(exc).__name__}: {exc}); {fix}") from None
    except IsADirectoryError:
        raise SavedStateError(f"{path} ({what}) is a directory, expected a file; {fix}") from None


def _load_records(out: Path, ids) -> dict[str, dict]:
    recs = {}
    for vid in ids:
        p = out / "vehicles" / f"{vid}.json"
        if p.exists():
            rec = _read_json(p, "a saved vehicle", "delete it and run again: its batch is simulated again")
            if not isinstance(rec, dict) or "row" not in rec:
                raise SavedStateError(f"{p} (a saved vehicle) is not a vehicle record; delete it and run again: "
                                      "its batch is simulated again")
            recs[vid] = rec
    return recs


def _write_tables(out: Path, recs: dict[str, dict]) -> pd.DataFrame:
    order = sorted(recs)
    veh = pd.DataFrame([recs[v]["row"] for v in order], columns=VEHICLE_COLUMNS)
    write_csv(out / "vehicles.csv", veh)
    for name, key, cols in (("crossings.csv", "crossings", CROSSING_COLUMNS),
                            ("overrides.csv", "overrides", OVERRIDE_COLUMNS),
                            ("plans.csv", "plans", PLAN_COLUMNS),
                            ("queue_predictions.csv", "predictions", PREDICTION_RECORD_COLUMNS)):
        rows = [r for v in order for r in recs[v][key]]
        write_csv(out / name, pd.DataFrame(rows, columns=cols))
    return veh


def _ci95(s: pd.Series) -> float:
    """Half-width of the 95 % confidence interval of the mean (Student t) [same unit as ``s``]."""
    n = len(s)
    if n < 2:
        return math.nan
    return float(stats.t.ppf(0.975, n - 1) * s.std(ddof=1) / math.sqrt(n))


def _summary(cfg: CorridorConfig, veh: pd.DataFrame, recs: dict, failed: dict) -> dict:
    crossings = pd.DataFrame([r for v in recs.values() for r in v["crossings"]], columns=CROSSING_COLUMNS)
    preds = pd.DataFrame([r for v in recs.values() for r in v["predictions"]], columns=PREDICTION_RECORD_COLUMNS)
    eco_x, base_x = crossings[crossings["run"] == "eco"], crossings[crossings["run"] == "baseline"]
    s = veh["saving_pct"]
    q = queue_error_summary(preds) if len(preds) else {}
    profiles = eco_x["profile_type"].replace("", "none").fillna("none").value_counts().to_dict()
    controls = eco_x["control"].replace("", "none").fillna("none").value_counts().to_dict()
    return {
        "vehicles": int(len(veh)),
        "mean_saving_pct": float(s.mean()),
        "mean_saving_ci95_pct": _ci95(s),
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
        "failed_batches": {str(k): v for k, v in failed.items()},
        "paper": PAPER,
        "config": asdict(cfg),
    }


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
    failed = summary["failed_batches"]
    note = (f"\n**Failed batches** (not in the figures): "
            + "; ".join(f"batch {b}: {v['attempts'][-1]['error']}" for b, v in failed.items()) + "\n"
            if failed else "")
    return ("# Corridor study (Stage I)\n\n" + markdown_table(cmp) +
            f"\nMean saving {summary['mean_saving_pct']:.1f} ± {summary['mean_saving_ci95_pct']:.1f} % (95 % CI); "
            f"stops per vehicle: twin {summary['mean_stops_baseline']:.2f}, eco {summary['mean_stops_eco']:.2f}; "
            f"eco crossings on red: {summary['eco_red_crossings']} of {summary['eco_crossings']}; "
            f"mean travel-time change {summary['mean_travel_time_change_pct']:+.1f} %.\n" + note + "\n"
            + markdown_table(veh[cols]))


def run_corridor(args, out_dir) -> dict:
    """Run (or resume) the corridor study; returns the summary written to ``summary.json``.

    Parameters
    ----------
    args : argparse.Namespace or dict
        From :func:`add_corridor_arguments` (``vehicles, seed, batch_size, spacing, jitter,
        warmup, comm_range, demand_scale, direction, twin_driver, retry_failed, no_plot``) or a
        dict of those keys (or of :class:`CorridorConfig` field names).  ``comm_range`` and
        ``twin_driver`` may be lists: one study per combination, compared in ``ranges.md``.
    out_dir : path
        Output folder (see the module docstring).

    Returns
    -------
    dict
        One study: ``summary.json``'s content plus ``batches_simulated``, ``vehicles_resumed``
        and ``wall_s`` of this call.  Several: ``{"studies": [summary, ...], "table": [row, ...],
        "wall_s": ...}``.

    Raises
    ------
    ParameterError
        Out-of-range arguments (names the field and range), a communication range shorter than
        the stopping distance, or ``out_dir`` holds a run with different arguments.
    SavedStateError
        A saved file in ``out_dir`` is corrupted (names it).
    CorridorRunFailed
        No vehicle finished (every batch failed).
    """
    cfgs, no_plot, retry_failed = _configs(args)
    settings = load_settings(direction=cfgs[0].direction)
    for cfg in cfgs:
        check_inputs(cfg, settings)
    out = Path(out_dir)
    if len(cfgs) == 1:
        return _run_study(cfgs[0], out, settings, no_plot, retry_failed)
    t_wall = time.perf_counter()
    summaries, rows = [], []
    for cfg in cfgs:
        sub = out / f"{cfg.twin_driver}_{cfg.comm_range_m:g}m"
        print(f"corridor: range {cfg.comm_range_m:g} m, {cfg.twin_driver} twins -> {sub}", flush=True)
        s = _run_study(cfg, sub, settings, no_plot, retry_failed)
        summaries.append(s)
        rows.append(_range_row(s))
    table = pd.DataFrame(rows)
    write_csv(out / "ranges.csv", table)
    atomic_write_text(out / "ranges.md", _ranges_markdown(table))
    if not no_plot:
        plot_ranges(table, out / "fig_ranges.png")
    print(_ranges_markdown(table), flush=True)
    return dict(studies=summaries, table=table.to_dict("records"), wall_s=time.perf_counter() - t_wall)


def _range_row(s: dict) -> dict:
    c = s["config"]
    return dict(twin_driver=c["twin_driver"], comm_range_m=c["comm_range_m"], vehicles=s["vehicles"],
                mean_saving_pct=s["mean_saving_pct"], mean_saving_ci95_pct=s["mean_saving_ci95_pct"],
                median_saving_pct=s["median_saving_pct"], min_saving_pct=s["min_saving_pct"],
                n_negative=s["n_negative"], stops_twin=s["mean_stops_baseline"], stops_eco=s["mean_stops_eco"],
                vehicles_more_stops=s["vehicles_more_stops"], eco_red_crossings=s["eco_red_crossings"],
                travel_time_change_pct=s["mean_travel_time_change_pct"], failed_batches=len(s["failed_batches"]))


def _ranges_markdown(table: pd.DataFrame) -> str:
    t = table.copy()
    t["mean_saving_pct"] = [f"{m:.1f} ± {c:.1f}" for m, c in zip(t["mean_saving_pct"], t["mean_saving_ci95_pct"])]
    t = t.drop(columns=["mean_saving_ci95_pct"]).rename(columns={
        "twin_driver": "twins", "comm_range_m": "range [m]", "mean_saving_pct": "mean saving [%] (95 % CI)",
        "median_saving_pct": "median [%]", "min_saving_pct": "min [%]", "n_negative": "worse",
        "stops_twin": "stops twin", "stops_eco": "stops eco", "vehicles_more_stops": "more stops",
        "eco_red_crossings": "red crossings", "travel_time_change_pct": "travel time [%]",
        "failed_batches": "failed batches"})
    return markdown_table(t, floatfmt=".3g")


def _run_study(cfg: CorridorConfig, out: Path, settings: CorridorSettings, no_plot: bool, retry_failed: bool) -> dict:
    t_wall = time.perf_counter()
    cfg_path = out / "config.json"
    fresh = "use another --out, or delete the folder to start afresh"
    if cfg_path.exists():
        old = _read_json(cfg_path, "the configuration of an earlier run", fresh)
        new = json.loads(json.dumps(asdict(cfg)))
        if old != new:
            if not isinstance(old, dict):
                raise SavedStateError(f"{cfg_path} (the configuration of an earlier run) is not a configuration; "
                                      f"{fresh}")
            diff = {k: (old.get(k), v) for k, v in new.items() if old.get(k) != v}
            raise ParameterError(f"out_dir {out} holds a corridor run with different arguments {diff} "
                                 "(old, new); use another --out")
    out.mkdir(parents=True, exist_ok=True)
    write_json(cfg_path, asdict(cfg))
    sched = release_schedule(cfg)
    recs = _load_records(out, sched["vehicle_id"])
    failed_path = out / "failed_batches.json"
    failed = _read_json(failed_path, "the batches that failed earlier", "delete it to try them again") \
        if failed_path.exists() else {}
    if not isinstance(failed, dict):
        raise SavedStateError(f"{failed_path} (the batches that failed earlier) is not a record of batches; "
                              "delete it to try them again")
    n_batches = int(sched["batch"].max()) + 1
    resumed, simulated = len(recs), 0
    print(f"corridor: {cfg.n_vehicles} eco vehicles + {cfg.twin_driver} twins in {n_batches} batch(es) of "
          f"<= {cfg.batch_size}, seed {cfg.seed}, range {cfg.comm_range_m:g} m; {resumed} vehicle(s) already done "
          f"in {out}", flush=True)
    for b in range(n_batches):
        rows = sched[sched["batch"] == b]
        if all(v in recs for v in rows["vehicle_id"]):
            continue
        if str(b) in failed:
            if not retry_failed:
                print(f"  batch {b + 1}/{n_batches}: failed in an earlier run "
                      f"({failed[str(b)]['attempts'][-1]['error']}); skipped — --retry-failed tries it again",
                      flush=True)
                continue
            del failed[str(b)]
            write_json(failed_path, failed)
        rel = list(zip(rows["vehicle_id"], rows["release_s"], rows["lane"]))
        t_b = time.perf_counter()
        attempts = []
        for k in range(cfg.max_attempts):
            seed_b = cfg.sumo_seed(b, k)
            try:
                eco, st_e = simulate_batch(seed_b, rel, "eco", cfg, settings)
                base, _ = simulate_batch(seed_b, rel, "baseline", cfg, settings)
                break
            except (GridlockError, SimulationTimeLimitError) as exc:
                attempts.append(dict(sumo_seed=seed_b, error=f"{type(exc).__name__}: {exc}"))
                more = k + 1 < cfg.max_attempts
                print(f"  batch {b + 1}/{n_batches} (SUMO seed {seed_b}): {type(exc).__name__}: {exc}"
                      + (f"; trying SUMO seed {cfg.sumo_seed(b, k + 1)}" if more else ""), flush=True)
        else:
            failed[str(b)] = dict(vehicles=list(rows["vehicle_id"]), attempts=attempts)
            write_json(failed_path, failed)
            print(f"  batch {b + 1}/{n_batches}: FAILED after {cfg.max_attempts} attempt(s); recorded in "
                  f"{failed_path}", flush=True)
            continue
        simulated += 1
        for meta in rows.to_dict("records"):
            vid = meta["vehicle_id"]
            meta = dict(meta, sumo_seed=seed_b, attempt=k)
            rec = vehicle_record(meta, eco[vid], base[vid], out, settings.scoring, settings.scenario)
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
        write_json(out / "summary.json", dict(vehicles=0, failed_batches=failed, config=asdict(cfg)))
        first = next(iter(failed.values()))["attempts"][-1]["error"] if failed else "no batch ran"
        raise CorridorRunFailed(
            f"corridor: no vehicle finished: all {n_batches} batch(es) failed (e.g. {first}); lower --demand-scale "
            f"or change --seed; the failures are recorded in {failed_path} (--retry-failed tries them again)")
    veh = _write_tables(out, recs)
    summary = _summary(cfg, veh, recs, failed)
    if not no_plot:
        plot_savings(veh, out / "fig6_savings.png")
        ex = veh.iloc[int((veh["saving_pct"] - summary["mean_saving_pct"]).abs().argmin())]
        vid = ex["vehicle_id"]
        ts = {m: _baseline_run(pd.read_csv(out / "traces" / f"{vid}_{m}.csv"), settings.scenario).timeseries
              for m in ("baseline", "eco")}
        plot_example(ts["baseline"], ts["eco"], out / "fig7_example.png",
                     title=f"{vid} (saving {ex['saving_pct']:.1f} %, closest to the mean): twin vs eco-driving")
        summary["example_vehicle"] = vid
    write_json(out / "summary.json", summary)
    atomic_write_text(out / "report.md", _report(summary, veh))
    wall = time.perf_counter() - t_wall
    print(f"corridor: {summary['vehicles']} vehicles, saving mean {summary['mean_saving_pct']:.1f} % "
          f"(± {summary['mean_saving_ci95_pct']:.1f}), median {summary['median_saving_pct']:.1f} %, "
          f"min {summary['min_saving_pct']:.1f} %, {summary['n_negative']} worse; stops "
          f"{summary['mean_stops_baseline']:.2f} -> {summary['mean_stops_eco']:.2f} "
          f"({summary['vehicles_more_stops']} vehicle(s) more); eco red crossings {summary['eco_red_crossings']}"
          + (f"; {len(failed)} batch(es) FAILED" if failed else "") + f"; {wall:.0f} s wall", flush=True)
    return dict(summary, batches_simulated=simulated, vehicles_resumed=resumed, wall_s=wall)


if __name__ == "__main__":  # pragma: no cover
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_corridor_arguments(p)
    p.add_argument("--out", required=True)
    ns = p.parse_args()
    run_corridor(ns, ns.out)
