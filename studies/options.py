"""Command-line options shared by several subcommands: one name, one meaning, one help text, and
the one place where they become the run's scenario.

A study's ``add_*_arguments(parser)`` calls these for the options it shares with others; the
command line (:mod:`hevptm.studies.cli`) adds ``--out`` to every command that writes.
:func:`scenario_from_args` builds the study's :class:`~hevptm.formulations.scenario.Scenario`
once from ``data/`` and the options given (``--battery``, ``--t-amb``, ``--q-solar``, ``--soc0``,
``--t-sp``, ``--t-ul``, ``--cooldown-rate``, ``--params``).
"""

from __future__ import annotations

import argparse
import re
import sys

from hevptm.formulations.cycles import CYCLE_HELP
from hevptm.formulations.params import BATTERY_MODELS, ParameterError, check_range
from hevptm.formulations.scenario import Scenario, load_scenario
from hevptm.formulations.vehicles import VEHICLE_HELP, load_vehicle

__all__ = ["add_cycle_argument", "add_ambient_arguments", "add_soc0_argument", "add_set_point_argument",
           "add_comfort_arguments",
           "add_battery_argument", "add_vehicle_argument", "add_network_arguments", "batteries_of", "vehicle_battery",
           "check_vehicle_battery", "int_at_least", "integer", "scenario_from_args"]


class _DeprecatedAlias(argparse.Action):
    """Store like the option it stands for, and say once on stderr which name to use."""

    def __init__(self, option_strings, dest, new_name: str = "", **kwargs):
        self.new_name = new_name
        super().__init__(option_strings, dest, **kwargs)

    def __call__(self, parser, namespace, values, option_string=None):
        print(f"{parser.prog}: note: {option_string} is deprecated; use {self.new_name}", file=sys.stderr)
        setattr(namespace, self.dest, values)


def add_cycle_argument(parser: argparse.ArgumentParser, default: str | None = "udds") -> None:
    """``--cycle``: a built-in cycle name or a CSV file (the same choices for every command)."""
    if default is None:
        parser.add_argument("--cycle", required=True, type=_cycle, help=f"speed trace: {CYCLE_HELP}")
    else:
        parser.add_argument("--cycle", default=default, type=_cycle, help=f"speed trace: {CYCLE_HELP} (default {default})")


def _cycle(text: str) -> str:
    """``--cycle``: refuses an empty value (once read as the current directory)."""
    if not text.strip():
        raise argparse.ArgumentTypeError(f"is empty; give a cycle: {CYCLE_HELP}")
    return text


_cycle.__name__ = "cycle"


def add_ambient_arguments(parser: argparse.ArgumentParser) -> None:
    """``--t-amb`` [°C] and ``--q-solar`` [W] (``--solar`` is a deprecated alias), defaults from ``data/scenario.yaml``."""
    parser.add_argument("--t-amb", type=float, default=None, help="ambient temperature [°C] (default: data/scenario.yaml)")
    parser.add_argument("--q-solar", type=float, default=None, dest="q_solar",
                        help="solar load on the cabin [W] (default: data/scenario.yaml)")
    parser.add_argument("--solar", type=float, dest="q_solar", action=_DeprecatedAlias, new_name="--q-solar",
                        help=argparse.SUPPRESS)


def add_soc0_argument(parser: argparse.ArgumentParser) -> None:
    """``--soc0`` [%], default from ``data/scenario.yaml``."""
    parser.add_argument("--soc0", type=float, default=None, help="initial SOC [%%] (default: data/scenario.yaml)")


def add_set_point_argument(parser: argparse.ArgumentParser) -> None:
    """``--t-sp`` [°C]: the cabin set-point of the comfort band, default from ``data/scenario.yaml``."""
    parser.add_argument("--t-sp", type=float, default=None,
                        help="cabin set-point T_sp [°C] (default: data/scenario.yaml, 26)")


def add_comfort_arguments(parser: argparse.ArgumentParser) -> None:
    """``--t-ul`` [°C] and ``--cooldown-rate`` [K/s], defaults from ``data/scenario.yaml``."""
    parser.add_argument("--t-ul", type=float, default=None,
                        help="comfort upper limit T_UL [°C] (default: data/scenario.yaml, T_sp + 1)")
    parser.add_argument("--cooldown-rate", type=float, default=None,
                        help="cool-down ramp of the comfort upper limit [K/s] (0: constant T_UL; default: "
                             "data/scenario.yaml)")


def add_battery_argument(parser: argparse.ArgumentParser, allow_both: bool = False,
                         by_vehicle: bool = False) -> argparse.ArgumentParser:
    """Add ``--battery {eq3,physical}`` (and ``both`` when ``allow_both``) to a study's options;
    ``by_vehicle``: no fixed default, the ``--vehicle``'s (eq3 for the Prius, physical otherwise)."""
    choices = list(BATTERY_MODELS) + (["both"] if allow_both else [])
    default = None if by_vehicle else ("both" if allow_both else "eq3")
    shown = "eq3 for the Prius, physical for another --vehicle" if by_vehicle else "%(default)s"
    parser.add_argument("--battery", choices=choices, default=default,
                        help="battery model of the plant: eq3 (the paper's Eq. 3) or physical (equivalent-circuit "
                             f"Li-ion pack, data/battery_ecm.yaml){'; both runs each' if allow_both else ''} "
                             f"(default {shown})")
    return parser


def add_vehicle_argument(parser: argparse.ArgumentParser) -> None:
    """``--vehicle FILE_OR_NAME``: the plant of a FASTSim hybrid (default: the reference plant, data/prius.yaml)."""
    parser.add_argument("--vehicle", default=None,
                        help=f"the vehicle: {VEHICLE_HELP} (default: the reference plant, data/prius.yaml)")


