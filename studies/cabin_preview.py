"""Stage II with its speed preview removed and degraded: how much of the A/C saving is the preview's.

:func:`run_preview` is the entry point for one H-MPC run with a given preview (``hevptm
attribution`` and other studies call it).  ``hevptm cabin-preview`` (:class:`Config` and
:func:`run`, the study protocol of :mod:`hevptm.studies.protocol`) runs, on one trace, the
constant set-point PI baseline and the H-MPC with no preview, the exact preview, the Stage I plan
as the preview (when the trace CSV carries the plan, ``v_cmd_mps``) and the exact preview degraded
by each noise and lag level of ``data/ac_mpc.yaml`` (section ``ac_preview``), every run scored by
forward simulation on the same plant with the same comfort band
(:func:`hevptm.studies.cabin.run_controller`).  Every run is a unit of the run directory
(``runs/<id>/summary.json``: ``pi``, ``none``, ``exact``, ``plan``, ``noise_<σ>mps``,
``lag_<L>s``; :func:`preview_variants`) and a task on the engine (``--workers``,
``--scheduler``), keyed by the trace, the plan, the scenario and the run's options: a stopped run
resumes from its finished units, a changed option recomputes what it changes.  Once every unit is
done it writes

* ``preview_curve.csv`` — one row per run: ``run, preview, noise_std_mps, lag_s,
  preview_error_mps`` (:func:`hevptm.control.preview.preview_error_mps` over the scheduling
  horizon), ``ac_energy_mj, ac_energy_saving_pct`` (against the PI), ``energy_equiv_mj``, the
  comfort figures after the cool-down and ``failed_solves``;
* ``preview_curve.png`` — A/C saving against preview error, the PI at 0 and the no-preview MPC as
  lines;
* ``summary.json`` — the rows, the split of the exact-preview saving into control quality (PI →
  no preview) and preview (no preview → exact), and whether the no-preview saving lies between
  (:func:`curve_summary`).

``hevptm cabin --preview {none,exact,plan} [--preview-noise σ] [--preview-lag L]`` runs one
preview.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from hevptm.control.preview import speed_preview, preview_error_mps
from hevptm.formulations.cycles import load_trace
from hevptm.formulations.params import ACPreviewParams, choice, load_ac_preview, param
from hevptm.formulations.scenario import Scenario, load_scenario

from . import engine as engines
from . import io, plots, progress, rundir
from .cabin import run_controller
from .protocol import StudyConfig, Summary

__all__ = ["Config", "run", "run_preview", "preview_variants", "preview_unit", "curve_summary", "plot_preview_curve",
           "CURVE_COLUMNS"]

CURVE_COLUMNS = ["run", "preview", "noise_std_mps", "lag_s", "preview_error_mps", "ac_energy_mj",
                 "ac_energy_saving_pct", "energy_equiv_mj", "mean_cabin_after_cooldown_c",
                 "comfort_violation_after_cooldown_c_s", "max_excursion_after_cooldown_c", "failed_solves"]


def run_preview(trace: pd.DataFrame, *, preview: str = "exact", plan=None, noise_std_mps: float = 0.0,
                lag_s: float = 0.0, seed: int | None = None, noise_corr_s: float | None = None,
                scenario: Scenario | None = None, piloting: str = "nlp", sched_period_s: int = 1,
                baseline: dict | None = None) -> tuple[pd.DataFrame, dict]:
    """One H-MPC run with the speed preview ``preview``, scored on the plant driving ``trace``.

    Parameters
    ----------
    trace : DataFrame
        The as-driven trace (``t_s, v_mps``) the plant sees.
    preview : {"none", "exact", "plan"}
        No preview (``η_AC`` and the loads held at their current values), the driven trace, or
        ``plan`` (:mod:`hevptm.control.preview`).
    plan : DataFrame or array, optional
        The Stage I plan, per-second speeds [m/s] (required by ``preview="plan"``).
    noise_std_mps, lag_s : float
        Degradation of the exact or planned preview: speed error [m/s] and lag [s] (default none).
    seed, noise_corr_s : optional
        Seed and correlation time [s] of the speed error; default ``data/ac_mpc.yaml``
        (``ac_preview.seed``, ``ac_preview.noise_corr_s``).
    scenario : Scenario, optional
        Plant, comfort band and MPC settings (default :func:`~hevptm.formulations.scenario.load_scenario`).
    piloting, sched_period_s
        As :class:`~hevptm.control.hmpc.HMPCController`.
    baseline : dict, optional
        The PI baseline's summary on the same trace and scenario
        (:func:`hevptm.studies.cabin.run_controller` with ``"constant"``): adds
        ``ac_energy_saving_pct`` and ``energy_saving_pct``.

    Returns
    -------
    (timeseries, summary)
        As :func:`hevptm.studies.cabin.run_controller`, the summary with ``preview, noise_std_mps,
        lag_s, seed, preview_error_mps`` (over the scheduling horizon ``H_l``) added.
    """
    sc = scenario or load_scenario()
    dp = load_ac_preview()
    seed = dp.seed if seed is None else int(seed)
    corr = dp.noise_corr_s if noise_corr_s is None else float(noise_corr_s)
    shown = speed_preview(preview, trace, plan, noise_std_mps=noise_std_mps, noise_corr_s=corr, lag_s=lag_s,
                          seed=seed, v_max_mps=sc.plant.vehicle.speed_limit_mps)
    ts, summary = run_controller(trace, "hmpc", sc, piloting=piloting, sched_period=sched_period_s, preview=shown)
    summary.update(preview=preview, noise_std_mps=float(noise_std_mps), lag_s=float(lag_s), seed=seed,
                   noise_corr_s=corr,
                   preview_error_mps=preview_error_mps(shown, trace, sc.controllers.ac_mpc.h_long_s))
    if baseline is not None:
        summary.update(ac_energy_saving_pct=100.0 * (1.0 - summary["ac_energy_mj"] / baseline["ac_energy_mj"]),
                       energy_saving_pct=100.0 * (1.0 - summary["energy_equiv_mj"] / baseline["energy_equiv_mj"]))
    return ts, summary


def _row(name: str, s: dict) -> dict:
    return {"run": name, **{k: s.get(k, np.nan) for k in CURVE_COLUMNS if k != "run"}}


def preview_variants(levels: ACPreviewParams, with_plan: bool) -> list[tuple[str, str, dict]]:
    """The runs of the curve, in its order: ``(unit id, row name, options)``; ``options`` are those
    of :func:`run_preview` (``{"controller": "constant"}`` for the PI)."""
    runs = [("pi", "PI (constant set-point)", {"controller": "constant"}),
            ("none", "H-MPC, no preview", {"preview": "none"}),
            ("exact", "H-MPC, exact preview", {"preview": "exact"})]
    if with_plan:
        runs.append(("plan", "H-MPC, Stage I plan as preview", {"preview": "plan"}))
    runs += [(f"noise_{s:g}mps", f"H-MPC, exact + noise {s:g} m/s", {"preview": "exact", "noise_std_mps": float(s)})
             for s in levels.noise_std_levels_mps]
    runs += [(f"lag_{lag:g}s", f"H-MPC, exact + lag {lag:g} s", {"preview": "exact", "lag_s": float(lag)})
             for lag in levels.lag_levels_s]
    return runs


def preview_unit(trace: pd.DataFrame, options: dict, *, plan=None, scenario: Scenario, piloting: str,
                 sched_period_s: int, seed: int, noise_corr_s: float) -> dict:
    """One run of the curve (a unit of ``hevptm cabin-preview``, a task on the engine): the PI
    (``options == {"controller": "constant"}``) or :func:`run_preview` with ``options``; returns
    its summary, the wall-clock entries under ``timings``."""
    if options.get("controller") == "constant":
        _, s = run_controller(trace, "constant", scenario)
        s.update(preview="-", failed_solves=0)
    else:
        _, s = run_preview(trace, scenario=scenario, piloting=piloting, sched_period_s=sched_period_s, seed=seed,
                           noise_corr_s=noise_corr_s, plan=plan if options.get("preview") == "plan" else None,
                           **options)
    timings = io.pop_timings(s)
    return {"summary": s, "timings": timings}


def curve_summary(summaries: dict[str, dict], names: dict[str, str], *, levels: ACPreviewParams, piloting: str,
                  sched_period_s: int, dt_sched_s: float) -> tuple[pd.DataFrame, dict]:
    """The curve table and ``summary.json`` from every run's summary (``summaries``: unit id ->
    summary, with ``"pi"``, ``"none"`` and ``"exact"``; ``names``: unit id -> row name); savings
    are against the PI's A/C energy."""
    base = summaries["pi"]
    rows = []
    for uid, s in summaries.items():
        s = dict(s)
        s["ac_energy_saving_pct"] = 0.0 if uid == "pi" else 100.0 * (1.0 - s["ac_energy_mj"] / base["ac_energy_mj"])
        rows.append(_row(names[uid], s))
    curve = pd.DataFrame(rows, columns=CURVE_COLUMNS)
    saving = dict(zip(summaries, curve["ac_energy_saving_pct"]))
    s_none, s_exact = float(saving["none"]), float(saving["exact"])
    summary = {
        "rows": curve.to_dict(orient="records"),
        "baseline_ac_energy_mj": base["ac_energy_mj"],
        "saving_split_pct_points": {"control_quality": s_none, "preview": s_exact - s_none, "total": s_exact},
        "no_preview_between_pi_and_exact": bool(0.0 <= s_none <= s_exact),
        "noise_corr_s": levels.noise_corr_s, "seed": levels.seed, "piloting": piloting,
        "sched_period_s": sched_period_s, "dt_sched_s": dt_sched_s,
    }
    return curve, summary


