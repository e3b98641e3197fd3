"""The ``hevptm`` command-line interface: a table of the studies and a few listing commands.

Every study follows the study protocol (:mod:`hevptm.studies.protocol`): its module defines
``Config`` (``Config.from_args(args)``) and ``run(config, rd, engine) -> Summary``; the table
:data:`STUDIES` names, per command, the module, the options (the study's ``add_*_arguments``) and
what is printed when it finishes.  :func:`main` runs every command the same way:

1. the output location is checked before anything is computed (``--out``: not empty, not a
   file, writable; for a file, its extension matches the content), and the study's ``Config``
   is built (validated) from the options;
2. a command that writes a directory runs inside a run directory (:mod:`hevptm.studies.rundir`):
   one command per directory, one run at a time, staged or resumable (``Config.RESUMABLE``),
   with an engine (:mod:`hevptm.studies.engine`: ``--workers``/``--scheduler`` where the command
   has them, else this process);
3. every expected failure ends with one line ``hevptm COMMAND: error: ...`` on stderr that names
   the path or the cause and what to do, and exit code 2 for bad input or 1 for a failed run —
   never a traceback (``HEVPTM_TRACEBACK=1`` shows it, for debugging).

Adding a study: write its module (``Config``, ``run``, ``add_x_arguments(parser)``), a ``_say_x``
here that prints a few lines of its summary, and one row of :data:`STUDIES` (with its help).
"""

from __future__ import annotations

import argparse
import contextlib
import errno
import functools
import os
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Callable

from hevptm.formulations import export, registry
from hevptm.formulations.params import ParameterError
from hevptm.formulations.vehicles import VEHICLE_HELP, catalog_table, load_vehicle

from . import attribution, cabin, cabin_preview, corridor, demo, joint, joint_fleet, powersplit, protocol, reference, rundir, sequential, simulate_cycle
from . import engine as engines
from . import reproduce, solvers, sweep
from .corridor import CorridorRunFailed
from .reproduce import RunFailed
from .sequential import PAPER_CUMULATIVE_SAVING_PCT as PAPER

# file extensions accepted for each export format
EXPORT_SUFFIXES = {"nl": (".nl",), "lp": (".lp",), "gms": (".gms",), "mps": (".mps",), "latex": (".tex", ".latex"),
                   "md": (".md", ".markdown")}
EXPORT_CONTENT = {"nl": "AMPL NL", "lp": "CPLEX LP", "gms": "GAMS", "mps": "MPS", "latex": "LaTeX", "md": "Markdown"}

# failures of the environment rather than of the input: the run failed (exit code 1)
_RUN_ERRNOS = {errno.ENOSPC, errno.EDQUOT, errno.EIO, errno.ENOMEM}


