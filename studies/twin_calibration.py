"""A twin driver calibrated to real urban driving (``--twin-driver calibrated``).

``python -m hevptm.studies.twin_calibration [--workers N] [--cache DIR]`` fits the SUMO
car-following parameters of the twins (``study.yaml`` ``twin_fit.car_follow_model``: the IDM's
maximum acceleration, exponent delta, comfortable deceleration and headway tau, or Krauss's
acceleration, deceleration, imperfection sigma, tau and action step) so that the twins' own SUMO
trajectories in the corridor reproduce the acceleration statistics of real urban driving, and writes
``data/corridor/twin_calibration.yaml`` (the fitted driver, the targets, the twin's statistics and the
residuals, each with its source), ``data/corridor/twin_calibration_search.csv`` (every candidate
tried) and ``data/corridor/twin_calibration.png`` (the twin's and the references' acceleration
distributions overlaid).  With ``--cache DIR`` every finished candidate's traces are kept there (keyed
by the driver, the SUMO seed and demand and the corridor's files by content): a stopped fit re-run
with the same command resumes where it stopped.

References (real-world derived urban driving, 1 s; ``data/cycles/``): the UDDS (the EPA's urban
schedule, derived from real Los Angeles driving) and the NREL TSDC GPS trip 42648 (a real trip,
as shipped in FASTSim 2.1.5).  The target of each statistic is stated in ``study.yaml``
(``twin_fit.target_*``): the mean of the two references (why, there); the residual is
``100 (twin - target) / target`` (:func:`residual_pct`).

Statistics (:func:`driving_statistics`, on 1-s speeds): mean and 95th percentile of the positive
accelerations and of the decelerations (steps beyond ``accel_threshold_mps2``), the relative
positive acceleration ``RPA = sum(v a+ dt) / distance`` and the stops per km (the corridor
study's stop hysteresis).  The twins are measured in the corridor's queued conditions (the PM
peak demand) and in free flow (``free_flow_demand_scale`` of it), one batch of study vehicles
each (``study.yaml``'s release schedule, SUMO seed ``sumo_seed``), pooled.

The search is coarse and cheap (two SUMO runs a candidate; the ideal and human twins first, for
comparison).  IDM: acceleration x delta on their grids (at the first tau and the middle
deceleration), then deceleration x tau at the best pair.  Krauss: acceleration x sigma, then
deceleration x action step at the best pair, then tau.  The best candidate is the one with the
least objective among those whose checked statistics are within ``tolerance_pct`` (else the one
closest to it); the objective is the sum of squared relative residuals of RPA, mean positive
acceleration and stops per km (the checked statistics, :data:`CHECKED`) plus a quarter weight on
the other three.  The fit must bring the checked statistics within ``tolerance_pct`` of their
targets; the script says whether it did (exit status 1 if not), and
``tests/test_twin_calibration.py`` checks the committed result.
"""

from __future__ import annotations

import argparse
import dataclasses
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402

from hevptm.formulations.cycles import load_trace  # noqa: E402
from hevptm.formulations.params import Validated, choice, data_path, load_section, param  # noqa: E402
from hevptm.sim.corridor_run import RUN_ERRORS, simulate_run  # noqa: E402
from hevptm.sim.sumo import CAR_FOLLOW_MODELS, DriverParams  # noqa: E402

from . import engine as engines  # noqa: E402
from . import io, progress, rundir  # noqa: E402
from .corridor_config import CALIBRATION_FILE, STUDY_FILE, CorridorConfig, load_settings, release_schedule  # noqa: E402
from .corridor_vehicle import count_stops, trace_1s  # noqa: E402
from .plots import save_figure  # noqa: E402

__all__ = ["STATISTICS", "CHECKED", "REFERENCES", "TwinFitParams", "load_fit_params", "driving_statistics", "residual_pct",
           "reference_statistics", "twin_traces", "fit_twin_driver", "main"]

