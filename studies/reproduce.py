"""Every study behind the README's figures, by one command: ``hevptm reproduce``.

``hevptm reproduce --out DIR [--profile quick|full] [--only STUDY ...] [--workers N | --scheduler ADDRESS]``
runs the *runs* of a profile (``data/reproduce/profiles.yaml``: study → run → the options of the
study's command, each with its unit and source) as units on the engine
(:func:`~hevptm.studies.engine.run_units`): each run is one task that runs its study's command into
``DIR/<study>/<run>/`` (its own run directory, resumable as that command is) and reads its headline
figures back from the files it wrote.  A unit is keyed by the command's arguments, the contents of
its input files, the data files and the code version, so a re-run of ``reproduce`` reuses every run
whose key still matches and recomputes the others.  It writes

==================  ==============================================================================
``numbers.json``    every headline figure by a stable key ``<study>.<run>.<figure>`` (e.g.
                    ``baseline.udds-eq3.fuel_g``), byte-identical between runs of one configuration
``report.md``       per run: the command that produced it, its configuration key (from its
                    ``.hevptm/run.json``), where it ran and the load there, its figures, its tables
                    and figures as the study wrote them
``timings.json``    wall and CPU time of every run, the load averages around it, the host
``units/``          one record per finished run (its figures, command, key) and its timings
==================  ==============================================================================

The registry
------------
A study is registered once (:func:`register`) with the command that runs it, the function that
reads its figures from its output directory and the tables and figures the report shows; its runs
and their sizes live in ``data/reproduce/profiles.yaml``.  Adding a study is a few lines::

    register(Study("attribution", "attribution", "Attribution of the savings",
                   extract=lambda d: _json_fields(d / "summary.json", ("saving_pct", ...)),
                   tables=("summary.md",)))

plus its runs in the profiles.  Each run goes through the study's command-line entry point in this
process or on a worker (``hevptm.studies.cli.main``, handed in by the CLI), so the report's command
is exactly what produced the directory; its inner engine is serial (``--workers 1``): the runs are
the tasks that ``--workers`` / ``--scheduler`` spread.  With ``--scheduler`` the workers must see
``DIR`` (a shared file system).
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import math
import os
import platform
import re
import resource
import shlex
import socket
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, ClassVar, Iterable, Mapping

import pandas as pd
import yaml

from hevptm.formulations.params import choice

from . import engine as engines
from . import io, progress, rundir
from .protocol import StudyConfig, Summary

__all__ = ["Config", "run", "Study", "Run", "ReproduceError", "RunFailed", "register", "registry", "load_profiles",
           "add_reproduce_arguments", "run_reproduce", "PROFILES_FILE", "PROFILES"]

#: The profiles' runs and sizes (a file of ``data/``).
PROFILES_FILE = "reproduce/profiles.yaml"
PROFILES = ("quick", "full")
#: Figures a key may hold: ``<study>.<run>.<figure>[.<figure>...]`` of these characters.
_KEY = re.compile(r"^[A-Za-z0-9_=.+-]+$")


class ReproduceError(ValueError):
    """A profile or an option is malformed (naming the file and the field)."""


class RunFailed(RuntimeError):
    """A run's command failed (naming its command; its own one-line error was printed before)."""


# --------------------------------------------------------------------------------------------
# the registry of studies


@dataclass(frozen=True)
class Study:
    """A study whose figures the README prints.

    Attributes
    ----------
    name : str
        Its name in the profiles and in ``numbers.json``.
    command : str
        The ``hevptm`` command that runs it.
    title : str
        Its heading in the report (the README section it feeds).
    extract : callable
        ``extract(out_dir) -> {figure: number}``: its headline figures, read from the files its
        command wrote (a figure's name may hold dots: ``eco.energy_equiv_mj``).
    tables : tuple of str
        Markdown files of its output directory shown in the report.
    figures : tuple of str
        Glob patterns (relative to its output directory) of the figures shown in the report.
    """

    name: str
    command: str
    title: str
    extract: Callable[[Path], dict]
    tables: tuple = ()
    figures: tuple = ("*.png",)


_REGISTRY: dict[str, Study] = {}


def register(study: Study) -> Study:
    """Add ``study`` to the registry (its runs are then read from the profiles)."""
    _REGISTRY[study.name] = study
    return study