class Parser(argparse.ArgumentParser):
    """argparse that reads ``-1e9`` and ``-inf`` as numbers (the stock one takes them for options)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-inf(inity)?$",
                                                   re.IGNORECASE)


# --------------------------------------------------------------------------------------------
# what each study prints when it finishes (path: the directory the user named; work: where the run
# writes, the stage of a staged run until it succeeds)


def print_summary(summary: dict, keys=("distance_m", "duration_s", "fuel_g", "energy_equiv_mj", "soc_start_pct",
                                       "soc_end_pct", "fuel_economy_mpg", "ac_energy_mj", "mean_cabin_c")) -> None:
    """Print the figures ``keys`` of a summary, one a line."""
    for k in keys:
        if k in summary and summary[k] is not None:
            v = summary[k]
            print(f"  {k:28s} {v:.4g}" if isinstance(v, float) else f"  {k:28s} {v}")


def _say_simulate(s, config, path, work=None) -> None:
    print(f"simulated {config.cycle} -> {path}")
    print_summary(s)


def _say_cabin(s, config, path, work=None) -> None:
    print(f"cabin study ({config.controller}) on {config.cycle} -> {path}")
    print_summary(s, ("ac_energy_mj", "energy_equiv_mj", "mean_cabin_after_cooldown_c", "comfort_violation_c_s",
                      "solve_time_p50_s", "failed_solves"))


def _say_cabin_preview(s, config, path, work=None) -> None:
    split = s["saving_split_pct_points"]
    print(f"A/C saving against the PI: no preview {split['control_quality']:.2f} %, exact preview {split['total']:.2f} % "
          f"(preview {split['preview']:+.2f} points) -> {path}")


def _say_reproduce(s, config, path, work=None) -> None:
    print(f"reproduce ({config.profile}: {len(s['runs'])} runs, {len(s['numbers'])} figures, {s['wall_s']:.0f} s) -> "
          f"{path}/report.md, numbers.json")
    if s["missing"]:
        print(f"  not run yet: {', '.join(s['missing'])}")


def _say_powersplit(s, config, path, work=None) -> None:
    print(f"power split ({'compare' if config.compare else config.method}) on {config.cycle} -> {path}")
    print_summary(s if not config.compare else {})


def _say_corridor(s, config, path, work=None) -> None:
    print(f"corridor study -> {path}")
    print_summary(s, ("design", "vehicles", "mean_saving_pct", "mean_saving_ci95_lo_pct", "mean_saving_ci95_hi_pct",
                      "max_saving_pct", "min_saving_pct", "n_negative", "mean_travel_time_change_pct"))


def _say_attribution(s, config, path, work=None) -> None:
    print(f"attribution ({s['vehicles']} fleet vehicles; DP check violations {s['dp_check_violations']}) -> {path}")


def _say_sweep(s, config, path, work=None) -> None:
    print(f"sweep ({len(s['scenarios'])} scenarios, {s['results_rows']} vehicle rows) -> {path}")


def _say_sequential(s, config, path, work=None) -> None:
    print(f"sequential study -> {path}")
    for case, pct in s["energy_saving_pct"].items():
        print(f"  {case:16s} energy saving {pct:6.2f} %  (paper {PAPER[case]:.1f} %)")


def _say_joint(s, config, path, work=None) -> None:
    if isinstance(config, joint_fleet.JointFleetConfig):
        which = "corridor vehicles" if s.get("network") is None else f"vehicles of {Path(s['network']['net']).name}"
        print(f"joint vs sequential over {s['vehicles']} {which} ({s['failed']} failed) -> {path}")
        for b, r in s["batteries"].items():
            g = r["gap_pct"]
            print(f"  {b:9s} gap {g['mean']:.2f} % [{g['ci95'][0]:.2f}, {g['ci95'][1]:.2f}], joint loses on "
                  f"{r['vehicles_joint_loses']} of {r['vehicles']} vehicles")
        return
    print(f"joint vs sequential ({s['case']}) -> {path}")
    for b, r in s["batteries"].items():
        print(f"  {b:9s} sequential {r['sequential_energy_mj']:.4f} MJ, joint {r['joint_energy_mj']:.4f} MJ, "
              f"gap {r['sequential_gap_pct']:.2f} %")


def _say_reference(s, config, path, work=None) -> None:
    print(f"global reference on {s['approaches']} approaches -> {path}")
    for b, r in s["batteries"].items():
        parts = [f"{m} {r[f'{m}_to_reference_pct']['mean']:+.3f} %" for m in ("sequential", "joint", "coordinated")
                 if f"{m}_to_reference_pct" in r]
        print(f"  {b:9s} above the reference: " + ", ".join(parts))


def _say_solvers(s, config, path, work) -> None:
    print(f"solver comparison ({config.stage}, {config.cycle}, {config.battery} battery) -> {path}")
    print((Path(work) / "table.md").read_text())


def _say_demo(s, config, path, work=None) -> None:
    print(f"baseline on UDDS -> {path / demo.BASELINE_DIR}")
    print_summary(s["baseline"])
    _say_sequential(s["sequential"], config, path / demo.SEQUENTIAL_DIR)


def _cmd_models(args) -> int:
    for name in registry.names():
        print(f"{name:24s} {registry.get(name).description}")
    return 0


def _cmd_vehicles(args) -> int:
    if args.vehicle is None:
        t = catalog_table()
        print(f"{'name':14s} {'vehicle':42s} {'mass kg':>8s} {'engine kW':>9s} {'motor kW':>8s} {'battery kWh':>11s}"
              "  battery models  source")
        for r in t.itertuples():
            print(f"{r.name:14s} {r.vehicle:42s} {r.mass_kg:8.0f} {r.engine_kw:9.0f} {r.motor_kw:8.0f} "
                  f"{r.battery_kwh:11.3f}  {r.battery:14s}  {r.source}")
        return 0
    b = load_vehicle(args.vehicle)
    print(f"{b.name}: {b.plant.origin.source}")
    for r in b.table().itertuples():
        print(f"  {r.parameter:30s} {r.value!s:>14.14s}  {r.source}")
    print("  fits: " + ", ".join(f"{k} {v:.4g}" for k, v in b.fit.items()))
    return 0


def _check_export(args) -> None:
    rundir.check_output_file(args.out, EXPORT_SUFFIXES[args.format], what=f"--format {args.format} writes "
                             f"{EXPORT_CONTENT[args.format]}")
    registry.get(args.model)  # an unknown model is refused before anything is built


def _cmd_export(args) -> int:
    entry = registry.get(args.model)
    model = entry.build()
    path = export.export_model(model, args.format, args.out, name=args.model, indexed_form=entry.latex())
    print(f"wrote {args.format} of model '{args.model}' to {path}")
    return 0


# --------------------------------------------------------------------------------------------
# registration


@dataclass(frozen=True)
class Study:
    """A row of :data:`STUDIES`: a study module of the protocol (its ``Config`` and ``run``), its
    options, what is printed when it finishes, and its help."""

    module: ModuleType
    add_arguments: Callable[[argparse.ArgumentParser], object]
    say: Callable
    help: str
    description: str
    check: Callable | None = None
    #: a study with two forms (``joint`` and its fleet, ``--vehicles``): the config type of the options
    #: and the run of a config; default the module's ``Config`` and ``run``
    config_of: Callable | None = None
    run_of: Callable | None = None

    def config(self, args) -> protocol.StudyConfig:
        """The configuration of parsed options ``args``."""
        return (self.config_of(args) if self.config_of is not None else self.module.Config).from_args(args)

    def run(self, config):
        """The entry point that runs ``config``."""
        return self.run_of(config) if self.run_of is not None else self.module.run


def _joint_config(args):
    return joint_fleet.JointFleetConfig if args.vehicles is not None else joint.Config


def _joint_run(config):
    return joint_fleet.run if isinstance(config, joint_fleet.JointFleetConfig) else joint.run


#: The studies of the command line, in the order of ``hevptm --help``.
STUDIES = {
    "simulate": Study(
        simulate_cycle, simulate_cycle.add_simulate_arguments, _say_simulate,
        help="run a drive cycle through the baseline controllers and the plant",
        description="Run a speed trace through the constant-set-point A/C controller, the rule-based power split "
                    "and the plant at 1 s; write summary.json, timeseries.csv, timings.json and plots."),
    "cabin": Study(
        cabin, cabin.add_cabin_arguments, _say_cabin,
        help="Stage II: eco-cooling with the two-layer A/C MPC vs the constant set-point",
        description="Run the A/C controller (constant 26 °C set-point or the hierarchical MPC) in closed loop on a "
                    "speed trace with the rule-based power split; write summary.json, timeseries.csv and a Fig. "
                    "9-style plot."),
    "cabin-preview": Study(
        cabin_preview, cabin_preview.add_preview_curve_arguments, _say_cabin_preview,
        help="Stage II: the H-MPC without, with and with degraded speed previews beside the PI",
        description="Run the constant set-point PI and the two-layer A/C MPC with no speed preview (eta_AC "
                    "and the loads held), the exact preview, the Stage I plan as the preview (a trace CSV "
                    "with v_cmd_mps) and the exact preview degraded by noise and lag (data/ac_mpc.yaml, "
                    "ac_preview), each scored on the plant; write preview_curve.csv/.png and summary.json."),
    "powersplit": Study(
        powersplit, powersplit.add_powersplit_arguments, _say_powersplit,
        help="Stage III: power split by rule, DP, MILP or its relaxation",
        description="Optimize the engine/battery split for the loads of a speed trace (baseline A/C) by the "
                    "rule-based baseline, dynamic programming, the mixed-integer program or its continuous "
                    "relaxation; replay on the plant; --compare runs all."),
    "corridor": Study(
        corridor, corridor.add_corridor_arguments, _say_corridor,
        help="Stage I: eco-driving vehicles and baseline twins on the SUMO corridor",
        description="Release study vehicles into SUMO background traffic on the six-signal corridor; score each "
                    "vehicle's eco run against its baseline run (isolated design: the two runs differ only in that "
                    "vehicle's controller) on the plant; SUMO runs and scoring are Dask tasks (--workers, "
                    "--scheduler); write vehicles.csv, crossings.csv, summary.json (mean saving with its 95 % "
                    "bootstrap interval), traces and plots. Resumes a stopped run."),
    "attribution": Study(
        attribution, attribution.add_attribution_arguments, _say_attribution,
        help="where the saving comes from: information, control quality and the reference driver",
        description="Score the chain step by step against each twin driver (twin, gentle driving, + signal timing, "
                    "+ queue prediction, + eco-cooling without preview, + preview, + causal split, + DP foresight) "
                    "for a fleet and the main study's vehicle, on both batteries; write attribution.md, steps.csv, "
                    "vehicles.csv, summary.json and fig_waterfall.png."),
    "sweep": Study(
        sweep, sweep.add_sweep_arguments, _say_sweep,
        help="a grid of corridor studies (ranges, demand, seeds, controller options) as Dask tasks",
        description="Expand a sweep spec (YAML: fixed settings and a grid) into corridor studies, run every SUMO "
                    "run and scoring as a task (--workers N: a LocalCluster, default all cores; --scheduler: an "
                    "existing cluster); write results.parquet/.csv (one row per vehicle x scenario x seed), "
                    "summary.csv/.md with the mean saving and its 95 % bootstrap interval over seeds and vehicles, "
                    "and a figure per swept parameter. Resumes a stopped run unit by unit."),
    "sequential": Study(
        sequential, sequential.add_sequential_arguments, _say_sequential,
        help="the main study: stages I, II, III in sequence for one corridor vehicle",
        description="Drive one eco vehicle and its twin through the corridor, then score baseline, +eco speed, "
                    "+eco-cooling (H-MPC) and +DP power split on the plant. Saved traces and cases are reused only "
                    "for the same configuration (arguments, data files, code)."),
    "joint": Study(
        joint, joint.add_joint_arguments, _say_joint, config_of=_joint_config, run_of=_joint_run,
        help="joint speed + A/C + power split against the sequential chain, on both batteries",
        description="Solve speed, A/C and power split in one model and the sequential chain on the same task (a "
                    "drive-cycle window, or the main study's corridor vehicle; --vehicles N: the corridor study's "
                    "first N vehicles, or a network study's with --net, each vehicle a resumable task on the engine: "
                    "--workers, --scheduler), replay both on the plant, decompose the gap by coupling; write "
                    "summary.json, comparison.md, figures."),
    "reference": Study(
        reference, reference.add_reference_arguments, _say_reference,
        help="a global DP reference of speed + power split on single approaches of the corridor",
        description="On every link between two stop bars of the corridor study's first vehicles, solve a DP over "
                    "(time, position, speed, SOC) with the A/C plan held, on two grids, and compare the sequential "
                    "chain, the joint NLP and the coordinated chain with it, all scored on the plant; write "
                    "approaches.csv, summary.json, reference.md, reference.png."),
    "solvers": Study(
        solvers, solvers.add_solvers_arguments, _say_solvers,
        help="compare formulations and solvers of every stage, scored by the plant",
        description="Run one scenario per stage through every formulation x solver that applies; replay each "
                    "result on the plant; write table.csv, table.md, solvers.png."),
    "demo": Study(
        demo, engines.add_engine_arguments, _say_demo,
        help="run the main study on the built-in data",
        description="Run the baseline on UDDS (OUT/udds_baseline) and the main study (OUT/sequential) on the "
                    "built-in data; a re-run reuses what is still valid."),
    "reproduce": Study(
        reproduce, reproduce.add_reproduce_arguments, _say_reproduce,
        run_of=lambda config: reproduce.runner_of(main, command_options),
        help="run every study behind the README's figures; write report.md and numbers.json",
        description="Run the studies behind the README's tables (baselines, the main study on both "
                    "batteries, the corridor designs and ranges, the sweep, eco-cooling, the solver and "
                    "the joint comparisons) at the sizes of a profile (data/reproduce/profiles.yaml), each "
                    "run a unit on the engine (--workers, --scheduler); write report.md (every table and "
                    "figure with its command, configuration key, machine and load) and numbers.json "
                    "(every headline figure by a stable key). Resumes a stopped run unit by unit."),
}


def _run_study(args) -> int:
    """The handler of every study: ``run(config, rd, engine)`` on the study's engine, then its lines."""
    study = STUDIES[args.command]
    engine = engines.from_args(args) if "workers" in vars(args) else contextlib.nullcontext(engines.Engine())
    with engine as eng:
        summary = study.run(args.config)(args.config, args.rundir, eng)
    study.say(summary, args.config, args.rundir.path, args.rundir.work)
    return 0


