"""Stage II study: eco-cooling with the two-layer A/C MPC against the constant set-point baseline.

``hevptm cabin --cycle {udds,hwfet,PATH.csv} --controller {constant,hmpc} [--piloting {nlp,qp}] --out DIR``

Both A/C controllers drive the same plant through :func:`hevptm.sim.simulate.simulate` with the
rule-based power split; the simulator scores them.  Writes into ``DIR``:

* ``summary.json`` — the simulator's summary keys plus ``controller``, ``piloting``,
  ``comfort_violation_c_s`` (∫ excursion above ``T_UL(t)`` and below ``T_LL`` over the whole run),
  ``comfort_violation_after_cooldown_c_s``, ``max_excursion_after_cooldown_c``, ``cooldown_end_s``,
  ``mean_cabin_after_cooldown_c``, ``solve_time_p50_s``, ``solve_time_max_s`` (per step, both
  layers), ``failed_solves``, and for ``hmpc`` the baseline's figures and the savings
  (``ac_energy_saving_pct``, ``energy_saving_pct``) and the paper's signatures (``signatures``);
* ``timeseries.csv`` — the simulator's columns plus ``t_cab_ref_c, t_ul_c, eps_c`` (and the MPC's
  per-step ``mode`` and solve times); ``timeseries_constant.csv`` for the baseline when comparing;
* ``cabin_fig9.png`` — cabin temperature (with ``T_UL(t) − ε`` and the comfort limits) and A/C
  power of both controllers, as the paper's Fig. 9.

``T_UL(t)``: the comfort upper limit of the scenario's comfort band,
:meth:`~hevptm.formulations.params.ComfortParams.upper_limit_c` = ``max(T_UL, T_cab(0) − r t)`` with
the cool-down ramp ``r`` (``data/scenario.yaml``, ``--t-ul``, ``--cooldown-rate``); cool-down ends
when ``T_UL(t)`` reaches its steady value (with ``r = 0``: when the cabin first reaches ``T_UL``).
"""

from __future__ import annotations

import argparse
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from hevptm.formulations.cycles import load_trace
from hevptm.formulations.params import BATTERY_MODELS, ComfortParams, ParameterError, choice
from hevptm.formulations.scenario import Scenario
from hevptm.control.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.control.hmpc import HMPCController, check_mpc_comfort
from hevptm.sim.simulate import simulate

from . import io, plots
from .options import (add_ambient_arguments, add_battery_argument, add_comfort_arguments, add_cycle_argument,
                      add_set_point_argument, add_soc0_argument, add_vehicle_argument, check_vehicle_battery, integer,
                      scenario_from_args, vehicle_battery)
from .protocol import StudyConfig, Summary, execute

__all__ = ["Config", "run", "add_cabin_arguments", "run_cabin", "run_controller", "comfort_metrics", "signatures",
           "compare_piloting", "plot_fig9", "cabin_scenario"]

CONTROLLERS = ("constant", "hmpc")

#: the H-MPC's options when they are not given (``None`` in :class:`Config`: not given, so that
#: ``--controller constant`` can refuse them rather than ignore them)
HMPC_DEFAULTS = {"piloting": "nlp", "sched_period": 1}


@dataclass(frozen=True)
class Config(StudyConfig):
    """Options of ``hevptm cabin``; ``None``: the value of ``data/`` (scenario, A/C MPC file) or,
    for the H-MPC's options, :data:`HMPC_DEFAULTS`."""

    COMMAND = "cabin"
    cycle: str = "udds"
    controller: str = choice(CONTROLLERS, "A/C controller", default="hmpc")
    piloting: str | None = None
    sched_period: int | None = None
    t_sp: float | None = None
    t_ul: float | None = None
    cooldown_rate: float | None = None
    h_long: float | None = None
    h_short: float | None = None
    dt_sched: float | None = None
    t_amb: float | None = None
    q_solar: float | None = None
    soc0: float | None = None
    params: str | None = None
    compare_piloting: bool = False
    no_plot: bool = False
    battery: str | None = choice(BATTERY_MODELS, "battery model of the plant (None: the vehicle's)", default=None)
    vehicle: str | None = None

    def data_defaults(self) -> dict:
        return {"battery": vehicle_battery(self.vehicle)}

    def _check(self) -> None:
        _refuse_ignored(self.as_dict())
        check_vehicle_battery(self.vehicle, self.battery)
        if self.piloting not in (None, "nlp", "qp"):
            raise ParameterError(f"--piloting must be one of nlp, qp, got {self.piloting!r}")


