"""Solver-formulation comparison: every stage through every formulation × solver that applies.

``hevptm solvers --stage {speed,ac,split,all} --cycle C --out DIR [--battery {eq3,physical}]
[--time-limit S] [--solvers KEY,...] [--convex-solver NAME]``

One scenario per stage, one row per formulation × solver, **every row scored by the same plant
replay** (:func:`hevptm.sim.simulate.simulate`), never by the optimizer's objective:

speed (Stage I)
    The Eq. (4) fit (:func:`hevptm.formulations.speed_fit.build_speed_fit_model`) for one
    speed-up approach (:data:`SPEED_SCENARIO`; the registry's export scenario), with free ``v_p``
    and with the paper's ``v_p = d/t_arr``, each through IPOPT on both back-ends (CasADi,
    cyipopt).  Replay: the profile at 1 s, then a common exit leg (constant acceleration
    :data:`EXIT_ACCEL_MPS2` to the speed limit, held to :data:`EXIT_LEG_S` s), so every row ends at
    the same speed; baseline A/C and rule-based split.
A/C (Stage II)
    One scheduling (Eq. 5) and one piloting (Eq. 6) problem from the baseline cabin state at
    :data:`AC_START_S` s of the cycle (after the cool-down), with the cycle's speed as preview:
    scheduling and piloting NLP on both IPOPT back-ends, and the piloting QP (its linearization
    about mid-range inputs) through OSQP directly and through cvxpy with OSQP and Clarabel — the
    same matrices (:meth:`hevptm.control.hmpc.PilotingQP.problem`).  The piloting reference is
    ``T_UL - 0.5 K``.  Replay: the open-loop commands over the horizon from that state.
split (Stage III)
    The loads of the baseline run (constant set-point A/C, rule split): the rule, ECMS and
    adaptive ECMS (:mod:`hevptm.solvers.ecms`, tuned by bisection to end charge-sustaining), the
    DP at three SOC grids, the MILP with perspective cuts and with big-M, the LP relaxation
    (:mod:`hevptm.solvers.mip`), the NLP on the power-split block (relaxed engine mode, rounded,
    fixed-mode re-solve; :mod:`hevptm.solvers.split_nlp`) and the convex formulation with the
    engine on/off sequence of the DP and of the rule (:mod:`hevptm.solvers.convex`).  Replay: the
    whole cycle.

Battery (``--battery``)
    Every row runs on the chosen plant: its optimizer sees that battery where it models one, and
    its replay is on that plant.  On the physical pack (:mod:`hevptm.formulations.battery`) the
    rows whose formulation is built on Eq. (3) say so in ``status`` (``not applicable: ...``)
    instead of running: the MILP and its LP relaxation (Eq. 3's tangent cuts) and the convex
    formulation (the pack's SOC-dependent open-circuit voltage and the M/G loss make the
    fixed-mode problem nonconvex).  ECMS uses the pack at the current SOC, the DP its
    state-dependent kernel, the NLP the pack's equation.

Columns (blank where a figure does not apply): ``stage, formulation, solver, status,
objective`` (the optimizer's own objective [MJ]; A/C and speed objectives are their kJ costs /
1000), ``replay_energy_mj`` (the simulator's equivalent energy: fuel plus the SOC change charged
as fuel), ``soc_end_pct``, ``solve_time_s`` (wall time of the solver call; NLP layers are compiled
beforehand, the speed fit's time includes its compilation; for ECMS the bisection),
``iterations`` (IPOPT/OSQP/Clarabel iterations, MILP branch-and-bound nodes — HiGHS's count, the
root node included once solved —, ECMS bisection steps), ``gap`` (MILP: the relative
incumbent/bound gap in HiGHS's definition, :func:`hevptm.solvers.mip.mip_gap`, the same number
its ``mip_rel_gap`` test uses; convex: the relative gap of its replay to the finest DP's), and two
more: ``vs_dp_pct`` (split rows: replay energy relative to the finest DP,
[%]) and ``note``.  A row whose solver fails or stops at a limit says so in ``status`` and the
table is still written — a MILP that stops at its time limit before reaching ``--mip-gap`` reads
``time_limit (S s; gap G, bound B MJ)``, one that reaches the gap ``optimal (gap G <= ...)``,
whatever else HiGHS reported —; ``table.csv`` and ``table.md`` are rewritten after every row, so a stopped
run keeps the finished rows.  ``summary.json`` holds the checks (ECMS vs DP, QP agreement, convex
gap) and the run's configuration; ``solvers.png`` plots objective, replay energy and time per row.
"""

from __future__ import annotations

import argparse
import hashlib
import math
import time
from dataclasses import dataclass
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import numpy as np
import pandas as pd

