"""Sweeps: a grid over the corridor study's parameters, run as tasks on one engine.

``hevptm sweep --spec FILE.yaml --out DIR [--workers N | --scheduler ADDRESS] [--quiet]``

The spec (YAML) names a study and a grid::

    study: corridor
    description: communication range 200-800 m x 3 seeds       # optional, shown in the report
    fixed:                       # settings of every scenario (default: data/corridor/study.yaml)
      n_vehicles: 10
    grid:                        # one scenario per combination of values
      comm_range_m: [200, 400, 600, 800]
      seed: [0, 1, 2]

Keys of ``fixed`` and ``grid`` are the corridor study's settings
(:class:`~hevptm.studies.corridor.CorridorConfig`: ``comm_range_m``, ``demand_scale``,
``n_vehicles``, ``seed``, ``twin_driver``, ``design``, ``controller``, ``battery``, ...) and
controller options written ``ecodrive.<option>`` (:class:`~hevptm.control.ecodrive.EcoDriveParams`,
e.g. ``ecodrive.cruise_speed_frac``).  Every value is validated as the study validates it; an
unknown key, an empty or repeated list, or a key in both sections is refused with the key named.

A user's network
----------------
``fixed`` may give a user's SUMO network instead of the built-in corridor, with the options of
``hevptm corridor --net`` (:data:`~hevptm.studies.corridor_config.NETWORK_OPTIONS`)::

    fixed:
      net: ../networks/hilly/hilly.net.xml      # relative paths: from the spec file's folder
      routes: ../networks/hilly/hilly.rou.xml
      eco_from: "-1273"                         # or eco_route: "E1 E2 ..." (or a list of edges)
      eco_to: "1262"

Every point is then the network study of those options (the network is the base configuration of
the sweep: the options may not be swept, one network per spec); the network, the demand and the eco
route are checked as the corridor study checks them, before anything runs, and a network the study
cannot use is refused in one line naming the spec's key (``fixed.eco_route``, ...).  As in the corridor
study, the files count by their content in every vehicle's key: an edited demand file computes the
vehicles again, an unchanged one reuses them.

``seed`` is special: its values are *replicates* — the same scenario on other background traffic
(other SUMO seeds, other release times).  A **scenario** is a combination of the other swept
values; its figure is the mean saving over all its vehicles and seeds, with the 95 % interval of
a two-stage bootstrap over seeds and vehicles (:mod:`hevptm.studies.uncertainty`).

Every (scenario, seed) is a corridor study of its :class:`hevptm.studies.corridor.Config` (the
study protocol; :func:`point_config`), and every vehicle of it a unit of the run directory
(``scenarios/<scenario>/seed=<s>/vehicles/veh_XXX.json`` and its traces), computed as tasks by
:func:`hevptm.studies.corridor.run_configs` on one engine: the baseline run of a batch does not
depend on the communication range or the controller options, so scenarios that differ only in
those share it (it runs once).  A re-run reuses every unit whose key matches — also after an edit
of the spec that keeps some scenarios (``seed: [0, 1, 2, 3]`` after ``[0, 1, 2]`` computes only
seed 3) — and the files of scenarios no longer in the spec are removed.

Outputs in ``DIR``
------------------
``results.parquet`` and ``results.csv``
    The tidy table: one row per vehicle × scenario × seed — ``scenario``, the swept parameters,
    every setting of the study, and the vehicle's figures (the columns of the corridor study's
    ``vehicles.csv``: energies, ``saving_pct``, stops, travel times, ...).  Failed vehicles are
    not in it (they are in ``summary.json``).
``summary.csv``, ``summary.md``, ``summary.json``
    One row per scenario: ``vehicles``, ``seeds``, ``mean_saving_pct`` with
    ``mean_saving_ci95_lo_pct`` / ``_hi_pct``, ``median_saving_pct``, ``n_negative`` (vehicles
    worse than their twins), ``mean_stops_baseline`` / ``_eco``, ``vehicles_more_stops``,
    ``mean_travel_time_change_pct``, ``failed_vehicles``.
``fig_saving_vs_<parameter>.png``
    Per swept parameter (seed aside): the mean saving with its interval against the parameter,
    one line per combination of the other swept parameters, and the share of vehicles worse.
``report.md``, ``spec.yaml`` (the spec as given), ``timings.json`` (wall time, engine, task costs).
"""