#: The statistics (name, unit) of :func:`driving_statistics`.
STATISTICS = (("accel_mean_mps2", "m/s^2"), ("accel_p95_mps2", "m/s^2"), ("decel_mean_mps2", "m/s^2"),
              ("decel_p95_mps2", "m/s^2"), ("rpa_mps2", "m/s^2"), ("stops_per_km", "1/km"))
#: The statistics the fit must bring within the tolerance (the others enter with a quarter weight).
CHECKED = ("rpa_mps2", "accel_mean_mps2", "stops_per_km")
#: Real-world derived urban references: name -> (cycle given to load_trace, source).
REFERENCES = {
    "udds": ("udds", "data/cycles/udds.csv: the EPA Urban Dynamometer Driving Schedule, derived from real Los "
                     "Angeles driving (as shipped in FASTSim 3.1)"),
    "tsdc_42648": (str(data_path("cycles/tsdc_42648.csv")),
                   "data/cycles/tsdc_42648.csv: NREL TSDC real-world GPS trip 42648 (as shipped in FASTSim 2.1.5)"),
}
#: Figures next to the fit (inside ``hevptm.data``).
SEARCH_FILE, FIGURE_FILE = "corridor/twin_calibration_search.csv", "corridor/twin_calibration.png"
_DRIVER_FIELDS = (("car_follow_model", "-"), ("delta", "-"), ("accel_mps2", "m/s^2"), ("decel_mps2", "m/s^2"), ("sigma", "-"), ("tau_s", "s"),
                  ("action_step_s", "s"))


@dataclass(frozen=True)
class TwinFitParams(Validated):
    """Settings of the fit (``data/corridor/study.yaml``, section ``twin_fit``)."""

    SECTION = "twin_fit"
    car_follow_model: str = choice(CAR_FOLLOW_MODELS)
    accel_threshold_mps2: float = param(0.0, 1.0, "m/s^2")
    free_flow_demand_scale: float = param(0.1, 1.0, "-")
    sumo_seed: int = param(0, 1_000_000, "-")
    tolerance_pct: float = param(0.0, 100.0, "%")
    accel_grid_mps2: tuple = param(0.1, 10.0, "m/s^2", length=4)
    sigma_grid: tuple = param(0.0, 1.0, "-", length=3)
    decel_grid_mps2: tuple = param(0.1, 10.0, "m/s^2", length=3)
    action_step_grid_s: tuple = param(0.1, 10.0, "s", length=2)
    tau_grid_s: tuple = param(0.1, 10.0, "s", length=3)
    idm_accel_grid_mps2: tuple = param(0.1, 10.0, "m/s^2", length=3)
    idm_delta_grid: tuple = param(1.0, 10.0, "-", length=3)
    idm_decel_grid_mps2: tuple = param(0.1, 10.0, "m/s^2", length=3)
    idm_tau_grid_s: tuple = param(0.1, 10.0, "s", length=2)
    idm_action_step_s: float = param(0.1, 10.0, "s")
    target_accel_mean_mps2: float = param(0.01, 10.0, "m/s^2")
    target_accel_p95_mps2: float = param(0.01, 10.0, "m/s^2")
    target_decel_mean_mps2: float = param(0.01, 10.0, "m/s^2")
    target_decel_p95_mps2: float = param(0.01, 10.0, "m/s^2")
    target_rpa_mps2: float = param(0.001, 10.0, "m/s^2")
    target_stops_per_km: float = param(0.001, 50.0, "1/km")

    def targets(self) -> dict:
        """``{statistic: target}`` of the :data:`STATISTICS` (the references' mean, stated in ``study.yaml``)."""
        return {k: getattr(self, f"target_{k}") for k, _ in STATISTICS}


def load_fit_params(path: str | Path | None = None, **overrides) -> TwinFitParams:
    """Read :class:`TwinFitParams` (default ``data/corridor/study.yaml``)."""
    return load_section(TwinFitParams, path, STUDY_FILE, **overrides)