from hevptm.formulations.cycles import load_trace
from hevptm.formulations.params import data_path
from hevptm.formulations.scenario import load_scenario
from hevptm.sim.replay import baseline_loads

from . import io, plots
from .options import (add_battery_argument, add_cycle_argument, add_vehicle_argument, check_vehicle_battery,
                      vehicle_battery)
from .protocol import StudyConfig, Summary, execute
from .solver_cases import (
    COLUMNS,
    CONVEX_SOLVERS,
    SOLVER_KEYS,
    STAGES,
    Case,
    Options,
    Row,
    UnknownSolverError,
    UnknownStageError,
    ac_cases,
    replay_checks,
    speed_cases,
    split_cases,
    validate_options,
)

__all__ = ["Config", "run", "STAGES", "COLUMNS", "SOLVER_KEYS", "add_solvers_arguments", "run_solvers",
           "UnknownStageError", "UnknownSolverError"]

@dataclass(frozen=True)
class Config(StudyConfig):
    """Options of ``hevptm solvers`` (checked by :func:`validate_options`; the names of the command
    line: ``time_limit`` [s], ``solvers`` a comma-separated string or a sequence of keys)."""

    COMMAND = "solvers"
    RUN_OPTIONS = ("quiet",)
    stage: str = "all"
    cycle: str = "udds"
    time_limit: float = 60.0
    solvers: str | tuple | None = None
    convex_solver: str = "clarabel"
    mip_gap: float = 0.005
    battery: str | None = None     # None: the vehicle's (eq3 for the Prius)
    vehicle: str | None = None
    quiet: bool = False

    def data_defaults(self) -> dict:
        return {"battery": vehicle_battery(self.vehicle)}

    def _check(self) -> None:
        self.options()
        check_vehicle_battery(self.vehicle, self.battery)

    def options(self) -> Options:
        """The validated options of the run."""
        return validate_options(self.stage, self.cycle, self.time_limit, self.solvers, self.convex_solver, self.mip_gap,
                                not self.quiet, self.battery)


# ----------------------------------------------------------------------------------- running
def _failed_status(exc: BaseException) -> str:
    msg = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
    return f"failed: {type(exc).__name__}" + (f": {msg}" if msg else "")


def _fmt(v, spec=".6g"):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return format(v, spec) if isinstance(v, (float, np.floating)) else str(v)


def table_markdown(df: pd.DataFrame, checks: dict) -> str:
    cols = [c for c in COLUMNS]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for rec in df.to_dict("records"):
        cells = []
        for c in cols:
            v = rec[c]
            if c == "gap" and v is not None and not (isinstance(v, float) and math.isnan(v)):
                cells.append(f"{v:.3%}")
            elif c in ("solve_time_s",):
                cells.append(_fmt(v, ".3g"))
            elif c == "iterations":
                cells.append("" if v is None or (isinstance(v, float) and math.isnan(v)) else str(int(v)))
            else:
                cells.append(_fmt(v).replace("|", "\\|"))
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "objective: the optimizer's own objective [MJ] (speed, A/C: the kJ costs / 1000); "
              "replay_energy_mj: equivalent energy of the plant replay (fuel + SOC change charged as fuel); "
              "iterations: IPOPT/OSQP/Clarabel iterations, MILP branch-and-bound nodes (HiGHS's count), ECMS bisection "
              "steps; gap: MILP incumbent-bound gap in HiGHS's definition (the status says whether it reached "
              "--mip-gap), convex: replay gap to the finest DP; vs_dp_pct: replay energy relative to the finest DP [%]; "
              "solve_time_s of a MILP row: model build, HiGHS and the exact correction."]
    if checks:
        lines += ["", "Checks:", ""] + [f"- {k}: {_fmt(v)}" for k, v in checks.items()]
    return "\n".join(lines) + "\n"


def compute_checks(df: pd.DataFrame) -> dict:
    """ECMS vs DP [%], OSQP-direct vs cvxpy QP objectives (relative), convex gap to DP [%]."""
    out = {}
    split = df[df["stage"] == "split"]
    for label, key in (("ECMS, constant s", "ecms_vs_dp_pct"), ("adaptive ECMS", "adaptive_ecms_vs_dp_pct")):
        r = split[split["formulation"].str.startswith(label)]
        if len(r) and pd.notna(r["vs_dp_pct"].iloc[0]):
            out[key] = float(r["vs_dp_pct"].iloc[0])
    qp = df[(df["stage"] == "ac") & df["formulation"].str.contains("QP")].set_index("solver")["objective"]
    if "osqp" in qp and pd.notna(qp["osqp"]):
        for s in ("cvxpy-osqp", "cvxpy-clarabel"):
            if s in qp and pd.notna(qp[s]):
                out[f"qp_objective_rel_diff_osqp_vs_{s}"] = float(abs(qp[s] - qp["osqp"]) / max(abs(qp["osqp"]), 1e-12))
    cv = split[split["formulation"].str.startswith("convex")]
    for rec in cv.to_dict("records"):
        if rec["gap"] is not None and pd.notna(rec["gap"]):
            src = "dp" if "from DP" in rec["formulation"] else "rule"
            out[f"convex_{src}_onoff_gap_to_dp_pct"] = 100.0 * float(rec["gap"])
    return out


