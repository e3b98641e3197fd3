"""The main study: sequential optimization of speed, thermal load and power split (paper §V).

One vehicle's pair of speed traces over the corridor — its own speed in traffic (baseline) and its
eco-driving plan as driven in SUMO (Stage I) — is scored in four cumulative cases, each by forward
simulation on the same plant:

=================  ===============  ==========================  ======================
case               speed            A/C                         power split
=================  ===============  ==========================  ======================
``baseline``       own, in traffic  constant 26 °C (PI)         rule-based
``speed``          eco (Stage I)    constant 26 °C (PI)         rule-based
``speed_cooling``  eco              H-MPC (Stage II)            rule-based
``sequential``     eco              H-MPC commands replayed     DP (Stage III)
=================  ===============  ==========================  ======================

The paper reports cumulative savings of 11.9 %, 14.2 % and 18.8 % for the last three cases.  Each
finished case is saved under ``cases/<name>/`` (``summary.json`` last, wall-clock timings in
``timings.json``) as a unit of the run directory (:mod:`hevptm.studies.rundir`): a re-run reuses a
case only if its key — the two traces, the plant, the piloting layer, the DP options, the data
files and the code version — matches, and recomputes it otherwise.

The study's entry point is :func:`run` (the study protocol, :mod:`hevptm.studies.protocol`): the
corridor vehicle's two traces are a unit of the run (:func:`vehicle_traces`: both SUMO runs, saved
with the vehicle's record and its stop-bar crossings), then the four cases are scored on them.

The cases are tasks on an engine (:mod:`hevptm.studies.engine`, :func:`~hevptm.studies.engine.run_units`):
``baseline``, ``speed`` and ``speed_cooling`` are independent and run in parallel on a cluster;
``sequential`` starts from the saved (and reloaded) ``speed_cooling`` case, so a resumed run and
an uninterrupted one continue from the same numbers.
"""

from __future__ import annotations

import argparse
import contextlib
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import numpy as np
import pandas as pd

from hevptm.formulations.params import BATTERY_MODELS, Validated, choice, load_section, param
from hevptm.formulations.scenario import Scenario
from hevptm.formulations.vehicle import trace_loads
from hevptm.control.baseline import ConstantSetpointAC, ReplayAC, RuleBasedSplit
from hevptm.solvers.dp import solve_dp
from hevptm.control.hmpc import HMPCController
from hevptm.sim.corridor_run import RUN_ERRORS
from hevptm.sim.simulate import SimResult, simulate

from . import engine as engines
from . import io, plots, progress, rundir
from .corridor_config import NetworkOptions, network_key
from .corridor_vehicle import one_vehicle_traces, scored_fields
from .options import (add_battery_argument, add_network_arguments, add_vehicle_argument, check_vehicle_battery, integer, scenario_from_args,
                      vehicle_battery)
from .protocol import StudyConfig, Summary, execute
from .ranking import marginal_figures, rank_runs

#: Where :class:`MainVehicle` is read from (a file of ``data/``).
MAIN_VEHICLE_FILE = "corridor/study.yaml"

CASES = ("baseline", "speed", "speed_cooling", "sequential")
PAPER_CUMULATIVE_SAVING_PCT = {"baseline": 0.0, "speed": 11.9, "speed_cooling": 14.2, "sequential": 18.8}
LABELS = {"baseline": "baseline (own speed, 26 °C, rule)", "speed": "I: eco speed",
          "speed_cooling": "I+II: + eco-cooling (H-MPC)", "sequential": "I+II+III: + DP power split"}


@dataclass(frozen=True)
class MainVehicle(Validated):
    """The main study's corridor vehicle: its SUMO seed, release time and entry lane
    (``data/corridor/study.yaml``, section ``main_vehicle``), the defaults of ``hevptm demo``,
    ``sequential`` and ``joint --source corridor``."""

    SECTION = "main_vehicle"
    seed: int = param(0, 2_000_000_000, "-", "SUMO seed of its corridor run")
    release_s: float = param(0.0, 3600.0, "s", "release time")
    lane: int = param(0, 1, "-", "entry lane (0 right, 1 left)")


def main_vehicle(path: str | Path | None = None) -> MainVehicle:
    """The main study's vehicle from ``path`` (default ``data/corridor/study.yaml``)."""
    return load_section(MainVehicle, path, MAIN_VEHICLE_FILE)


