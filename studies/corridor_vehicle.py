"""One corridor vehicle: its pair of runs (eco, twin) resampled to 1 s, saved and scored on the plant
(:func:`vehicle_record`, the task :func:`score_vehicle`), and the one-vehicle API of the main study
(:func:`one_vehicle_traces`).  Every trace is scored by :func:`score_trace`: the plant simulator
with the constant set-point A/C and the rule-based split of the scenario.
"""

from __future__ import annotations

import dataclasses
import io as _text_io
import math
from pathlib import Path

import numpy as np
import pandas as pd

from hevptm.formulations.cycles import resample_trace
from hevptm.formulations.params import ParameterError, check_range
from hevptm.formulations.scenario import Scenario
from hevptm.control.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.sim.corridor_run import VehicleRun, baseline_run, eco_run
from hevptm.sim.simulate import simulate

from . import engine as engines
from . import io
from .corridor_config import CorridorConfig, ScoringParams, check_inputs, load_settings

__all__ = ["VEHICLE_COLUMNS", "OVERRIDE_COLUMNS", "score_vehicle", "count_stops", "trace_1s", "trace_csv",
           "baseline_replay", "score_trace", "scored_fields", "vehicle_record", "one_vehicle_traces"]

VEHICLE_COLUMNS = [
    "vehicle_id", "batch", "sumo_seed", "attempt", "release_s", "lane", "depart_s",
    "baseline_fuel_g", "eco_fuel_g", "fuel_saving_pct",
    "baseline_energy_mj", "eco_energy_mj", "saving_pct",
    "baseline_soc_end_pct", "eco_soc_end_pct",
    "baseline_travel_time_s", "eco_travel_time_s", "travel_time_change_pct",
    "baseline_distance_m", "eco_distance_m",
    "baseline_stops", "eco_stops", "overrides", "override_s", "plans",
    "profiles", "eco_red_crossings", "baseline_red_crossings",
]


OVERRIDE_COLUMNS = ["vehicle_id", "t_start_s", "t_end_s", "duration_s", "max_deficit_mps", "tls_id"]


def score_vehicle(meta: dict, eco_result, base_result, scoring: ScoringParams, scenario: Scenario,
                  route=None) -> dict:
    """Task: one vehicle's record from the results of its eco and baseline runs (see
    :func:`vehicle_record`; ``route``: the eco route of a user's network, for the grade); the traces
    come back as CSV text (``trace_csv``) for the caller to save, byte for byte what was scored."""
    vid = meta["vehicle_id"]
    rec = vehicle_record(meta, eco_result[0][vid], base_result[0][vid], None, scoring, scenario, as_saved=True,
                         route=route)
    rec.pop("traces")
    return rec


def count_stops(v_mps, stop_mps: float, go_mps: float) -> int:
    """Number of stops in a speed series: drops below ``stop_mps`` after being above ``go_mps``.

    Parameters
    ----------
    v_mps : array
        Speeds [m/s] (any uniform step).
    stop_mps, go_mps : float
        Hysteresis thresholds [m/s], ``stop_mps < go_mps`` (:class:`ScoringParams`).
    """
    stopped, n = False, 0
    for v in np.asarray(v_mps, dtype=float):
        if not stopped and v < stop_mps:
            stopped, n = True, n + 1
        elif stopped and v > go_mps:
            stopped = False
    return n