from __future__ import annotations

import argparse
import itertools
import math
import time
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import pandas as pd
import yaml

from hevptm.formulations.params import ParameterError
from hevptm.control.ecodrive import EcoDriveParams, load_ecodrive_params
from hevptm.sim.network import NetworkError

from . import corridor as cs
from . import engine as engines
from . import io, progress, rundir
from .corridor_plots import plot_sweep
from .protocol import StudyConfig, Summary, execute

__all__ = ["Config", "run", "SweepSpec", "Scenario", "load_spec", "add_sweep_arguments", "run_sweep", "SPEC_EXAMPLE",
           "SPEC_NETWORK_EXAMPLE"]

#: The shipped example spec (communication range 200-800 m x 3 seeds).
SPEC_EXAMPLE = "sweeps/comm_range.yaml"
#: The shipped example spec on a user's network (data/networks/hilly, two ranges x two seeds).
SPEC_NETWORK_EXAMPLE = "sweeps/network_hilly.yaml"
STUDIES = ("corridor",)
ECODRIVE_PREFIX = "ecodrive."
#: Most vehicles a sweep may simulate.  Each costs about 11 s of CPU (README, the fleet benchmark:
#: an eco run 9.1 s and a fifth of its batch's baseline run 8.5 s), so this bound is about 610
#: CPU-hours: 9.5 h on a 64-worker cluster, 13 days on this 2-core machine.
MAX_SWEEP_VEHICLES = 200_000
CPU_S_PER_VEHICLE = 9.14 + 8.52 / 5


class _UniqueKeyLoader(yaml.SafeLoader):
    """YAML's safe loader refusing a key repeated in one mapping (plain YAML keeps the last one)."""

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"the key {key!r} appears twice (lines {seen[key] + 1} and "
                    f"{key_node.start_mark.line + 1}); give each key once", key_node.start_mark)
            seen[key] = key_node.start_mark.line
        return super().construct_mapping(node, deep=deep)
SUMMARY_COLUMNS = ["scenario", "vehicles", "seeds", "mean_saving_pct", "mean_saving_ci95_lo_pct",
                   "mean_saving_ci95_hi_pct", "median_saving_pct", "min_saving_pct", "max_saving_pct", "n_negative",
                   "mean_stops_baseline", "mean_stops_eco", "vehicles_more_stops", "mean_travel_time_change_pct",
                   "failed_vehicles"]


@dataclass(frozen=True)
class Scenario:
    """One grid point without its seed, and its replicates.

    Attributes
    ----------
    name : str
        ``param=value,...`` of the swept parameters other than the seed (``"all"`` if none).
    values : dict
        Those parameters' values.
    studies : tuple of Study
        One corridor study per seed, in ``scenarios/<name>/seed=<s>/``.
    """

    name: str
    values: dict
    studies: tuple


@dataclass(frozen=True)
class SweepSpec:
    """A validated sweep spec (:func:`load_spec`).

    Attributes
    ----------
    study : str
    description : str
    fixed : dict
        Settings of every scenario.
    grid : dict
        Swept settings and their values (lists).
    text : str
        The spec file's text.
    """

    study: str
    description: str
    fixed: dict
    grid: dict
    text: str

    @property
    def params(self) -> list[str]:
        """Swept parameters other than the seed, in spec order."""
        return [k for k in self.grid if k != "seed"]


def _known_keys() -> list[str]:
    return ([f.name for f in fields(cs.CorridorConfig)] + [ECODRIVE_PREFIX + f.name for f in fields(EcoDriveParams)]
            + list(cs.NETWORK_OPTIONS))


def _split(settings: dict) -> tuple[dict, dict]:
    """Study settings and controller options of a flat ``{key: value}`` (the network options stay out
    of both: :func:`_network_of`)."""
    cfg = {k: v for k, v in settings.items() if not k.startswith(ECODRIVE_PREFIX) and k not in cs.NETWORK_OPTIONS}
    eco = {k[len(ECODRIVE_PREFIX):]: v for k, v in settings.items() if k.startswith(ECODRIVE_PREFIX)}
    return cfg, eco