def add_cabin_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add the ``hevptm cabin`` options to an argparse (sub)parser (``--out`` is the CLI's)."""
    add_cycle_argument(parser, Config.default("cycle"))
    parser.add_argument("--controller", choices=CONTROLLERS, default=Config.default("controller"), help="A/C controller")
    parser.add_argument("--piloting", choices=("nlp", "qp"), default=None,
                        help="H-MPC piloting layer: Eq. (6) NLP (IPOPT) or linearized QP (OSQP) (default nlp)")
    parser.add_argument("--sched-period", type=integer, default=None, help="scheduling update period [s] (default 1)")
    add_set_point_argument(parser)
    add_comfort_arguments(parser)
    parser.add_argument("--h-long", type=float, default=None, help="scheduling horizon H_l [s] (default 180)")
    parser.add_argument("--h-short", type=float, default=None, help="piloting horizon H_s [s] (default 30)")
    parser.add_argument("--dt-sched", type=float, default=None, help="scheduling model step [s] (default 5)")
    add_ambient_arguments(parser)
    add_soc0_argument(parser)
    parser.add_argument("--params", default=None, help="A/C MPC parameter file (default data/ac_mpc.yaml)")
    parser.add_argument("--compare-piloting", action="store_true",
                        help="with --controller hmpc: also run the other piloting layer and write piloting_comparison.csv")
    parser.add_argument("--no-plot", action="store_true", help="skip the figure")
    add_battery_argument(parser, by_vehicle=True)
    add_vehicle_argument(parser)
    return parser


#: options of the H-MPC alone: refused with ``--controller constant`` rather than ignored
HMPC_ONLY = {"piloting": "--piloting", "sched_period": "--sched-period", "h_long": "--h-long",
             "h_short": "--h-short", "dt_sched": "--dt-sched",
             "compare_piloting": "--compare-piloting"}


def _args(args) -> argparse.Namespace:
    """The options of ``args`` (a :class:`Config`, a namespace or a mapping) with the H-MPC's
    defaults in place of the options not given."""
    c = args if isinstance(args, Config) else Config.from_args(args)
    d = c.as_dict()
    d.update({k: v for k, v in HMPC_DEFAULTS.items() if d[k] is None})
    return argparse.Namespace(**d)


def _refuse_ignored(given: dict) -> None:
    """The H-MPC's options given with ``--controller constant`` are refused, not ignored."""
    if given.get("controller") == "constant":
        ignored = [opt for k, opt in HMPC_ONLY.items() if given.get(k) not in (None, False)]
        if ignored:
            raise ParameterError(f"{', '.join(ignored)}: option(s) of the H-MPC, which --controller constant does not "
                                 "run; drop them or use --controller hmpc")


def cabin_scenario(args) -> Scenario:
    """The study's scenario: ``data/`` (the A/C MPC file ``--params``) with the command-line options
    (a :class:`Config`, or what :meth:`Config.from_args` takes)."""
    c = args if isinstance(args, Config) else Config.from_args(args)
    return scenario_from_args(c.as_dict(), ac_mpc_file=c.params).updated(h_long_s=c.h_long, h_short_s=c.h_short,
                                                                          dt_sched_s=c.dt_sched)


def comfort_metrics(ts: pd.DataFrame, comfort: ComfortParams, t_ul_c: np.ndarray, ramp_end_s: float | None) -> dict:
    """Comfort figures of a run against ``T_LL`` and ``T_UL(t)`` (1-s rows) [K s], [K], [°C]."""
    t, tc = ts["t_s"].to_numpy(), ts["t_cab_c"].to_numpy()
    exc = np.maximum(tc - t_ul_c, 0.0) + np.maximum(comfort.t_ll_c - tc, 0.0)
    if ramp_end_s is None:  # constant T_UL: cool-down ends when the cabin first reaches it
        inside = np.nonzero(tc <= t_ul_c)[0]
        k_end = int(inside[0]) if len(inside) else len(tc)
    else:
        k_end = int(np.searchsorted(t - t[0], ramp_end_s))
    after = slice(k_end, None)
    return {
        "comfort_violation_c_s": float(exc.sum()),
        "comfort_violation_after_cooldown_c_s": float(exc[after].sum()),
        "max_excursion_after_cooldown_c": float(exc[after].max()) if k_end < len(tc) else 0.0,
        "cooldown_end_s": float(t[k_end] - t[0]) if k_end < len(tc) else float("nan"),
        "mean_cabin_after_cooldown_c": float(tc[after].mean()) if k_end < len(tc) else float("nan"),
    }


def run_controller(trace: pd.DataFrame, controller: str, scenario: Scenario, piloting: str = "nlp",
                   sched_period: int = 1, fault_injector=None, progress: bool = False, preview="trace"):
    """Simulate one A/C controller with the rule-based split on ``scenario``; returns
    ``(timeseries, summary)``.  ``preview`` is the H-MPC's speed preview: ``"trace"`` (the driven
    trace), ``None`` (none) or per-second speeds (:func:`hevptm.control.preview.speed_preview`).

    The time series carries ``t_cab_ref_c, t_ul_c, eps_c`` (for ``constant``: ``T_sp``, ``T_UL(t)``
    and ``T_UL(t) − T_sp``) and, for ``hmpc``, the controller log columns.
    """
    comfort = scenario.comfort
    t0_wall = time.perf_counter()
    if controller == "constant":
        ctrl = ConstantSetpointAC.from_scenario(scenario)
    elif controller == "hmpc":
        ctrl = HMPCController.from_scenario(trace if isinstance(preview, str) and preview == "trace" else preview,
                                            scenario, piloting=piloting, sched_period_s=sched_period,
                                            fault_injector=fault_injector)
    else:
        raise ParameterError(f"controller = {controller!r}; allowed {CONTROLLERS}")
    res = simulate(trace, ctrl, RuleBasedSplit.from_scenario(scenario), scenario, progress=progress)
    wall = time.perf_counter() - t0_wall
    ts = res.timeseries.copy()
    t_rel = ts["t_s"].to_numpy() - ts["t_s"].iloc[0]
    t_cab0 = float(ts["t_cab_c"].iloc[0])
    t_ul = comfort.upper_limit_c(t_rel, t_cab0)
    ramp_end = comfort.ramp_end_s(t_cab0)
    summary = dict(res.summary)
    summary.update(controller=controller, piloting=piloting if controller == "hmpc" else None,
                   loop_wall_s=wall, real_time_factor=wall / len(ts))
    if controller == "hmpc":
        log = ctrl.log_frame()
        ts["t_ul_c"] = log["t_ul_c"].to_numpy()
        ts["eps_c"] = log["eps_c"].to_numpy()
        ts["t_cab_ref_c"] = log["t_cab_ref_c"].to_numpy()
        for col in ("mode", "sched_ok", "pilot_ok", "sched_status", "pilot_status", "sched_solve_s", "pilot_solve_s", "sched_iters", "pilot_iters"):
            ts[f"mpc_{col}"] = log[col].to_numpy()
        step_s = np.nan_to_num(log["sched_solve_s"].to_numpy()) + log["pilot_solve_s"].to_numpy()
        failed = int((~log["sched_ok"]).sum() + (~log["pilot_ok"]).sum())
        summary.update(
            solve_time_p50_s=float(np.median(step_s)), solve_time_max_s=float(np.max(step_s)),
            sched_solve_time_p50_s=float(np.nanmedian(log["sched_solve_s"])),
            sched_solve_time_max_s=float(np.nanmax(log["sched_solve_s"])),
            pilot_solve_time_p50_s=float(np.median(log["pilot_solve_s"])),
            pilot_solve_time_max_s=float(np.max(log["pilot_solve_s"])),
            failed_solves=failed, baseline_fallback_steps=int((log["mode"] == "baseline").sum()),
            tracking_rmse_c=float(np.sqrt(np.mean((ts["t_cab_c"] - ts["t_cab_ref_c"]).to_numpy()[1:] ** 2))))
    else:
        ts["t_ul_c"] = t_ul
        ts["t_cab_ref_c"] = comfort.t_sp_c
        ts["eps_c"] = t_ul - comfort.t_sp_c
        summary.update(solve_time_p50_s=0.0, solve_time_max_s=0.0, failed_solves=0)
    summary.update(comfort_metrics(ts, comfort, t_ul, ramp_end))
    summary.update(t_sp_c=comfort.t_sp_c, t_ul_c=comfort.t_ul_c, t_ll_c=comfort.t_ll_c,
                   cooldown_rate_c_per_s=comfort.cooldown_rate_c_per_s)
    return ts, summary


def signatures(ts: pd.DataFrame, summary: dict, base_ts: pd.DataFrame | None = None, v_fast_mps: float = 15.0) -> dict:
    """The paper's Fig. 9 signatures, measured after cool-down (see the module docstring).

    * ``ref_mean_stopped_c`` / ``ref_mean_fast_c``: mean scheduled upper bound ``T_UL − ε`` while
      stopped (< 0.1 m/s) and while faster than ``v_fast_mps``; ``ref_rise_at_stops_c`` their
      difference (> 0: the bound rises at stops and falls while driving fast);
    * ``cooldown_rms_to_t_ul_c``: RMS of ``T_cab − T_UL(t)`` during cool-down (the cabin follows
      the upper bound), and the same for the baseline when given;
    * ``mean_cabin_diff_c``: mean cabin temperature after cool-down minus the baseline's.
    """
    k_end = int(np.searchsorted(ts["t_s"].to_numpy() - ts["t_s"].iloc[0], summary["cooldown_end_s"]))
    after = ts.iloc[k_end:]
    v = after["v_mps"].to_numpy()
    ref = after["t_cab_ref_c"].to_numpy()
    out = {"ref_mean_stopped_c": float(ref[v < 0.1].mean()) if np.any(v < 0.1) else float("nan"),
           "ref_mean_fast_c": float(ref[v > v_fast_mps].mean()) if np.any(v > v_fast_mps) else float("nan")}
    out["ref_rise_at_stops_c"] = out["ref_mean_stopped_c"] - out["ref_mean_fast_c"]
    out["ref_max_c"] = float(ref.max())
    cd = ts.iloc[:max(k_end, 1)]
    out["cooldown_rms_to_t_ul_c"] = float(np.sqrt(np.mean((cd["t_cab_c"] - cd["t_ul_c"]) ** 2)))
    if base_ts is not None:
        cdb = base_ts.iloc[:max(k_end, 1)]
        out["baseline_cooldown_rms_to_t_ul_c"] = float(np.sqrt(np.mean((cdb["t_cab_c"] - cdb["t_ul_c"]) ** 2)))
        out["mean_cabin_diff_c"] = float(after["t_cab_c"].mean() - base_ts.iloc[k_end:]["t_cab_c"].mean())
    return out


def _savings(summary: dict, base: dict) -> dict:
    return {
        "baseline_ac_energy_mj": base["ac_energy_mj"],
        "baseline_energy_equiv_mj": base["energy_equiv_mj"],
        "baseline_mean_cabin_after_cooldown_c": base["mean_cabin_after_cooldown_c"],
        "baseline_comfort_violation_c_s": base["comfort_violation_c_s"],
        "ac_energy_saving_pct": 100.0 * (1.0 - summary["ac_energy_mj"] / base["ac_energy_mj"]),
        "energy_saving_pct": 100.0 * (1.0 - summary["energy_equiv_mj"] / base["energy_equiv_mj"]),
    }


def compare_piloting(trace: pd.DataFrame, scenario: Scenario, sched_period: int = 1, base: dict | None = None,
                     progress: bool = False) -> pd.DataFrame:
    """NLP vs QP piloting on the same run: A/C and total energy, tracking error, solve times."""
    rows = []
    for kind in ("nlp", "qp"):
        ts, s = run_controller(trace, "hmpc", scenario, piloting=kind, sched_period=sched_period, progress=progress)
        row = {"piloting": kind, "ac_energy_mj": s["ac_energy_mj"], "energy_equiv_mj": s["energy_equiv_mj"],
               "tracking_rmse_c": s["tracking_rmse_c"], "mean_cabin_after_cooldown_c": s["mean_cabin_after_cooldown_c"],
               "max_excursion_after_cooldown_c": s["max_excursion_after_cooldown_c"],
               "pilot_solve_time_p50_s": s["pilot_solve_time_p50_s"], "pilot_solve_time_max_s": s["pilot_solve_time_max_s"],
               "solve_time_p50_s": s["solve_time_p50_s"], "solve_time_max_s": s["solve_time_max_s"],
               "failed_solves": s["failed_solves"], "real_time_factor": s["real_time_factor"]}
        if base is not None:
            row.update(ac_energy_saving_pct=_savings(s, base)["ac_energy_saving_pct"],
                       energy_saving_pct=_savings(s, base)["energy_saving_pct"])
        rows.append(row)
    return pd.DataFrame(rows)


def plot_fig9(path: Path, runs: dict[str, pd.DataFrame], comfort: ComfortParams, title: str = "") -> None:
    """Cabin temperature and A/C power of the controllers (paper Fig. 9)."""
    fig, axes = plots.plt.subplots(3, 1, figsize=(10, 8), sharex=True, gridspec_kw={"height_ratios": [1, 2, 2]})
    first = next(iter(runs.values()))
    axes[0].plot(first["t_s"], first["v_mps"], color="k", lw=0.8)
    axes[0].set_ylabel("speed [m/s]")
    colors = {"constant": "tab:blue", "hmpc": "tab:red"}
    for name, ts in runs.items():
        col = colors.get(name.split()[0], None)
        axes[1].plot(ts["t_s"], ts["t_cab_c"], color=col, lw=1.2, label=f"T_cab, {name}")
        axes[2].plot(ts["t_s"], ts["p_ac_w"] / 1e3, color=col, lw=0.9, label=name)
        if name.startswith("hmpc"):
            axes[1].plot(ts["t_s"], ts["t_cab_ref_c"], color=col, lw=0.8, ls="--", label="T_UL − ε (scheduled)")
    axes[1].plot(first["t_s"], first["t_ul_c"], color="0.3", lw=0.8, ls=":", label="T_UL(t)")
    axes[1].axhline(comfort.t_sp_c, color="tab:blue", lw=0.6, ls=":", label="T_sp")
    axes[1].set_ylabel("cabin air [°C]")
    axes[1].set_ylim(comfort.t_sp_c - 2.0, max(comfort.t_ul_c + 0.5, float(first["t_cab_c"].max()) + 0.3))
    axes[1].legend(loc="upper right", fontsize=8, ncol=2)
    axes[2].set_ylabel("A/C power [kW]")
    axes[2].set_xlabel("time [s]")
    axes[2].legend(loc="upper right", fontsize=8)
    if title:
        axes[0].set_title(title)
    fig.tight_layout()
    plots.save_figure(fig, path, dpi=120)


def run_cabin(args, out_dir) -> Summary:
    """:func:`run` of ``Config.from_args(args)`` (an argparse namespace from :func:`add_cabin_arguments`
    or a dict of the same keys: ``cycle, controller, piloting, sched_period, ...``) in the run
    directory ``out_dir``."""
    return execute(run, Config.from_args(args), out_dir)


def run(config: Config, rd, engine=None) -> Summary:
    """Run the Stage II study (see the module docstring) into ``rd.work`` (the study protocol,
    :mod:`~hevptm.studies.protocol`); returns the summary written to ``summary.json``."""
    a = _args(config)
    out = Path(rd.work)
    sc = cabin_scenario(config)
    if a.controller == "hmpc":
        check_mpc_comfort(sc.comfort)  # before anything is computed
    trace = load_trace(a.cycle, v_max_mps=sc.plant.vehicle.speed_limit_mps)
    print(f"cabin: {a.cycle}, {len(trace)} s, controller {a.controller}"
          + (f" ({a.piloting} piloting, scheduling every {a.sched_period} s)" if a.controller == "hmpc" else ""), flush=True)
    base_ts, base = run_controller(trace, "constant", sc)
    if a.controller == "constant":
        ts, summary = base_ts, base
        runs = {"constant": base_ts}
        comparison = None
    else:
        ts, summary = run_controller(trace, "hmpc", sc, piloting=a.piloting, sched_period=a.sched_period,
                                     progress=True)
        summary.update(_savings(summary, base))
        summary["signatures"] = signatures(ts, summary, base_ts)
        runs = {"constant": base_ts, f"hmpc ({a.piloting})": ts}
        comparison = None
        if a.compare_piloting:
            comparison = compare_piloting(trace, sc, sched_period=a.sched_period, base=base)
    summary["cycle"] = str(a.cycle)
    if sc.plant.origin is not None:
        summary["vehicle"] = sc.plant.origin.name
    # write only when everything has succeeded (atomically, summary.json last)
    io.write_csv(out / "timeseries.csv", ts, float_format=None)
    if a.controller == "hmpc":
        io.write_csv(out / "timeseries_constant.csv", base_ts, float_format=None)
    if comparison is not None:
        io.write_csv(out / "piloting_comparison.csv", comparison, float_format=None)
        summary["piloting_comparison"] = comparison.to_dict(orient="records")
    if not a.no_plot:
        plot_fig9(out / "cabin_fig9.png", runs, sc.comfort, title=f"Stage II eco-cooling, {a.cycle}")
    io.write_json(out / "summary.json", summary)
    return Summary(summary)