def registry() -> dict[str, Study]:
    """The registered studies, by name."""
    return dict(_REGISTRY)


# --------------------------------------------------------------------------------------------
# reading a study's figures


def _number(x):
    """A finite number (bools as they are), or None for blanks, NaN and text."""
    if isinstance(x, bool):
        return x
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        return None if isinstance(x, float) and not math.isfinite(x) else x
    try:
        v = float(x)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def _pick(doc: Mapping, fields: Iterable[str], prefix: str = "") -> dict:
    """``{prefix + f: doc[f]}`` for the fields that are numbers (dotted fields reach into mappings)."""
    out = {}
    for f in fields:
        v = doc
        for part in f.split("."):
            v = v.get(part) if isinstance(v, Mapping) else None
        n = _number(v)
        if n is not None:
            out[prefix + f] = n
    return out


def _slug(text) -> str:
    return re.sub(r"_+", "_", re.sub(r"[^A-Za-z0-9=.+-]+", "_", str(text).strip().lower())).strip("_")


def _rows(df: pd.DataFrame, key: Callable[[pd.Series], str], fields: Iterable[str]) -> dict:
    out: dict = {}
    for _, r in df.iterrows():
        out.update(_pick(r.to_dict(), fields, prefix=f"{key(r)}."))
    return out


SIMULATE_FIELDS = ("fuel_g", "soc_end_pct", "energy_equiv_mj", "fuel_economy_mpg", "ac_energy_mj", "mean_cabin_c",
                   "distance_m", "duration_s")
STAGE_FIELDS = ("fuel_g", "soc_end_pct", "energy_equiv_mj", "ac_energy_mj", "mean_cabin_c", "energy_saving_pct",
                "energy_saving_marginal_pct", "fuel_saving_pct")
CABIN_FIELDS = ("ac_energy_mj", "energy_equiv_mj", "mean_cabin_after_cooldown_c", "comfort_violation_c_s",
                "ac_energy_saving_pct", "energy_saving_pct", "baseline_ac_energy_mj", "baseline_energy_equiv_mj",
                "baseline_mean_cabin_after_cooldown_c", "baseline_comfort_violation_c_s", "failed_solves")
CORRIDOR_FIELDS = ("vehicles", "mean_saving_pct", "mean_saving_ci95_lo_pct", "mean_saving_ci95_hi_pct",
                   "median_saving_pct", "min_saving_pct", "max_saving_pct", "n_negative", "mean_stops_baseline",
                   "mean_stops_eco", "vehicles_more_stops", "eco_red_crossings", "mean_travel_time_change_pct",
                   "mean_fuel_saving_pct")
RANGE_FIELDS = ("vehicles", "mean_saving_pct", "mean_saving_ci95_lo_pct", "mean_saving_ci95_hi_pct",
                "median_saving_pct", "min_saving_pct", "n_negative", "stops_twin", "stops_eco", "vehicles_more_stops",
                "eco_red_crossings", "travel_time_change_pct", "failed_vehicles")
SWEEP_FIELDS = ("vehicles", "seeds", "mean_saving_pct", "mean_saving_ci95_lo_pct", "mean_saving_ci95_hi_pct",
                "median_saving_pct", "min_saving_pct", "max_saving_pct", "n_negative", "mean_stops_baseline",
                "mean_stops_eco", "vehicles_more_stops", "mean_travel_time_change_pct", "failed_vehicles")
SOLVER_FIELDS = ("objective", "replay_energy_mj", "soc_end_pct", "vs_dp_pct", "iterations")
JOINT_FIELDS = ("sequential_energy_mj", "joint_energy_mj", "coupled_energy_mj", "decomposition_best_energy_mj",
                "coordinated_energy_mj", "coordinated_gap_recovered_pct", "sequential_gap_pct",
                "sequential_gap_marginal_pct", "joint_replay_ok", "joint.soc_end_pct", "sequential.soc_end_pct",
                "joint.comfort_max_excess_c", "planned.sequential_gap_pct", "candidates_energy_mj.refined",
                "joint_relaxation_mismatch_mj", "refinement.final_mismatch_mj", "refinement.rounds",
                "coordinated.rounds")

JOINT_FLEET_FIELDS = ("vehicles", "gap_pct.mean", "planned_gap_pct.mean", "decomposition_best_gap_pct.mean",
                      "vehicles_joint_loses", "vehicles_returned_sequential", "coordinated_share_pooled_pct")
