"""Power-split MILP: time to the 0.5 % gap against the 20-s target, and the replay in the terminal
SOC window, on UDDS and HWFET.

Run: ``python benchmarks/mip.py [--cycles udds hwfet] [--reference-time-limit 60] [--no-previous]``.

Per cycle, on the loads of the baseline run, in this process:

* **DP** at a 0.05 % SOC grid — the machine-speed reference (a fixed algorithm: the MILP's time is
  also printed as a multiple of it) and the optimum the MILP's bound and replay are compared with;
* **previous formulation** (``soc_cuts="plain"``, 24 cuts per map: Eq. (3)'s tangent cuts on each
  step's whole ``P_M/G`` range, the model before its cuts were put in perspective form), with a
  time limit — the reference of the formulation change — and the perspective cuts at those 24
  cuts, which separates the two changes (form and count);
* **MILP** as ``hevptm solvers`` and ``hevptm powersplit`` run it (perspective cuts on both maps,
  exact correction): time to the gap = model build + HiGHS, against the 20-s target; the
  correction's time beside it; outcome (the one gap definition), nodes, bound; the replay on the
  plant (equivalent energy, SOC end) with the MILP's own schedule's exact SOC end before the
  correction.

Wall times on a shared 2-core machine move with the load; the CPU time of the process is printed
beside them, and the ratios to the DP run in the same process are the comparable figure.
"""

from __future__ import annotations

import argparse
import os
import time

from hevptm.formulations.cycles import load_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.control.baseline import ConstantSetpointAC, ScheduleController
from hevptm.solvers.dp import solve_dp
from hevptm.solvers.mip import solve_mip
from hevptm.sim.replay import baseline_loads
from hevptm.sim.simulate import simulate

TARGET_S = 20.0
GAP = 0.005
SOC_TOL_PCT = 0.1


def _timed(fn, *a, **k):
    w0, c0 = time.perf_counter(), time.process_time()
    out = fn(*a, **k)
    return out, time.perf_counter() - w0, time.process_time() - c0


