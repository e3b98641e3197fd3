"""Stage III study: power split by rule, DP, MILP and LP relaxation on the same loads.

Data flow: baseline simulation (constant set-point A/C, rule-based split) → its traction and A/C
power → optimize the split → **replay** on the plant simulator with the same A/C controller (so
the loads are identical) and the optimized split: DP as a closed-loop policy lookup on the
plant's SOC (:class:`hevptm.solvers.dp.DPController`), MILP/relaxation as an open-loop
engine-power schedule (:class:`hevptm.control.baseline.ScheduleController`; the relaxation's
fractional modes are rounded at 0.5).  Every figure reported comes from the replay, except
``objective_mj``/``bound_mj``/``gap`` which are the optimizer's own.  ``status`` says how each
optimizer ended; a MILP that stops at its time limit before its gap is reached reads
``time_limit (S s; gap G, bound B MJ)`` (:meth:`hevptm.solvers.mip.MIPResult.outcome`), in the
summary, the comparison table and on the console.

CLI: ``hevptm powersplit --cycle {udds,hwfet,stopgo,PATH.csv} --method {rule,dp,mip,relaxed}
--out DIR`` and ``hevptm powersplit --compare --cycle ... --out DIR``.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from hevptm.formulations.cycles import load_trace
from hevptm.formulations.params import BATTERY_MODELS, ParameterError, check_range, choice, terminal_soc_tol_pct
from hevptm.formulations.scenario import Scenario
from hevptm.control.baseline import ConstantSetpointAC, ScheduleController
from hevptm.solvers.dp import solve_dp
from hevptm.solvers.mip import solve_mip
from hevptm.sim.replay import baseline_loads
from hevptm.sim.simulate import simulate

from . import io, plots
from .options import (add_battery_argument, add_cycle_argument, add_soc0_argument, add_vehicle_argument,
                      check_vehicle_battery, int_at_least, scenario_from_args, vehicle_battery)
from .progress import MIPProgress
from .protocol import StudyConfig, Summary, execute
from .ranking import marginal_figures, rank_runs

# Bounds of the DP's grid options: memory and time grow in proportion (measured here: --n-sub 64 on
# UDDS took 0.74 GB and 99 s; --n-sub 100000 was killed by the kernel at 24 GB).
MAX_N_SUB = 256
MAX_N_PMG = 10001

METHODS = ("rule", "dp", "mip", "relaxed")


@dataclass(frozen=True)
class Config(StudyConfig):
    """Options of ``hevptm powersplit`` (validated by :func:`check_options`, by their option names);
    ``soc0``/``soc_tol`` ``None``: the scenario's and the plant's (``data/``)."""

    COMMAND = "powersplit"
    RUN_OPTIONS = ("quiet",)
    cycle: str = "udds"
    method: str = choice(METHODS, "power-split method", default="dp")
    compare: bool = False
    soc0: float | None = None
    terminal: str = choice(("equal", "cost"), "terminal SOC within soc_tol of the initial, or cost only",
                           default="equal")
    soc_tol: float | None = None
    soc_step: float = 0.05
    control_grid: str = choice(("lattice", "pmg"), "DP control grid", default="lattice")
    n_sub: int = 4
    n_pmg: int = 201
    mip_gap: float = 0.005
    mip_time_limit: float = 60.0
    mip_fuel: str = choice(("perspective", "bigm"), "MILP fuel-map formulation", default="perspective")
    battery: str | None = choice(BATTERY_MODELS, "battery model of the plant (None: the vehicle's)", default=None)
    vehicle: str | None = None
    quiet: bool = False

    def data_defaults(self) -> dict:
        return {"battery": vehicle_battery(self.vehicle)}

    def _check(self) -> None:
        check_options(self.as_dict())
        check_vehicle_battery(self.vehicle, self.battery)


def add_powersplit_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Options of ``hevptm powersplit`` (``--out`` is the command line's)."""
    c = Config.default
    add_cycle_argument(parser, c("cycle"))
    parser.add_argument("--method", choices=METHODS, default=c("method"), help="power-split method (default dp)")
    parser.add_argument("--compare", action="store_true", help="run all methods and write a comparison table and plot")
    add_soc0_argument(parser)
    parser.add_argument("--terminal", choices=("equal", "cost"), default=c("terminal"),
                        help="terminal SOC within --soc-tol of the initial (equal) or cost Φ only")
    parser.add_argument("--soc-tol", type=float, default=None,
                        help="terminal SOC tolerance [%%] (default data/prius.yaml: accounting.soc_tol_pct, 0.1)")
    parser.add_argument("--soc-step", type=float, default=c("soc_step"), help="DP SOC grid spacing [%%] (default 0.05)")
    parser.add_argument("--control-grid", choices=("lattice", "pmg"), default=c("control_grid"), help="DP control grid")
    parser.add_argument("--n-sub", type=int_at_least(1, MAX_N_SUB, _SIZE), default=c("n_sub"),
                        help=f"DP lattice sub-divisions per SOC cell, 1-{MAX_N_SUB} (default 4)")
    parser.add_argument("--n-pmg", type=int_at_least(2, MAX_N_PMG, _SIZE), default=c("n_pmg"),
                        help=f"DP engine-on P_M/G levels for --control-grid pmg, 2-{MAX_N_PMG} (default 201)")
    parser.add_argument("--mip-gap", type=float, default=c("mip_gap"), help="MILP relative gap (default 0.005)")
    parser.add_argument("--mip-time-limit", type=float, default=c("mip_time_limit"), help="MILP time limit [s] (default 60)")
    parser.add_argument("--mip-fuel", choices=("perspective", "bigm"), default=c("mip_fuel"), help="MILP fuel-map formulation")
    add_battery_argument(parser, by_vehicle=True)
    add_vehicle_argument(parser)
    parser.add_argument("--quiet", action="store_true", help="no progress bar (the MILP's bar: elapsed time, gap)")
    return parser