def plot_preview_curve(path: Path, curve: pd.DataFrame) -> None:
    """A/C saving against preview error: noise and lag levels as curves, the exact preview at its
    (zero) error, the plan as a point, the PI and the no-preview MPC as horizontal lines."""
    fig, ax = plots.plt.subplots(figsize=(7, 4.5))
    mpc = curve[curve["preview"] != "-"]
    exact = mpc[(mpc["preview"] == "exact") & (mpc["noise_std_mps"] == 0) & (mpc["lag_s"] == 0)]
    for label, sel, style in (("exact + noise", mpc["noise_std_mps"] > 0, "o-"), ("exact + lag", mpc["lag_s"] > 0, "s-")):
        pts = pd.concat([exact, mpc[sel]]).sort_values("preview_error_mps")
        ax.plot(pts["preview_error_mps"], pts["ac_energy_saving_pct"], style, label=label)
    plan = mpc[mpc["preview"] == "plan"]
    if len(plan):
        ax.plot(plan["preview_error_mps"], plan["ac_energy_saving_pct"], "D", color="tab:green", label="Stage I plan")
    none = mpc[mpc["preview"] == "none"]
    ax.axhline(float(none["ac_energy_saving_pct"].iloc[0]), color="tab:red", ls="--",
               label=f"no preview (held speed; error {float(none['preview_error_mps'].iloc[0]):.1f} m/s)")
    ax.axhline(0.0, color="k", lw=0.8, label="PI baseline")
    ax.set_xlabel("preview error over the scheduling horizon, RMS [m/s]")
    ax.set_ylabel("A/C energy saving against the PI [%]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    plots.save_figure(fig, path, dpi=120)


def load_plan(path) -> tuple[pd.DataFrame, np.ndarray | None]:
    """A corridor trace (``trace_eco.csv`` of ``hevptm sequential``) and its Stage I command
    ``v_cmd_mps`` as the plan (missing commands: the driven speed), or ``None`` without that
    column."""
    trace = load_trace(path, load_scenario().plant.vehicle.speed_limit_mps)
    raw = pd.read_csv(path)
    if "v_cmd_mps" not in raw.columns:
        return trace, None
    return trace, raw["v_cmd_mps"].fillna(raw["v_mps"]).to_numpy(dtype=float)


@dataclass(frozen=True)
class Config(StudyConfig):
    """Options of ``hevptm cabin-preview`` (see :func:`add_preview_curve_arguments`); ``dt_sched``
    ``None``: the value of ``data/ac_mpc.yaml``.  The cycle and the scheduling step are checked
    when the configuration is built (a bad one is refused before anything is computed)."""

    COMMAND = "cabin-preview"
    RESUMABLE = True
    RUN_OPTIONS = ("no_plot", "quiet")
    cycle: str = "udds"
    piloting: str = choice(("nlp", "qp"), "H-MPC piloting layer", default="nlp")
    sched_period: int = param(1, 3600, "s", "scheduling update period", default=1)
    dt_sched: float | None = None
    no_plot: bool = False
    quiet: bool = False

    def _check(self) -> None:
        self.inputs()

    def inputs(self) -> tuple[pd.DataFrame, np.ndarray | None, Scenario]:
        """The trace, the Stage I plan (``None`` unless the cycle is a CSV with ``v_cmd_mps``) and
        the scenario of this configuration."""
        sc = load_scenario().updated(dt_sched_s=self.dt_sched)
        if str(self.cycle).lower().endswith(".csv"):
            trace, plan = load_plan(self.cycle)
        else:
            trace, plan = load_trace(self.cycle, sc.plant.vehicle.speed_limit_mps), None
        return trace, plan, sc


def add_preview_curve_arguments(parser) -> None:
    """Options of ``hevptm cabin-preview`` (``--out`` is the CLI's)."""
    c = Config.default
    parser.add_argument("--cycle", default=c("cycle"),
                        help="udds, hwfet or a 1-s trace CSV; a CSV with v_cmd_mps (trace_eco.csv of hevptm sequential) "
                             "adds the Stage I command as the 'plan' preview (default udds)")
    parser.add_argument("--piloting", choices=("nlp", "qp"), default=c("piloting"),
                        help="H-MPC piloting layer (default nlp)")
    parser.add_argument("--sched-period", type=int, default=c("sched_period"),
                        help="scheduling update period [s] (default 1)")
    parser.add_argument("--dt-sched", type=float, default=None, help="scheduling model step [s] (default data/ac_mpc.yaml)")
    parser.add_argument("--no-plot", action="store_true", help="skip the figure")
    engines.add_engine_arguments(parser)


def run(config: Config, rd: rundir.RunDir, engine: engines.Engine) -> Summary:
    """``hevptm cabin-preview`` (module notes): every run of the curve is a unit ``runs/<id>`` of the
    run directory and a task on ``engine``, keyed by the trace, the plan, the scenario and the
    run's options (the PI's by the trace and the scenario alone); a stopped run resumes from the
    finished units, a changed option recomputes the units it changes.  The curve's files are
    written once every unit is done."""
    trace, plan, sc = config.inputs()
    lv = load_ac_preview()
    variants = preview_variants(lv, plan is not None)
    progress.say(f"cabin-preview: {config.cycle}, {len(trace)} s, previews none/exact"
                 + ("/plan" if plan is not None else "") + " and degraded, beside the PI", quiet=config.quiet)
    shared = {"scenario": sc, "piloting": config.piloting, "sched_period_s": config.sched_period, "seed": lv.seed,
              "noise_corr_s": lv.noise_corr_s}
    units = []
    for uid, _, options in variants:
        name = f"runs/{uid}"
        if uid == "pi":
            key = rd.unit_key(name, trace, sc, options)
        else:
            key = rd.unit_key(name, trace, plan if options["preview"] == "plan" else None, options, shared)
        units.append(engines.Unit(name, key, preview_unit, (trace, options),
                                  dict(shared, plan=plan if options.get("preview") == "plan" else None)))

    def save(name, res):
        return [io.write_json(rd.path / name / io.TIMINGS_FILE, res["timings"]),
                io.write_json(rd.path / name / "summary.json", res["summary"])]

    def load(name):
        try:
            return {"summary": io.read_json(rd.path / name / "summary.json", "saved preview run")}
        except (FileNotFoundError, io.ResultFileError):
            return None

    def said(name, res, reused):
        progress.say(f"  cabin-preview: {name} {'reused' if reused else 'done'}: A/C "
                     f"{res['summary']['ac_energy_mj']:.4f} MJ", quiet=config.quiet)

    done = engines.run_units(rd, engine, units, save, load, desc="cabin-preview", quiet=config.quiet, on_done=said)
    curve, summary = curve_summary({uid: done[f"runs/{uid}"]["summary"] for uid, _, _ in variants},
                                   {uid: label for uid, label, _ in variants}, levels=lv, piloting=config.piloting,
                                   sched_period_s=config.sched_period, dt_sched_s=sc.controllers.ac_mpc.dt_sched_s)
    files = [rd.path / f"runs/{uid}" / "summary.json" for uid, _, _ in variants]
    files.append(io.write_csv(rd.path / "preview_curve.csv", curve, float_format=None))
    if not config.no_plot:
        plot_preview_curve(rd.path / "preview_curve.png", curve)
        files.append(rd.path / "preview_curve.png")
    files.append(io.write_json(rd.path / "summary.json", summary))
    rd.prune(files, units=[u.name for u in units])
    return Summary(summary)
