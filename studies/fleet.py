"""The fleet: every study's vehicles as tasks on one engine (:func:`run_studies`), with retries on
other SUMO seeds, resume from the run directory's saved units and the run's timings
(:func:`fleet_timings`).  See :mod:`hevptm.studies.corridor` (tasks, retries, resume).

Every vehicle is a unit of the run directory's one store (:class:`~hevptm.studies.engine.UnitStore`):
reused when its key matches and its files are as saved, saved and read back when it is scored
(or has failed every attempt).  Its computation is not one task (its SUMO runs are shared with
other vehicles and retried on other seeds), so the fleet drives the store itself rather than
:func:`~hevptm.studies.engine.run_units`.
"""

from __future__ import annotations

import contextlib
from dataclasses import asdict, dataclass, field
from pathlib import Path

import pandas as pd

from hevptm.formulations.scenario import Scenario
from hevptm.sim.corridor_run import RUN_ERRORS, RunFailed, baseline_run, eco_run

from . import engine as engines
from . import io, progress, rundir
from .corridor_config import CorridorConfig, CorridorSettings, release_schedule
from .corridor_vehicle import score_vehicle

__all__ = ["RUN_ERRORS", "Study", "FleetResult", "run_studies", "fleet_timings"]

@dataclass(frozen=True)
class Study:
    """One corridor study of a run: its configuration, its settings and where its files go.

    Attributes
    ----------
    name : str
        Its folder inside the run directory (``""``: the run directory itself), e.g.
        ``"ideal_500m"`` or ``"scenarios/comm_range_m-200_seed-0"``.
    cfg : CorridorConfig
    settings : CorridorSettings
    """

    name: str
    cfg: CorridorConfig
    settings: CorridorSettings

    def folder(self, root: Path) -> Path:
        """The study's folder under the run directory ``root``."""
        return Path(root) / self.name if self.name else Path(root)

    def unit(self, vid: str) -> str:
        """The unit name of vehicle ``vid`` (its record ``<unit>.json``)."""
        return f"{self.name}/vehicles/{vid}" if self.name else f"vehicles/{vid}"


@dataclass
class FleetResult:
    """What :func:`run_studies` did.

    Attributes
    ----------
    records : dict
        ``{study name: {vehicle_id: record}}`` — the saved records as read back (a failed vehicle's
        record has ``failed: true`` and its ``attempts``).
    reused : int
        Vehicles loaded from saved units.
    runs : dict
        SUMO runs simulated by kind (``baseline``, ``eco``), attempts that failed included.
    failed_runs : int
        SUMO runs that gridlocked or overran (retried with other seeds where attempts remain).
    run_stats : list of dict
        ``{kind, sim_time_s, wall_s, plans, plan_solve_s, control_s}`` of every finished run.
    plan_solve_s : float
        IPOPT time of the scored vehicles' plans [s].
    costs : pandas.DataFrame
        :meth:`~hevptm.studies.engine.Engine.costs` of the engine (empty when nothing ran).
    engine : str
        The engine's description (``""`` when nothing ran).
    """

    records: dict
    reused: int = 0
    runs: dict = field(default_factory=lambda: {"baseline": 0, "eco": 0})
    failed_runs: int = 0
    run_stats: list = field(default_factory=list)
    plan_solve_s: float = 0.0
    costs: pd.DataFrame | None = None
    engine: str = ""
    workers: int = 0


class _Vehicle:
    """Book-keeping of one vehicle to compute (in the process that holds the run directory)."""

    def __init__(self, study: Study, meta: dict, releases: tuple, unit: str, key: str):
        self.study, self.meta, self.releases, self.unit, self.key = study, meta, releases, unit, key
        self.vid = meta["vehicle_id"]
        self.attempt = 0
        self.errors: list[dict] = []
        self.eco = self.base = None
        self.seed = None


def _fp(*parts) -> str:
    return rundir.fingerprint(*parts)[:20]


def _baseline_inputs(cfg: CorridorConfig, settings: CorridorSettings) -> tuple:
    """What a baseline run depends on besides its seed and releases (not the controller's settings)."""
    return (cfg.direction, cfg.demand_scale, cfg.trip_budget_s, cfg.twin_driver, settings.twin_drivers,
            settings.files)


def _eco_inputs(cfg: CorridorConfig, settings: CorridorSettings) -> tuple:
    """What an eco run depends on besides its seed, releases and eco vehicles."""
    return (_baseline_inputs(cfg, settings), cfg.comm_range_m, cfg.controller, settings.ecodrive, settings.queue,
            settings.limits, settings.scenario.plant, cfg.info, settings.information)


