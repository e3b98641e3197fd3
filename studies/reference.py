"""The global reference on single approaches of the corridor (``hevptm reference --out DIR``).

For each of the first ``--vehicles`` vehicles of the corridor study (:func:`~hevptm.studies.corridor_config.release_schedule`;
its eco vehicle driven through SUMO alone in its batch's background traffic, as ``hevptm joint
--source corridor --vehicles N`` drives it: the same saved corridor vehicle,
:func:`~hevptm.studies.joint_fleet.fleet_vehicles`, in ``traces/<vehicle_id>/`` of the run or of
the store ``--vehicle-run DIR`` the studies share), the joint study's corridor task is built
(:func:`~hevptm.studies.joint.corridor_case`: Stage I's green windows) and the sequential chain's
Stage I (on the blocks) and Stage II (the H-MPC in closed loop) are solved on the whole trip.  Every
link between two consecutive stop bars is then one **approach**: from the last second before the
sequential plan passes the upstream bar to the first second after it passes the downstream bar
(:func:`approach_task`: that distance and time, the plan's speeds at both ends, both bars' green
windows, the trip's speed and driving limits), the A/C commands held at the sequential plan's, the
cabin starting from the plan's cabin state, the SOC from the scenario's start SOC.

On each approach and battery, four ways to choose speed and power split are scored by the same
plant replay (the held A/C commands replayed, the split repaired by DP on the loads,
:func:`hevptm.sim.replay.repair_and_replay`; terminal SOC within ``--soc-tol``):

``sequential``   Stage I's plan of the trip (its traction-fuel proxy, on the blocks) on this link,
                 then the DP (Stage I re-solved on the cut task from its default start fails to
                 converge on some approaches whose window pins the end; the trip's plan meets the
                 cut task, as :func:`approach_task` checks);
``joint``        the joint NLP with the A/C commands held (relaxed engine mode, from the sequential
                 plan), then its fixed-mode refinement (:func:`~hevptm.solvers.joint.refine_fixed_modes`);
                 the better of the two replays;
``coordinated``  the coordinated chain's Stage I priced at the DP's marginal value of SOC, iterated
                 (:func:`~hevptm.solvers.coordinated.coordinate` with ``stages=("speed",)``);
``reference``    the global DP over (time, position, speed, SOC) on each grid of
                 ``data/reference_dp.yaml`` (:mod:`hevptm.solvers.reference_dp`).

A local method's distance to the reference is ``(E_method - E_ref,fine) / E_ref,fine``; the grid
error is estimated by ``|E_ref,coarse - E_ref,fine| / E_ref,fine`` (with more grids, the last two).  A local method that beats the
fine reference by more than that is flagged (``beats_reference``) with the reason the table gives
(the reference relaxes the jerk limit, so the remaining causes are the grid's own: speeds on the
grid, the lattice's end point, the SOC interpolation).

Road grade: on a graded road (the case's reference trace carries ``grade_pct``, a user's network with
elevation) each approach's task carries the road's grade along the trip's plan, step by step
(:func:`approach_task`), which the joint NLP, the coordinated chain and the reference DP read through
the one road-load function, and every method's plan is replayed on that road with the grade placed by
distance (:func:`approach_road`); on a flat road (the built-in corridor) the tasks and the replays are
today's.

Outputs: ``approaches.csv`` (one row per approach and battery), ``summary.json`` (per battery and
method the mean distance to the reference with its 95 % interval, the grid's convergence, the
flags), ``reference.md`` and ``reference.png``; ``vehicles/<vehicle_id>/<battery>/rows.json`` are the
saved units (one per vehicle and battery, battery by battery, resumable, keyed by the vehicle and the
options).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import time
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pandas as pd

from hevptm.formulations.battery import SocWindowError
from hevptm.formulations.cycles import grade_along
from hevptm.formulations.blocks.longitudinal import Arrival, DrivingTask, TaskInfeasibleError, check_task
from hevptm.formulations.params import ParameterError, check_range, choice, terminal_soc_tol_pct
from hevptm.formulations.powertrain import InfeasibleDemandError
from hevptm.formulations.vehicle import step_kinematics
from hevptm.sim.corridor_run import RUN_ERRORS
from hevptm.sim.replay import repair_and_replay
from hevptm.solvers.coordinated import coordinate, hold_ac
from hevptm.solvers.dp import TerminalInfeasibleError
from hevptm.solvers.joint import JointSolveError, refine_fixed_modes, solve_joint, solve_stage1, warm_start_of
from hevptm.solvers.reference_dp import GRID_NAMES, ReferenceInfeasibleError, load_grid, solve_reference

from . import engine as engines
from . import io, rundir
from .corridor_config import CorridorConfig
from .joint import JointCase, corridor_case, scenario_for, stage2_ac
from .joint_fleet import fleet_vehicles
from .options import add_battery_argument, batteries_of, integer, scenario_from_args
from .plots import plt, save_figure
from .protocol import StudyConfig, Summary
from .sequential import VehicleFailed
from .uncertainty import bootstrap_mean_ci

__all__ = ["add_reference_arguments", "Config", "run", "approach_task", "approach_road", "approach_rows", "METHODS"]

#: The local methods compared with the reference.
METHODS = ("sequential", "joint", "coordinated")
#: Failures of one method on one approach (recorded in its row with the exception's name; the study
#: goes on).  ValueError: Pyomo refuses to load a solution IPOPT ended with an error status on
#: ("Cannot load a SolverResults object with bad status: error").
METHOD_ERRORS = (JointSolveError, SocWindowError, TerminalInfeasibleError, InfeasibleDemandError,
                 ReferenceInfeasibleError, TaskInfeasibleError, ValueError)
#: Failures of a whole vehicle (its SUMO runs, its trip's Stage I; a bad input is a ParameterError,
#: a ValueError too): recorded, the study goes on.
VEHICLE_ERRORS = RUN_ERRORS + (JointSolveError, ValueError)


def add_reference_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Options of ``hevptm reference`` (``--out`` is the command line's)."""
    parser.add_argument("--vehicles", type=integer, default=2,
                        help="the first N vehicles of the corridor study (default 2: 10 approaches)")
    add_battery_argument(parser, allow_both=True)
    parser.add_argument("--grids", nargs="+", choices=GRID_NAMES, default=None,
                        help="grids of data/reference_dp.yaml, two or more for the grid's convergence (default "
                             "coarse fine; the last one is the reference, the last two give the grid error)")
    parser.add_argument("--max-approaches", type=integer, default=None,
                        help="at most this many approaches per vehicle (default all)")
    parser.add_argument("--soc-tol", type=float, default=None,
                        help="terminal SOC tolerance [%%] (default data/prius.yaml: accounting.soc_tol_pct)")
    parser.add_argument("--no-coordinated", action="store_true", help="skip the coordinated chain")
    parser.add_argument("--vehicle-run", default=None, metavar="DIR",
                        help="a store of saved corridor vehicles (a run directory of `hevptm sequential`, e.g. one "
                             "`hevptm joint --vehicles N --vehicle-run DIR` used): each vehicle's SUMO runs are reused "
                             "from it if they were made with the same seed, release, lane, data and code, and saved "
                             "there otherwise (default: this run's directory)")
    parser.add_argument("--no-plot", action="store_true", help="skip the figure")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    return parser