def driving_statistics(traces, accel_threshold_mps2: float, stop_mps: float, go_mps: float,
                       step_s: float = 1.0) -> dict:
    """Acceleration statistics of one or several speed traces, pooled.

    Parameters
    ----------
    traces : sequence of array
        Speeds [m/s] at a uniform step ``step_s`` [s].
    accel_threshold_mps2 : float
        A step accelerates (decelerates) when its acceleration exceeds ``+threshold``
        (falls below ``-threshold``) [m/s²].
    stop_mps, go_mps : float
        Stop hysteresis [m/s] (:func:`~hevptm.studies.corridor_vehicle.count_stops`, counted from
        the first time the trace exceeds ``go_mps``: a standstill at the start is not a stop).

    Returns
    -------
    dict
        ``accel_mean_mps2``, ``accel_p95_mps2`` (positive accelerations), ``decel_mean_mps2``,
        ``decel_p95_mps2`` (decelerations, as positive numbers) [m/s²], ``rpa_mps2`` (relative
        positive acceleration, ``sum(v_mid a+ dt) / distance``) [m/s²], ``stops_per_km`` [1/km]
        and ``distance_km`` [km].
    """
    pos, neg, va, dist_m, stops = [], [], 0.0, 0.0, 0
    for v in traces:
        v = np.asarray(v, dtype=float)
        a = np.diff(v) / step_s
        v_mid = 0.5 * (v[1:] + v[:-1])
        pos.append(a[a > accel_threshold_mps2])
        neg.append(-a[a < -accel_threshold_mps2])
        va += float(np.sum(v_mid * np.clip(a, 0.0, None)) * step_s)
        dist_m += float(np.sum(v_mid) * step_s)
        moving = np.flatnonzero(v > go_mps)
        stops += count_stops(v[moving[0]:], stop_mps, go_mps) if moving.size else 0  # not the standstill at the start
    pos, neg = np.concatenate(pos), np.concatenate(neg)
    return dict(accel_mean_mps2=float(pos.mean()), accel_p95_mps2=float(np.percentile(pos, 95)),
                decel_mean_mps2=float(neg.mean()), decel_p95_mps2=float(np.percentile(neg, 95)),
                rpa_mps2=va / dist_m, stops_per_km=stops / (dist_m / 1000.0), distance_km=dist_m / 1000.0)


def _accelerations(traces, threshold: float) -> np.ndarray:
    a = np.concatenate([np.diff(np.asarray(v, dtype=float)) for v in traces])
    return a[np.abs(a) > threshold]


def reference_statistics(fit: TwinFitParams, stop_mps: float, go_mps: float) -> dict:
    """``{name: statistics}`` of the :data:`REFERENCES` and ``"target"``: the fit's targets as
    ``study.yaml`` states them (:meth:`TwinFitParams.targets`, the references' mean)."""
    out = {name: driving_statistics([load_trace(spec)["v_mps"]], fit.accel_threshold_mps2, stop_mps, go_mps)
           for name, (spec, _) in REFERENCES.items()}
    out["target"] = fit.targets()
    return out


def residual_pct(value: float, target: float) -> float:
    """Relative residual of ``value`` against its target, ``100 (value - target) / target`` [%]."""
    return 100.0 * (value - target) / target


def twin_traces(driver: DriverParams, fit: TwinFitParams) -> list[np.ndarray]:
    """1-s speeds of one batch of twins driven by ``driver``, queued (study demand) and in free flow.

    Two SUMO runs (the study's first batch, SUMO seed ``fit.sumo_seed``); module-level, so it can
    run as an engine task.
    """
    settings = load_settings()
    settings = dataclasses.replace(settings, twin_drivers={**settings.twin_drivers, "calibrated": driver})
    out = []
    for scale in (1.0, fit.free_flow_demand_scale):
        cfg = CorridorConfig.defaults(twin_driver="calibrated", demand_scale=scale)
        sched = release_schedule(cfg.replace(n_vehicles=cfg.batch_size))
        rel = [(r.vehicle_id, r.release_s, r.lane) for r in sched.itertuples()]
        runs, _ = simulate_run(fit.sumo_seed, rel, (), cfg, settings)
        out += [trace_1s(runs[vid].trajectory)["v_mps"].to_numpy() for vid, _, _ in rel]
    return out


