"""Joint against sequential over the corridor study's vehicles (``hevptm joint --source corridor --vehicles N``).

Each of the first ``N`` vehicles of the corridor study (:func:`~hevptm.studies.corridor_config.release_schedule`
of the study's defaults in ``data/corridor/study.yaml``: its batch's SUMO seed, its release time and
lane) is one unit of the run: its eco vehicle and twin are driven through the corridor alone in the
background traffic of that seed (:func:`~hevptm.studies.corridor.one_vehicle_traces`; the pair is a
saved corridor vehicle, :func:`~hevptm.studies.sequential.saved_vehicles`, in ``traces/<vehicle_id>/``
of the run or of the store ``--vehicle-run DIR`` other studies share, reused for the same seed,
release, lane, data and code), and the joint study of :mod:`hevptm.studies.joint` runs on it as on
the main study's vehicle — Stage I's windows, both sides' plans driven through SUMO in that
vehicle's traffic, scored as driven on the plant.  The SUMO pairs and then the vehicles' studies
are tasks on the engine (``--workers N`` / ``--scheduler ADDRESS``, :mod:`hevptm.studies.engine`),
so the vehicles run in parallel.  A vehicle's files go to ``vehicles/<vehicle_id>/``
(``summary.json`` and the rest of a joint run: the task writes them in a temporary folder where it
runs and returns their bytes, and the process that holds the run directory saves them, so a worker
on another machine needs no shared folder and a stopped run leaves no half-written vehicle); a
vehicle whose study fails (a SUMO gridlock, an IPOPT failure, a task it cannot meet) is recorded
with its one-line reason in ``vehicles/<vehicle_id>/result.json`` and the fleet goes on.  A stopped
run resumes vehicle by vehicle; a unit is keyed by the vehicle and every joint option, so a larger
``N`` with the same options reuses the vehicles already done; where the units run (``--workers``,
``--scheduler``) is not part of the key and changes no file.

On a user's network (``--net/--routes/--eco-route``, :func:`~hevptm.studies.corridor_config.network_of`)
the vehicles are the network study's (``hevptm corridor --net ...``: the same release schedule, their
SUMO pairs on that network) and every plan is driven through SUMO there; the network's and the
routes' contents are part of every unit's key.

The fleet files: ``vehicles.csv`` (one row per vehicle, per battery: sequential, joint, best
decomposition and coordinated energy as driven [MJ], the gaps [%], the plan returned, whether the
joint procedure's own best plan loses to the sequential one), ``fleet_summary.json`` (per battery:
the mean gap and its 95 % percentile-bootstrap interval over vehicles, :mod:`hevptm.studies.uncertainty`,
as driven and as planned; how many vehicles the joint procedure loses; the best decomposition's mean
gap and each coupling's mean gap lost when frozen; the coordinated chain's share of the gap, per
vehicle and pooled), ``fleet.md`` and ``fleet_gap.png``.

Note the traffic: as for the main study's vehicle, a vehicle is alone among the background traffic
of its batch's SUMO seed; the corridor study's other vehicles of its batch are not in it.
"""

from __future__ import annotations

import math
import shutil
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

import numpy as np
import pandas as pd

from hevptm.formulations.battery import SocWindowError
from hevptm.formulations.params import ParameterError
from hevptm.formulations.powertrain import InfeasibleDemandError
from hevptm.sim.corridor_run import RUN_ERRORS
from hevptm.solvers.dp import TerminalInfeasibleError
from hevptm.solvers.joint import JointSolveError

from . import engine as engines
from . import io, rundir
from .corridor_config import CorridorConfig, load_settings, network_key, network_of, release_schedule
from .joint import corridor_case, run_joint
from .options import batteries_of
from .plots import plt, save_figure
from .protocol import StudyConfig, Summary
from .sequential import VehicleFailed, saved_vehicles, traces_scenario, vehicle_store
from .uncertainty import bootstrap_mean_ci

__all__ = ["JointFleetConfig", "run", "joint_vehicle", "fleet_vehicles", "fleet_table", "fleet_summary", "VEHICLE_ERRORS"]

#: Failures that end one vehicle's study (recorded; the fleet goes on).
VEHICLE_ERRORS = RUN_ERRORS + (JointSolveError, ParameterError, SocWindowError, TerminalInfeasibleError,
                               InfeasibleDemandError)
