"""Benchmark of the Stage I corridor co-simulation (SUMO via libsumo + planning + scoring).

Prints SUMO's speed as simulated seconds per wall second for

1. the background traffic alone (no eco vehicle, 0.1 s step),
2. a baseline run carrying one batch of twins (SUMO drives them; crossings recorded),
3. an eco run carrying one batch of eco vehicles (queue prediction + Eq. (4) plans + commands),

and the wall time of the 50-vehicle study: measured by running it with ``--full DIR`` (resumable;
about 3 min here), otherwise **extrapolated** from one measured batch (two runs + scoring) times
the number of batches, and labelled as such.

Usage::

    .venv/bin/python benchmarks/corridor.py [--seed 0] [--full results/corridor50]
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time

from hevptm.solvers.traffic import CorridorSimulation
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

    cfg = cs.CorridorConfig(n_vehicles=50, seed=a.seed)
    sched = cs.release_schedule(cfg)
    rows = sched[sched["batch"] == 0]
    rel = list(zip(rows["vehicle_id"], rows["release_s"], rows["lane"]))

    rate_bg, wall_bg = background_rate(cfg.sumo_seed(0))
    print(f"background traffic alone      : {rate_bg:7.1f} simulated s / wall s  (1400 s in {wall_bg:.1f} s)")
    base, st_b = cs.simulate_batch(cfg.sumo_seed(0), rel, "baseline", cfg)
    print(f"baseline run, {len(rel)} twins        : {st_b['sim_time_s'] / st_b['wall_s']:7.1f} simulated s / wall s  "
          f"({st_b['sim_time_s']:.0f} s in {st_b['wall_s']:.1f} s)")
    eco, st_e = cs.simulate_batch(cfg.sumo_seed(0), rel, "eco", cfg)
    print(f"eco run with planning, {len(rel)} eco : {st_e['sim_time_s'] / st_e['wall_s']:7.1f} simulated s / wall s  "
          f"({st_e['sim_time_s']:.0f} s in {st_e['wall_s']:.1f} s; {st_e['plans']} plans, "
          f"{st_e['plan_solve_s']:.2f} s in IPOPT)")
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        for meta in rows.to_dict("records"):
            cs._vehicle_record(meta, eco[meta["vehicle_id"]], base[meta["vehicle_id"]], cs.Path(tmp))
    score_s = time.perf_counter() - t0
    batch_s = st_b["wall_s"] + st_e["wall_s"] + score_s
    n_batches = math.ceil(cfg.n_vehicles / cfg.batch_size)
    print(f"scoring {len(rel)} vehicles (2 x simulate): {score_s:.1f} s")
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