def _objective(stats: dict, refs: dict) -> float:
    return sum((1.0 if k in CHECKED else 0.25) * (residual_pct(stats[k], refs["target"][k]) / 100.0) ** 2
               for k, _ in STATISTICS)


def _cached_traces(driver: DriverParams, fit: TwinFitParams, cache: Path | None):
    """The candidate's traces from ``cache`` (a folder of ``.npz`` files keyed by the driver, the fit's
    SUMO seed and free-flow demand, the corridor files by content, the corridor defaults and the code
    version), or None."""
    if cache is None:
        return None, None
    files = load_settings().files  # what the traces depend on (not the other twins' drivers, nor the targets), by content
    files = {k: rundir.file_digest(v) if isinstance(v, Path) else v for k, v in dataclasses.asdict(files).items()}
    key = rundir.fingerprint("twin traces", driver, fit.sumo_seed, fit.free_flow_demand_scale, files,
                             CorridorConfig.defaults(), rundir.code_version())
    f = Path(cache) / f"{key[:24]}.npz"
    if not f.is_file():
        return None, f
    with np.load(f) as z:
        return [z[k] for k in sorted(z.files, key=int)], f


def _worst_checked_pct(stats: dict, refs: dict) -> float:
    """The largest residual of the checked statistics [%] (:func:`residual_pct`, in magnitude)."""
    return max(abs(residual_pct(stats[k], refs["target"][k])) for k in CHECKED)


def fit_twin_driver(fit: TwinFitParams, engine: engines.Engine, quiet: bool = False, cache: Path | None = None):
    """The coarse search (module docstring).

    Returns
    -------
    (driver, search, references, traces)
        The best :class:`DriverParams`, the table of every candidate (its parameters, statistics
        and objective; the ideal and human twins as two extra rows, stage ``ideal``/``human``), the
        reference statistics and ``{"calibrated"|"ideal"|"human": traces}``.
    """
    scoring = load_settings().scoring
    refs = reference_statistics(fit, scoring.stop_speed_mps, scoring.go_speed_mps)
    rows, tried = [], {}  # tried: driver -> (objective, traces)

    def evaluate(stage: str, drivers: list[DriverParams]) -> None:
        drivers = [d for d in dict.fromkeys(drivers) if d not in tried]
        found = []
        for i, d in enumerate(drivers):
            tr, f = _cached_traces(d, fit, cache)
            if tr is not None:
                found.append((d, tr))
            else:
                engine.submit(twin_traces, d, fit, key=f"twin-{stage}-{i}", meta={"driver": d, "file": f})
        done = []
        for task in engine.as_completed():  # each candidate kept as it finishes: a stopped fit resumes from the cache
            d, f = task.meta["driver"], task.meta["file"]
            if isinstance(task.exception(), RUN_ERRORS):  # a jammed candidate is left out (and tried again on a re-run)
                progress.say(f"  twin fit [{stage}] {d}: {task.exception()}", quiet=quiet)
                continue
            tr = task.result()
            if f is not None:
                f.parent.mkdir(parents=True, exist_ok=True)
                tmp = f.with_name(f.stem + ".part.npz")
                np.savez(tmp, **{str(i): v for i, v in enumerate(tr)})
                tmp.replace(f)
            done.append((d, tr, f))
        for d, tr in found + [(d, tr) for d, tr, _ in done]:
            st = driving_statistics(tr, fit.accel_threshold_mps2, scoring.stop_speed_mps, scoring.go_speed_mps)
            obj = _objective(st, refs)
            worst = _worst_checked_pct(st, refs)
            rows.append(dict(stage=stage, **dataclasses.asdict(d), **st, objective=obj, worst_checked_pct=worst))
            tried[d] = (obj, tr, worst)
            progress.say(f"  twin fit [{stage}] {d.model} accel {d.accel_mps2} decel {d.decel_mps2} delta {d.delta} sigma "
                         f"{d.sigma} tau {d.tau_s} step {d.action_step_s}: RPA {st['rpa_mps2']:.3f}, a+ {st['accel_mean_mps2']:.3f}, "
                         f"stops/km {st['stops_per_km']:.2f} -> {obj:.4f}", quiet=quiet)

    def best(pool) -> DriverParams:
        # within the tolerance on the checked statistics first (the fit's requirement), then the objective
        return min((d for d in pool if d in tried), key=lambda d: (tried[d][2] > fit.tolerance_pct, tried[d][0] if tried[d][2] <= fit.tolerance_pct
                                        else tried[d][2]))

    settings = load_settings()
    for name in ("ideal", "human"):  # first: cheap to compare with, and a run stopped later keeps them
        evaluate(name, [settings.twin_drivers[name]])
    fitted = set()
    for stage, drivers in _search_stages(fit):
        d = best(fitted) if fitted else None
        cands = drivers(d)
        evaluate(stage, cands)
        fitted.update(cands)
    d = best(fitted)
    traces = {"calibrated": tried[d][1], **{name: tried[settings.twin_drivers[name]][1] for name in ("ideal", "human")}}
    return d, pd.DataFrame(rows), refs, traces