#: Joint options that do not change a vehicle's result (not part of its key); ``workers`` and
#: ``scheduler`` say where the units run.
_NOT_KEY = ("quiet", "vehicles", "source", "seed", "release", "lane", "out", "vehicle_run", "workers", "scheduler")
#: Relative tolerance of "the joint procedure loses" [-] (the study's dominance tolerance).
LOSS_REL_TOL = 1e-6


@dataclass(frozen=True)
class JointFleetConfig(StudyConfig):
    """A fleet run (:mod:`hevptm.studies.protocol`): how many of the corridor study's vehicles and the
    joint options of each.

    Attributes
    ----------
    n_vehicles : int
        The first ``n_vehicles`` of the corridor study [-], in [1, the study's ``n_vehicles``].
    options : tuple of (name, value)
        The joint study's options (:func:`~hevptm.studies.joint.add_joint_arguments`), sorted.
    vehicle_run : str, optional
        A store of saved corridor vehicles (``--vehicle-run``) to reuse them from and save them in;
        default this run's directory.
    quiet : bool
    """

    COMMAND: ClassVar[str] = "joint"
    RESUMABLE: ClassVar[bool] = True
    RUN_OPTIONS: ClassVar[tuple] = ("quiet", "vehicle_run")

    n_vehicles: int = 1                 # the first N vehicles of the corridor study (checked in _check)
    options: tuple = ()
    vehicle_run: str | None = None
    quiet: bool = False

    def field_label(self, name: str) -> str:
        return "--vehicles" if name == "n_vehicles" else super().field_label(name)

    def _check(self) -> None:
        study_n = CorridorConfig.defaults().n_vehicles
        if not 1 <= self.n_vehicles <= study_n:
            raise ParameterError(f"--vehicles {self.n_vehicles}: the corridor study has {study_n} vehicles "
                                 f"(data/corridor/study.yaml: study.n_vehicles); allowed range [1, {study_n}]")
        self.network()

    @classmethod
    def from_args(cls, args, **overrides) -> "JointFleetConfig":
        """From ``hevptm joint`` arguments; a vehicle count the corridor study does not have, or a
        source other than the corridor, is refused in one line."""
        a = dict(vars(args) if not isinstance(args, dict) else args)
        n = a.get("vehicles")
        if a.get("source") != "corridor":
            raise ParameterError(f"--vehicles needs --source corridor (got --source {a.get('source')})")
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
            raise ParameterError(f"--vehicles {n}: expected an integer number of vehicles")
        if a.get("duration") not in (None, 0):
            raise ParameterError("--duration: a fleet run takes each vehicle's whole trip; leave --duration out")
        opts = tuple(sorted((k, v) for k, v in a.items() if k not in _NOT_KEY and not callable(v)
                            and k not in ("func", "output", "resumable", "check", "rundir", "command")))
        return cls(**dict(dict(n_vehicles=int(n), options=opts, vehicle_run=a.get("vehicle_run"),
                               quiet=bool(a.get("quiet", False))), **overrides))

    @property
    def joint_options(self) -> dict:
        return dict(self.options)

    def network(self) -> dict | None:
        """The user's network of the options (:func:`~hevptm.studies.corridor_config.network_of`), None
        for the built-in corridor."""
        return network_of(self.joint_options)


def _one_line(exc: BaseException) -> str:
    return f"{type(exc).__name__}: " + " ".join(str(exc).split())


def joint_vehicle(meta: dict, options: dict, traces, network: dict | None = None) -> dict:
    """Task: the joint study of one corridor vehicle on its saved ``traces`` (its SUMO pair,
    :func:`~hevptm.studies.sequential.saved_vehicles`; ``network``: a user's network, None for the
    built-in corridor), run in a temporary folder where the task runs.

    Returns ``{"vehicle": meta, "failed": False, "summary": ..., "files": {relative path: bytes}}``
    (every file the joint study wrote, for the process that holds the run directory to save), or
    ``failed`` True with the one-line ``error`` when the vehicle's SUMO runs (``traces`` a
    :class:`~hevptm.studies.sequential.VehicleFailed`) or its study fail (:data:`VEHICLE_ERRORS`)."""
    if isinstance(traces, VehicleFailed):
        return {"vehicle": meta, "failed": True, "error": str(traces)}
    seed, release_s, lane = int(meta["sumo_seed"]), float(meta["release_s"]), int(meta["lane"])
    with tempfile.TemporaryDirectory(prefix="hevptm-joint-") as tmp:
        try:
            case = corridor_case(seed, release_s, lane, traces=traces, network=network)
            s = run_joint(dict(options, source="corridor", seed=seed, release=release_s, lane=lane, quiet=True),
                          tmp, case=case, progress=False)
        except VEHICLE_ERRORS as exc:
            return {"vehicle": meta, "failed": True, "error": _one_line(exc)}
        files = {p.relative_to(tmp).as_posix(): p.read_bytes() for p in sorted(Path(tmp).rglob("*"))
                 if p.is_file() and not io.is_temporary(p.name)}
    return {"vehicle": meta, "failed": False, "summary": s, "files": files}