def _vehicle_inputs(study: Study, releases: tuple) -> tuple:
    """Everything a vehicle's record depends on (its unit key, with the data and code versions)."""
    cfg = {k: v for k, v in asdict(study.cfg).items() if k != "n_vehicles"}
    return ("corridor vehicle", cfg, [list(r) for r in releases], study.settings)


def _read_record(path: Path):
    """A saved vehicle record, or None (with a message naming the file) if it cannot be read."""
    try:
        rec = io.read_json(path, "saved vehicle")
    except FileNotFoundError:
        return None
    except io.ResultFileError as exc:
        progress.say(f"  corridor: {exc.args[0].split(';')[0]}; the vehicle is simulated again")
        return None
    if not isinstance(rec, dict) or not ("row" in rec or rec.get("failed")):
        progress.say(f"  corridor: saved vehicle {path} is not a vehicle record; the vehicle is simulated again")
        return None
    return rec


class _Fleet:
    """The dynamic task loop of :func:`run_studies` (see there)."""

    def __init__(self, rd: rundir.RunDir, studies: list[Study], make_engine, retry_failed: bool, quiet: bool):
        self.rd, self.studies, self.make_engine = rd, studies, make_engine
        self.retry_failed, self.quiet = retry_failed, quiet
        self._by_unit: dict[str, _Vehicle] = {}
        self.store = engines.UnitStore(rd, self._write, self._read)
        self.result = FleetResult(records={st.name: {} for st in studies})
        self._waiters: dict[int, list[_Vehicle]] = {}
        self._refs: dict[int, list] = {}
        self._status: dict[int, BaseException | None] = {}
        self._shared: dict[int, object] = {}
        self._scenarios: dict[tuple, Scenario] = {}
        self._fps: dict[tuple, str] = {}
        self.eng: engines.Engine | None = None
        self.pb = None
        self.n_todo = 0

    # -- planning ------------------------------------------------------------------------------
    def _todo(self) -> list[_Vehicle]:
        todo = []
        for st in self.studies:
            sched = release_schedule(st.cfg)
            for _, rows in sched.groupby("batch", sort=True):
                rel = tuple((str(r.vehicle_id), float(r.release_s), int(r.lane)) for r in rows.itertuples())
                for meta in rows.to_dict("records"):
                    unit = st.unit(meta["vehicle_id"])
                    v = _Vehicle(st, meta, rel, unit, self.rd.unit_key(unit, *_vehicle_inputs(st, rel)))
                    self._by_unit[unit] = v
                    rec = self._load(v)
                    if rec is not None:
                        self.result.records[st.name][v.vid] = rec
                        self.result.reused += 1
                    else:
                        todo.append(v)
        return todo

    def _load(self, v: _Vehicle):
        """A saved vehicle to reuse (one saved as failed only without ``retry_failed``), or None."""
        rec = self.store.reuse(v.unit, v.key)
        if rec is None or not rec.get("failed"):
            return rec
        if not self.retry_failed:
            progress.say(f"  corridor: {v.unit} failed every attempt in an earlier run (recorded in its "
                         "vehicles/ file); it is reported as failed again, --retry-failed simulates it again",
                         quiet=self.quiet)
        return None if self.retry_failed else rec

    def _read(self, unit: str):
        """Unit ``unit`` as saved (its record; a scored vehicle's traces must be there), or None."""
        v = self._by_unit[unit]
        folder = v.study.folder(self.rd.path)
        rec = _read_record(folder / "vehicles" / f"{v.vid}.json")
        if rec is None or rec.get("failed"):
            return rec
        if not all((folder / "traces" / f"{v.vid}_{m}.csv").is_file() for m in ("eco", "baseline")):
            progress.say(f"  corridor: the traces of {v.unit} are missing; the vehicle is simulated again")
            return None
        return rec

    def _write(self, unit: str, rec: dict) -> list[Path]:
        """Write a vehicle's files: a scored one's record and traces, or a failed one's attempts."""
        v = self._by_unit[unit]
        folder = v.study.folder(self.rd.path)
        if rec.get("failed"):
            return [io.write_json(folder / "vehicles" / f"{v.vid}.json", rec)]
        files = [io.atomic_write_text(folder / "traces" / f"{v.vid}_{mode}.csv", rec["trace_csv"][mode])
                 for mode in ("baseline", "eco")]
        saved = {k: rec[k] for k in ("row", "crossings", "overrides", "plans", "predictions")}
        return [*files, io.write_json(folder / "vehicles" / f"{v.vid}.json", saved)]

    # -- submitting ------------------------------------------------------------------------------
    def _share(self, settings: CorridorSettings):
        h = self._shared.get(id(settings))
        if h is None:
            h = self._shared[id(settings)] = self.eng.share(settings)
        return h

    def _key(self, what: str, st: Study) -> str:
        k = (what, id(st.cfg), id(st.settings))
        if k not in self._fps:
            inputs = _baseline_inputs(st.cfg, st.settings) if what == "baseline" else _eco_inputs(st.cfg, st.settings)
            self._fps[k] = _fp(what, inputs)
        return self._fps[k]

    def _run_task(self, kind: str, key: str, fn, args, v: _Vehicle):
        task = self.eng.submit(fn, *args, key=key, meta={"kind": kind})
        if id(task) not in self._refs:
            self._refs[id(task)] = [task, 0]
            self.pb.total += 1
            self.pb.refresh()
        self._refs[id(task)][1] += 1
        self._waiters.setdefault(id(task), []).append(v)
        return task

    def _need(self, v: _Vehicle) -> None:
        st, cfg = v.study, v.study.cfg
        v.seed = cfg.sumo_seed(v.meta["batch"], v.attempt)
        sh = self._share(st.settings)
        rel = v.releases
        v.base = self._run_task("baseline", f"baseline-{_fp(self._key('baseline', st), v.seed, rel)}", baseline_run,
                                (v.seed, rel, cfg, sh), v)
        if cfg.design == "isolated":
            v.eco = self._run_task("eco", f"eco-{_fp(self._key('eco', st), v.seed, rel, v.vid)}", eco_run,
                                   (v.seed, rel, (v.vid,), cfg, sh), v)
        else:
            v.eco = self._run_task("eco", f"ecobatch-{_fp(self._key('eco', st), v.seed, rel)}", eco_run,
                                   (v.seed, rel, tuple(r[0] for r in rel), cfg, sh), v)

    def _unref(self, task) -> None:
        ref = self._refs.get(id(task))
        if ref is None:
            return
        ref[1] -= 1
        if ref[1] <= 0:
            del self._refs[id(task)]
            self._status.pop(id(task), None)
            self.eng.release(task)

    def _scenario(self, st: Study) -> Scenario:
        k = (id(st.settings), st.cfg.battery)
        if k not in self._scenarios:
            self._scenarios[k] = st.settings.scenario.updated(battery=st.cfg.battery)
        return self._scenarios[k]

    # -- consuming -------------------------------------------------------------------------------
    def _finished(self, task) -> None:
        kind = task.meta["kind"]
        if kind == "score":
            v = task.meta["vehicle"]
            self._save(v, task.result())  # an unexpected failure of scoring stops the run
            self._unref(v.eco)
            self._unref(v.base)
            return
        exc = task.exception()
        if exc is not None and not isinstance(exc, RUN_ERRORS):
            raise exc
        if exc is None and isinstance(task.result(), RunFailed):
            exc = task.result()
        self._status[id(task)] = exc
        self.result.runs[kind] += 1
        if exc is None:
            self.result.run_stats.append(dict(kind=kind, **task.result()[1]))
        else:
            self.result.failed_runs += 1
        for v in self._waiters.pop(id(task), []):
            self._check(v)

    def _check(self, v: _Vehicle) -> None:
        if id(v.eco) not in self._status or id(v.base) not in self._status:
            return
        errors = [(name, self._status[id(t)]) for name, t in (("eco", v.eco), ("baseline", v.base))
                  if self._status[id(t)] is not None]
        if not errors:
            meta = dict(v.meta, sumo_seed=v.seed, attempt=v.attempt)
            self.eng.submit(score_vehicle, meta, v.eco, v.base, v.study.settings.scoring, self._scenario(v.study),
                            getattr(v.study.settings.files, "eco_route", None), key=f"score-{_fp(v.unit, v.key)}-{v.attempt}", meta={"kind": "score", "vehicle": v},
                            priority=1)
            self.pb.total += 1
            self.pb.refresh()
            return
        text = "; ".join(f"{name} run: {e.error if isinstance(e, RunFailed) else type(e).__name__}: {e}"
                         for name, e in errors)
        v.errors.append(dict(sumo_seed=v.seed, attempt=v.attempt, error=text))
        self._unref(v.eco)
        self._unref(v.base)
        more = v.attempt + 1 < v.study.cfg.max_attempts
        progress.say(f"  corridor: {v.unit} (SUMO seed {v.seed}): {text}"
                     + (f"; trying SUMO seed {v.study.cfg.sumo_seed(v.meta['batch'], v.attempt + 1)}" if more else
                        f"; FAILED after {v.study.cfg.max_attempts} attempt(s)"), quiet=self.quiet)
        if more:
            v.attempt += 1
            self._need(v)
        else:
            self._save_failed(v)

    def _save(self, v: _Vehicle, rec: dict) -> None:
        self.result.plan_solve_s += rec.get("plan_solve_s", 0.0)
        self.result.records[v.study.name][v.vid] = self.store.commit(v.unit, v.key, rec)
        self.n_done += 1
        progress.say(f"  corridor: {v.unit} (SUMO seed {v.seed}): saving {rec['row']['saving_pct']:+.1f} %; "
                     f"{self.n_done}/{self.n_todo} computed", quiet=self.quiet)

    def _save_failed(self, v: _Vehicle) -> None:
        self.result.records[v.study.name][v.vid] = self.store.commit(
            v.unit, v.key, dict(vehicle_id=v.vid, failed=True, attempts=v.errors))
        self.n_done += 1

    def run(self) -> FleetResult:
        todo = self._todo()
        self.n_todo, self.n_done = len(todo), 0
        n_all = sum(len(r) for r in self.result.records.values()) + len(todo)
        progress.say(f"corridor: {n_all} vehicle(s) in {len(self.studies)} study(ies); {self.result.reused} "
                     f"already done in {self.rd.path}", quiet=self.quiet)
        if not todo:
            return self.result
        for v in todo:
            self.store.begin(v.unit)
        with self.make_engine() as eng, progress.bar(total=0, desc="corridor tasks", quiet=self.quiet) as pb:
            self.eng, self.pb = eng, pb
            progress.say(f"corridor: {len(todo)} vehicle(s) to simulate on {eng.description}", quiet=self.quiet)
            for v in todo:
                self._need(v)
            for task in eng.as_completed():
                self._finished(task)
                pb.update()
            self.result.costs = eng.costs()
            self.result.engine, self.result.workers = eng.description, eng.n_workers
        return self.result


