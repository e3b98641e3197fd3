"""Configuration of a corridor study: :class:`CorridorConfig` (validated; defaults in
``data/corridor/study.yaml``), the settings built once from ``data/`` (:class:`CorridorSettings`,
:func:`load_settings`), the checks of both (:func:`check_inputs`) and the release schedule of the
study vehicles (:func:`release_schedule`).  The study itself is :mod:`hevptm.studies.corridor`.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from hevptm.formulations.params import (
    BATTERY_MODELS,
    ParameterError,
    Validated,
    build_section,
    choice,
    data_path,
    param,
    read_param_file,
)
from hevptm.formulations.queue import QueueModelParams, load_queue_params
from hevptm.formulations.scenario import Scenario, load_scenario
from hevptm.formulations.speed_profile import DrivingLimits, min_stopping_distance_m, read_limit_defaults
from hevptm.control.ecodrive import EcoDriveParams, load_ecodrive_params
from hevptm.control.information import INFO_LEVELS, InformationParams, load_information_params
from hevptm.sim.corridor_network import CORRIDOR_DIR, CorridorFiles, TrafficError, corridor_files, route_speed_limit_mps
from hevptm.sim.network import jam_spacing_m, load_network_params, network_files, read_eco_route
from hevptm.sim.sumo import DriverParams

__all__ = ["STUDY_FILE", "CALIBRATION_FILE", "TWIN_DRIVERS", "DESIGNS", "CONTROLLERS", "ATTEMPT_SEED_STRIDE", "CorridorRunFailed",
           "SavedStateError", "CorridorConfig", "ScoringParams", "CorridorSettings", "load_settings", "check_inputs",
           "release_schedule", "NETWORK_OPTIONS", "NetworkOptions", "network_of"]

#: Defaults of the study and the twins' drivers (inside the ``hevptm.data`` package).
STUDY_FILE = "corridor/study.yaml"
#: The calibrated twin driver: its fitted values, targets and residuals (inside ``hevptm.data``).
CALIBRATION_FILE = "corridor/twin_calibration.yaml"


TWIN_DRIVERS = ("ideal", "human", "calibrated")


#: Study designs (see the module docstring) and controllers of the "eco" vehicle.
DESIGNS = ("isolated", "batched")


CONTROLLERS = ("ecodrive", "sumo")


#: Seed offset between two attempts of a batch (more than the number of batches).
ATTEMPT_SEED_STRIDE = 200


class CorridorRunFailed(TrafficError):
    """No vehicle of a study finished (every attempt failed); the message says why and what to do.

    A :class:`~hevptm.sim.corridor_network.TrafficError`, so a ``ValueError``: the command
    line prints its one line (a command line that tells failed runs apart can catch this class).
    """


class SavedStateError(ValueError):
    """A file of a previous run in the output directory cannot be read; the message names it."""


@dataclass(frozen=True)
class CorridorConfig(Validated):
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
    info : str
        The controller's information (:data:`~hevptm.control.information.INFO_LEVELS`):
        ``"full"`` (default: SPaT from ``comm_range_m`` and the queue prediction), ``"spat"``
        (SPaT, no queue prediction) or ``"none"`` (no V2I: the signal's colour within the sight
        distance, no queue prediction).  See :mod:`hevptm.control.information`.
    """

    SECTION = "study"
    EXACT_TYPES = True
    n_vehicles: int = param(1, 200, "-", "eco vehicles, each with a twin")
    seed: int = param(0, 1_000_000, "-", "study seed")
    batch_size: int = param(1, 20, "-", "eco vehicles per pair of runs")
    spacing_s: float = param(30.0, 600.0, "s", "release spacing within a batch")
    jitter_s: float = param(0.0, 600.0, "s", "random release offset")
    warmup_s: float = param(0.0, 3600.0, "s", "background traffic before the first release")
    comm_range_m: float = param(50.0, 1000.0, "m", "V2I communication range")
    demand_scale: float = param(0.1, 2.0, "-", "background demand multiplier")
    direction: str = choice(("eb", "wb"), "eco direction")
    trip_budget_s: float = param(300.0, 7200.0, "s", "simulated time after the last release")
    twin_driver: str = choice(TWIN_DRIVERS, "the twins' SUMO driver")
    max_attempts: int = param(1, 5, "-", "SUMO seeds tried for a vehicle at most")
    design: str = choice(DESIGNS, "study design")
    controller: str = choice(CONTROLLERS, "controller of the eco vehicle")
    battery: str = choice(BATTERY_MODELS, "battery model of the scoring plant")
    info: str = choice(INFO_LEVELS, "the controller's information (V2I level)")

    @classmethod
    def defaults(cls, path: str | Path | None = None, **overrides) -> "CorridorConfig":
        """The defaults of ``study.yaml`` (section ``study``), with ``overrides`` applied."""
        names = [fl.name for fl in dataclasses.fields(cls)]
        unknown = set(overrides) - set(names)
        if unknown:
            raise ParameterError(f"unknown corridor setting(s) {sorted(unknown)}; known: {', '.join(names)}")
        f = Path(path) if path else data_path(STUDY_FILE)
        base = build_section(cls, read_param_file(f).get(cls.SECTION), str(f))
        return base.replace(**overrides) if overrides else base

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
        ``{"ideal": DriverParams, "human": DriverParams, "calibrated": DriverParams}`` (the
        calibrated driver: ``data/corridor/twin_calibration.yaml``).
    scoring : ScoringParams
    speed_limit_mps : float
        Highest speed limit along the eco routes [m/s].
    files : CorridorFiles
        Network and routes (:func:`load_settings` builds or checks the network before any run).
    information : InformationParams
        What a driver without V2I sees (``--info none``).
    """

    ecodrive: EcoDriveParams
    queue: QueueModelParams
    limits: DrivingLimits
    scenario: Scenario
    twin_drivers: dict
    scoring: ScoringParams
    speed_limit_mps: float
    files: CorridorFiles | None = field(default=None)  # None: the default corridor
    information: InformationParams = field(default_factory=load_information_params)

    def with_ecodrive(self, **changes) -> "CorridorSettings":
        """These settings with controller options changed (``EcoDriveParams`` fields, validated)."""
        return dataclasses.replace(self, ecodrive=self.ecodrive.replace(**changes)) if changes else self


def _twin_drivers(doc: dict, f: Path) -> dict:
    """The twins' drivers: ``ideal`` and ``human`` from the study file, ``calibrated`` from
    :data:`CALIBRATION_FILE` (written by :mod:`hevptm.studies.twin_calibration`)."""
    drivers = {name: build_section(DriverParams, doc.get(f"twin_{name}"), f"{f}: twin_{name}")
               for name in TWIN_DRIVERS if name != "calibrated"}
    cf = data_path(CALIBRATION_FILE)
    if cf.is_file():  # absent only before the first calibration (check_inputs names the command)
        drivers["calibrated"] = build_section(DriverParams, read_param_file(cf).get("twin_calibrated"),
                                              f"{cf}: twin_calibrated")
    return drivers


def _network_settings(network: dict, queue: QueueModelParams, direction: str):
    """The files, speed limit and queue constants of a study on a user's network (``network``: ``net``,
    ``routes``, ``eco_route`` or ``eco_from``/``eco_to``, as the command line gives them).

    The queue constants calibrated on the built-in corridor are carried over: the jam spacing is the
    demand's vehicle types' (length + minimum gap), the free speed the calibrated one scaled by the
    route's speed limit over the built-in corridor's (per approach, by its limit:
    :meth:`hevptm.sim.sumo.CorridorSimulation.predict_queue`)."""
    if direction != "eb":
        raise ParameterError("--direction applies to the built-in corridor only; with --net the eco route sets it "
                             "(leave --direction at eb)")
    params = load_network_params()
    route = read_eco_route(network["net"], network.get("eco_route"), network.get("eco_from"), network.get("eco_to"),
                           params)
    files = network_files(network["net"], network["routes"], route)
    calibrated_limit = route_speed_limit_mps("eb", CORRIDOR_DIR)
    queue = queue.replace(jam_spacing_m=jam_spacing_m(files.routes, params),
                          free_speed_mps=queue.free_speed_mps * route.speed_limit_mps / calibrated_limit)
    return files, route.speed_limit_mps, queue


def load_settings(study_file: str | Path | None = None, plain_dir: Path | str = CORRIDOR_DIR,
                  files: CorridorFiles | None = None, direction: str = "eb",
                  network: dict | None = None) -> CorridorSettings:
    """Build :class:`CorridorSettings` from ``data/`` (or the files given).

    ``network``: a user's network instead of the built-in corridor, ``{"net", "routes", "eco_route"}``
    or ``{"net", "routes", "eco_from", "eco_to"}`` (paths and edge ids; see :mod:`hevptm.sim.network`);
    a network the study cannot use raises :class:`~hevptm.sim.network.NetworkError`."""
    f = Path(study_file) if study_file else data_path(STUDY_FILE)
    doc = read_param_file(f)
    queue = load_queue_params()
    if network:
        files, v_lim, queue = _network_settings(network, queue, direction)
    else:
        v_lim = route_speed_limit_mps(direction, plain_dir)
    lim = read_limit_defaults()
    return CorridorSettings(
        ecodrive=load_ecodrive_params(),
        queue=queue,
        limits=DrivingLimits(v_lim, lim["a_max_mps2"], lim["b_max_mps2"], lim["j_max_mps3"], lim["min_cruise_frac"]),
        scenario=load_scenario(),
        twin_drivers=_twin_drivers(doc, f),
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
    if cfg.twin_driver not in settings.twin_drivers:
        raise ParameterError(f"twin_driver {cfg.twin_driver!r}: {CALIBRATION_FILE} is missing in the data folder; "
                             "python -m hevptm.studies.twin_calibration fits and writes it")
    lim = settings.limits
    d_min = min_stopping_distance_m(settings.speed_limit_mps, lim.b_max_mps2, lim.j_max_mps3)
    route = getattr(settings.files, "eco_route", None)
    if route is not None and route.first_stop_bar_m() < d_min:
        first = route.signals[0]
        raise ParameterError(
            f"--eco-route: the route reaches its first signal ({first.tls_id}) after {first.stop_bar_m:.1f} m, shorter "
            f"than the stopping distance at its speed limit, {d_min:.1f} m ({settings.speed_limit_mps:g} m/s); start "
            "the route further upstream")
    sight = settings.information.sight_distance_m
    if cfg.info == "none" and sight < d_min:
        raise ParameterError(
            f"information.sight_distance_m = {sight:g} m is shorter than the stopping distance at the speed limit, "
            f"{d_min:.1f} m: a driver could not stop at a red it sees; use at least {math.ceil(d_min)} m")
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


#: The options of a user's network, as :func:`~hevptm.studies.corridor_config.load_settings` takes them.
NETWORK_OPTIONS = ("net", "routes", "eco_route", "eco_from", "eco_to")


def network_of(config) -> dict | None:
    """The user's network of a configuration with the :data:`NETWORK_OPTIONS` fields, or of a mapping
    of options (absent: None) (None: the built-in corridor); the pairing of the options is checked
    (one line naming the option)."""
    get = config.get if isinstance(config, Mapping) else functools.partial(getattr, config)
    given = {k: get(k) for k in NETWORK_OPTIONS if get(k) is not None}
    if not given:
        return None
    if "net" not in given:
        raise ParameterError(f"--{sorted(given)[0].replace('_', '-')} needs --net (a user's network)")
    if "routes" not in given:
        raise ParameterError("--net needs --routes (the background demand on that network)")
    if "eco_route" not in given and not ("eco_from" in given and "eco_to" in given):
        raise ParameterError("--net needs the eco route: --eco-route \"EDGE EDGE ...\" or --eco-from EDGE --eco-to EDGE")
    if "eco_route" in given and ("eco_from" in given or "eco_to" in given):
        raise ParameterError("--eco-route: give the route's edges or --eco-from/--eco-to, not both")
    for k in ("net", "routes"):
        if not Path(str(given[k])).expanduser().is_file():
            raise ParameterError(f"--{k}: file {given[k]} not found")
    return {k: (str(Path(str(v)).expanduser().resolve()) if k in ("net", "routes") else
                (" ".join(v) if isinstance(v, (list, tuple)) else str(v))) for k, v in given.items()}


def network_key(network: dict | None) -> tuple:
    """The part of a unit's key that a user's network adds (:func:`network_of`): its options with the
    network and demand files as paths, so that they count by their content; ``()`` for the built-in
    corridor (its keys as they were)."""
    return () if network is None else (dict(network, **{k: Path(network[k]) for k in ("net", "routes")}),)


@dataclass(frozen=True)
class NetworkOptions:
    """The options of a user's network (``--net/--routes/--eco-route/--eco-from/--eco-to``) of a
    study's ``Config`` (put first among its bases): left ``None``, the built-in corridor, and the run
    directory's configuration (:meth:`key_dict`) is the built-in corridor's as it was."""

    net: str | None = None
    routes: str | None = None
    eco_route: str | None = None
    eco_from: str | None = None
    eco_to: str | None = None

    def network(self) -> dict | None:
        """The user's network (:func:`network_of`), None for the built-in corridor."""
        return network_of(self)

    def key_dict(self) -> dict:
        """The configuration of the run directory, with the network options only when given."""
        return {k: v for k, v in super().key_dict().items() if k not in NETWORK_OPTIONS or v is not None}