def fleet_vehicles(rd: rundir.RunDir, n_vehicles: int, engine: engines.Engine, vehicle_run: str | None = None,
                   quiet: bool = False, scenario=None, network: dict | None = None) -> dict:
    """The first ``n_vehicles`` of the corridor study, each its SUMO pair saved as a corridor vehicle
    in ``traces/<vehicle_id>/`` of ``rd`` or of the store ``vehicle_run``
    (:func:`~hevptm.studies.sequential.saved_vehicles`: reused for the same seed, release, lane,
    ``scenario`` (the planner's plant, :func:`~hevptm.studies.sequential.traces_scenario`), data and
    code; a vehicle whose SUMO runs fail is saved as failed); ``{vehicle_id: (meta, traces)}``.
    ``network``: a user's network (its files' contents part of the key), None for the built-in corridor.
    The joint fleet and the reference study take their vehicles so."""
    schedule = release_schedule(CorridorConfig.defaults()).iloc[:n_vehicles]
    metas = {r.vehicle_id: {"vehicle_id": r.vehicle_id, "sumo_seed": int(r.sumo_seed), "release_s": float(r.release_s),
                            "lane": int(r.lane)} for r in schedule.itertuples()}
    with vehicle_store(vehicle_run, rd) as store:
        traces = saved_vehicles(store, {f"traces/{vid}": (m["sumo_seed"], m["release_s"], m["lane"])
                                        for vid, m in metas.items()}, engine, quiet=quiet, record_failures=True,
                                scenario=scenario, network=network)
    return {vid: (m, traces[f"traces/{vid}"]) for vid, m in metas.items()}


# ------------------------------------------------------------------------------------ the table
def _gap(seq, x):
    return None if seq is None or x is None else 100.0 * (seq - x) / seq


def vehicle_row(rec: dict, batteries) -> dict:
    """One vehicle's row of ``vehicles.csv`` from its unit's result (energies as driven [MJ], gaps [%])."""
    v = rec["vehicle"]
    row = {"vehicle_id": v["vehicle_id"], "sumo_seed": v["sumo_seed"], "release_s": v["release_s"], "lane": v["lane"],
           "failed": bool(rec["failed"]), "error": rec.get("error", "")}
    for b in batteries:
        r = None if rec["failed"] else rec["summary"]["batteries"].get(b)
        if r is None:
            continue
        seq, joint = r["sequential_energy_mj"], r["joint_energy_mj"]
        own = {n: e for n, e in r["candidates_energy_mj"].items()
               if n != "sequential" and r["candidates_admissible"][n]}
        best_own = min(own.values()) if own else math.inf
        row.update({
            f"{b}_sequential_mj": seq, f"{b}_joint_mj": joint, f"{b}_gap_pct": r["sequential_gap_pct"],
            f"{b}_planned_gap_pct": r["planned"]["sequential_gap_pct"], f"{b}_joint_plan": r["joint_plan"],
            f"{b}_joint_own_best_mj": best_own if own else None,
            f"{b}_joint_loses": bool(best_own > seq * (1.0 + LOSS_REL_TOL)),
            f"{b}_decomposition_best_mj": r["decomposition_best_energy_mj"],
            f"{b}_decomposition_gap_pct": _gap(seq, r["decomposition_best_energy_mj"]),
            f"{b}_coordinated_mj": r["coordinated_energy_mj"],
            f"{b}_coordinated_recovered_pct": r["coordinated_gap_recovered_pct"],
        })
        for cpl, d in r["decomposition"].items():
            row[f"{b}_gap_lost_{cpl}_pts"] = d["gap_lost_pct_points"]
    return row


def fleet_table(records: dict, batteries) -> pd.DataFrame:
    """``vehicles.csv``: one row per vehicle, in vehicle order."""
    return pd.DataFrame([vehicle_row(records[k], batteries) for k in sorted(records)])


def _ci(x) -> dict:
    vals = pd.to_numeric(pd.Series(x), errors="coerce").to_numpy(float)
    m, lo, hi = bootstrap_mean_ci(vals)
    return {"mean": m, "ci95": [lo, hi], "n": int(np.isfinite(vals).sum())}