ATTRIBUTION_FIELDS = ("energy_mj", "saving_pct", "increment_pct_points", "ci95_lo", "ci95_hi")
PREVIEW_FIELDS = ("preview_error_mps", "ac_energy_mj", "ac_energy_saving_pct", "mean_cabin_after_cooldown_c",
                  "comfort_violation_after_cooldown_c_s", "failed_solves")
REFERENCE_FIELDS = ("rows", "grid_error_pct.mean", "sequential_to_reference_pct.mean", "joint_to_reference_pct.mean",
                    "coordinated_to_reference_pct.mean", "sequential_beats_reference", "joint_beats_reference",
                    "coordinated_beats_reference")
APPROACH_FIELDS = ("duration_s", "distance_m", "reference_coarse_mj", "reference_fine_mj", "reference_finest_mj",
                   "sequential_mj", "joint_mj", "coordinated_mj", "coarse_minus_fine_pct", "grid_error_pct",
                   "sequential_to_reference_pct", "joint_to_reference_pct", "coordinated_to_reference_pct")


def _extract_simulate(d: Path) -> dict:
    return _pick(io.read_json(d / "summary.json", "simulate summary"), SIMULATE_FIELDS)


def _extract_sequential(d: Path) -> dict:
    out = _rows(io.read_csv(d / "stages.csv", "sequential table"), lambda r: r["case"], STAGE_FIELDS)
    out.update(_pick(io.read_json(d / "summary.json", "sequential summary"),
                     ("eco_cooling_increment_pct", "power_split_increment_pct")))
    return out


def _extract_cabin(d: Path) -> dict:
    return _pick(io.read_json(d / "summary.json", "cabin summary"), CABIN_FIELDS)


def _extract_corridor(d: Path) -> dict:
    return _pick(io.read_json(d / "summary.json", "corridor summary"), CORRIDOR_FIELDS)


def _extract_ranges(d: Path) -> dict:
    return _rows(io.read_csv(d / "ranges.csv", "corridor ranges"),
                 lambda r: f"{r['twin_driver']}_{float(r['comm_range_m']):g}m", RANGE_FIELDS)


def _extract_sweep(d: Path) -> dict:
    return _rows(io.read_csv(d / "summary.csv", "sweep summary"), lambda r: _slug(r["scenario"]), SWEEP_FIELDS)


def _extract_solvers(d: Path) -> dict:
    return _rows(io.read_csv(d / "table.csv", "solver table"),
                 lambda r: f"{r['stage']}.{_slug(r['formulation'])}.{_slug(r['solver'])}", SOLVER_FIELDS)


def _extract_joint(d: Path) -> dict:
    if (d / "fleet_summary.json").is_file():   # joint --source corridor --vehicles N
        s = io.read_json(d / "fleet_summary.json", "joint fleet summary")
        out = _pick(s, ("vehicles", "failed"))
        for b, r in sorted(s["batteries"].items()):
            out.update(_pick(r, JOINT_FLEET_FIELDS, prefix=f"{b}."))
        return out
    s = io.read_json(d / "summary.json", "joint summary")
    out = {}
    for b, r in sorted(s["batteries"].items()):
        out.update(_pick(r, JOINT_FIELDS, prefix=f"{b}."))
    return out


def _extract_information(d: Path) -> dict:
    return _rows(io.read_csv(d / "ranges.csv", "corridor information levels"),
                 lambda r: f"{r['twin_driver']}_{r['info']}", RANGE_FIELDS)


def _extract_attribution(d: Path) -> dict:
    out = _pick(io.read_json(d / "summary.json", "attribution summary"), ("vehicles", "dp_check_violations"))
    out.update(_rows(io.read_csv(d / "steps.csv", "attribution steps"),
                     lambda r: f"{_slug(r['set'])}.{r['battery']}.{r['twin_driver']}.{_slug(r['name'])}",
                     ATTRIBUTION_FIELDS))
    return out


def _extract_cabin_preview(d: Path) -> dict:
    s = io.read_json(d / "summary.json", "cabin-preview summary")
    out = _pick(s, ("baseline_ac_energy_mj", "no_preview_between_pi_and_exact", "saving_split_pct_points.control_quality",
                    "saving_split_pct_points.preview", "saving_split_pct_points.total"))
    out.update(_rows(io.read_csv(d / "preview_curve.csv", "preview curve"), lambda r: _slug(r["run"]), PREVIEW_FIELDS))
    return out