@dataclass(frozen=True)
class Config(NetworkOptions, StudyConfig):
    """Options of ``hevptm sequential``: the corridor vehicle (``None``: :func:`main_vehicle`'s, from
    ``data/corridor/study.yaml``), the H-MPC's piloting layer and the plant's battery model."""

    COMMAND = "sequential"
    RESUMABLE = True
    RUN_OPTIONS = ("quiet",)
    seed: int | None = None
    release: float | None = None
    lane: int | None = None
    piloting: str = choice(("nlp", "qp"), "A/C piloting layer", default="nlp")
    battery: str | None = choice(BATTERY_MODELS, "battery model of the plant (None: the plant's)", default=None)
    vehicle: str | None = None
    quiet: bool = False

    def data_defaults(self) -> dict:
        mv = main_vehicle()
        return {"seed": mv.seed, "release": mv.release_s, "lane": mv.lane, "battery": vehicle_battery(self.vehicle)}

    def _check(self) -> None:
        self.main_vehicle()
        check_vehicle_battery(self.vehicle, self.battery)
        self.network()

    def main_vehicle(self) -> MainVehicle:
        """The corridor vehicle of the run (validated like ``data/``'s)."""
        return MainVehicle(self.seed, self.release, self.lane)


def add_sequential_arguments(p: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Options of ``hevptm sequential`` (``--out`` is the command line's)."""
    p.add_argument("--seed", type=integer, default=None,
                   help=f"SUMO seed (default: data/{MAIN_VEHICLE_FILE}, main_vehicle.seed)")
    p.add_argument("--release", type=float, default=None,
                   help=f"release time [s] (default: data/{MAIN_VEHICLE_FILE}, main_vehicle.release_s)")
    p.add_argument("--lane", type=integer, choices=(0, 1), default=None,
                   help=f"entry lane (default: data/{MAIN_VEHICLE_FILE}, main_vehicle.lane)")
    p.add_argument("--piloting", choices=("nlp", "qp"), default=Config.default("piloting"),
                   help="A/C piloting layer (default %(default)s)")
    add_battery_argument(p, by_vehicle=True)
    add_vehicle_argument(p)
    add_network_arguments(p)
    engines.add_engine_arguments(p)
    return p


#: The files of the corridor vehicle's unit (:func:`vehicle_traces`), in the run directory.
TRACE_FILES = {"baseline": "trace_baseline.csv", "eco": "trace_eco.csv", "record": "vehicle.json",
               "crossings": "crossings.json"}


def load_vehicle_traces(out: Path):
    """The saved corridor vehicle of a run directory: ``(baseline_trace, eco_trace, info)`` as
    written (exact floats), ``info`` the vehicle's record with its ``crossings``.

    Raises
    ------
    FileNotFoundError, io.ResultFileError
        A file is missing (a vehicle saved without its crossings included) or unreadable.
    """
    out = Path(out)
    info = io.read_json(out / TRACE_FILES["record"], "saved vehicle record")
    crossings = io.read_json(out / TRACE_FILES["crossings"], "saved crossings")
    return (io.read_csv(out / TRACE_FILES["baseline"], "saved trace", exact=True),
            io.read_csv(out / TRACE_FILES["eco"], "saved trace", exact=True), dict(info, crossings=crossings))


def vehicle_traces(rd: rundir.RunDir, seed: int, release_s: float, lane: int, eng: engines.Engine,
                   quiet: bool = False, scenario: Scenario | None = None, network: dict | None = None):
    """The corridor vehicle's two traces, a unit of the run directory ``rd``
    (:func:`~hevptm.studies.engine.run_units`): reused when seed, release, lane, data and code are
    unchanged (recomputed if the saved files are missing, edited or corrupted), computed as one
    task (:func:`~hevptm.studies.corridor_vehicle.one_vehicle_traces`, both SUMO runs) otherwise.
    Saved with the vehicle's record and its stop-bar crossings (what ``joint --source corridor``
    plans on).  ``scenario``: the plant of the eco vehicle's planner and of the record's scoring
    (default ``data/``'s; a ``--vehicle``'s plant is part of the unit's key); always returned as read back from the files (:func:`load_vehicle_traces`), so a
    fresh and a resumed run continue from the same numbers."""
    return saved_vehicles(rd, {"": (seed, release_s, lane)}, eng, quiet=quiet, scenario=scenario, network=network)[""]


class VehicleFailed(str):
    """A saved corridor vehicle whose SUMO runs failed (its one-line reason): deterministic for its
    configuration, so it is saved and reused like traces (:func:`saved_vehicles` with ``record_failures``)."""


#: The file of a saved failure (:class:`VehicleFailed`) in a vehicle's folder.
FAILED_FILE = "vehicle_failed.json"


def vehicle_task(seed: int, release_s: float, lane: int, record_failures: bool = False, **kwargs):
    """Task: :func:`~hevptm.studies.corridor_vehicle.one_vehicle_traces` (``kwargs``: its
    ``scenario``); with ``record_failures`` a failed SUMO run (:data:`~hevptm.sim.corridor_run.RUN_ERRORS`)
    is returned as :class:`VehicleFailed`."""
    if not record_failures:
        return one_vehicle_traces(seed, release_s, lane, **kwargs)
    try:
        return one_vehicle_traces(seed, release_s, lane, **kwargs)
    except RUN_ERRORS as exc:
        return VehicleFailed(f"{type(exc).__name__}: " + " ".join(str(exc).split()))


def saved_vehicles(rd: rundir.RunDir, vehicles: Mapping[str, tuple], eng: engines.Engine, quiet: bool = False,
                   record_failures: bool = False, scenario: Scenario | None = None,
                   network: dict | None = None) -> dict:
    """Corridor vehicles as units of the run directory ``rd``, one SUMO pair (eco run and twin) each.

    Parameters
    ----------
    rd : RunDir
        The run directory that stores them (a study's own, or the ``--vehicle-run`` store another
        study made).
    vehicles : mapping
        ``{folder: (seed, release_s, lane)}``: where each is saved in ``rd`` (``""``: the directory
        itself, the main study's vehicle; ``"traces/veh_000"``: a fleet's) and its SUMO seed [-],
        release time [s] and entry lane.  A unit is keyed by its folder, seed, release and lane, the
        data files and the code: reused only for the configuration that made it.
    eng : Engine
        Where the SUMO pairs run (one task each, in parallel on a cluster).
    record_failures : bool
        A vehicle whose SUMO runs fail is saved and returned as :class:`VehicleFailed` (a fleet goes
        on); otherwise the failure is raised.
    scenario : Scenario, optional
        The plant of the eco vehicle's planner and of the record's scoring (:func:`traces_scenario`;
        default ``data/``'s); another plant is part of the key.

    Returns
    -------
    dict
        ``{folder: (baseline_trace, eco_trace, info)}`` as read back from the files
        (:func:`load_vehicle_traces`), or a :class:`VehicleFailed`.
    """
    out = rd.path

    def save(name, traces) -> list[Path]:
        d = out / vehicles_folder[name]
        if isinstance(traces, VehicleFailed):
            return [io.write_json(d / FAILED_FILE, {"failed": str(traces)})]
        base, eco, info = traces
        return [io.write_csv(d / TRACE_FILES["baseline"], base, float_format=None),
                io.write_csv(d / TRACE_FILES["eco"], eco, float_format=None),
                io.write_json(d / TRACE_FILES["record"], {k: v for k, v in info.items() if not isinstance(v, list)}),
                io.write_json(d / TRACE_FILES["crossings"], info["crossings"])]

    def load(name):
        d = out / vehicles_folder[name]
        try:
            if record_failures and (d / FAILED_FILE).is_file():
                return VehicleFailed(io.read_json(d / FAILED_FILE, "saved vehicle failure")["failed"])
            return load_vehicle_traces(d)
        except (FileNotFoundError, io.ResultFileError, KeyError, TypeError) as exc:
            where = getattr(exc, "filename", None) or (exc.args[0].split(";")[0] if exc.args else d)
            print(f"  {where}: unreadable; recomputing the traces", flush=True)
            return None

    def say(name, message):  # the main study's vehicle always says where its traces come from
        if not (quiet and vehicles_folder[name]):
            print(message, flush=True)

    def started(name, stale):
        seed, release_s, lane = vehicles[vehicles_folder[name]]
        say(name, f"corridor: one eco vehicle and its baseline twin (seed {seed}, release {release_s:g} s, lane {lane})")

    def finished(name, traces, reused):
        seed, release_s, lane = vehicles[vehicles_folder[name]]
        if reused:
            say(name, f"corridor: traces of seed {seed}, release {release_s:g} s, lane {lane} loaded from "
                      f"{out / vehicles_folder[name]}")

    vehicles_folder = {(f"{folder}/traces" if folder else "traces"): folder for folder in vehicles}
    # the reference plant's key is (seed, release, lane); another plant is part of it
    plant = () if scenario is None else (scenario,)
    # a user's network (its files counted by content) is part of the key too
    net = network_key(network)
    kwargs = dict(({} if scenario is None else {"scenario": scenario}), **({} if network is None else {"network": network}))
    units = [engines.Unit(name, rd.unit_key(name, *vehicles[folder], *plant, *net), vehicle_task,
                          (*vehicles[folder], record_failures) if record_failures else vehicles[folder],
                          kwargs)
             for name, folder in vehicles_folder.items()]
    done = engines.run_units(rd, eng, units, save, load, desc="corridor traces", quiet=quiet, on_start=started,
                             on_done=finished)
    return {folder: done[name] for name, folder in vehicles_folder.items()}


@contextlib.contextmanager
def vehicle_store(where, rd: rundir.RunDir | None = None):
    """The run directory that stores corridor vehicles (:func:`saved_vehicles`): ``where``, a
    ``--vehicle-run`` directory (of ``hevptm sequential``, made if absent; another study using it is
    waited for), or, without it, ``rd`` (a study's own directory)."""
    if not where:
        yield rd
        return
    with rundir.open_run(where, "sequential", option="--vehicle-run", reopen=True) as store:
        yield store


def traces_scenario(vehicle: str | None) -> Scenario | None:
    """The scenario the corridor vehicle's traces are planned and scored on for ``--vehicle``
    ``vehicle`` (its plant, on its default battery): ``None`` for the reference plant (the
    corridor's own, ``data/``).  ``sequential`` and ``joint --source corridor`` build it alike, so
    one saves the traces the other reuses."""
    return None if vehicle is None else scenario_from_args({"vehicle": vehicle})


def run(config: Config, rd: rundir.RunDir, engine: engines.Engine) -> Summary:
    """The main study (the study protocol, :mod:`~hevptm.studies.protocol`): the corridor vehicle's
    traces (:func:`vehicle_traces`), then the four cases (:func:`run_sequential`) in ``rd``."""
    # README: a re-run with other arguments recomputes what changed; say so
    network = config.network()
    arguments = dict(seed=config.seed, release=config.release, lane=config.lane, piloting=config.piloting,
                     battery=config.battery, vehicle=config.vehicle)
    rd.check_arguments(dict(arguments, network=network) if network else arguments, refuse=False,
                       what="sequential study")
    sc = scenario_from_args({"battery": config.battery, "vehicle": config.vehicle})
    base, eco, info = vehicle_traces(rd, config.seed, config.release, config.lane, engine, config.quiet,
                                     scenario=traces_scenario(config.vehicle), network=network)
    record = {k: v for k, v in info.items() if k != "crossings"}
    return Summary(run_sequential(base, eco, rd.path, sc,
                                  piloting=config.piloting, info=record, progress=not config.quiet, engine=engine))


def run_study(args, out_dir, engine: engines.Engine | None = None) -> Summary:
    """:func:`run` of ``Config.from_args(args)`` in the run directory ``out_dir``."""
    return execute(run, Config.from_args(args), out_dir, engine)


def _load_case(d: Path) -> SimResult | None:
    """A saved case as written (exact floats), or ``None`` (with a message) if it is missing or corrupted."""
    try:
        return SimResult(io.read_csv(d / "timeseries.csv", "saved case", exact=True),
                         io.read_json(d / "summary.json", "saved case"))
    except FileNotFoundError:
        return None
    except io.ResultFileError as exc:
        print(f"  sequential: {exc.args[0].split(';')[0]}; recomputing it", flush=True)
        return None


def run_case(name: str, baseline_trace: pd.DataFrame, eco_trace: pd.DataFrame, scenario: Scenario,
             done: dict[str, SimResult], piloting: str = "nlp", dp_kwargs: dict | None = None) -> SimResult:
    """Simulate one case (see the module table) on ``scenario``; earlier cases it builds on must be in ``done``.

    The plant's battery model (``scenario.plant.battery_model``) scores every case.  Each case's summary
    also carries the trip's own marginal value of SOC (the charge-sustaining DP's value function
    slope at the start SOC, on that case's loads) and its equivalent energy at that value,
    ``energy_marginal_mj``, beside the fixed-factor ``energy_equiv_mj``.
    """
    t0 = time.perf_counter()
    plant, soc0 = scenario.plant, scenario.initial.soc_pct
    extra: dict = {}
    if name == "baseline":
        res = simulate(baseline_trace, ConstantSetpointAC.from_scenario(scenario), RuleBasedSplit.from_scenario(scenario),
                       scenario)
    elif name == "speed":
        res = simulate(eco_trace, ConstantSetpointAC.from_scenario(scenario), RuleBasedSplit.from_scenario(scenario),
                       scenario)
    elif name == "speed_cooling":
        ctrl = HMPCController.from_scenario(eco_trace, scenario, piloting=piloting)
        res = simulate(eco_trace, ctrl, RuleBasedSplit.from_scenario(scenario), scenario)
        log = ctrl.log_frame()
        extra = {"failed_solves": int((~log["sched_ok"].astype(bool) | ~log["pilot_ok"].astype(bool)).sum())}
    elif name == "sequential":
        prev = done["speed_cooling"].timeseries
        loads = trace_loads(eco_trace, plant)
        sol = solve_dp(loads["p_trac_w"], prev["p_ac_w"].to_numpy(), plant, soc0, **(dp_kwargs or {}))
        res = simulate(eco_trace, ReplayAC(prev), sol.controller(), scenario)
        np.testing.assert_allclose(res.timeseries["p_ac_w"], prev["p_ac_w"], rtol=1e-6, atol=1e-3,
                                   err_msg="replayed A/C loads differ from the H-MPC run")
        extra = {"dp_objective_mj": sol.objective_j / 1e6, "dp_solve_time_s": sol.solve_time_s}
    else:
        raise ValueError(f"unknown case '{name}'; cases are {CASES}")
    if name != "sequential":
        ts = res.timeseries
        loads = trace_loads(baseline_trace if name == "baseline" else eco_trace, plant)
        sol = solve_dp(loads["p_trac_w"], ts["p_ac_w"].to_numpy(), plant, res.summary["soc_start_pct"],
                       **(dp_kwargs or {}))
    extra.update(marginal_figures(res.summary, sol.marginal_soc_value_j_per_pct()))
    res.summary.update(case=name, wall_s=time.perf_counter() - t0, **extra)
    return res


def run_sequential(baseline_trace: pd.DataFrame, eco_trace: pd.DataFrame, out_dir: Path, scenario: Scenario,
                   piloting: str = "nlp", dp_kwargs: dict | None = None, info: dict | None = None,
                   progress: bool = True, engine: engines.Engine | None = None) -> dict:
    """Run the four cases on ``scenario``, resuming from saved ones; write the table, plots and
    ``summary.json``.

    ``engine`` runs the cases (default: in this process, one after the other); ``progress``
    shows a bar and a line per case.
    """
    with rundir.open_run(out_dir, "sequential", config={"piloting": piloting, "dp_kwargs": dp_kwargs or {}}) as rd:
        with contextlib.nullcontext(engine) if engine is not None else engines.Engine() as eng:
            return _run_cases(rd, eng, baseline_trace, eco_trace, scenario, piloting, dp_kwargs, info, progress)


def vehicle_block(info: dict | None, done: dict[str, SimResult]) -> dict:
    """The corridor vehicle's record (``info``, as saved with its traces) with its scored figures —
    fuel, energy, savings, end SOC, distance of the baseline and the eco trace — taken from the
    ``baseline`` and ``speed`` cases: the same two traces with the same baseline controllers, on
    the study's plant (so on the chosen battery, not the one the traces were saved with)."""
    if not info:
        return {}
    return dict(info, **scored_fields(done["baseline"].summary, done["speed"].summary))


def _save_case(out: Path, name: str, res: SimResult) -> list[Path]:
    summary = dict(res.summary)
    return io.write_result(out / name, summary, res.timeseries, timings=io.pop_timings(summary), exact=True)


def _run_cases(rd: rundir.RunDir, eng: engines.Engine, baseline_trace, eco_trace, scenario, piloting, dp_kwargs, info,
               show: bool) -> dict:
    out = rd.path
    quiet = not show
    units = []
    for name in CASES:
        unit = f"cases/{name}"
        # every case is keyed by all the inputs (coarse, so it stays right whatever run_case uses)
        key = rd.unit_key(unit, baseline_trace, eco_trace, scenario, piloting, dp_kwargs or {})
        if name == "sequential":
            units.append(engines.Unit(unit, key, run_case, needs=("cases/speed_cooling",),
                                      prepare=lambda done, n=name: ((n, baseline_trace, eco_trace, scenario,
                                                                     {"speed_cooling": done["cases/speed_cooling"]},
                                                                     piloting, dp_kwargs), {})))
        else:
            units.append(engines.Unit(unit, key, run_case, (name, baseline_trace, eco_trace, scenario, {}, piloting,
                                                             dp_kwargs)))

    def started(unit: str, stale: bool) -> None:
        progress.say(f"  sequential: case {unit.split('/')[-1]} ..." +
                     (" (the saved one was made by another configuration)" if stale else ""), quiet=quiet)

    def finished(unit: str, res, reused: bool) -> None:
        if reused:
            progress.say(f"  sequential: case {unit.split('/')[-1]} loaded from {out / unit}", quiet=quiet)

    loaded = engines.run_units(rd, eng, units, save=lambda unit, res: _save_case(out, unit, res),
                               load=lambda unit: _load_case(out / unit), desc="sequential cases", quiet=quiet,
                               on_start=started, on_done=finished)
    done: dict[str, SimResult] = {name: loaded[f"cases/{name}"] for name in CASES}
    base = done["baseline"].summary
    rows = []
    for name in CASES:
        s = done[name].summary
        rows.append({
            "case": name, "description": LABELS[name],
            "fuel_g": s["fuel_g"], "soc_end_pct": s["soc_end_pct"], "energy_equiv_mj": s["energy_equiv_mj"],
            "ac_energy_mj": s["ac_energy_mj"], "mean_cabin_c": s["mean_cabin_c"],
            "duration_s": s["duration_s"], "distance_m": s["distance_m"],
            "fuel_saving_pct": 100.0 * (1 - s["fuel_g"] / base["fuel_g"]),
            "energy_saving_pct": 100.0 * (1 - s["energy_equiv_mj"] / base["energy_equiv_mj"]),
            "energy_marginal_mj": s.get("energy_marginal_mj", float("nan")),
            "energy_saving_marginal_pct": 100.0 * (1 - s.get("energy_marginal_mj", float("nan"))
                                                   / base.get("energy_marginal_mj", float("nan"))),
            "soc_start_pct": s["soc_start_pct"], "feasible": bool(s.get("feasible", True)),
            "paper_energy_saving_pct": PAPER_CUMULATIVE_SAVING_PCT[name],
        })
    table = rank_runs(pd.DataFrame(rows), scenario.plant.accounting.soc_tol_pct) if all("energy_marginal_mj" in done[n].summary for n in CASES) \
        else pd.DataFrame(rows)
    io.write_csv(out / "stages.csv", table)
    io.atomic_write_text(out / "stages.md", io.markdown_table(table.drop(columns=["description"])))
    runs = {LABELS[n]: done[n].timeseries for n in CASES}
    plots.plot_timeseries(runs, out / "sequential_traces.png", title="Sequential optimization, one vehicle",
                          panels=plots.PANELS + [("eng_speed_rpm", "engine speed [rpm]"), ("p_mg_w", "P_M/G [kW]")])
    plots.plot_savings(table, out / "sequential_savings.png")
    summary = {
        "cases": {r["case"]: {k: r[k] for k in ("energy_equiv_mj", "fuel_g", "energy_saving_pct",
                                                "fuel_saving_pct", "paper_energy_saving_pct")} for r in rows},
        "energy_saving_pct": {r["case"]: r["energy_saving_pct"] for r in rows},
        "eco_cooling_increment_pct": rows[2]["energy_saving_pct"] - rows[1]["energy_saving_pct"],
        "power_split_increment_pct": rows[3]["energy_saving_pct"] - rows[2]["energy_saving_pct"],
        "vehicle": vehicle_block(info, done),
    }
    io.write_json(out / "summary.json", summary)
    return summary
