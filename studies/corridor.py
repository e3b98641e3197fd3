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
:func:`hevptm.formulations.queue_errors.prediction_errors`), ``summary.json`` (mean saving with its 95 %
bootstrap interval, :mod:`hevptm.studies.uncertainty`), ``report.md``,
``traces/veh_XXX_{eco,baseline}.csv`` (1 s), the figures ``fig6_savings.png`` (as the paper's
Fig. 6) and ``fig7_example.png`` (speed, SOC, engine speed of an example vehicle, as Fig. 7),
and ``timings.json`` (wall-clock times and task costs: the only file that differs between two
identical runs).

Modules
-------
The study is split by role: :mod:`hevptm.studies.corridor_config` (configuration and settings),
:mod:`hevptm.sim.corridor_run` (one SUMO run of a batch), :mod:`hevptm.studies.corridor_vehicle`
(a vehicle's traces and scoring, the one-vehicle API), :mod:`hevptm.studies.fleet` (the task loop
with retries and resume), :mod:`hevptm.studies.corridor_report` (tables, summary, report, figures)
and this module, its command line; the names of the study's API are importable from here.
"""

from __future__ import annotations

import argparse
import contextlib
import itertools
import json
import time
from dataclasses import asdict, dataclass, fields
from typing import Mapping

import pandas as pd

from hevptm.control.ecodrive import EcoDriveParams
from hevptm.control.information import INFO_LEVELS
from hevptm.formulations.params import ParameterError
from hevptm.sim.corridor_run import (
    CROSSING_COLUMNS,
    PREDICTION_RECORD_COLUMNS,
    RUN_COUNTER,
    VehicleRun,
    baseline_run,
    eco_run,
    simulate_batch,
    simulate_run,
)

from . import engine as engines
from . import io, progress, rundir
from .corridor_config import (
    ATTEMPT_SEED_STRIDE,
    CONTROLLERS,
    DESIGNS,
    STUDY_FILE,
    TWIN_DRIVERS,
    CorridorConfig,
    CorridorRunFailed,
    CorridorSettings,
    SavedStateError,
    ScoringParams,
    check_inputs,
    NETWORK_OPTIONS,
    NetworkOptions,
    load_settings,
    network_of,
    release_schedule,
)
from .corridor_plots import plot_ranges
from .corridor_report import PAPER, SAVED_PLAN_COLUMNS, TABLE_FILES, saving_summary, say_summary, vehicle_table, write_study
from .corridor_vehicle import (
    OVERRIDE_COLUMNS,
    VEHICLE_COLUMNS,
    count_stops,
    one_vehicle_traces,
    score_trace,
    score_vehicle,
    scored_fields,
    trace_1s,
    trace_csv,
    vehicle_record,
)
from .fleet import RUN_ERRORS, FleetResult, Study, fleet_timings, run_studies
from .options import add_battery_argument, add_network_arguments, integer
from .protocol import StudyConfig, Summary, execute

#: The study's API (defined in the modules above, importable from here).
__all__ = [
    "Config", "run", "CorridorConfig", "CorridorSettings", "CorridorRunFailed", "SavedStateError", "ScoringParams", "VehicleRun",
    "Study", "FleetResult", "load_settings", "check_inputs", "add_corridor_arguments", "run_corridor", "run_studies",
    "studies_of",
    "release_schedule", "simulate_run", "simulate_batch", "baseline_run", "eco_run", "score_vehicle",
    "vehicle_record", "one_vehicle_traces", "score_trace", "scored_fields", "count_stops", "trace_1s", "trace_csv",
    "saving_summary", "vehicle_table", "fleet_timings", "RUN_COUNTER", "RUN_ERRORS", "PAPER",
    "STUDY_FILE", "TWIN_DRIVERS", "DESIGNS", "CONTROLLERS", "ATTEMPT_SEED_STRIDE", "VEHICLE_COLUMNS",
    "CROSSING_COLUMNS", "OVERRIDE_COLUMNS", "PREDICTION_RECORD_COLUMNS", "SAVED_PLAN_COLUMNS", "TABLE_FILES",
    "write_study",
]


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
                             f"time, data/corridor/study.yaml) or calibrated (fitted to real urban driving, "
                             f"data/corridor/twin_calibration.yaml) (default {d.twin_driver}); several: one study each")
    parser.add_argument("--info", choices=INFO_LEVELS, nargs="+", default=[d.info],
                        help=f"the controller's information: full (SPaT from the communication range and the queue "
                             f"prediction), spat (SPaT, no queue prediction), none (no V2I: the signal's colour within "
                             f"the sight distance, data/corridor/ecodrive.yaml) (default {d.info}); several: one "
                             f"study each")
    add_network_arguments(parser)
    add_battery_argument(parser)
    parser.add_argument("--retry-failed", action="store_true",
                        help="simulate again the vehicles that failed (gridlock) in an earlier run in --out")
    parser.add_argument("--no-plot", action="store_true", help="skip the figures")
    engines.add_engine_arguments(parser)
    return parser


@dataclass(frozen=True)
class Config(NetworkOptions, StudyConfig):
    """Options of ``hevptm corridor``: the settings of :class:`CorridorConfig` (``None``: the
    default of ``data/corridor/study.yaml``), where ``comm_range_m``, ``twin_driver`` and ``info`` may
    hold several values (one study per combination, :meth:`studies`), the controller's options that
    differ from ``data/corridor/ecodrive.yaml`` (``ecodrive``: sorted ``(option, value)`` pairs of
    :class:`~hevptm.control.ecodrive.EcoDriveParams`, e.g. a sweep's point), and the run's options."""

    COMMAND = "corridor"
    RESUMABLE = True
    RUN_OPTIONS = ("quiet",)
    ARGS = {"vehicles": "n_vehicles", "spacing": "spacing_s", "jitter": "jitter_s", "warmup": "warmup_s",
            "comm_range": "comm_range_m"}
    n_vehicles: int | None = None
    seed: int | None = None
    batch_size: int | None = None
    spacing_s: float | None = None
    jitter_s: float | None = None
    warmup_s: float | None = None
    comm_range_m: tuple | None = None
    demand_scale: float | None = None
    direction: str | None = None
    trip_budget_s: float | None = None
    twin_driver: tuple | None = None
    max_attempts: int | None = None
    design: str | None = None
    controller: str | None = None
    battery: str | None = None
    info: tuple | None = None
    ecodrive: tuple = ()
    retry_failed: bool = False
    no_plot: bool = False
    quiet: bool = False

    #: the settings that may hold several values (one study per combination)
    MULTI_VALUED = ("comm_range_m", "twin_driver", "info")

    def __post_init__(self) -> None:
        for name in self.MULTI_VALUED:  # one value or several
            v = getattr(self, name)
            if v is not None and not isinstance(v, (list, tuple)):
                object.__setattr__(self, name, (v,))
        super().__post_init__()

    def data_defaults(self) -> dict:
        d = asdict(CorridorConfig.defaults())
        return dict(d, **{name: (d[name],) for name in self.MULTI_VALUED})

    def _check(self) -> None:
        if any(len(set(getattr(self, n))) != len(getattr(self, n)) for n in self.MULTI_VALUED):
            *head, last = self.MULTI_VALUED
            raise ParameterError(f"{', '.join(head)} and {last} must not repeat a value")
        known = {f.name for f in fields(EcoDriveParams)}
        bad = [str(item) for item in self.ecodrive if not (isinstance(item, tuple) and len(item) == 2
                                                            and item[0] in known)]
        if bad:
            raise ParameterError(f"ecodrive: expected (option, value) pairs of the controller's options "
                                 f"({', '.join(sorted(known))}), got {', '.join(bad)}")
        self.network()
        self.studies()

    def studies(self) -> list[CorridorConfig]:
        """One :class:`CorridorConfig` per twin driver, communication range and information level
        (validated)."""
        kw = {f.name: getattr(self, f.name) for f in fields(CorridorConfig)}
        return [CorridorConfig(**dict(kw, twin_driver=drv, comm_range_m=r, info=info))
                for drv, r, info in itertools.product(self.twin_driver, self.comm_range_m, self.info)]


def studies_of(configs: Mapping[str, Config]) -> list[Study]:
    """The corridor studies of named configurations, to be run in one run directory (on one engine,
    :func:`~hevptm.studies.fleet.run_studies`: a baseline run wanted by several studies runs once).

    A configuration with one twin driver, range and information level is the study of its name (the
    folder in the run directory, ``""`` the directory itself); one with several is one study per
    combination, in the folder ``<name>/<twin driver>_<range>m[_<info>]`` (``_<info>`` when it holds
    several levels).  The settings are ``data/``'s with the configuration's controller options
    (``ecodrive``); every study is checked (:func:`~hevptm.studies.corridor_config.check_inputs`).
    """
    base: dict = {}       # data/'s settings, per direction
    variants: dict = {}   # with each configuration's controller options (one object per set of options)
    out = []
    for name, config in configs.items():
        cfgs = config.studies()
        direction = cfgs[0].direction
        network = config.network()
        where = (direction, json.dumps(network, sort_keys=True))  # the built-in corridor or a user's network
        if where not in base:
            base[where] = load_settings(direction=direction, network=network)
        if (where, config.ecodrive) not in variants:
            variants[where, config.ecodrive] = base[where].with_ecodrive(**dict(config.ecodrive))
        st_settings = variants[where, config.ecodrive]
        several_infos = len({c.info for c in cfgs}) > 1
        for c in cfgs:
            check_inputs(c, st_settings)
            combo = f"{c.twin_driver}_{c.comm_range_m:g}m" + (f"_{c.info}" if several_infos else "")
            folder = "/".join(x for x in (name, combo if len(cfgs) > 1 else "") if x)
            out.append(Study(folder, c, st_settings))
    return out


def run_configs(rd: rundir.RunDir, configs: Mapping[str, Config], engine, *, retry_failed: bool = False,
                quiet: bool = False) -> tuple[list[Study], FleetResult]:
    """Compute (or reuse) the vehicles of the corridor studies of named configurations
    (:func:`studies_of`) in ``rd``, as units on one engine (:func:`~hevptm.studies.fleet.run_studies`;
    ``engine``: an open engine or a callable opening one when something is to be computed);
    returns the studies and their records.  The corridor study and a sweep's points run so."""
    studies = studies_of(configs)
    return studies, run_studies(rd, studies, engine, retry_failed=retry_failed, quiet=quiet)


def run_corridor(args, out_dir, engine: engines.Engine | None = None) -> Summary:
    """Run (or resume) the corridor study (:func:`run` of ``Config.from_args(args)`` in the run
    directory ``out_dir``); returns the summary written to ``summary.json``.

    Parameters
    ----------
    args : argparse.Namespace or dict
        From :func:`add_corridor_arguments` (``vehicles, seed, design, controller, batch_size,
        spacing, jitter, warmup, comm_range, demand_scale, direction, twin_driver, battery,
        retry_failed, no_plot, workers, scheduler, quiet``) or a dict of those keys (or of
        :class:`CorridorConfig` field names), and ``workers``/``scheduler`` for the engine.  ``comm_range`` and ``twin_driver`` may be lists:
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
    a = vars(args) if isinstance(args, argparse.Namespace) else dict(args)
    config = Config.from_args({k: v for k, v in a.items() if k not in ("workers", "scheduler")}) \
        if not isinstance(args, argparse.Namespace) else Config.from_args(args)
    if engine is not None:
        return execute(run, config, out_dir, engine)
    with engines.from_args(a, default_workers=1) as eng:  # started when there is something to compute
        return execute(run, config, out_dir, eng)


def run(config: Config, rd: rundir.RunDir, engine: engines.Engine) -> Summary:
    """The corridor study in ``rd`` on ``engine`` (the study protocol, :mod:`~hevptm.studies.protocol`;
    see :func:`run_corridor`)."""
    t_wall = time.perf_counter()
    opts = dict(no_plot=config.no_plot, retry_failed=config.retry_failed, quiet=config.quiet)
    make = lambda: contextlib.nullcontext(engine)  # noqa: E731
    studies = studies_of({"": config})
    out = rd.path
    multi = len(studies) > 1
    arguments = [asdict(st.cfg) for st in studies]
    # the README's promise: a directory of other arguments is refused, not replaced
    checked = arguments[0] if not multi else {"studies": arguments}
    network = config.network()
    rd.check_arguments(dict(checked, network=network) if network else checked, what="corridor study")
    fleet = run_studies(rd, studies, make, retry_failed=opts["retry_failed"], quiet=opts["quiet"])
    summaries, files = [], []
    for st in studies:
        s, f = write_study(rd, st, fleet.records[st.name], opts["no_plot"], st.settings.scenario.updated(battery=st.cfg.battery))
        summaries.append(s)
        files += f
        say_summary(s, st.name, opts["quiet"])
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
        return Summary(studies=summaries, table=table.to_dict("records"), wall_s=wall, runs_simulated=n_runs,
                       vehicles_resumed=fleet.reused)
    return Summary(summaries[0], runs_simulated=n_runs, vehicles_resumed=fleet.reused, wall_s=wall)


def _range_row(s: dict) -> dict:
    c = s["config"]
    return dict(twin_driver=c["twin_driver"], comm_range_m=c["comm_range_m"], info=c["info"], vehicles=s["vehicles"],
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
        "twin_driver": "twins", "comm_range_m": "range [m]", "info": "info", "mean_saving_pct": "mean saving [%] (95 % interval)",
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