_SIZE = "memory and time grow in proportion; --n-sub 64 on UDDS took 0.74 GB and 99 s here"


def check_options(o: dict) -> None:
    """Refuse out-of-range options by their command-line names (a dict from Python included)."""
    checks = (("--n-sub", o["n_sub"], 1, MAX_N_SUB), ("--n-pmg", o["n_pmg"], 2, MAX_N_PMG),
              ("--mip-gap", o["mip_gap"], 0.0, 1.0), ("--mip-time-limit", o["mip_time_limit"], 1e-3, 86400.0),
              ("--soc-tol", o["soc_tol"], 0.0, 70.0), ("--soc-step", o["soc_step"], 1e-3, 5.0))
    for opt, value, lo, hi in checks:
        if opt == "--soc-tol" and value is None:
            continue  # not given: the plant's accounting.soc_tol_pct (data/prius.yaml)
        try:
            check_range(opt, value, lo, hi)
        except ParameterError as exc:
            raise ParameterError(str(exc).replace(f"{opt} = ", f"{opt} ")) from None


def load_cycle(spec: str) -> pd.DataFrame:
    """A trace by name (``udds``, ``hwfet``, ``stopgo``) or CSV path (:func:`~hevptm.formulations.cycles.load_trace`)."""
    return load_trace(spec)


