"""DP throughput on UDDS: shift-structured kernel vs a straightforward vectorized NumPy DP.

Run: ``python benchmarks/dp.py [--n-soc 401] [--n-pmg 201] [--repeat 3] [--mip-horizon 600]``.

Both kernels run in this process on the same grid and the same control set (engine off + the
engine-on levels) and use the same boundary-line treatment; the reference evaluates the
Bellman values with ``np.interp`` on the full (states x controls) matrix (it is
``hevptm.solvers.dp._backward_step_reference``, kept in the package so that both are tested).
Throughput = state x control evaluations / backward-pass wall time.
"""

from __future__ import annotations

import argparse
import time

from hevptm.formulations.cycles import load_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.solvers.dp import solve_dp
from hevptm.sim.replay import baseline_loads
from hevptm.solvers.mip import solve_mip


def bench(L, sc, repeat, **kw):
    best = {}
    for kernel in ("fast", "reference"):
        t = []
        for _ in range(repeat):
            s = solve_dp(L["p_trac_w"], L["p_ac_w"], sc.plant, sc.initial.soc_pct, kernel=kernel, **kw)
            t.append(s.solve_time_s)
        best[kernel] = (min(t), s)
    (tf, sf), (tr, sr) = best["fast"], best["reference"]
    rel = abs(sf.objective_j - sr.objective_j) / abs(sr.objective_j)
    n = len(L["p_trac_w"])
    print(f"  grid {sf.soc_grid_pct.size} SOC x {sf.evaluations / n / sf.soc_grid_pct.size:.1f} controls/step "
          f"(engine off + on levels) x {n} steps = {sf.evaluations:.3e} evaluations")
    print(f"  fast      {tf:7.3f} s  {sf.evaluations / tf / 1e6:8.1f} M eval/s   J* = {sf.objective_j:.6f} J")
    print(f"  reference {tr:7.3f} s  {sr.evaluations / tr / 1e6:8.1f} M eval/s   J* = {sr.objective_j:.6f} J")
    print(f"  speed-up {tr / tf:.2f}x   relative cost difference {rel:.2e}")
    return tr / tf, rel


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--n-soc", type=int, default=401)
    ap.add_argument("--soc-range", type=float, nargs=2, default=(50.0, 70.0))
    ap.add_argument("--n-pmg", type=int, default=201)
    ap.add_argument("--n-sub", type=int, default=14)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--mip-horizon", type=int, default=600)
    ap.add_argument("--mip-time-limit", type=float, default=60.0)
    a = ap.parse_args(argv)
    sc = load_scenario()
    L = baseline_loads(load_trace("udds", sc.plant.vehicle.speed_limit_mps), sc)
    common = dict(n_soc=a.n_soc, soc_range_pct=tuple(a.soc_range))
    print(f"DP on UDDS, SOC grid {a.n_soc} points on [{a.soc_range[0]}, {a.soc_range[1]}] %")
    print(f"control grid 'pmg': {a.n_pmg} engine-on P_M/G levels + engine off")
    bench(L, sc, a.repeat, control_grid="pmg", n_pmg=a.n_pmg, **common)
    print(f"control grid 'lattice': n_sub = {a.n_sub} (SOC increments on a 1/{a.n_sub}-cell lattice) + ends + off")
    bench(L, sc, a.repeat, control_grid="lattice", n_sub=a.n_sub, **common)
    h = a.mip_horizon
    t0 = time.perf_counter()
    r = solve_mip(L["p_trac_w"][:h], L["p_ac_w"][:h], sc.plant, sc.initial.soc_pct, time_limit_s=a.mip_time_limit)
    print(f"MILP (perspective, HiGHS) on the first {h} s of UDDS: solve {r.solve_time_s:.2f} s (build {r.build_time_s:.2f} s), "
          f"{r.outcome()}, incumbent {r.incumbent_j / 1e6:.4f} MJ, bound {r.bound_j / 1e6:.4f} MJ; {r.n_vars} vars, "
          f"{r.n_cons} constraints; wall {time.perf_counter() - t0:.1f} s (benchmarks/mip.py times the full cycles)")


if __name__ == "__main__":
    main()