def run_studies(rd: rundir.RunDir, studies: list[Study], engine=None, *, retry_failed: bool = False,
                quiet: bool = False) -> FleetResult:
    """Compute (or reuse) every vehicle of ``studies`` as tasks on one engine; save each as it is scored.

    For each vehicle not saved with its present key: its batch's baseline run and its eco run
    (isolated design: the batch with only this vehicle under the controller; batched: the
    batch's eco run) are submitted as tasks — identical runs wanted by several vehicles or
    studies (the baseline run of a batch, the batched eco run) run once — and when both have
    finished, its scoring.  A failed run (gridlock, time budget) moves the vehicles it concerns
    to the next SUMO seed; a vehicle out of attempts is saved as failed.  Only this process
    writes the run directory: the records and traces come back from the tasks.

    Parameters
    ----------
    rd : RunDir
        The open run directory (this process holds its lock).
    studies : list of Study
        Distinct ``name``\\ s.
    engine : Engine or callable, optional
        An open :class:`~hevptm.studies.engine.Engine`, or a callable returning a context
        manager that yields one (opened only if something is to be computed); default serial.
    retry_failed : bool
        Compute again the vehicles saved as failed.
    quiet : bool
        No progress bar and no progress lines.
    """
    if len({st.name for st in studies}) != len(studies):
        raise ValueError("studies must have distinct names")
    if engine is None:
        make = engines.Engine
    elif isinstance(engine, engines.Engine):
        def make():
            return contextlib.nullcontext(engine)
    else:
        make = engine
    return _Fleet(rd, studies, make, retry_failed, quiet).run()


def fleet_timings(fleet: FleetResult, wall_s: float) -> dict:
    """``timings.json`` of a fleet run: wall time, engine, task costs by kind, SUMO run statistics."""
    costs = fleet.costs if fleet.costs is not None else pd.DataFrame(columns=["kind", "wall_s", "ok"])
    by_kind = {}
    for kind, g in costs.groupby("kind"):
        w = g["wall_s"].dropna()
        by_kind[str(kind)] = dict(tasks=int(len(g)), failed=int((~g["ok"].astype(bool)).sum()),
                                  total_wall_s=float(w.sum()), mean_wall_s=float(w.mean()) if len(w) else None)
    runs = pd.DataFrame(fleet.run_stats)
    return dict(wall_s=wall_s, engine=fleet.engine or "nothing to compute", workers=fleet.workers,
                vehicles_reused=fleet.reused, sumo_runs=fleet.runs, failed_sumo_runs=fleet.failed_runs,
                tasks=by_kind, task_wall_s=float(costs["wall_s"].dropna().sum()) if len(costs) else 0.0,
                simulated_s=float(runs["sim_time_s"].sum()) if len(runs) else 0.0,
                plan_solve_s=fleet.plan_solve_s)