def fleet_summary(table: pd.DataFrame, batteries) -> dict:
    """``fleet_summary.json``: per battery the fleet's figures (see the module notes)."""
    ok = table[~table["failed"]] if len(table) else table
    out = {"vehicles": int(len(table)), "failed": int(table["failed"].sum()) if len(table) else 0,
           "failed_vehicles": {r.vehicle_id: r.error for r in table[table["failed"]].itertuples()} if len(table) else {},
           "interval": "95 % percentile bootstrap of the mean over vehicles (studies/uncertainty.py)",
           "batteries": {}}
    for b in batteries:
        if f"{b}_gap_pct" not in ok.columns:
            continue
        t = ok[ok[f"{b}_gap_pct"].notna()]
        seq, joint, coord = (pd.to_numeric(t[f"{b}_{c}_mj"], errors="coerce") for c in ("sequential", "joint", "coordinated"))
        gap_sum = float((seq - joint).sum())
        lost = {c[len(f"{b}_gap_lost_"):-len("_pts")]: _ci(t[c]) for c in t.columns
                if c.startswith(f"{b}_gap_lost_") and c.endswith("_pts")}
        out["batteries"][b] = {
            "vehicles": int(len(t)),
            "gap_pct": _ci(t[f"{b}_gap_pct"]), "planned_gap_pct": _ci(t[f"{b}_planned_gap_pct"]),
            "sequential_energy_mj": _ci(seq), "joint_energy_mj": _ci(joint),
            "vehicles_joint_loses": int(t[f"{b}_joint_loses"].astype(bool).sum()),
            "vehicles_returned_sequential": int((t[f"{b}_joint_plan"] == "sequential").sum()),
            "decomposition_best_gap_pct": _ci(t[f"{b}_decomposition_gap_pct"]),
            "gap_lost_when_frozen_pts": lost,
            "coordinated_recovered_pct": _ci(t[f"{b}_coordinated_recovered_pct"]),
            "coordinated_share_pooled_pct": (None if coord.isna().all() or gap_sum <= 1e-12 else
                                             100.0 * float((seq - coord).sum()) / gap_sum),
        }
    out["notes"] = {
        "joint_loses": ("a vehicle on which every plan the joint procedure produced (coupled, frozen, coordinated, "
                        "refined) needs more energy as driven than the sequential plan; the returned joint plan is "
                        "then the sequential one (vehicles_returned_sequential counts ties too)"),
        "coordinated_share_pooled_pct": "sum over vehicles of (sequential - coordinated) / sum of (sequential - joint)",
        "traffic": "each vehicle alone in the background traffic of its batch's SUMO seed (module notes)",
    }
    return out


def fleet_markdown(summary: dict) -> str:
    """``fleet.md``: the fleet summary as a table."""
    def f(d):
        return "—" if d is None or d["mean"] is None or not np.isfinite(d["mean"]) else \
            f"{d['mean']:.2f} [{d['ci95'][0]:.2f}, {d['ci95'][1]:.2f}]"

    net = summary.get("network")
    which = "corridor vehicles" if net is None else f"vehicles of the network study on {Path(net['net']).name}"
    lines = [f"Joint vs sequential over {summary['vehicles']} {which} ({summary['failed']} failed); "
             f"{summary['interval']}.", "",
             "| battery | vehicles | gap as driven [%] | gap as planned [%] | best decomposition's gap [%] | "
             "joint loses | returned the sequential plan | coordinated: gap recovered per vehicle [%] / pooled [%] |",
             "|---|---|---|---|---|---|---|---|"]
    for b, r in summary["batteries"].items():
        pooled = "—" if r["coordinated_share_pooled_pct"] is None else f"{r['coordinated_share_pooled_pct']:.1f}"
        lines.append(f"| {b} | {r['vehicles']} | {f(r['gap_pct'])} | {f(r['planned_gap_pct'])} | "
                     f"{f(r['decomposition_best_gap_pct'])} | {r['vehicles_joint_loses']} | "
                     f"{r['vehicles_returned_sequential']} | {f(r['coordinated_recovered_pct'])} / {pooled} |")
    for vid, err in summary["failed_vehicles"].items():
        lines.append(f"\n{vid} failed: {err}")
    return "\n".join(lines) + "\n"