def _file_digest(name: str) -> str:
    return hashlib.sha256(Path(data_path(name)).read_bytes()).hexdigest()[:16]


def _config(opts: Options) -> dict:
    try:
        ver = version("hevptm")
    except PackageNotFoundError:
        ver = "unknown"
    files = ("prius.yaml", "cabin.yaml", "scenario.yaml", "controllers.yaml", "ac_mpc.yaml") + \
        (("battery_ecm.yaml",) if opts.battery == "physical" else ())
    return {"stages": list(opts.stages), "cycle": opts.cycle, "battery": opts.battery,
            "time_limit_s": opts.time_limit_s, "solvers": list(opts.solvers) if opts.solvers else "all",
            "convex_solver": opts.convex_solver, "mip_gap": opts.mip_gap, "hevptm_version": ver,
            "data_sha256": {f: _file_digest(f) for f in files}}


def _write_tables(out: Path, rows: list[Row], checks: dict | None = None) -> pd.DataFrame:
    df = pd.DataFrame([r.record() for r in rows], columns=COLUMNS)
    io.write_csv(out / "table.csv", df, float_format="%.10g")
    io.atomic_write_text(out / "table.md", table_markdown(df, checks or {}))
    return df


def run_solvers(stage: str | None = None, cycle: str | None = None, out: str | Path = "results/solvers", *,
                time_limit_s: float | None = None, solvers=None, convex_solver: str | None = None,
                mip_gap: float | None = None, progress: bool = True, battery: str | None = None) -> Summary:
    """:func:`run` of the :class:`Config` of these options (``None``: its default) in the run
    directory ``out``; returns the summary (``rows``, ``checks``, ``config``).

    ``battery`` (``"eq3"`` or ``"physical"``) is the plant's battery model for every row (module notes).

    Raises
    ------
    UnknownStageError, UnknownSolverError, SolverNotInstalledError, ParameterError
        Before anything runs, for a bad option (each names the field and the allowed values).
    """
    config = Config.from_args(dict(stage=stage, cycle=cycle, time_limit=time_limit_s, solvers=solvers,
                                   convex_solver=convex_solver, mip_gap=mip_gap, battery=battery, quiet=not progress))
    return execute(run, config, out)


def run(config: Config, rd, engine=None) -> Summary:
    """Run the comparison into ``rd.work`` (the study protocol, :mod:`~hevptm.studies.protocol`);
    returns the summary (``rows``, ``checks``, ``config``)."""
    opts = config.options()
    out = Path(rd.work)
    scenario = load_scenario(opts.battery, vehicle=config.vehicle)
    say = print if opts.progress else (lambda *a, **k: None)
    trace = None
    if "ac" in opts.stages or "split" in opts.stages:
        trace = load_trace(opts.cycle, scenario.plant.vehicle.speed_limit_mps)
    io.write_json(out / "config.json", dict(_config(opts), **({} if config.vehicle is None else
                                                              {"vehicle": config.vehicle})))
    cases: list[Case] = []
    shared: dict = {}
    if "speed" in opts.stages:
        cases += speed_cases(opts, scenario)
    if trace is not None:
        say(f"solvers: cycle {opts.cycle} ({len(trace)} s), {opts.battery} battery, baseline loads ...", flush=True)
        loads = baseline_loads(trace, scenario)
        if "ac" in opts.stages:
            cases += ac_cases(opts, scenario, trace, loads["result"].timeseries)
        if "split" in opts.stages:
            sc, shared = split_cases(opts, scenario, trace, loads)
            cases += sc
    if opts.solvers:
        cases = [c for c in cases if c.solver in opts.solvers]
    rows: list[Row] = []
    t_all = time.perf_counter()
    for i, case in enumerate(cases, 1):
        row = Row(case.stage, case.formulation, case.solver)
        label = f"[{case.stage} {i}/{len(cases)}] {case.formulation} / {case.solver}"
        say(label + " ...", flush=True)
        t0 = time.perf_counter()
        try:
            case.fill(row)
        except Exception as exc:  # noqa: BLE001 - a failing solver is a row, not the end of the run
            row.status = _failed_status(exc)
        if row.stage == "split" and row.replay is not None:
            replay_checks(row, row.replay, scenario.plant, scenario.initial.soc_pct)
        row.replay = None
        say(f"    {row.status}; objective {_fmt(row.objective)}, replay {_fmt(row.replay_energy_mj)} MJ, "
            f"SOC end {_fmt(row.soc_end_pct, '.4g')} %, {time.perf_counter() - t0:.1f} s", flush=True)
        rows.append(row)
        _write_tables(out, rows)
    ref = shared.get("dp_ref_mj")
    for r in rows:
        if r.stage == "split" and ref and r.replay_energy_mj is not None:
            r.vs_dp_pct = 100.0 * (r.replay_energy_mj / ref - 1.0)
            if r.formulation.startswith("convex"):
                r.gap = r.replay_energy_mj / ref - 1.0
    df = pd.DataFrame([r.record() for r in rows], columns=COLUMNS)
    checks = compute_checks(df)
    df = _write_tables(out, rows, checks)
    plot_table(df, out / "solvers.png", title=f"hevptm solvers, cycle {opts.cycle}, {opts.battery} battery")
    summary = {"config": _config(opts), "wall_time_s": time.perf_counter() - t_all, "checks": checks,
               "rows": df.to_dict("records")}
    io.write_json(out / "summary.json", summary)
    return Summary(summary)