def run_method(method: str, trace: pd.DataFrame, loads: dict, scenario: Scenario, o: dict) -> dict:
    """Optimize (if needed) and replay one method on ``scenario``; returns ``{"summary", "timeseries", ...}``.

    Replays flag (never hide) a run that leaves the SOC window: ``summary["feasible"]``.
    """
    plant, soc0 = scenario.plant, scenario.initial.soc_pct
    ac = ConstantSetpointAC.from_scenario(scenario)
    sol = None
    if method == "rule":
        res = loads["result"]
        extra = {"solve_time_s": 0.0, "objective_mj": res.summary["energy_equiv_mj"], "status": "ok"}
    elif method == "dp":
        t0 = time.perf_counter()
        # both batteries take the lattice by default (the pack's is one of pack currents, compiled)
        sol = solve_dp(loads["p_trac_w"], loads["p_ac_w"], plant, soc0, soc_step_pct=o["soc_step"],
                       control_grid=o["control_grid"], n_sub=o["n_sub"], n_pmg=o["n_pmg"], terminal=o["terminal"],
                       soc_tol_pct=o["soc_tol"], t_s=loads["t_s"])
        dt = time.perf_counter() - t0
        ctl = sol.controller()
        res = simulate(trace, ac, ctl, scenario, soc_window="flag")
        extra = {"solve_time_s": dt, "objective_mj": sol.objective_j / 1e6, "status": "optimal (on its grid)",
                 "dp_soc_points": int(sol.soc_grid_pct.size),
                 "dp_control_grid": sol.control_grid, "dp_mean_controls": sol.evaluations / sol.soc_grid_pct.size / len(trace),
                 "dp_load_mismatch_w": ctl.load_mismatch_w, "dp_replay_infeasible_steps": len(ctl.infeasible_steps)}
    elif method in ("mip", "relaxed"):
        r = solve_mip(loads["p_trac_w"], loads["p_ac_w"], plant, soc0, relax=method == "relaxed", rel_gap=o["mip_gap"],
                      time_limit_s=o["mip_time_limit"], fuel=o["mip_fuel"], terminal=o["terminal"], soc_tol_pct=o["soc_tol"],
                      progress=MIPProgress(o["mip_time_limit"], o["mip_gap"], quiet=o["quiet"], desc=method))
        res = simulate(trace, ac, ScheduleController.of(r), scenario, soc_window="flag")
        extra = {"solve_time_s": r.total_time_s, "objective_mj": r.incumbent_j / 1e6, "bound_mj": r.bound_j / 1e6,
                 "gap": r.gap, "status": r.outcome(), "termination": r.termination, "gap_reached": r.gap_reached,
                 "time_limit_hit": r.time_limit_hit, "nodes": r.nodes, "highs_time_s": r.solve_time_s,
                 "build_time_s": r.build_time_s, "model_soc_end_pct": float(r.soc_model_pct[-1]),
                 "correction": r.info.get("correction")}
        print(f"powersplit: {method}: {extra['status']}", flush=True)
    else:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    summary = dict(res.summary, method=method, objective=extra["objective_mj"] * 1e6, **extra)
    return {"summary": summary, "timeseries": res.timeseries, "dp": sol}


def _write(out: Path, name: str, r: dict) -> None:
    io.write_csv(out / f"{name}timeseries.csv", r["timeseries"], float_format=None)
    io.write_json(out / f"{name}summary.json", r["summary"])


def run_powersplit(args, out_dir) -> Summary:
    """:func:`run` of ``Config.from_args(args)`` in the run directory ``out_dir``."""
    return execute(run, Config.from_args(args), out_dir)