def _network_of(settings: dict) -> dict:
    """The network options of a flat ``{key: value}`` (empty: the built-in corridor)."""
    return {k: settings[k] for k in cs.NETWORK_OPTIONS if k in settings}


def _spec_words(msg: str, section: str = "fixed") -> str:
    """A study's message in the spec's words: ``--eco-route`` is the spec's ``fixed.eco_route``, ..."""
    for k in sorted((*cs.NETWORK_OPTIONS, "direction"), key=len, reverse=True):
        msg = msg.replace(f"--{k.replace('_', '-')}", f"{section}.{k}")
    return msg


def _resolve_network(p: Path, fixed: dict) -> dict:
    """``fixed`` with its network options checked as the corridor study pairs them and its files'
    paths made absolute (a relative path is taken from the spec file's folder)."""
    net = _network_of(fixed)
    if not net:
        return fixed
    out = dict(fixed)
    route = net.get("eco_route")
    if isinstance(route, list):
        if not route or not all(isinstance(e, (str, int)) and not isinstance(e, bool) for e in route):
            raise ParameterError(f"--spec {p}: fixed.eco_route must be the route's edges, a list of edge ids or one "
                                 f"string \"E1 E2 ...\", got {route!r}")
        out["eco_route"] = " ".join(str(e) for e in route)
    for k in ("net", "routes"):
        if k in net:
            if not isinstance(net[k], str) or not net[k].strip():
                raise ParameterError(f"--spec {p}: fixed.{k} must be a file path, got {net[k]!r}")
            path = Path(net[k]).expanduser()
            out[k] = str((path if path.is_absolute() else p.parent / path).resolve())
    for k in ("eco_from", "eco_to"):
        if k in net and (isinstance(net[k], (bool, float, list, dict)) or net[k] is None):
            raise ParameterError(f"--spec {p}: fixed.{k} must be an edge id, got {net[k]!r}")
    try:
        cs.network_of(out)
    except ParameterError as exc:
        raise ParameterError(f"--spec {p}: {_spec_words(str(exc))}") from None
    return out


