"""Benchmark of the two-layer A/C MPC in closed loop over a full drive cycle.

Prints, per step, the median and max solve times of both layers (warm-started persistent IPOPT
for the NLPs; warm-started OSQP for the QP piloting), IPOPT iterations, and the closed loop's
real-time factor (wall time / simulated time, including the plant simulation).

Usage::

    .venv/bin/python benchmarks/mpc.py [--cycle udds] [--piloting nlp qp] [--sched-period 1]
                                       [--dt-sched 5] [--h-long 180] [--h-short 30]
"""

from __future__ import annotations

import argparse
import platform
import time

import numpy as np

import hevptm.solvers  # noqa: F401
from hevptm.formulations.cycles import load_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.control.baseline import RuleBasedSplit
from hevptm.control.hmpc import HMPCController
from hevptm.sim.simulate import simulate


def bench(trace, sc, piloting, sched_period):
    t0 = time.perf_counter()
    ctrl = HMPCController.from_scenario(trace, sc, piloting=piloting, sched_period_s=sched_period)
    # the layers are built and compiled at their first solve, outside the solve times below
    setup_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    res = simulate(trace, ctrl, RuleBasedSplit.from_scenario(sc), sc)
    wall = time.perf_counter() - t0
    log = ctrl.log_frame()
    sched = log["sched_solve_s"].dropna().to_numpy()
    pilot = log["pilot_solve_s"].to_numpy()
    step = np.nan_to_num(log["sched_solve_s"].to_numpy()) + pilot
    return {
        "piloting": piloting, "setup_s": setup_s, "sched_p50_ms": 1e3 * np.median(sched), "sched_max_ms": 1e3 * sched.max(),
        "sched_iters_p50": float(np.median(log.loc[log.sched_solved, "sched_iters"])),
        "pilot_p50_ms": 1e3 * np.median(pilot), "pilot_max_ms": 1e3 * pilot.max(),
        "pilot_iters_p50": float(np.median(log["pilot_iters"])),
        "step_p50_ms": 1e3 * np.median(step), "step_max_ms": 1e3 * step.max(),
        "failed": int((~log.sched_ok).sum() + (~log.pilot_ok).sum()),
        "wall_s": wall, "sim_s": float(len(trace)), "rtf": wall / len(trace),
        "ac_energy_mj": res.summary["ac_energy_mj"],
    }


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cycle", default="udds")
    p.add_argument("--piloting", nargs="+", default=["nlp", "qp"], choices=["nlp", "qp"])
    p.add_argument("--sched-period", type=int, default=1)
    p.add_argument("--dt-sched", type=float, default=None)
    p.add_argument("--h-long", type=float, default=None)
    p.add_argument("--h-short", type=float, default=None)
    a = p.parse_args(argv)
    sc = load_scenario().updated(dt_sched_s=a.dt_sched, h_long_s=a.h_long, h_short_s=a.h_short)
    mp = sc.controllers.ac_mpc
    trace = load_trace(a.cycle, sc.plant.vehicle.speed_limit_mps)
    print(f"A/C H-MPC benchmark: {a.cycle} ({len(trace)} s), H_l = {mp.h_long_s:g} s in {mp.n_sched} steps of "
          f"{mp.dt_sched_s:g} s, H_s = {mp.h_short_s:g} s, scheduling every {a.sched_period} s; "
          f"{platform.processor() or platform.machine()}, Python {platform.python_version()}")
    rows = [bench(trace, sc, kind, a.sched_period) for kind in a.piloting]
    hdr = ("piloting", "sched p50/max [ms]", "sched it", "pilot p50/max [ms]", "pilot it", "step p50/max [ms]",
           "failed", "wall [s]", "RTF", "A/C [MJ]")
    print(" | ".join(hdr))
    for r in rows:
        print(" | ".join([
            r["piloting"], f"{r['sched_p50_ms']:.1f} / {r['sched_max_ms']:.1f}", f"{r['sched_iters_p50']:.0f}",
            f"{r['pilot_p50_ms']:.1f} / {r['pilot_max_ms']:.1f}", f"{r['pilot_iters_p50']:.0f}",
            f"{r['step_p50_ms']:.1f} / {r['step_max_ms']:.1f}", str(r["failed"]), f"{r['wall_s']:.1f}",
            f"{r['rtf']:.4f}" + (" (<= 0.1 ok)" if r["rtf"] <= 0.1 else " (> 0.1 MISSED)"), f"{r['ac_energy_mj']:.3f}"]))
    return rows


if __name__ == "__main__":
    main()