@dataclass(frozen=True)
class Config(StudyConfig):
    """A reference study (:mod:`hevptm.studies.protocol`): vehicles, batteries, grids and options."""

    COMMAND: ClassVar[str] = "reference"
    RESUMABLE: ClassVar[bool] = True
    ARGS: ClassVar[dict] = {"vehicles": "n_vehicles", "soc_tol": "soc_tol_pct"}
    RUN_OPTIONS: ClassVar[tuple] = ("no_plot", "quiet", "vehicle_run")

    n_vehicles: int = 2                 # the first N vehicles of the corridor study (checked in _check)
    battery: str = choice(("eq3", "physical", "both"), "battery model(s) of the plant", default="both")
    grids: tuple = ("coarse", "fine")
    max_approaches: int | None = None
    soc_tol_pct: float | None = None
    no_coordinated: bool = False
    vehicle_run: str | None = None
    no_plot: bool = False
    quiet: bool = False

    def _check(self) -> None:
        study_n = CorridorConfig.defaults().n_vehicles
        if isinstance(self.n_vehicles, bool) or not isinstance(self.n_vehicles, (int, np.integer)) \
                or not 1 <= self.n_vehicles <= study_n:
            raise ParameterError(f"--vehicles {self.n_vehicles}: the corridor study has {study_n} vehicles "
                                 f"(data/corridor/study.yaml: study.n_vehicles); allowed range [1, {study_n}]")
        bad = [g for g in self.grids if g not in GRID_NAMES]
        if bad or not self.grids:
            raise ParameterError(f"--grids {' '.join(map(str, self.grids))}: allowed {', '.join(GRID_NAMES)}")
        object.__setattr__(self, "grids", tuple(g for g in GRID_NAMES if g in self.grids))
        if self.max_approaches is not None:
            check_range("--max-approaches", self.max_approaches, 1, 20, "-")
        if self.soc_tol_pct is not None:
            check_range("--soc-tol", self.soc_tol_pct, 0.01, 5.0, "%")

    @property
    def batteries(self) -> tuple:
        return batteries_of(self.battery)

    @property
    def coordinated(self) -> bool:
        return not self.no_coordinated

    def key_parts(self) -> dict:
        return dict(self.key_dict(), grid_values={g: load_grid(g).__dict__ for g in self.grids})