@functools.lru_cache(maxsize=None)
def command_options(command: str) -> frozenset:
    """The option names (without the leading dashes) that ``hevptm COMMAND`` takes."""
    sub = next(a for a in build_parser()._subparsers._group_actions if isinstance(a, argparse._SubParsersAction))
    return frozenset(o[2:] for o in sub.choices[command]._option_string_actions if o.startswith("--"))


def add_command(sub, name: str, func, add_arguments=None, *, help: str, description: str, output: str | None = "dir",
                config=None, check=None) -> argparse.ArgumentParser:
    """Register subcommand ``name``.

    Parameters
    ----------
    sub : the ``add_subparsers()`` object of :func:`build_parser`
    func : callable
        ``func(args) -> int``, the handler (exit code 0 on success).
    add_arguments : callable, optional
        ``add_arguments(parser)`` adds the command's options (the study's ``add_*_arguments``).
    output : {"dir", "file", None}
        What ``--out`` names (a required ``--out`` is added unless ``add_arguments`` added one);
        ``"dir"`` runs the handler inside a run directory.
    config : callable, optional
        For ``output="dir"``: ``config(args)``, the study's configuration
        (:class:`~hevptm.studies.protocol.StudyConfig`) built from the options before anything is
        computed (``args.config``); its ``RESUMABLE`` says whether the run writes into the directory
        unit by unit or is staged.
    check : callable, optional
        ``check(args)``, more checks before anything is computed (raise ``ValueError`` to refuse).
    """
    p = sub.add_parser(name, help=help, description=description)
    if add_arguments is not None:
        add_arguments(p)
    if output is not None and "--out" not in p._option_string_actions:
        p.add_argument("--out", required=True, type=str,
                       help="output directory" if output == "dir" else "output file")
    p.set_defaults(func=func, output=output, config_of=config, check=check)
    return p