def vehicle_battery(vehicle: str | None) -> str:
    """The battery model a study runs when ``--battery`` is not given: ``eq3`` for the reference
    plant and the catalog's Prius, ``physical`` for any other ``--vehicle`` (its plant's)."""
    return "eq3" if vehicle is None else load_vehicle(vehicle).plant.battery_model


def check_vehicle_battery(vehicle: str | None, battery: str) -> None:
    """Refuse, before a run starts, a ``--vehicle`` that cannot be built or a ``--battery`` it does
    not allow (``eq3`` on a vehicle other than the Prius), with the one line ``simulate`` prints."""
    if vehicle is not None:
        load_scenario(battery, vehicle=vehicle)


def batteries_of(choice: str) -> tuple[str, ...]:
    """The battery models a ``--battery`` choice stands for (``both`` → all)."""
    return tuple(BATTERY_MODELS) if choice == "both" else (choice,)


#: The scenario values that options replace: ``{field: (argparse dest, option)}``.
SCENARIO_OPTIONS = {"t_amb_c": ("t_amb", "--t-amb"), "q_solar_w": ("q_solar", "--q-solar"), "soc_pct": ("soc0", "--soc0"),
                    "t_sp_c": ("t_sp", "--t-sp"), "t_ul_c": ("t_ul", "--t-ul"),
                    "cooldown_rate_c_per_s": ("cooldown_rate", "--cooldown-rate")}


def scenario_from_args(args, ac_mpc_file=None) -> Scenario:
    """The run's scenario: :func:`~hevptm.formulations.scenario.load_scenario` (with the A/C MPC
    file ``ac_mpc_file``, default ``data/ac_mpc.yaml``) and the options of ``args`` that are given
    (an argparse namespace or a dict; missing or ``None`` options keep ``data/``'s values).
    ``--battery both`` builds the Eq. (3) plant (switch with ``scenario.updated(battery=...)``)."""
    a = vars(args) if isinstance(args, argparse.Namespace) else dict(args or {})
    battery = a.get("battery")
    sc = load_scenario("eq3" if battery == "both" else battery, ac_mpc_file=ac_mpc_file, vehicle=a.get("vehicle"))
    given = {field: a.get(key) for field, (key, _) in SCENARIO_OPTIONS.items()}
    if given["soc_pct"] is not None:  # against the battery's window (the plant's), not only [0, 100] %
        bat = sc.plant.battery
        try:
            check_range("initial_state.soc_pct", given["soc_pct"], bat.soc_min_pct, bat.soc_max_pct, "%")
        except ParameterError as exc:
            raise ParameterError(f"--soc0 {_plain(a['soc0'])}: {exc} (the battery's SOC window)") from None
    try:
        return sc.updated(**given)
    except ParameterError as exc:
        # name the options behind the refused values (the message names the scenario's fields)
        named = [f"{opt} {_plain(a[key])}" for field, (key, opt) in SCENARIO_OPTIONS.items()
                 if given[field] is not None and re.search(rf"\b{field}\b", str(exc))]
        if not named:
            raise
        raise ParameterError(f"{', '.join(named)}: {exc}") from None


def _plain(value) -> str:
    return f"{value:g}" if isinstance(value, (int, float)) and not isinstance(value, bool) else str(value)


def _integral(text: str) -> int | None:
    """``text`` as an integer, also written as a number such as ``1e3`` or ``20.0``; None if it is none."""
    try:
        return int(text)
    except ValueError:
        pass
    try:
        x = float(text)
    except ValueError:
        return None
    return int(x) if x == x and abs(x) != float("inf") and x == int(x) else None


def integer(text: str) -> int:
    """An argparse ``type``: an integer, also written like ``1e3`` (README: such numbers are read)."""
    value = _integral(text)
    if value is None:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}")
    return value


integer.__name__ = "integer"


def int_at_least(lo: int, hi: int | None = None, why: str = ""):
    """An argparse ``type``: an integer ``>= lo`` (and ``<= hi``; ``why`` says why the bound), also
    written like ``1e3``; the message names the allowed range."""
    allowed = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"

    def parse(text: str) -> int:
        value = _integral(text)
        if value is None:
            raise argparse.ArgumentTypeError(f"expected an integer {allowed}, got {text!r}")
        if value < lo or (hi is not None and value > hi):
            raise argparse.ArgumentTypeError(f"must be an integer {allowed}, got {value}" + (f" ({why})" if why else ""))
        return value

    parse.__name__ = f"integer {allowed}"
    return parse


def add_network_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add ``--net/--routes/--eco-route/--eco-from/--eco-to`` (a user's network, :mod:`hevptm.sim.network`)."""
    g = parser.add_argument_group("a user's network (instead of the built-in corridor)")
    g.add_argument("--net", default=None, metavar="NET.net.xml",
                   help="SUMO network with fixed-time (static) signals; needs --routes and the eco route")
    g.add_argument("--routes", default=None, metavar="ROUTES.rou.xml",
                   help="background demand on --net (flows, trips or vehicles, with their vehicle types)")
    g.add_argument("--eco-route", default=None, metavar='"EDGE EDGE ..."',
                   help="the eco vehicles' route: its edges in order, with at least one signal on it")
    g.add_argument("--eco-from", default=None, metavar="EDGE",
                   help="instead of --eco-route: first edge (with --eco-to; SUMO's shortest path between them)")
    g.add_argument("--eco-to", default=None, metavar="EDGE", help="last edge of the eco route (with --eco-from)")
    return parser