def trace_1s(traj: pd.DataFrame, route=None) -> pd.DataFrame:
    """1-s trace of a 0.1-s trajectory, for scoring and saving.

    Parameters
    ----------
    traj : pandas.DataFrame
        The 0.1-s trajectory (``t_s, pos_m, v_mps, v_cmd_mps, override``).
    route : hevptm.sim.network.EcoRoute, optional
        The eco route of a user's network: the trace then carries its ``grade_pct`` at the
        trace's positions (:meth:`~hevptm.sim.network.EcoRoute.grade_pct`); None (the built-in
        corridor, flat): no grade column.

    Returns
    -------
    pandas.DataFrame
        ``t_s`` (from 0) [s] and ``v_mps`` [m/s] from :func:`resample_trace` (linear), plus
        ``t_abs_s`` (simulation time) [s], ``pos_m`` [m], ``v_cmd_mps`` (command at that second,
        NaN when SUMO drives) [m/s], ``override`` (any override in the following second) and, on a
        user's network, ``grade_pct`` [%].
    """
    t = traj["t_s"].to_numpy(float)
    tr = resample_trace(t, traj["v_mps"].to_numpy(float))
    t_abs = tr["t_s"].to_numpy() + t[0]
    tr["t_abs_s"] = t_abs
    tr["pos_m"] = np.interp(t_abs, t, traj["pos_m"].to_numpy(float))
    idx = np.clip(np.searchsorted(t, t_abs - 1e-6), 0, len(t) - 1)
    tr["v_cmd_mps"] = traj["v_cmd_mps"].to_numpy(float)[idx]
    sec = np.floor((t - t[0]) + 1e-6).astype(int)
    ov = pd.Series(traj["override"].to_numpy(bool)).groupby(sec).any()
    tr["override"] = ov.reindex(range(len(tr)), fill_value=False).to_numpy().astype(int)
    if route is not None:
        tr["grade_pct"] = np.round(route.grade_pct(tr["pos_m"].to_numpy(float)), 4)
    return tr


def trace_csv(trace: pd.DataFrame) -> str:
    """The CSV text a 1-s trace is saved as (6 significant digits, :func:`hevptm.studies.io.csv_text`)."""
    return io.csv_text(trace)


def baseline_replay(trace: pd.DataFrame, scenario: Scenario):
    """The plant simulation of a 1-s trace (with its ``grade_pct`` if it carries one) under the
    constant set-point A/C and the rule-based split of ``scenario``."""
    cols = ["t_s", "v_mps"] + [c for c in ("grade_pct",) if c in trace.columns]
    return simulate(trace[cols], ConstantSetpointAC.from_scenario(scenario),
                    RuleBasedSplit.from_scenario(scenario), scenario)


def score_trace(trace: pd.DataFrame, scenario: Scenario) -> dict:
    """Score a 1-s speed trace with the plant simulator (Stage I setting of the paper §V).

    Runs :func:`hevptm.sim.simulate.simulate` on ``scenario`` with the constant set-point A/C
    (26 °C) and the rule-based split; returns the simulator's summary (``energy_equiv_mj`` [MJ],
    ``fuel_g`` [g], ``soc_end_pct`` [%], ...).
    """
    return baseline_replay(trace, scenario).summary


def _override_episodes(vid: str, traj: pd.DataFrame, crossings: list) -> list[dict]:
    """Contiguous runs of overridden 0.1-s frames, with the largest speed deficit and the light."""
    ov = traj["override"].to_numpy(bool)
    if not ov.any():
        return []
    t = traj["t_s"].to_numpy(float)
    deficit = (traj["v_cmd_mps"] - traj["v_mps"]).to_numpy(float)
    edges = np.flatnonzero(np.diff(np.r_[0, ov.astype(int), 0]))
    cross_t = [(c["t_cross_s"], c["tls_id"]) for c in crossings]
    out = []
    for a, b in zip(edges[::2], edges[1::2]):
        tls = next((k for tc, k in cross_t if tc >= t[a]), "")
        out.append(dict(vehicle_id=vid, t_start_s=t[a], t_end_s=t[b - 1], duration_s=round((b - a) * 0.1, 1),
                        max_deficit_mps=float(np.nanmax(deficit[a:b])), tls_id=tls))
    return out


def scored_fields(sb: dict, se: dict) -> dict:
    """The scored figures of a vehicle's row from the simulator summaries of its baseline and eco
    traces (``fuel_g``, ``energy_equiv_mj``, ``soc_end_pct``, ``distance_m``): both fuels and
    energies, the savings [%], end SOCs [%] and distances [m]."""
    return dict(
        baseline_fuel_g=sb["fuel_g"], eco_fuel_g=se["fuel_g"],
        fuel_saving_pct=100.0 * (sb["fuel_g"] - se["fuel_g"]) / sb["fuel_g"] if sb["fuel_g"] > 0 else math.nan,
        baseline_energy_mj=sb["energy_equiv_mj"], eco_energy_mj=se["energy_equiv_mj"],
        saving_pct=100.0 * (sb["energy_equiv_mj"] - se["energy_equiv_mj"]) / sb["energy_equiv_mj"],
        baseline_soc_end_pct=sb["soc_end_pct"], eco_soc_end_pct=se["soc_end_pct"],
        baseline_distance_m=sb["distance_m"], eco_distance_m=se["distance_m"])


