"""Benchmark of the Stage I corridor co-simulation (SUMO via libsumo + planning + scoring).

Prints, for one batch of the study (seed 0, batch 0, five vehicles):

1. SUMO's speed on the background traffic alone (simulated seconds per wall second),
2. a twin run (SUMO drives the batch; the reference run of the ratios below),
3. an eco run (queue prediction + Eq. (4) plans + departures + commands),

and the **per-vehicle planning cost** as ratios against the twin run in the same process (the
machines are shared and noisy): the eco run's extra wall time per vehicle, the controller's own
time per vehicle (planning and commands) and IPOPT's time per vehicle, each divided by the twin
run's wall time.  The wall time of the 50-vehicle study is measured with ``--full DIR``
(resumable), otherwise **extrapolated** from the batch and labelled as such.

Usage::

    .venv/bin/python benchmarks/corridor.py [--seed 0] [--full results/corridor50]
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
from pathlib import Path

from hevptm.sim.sumo import CorridorSimulation
from hevptm.studies import corridor as cs


def background_rate(seed: int, t_end_s: float = 1400.0) -> tuple[float, float]:
    """Simulated seconds per wall second of the background traffic alone (excluding start-up)."""
    with CorridorSimulation(seed=seed, max_time_s=t_end_s) as sim:
        t0 = time.perf_counter()
        sim.run_until(t_end_s)
        wall = time.perf_counter() - t0
    return t_end_s / wall, wall


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--full", default=None, help="run the 50-vehicle study into this folder and time it")
    a = ap.parse_args(argv)

    cfg = cs.CorridorConfig.defaults(n_vehicles=50, seed=a.seed)
    settings = cs.load_settings(direction=cfg.direction)
    sched = cs.release_schedule(cfg)
    rows = sched[sched["batch"] == 0]
    rel = list(zip(rows["vehicle_id"], rows["release_s"], rows["lane"]))
    n = len(rel)

    rate_bg, wall_bg = background_rate(cfg.sumo_seed(0))
    print(f"background traffic alone      : {rate_bg:7.1f} simulated s / wall s  (1400 s in {wall_bg:.1f} s)")
    base, st_b = cs.simulate_batch(cfg.sumo_seed(0), rel, "baseline", cfg, settings)
    print(f"twin run, {n} twins            : {st_b['sim_time_s'] / st_b['wall_s']:7.1f} simulated s / wall s  "
          f"({st_b['sim_time_s']:.0f} s in {st_b['wall_s']:.1f} s)")
    eco, st_e = cs.simulate_batch(cfg.sumo_seed(0), rel, "eco", cfg, settings)
    print(f"eco run with planning, {n} eco : {st_e['sim_time_s'] / st_e['wall_s']:7.1f} simulated s / wall s  "
          f"({st_e['sim_time_s']:.0f} s in {st_e['wall_s']:.1f} s; {st_e['plans']} plans, "
          f"{st_e['plan_solve_s']:.2f} s in IPOPT, {st_e['control_s']:.2f} s in the controller)")
    ref = st_b["wall_s"]
    extra = (st_e["wall_s"] - ref) / n
    print(f"per-vehicle planning cost, as a fraction of the twin run's wall time ({ref:.1f} s):")
    print(f"  eco run's extra wall time / vehicle : {extra / ref:.4f}  ({extra:.2f} s)")
    print(f"  controller time / vehicle           : {st_e['control_s'] / n / ref:.4f}  ({st_e['control_s'] / n:.2f} s)")
    print(f"  IPOPT time / vehicle                : {st_e['plan_solve_s'] / n / ref:.4f}  "
          f"({st_e['plan_solve_s'] / n:.2f} s; {st_e['plans'] / n:.1f} plans / vehicle)")
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        for meta in rows.to_dict("records"):
            cs.vehicle_record(meta, eco[meta["vehicle_id"]], base[meta["vehicle_id"]], Path(tmp), settings.scoring)
    score_s = time.perf_counter() - t0
    batch_s = st_b["wall_s"] + st_e["wall_s"] + score_s
    n_batches = math.ceil(cfg.n_vehicles / cfg.batch_size)
    print(f"scoring {n} vehicles (2 x simulate): {score_s:.1f} s")
    print(f"50-vehicle study, EXTRAPOLATED from one batch: {n_batches} batches x {batch_s:.1f} s = "
          f"{n_batches * batch_s / 60:.1f} min")
    if a.full:
        t0 = time.perf_counter()
        s = cs.run_corridor(dict(vehicles=50, seed=a.seed), a.full)
        wall = time.perf_counter() - t0
        note = " (resumed: finished batches were skipped)" if s["vehicles_resumed"] else ""
        print(f"50-vehicle study, MEASURED: {wall / 60:.1f} min wall{note}; mean saving "
              f"{s['mean_saving_pct']:.1f} %, max {s['max_saving_pct']:.1f} %, {s['n_negative']} worse")


if __name__ == "__main__":
    main()