def _extract_reference(d: Path) -> dict:
    s = io.read_json(d / "summary.json", "reference summary")
    out = _pick(s, ("approaches",))
    out["failed_vehicles"] = len(s.get("failed_vehicles") or {})
    for b, r in sorted(s["batteries"].items()):
        out.update(_pick(r, REFERENCE_FIELDS, prefix=f"{b}."))
    if s.get("approaches"):  # approaches.csv: one row per approach and battery
        out.update(_rows(io.read_csv(d / "approaches.csv", "reference approaches"),
                         lambda r: f"{r['battery']}.{r['vehicle_id']}_{int(r['approach'])}", APPROACH_FIELDS))
    return out


register(Study("baseline", "simulate", "Baselines and fuel economy (and the two battery models)", _extract_simulate))
register(Study("main", "sequential", "The main study", _extract_sequential, tables=("stages.md",)))
register(Study("cabin", "cabin", "Eco-cooling (Stage II): the H-MPC against the constant set-point", _extract_cabin))
register(Study("corridor", "corridor", "The corridor study: designs", _extract_corridor, tables=("report.md",)))
register(Study("ranges", "corridor", "The corridor study: communication ranges and twin drivers", _extract_ranges,
               tables=("ranges.md",), figures=("fig_ranges.png",)))
register(Study("sweep", "sweep", "Sweeps", _extract_sweep, tables=("summary.md",), figures=("fig_*.png",)))
register(Study("solvers", "solvers", "Solver comparison", _extract_solvers, tables=("table.md",)))
register(Study("joint", "joint", "Joint vs sequential", _extract_joint, tables=("comparison.md", "fleet.md")))
register(Study("information", "corridor", "The corridor study: information levels and twin drivers",
               _extract_information, tables=("ranges.md",), figures=("fig_ranges.png",)))
register(Study("attribution", "attribution", "Where the saving comes from", _extract_attribution,
               tables=("attribution.md",), figures=("fig_waterfall.png",)))
register(Study("cabin_preview", "cabin-preview", "Stage II without, with and with a degraded speed preview",
               _extract_cabin_preview, figures=("preview_curve.png",)))
register(Study("reference", "reference", "A global reference on single approaches", _extract_reference,
               tables=("reference.md",), figures=("reference.png",)))


# --------------------------------------------------------------------------------------------
# profiles


@dataclass(frozen=True)
class Run:
    """One run of a profile: a registered study's command with its options.

    Attributes
    ----------
    study, name : str
        The study and the run's name (``numbers.json`` keys start ``<study>.<name>.``).
    options : tuple of (str, value)
        The command's options without their dashes, in the profile's order; a value is a string, a
        number, a list of them or ``True`` (a flag).
    """

    study: str
    name: str
    options: tuple = field(default_factory=tuple)

    @property
    def unit(self) -> str:
        return f"{self.study}/{self.name}"

    @property
    def command(self) -> str:
        return _REGISTRY[self.study].command

    def argv(self, out: Path, extra: Iterable[str] = (), root: Path | None = None) -> list[str]:
        """The command line (without ``hevptm``) that writes this run into ``out``; a value
        ``@out/PATH`` names ``root / PATH`` (a folder of the reproduce run that several runs share,
        e.g. the store of saved corridor vehicles; kept as written without ``root``, as in the key)."""
        argv = [self.command]
        for opt, value in self.options:
            flag = f"--{opt}"
            if value is True:
                argv.append(flag)
            elif isinstance(value, (list, tuple)):
                argv += [flag, *(_arg(v, root) for v in value)]
            else:
                argv += [flag, _arg(value, root)]
        return argv + list(extra) + ["--out", str(out)]

    def input_files(self) -> list[Path]:
        vals = [v for _, v in self.options for v in (v if isinstance(v, (list, tuple)) else [v])]
        return [Path(v) for v in vals if isinstance(v, str) and Path(v).is_file()]


#: A profile value naming a folder of the reproduce run's own directory (:meth:`Run.argv`).
OUT_PREFIX = "@out/"


def _arg(v, root: Path | None = None) -> str:
    if isinstance(v, str) and v.startswith(OUT_PREFIX) and root is not None:
        return str(Path(root) / v[len(OUT_PREFIX):])
    return f"{v:g}" if isinstance(v, float) else str(v)