def _search_stages(fit: TwinFitParams) -> list:
    """``[(stage, drivers(best so far))]`` of the coarse search of ``fit.car_follow_model`` (module docstring)."""
    rep = dataclasses.replace
    if fit.car_follow_model == "IDM":
        d0 = DriverParams(car_follow_model="IDM", sigma=0.0, action_step_s=fit.idm_action_step_s,
                          tau_s=fit.idm_tau_grid_s[0], accel_mps2=fit.idm_accel_grid_mps2[0],
                          decel_mps2=fit.idm_decel_grid_mps2[1], delta=fit.idm_delta_grid[0])
        return [("accel x delta", lambda _: [rep(d0, accel_mps2=a, delta=x) for a in fit.idm_accel_grid_mps2
                                             for x in fit.idm_delta_grid]),
                ("decel x tau", lambda d: [rep(d, decel_mps2=b, tau_s=t) for b in fit.idm_decel_grid_mps2
                                           for t in fit.idm_tau_grid_s])]
    d0 = DriverParams(sigma=fit.sigma_grid[1], action_step_s=fit.action_step_grid_s[0], tau_s=fit.tau_grid_s[1],
                      accel_mps2=fit.accel_grid_mps2[0], decel_mps2=fit.decel_grid_mps2[1])
    return [("accel x sigma", lambda _: [rep(d0, accel_mps2=a, sigma=x) for a in fit.accel_grid_mps2
                                         for x in fit.sigma_grid]),
            ("decel x action step", lambda d: [rep(d, decel_mps2=b, action_step_s=h) for b in fit.decel_grid_mps2
                                               for h in fit.action_step_grid_s]),
            ("tau", lambda d: [rep(d, tau_s=t) for t in fit.tau_grid_s])]


def _entry(value, unit: str, source: str) -> dict:
    return dict(value=value if isinstance(value, str) else round(float(value), 4), unit=unit, source=source)