def run(config: Config, rd, engine=None) -> Summary:
    """The study of ``hevptm powersplit`` (the study protocol, :mod:`~hevptm.studies.protocol`),
    written into ``rd.work``; returns the summary (with ``--compare``, the comparison table as records)."""
    o = config.as_dict()
    out = Path(rd.work)
    sc = scenario_from_args(o)
    plant, soc0 = sc.plant, sc.initial.soc_pct
    o["soc_tol"] = terminal_soc_tol_pct(plant, o["soc_tol"])
    trace = load_cycle(o["cycle"])
    print(f"powersplit: cycle {o['cycle']} ({len(trace)} s), {plant.battery_model} battery, baseline loads ...", flush=True)
    loads = baseline_loads(trace, sc, soc_window="flag")
    if not o["compare"]:
        print(f"powersplit: method {o['method']} ...", flush=True)
        r = run_method(o["method"], trace, loads, sc, o)
        base = loads["result"].summary["energy_equiv_mj"]
        r["summary"]["saving_vs_rule_pct"] = 100.0 * (1.0 - r["summary"]["energy_equiv_mj"] / base)
        if plant.origin is not None:
            r["summary"]["vehicle"] = plant.origin.name
        _write(out, "", r)
        return Summary(r["summary"])
    results = {}
    methods = METHODS if plant.battery_model == "eq3" else ("rule", "dp")   # the MILP relaxes Eq. (3)
    for m in methods:
        print(f"powersplit: method {m} ...", flush=True)
        results[m] = run_method(m, trace, loads, sc, o)
    # the trip's marginal value of SOC: the DP's value function at the start SOC (charge-sustaining DP)
    sol = results["dp"]["dp"] if o["terminal"] == "equal" else solve_dp(
        loads["p_trac_w"], loads["p_ac_w"], plant, soc0, soc_step_pct=o["soc_step"], soc_tol_pct=o["soc_tol"],
        control_grid=o["control_grid"], t_s=loads["t_s"])
    value = sol.marginal_soc_value_j_per_pct()
    for m, r in results.items():
        r["summary"].update(marginal_figures(r["summary"], value))
    for m in methods:
        _write(out / m, "", results[m])
    table = comparison_table(results, o["soc_tol"])
    io.write_csv(out / "comparison.csv", table, float_format=None)
    io.atomic_write_text(out / "comparison.md", io.markdown_table(table))
    plot_comparison(results, out / "comparison.png", title=str(o["cycle"]))
    summary = {"cycle": str(o["cycle"]), "battery": plant.battery_model, "soc_value_j_per_pct": value,
               "table": table.to_dict(orient="records")}
    if plant.origin is not None:
        summary["vehicle"] = plant.origin.name
    if plant.battery_model != "eq3":
        summary["note"] = "mip and relaxed skipped: the MILP relaxes Eq. (3) and is defined for the eq3 battery only"
    io.write_json(out / "summary.json", summary)
    return Summary(summary)


def comparison_table(results: dict, soc_tol_pct: float) -> pd.DataFrame:
    """One row per method (replayed figures; ``terminal_ok``: |SOC_end - SOC_0| within the tolerance).

    ``energy_equiv_mj`` charges the SOC change at the fixed factor, ``energy_marginal_mj`` at the
    trip's own marginal value of SOC (when known); ``rank_fixed``/``rank_marginal`` rank the
    feasible runs only (``feasible``: the SOC window held), ``rank_flip`` flags a ranking that
    changes between the two (:func:`hevptm.studies.ranking.rank_runs`).
    """
    base = results["rule"]["summary"]["energy_equiv_mj"]
    rows = []
    for m, r in results.items():
        s = r["summary"]
        rows.append({"method": m, "status": s.get("status", ""), "energy_equiv_mj": s["energy_equiv_mj"], "saving_vs_rule_pct": 100 * (1 - s["energy_equiv_mj"] / base),
                     "energy_marginal_mj": s.get("energy_marginal_mj", s["energy_equiv_mj"]),
                     "fuel_g": s["fuel_g"], "soc_start_pct": s["soc_start_pct"], "soc_end_pct": s["soc_end_pct"],
                     "soc_min_pct": s.get("soc_min_pct", float("nan")), "feasible": bool(s.get("feasible", True)),
                     "terminal_ok": bool(abs(s["soc_end_pct"] - s["soc_start_pct"]) <= soc_tol_pct + 1e-6), "engine_starts": s["engine_starts"],
                     "objective_mj": s["objective_mj"], "bound_mj": s.get("bound_mj", float("nan")),
                     "gap": s.get("gap", float("nan")), "solve_time_s": s["solve_time_s"]})
    return rank_runs(pd.DataFrame(rows), soc_tol_pct)


def plot_comparison(results: dict, path: Path, title: str = "") -> None:
    fig, ax = plots.plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for m, r in results.items():
        ts = r["timeseries"]
        ax[0].plot(ts["t_s"], ts["soc_pct"], label=m, lw=1)
        ax[1].plot(ts["t_s"], ts["p_eng_w"] / 1e3, label=m, lw=0.8)
    ax[0].set_ylabel("SOC [%]")
    ax[1].set_ylabel("engine power [kW]")
    ax[1].set_xlabel("t [s]")
    ax[0].legend(ncol=4)
    ax[0].set_title(f"power split comparison {title}")
    fig.tight_layout()
    plots.save_figure(fig, path, dpi=120)