# ------------------------------------------------------------------------------------ approaches
def approach_task(case: JointCase, v_plan, i: int) -> tuple[DrivingTask, int]:
    """The approach from stop bar ``i`` to bar ``i + 1`` of ``case`` along the speed plan ``v_plan``
    (a 1-s trace meeting the case's task): the task and its first node in the trip [s].

    From the last node before the plan passes bar ``i`` to the first node after it passes bar
    ``i + 1``; the plan's speeds there are the start and end speeds; both bars' windows, shifted
    to the approach's clock, at whole seconds (as the models impose them) and cut to its span, are
    its arrivals; the speed and driving limits are the trip's; on a graded road (the case's reference
    trace has ``grade_pct``) its grade is the road's along the plan (placed by distance,
    :func:`~hevptm.formulations.cycles.grade_along`), these steps of it.  The plan's own slice meets
    the task (checked)."""
    v = np.asarray(v_plan, float)
    x = np.concatenate([[0.0], np.cumsum(step_kinematics(v)[0])])
    bars = case.task.arrivals
    up, down = bars[i], bars[i + 1]
    k_a = max(int(np.searchsorted(x, up.position_m, side="left")) - 1, 0)
    k_b = min(int(np.searchsorted(x, down.position_m, side="left")), v.size - 1)
    seg = v[k_a:k_b + 1]
    arrivals = []
    for bar in (up, down):
        # the window at whole seconds, as the longitudinal block and the reference DP impose it
        # (x[floor(t_open)] <= s, x[ceil(t_close)] >= s): the plan may pass a bar up to 1 s before a
        # fractional opening, which a continuous-time check of the cut task would refuse
        pos = bar.position_m - x[k_a]
        lo = min(max(math.floor(bar.t_open_s - k_a + 1e-9), 0.0), float(seg.size))
        hi = min(max(math.ceil(bar.t_close_s - k_a - 1e-9), lo), float(seg.size))
        if pos >= 0.0:
            arrivals.append(Arrival(float(pos), float(lo), float(hi), bar.name))
    t = case.task
    task = DrivingTask.from_trace(seg, v_max_mps=t.v_max_mps, arrivals=tuple(arrivals), a_max_mps2=t.a_max_mps2,
                                  b_max_mps2=t.b_max_mps2, j_max_mps3=t.j_max_mps3)
    if "grade_pct" in case.reference.columns:  # the road's grade along the plan (placed by distance), these steps
        along = grade_along(case.reference, v)["grade_pct"].to_numpy(float)
        task = dataclasses.replace(task, grade_rad=along[k_a:k_b + 1] / 100.0)
    check_task(task)
    return task, k_a