def _data_path(value, where: str):
    """A ``data/...`` string resolved against the installed data directory."""
    if isinstance(value, str) and value.startswith("data/"):
        p = rundir.data_dir() / value[len("data/"):]
        if not p.is_file():
            raise ReproduceError(f"{where}: {value} is not a file of the data directory ({rundir.data_dir()})")
        return str(p)
    return value


def load_profiles(path: str | Path | None = None, options_of: Callable[[str], set] | None = None) -> dict[str, list[Run]]:
    """The runs of every profile in ``path`` (default ``data/reproduce/profiles.yaml``).

    Parameters
    ----------
    options_of : callable, optional
        ``options_of(command) -> set of option names`` (without dashes): an option the command does
        not take is refused.

    Raises
    ------
    ReproduceError
        Naming the file and the field: an unknown profile or study, a run or option that is not a
        ``{value, unit, source}`` entry, an option the command does not take, a missing data file.
    """
    p = Path(path) if path is not None else rundir.data_dir() / PROFILES_FILE
    try:
        doc = yaml.safe_load(p.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise ReproduceError(f"{p}: cannot be read as YAML ({' '.join(str(exc).split())})") from None
    if not isinstance(doc, dict) or set(doc) - set(PROFILES):
        raise ReproduceError(f"{p}: expected the profiles {list(PROFILES)} at the top level, got "
                             f"{sorted(doc) if isinstance(doc, dict) else type(doc).__name__}")
    out: dict[str, list[Run]] = {}
    for prof, studies in doc.items():
        runs = []
        for study, named in (studies or {}).items():
            where = f"{p.name}: {prof}.{study}"
            if study not in _REGISTRY:
                raise ReproduceError(f"{where}: unknown study; registered: {sorted(_REGISTRY)}")
            if not isinstance(named, dict) or not named:
                raise ReproduceError(f"{where}: expected runs (run name: its options)")
            allowed = options_of(_REGISTRY[study].command) if options_of is not None else None
            for name, opts in named.items():
                w = f"{where}.{name}"
                if not _KEY.match(str(name)) or "." in str(name):
                    raise ReproduceError(f"{w}: a run's name may hold letters, digits, '_', '-', '+', '=' only")
                items = []
                for opt, entry in (opts or {}).items():
                    if not isinstance(entry, dict) or set(entry) != {"value", "unit", "source"}:
                        raise ReproduceError(f"{w}.{opt}: expected {{value, unit, source}}")
                    if opt in ("out", "workers", "scheduler", "quiet"):
                        raise ReproduceError(f"{w}.{opt}: set by hevptm reproduce, not by a profile")
                    if allowed is not None and opt not in allowed:
                        raise ReproduceError(f"{w}.{opt}: `hevptm {_REGISTRY[study].command}` has no option --{opt}")
                    v = entry["value"]
                    if v is False or v is None:
                        raise ReproduceError(f"{w}.{opt}: a flag is `true`; leave an option out to use its default")
                    v = [_data_path(x, f"{w}.{opt}") for x in v] if isinstance(v, list) else _data_path(v, f"{w}.{opt}")
                    items.append((str(opt), v))
                runs.append(Run(study, str(name), tuple(items)))
        out[prof] = runs
    return out


# --------------------------------------------------------------------------------------------
# one run, as a task


def _machine() -> dict:
    model = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"host": socket.gethostname(), "cores": os.cpu_count(), "cpu": model or platform.processor(),
            "python": platform.python_version(), "system": f"{platform.system()} {platform.release()}"}