def _add_export_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--model", required=True, help="model name (see `hevptm models`)")
    p.add_argument("--format", required=True, choices=export.FORMATS)


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(prog="hevptm", description=(
        "Workbench for sequential and joint optimization of speed, cabin thermal load and power split "
        "of connected hybrid-electric vehicles."))
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    for name, st in STUDIES.items():
        add_command(sub, name, _run_study, st.add_arguments, help=st.help, description=st.description,
                    config=st.config, check=st.check)
    add_command(sub, "export", _cmd_export, _add_export_arguments, output="file", check=_check_export,
                help="export an algebraic model for review",
                description="Write a model of the workbench for a small default scenario as NL (.nl), LP (.lp), "
                            "GAMS (.gms), MPS (.mps), LaTeX (.tex, compact indexed form) or a Markdown summary "
                            "(.md); the file's extension must match --format.")
    add_command(sub, "vehicles", _cmd_vehicles,
                lambda p: p.add_argument("vehicle", nargs="?", default=None, help=f"show one: {VEHICLE_HELP}"),
                output=None, help="list the hybrids available for --vehicle, or show one's parameters and sources",
                description="Without an argument: the hybrids the workbench ships (name, source, mass, engine and "
                            "motor power, battery energy). With one: every plant value built from it, with the "
                            "file and field it came from, and the errors of the engine and motor fits.")
    add_command(sub, "models", _cmd_models, output=None, help="list the models that can be exported",
                description="List the registered algebraic models.")
    return parser


