"""Configuration of ``hevptm joint``: :class:`Config` (validated; the corridor vehicle's defaults in
``data/corridor/study.yaml``, the comfort band's in ``data/scenario.yaml``) and its command-line
options (:func:`add_joint_arguments`).  The study is :mod:`hevptm.studies.joint`, the task both
sides solve and the drives through traffic :mod:`hevptm.studies.joint_case`.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass

from hevptm.formulations.blocks.joint import MG_LOSS_FORMS
from hevptm.formulations.params import ParameterError, choice

from . import engine as engines
from .corridor_config import NetworkOptions
from .options import (add_battery_argument, add_comfort_arguments, add_cycle_argument, add_network_arguments,
                      add_vehicle_argument, batteries_of, check_vehicle_battery, integer, vehicle_battery)
from .protocol import StudyConfig
from .sequential import MAIN_VEHICLE_FILE, main_vehicle

__all__ = ["Config", "SOURCES", "add_joint_arguments"]

SOURCES = ("cycle", "corridor")


@dataclass(frozen=True)
class Config(NetworkOptions, StudyConfig):
    """Options of ``hevptm joint`` (see :func:`add_joint_arguments`; ``--net/--routes/--eco-route``: the
    corridor vehicle on a user's network, with ``--source corridor``); ``None``: the value of
    ``data/`` (the corridor vehicle: ``data/corridor/study.yaml``; ``soc_tol``: the plant's
    ``accounting.soc_tol_pct``; the comfort band: ``data/scenario.yaml``) or, for ``duration``,
    300 s of a cycle and the whole corridor trip."""

    COMMAND = "joint"
    RUN_OPTIONS = ("quiet", "vehicle_run")
    source: str = choice(SOURCES, "a drive-cycle window or the main study's corridor vehicle", default="cycle")
    cycle: str = "udds"
    start: int = 0
    duration: int | None = None
    seed: int | None = None
    release: float | None = None
    lane: int | None = None
    vehicle_run: str | None = None
    windows: str | None = None
    soc_tol: float | None = None
    soc_window: tuple | None = None
    t_ul: float | None = None
    cooldown_rate: float | None = None
    mg_loss: str = choice(MG_LOSS_FORMS, "the M/G loss the joint model sees (physical battery)", default="convex")
    no_decomposition: bool = False
    no_coordinated: bool = False
    no_plot: bool = False
    quiet: bool = False
    battery: str | None = choice(("eq3", "physical", "both"), "battery model(s) of the plant (None: both for the "
                                 "Prius, the vehicle's otherwise)", default=None)
    vehicle: str | None = None

    def data_defaults(self) -> dict:
        mv = main_vehicle()
        return {"seed": mv.seed, "release": mv.release_s, "lane": mv.lane,
                "battery": "both" if vehicle_battery(self.vehicle) == "eq3" else "physical"}

    def _check(self) -> None:
        if self.network() is not None and self.source != "corridor":
            raise ParameterError("--net applies to --source corridor (the corridor vehicle on a user's network)")
        for b in batteries_of(self.battery):
            try:
                check_vehicle_battery(self.vehicle, b)
            except ParameterError as exc:
                if self.battery != "both":
                    raise
                raise ParameterError(str(exc).replace("--battery eq3:", "--battery both (eq3 and physical):")) from None



def add_joint_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Options of ``hevptm joint`` (``--out`` is the command line's)."""
    c = Config.default
    parser.add_argument("--source", choices=SOURCES, default=c("source"),
                        help="a drive-cycle window (default) or the main study's corridor vehicle")
    add_cycle_argument(parser, c("cycle"))
    parser.add_argument("--start", type=integer, default=c("start"), help="first second of the cycle window (default 0)")
    parser.add_argument("--duration", type=integer, default=None,
                        help="length of the window [s]: of the cycle (default 300; 0 = to the end of the cycle) or "
                             "of the corridor trip (default the whole trip)")
    parser.add_argument("--seed", type=integer, default=None,
                        help=f"corridor: SUMO seed of the main study's vehicle (default: data/{MAIN_VEHICLE_FILE}, "
                             "main_vehicle.seed)")
    parser.add_argument("--release", type=float, default=None,
                        help=f"corridor: release time [s] (default: data/{MAIN_VEHICLE_FILE})")
    parser.add_argument("--lane", type=integer, choices=(0, 1), default=None,
                        help=f"corridor: entry lane (default: data/{MAIN_VEHICLE_FILE})")
    parser.add_argument("--vehicle-run", default=None, metavar="SEQ_DIR",
                        help="corridor: a run directory of `hevptm sequential` (e.g. a demo's OUT/sequential) whose "
                             "saved vehicle (traces and crossings) is reused if it was made with the same seed, "
                             "release, lane, data and code, and where it is saved otherwise; with --vehicles, the "
                             "store of the fleet's vehicles (traces/<vehicle_id>/, shared with `hevptm reference "
                             "--vehicle-run`)")
    parser.add_argument("--vehicles", type=integer, default=None,
                        help="corridor: the first N vehicles of the corridor study (data/corridor/study.yaml: its seed, "
                             "release times and lanes), one resumable unit each, and the fleet summary "
                             "(studies/joint_fleet.py); without it the main study's vehicle")
    parser.add_argument("--windows", default=None,
                        help="cycle source: a CSV of green windows (columns position_m, t_open_s, t_close_s[, name]; "
                             "metres from the window's start, seconds from its start) that both sides must meet")
    parser.add_argument("--soc-tol", type=float, default=None,
                        help="terminal SOC tolerance of both sides [%%] (default data/prius.yaml: "
                             "accounting.soc_tol_pct, 0.1)")
    parser.add_argument("--soc-window", type=float, nargs=2, default=None, metavar=("MIN", "MAX"),
                        help="SOC window of both sides [%%] (default data/prius.yaml: 25 95)")
    add_comfort_arguments(parser)
    parser.add_argument("--mg-loss", choices=MG_LOSS_FORMS, default=c("mg_loss"),
                        help="physical battery: the M/G loss the joint model sees, its convex envelope (default) or "
                             "exact; the repair and every replay use the exact loss")
    parser.add_argument("--no-decomposition", action="store_true", help="skip the three frozen-coupling solves")
    parser.add_argument("--no-coordinated", action="store_true",
                        help="skip the coordinated chain (Stage I and II priced at the DP's marginal value of SOC)")
    parser.add_argument("--no-plot", action="store_true", help="skip the figures")
    parser.add_argument("--quiet", action="store_true", help="no progress bar and no progress lines")
    engines.add_engine_arguments(parser)   # --vehicles: each vehicle's study a task; otherwise its SUMO pair
    add_network_arguments(parser)
    add_battery_argument(parser, allow_both=True, by_vehicle=True)
    add_vehicle_argument(parser)
    return parser