def _cpu_s() -> float:
    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def run_one(runner: Callable[[list[str]], int], study: str, argv: list[str], out: str) -> dict:
    """Run one study's command (``runner(argv)``, the CLI's entry point) into ``out`` and read its figures.

    Returns its record: ``numbers``, the ``command``, the ``config_key`` of its run directory, and
    ``timings`` (wall and CPU time, the load averages before and after, where it ran); or, if the
    command failed (its one-line error is then on stderr), ``{"failed": message}`` — returned, not
    raised, so that a worker logs no traceback; :func:`run_reproduce` raises :class:`RunFailed`.
    """
    t0, c0, load0 = time.perf_counter(), _cpu_s(), os.getloadavg()
    started = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())
    code = runner(list(argv))
    if code != 0:
        return {"failed": f"`hevptm {shlex.join(argv)}` failed (exit code {code}; its error is above); the runs "
                          f"finished so far are kept, re-run to resume"}
    wall, cpu, load1 = time.perf_counter() - t0, _cpu_s() - c0, os.getloadavg()
    d = Path(out)
    marker = io.read_json(d / rundir.META_DIR / "run.json", "run marker")
    numbers = {k: v for k, v in _REGISTRY[study].extract(d).items()}
    return {"numbers": numbers, "command": "hevptm " + shlex.join(argv), "config_key": marker.get("key"),
            "code_version": marker.get("code_version"), "data_version": marker.get("data_version"),
            "timings": {"wall_s": wall, "cpu_s": cpu, "started_utc": started, "load_before": list(load0),
                        "load_after": list(load1), "pid": os.getpid(), **_machine()}}


# --------------------------------------------------------------------------------------------
# the command


@dataclass(frozen=True)
class Config(StudyConfig):
    """Options of ``hevptm reproduce`` (see :func:`add_reproduce_arguments`): the profile, the studies
    of it to run (``only``; default all) and the profiles file (default ``data/reproduce/profiles.yaml``).
    ``workers`` and ``scheduler`` say where the runs compute (the engine), not what they compute."""

    COMMAND: ClassVar[str] = "reproduce"
    RESUMABLE: ClassVar[bool] = True
    RUN_OPTIONS: ClassVar[tuple] = ("workers", "scheduler", "quiet")
    profile: str = choice(PROFILES, "the sizes of the runs", default="quick")
    only: tuple | None = None
    profiles: str | None = None
    workers: int | None = None
    scheduler: str | None = None
    quiet: bool = False

    def command_line(self, out) -> str:
        """The ``hevptm reproduce`` command line of this configuration writing into ``out``."""
        argv = ["reproduce", "--profile", self.profile] + (["--only", *self.only] if self.only else []) + \
            (["--profiles", self.profiles] if self.profiles else []) + \
            (["--workers", str(self.workers)] if self.workers is not None else []) + \
            (["--scheduler", self.scheduler] if self.scheduler else []) + ["--out", str(out)]
        return "hevptm " + " ".join(argv)


def add_reproduce_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--profile", choices=PROFILES, default="quick",
                        help="quick: the same pipeline with small sizes (minutes); full: the README's figures "
                             "(hours); sizes in data/reproduce/profiles.yaml (default quick)")
    parser.add_argument("--only", nargs="+", default=None, metavar="STUDY",
                        help=f"run only these studies of the profile (of {', '.join(_REGISTRY)}); the report and "
                             "numbers.json hold every run of the profile finished so far")
    parser.add_argument("--profiles", default=None, metavar="FILE.yaml",
                        help="another profiles file (default data/reproduce/profiles.yaml)")
    engines.add_engine_arguments(parser)


def _load_record(d: Path, unit: str) -> dict | None:
    try:
        rec = io.read_json(d / "units" / f"{unit}.json", "reproduce unit")
        rec["timings"] = io.read_json(d / "units" / f"{unit}.timings.json", "reproduce unit timings")
        return rec
    except FileNotFoundError:
        return None
    except io.ResultFileError as exc:
        print(f"  reproduce: {exc.args[0].split(';')[0]}; recomputing it", flush=True)
        return None


def _save_record(d: Path, unit: str, rec: dict) -> list[Path]:
    if "failed" in rec:
        raise RunFailed(rec["failed"])
    rec = dict(rec)
    timings = rec.pop("timings")
    return [io.write_json(d / "units" / f"{unit}.timings.json", timings),
            io.write_json(d / "units" / f"{unit}.json", rec)]


def numbers_of(records: Mapping[str, dict]) -> dict:
    """``{<study>.<run>.<figure>: value}`` of the finished runs, sorted by key."""
    out = {}
    for unit, rec in records.items():
        for k, v in rec["numbers"].items():
            out[f"{unit.replace('/', '.')}.{k}"] = v
    return dict(sorted(out.items()))