def approach_road(task: DrivingTask, v_plan) -> pd.DataFrame | None:
    """The road of an approach for the plant replay (:func:`~hevptm.sim.replay.repair_and_replay`'s
    ``road``): the plan's 1-s trace with the task's grade, so that every method's speed is scored on
    the grade placed by distance; None on a flat task (the replay's default, today's scoring)."""
    if not task.grade_rad:
        return None
    return pd.DataFrame({"t_s": np.arange(task.duration_s, dtype=float), "v_mps": np.asarray(v_plan, float),
                         "grade_pct": 100.0 * np.asarray(task.grade_rad)})


def _why(exc: BaseException) -> str:
    return f"{type(exc).__name__}: " + " ".join(str(exc).split())


def _score(scn, v, cmds, soc_tol, road=None):
    res, sol = repair_and_replay(v, cmds["w_bl_kgps"][:len(v)], cmds["t_evap_sp_c"][:len(v)], scn,
                                 dp_kwargs={"soc_tol_pct": soc_tol}, road=road)
    s = res.summary
    ok = bool(s["feasible"] and abs(s["soc_end_pct"] - s["soc_start_pct"]) <= soc_tol + 1e-6)
    return res, float(s["energy_equiv_mj"]), ok, sol.marginal_soc_value_j_per_pct()