def load_spec(path) -> SweepSpec:
    """Read and validate a sweep spec (see the module docstring).

    Raises
    ------
    ParameterError
        The file is missing or not YAML, or a section or key is wrong (named, with what is
        allowed); every scenario's settings are validated as the study validates them.
    """
    p = Path(path).expanduser()
    if p.is_dir():
        raise ParameterError(f"--spec {p} is a directory; give a sweep spec file (YAML), e.g. data/{SPEC_EXAMPLE}")
    if not p.is_file():
        raise ParameterError(f"--spec {p}: no such file; give a sweep spec (YAML), e.g. data/{SPEC_EXAMPLE}")
    raw = p.read_bytes()
    try:
        if b"\0" in raw:
            raise UnicodeDecodeError("utf-8", raw, raw.index(b"\0"), raw.index(b"\0") + 1, "NUL byte")
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ParameterError(f"--spec {p} is a binary file, not a text (YAML) sweep spec (byte {exc.start} is not "
                             f"text); give a spec such as data/{SPEC_EXAMPLE}") from None
    try:
        doc = yaml.load(text, Loader=_UniqueKeyLoader)
    except yaml.constructor.ConstructorError as exc:
        if "appears twice" not in str(exc.problem):
            raise ParameterError(f"--spec {p}: not valid YAML ({' '.join(str(exc).split())})") from None
        raise ParameterError(f"--spec {p}: {exc.problem}") from None
    except yaml.YAMLError as exc:
        raise ParameterError(f"--spec {p}: not valid YAML ({' '.join(str(exc).split())})") from None
    if not isinstance(doc, dict):
        raise ParameterError(f"--spec {p}: expected a mapping with 'study', 'grid' and optionally 'fixed', "
                             "'description'")
    unknown = set(doc) - {"study", "description", "fixed", "grid"}
    if unknown:
        raise ParameterError(f"--spec {p}: unknown section(s) {sorted(unknown)}; allowed: study, description, "
                             "fixed, grid")
    study = doc.get("study", "corridor")
    if study not in STUDIES:
        raise ParameterError(f"--spec {p}: study must be one of {', '.join(STUDIES)}, got {study!r}")
    fixed = doc.get("fixed") or {}
    grid = doc.get("grid")
    if not isinstance(fixed, dict):
        raise ParameterError(f"--spec {p}: 'fixed' must map settings to values")
    if not isinstance(grid, dict) or not grid:
        raise ParameterError(f"--spec {p}: 'grid' must map at least one setting to a list of values")
    known = _known_keys()
    for section, d in (("fixed", fixed), ("grid", grid)):
        bad = [k for k in d if k not in known]
        if bad:
            raise ParameterError(f"--spec {p}: {section}: unknown setting(s) {bad}; known: {', '.join(known)}")
    swept_net = [k for k in grid if k in cs.NETWORK_OPTIONS]
    if swept_net:
        raise ParameterError(f"--spec {p}: grid.{swept_net[0]}: the network is the base configuration of a sweep; give "
                             f"{', '.join(swept_net)} in 'fixed' (one network per spec)")
    fixed = _resolve_network(p, fixed)
    both = sorted(set(fixed) & set(grid))
    if both:
        raise ParameterError(f"--spec {p}: {both} in both 'fixed' and 'grid'; give each setting once")
    for k, vals in grid.items():
        if not isinstance(vals, list) or not vals:
            raise ParameterError(f"--spec {p}: grid.{k} must be a non-empty list of values, got {vals!r}")
        if len({repr(v) for v in vals}) != len(vals):
            raise ParameterError(f"--spec {p}: grid.{k} repeats a value: {vals}")
    for section, items in (("fixed", [(k, [v]) for k, v in fixed.items()]), ("grid", list(grid.items()))):
        for k, vals in items:
            if section == "fixed" and k in cs.NETWORK_OPTIONS:
                continue  # checked by _resolve_network
            bad = [v for v in vals if isinstance(v, (list, dict))]
            if bad:
                raise ParameterError(f"--spec {p}: {section}.{k}: each value must be a single number or word, got "
                                     f"{bad[0]!r}" + (" (a nested list)" if isinstance(bad[0], list) else ""))
    _check_size(p, fixed, grid)
    spec = SweepSpec(study, str(doc.get("description", "")), dict(fixed), {k: list(v) for k, v in grid.items()}, text)
    for point in _points(spec):  # every scenario's settings, validated now
        cfg, eco = _split(point)
        try:
            cs.CorridorConfig.defaults(**cfg)
            if eco:
                load_ecodrive_params(**eco)
        except ParameterError as exc:
            raise ParameterError(f"--spec {p}: {exc}") from None
    return spec


def _check_size(p: Path, fixed: dict, grid: dict) -> None:
    """Refuse a grid that cannot finish: more than :data:`MAX_SWEEP_VEHICLES` vehicles (with the estimate)."""
    default_n = cs.CorridorConfig.defaults().n_vehicles
    per_scenario = grid["n_vehicles"] if "n_vehicles" in grid else [fixed.get("n_vehicles", default_n)]
    try:
        n_veh = math.prod(len(v) for k, v in grid.items() if k != "n_vehicles") * sum(int(n) for n in per_scenario)
    except (TypeError, ValueError):
        return  # a non-integer n_vehicles is named by the study's validation
    if n_veh > MAX_SWEEP_VEHICLES:
        n_scen = math.prod(len(v) for v in grid.values())
        hours = n_veh * CPU_S_PER_VEHICLE / 3600.0
        raise ParameterError(
            f"--spec {p}: the grid makes {n_scen:,} scenario(s), {n_veh:,} vehicles to simulate; at about "
            f"{CPU_S_PER_VEHICLE:.0f} s of CPU each that is {hours:,.0f} CPU-hours ({hours / engines.default_workers() / 24:,.0f}"
            f" days on this machine's {engines.default_workers()} core(s)); the limit is {MAX_SWEEP_VEHICLES:,} "
            "vehicles: use fewer values or split the sweep")


def _points(spec: SweepSpec):
    keys = list(spec.grid)
    for combo in itertools.product(*(spec.grid[k] for k in keys)):
        yield {**spec.fixed, **dict(zip(keys, combo))}


def _fmt(v) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v)