# --------------------------------------------------------------------------------------------
# running a command and reporting failures


class _Failed(Exception):
    """A handler returned a non-zero exit code (nothing is committed)."""

    def __init__(self, code: int):
        super().__init__(code)
        self.code = code


def _run(args) -> int:
    if "workers" in vars(args):  # before anything is computed (demo runs its baseline first)
        engines.check_engine_options(args.workers, args.scheduler)
    if args.check is not None:
        args.check(args)
    if args.output == "file":
        args.out = rundir.check_output_file(args.out)
    if args.output != "dir":
        return args.func(args)
    args.config = args.config_of(args)  # validated before anything is computed
    key, staged = args.config.key_dict(), not args.config.RESUMABLE
    with rundir.open_run(args.out, args.command, config=key, files=protocol.input_files(key), staged=staged) as rd:
        args.rundir = rd
        code = args.func(args)
        if code:
            raise _Failed(code)
    return 0


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def describe_error(exc: BaseException) -> tuple[str, int]:
    """The one-line message and exit code for a failure (2: bad input, 1: the run failed)."""
    if isinstance(exc, OSError):
        where = exc.filename or "(unknown file)"
        if exc.errno in (errno.ENOSPC, errno.EDQUOT):
            return (f"no space left on the device writing {where}; free some space or choose another --out, then "
                    "re-run (files are written whole or not at all)", 1)
        if exc.errno == errno.EROFS:
            return f"{where} is on a read-only file system; choose a writable --out", 2
        if exc.errno in (errno.EACCES, errno.EPERM):
            return f"permission denied: {where}; choose a location you can write (--out) or read", 2
        if exc.errno in _RUN_ERRNOS:
            return f"{exc.strerror}: {where}; re-run once the problem is fixed", 1
        return f"{exc.strerror or type(exc).__name__}: {where}", 2
    if isinstance(exc, KeyError):
        return _one_line(exc.args[0] if exc.args else exc), 2
    if isinstance(exc, (CorridorRunFailed, RunFailed)):  # the run failed (every corridor batch gridlocked, a
        # study of reproduce failed): the message says what to do
        return _one_line(exc), 1
    if isinstance(exc, (ValueError, ParameterError)):
        return _one_line(exc), 2
    return (f"{type(exc).__name__}: {_one_line(exc)} (the run failed; set HEVPTM_TRACEBACK=1 to see where)", 1)


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit code (0 success, 1 failed run, 2 bad input)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return _run(args)
    except _Failed as f:
        return f.code
    except KeyboardInterrupt:
        print(f"hevptm {args.command}: interrupted; finished units are kept, re-run the same command to resume",
              file=sys.stderr)
        return 130
    except Exception as exc:  # every failure ends in one line, see describe_error
        if os.environ.get("HEVPTM_TRACEBACK"):
            raise
        msg, code = describe_error(exc)
        print(f"hevptm {args.command}: error: {msg}", file=sys.stderr)
        return code


if __name__ == "__main__":
    sys.exit(main())