def approach_rows(case: JointCase, base, config: Config, meta: dict) -> list[dict]:
    """Every approach of one vehicle's trip, on every battery: one row each (module notes)."""
    soc_tol = terminal_soc_tol_pct(base.plant, config.soc_tol_pct)
    s1 = solve_stage1(case.task, base.plant)
    v1 = s1.policy["v_mps"]
    ac_ts, _ = stage2_ac(pd.DataFrame({"t_s": np.arange(v1.size, dtype=float), "v_mps": v1}), base)
    n_app = len(case.task.arrivals) - 1
    if config.max_approaches is not None:
        n_app = min(n_app, config.max_approaches)
    rows = []
    for i in range(n_app):
        try:
            task, k_a = approach_task(case, v1, i)
        except TaskInfeasibleError as exc:
            rows.append(dict(meta, approach=i, error=f"approach: {exc}"))
            continue
        n = task.duration_s
        sl = slice(k_a, k_a + n)
        road = approach_road(task, v1[sl])
        cmds = {c: ac_ts[c].to_numpy()[sl] for c in ("w_bl_kgps", "t_evap_sp_c")}
        p_comp = (ac_ts["p_comp_w"] * ac_ts["eta_ac"]).to_numpy()[sl]
        p_bl = ac_ts["p_bl_w"].to_numpy()[sl]
        cabin0 = {c: float(ac_ts[c].iloc[k_a]) for c in ("t_cab_c", "t_int_c", "t_shell_c", "t_evap_c")}
        sub = JointCase(f"{case.name} approach {i}", task, pd.DataFrame({"t_s": np.arange(n, dtype=float),
                                                                         "v_mps": v1[sl]}), dict(case.info))
        for bname in config.batteries:
            scn = base.updated(battery=bname, **cabin0)
            plant = scn.plant
            row = dict(meta, approach=i, battery=bname, start_s=int(k_a), duration_s=int(n),
                       distance_m=float(task.distance_m), v0_mps=task.v0_mps, v_end_mps=task.v_end_mps,
                       windows=len(task.arrivals), error="")
            try:
                t0 = time.perf_counter()
                v_seq = v1[sl]   # Stage I's plan of the trip on this link (it meets the approach's task)
                seq_res, e_seq, ok_seq, lam = _score(scn, v_seq, cmds, soc_tol, road)
                row.update(sequential_mj=e_seq, sequential_ok=ok_seq, sequential_s=time.perf_counter() - t0)
            except METHOD_ERRORS as exc:
                rows.append(dict(row, error=f"sequential: {_why(exc)}"))
                continue
            seq_policy = {"v_mps": v_seq, **cmds}
            sc, _, _ = scenario_for(sub, scn, soc_tol, None, seq_res.timeseries["p_ac_w"].to_numpy())

            def restrict(m):
                hold_ac(m, seq_policy)

            def score3(policy):
                return _score(scn, policy["v_mps"], cmds, soc_tol, road)[:3]

            # joint NLP with the A/C held, then its fixed-mode refinement (a failed refinement keeps the NLP's plan)
            t0 = time.perf_counter()
            try:
                jo = solve_joint(sc, plant, warm=warm_start_of(seq_policy, seq_res), restrict=restrict)
                j_policy = dict(seq_policy, v_mps=jo.policy["v_mps"])
                j_res, e_rel, ok_rel = score3(j_policy)
                row.update(joint_mj=e_rel, joint_relaxed_mj=e_rel, joint_ok=ok_rel)
            except METHOD_ERRORS as exc:
                row.update(joint_mj=None, joint_ok=False, joint_error=_why(exc))
            if row.get("joint_mj") is not None:
                try:
                    ref = refine_fixed_modes(sc, plant, j_policy, j_res,
                                             lambda p: score3(dict(seq_policy, v_mps=p["v_mps"])), restrict=restrict)
                    row.update(joint_mj=min(e_rel, ref.energy_mj) if ok_rel else ref.energy_mj,
                               joint_ok=bool(ok_rel or ref.improved), joint_rounds=ref.rounds)
                except METHOD_ERRORS as exc:
                    row.update(joint_refine_error=_why(exc))
            row["joint_s"] = time.perf_counter() - t0
            if config.coordinated:
                t0 = time.perf_counter()
                try:
                    co = coordinate(sc, plant, seq_policy, seq_res, lam,
                                    lambda p: _score(scn, p["v_mps"], cmds, soc_tol, road), stages=("speed",))
                    row.update(coordinated_mj=co.energy_mj, coordinated_rounds=co.n_rounds,
                               coordinated_converged=co.converged, coordinated_s=time.perf_counter() - t0)
                except METHOD_ERRORS as exc:
                    row.update(coordinated_mj=None, coordinated_error=_why(exc))
            for g in config.grids:
                try:
                    r = solve_reference(task, plant, p_comp, p_bl, scn.initial.soc_pct, load_grid(g), soc_tol)
                    _, e_r, ok_r, _ = _score(scn, r.v_mps, cmds, soc_tol, road)
                    row.update({f"reference_{g}_mj": e_r, f"reference_{g}_ok": ok_r,
                                f"reference_{g}_dp_mj": r.value_j / 1e6, f"reference_{g}_s": r.solve_s,
                                f"reference_{g}_states": r.states, f"reference_{g}_scale": r.scale})
                except METHOD_ERRORS as exc:
                    row.update({f"reference_{g}_mj": None, f"reference_{g}_error": _why(exc)})
            rows.append(row)
    return rows


def vehicle_rows(meta: dict, config: Config, traces) -> dict:
    """Task: one corridor vehicle's approaches on its saved ``traces`` (its SUMO pair,
    :func:`~hevptm.studies.joint_fleet.fleet_vehicles`): the trip's Stage I and II, every approach."""
    if isinstance(traces, VehicleFailed):
        return {"vehicle": meta, "rows": [], "error": str(traces)}
    seed, rel, lane = int(meta["sumo_seed"]), float(meta["release_s"]), int(meta["lane"])
    try:
        case = corridor_case(seed, rel, lane, traces=traces)
        rows = approach_rows(case, scenario_from_args({"battery": "eq3"}), config, meta)
    except VEHICLE_ERRORS as exc:
        return {"vehicle": meta, "rows": [], "error": f"{type(exc).__name__}: {' '.join(str(exc).split())}"}
    return {"vehicle": meta, "rows": rows, "error": ""}