def point_config(settings: dict) -> cs.Config:
    """The corridor study's configuration (:class:`hevptm.studies.corridor.Config`, the study protocol)
    of one point of the grid, ``{key: value}`` of the spec (controller options ``ecodrive.<option>``)."""
    cfg_kw, eco = _split(settings)
    return cs.Config(**cfg_kw, **_network_of(settings), ecodrive=tuple(sorted(eco.items())))


def point_configs(spec: SweepSpec) -> list[tuple[str, dict, dict]]:
    """The spec's scenarios as corridor configurations: ``(name, swept values, {folder: Config})``,
    one configuration per seed (:func:`point_config`), in the order of the grid."""
    seeds = spec.grid.get("seed", [spec.fixed.get("seed", cs.CorridorConfig.defaults().seed)])
    others = spec.params
    named = []
    for combo in itertools.product(*(spec.grid[k] for k in others)):
        values = dict(zip(others, combo))
        name = ",".join(f"{k}={_fmt(v)}" for k, v in values.items()) or "all"
        named.append((name, values, {f"scenarios/{name}/seed={seed}": point_config({**spec.fixed, **values, "seed": seed})
                                     for seed in seeds}))
    return named


def scenarios(spec: SweepSpec, studies: list | None = None) -> list[Scenario]:
    """The spec's scenarios with one corridor study per seed: of ``studies`` (by folder) or, by default,
    :func:`~hevptm.studies.corridor.studies_of` the point configurations (settings checked: range
    against the stopping distance)."""
    named = point_configs(spec)
    if studies is None:
        studies = cs.studies_of({f: c for _, _, per_seed in named for f, c in per_seed.items()})
    by_folder = {st.name: st for st in studies}
    return [Scenario(name, values, tuple(by_folder[f] for f in per_seed)) for name, values, per_seed in named]


# --------------------------------------------------------------------------------------------
# tables


def results_table(spec: SweepSpec, scens: list[Scenario], records: dict) -> pd.DataFrame:
    """The tidy table: one row per finished vehicle × scenario × seed (see the module docstring)."""
    frames = []
    for sc in scens:
        for st in sc.studies:
            veh = cs.vehicle_table(records[st.name])
            if veh.empty:
                continue
            settings = {**asdict(st.cfg), **{ECODRIVE_PREFIX + k: getattr(st.settings.ecodrive, k)
                                             for k in (f.name for f in fields(EcoDriveParams))
                                             if ECODRIVE_PREFIX + k in spec.grid or ECODRIVE_PREFIX + k in spec.fixed}}
            head = {"scenario": sc.name, **{k: settings[k] for k in spec.grid}}
            head.update({k: v for k, v in settings.items() if k not in head})
            head.update(_network_of(spec.fixed))  # a user's network: its options (absolute paths)
            frames.append(pd.concat([pd.DataFrame([head] * len(veh)), veh.reset_index(drop=True)], axis=1))
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def summary_table(spec: SweepSpec, scens: list[Scenario], results: pd.DataFrame, records: dict) -> pd.DataFrame:
    """One row per scenario: mean saving with its bootstrap interval over seeds and vehicles, ..."""
    rows = []
    for sc in scens:
        r = results[results["scenario"] == sc.name] if len(results) else results
        failed = sum(1 for st in sc.studies for rec in records[st.name].values() if rec.get("failed"))
        row = {"scenario": sc.name, **sc.values, "vehicles": int(len(r)), "seeds": len(sc.studies)}
        if len(r):
            row.update(cs.saving_summary(r["saving_pct"], r["seed"]))
            row.update(median_saving_pct=float(r["saving_pct"].median()), min_saving_pct=float(r["saving_pct"].min()),
                       max_saving_pct=float(r["saving_pct"].max()),
                       mean_stops_baseline=float(r["baseline_stops"].mean()),
                       mean_stops_eco=float(r["eco_stops"].mean()),
                       vehicles_more_stops=int((r["eco_stops"] > r["baseline_stops"]).sum()),
                       mean_travel_time_change_pct=float(r["travel_time_change_pct"].mean()))
        row["failed_vehicles"] = failed
        rows.append(row)
    cols = ["scenario", *spec.params] + [c for c in SUMMARY_COLUMNS if c != "scenario"]
    return pd.DataFrame(rows).reindex(columns=cols)