def run(config: Config, rd: rundir.RunDir, engine: engines.Engine, runner: Callable[[list[str]], int] | None = None,
        options_of: Callable[[str], set] | None = None) -> Summary:
    """The profile of ``config`` into ``rd`` on ``engine`` (the study protocol,
    :mod:`~hevptm.studies.protocol`); ``runner`` and ``options_of`` as :func:`run_reproduce`, by
    default the command line's (:func:`hevptm.studies.cli.main`, :func:`~hevptm.studies.cli.command_options`)."""
    if runner is None or options_of is None:
        from . import cli  # the command line imports this module: its entry point is imported when a run starts
        runner, options_of = runner or cli.main, options_of or cli.command_options
    return Summary(run_reproduce(config, rd, runner, options_of, config.command_line(rd.path), engine))


def runner_of(runner: Callable[[list[str]], int], options_of: Callable[[str], set]) -> Callable:
    """:func:`run` with the command line's ``runner`` and ``options_of`` bound (the CLI's table)."""
    return functools.partial(run, runner=runner, options_of=options_of)


def run_reproduce(args, rd: rundir.RunDir, runner: Callable[[list[str]], int], options_of: Callable[[str], set],
                  command: str = "", engine: engines.Engine | None = None) -> dict:
    """Run the profile ``args.profile`` into the open run directory ``rd``; write ``numbers.json``,
    ``report.md`` and ``timings.json``; return ``{"numbers", "runs", "missing", "wall_s"}``.

    Parameters
    ----------
    args : Config or namespace
        ``profile``, ``only``, ``profiles``, ``quiet`` (and ``workers``, ``scheduler`` without ``engine``).
    runner : callable
        ``runner(argv) -> exit code`` runs one ``hevptm`` command (the CLI's ``main``).
    options_of : callable
        ``options_of(command) -> set`` of its option names without dashes (from the CLI's parser).
    command : str
        This run's own command line, for the report.
    engine : Engine, optional
        Where the runs compute (default: the engine of ``args.workers`` / ``args.scheduler``).
    """
    profiles = load_profiles(args.profiles, options_of=options_of)
    runs = profiles.get(args.profile, [])
    if not runs:
        raise ReproduceError(f"--profile {args.profile}: no runs in the profiles file")
    only = set(args.only or [])
    unknown = only - {r.study for r in runs}
    if unknown:
        raise ReproduceError(f"--only {' '.join(sorted(unknown))}: not a study of profile {args.profile} "
                             f"(its studies: {', '.join(dict.fromkeys(r.study for r in runs))})")
    rd.check_arguments({"profile": args.profile}, what="reproduce run")
    quiet = bool(getattr(args, "quiet", False))
    out = rd.path
    t0 = time.perf_counter()
    units, keys = [], {}
    for r in runs:
        d = out / r.study / r.name
        taken = options_of(r.command)
        extra = (["--quiet"] if "quiet" in taken else []) + (["--workers", "1"] if "workers" in taken else [])
        argv = r.argv(d, extra, root=out)
        # keyed by the command as the profile writes it: a shared folder (@out/...) wherever the run directory is
        key = rd.unit_key(r.unit, r.argv(d, extra)[:-2], [rundir.file_digest(f) for f in r.input_files()])
        keys[r.unit] = key
        if not only or r.study in only:
            units.append(engines.Unit(r.unit, key, run_one, (runner, r.study, argv, str(d))))

    def started(unit, stale):
        progress.say(f"reproduce: {unit} ..." + (" (the saved one was made by another configuration)" if stale else ""),
                     quiet=quiet)

    def finished(unit, rec, reused):
        t = rec["timings"]
        progress.say(f"reproduce: {unit} " + ("reused" if reused else f"done in {t['wall_s']:.0f} s"), quiet=quiet)

    with contextlib.nullcontext(engine) if engine is not None else \
            engines.from_args({"workers": args.workers, "scheduler": args.scheduler}) as eng:
        done = engines.run_units(rd, eng, units, save=lambda u, rec: _save_record(out, u, rec),
                                 load=lambda u: _load_record(out, u), desc="reproduce", quiet=quiet,
                                 on_start=started, on_done=finished)
        engine_desc = eng.description
    for r in runs:  # runs of the profile not selected by --only: shown if finished earlier
        if r.unit not in done and rd.unit_done(r.unit, keys[r.unit]):
            rec = _load_record(out, r.unit)
            if rec is not None:
                done[r.unit] = rec
    records = {r.unit: done[r.unit] for r in runs if r.unit in done}
    missing = [r.unit for r in runs if r.unit not in done]
    numbers = numbers_of(records)
    wall = time.perf_counter() - t0
    io.write_json(out / "numbers.json", {"profile": args.profile, "runs": sorted(records),
                                                  "missing": missing, "numbers": numbers})
    io.atomic_write_text(out / "report.md", report_markdown(args.profile, command, rd.key, runs, records, missing, out,
                                                            engine_desc, wall))
    io.write_json(out / io.TIMINGS_FILE, {"wall_s": wall, "engine": engine_desc,
                                          "runs": {u: rec["timings"] for u, rec in records.items()}})
    return {"numbers": numbers, "runs": sorted(records), "missing": missing, "wall_s": wall}