# ------------------------------------------------------------------------------------ the table
def compare(table: pd.DataFrame, grids: tuple) -> pd.DataFrame:
    """Each method's distance to the finest reference [%], the grid error [%] and the flags."""
    t = table.copy()
    fine = grids[-1]
    e_ref = pd.to_numeric(t.get(f"reference_{fine}_mj"), errors="coerce")
    if len(grids) > 1:
        e_c = pd.to_numeric(t.get(f"reference_{grids[-2]}_mj"), errors="coerce")
        t["grid_error_pct"] = 100.0 * (e_c - e_ref).abs() / e_ref
        t["coarse_minus_fine_pct"] = 100.0 * (e_c - e_ref) / e_ref
    else:
        t["grid_error_pct"] = np.nan
    for m in METHODS:
        if f"{m}_mj" not in t.columns:
            continue
        d = 100.0 * (pd.to_numeric(t[f"{m}_mj"], errors="coerce") - e_ref) / e_ref
        t[f"{m}_to_reference_pct"] = d
        t[f"{m}_beats_reference"] = (d < -t["grid_error_pct"].fillna(0.0) - 1e-9) & d.notna()
    return t


def summarize(t: pd.DataFrame, config: Config) -> dict:
    out = {"approaches": int(t[["vehicle_id", "approach"]].drop_duplicates().shape[0]) if len(t) else 0,
           "grids": {g: load_grid(g).__dict__ for g in config.grids}, "batteries": {},
           "interval": "95 % percentile bootstrap of the mean over approaches (studies/uncertainty.py)"}
    for b in config.batteries:
        tb = t[(t.get("battery") == b)] if "battery" in t.columns else t.iloc[:0]
        r = {"rows": int(len(tb))}
        for col in ["grid_error_pct", "coarse_minus_fine_pct"] + [f"{m}_to_reference_pct" for m in METHODS]:
            if col in tb.columns:
                m_, lo, hi = bootstrap_mean_ci(pd.to_numeric(tb[col], errors="coerce").to_numpy(float))
                vals = pd.to_numeric(tb[col], errors="coerce")
                r[col] = {"mean": m_, "ci95": [lo, hi], "min": float(vals.min()) if vals.notna().any() else None,
                          "max": float(vals.max()) if vals.notna().any() else None, "n": int(vals.notna().sum())}
        for m in METHODS:
            if f"{m}_beats_reference" in tb.columns:
                r[f"{m}_beats_reference"] = int(tb[f"{m}_beats_reference"].astype(bool).sum())
        out["batteries"][b] = r
    return out


def markdown(t: pd.DataFrame, s: dict, config: Config) -> str:
    fine = config.grids[-1]
    cols = ["vehicle_id", "approach", "battery", "duration_s", "distance_m"] + \
           [f"reference_{g}_mj" for g in config.grids] + [f"{m}_mj" for m in METHODS if f"{m}_mj" in t.columns] + \
           ["grid_error_pct"] + [f"{m}_to_reference_pct" for m in METHODS if f"{m}_to_reference_pct" in t.columns]
    cols = [c for c in cols if c in t.columns]
    lines = [f"Global reference (DP on the {fine} grid) against the local methods on {s['approaches']} approaches; "
             "energies are plant replays [MJ], distances (method - reference) / reference [%].", "",
             io.markdown_table(t[cols], floatfmt=".4f"), ""]
    for b, r in s["batteries"].items():
        parts = [f"{k} {v['mean']:.3f} [{v['ci95'][0]:.3f}, {v['ci95'][1]:.3f}]" for k, v in r.items()
                 if isinstance(v, dict) and v.get("mean") is not None and np.isfinite(v["mean"])]
        flags = ", ".join(f"{m} {r.get(f'{m}_beats_reference', 0)}" for m in METHODS)
        lines.append(f"- {b}: " + "; ".join(parts) + f"; beating the reference by more than the grid error: {flags}")
    return "\n".join(lines) + "\n"