def _summary_markdown(summary: pd.DataFrame, params: list[str]) -> str:
    t = summary.copy()
    t["mean_saving_pct"] = [
        f"{m:.1f} [{lo:.1f}, {hi:.1f}]" if all(map(math.isfinite, (m, lo, hi))) else f"{m:.1f}"
        for m, lo, hi in zip(t["mean_saving_pct"], t["mean_saving_ci95_lo_pct"], t["mean_saving_ci95_hi_pct"])]
    t["stops"] = [f"{b:.2f} → {e:.2f}" for b, e in zip(t["mean_stops_baseline"], t["mean_stops_eco"])]
    keep = [*params, "vehicles", "seeds", "mean_saving_pct", "median_saving_pct", "min_saving_pct", "n_negative",
            "stops", "vehicles_more_stops", "mean_travel_time_change_pct", "failed_vehicles"]
    t = t[keep].rename(columns={"mean_saving_pct": "mean saving [%] (95 % interval)", "median_saving_pct":
                                "median [%]", "min_saving_pct": "min [%]", "n_negative": "worse",
                                "stops": "stops twin → eco", "vehicles_more_stops": "more stops",
                                "mean_travel_time_change_pct": "travel time [%]", "failed_vehicles": "failed"})
    return io.markdown_table(t, floatfmt=".3g")


# --------------------------------------------------------------------------------------------
# the command


def add_sweep_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add the ``hevptm sweep`` options (``--out`` is added by the CLI)."""
    parser.add_argument("--spec", required=True, metavar="FILE.yaml",
                        help=f"the sweep spec (YAML: study, fixed, grid); example: data/{SPEC_EXAMPLE}; on a user's "
                             f"network (fixed: net, routes, eco_route or eco_from/eco_to): data/{SPEC_NETWORK_EXAMPLE}")
    parser.add_argument("--retry-failed", action="store_true",
                        help="simulate again the vehicles that failed (gridlock) in an earlier run in --out")
    parser.add_argument("--no-plot", action="store_true", help="skip the figures")
    engines.add_engine_arguments(parser)
    return parser


@dataclass(frozen=True)
class Config(StudyConfig):
    """Options of ``hevptm sweep``: the spec file (checked when the configuration is built) and the
    run's options."""

    COMMAND = "sweep"
    RESUMABLE = True
    RUN_OPTIONS = ("quiet",)
    spec: str
    retry_failed: bool = False
    no_plot: bool = False
    quiet: bool = False

    def _check(self) -> None:
        load_spec(self.spec)


def run_sweep(args, out_dir, engine: engines.Engine | None = None) -> Summary:
    """Run (or resume) a sweep (:func:`run` of ``Config.from_args(args)`` in the run directory
    ``out_dir``); returns ``summary.json``'s content plus ``wall_s`` and counts.

    Parameters
    ----------
    args : argparse.Namespace or dict
        ``spec`` (path), optionally ``retry_failed``, ``no_plot``, ``quiet``, ``workers``,
        ``scheduler`` (without ``workers`` the tasks run in this process; the command line's
        default is all cores).
    out_dir : path
        The run directory.
    engine : Engine, optional
        An open engine to use instead.
    """
    a = vars(args) if isinstance(args, argparse.Namespace) else dict(args)
    config = Config.from_args(args if isinstance(args, argparse.Namespace) else
                              {k: v for k, v in a.items() if k not in ("workers", "scheduler")})
    if engine is not None:
        return execute(run, config, out_dir, engine)
    with engines.from_args(a, default_workers=1) as eng:  # started when there is something to compute
        return execute(run, config, out_dir, eng)