def _plot(table: pd.DataFrame, batteries, path: Path) -> None:
    ok = table[~table["failed"]]
    fig, ax = plt.subplots(figsize=(9, 3.8))
    x = np.arange(len(ok))
    width = 0.8 / max(len(batteries), 1)
    for i, b in enumerate(batteries):
        if f"{b}_gap_pct" in ok.columns:
            ax.bar(x + i * width, ok[f"{b}_gap_pct"].astype(float), width, label=f"{b}: joint")
            if f"{b}_decomposition_gap_pct" in ok.columns:
                ax.plot(x + i * width, ok[f"{b}_decomposition_gap_pct"].astype(float), "k_", ms=8,
                        label="best decomposition" if i == 0 else None)
    ax.set_xticks(x + 0.4 - width / 2, ok["vehicle_id"], rotation=90, fontsize=7)
    ax.set_ylabel("gap to the sequential chain, as driven [%]")
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path)


# ------------------------------------------------------------------------------------ the run
def _save(root: Path, name: str, rec: dict) -> list[Path]:
    """Write a vehicle's unit: its joint run's files (the task's bytes) and ``result.json``; the
    folder holds only them (what an earlier, stopped computation of it left is removed first)."""
    d = root / name
    if d.exists():
        shutil.rmtree(d)
    files = [io.atomic_write_bytes(d / rel, data) for rel, data in (rec.get("files") or {}).items()]
    files.append(io.write_json(d / "result.json", {k: v for k, v in rec.items() if k not in ("summary", "files")}
                               | ({} if rec["failed"] else {"summary_file": "summary.json"})))
    return files


def _load(root: Path, name: str):
    d = root / name
    try:
        rec = io.read_json(d / "result.json", "saved vehicle result")
        if not rec["failed"]:
            rec["summary"] = io.read_json(d / "summary.json", "saved joint summary")
    except (FileNotFoundError, io.ResultFileError, KeyError, TypeError):
        return None
    return rec


def run(config: JointFleetConfig, rd: rundir.RunDir, engine: engines.Engine) -> Summary:
    """Run (or resume) the fleet in the run directory ``rd`` on ``engine``; returns the fleet summary
    written to ``fleet_summary.json``."""
    root = rd.work
    opts = config.joint_options
    batteries = batteries_of(opts.get("battery", "both"))
    network = config.network()
    if network is not None:
        load_settings(network=network)   # a network the study cannot use is refused before any run
    units = []
    vehicles = fleet_vehicles(rd, config.n_vehicles, engine, config.vehicle_run, config.quiet,
                              scenario=traces_scenario(opts.get("vehicle")), network=network)
    net_key = network_key(network)   # the built-in corridor's key as it was
    for vid, (meta, traces) in vehicles.items():
        name = f"vehicles/{vid}"
        units.append(engines.Unit(name, rd.unit_key(name, meta, opts, *net_key), joint_vehicle,
                                  (meta, opts, traces, network)))
    t0, count = time.perf_counter(), {"done": 0, "computed": 0}

    def done(name, rec, reused):
        count["done"] += 1
        count["computed"] += not reused
        if config.quiet:
            return
        vid = rec["vehicle"]["vehicle_id"]
        where = f"{count['done']} of {len(units)}"
        if not reused:   # the elapsed time and what it says of the rest, on this engine
            wall = time.perf_counter() - t0
            left = len(units) - count["done"]
            where += f", {wall / 60:.1f} min" + (f", about {wall / count['computed'] * left / 60:.0f} min left"
                                                 if left else "")
        if rec["failed"]:
            print(f"  joint fleet: {vid} failed ({where}): {rec['error']}", flush=True)
            return
        gaps = ", ".join(f"{b} {r['sequential_gap_pct']:.2f} %" for b, r in rec["summary"]["batteries"].items())
        print(f"  joint fleet: {vid} {'loaded' if reused else 'done'} ({where}): gap {gaps}", flush=True)

    records = engines.run_units(rd, engine, units, lambda n, rec: _save(root, n, rec), lambda n: _load(root, n),
                                desc="joint fleet", quiet=config.quiet, on_done=done)
    records = {k.split("/", 1)[1]: v for k, v in records.items()}
    table = fleet_table(records, batteries)
    summary = fleet_summary(table, batteries)
    summary["options"] = {k: v for k, v in opts.items()}
    if network is not None:
        summary["network"] = network
    io.write_csv(root / "vehicles.csv", table)
    io.atomic_write_text(root / "fleet.md", fleet_markdown(summary))
    if not opts.get("no_plot") and (~table["failed"]).any():
        _plot(table, batteries, root / "fleet_gap.png")
    io.write_json(root / "fleet_summary.json", summary)
    return Summary(summary)