# --------------------------------------------------------------------------------------------
# the report


def _fmt(v) -> str:
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, int):
        return str(v)
    return f"{v:.6g}"


def _load_text(t: dict) -> str:
    b, a = t.get("load_before") or [], t.get("load_after") or []
    return (f"{b[0]:.1f} → {a[0]:.1f}" if b and a else "n/a")


def report_markdown(profile: str, command: str, key: str, runs: list[Run], records: Mapping[str, dict],
                    missing: list[str], out: Path, engine_desc: str, wall_s: float) -> str:
    """``report.md``: the runs' commands, keys, machines and loads, figures, tables and figures."""
    m = _machine()
    lines = [f"# hevptm reproduce: profile `{profile}`", "",
             f"Command: `{command or 'hevptm reproduce --profile ' + profile}`  ",
             f"Configuration key: `{key}`  ",
             f"Machine: {m['host']}, {m['cores']} cores ({m['cpu']}), {m['system']}, Python {m['python']}; "
             f"engine: {engine_desc}  ",
             f"Written {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, load average "
             f"{' / '.join(f'{x:.1f}' for x in os.getloadavg())} (1 / 5 / 15 min); this run's wall time "
             f"{wall_s:.0f} s (runs reused from earlier runs cost nothing here).", ""]
    if missing:
        lines += [f"**Not run yet** ({len(missing)}): " + ", ".join(f"`{u}`" for u in missing) +
                  " (their figures are not in numbers.json).", ""]
    lines += ["| run | command | configuration key | where | started | wall [s] | CPU [s] | load (1 min) |",
              "|---|---|---|---|---|---|---|---|"]
    for u, rec in records.items():
        t = rec["timings"]
        lines.append(f"| {u} | `{rec['command']}` | `{(rec['config_key'] or '')[:12]}` | "
                     f"{t.get('host', '')} pid {t.get('pid', '')} | {t.get('started_utc', '')} | {t['wall_s']:.1f} | "
                     f"{t['cpu_s']:.1f} | {_load_text(t)} |")
    by_study: dict[str, list[str]] = {}
    for r in runs:
        if r.unit in records:
            by_study.setdefault(r.study, []).append(r.unit)
    for study, units in by_study.items():
        s = _REGISTRY[study]
        lines += ["", f"## {s.title}", ""]
        for u in units:
            rec, t, d = records[u], records[u]["timings"], out / u
            lines += [f"### {u}", "", f"Command: `{rec['command']}`  ",
                      f"Configuration key: `{rec['config_key']}` (`{u}/.hevptm/run.json`)  ",
                      f"Ran on {t.get('host', '')} ({t.get('cores', '')} cores), started {t.get('started_utc', '')}, "
                      f"wall {t['wall_s']:.1f} s, CPU {t['cpu_s']:.1f} s, load average {_load_text(t)} "
                      "(1 min, before → after)", "",
                      "| figure (numbers.json key) | value |", "|---|---|"]
            lines += [f"| `{u.replace('/', '.')}.{k}` | {_fmt(v)} |" for k, v in rec["numbers"].items()]
            for name in s.tables:
                f = d / name
                if f.is_file():
                    body = f.read_text(encoding="utf-8").strip()
                    body = re.sub(r"^(#+) ", lambda mm: "#" * min(6, len(mm.group(1)) + 3) + " ", body, flags=re.M)
                    lines += ["", f"`{u}/{name}`:", "", body]
            for pat in s.figures:
                for f in sorted(d.glob(pat)):
                    rel = f.relative_to(out).as_posix()
                    lines += ["", f"![{rel}]({rel})"]
            lines.append("")
    return "\n".join(lines).rstrip() + "\n"