def run(config: Config, rd: rundir.RunDir, engine: engines.Engine) -> Summary:
    """The sweep in ``rd`` on ``engine`` (the study protocol, :mod:`~hevptm.studies.protocol`; see
    :func:`run_sweep`)."""
    t_wall = time.perf_counter()
    spec = load_spec(config.spec)
    quiet = config.quiet
    named = point_configs(spec)
    configs = {f: c for _, _, per_seed in named for f, c in per_seed.items()}
    if len({c.direction for c in configs.values()}) > 1:
        raise ParameterError("--spec: direction must be the same in every scenario (sweep it in separate specs)")
    out = rd.path
    # a narrower spec reuses the scenarios it keeps (README); the replacement is announced
    rd.check_arguments(dict(study=spec.study, fixed=spec.fixed, grid=spec.grid), refuse=False, what="sweep")
    progress.say(f"sweep: {len(named)} scenario(s) x {len(named[0][2])} seed(s), {len(configs)} corridor "
                 f"stud(ies) -> {out}", quiet=quiet)
    # every point a corridor study of its Config (the study protocol), all on one engine; a network the
    # study cannot use is refused before anything runs, in the spec's words
    try:
        studies, fleet = cs.run_configs(rd, configs, engine, retry_failed=config.retry_failed, quiet=quiet)
    except (NetworkError, ParameterError) as exc:
        raise type(exc)(f"--spec {config.spec}: {_spec_words(str(exc))}") from None
    scens = scenarios(spec, studies)
    files: list[Path] = []
    for st in studies:
        folder = st.folder(out)
        recs = fleet.records[st.name]
        files += [folder / "vehicles" / f"{v}.json" for v in recs]
        files += [folder / "traces" / f"{v}_{m}.csv" for v, r in recs.items() if not r.get("failed")
                  for m in ("eco", "baseline")]
    results = results_table(spec, scens, fleet.records)
    if results.empty:
        raise cs.CorridorRunFailed("sweep: no vehicle finished in any scenario (every attempt failed); lower "
                                   "demand_scale or change the seeds; the failures are recorded under "
                                   f"{out / 'scenarios'}")
    summary = summary_table(spec, scens, results, fleet.records)
    files += [io.write_parquet(out / "results.parquet", results), io.write_csv(out / "results.csv", results),
              io.write_csv(out / "summary.csv", summary)]
    md = _summary_markdown(summary, spec.params)
    files.append(io.atomic_write_text(out / "summary.md", md))
    figs = []
    if not config.no_plot:
        for prm in spec.params:
            others = [o for o in spec.params if o != prm]
            figs.append(plot_sweep(summary, prm, others, out / f"fig_saving_vs_{prm.replace('.', '_')}.png"))
    files += figs
    failed = {st.name: {v: r["attempts"] for v, r in fleet.records[st.name].items() if r.get("failed")}
              for st in studies}
    doc = dict(study=spec.study, description=spec.description, fixed=spec.fixed, grid=spec.grid,
               scenarios=summary.to_dict("records"), failed_vehicles={k: v for k, v in failed.items() if v},
               files=dict(results=["results.parquet", "results.csv"], summary=["summary.csv", "summary.md"],
                          figures=[f.name for f in figs]))
    files.append(io.write_json(out / "summary.json", doc))
    files.append(io.atomic_write_text(out / "spec.yaml", spec.text))
    files.append(io.atomic_write_text(out / "report.md", _report(spec, md, figs)))
    wall = time.perf_counter() - t_wall
    files.append(io.write_json(out / io.TIMINGS_FILE, cs.fleet_timings(fleet, wall)))
    rd.prune(files, units={st.unit(v) for st in studies for v in fleet.records[st.name]})
    progress.say(md, quiet=quiet)
    return Summary(doc, wall_s=wall, runs_simulated=sum(fleet.runs.values()), vehicles_resumed=fleet.reused,
                   results_rows=int(len(results)))


def _report(spec: SweepSpec, md: str, figs: list[Path]) -> str:
    grid = ", ".join(f"{k} ∈ {{{', '.join(_fmt(v) for v in vals)}}}" for k, vals in spec.grid.items())
    fixed = ", ".join(f"{k} = {_fmt(v)}" for k, v in spec.fixed.items()) or "the defaults of data/corridor/study.yaml"
    return (f"# Sweep: {spec.description or spec.study}\n\n"
            f"Grid: {grid}; fixed: {fixed}.\n\n"
            "Mean saving over the vehicles and seeds of each scenario with its 95 % interval (two-stage bootstrap: "
            "seeds, then vehicles within them); worse: vehicles that need more energy than their twins.\n\n"
            + md + "\n" + "".join(f"![{f.stem}]({f.name})\n" for f in figs)
            + "\nTables: `results.parquet` / `results.csv` (one row per vehicle × scenario × seed), "
              "`summary.csv`.\n")