def bench_cycle(name: str, sc, reference_time_limit_s: float, previous: bool) -> dict:
    plant, soc0 = sc.plant, sc.initial.soc_pct
    trace = load_trace(name, plant.vehicle.speed_limit_mps)
    L = baseline_loads(trace, sc)
    print(f"\n{name.upper()} ({len(trace)} s), load average {os.getloadavg()[0]:.2f}")
    dp, t_dp, c_dp = _timed(solve_dp, L["p_trac_w"], L["p_ac_w"], plant, soc0, soc_step_pct=0.05)
    dp_rep = simulate(trace, ConstantSetpointAC.from_scenario(sc), dp.controller(), sc)
    e_dp = dp_rep.summary["energy_equiv_mj"]
    print(f"  DP 0.05 %          {t_dp:6.2f} s wall ({c_dp:6.2f} s CPU)   replay {e_dp:.4f} MJ, "
          f"SOC end {dp_rep.summary['soc_end_pct']:.3f} %")
    out = {"cycle": name, "dp_s": t_dp, "dp_mj": e_dp}
    if previous:
        for key, label, kw in (("previous", "previous MILP     ", dict(soc_cuts="plain")),
                               ("perspective24", "perspective, 24   ", {})):
            r0, t0, c0 = _timed(solve_mip, L["p_trac_w"], L["p_ac_w"], plant, soc0, rel_gap=GAP, correct=False,
                                time_limit_s=reference_time_limit_s, n_fuel_cuts=24, n_soc_cuts=24, **kw)
            t_gap0 = r0.build_time_s + r0.solve_time_s
            print(f"  {label}  {t_gap0:6.2f} s wall ({c0:6.2f} s CPU)   {r0.outcome()}; {r0.nodes} node(s), "
                  f"{r0.n_cons} constraints; bound {100 * (r0.bound_j / 1e6 / e_dp - 1):+.3f} % vs DP")
            out.update({f"{key}_s": t_gap0, f"{key}_outcome": r0.outcome(), f"{key}_gap_reached": r0.gap_reached})
    r, t_all, c_all = _timed(solve_mip, L["p_trac_w"], L["p_ac_w"], plant, soc0, rel_gap=GAP, time_limit_s=60.0)
    t_gap = r.build_time_s + r.solve_time_s
    rep = simulate(trace, ConstantSetpointAC.from_scenario(sc), ScheduleController.of(r), sc)
    soc_end = rep.summary["soc_end_pct"]
    inside = abs(soc_end - soc0) <= SOC_TOL_PCT
    c = r.info["correction"]
    verdict = "meets" if (t_gap < TARGET_S and r.gap_reached) else "MISSES"
    print(f"  MILP               {t_gap:6.2f} s wall to the gap (build {r.build_time_s:.2f} s + HiGHS "
          f"{r.solve_time_s:.2f} s; {c_all:.2f} s CPU incl. correction)  -> {verdict} the {TARGET_S:g}-s target "
          f"({t_gap / TARGET_S:.2f} of it); {t_gap / t_dp:.1f}x the DP's time")
    print(f"                     {r.outcome()}; {r.nodes} node(s), {r.info.get('lp_iterations')} LP iterations, "
          f"{r.n_vars} variables, {r.n_cons} constraints")
    print(f"                     bound {r.bound_j / 1e6:.4f} MJ = {100 * (r.bound_j / 1e6 / e_dp - 1):+.3f} % vs the DP's "
          f"replay; model objective {r.incumbent_j / 1e6:.4f} MJ")
    print(f"  exact correction   {r.correction_time_s:6.2f} s   SOC end of the MILP's own schedule "
          f"{c['soc_end_exact_before_pct']:.3f} % (model {r.soc_model_pct[-1]:.3f} %) -> {c['soc_end_exact_after_pct']:.3f} %")
    print(f"  replay             {rep.summary['energy_equiv_mj']:.4f} MJ ({100 * (rep.summary['energy_equiv_mj'] / e_dp - 1):+.3f} % "
          f"vs DP), SOC end {soc_end:.3f} %: {'inside' if inside else 'OUTSIDE'} the window {soc0:g} +- {SOC_TOL_PCT:g} %")
    if previous:
        print(f"  formulation change: previous / new time to the gap {out['previous_s'] / t_gap:.1f}x "
              f"(previous {'reached' if out['previous_gap_reached'] else 'did not reach'} the gap)")
    out.update(milp_s=t_gap, milp_total_s=t_all, outcome=r.outcome(), replay_mj=rep.summary["energy_equiv_mj"],
               soc_end_pct=soc_end, inside=inside, meets_target=t_gap < TARGET_S and r.gap_reached)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cycles", nargs="+", default=["udds", "hwfet"])
    ap.add_argument("--reference-time-limit", type=float, default=60.0,
                    help="time limit of the previous formulation's run [s] (default 60)")
    ap.add_argument("--no-previous", action="store_true", help="skip the previous formulation")
    a = ap.parse_args(argv)
    sc = load_scenario()
    print(f"power-split MILP, gap target {GAP:.1%}, time target {TARGET_S:g} s (Eq. (3) battery, baseline loads)")
    res = [bench_cycle(c, sc, a.reference_time_limit, not a.no_previous) for c in a.cycles]
    print("\nsummary")
    for r in res:
        print(f"  {r['cycle']:6s} MILP {r['milp_s']:6.2f} s to the gap ({'meets' if r['meets_target'] else 'MISSES'} "
              f"{TARGET_S:g} s; {r['milp_s'] / r['dp_s']:.1f}x DP), replay {r['replay_mj']:.4f} MJ vs DP "
              f"{r['dp_mj']:.4f} MJ, SOC end {r['soc_end_pct']:.3f} % ({'inside' if r['inside'] else 'OUTSIDE'})"
              + (f"; previous formulation {r['previous_outcome']}" if 'previous_outcome' in r else ""))


if __name__ == "__main__":
    main()