def plot_table(df: pd.DataFrame, path: Path, title: str = "") -> Path:
    """Per stage: objective and replay energy [MJ] per row, and solve time [s] (log scale)."""
    plt = plots.plt
    stages = [s for s in STAGES if (df["stage"] == s).any()]
    heights = [max(1.5, 0.45 * (df["stage"] == s).sum() + 0.8) for s in stages]
    fig, axes = plt.subplots(len(stages), 2, figsize=(13, sum(heights) + 0.8), squeeze=False,
                             gridspec_kw={"height_ratios": heights})
    for (ax_e, ax_t), s in zip(axes, stages):
        d = df[df["stage"] == s].reset_index(drop=True)
        y = np.arange(len(d))
        labels = [f"{f} / {sv}" for f, sv in zip(d["formulation"], d["solver"])]
        obj = pd.to_numeric(d["objective"], errors="coerce").to_numpy(float)
        rep = pd.to_numeric(d["replay_energy_mj"], errors="coerce").to_numpy(float)
        ax_e.barh(y - 0.2, np.nan_to_num(obj), 0.4, label="objective")
        ax_e.barh(y + 0.2, np.nan_to_num(rep), 0.4, label="replay energy")
        finite = np.concatenate([obj[np.isfinite(obj) & (obj > 0)], rep[np.isfinite(rep) & (rep > 0)]])
        if finite.size and s == "split":
            lo = finite.min()
            ax_e.set_xlim(0.97 * lo, 1.01 * finite.max())
        ax_e.set_yticks(y, labels, fontsize=7)
        ax_e.invert_yaxis()
        ax_e.set_xlabel("MJ")
        ax_e.set_title(f"{s}: objective and replayed equivalent energy", fontsize=9)
        ax_e.legend(fontsize=7, loc="lower right")
        t = pd.to_numeric(d["solve_time_s"], errors="coerce").to_numpy(float)
        ax_t.barh(y, np.where(np.isfinite(t) & (t > 0), t, np.nan), 0.6, color="C2")
        ax_t.set_xscale("log")
        ax_t.set_yticks(y, [str(st)[:28] for st in d["status"]], fontsize=7)
        ax_t.invert_yaxis()
        ax_t.set_xlabel("solve time [s]")
        ax_t.set_title(f"{s}: solve time (status at left)", fontsize=9)
        for a in (ax_e, ax_t):
            a.grid(alpha=0.3, axis="x")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    plots.save_figure(fig, path, dpi=110)
    return Path(path)


# --------------------------------------------------------------------------------------- CLI
def add_solvers_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Options of ``hevptm solvers`` (``--out`` is added by the command line)."""
    c = Config.default
    parser.add_argument("--stage", choices=STAGES + ("all",), default=c("stage"), help="stage to compare (default all)")
    add_cycle_argument(parser, c("cycle"))  # of the A/C and power-split scenarios
    parser.add_argument("--time-limit", type=float, default=c("time_limit"),
                        help="time limit of every solver call [s] (MILP, IPOPT, OSQP, Clarabel; default 60)")
    parser.add_argument("--solvers", default=None,
                        help=f"comma-separated subset of the solver keys {', '.join(SOLVER_KEYS)} (default all)")
    parser.add_argument("--convex-solver", default=c("convex_solver"), help="cvxpy solver of the convex power split: "
                        f"{', '.join(CONVEX_SOLVERS)} (default clarabel; must be installed)")
    parser.add_argument("--mip-gap", type=float, default=c("mip_gap"), help="MILP relative gap (default 0.005)")
    add_battery_argument(parser, by_vehicle=True)
    add_vehicle_argument(parser)
    parser.add_argument("--quiet", action="store_true", help="no progress output")
    return parser
