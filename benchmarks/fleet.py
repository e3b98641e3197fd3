"""Benchmark of the fleet engine: one corridor study serial and on a 2-worker LocalCluster.

Runs the same study (default: 20 vehicles, seed 0, isolated design, no figures) twice, into two
temporary folders:

1. **serial** (``--workers 1``: every task in this process) — the reference run;
2. on a **LocalCluster** of ``--workers`` (default 2) single-threaded worker processes,

and prints the wall times, the parallel efficiency ``T_serial / (N * T_parallel)`` (with and
without the cluster's start-up, which is timed on its own), whether the two folders hold the same
files byte for byte (every file but ``timings.json``), the per-task costs by kind (SUMO baseline
runs, eco runs, scoring) measured where the tasks ran, and the machine's load average before and
after (the machines are shared: a busy machine lowers the efficiency).

From the measured per-task costs it **projects** the wall time of a sweep of ``--project-vehicles``
vehicle-scenarios (default 10,000) on ``--project-workers`` workers (default 64).  The projection
assumes: workers as fast as this machine's cores were during the run; per-task costs equal to the
means measured here (the same corridor, 5 vehicles per batch, isolated design); no baseline run
shared between scenarios (a sweep over controller options or ranges shares them, so this is the
upper end); tasks spread evenly over the workers (thousands of tasks of similar length on 64
workers); the client's own work per vehicle (saving records and traces) overlaps with the tasks
and is done by one process; the scheduler's overhead per task (about a millisecond) neglected.

Usage::

    nice .venv/bin/python benchmarks/fleet.py [--vehicles 20] [--seed 0] [--workers 2]
"""

from __future__ import annotations

import argparse
import math
import os
import tempfile
import time
from pathlib import Path

from hevptm.studies import corridor as cs
from hevptm.studies import engine, io


def _tree(root: Path) -> dict[str, bytes]:
    """Every file under ``root`` but the wall-clock timings and the lock."""
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file() and p.name != io.TIMINGS_FILE and p.relative_to(root).as_posix() != ".hevptm/lock"}


def _run(args: dict, out: Path) -> tuple[float, float, dict]:
    """Wall time [s], this process's CPU time [s] and ``timings.json`` of one study."""
    c0, t0 = time.process_time(), time.perf_counter()
    cs.run_corridor(args, out)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return wall, cpu, io.read_json(out / io.TIMINGS_FILE)


def _load() -> str:
    return "/".join(f"{x:.2f}" for x in os.getloadavg())


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vehicles", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--project-vehicles", type=int, default=10_000)
    ap.add_argument("--project-workers", type=int, default=64)
    a = ap.parse_args(argv)
    n = a.workers
    study = dict(vehicles=a.vehicles, seed=a.seed, design="isolated", no_plot=True, quiet=True)
    print(f"corridor study: {a.vehicles} vehicles, seed {a.seed}, isolated design, no figures; "
          f"{os.cpu_count()} cores, load average (1/5/15 min) before: {_load()}")

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        t_ser, cpu_ser, tim_ser = _run(dict(study, workers=1), tmp / "serial")
        print(f"serial (this process)         : {t_ser:7.1f} s wall ({cpu_ser:.1f} s CPU); load after: {_load()}")

        t0 = time.perf_counter()
        with engine.open_engine(workers=n):
            pass
        t_start = time.perf_counter() - t0
        t_par, cpu_par, tim_par = _run(dict(study, workers=n), tmp / "parallel")
        print(f"LocalCluster, {n} workers        : {t_par:7.1f} s wall (client {cpu_par:.1f} s CPU; cluster start-up "
              f"alone {t_start:.1f} s); load after: {_load()}")
        same = _tree(tmp / "serial") == _tree(tmp / "parallel")
        n_files = len(_tree(tmp / "serial"))

    eff = t_ser / (n * t_par)
    eff_warm = t_ser / (n * max(t_par - t_start, 1e-9))
    print(f"speed-up {t_ser / t_par:.2f}x; parallel efficiency T1 / ({n} x T{n}) = {eff:.2f} "
          f"({eff_warm:.2f} without the cluster start-up); target >= 0.80")
    print(f"identical results: {'yes' if same else 'NO'} ({n_files} files compared byte for byte, timings.json "
          "excluded)")

    print("per-task costs where they ran (serial run | parallel run):")
    kinds = sorted(set(tim_ser["tasks"]) | set(tim_par["tasks"]))
    for k in kinds:
        s, p = tim_ser["tasks"].get(k, {}), tim_par["tasks"].get(k, {})
        print(f"  {k:9s}: {s.get('tasks', 0):3d} tasks, mean {s.get('mean_wall_s') or 0:6.2f} s | "
              f"{p.get('tasks', 0):3d} tasks, mean {p.get('mean_wall_s') or 0:6.2f} s")
    client_s = max(t_ser - tim_ser["task_wall_s"], 0.0)
    print(f"  client's own work in the serial run (wall minus tasks): {client_s:.1f} s "
          f"({client_s / a.vehicles:.2f} s per vehicle)")

    # projection, from the serial run's per-task means (the parallel run's are printed beside them)
    cost = {k: tim_ser["tasks"][k]["mean_wall_s"] for k in ("baseline", "eco", "score")}
    cfg = cs.CorridorConfig.defaults(n_vehicles=a.vehicles, seed=a.seed)
    nv, nw = a.project_vehicles, a.project_workers
    n_base = math.ceil(nv / cfg.batch_size)
    work = n_base * cost["baseline"] + nv * (cost["eco"] + cost["score"])
    critical = cost["baseline"] + cost["eco"] + cost["score"]
    ideal = work / nw + critical
    client_total = nv * client_s / a.vehicles
    measured = work / (nw * eff_warm) + critical + t_start
    print(f"projection, {nv:,} vehicle-scenarios on {nw} workers: {n_base:,} baseline runs x "
          f"{cost['baseline']:.2f} s + {nv:,} eco runs x {cost['eco']:.2f} s + {nv:,} scorings x {cost['score']:.2f} s "
          f"= {work / 3600:.1f} worker-hours")
    print(f"  ideal (work / {nw} + one chain baseline -> eco -> score of {critical:.1f} s): {ideal / 60:.1f} min")
    print(f"  at the efficiency measured here ({eff_warm:.2f}) plus the start-up: {measured / 60:.1f} min")
    print(f"  the client's own work, one process, overlapping the tasks: {client_total / 60:.1f} min "
          f"({'below' if client_total < measured else 'ABOVE: it would bound'} the tasks' wall time)")


if __name__ == "__main__":
    main()