def vehicle_record(meta: dict, eco: VehicleRun, base: VehicleRun, out_dir: Path | None,
                   scoring: ScoringParams, scenario: Scenario, as_saved: bool | None = None, route=None) -> dict:
    """Resample, save (or render), read back and score one vehicle's pair of traces; its record.

    Parameters
    ----------
    meta : dict
        ``vehicle_id``, ``batch``, ``sumo_seed``, ``release_s``, ``lane`` and optionally
        ``attempt``.
    eco, base : VehicleRun
        The eco run and the twin's.
    out_dir : path or None
        Where ``traces/`` go (None: not saved here — the CSV text is returned to be saved).
    scoring : ScoringParams
    scenario : Scenario
        Of the scoring (:func:`score_trace`).
    as_saved : bool, optional
        Score the traces as parsed back from their CSV text (default: when ``out_dir`` is
        given); otherwise the in-memory 1-s traces are scored and returned.
    route : hevptm.sim.network.EcoRoute, optional
        The eco route of a user's network: the traces carry its grade (:func:`trace_1s`).

    Returns
    -------
    dict
        ``row`` (:data:`VEHICLE_COLUMNS`), ``crossings``, ``overrides``, ``plans`` (without
        their wall-clock solve times), ``predictions``, ``plan_solve_s`` (IPOPT time of the
        vehicle's plans [s], a timing), ``traces`` (``{"eco", "baseline"}`` 1-s frames, the ones
        scored) and ``trace_csv`` (the CSV text of the traces).
    """
    vid = meta["vehicle_id"]
    as_saved = out_dir is not None if as_saved is None else bool(as_saved)
    traces, texts = {}, {}
    for run in (base, eco):
        tr = trace_1s(run.trajectory, route)
        text = trace_csv(tr)
        if out_dir is not None:
            io.atomic_write_text(Path(out_dir) / "traces" / f"{vid}_{run.mode}.csv", text)
        traces[run.mode] = pd.read_csv(_text_io.StringIO(text)) if as_saved else tr  # score what is saved
        texts[run.mode] = text
    sb, se = score_trace(traces["baseline"], scenario), score_trace(traces["eco"], scenario)
    tt_b = len(base.trajectory) * 0.1
    tt_e = len(eco.trajectory) * 0.1
    overrides = _override_episodes(vid, eco.trajectory, eco.crossings)
    stop, go = scoring.stop_speed_mps, scoring.go_speed_mps
    row = dict(
        vehicle_id=vid, batch=meta["batch"], sumo_seed=meta["sumo_seed"], attempt=int(meta.get("attempt", 0)),
        release_s=meta["release_s"], lane=meta["lane"], depart_s=float(eco.trajectory["t_s"].iloc[0]),
        **scored_fields(sb, se),
        baseline_travel_time_s=round(tt_b, 1), eco_travel_time_s=round(tt_e, 1),
        travel_time_change_pct=100.0 * (tt_e - tt_b) / tt_b,
        baseline_stops=count_stops(base.trajectory["v_mps"], stop, go),
        eco_stops=count_stops(eco.trajectory["v_mps"], stop, go),
        overrides=len(overrides), override_s=round(sum(o["duration_s"] for o in overrides), 1),
        plans=len(eco.plans),
        profiles="/".join(c.get("profile_type") or "-" for c in eco.crossings),
        eco_red_crossings=sum(c["signal_state"] == "r" for c in eco.crossings),
        baseline_red_crossings=sum(c["signal_state"] == "r" for c in base.crossings),
    )
    row = {k: row[k] for k in VEHICLE_COLUMNS}
    plans = [{k: v for k, v in p.items() if not io.is_timing_key(k)} for p in eco.plans]
    return dict(row=row, crossings=base.crossings + eco.crossings, overrides=overrides, plans=plans,
                predictions=eco.predictions, plan_solve_s=float(sum(p.get("solve_time_s", 0.0) for p in eco.plans)),
                traces=traces, trace_csv=texts)