def plot(t: pd.DataFrame, config: Config, path) -> None:
    fig, axes = plt.subplots(1, len(config.batteries), figsize=(5.2 * len(config.batteries), 3.8), squeeze=False)
    for ax, b in zip(axes[0], config.batteries):
        tb = t[t["battery"] == b].reset_index(drop=True)
        x = np.arange(len(tb))
        for m, mk in zip(METHODS, ("o", "s", "^")):
            if f"{m}_to_reference_pct" in tb.columns:
                ax.plot(x, tb[f"{m}_to_reference_pct"].astype(float), mk, label=m)
        if "grid_error_pct" in tb.columns:
            ge = tb["grid_error_pct"].astype(float)
            ax.fill_between(x, -ge, ge, color="0.85", step="mid", label=f"grid error ({config.grids[-2] if len(config.grids) > 1 else '-'} vs {config.grids[-1]})")
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xticks(x, [f"{r.vehicle_id[-3:]}/{r.approach}" for r in tb.itertuples()], rotation=90, fontsize=7)
        ax.set_title(f"{b} battery")
        ax.set_ylabel(f"energy above the {config.grids[-1]}-grid reference [%]")
        ax.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, path)


# ------------------------------------------------------------------------------------ the run
def run(config: Config, rd: rundir.RunDir, engine: engines.Engine) -> Summary:
    """Run (or resume) the study in ``rd``; returns the summary written to ``summary.json``."""
    root = rd.work
    vehicles = fleet_vehicles(rd, config.n_vehicles, engine, config.vehicle_run, config.quiet)  # both batteries' SUMO pair
    key = {k: v for k, v in config.key_parts().items() if k != "n_vehicles"}   # a larger N reuses the vehicles done
    units = []
    for b in config.batteries:   # battery by battery: a stopped run keeps every finished battery's vehicles
        one = config.replace(battery=b)
        for vid, (meta, traces) in vehicles.items():
            name = f"vehicles/{vid}/{b}"
            units.append(engines.Unit(name, rd.unit_key(name, meta, dict(key, battery=b)), vehicle_rows,
                                      (meta, one, traces)))

    def save(name, rec):
        return [io.write_json(root / name / "rows.json", rec)]

    def load(name):
        try:
            return io.read_json(root / name / "rows.json", "saved approaches")
        except (FileNotFoundError, io.ResultFileError):
            return None

    def done(name, rec, reused):
        if not config.quiet:
            what = rec["error"] or f"{len(rec['rows'])} rows"
            print(f"  reference: {name} {'loaded' if reused else 'done'}: {what}", flush=True)

    recs = engines.run_units(rd, engine, units, save, load, desc="reference", quiet=config.quiet, on_done=done)
    rows = [row for k in sorted(recs) for row in recs[k]["rows"]]
    t = compare(pd.DataFrame(rows), config.grids) if rows else pd.DataFrame()
    s = summarize(t, config) if rows else {"approaches": 0, "batteries": {}}
    s["failed_vehicles"] = {recs[k]["vehicle"]["vehicle_id"]: recs[k]["error"] for k in sorted(recs) if recs[k]["error"]}
    s["notes"] = {"reference": "solvers/reference_dp.py: DP over (time, position, speed, SOC), A/C commands held, jerk "
                               "limit relaxed; scored by the plant replay like every method",
                  "distance": "(method - reference on the finest grid) / reference [%]; negative = the method is better",
                  "grid_error": "|coarse - fine| / fine [%] of the reference's replay"}
    io.write_csv(root / "approaches.csv", t)
    io.atomic_write_text(root / "reference.md", markdown(t, s, config) if rows else "no approach finished\n")
    if not config.no_plot and rows:
        plot(t, config, root / "reference.png")
    io.write_json(root / "summary.json", s)
    return Summary(s)