def write_calibration(driver: DriverParams, search: pd.DataFrame, refs: dict, fit: TwinFitParams,
                      twin_stats: dict, folder: Path | None = None) -> list[Path]:
    """Write the calibration file, the search table and the figure's data (see the module docstring)."""
    f = Path(folder) / Path(CALIBRATION_FILE).name if folder else data_path(CALIBRATION_FILE)
    how = (f"fitted by python -m hevptm.studies.twin_calibration (coarse search on study.yaml twin_fit's grids, "
           f"{driver.model}; data/corridor/twin_calibration_search.csv)")
    doc = {"twin_calibrated": {name: _entry(getattr(driver, name), unit, how) for name, unit in _DRIVER_FIELDS
                               if getattr(driver, name) is not None}}
    for name, (_, source) in REFERENCES.items():
        doc[f"reference_{name}"] = {k: _entry(refs[name][k], u, source) for k, u in STATISTICS}
    doc["targets"] = {k: _entry(refs["target"][k], u, f"data/corridor/study.yaml twin_fit target_{k}: the mean of the "
                                f"references {' and '.join(REFERENCES)}") for k, u in STATISTICS}
    doc["twin"] = {k: _entry(twin_stats[k], u, "the calibrated twins' SUMO trajectories (1 s): the study's first "
                              f"batch at demand 1.0 and {fit.free_flow_demand_scale:g}, SUMO seed {fit.sumo_seed}")
                   for k, u in STATISTICS}
    doc["residuals"] = {f"{k}_pct": _entry(residual_pct(twin_stats[k], refs["target"][k]), "%",
                                           "(twin - target) / target" + (f"; checked, tolerance {fit.tolerance_pct:g} %"
                                                                        if k in CHECKED else "; not checked"))
                        for k, _ in STATISTICS}
    header = ("# The calibrated twin driver (--twin-driver calibrated): fitted SUMO car-following parameters, the real-driving\n"
              "# targets, the twins' statistics and the residuals. Written by python -m\n"
              "# hevptm.studies.twin_calibration; re-run it rather than editing this file.\n")
    paths = [io.atomic_write_text(f, header + yaml.safe_dump(doc, sort_keys=False, width=200))]
    paths.append(io.write_csv(f.with_name(Path(SEARCH_FILE).name), search))
    return paths


def plot_distributions(traces: dict, refs_traces: dict, threshold: float, path: Path) -> Path:
    """Histograms of the accelerations beyond the threshold: the references against the twins."""
    fig, ax = plt.subplots(figsize=(8, 3.8))
    bins = np.arange(-4.0, 3.01, 0.1)
    for name, tr in refs_traces.items():
        ax.hist(_accelerations(tr, threshold), bins=bins, density=True, histtype="stepfilled", alpha=0.3,
                label=f"reference: {name}")
    for name, style in (("calibrated", "-"), ("ideal", ":"), ("human", "--")):
        if name in traces:
            ax.hist(_accelerations(traces[name], threshold), bins=bins, density=True, histtype="step", lw=1.6,
                    ls=style, label=f"{name} twins (SUMO)")
    ax.set_xlabel(f"acceleration over 1 s (|a| > {threshold:g} m/s²) [m/s²]")
    ax.set_ylabel("density [s²/m]")
    ax.set_yscale("log")
    ax.set_title("Twin drivers against real urban driving: acceleration distributions")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return save_figure(fig, path)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--workers", type=int, default=1, help="engine workers (default 1)")
    p.add_argument("--out", default=None, help="folder for the files (default: the data folder itself)")
    p.add_argument("--cache", default=None, help="folder keeping every candidate's traces (a re-run reuses them)")
    p.add_argument("--quiet", action="store_true")
    a = p.parse_args(argv)
    fit = load_fit_params()
    with engines.open_engine(a.workers) as eng:
        driver, search, refs, traces = fit_twin_driver(fit, eng, a.quiet, a.cache)
    scoring = load_settings().scoring
    stats = driving_statistics(traces["calibrated"], fit.accel_threshold_mps2, scoring.stop_speed_mps,
                               scoring.go_speed_mps)
    paths = write_calibration(driver, search, refs, fit, stats, a.out)
    refs_tr = {n: [load_trace(spec)["v_mps"].to_numpy()] for n, (spec, _) in REFERENCES.items()}
    fig = Path(a.out) / Path(FIGURE_FILE).name if a.out else data_path(FIGURE_FILE)
    paths.append(plot_distributions(traces, refs_tr, fit.accel_threshold_mps2, fig))
    worst = _worst_checked_pct(stats, refs)
    ok = worst <= fit.tolerance_pct
    print(f"twin calibration: {driver}; worst checked residual {worst:.1f} % "
          f"({'within' if ok else 'OUTSIDE'} {fit.tolerance_pct:g} %) -> {', '.join(str(x) for x in paths)}")
    return 0 if ok else 1


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