def one_vehicle_traces(seed: int, release_s: float, lane: int, direction: str = "eb",
                       comm_range_m: float | None = None, demand_scale: float | None = None,
                       twin_driver: str | None = None, engine: engines.Engine | None = None,
                       scenario: Scenario | None = None, network: dict | None = None):
    """One eco vehicle and its twin, alone in the background traffic, at 1 s.

    Runs two corridor simulations with SUMO seed ``seed`` (eco and twin; two tasks on ``engine``
    if given, else one after the other here) and resamples both trajectories to 1 s.

    Parameters
    ----------
    seed : int
        SUMO seed [-], >= 0.
    release_s : float
        Release time [s], in [0, 3600] (>= 300 s lets the background traffic build up).
    lane : int
        Entry lane, 0 (right) or 1 (left).
    direction : str
        ``"eb"`` or ``"wb"``.
    comm_range_m, demand_scale, twin_driver : optional
        Planning range [m], background demand multiplier [-] and the twin's driver; default the
        study's (``study.yaml``).
    engine : Engine, optional
        Where the two runs go (:mod:`hevptm.studies.engine`).
    scenario : Scenario, optional
        The plant of the planner's fuel objective and of the scoring (default the study's,
        ``data/``): e.g. a ``--vehicle``'s.
    network : dict, optional
        A user's network (``net``, ``routes``, ``eco_route`` or ``eco_from``/``eco_to``;
        :func:`~hevptm.studies.corridor_config.load_settings`) instead of the built-in corridor; the
        lane is then clipped to the lanes of the route's first edge and the traces carry its grade.

    Returns
    -------
    (baseline_trace, eco_trace, info)
        Two frames with ``t_s`` (from 0), ``v_mps`` and the extra columns of :func:`trace_1s`;
        ``info`` is the per-vehicle row of ``vehicles.csv`` plus ``crossings``, ``overrides``,
        ``plans`` and ``predictions`` (lists of dicts).
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise ParameterError(f"seed: expected an integer, got {seed!r}")
    check_range("seed", int(seed), 0, 2_000_000_000, "-")
    check_range("release_s", release_s, 0.0, 3600.0, "s")
    if lane not in (0, 1):
        raise ParameterError(f"lane must be 0 or 1, got {lane!r}")
    over = dict(n_vehicles=1, direction=direction)
    for k, v in (("comm_range_m", comm_range_m), ("demand_scale", demand_scale), ("twin_driver", twin_driver)):
        if v is not None:
            over[k] = v
    cfg = CorridorConfig.defaults(**over)
    settings = load_settings(direction=cfg.direction, network=network)
    if scenario is not None:
        settings = dataclasses.replace(settings, scenario=scenario)
    check_inputs(cfg, settings)
    rel = [("veh", float(release_s), int(lane))]
    if engine is None:
        eco, base = eco_run(int(seed), rel, ("veh",), cfg, settings), baseline_run(int(seed), rel, cfg, settings)
    else:
        te = engine.submit(eco_run, int(seed), rel, ("veh",), cfg, settings, key=f"eco-veh-{seed}", meta={"kind": "eco"})
        tb = engine.submit(baseline_run, int(seed), rel, cfg, settings, key=f"baseline-veh-{seed}",
                           meta={"kind": "baseline"})
        done = {t.key: t.result() for t in engine.as_completed()}
        eco, base = done[te.key], done[tb.key]
    meta = dict(vehicle_id="veh", batch=0, sumo_seed=int(seed), release_s=float(release_s), lane=int(lane))
    rec = vehicle_record(meta, eco[0]["veh"], base[0]["veh"], None, settings.scoring, settings.scenario,
                         route=settings.files.eco_route)
    info = dict(rec["row"], crossings=rec["crossings"], overrides=rec["overrides"], plans=rec["plans"],
                predictions=rec["predictions"])
    return rec["traces"]["baseline"], rec["traces"]["eco"], info
