"""Joint model: build and solve time on the main study's corridor vehicle and on a full UDDS,
against the sequential chain's total time in the same process.

Run: ``python benchmarks/joint.py [--battery eq3|physical|both] [--skip-corridor] [--duration N]
[--mg-loss convex|exact|both] [--skip-coordinated] [--start sequential|cycle|both]``.

For each case and battery the script times, in this process:

* the sequential chain — Stage I speed on the blocks, Stage II H-MPC in closed loop on its plan,
  Stage III DP and its plant replay (the reference run);
* the joint chain — model build and scaling, the IPOPT solve (warm-started from the sequential
  solution, as the study does; ``--start cycle`` from the cycle's own speed, the model's default start
  for the rest, as ``benchmarks/build.py`` solves it; ``both`` runs the two in turn), the DP repair and
  the plant replay;
* the fixed-mode refinement of the joint plan (:func:`hevptm.solvers.joint.refine_fixed_modes`:
  NLP rounds with the repair's engine modes fixed, each scored by DP and replay) and the
  coordinated chain from the sequential plan (:func:`hevptm.solvers.coordinated.coordinate`:
  Stage I and II at the DP's marginal value of SOC, the DP after each stage), each as a ratio to
  the sequential chain (``--skip-coordinated`` skips both);

(on the corridor, the time of one SUMO drive of a plan, which each side adds for its as-driven
score, is printed apart) and prints the joint solve time, the joint-to-sequential ratios, the replayed energies, and the process CPU time beside the
wall time (the machine is shared: wall times vary with its load, CPU times much less).  The target is
the full-UDDS joint solve (build + IPOPT) in under 60 s.  With the physical battery the joint model
sees the M/G loss's convex envelope by default (``--mg-loss``; ``both`` solves each form against the
same sequential reference); the repair and the replay use the exact loss either way.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np
import pandas as pd

from hevptm.formulations.params import ParameterError
from hevptm.formulations.scenario import load_scenario
from hevptm.sim.replay import repair_and_replay
from hevptm.solvers.coordinated import coordinate
from hevptm.solvers.joint import refine_fixed_modes, solve_joint, solve_stage1
from hevptm.studies.joint import corridor_case, cycle_case, drive, scenario_for, stage2_ac
from hevptm.studies.options import batteries_of


class Clock:
    def __init__(self):
        self.wall, self.cpu = time.perf_counter(), time.process_time()

    def lap(self):
        w, c = time.perf_counter(), time.process_time()
        out = (w - self.wall, c - self.cpu)
        self.wall, self.cpu = w, c
        return out


def bench_case(case, battery_choice: str, mg_forms=("convex",), refine: bool = True, starts=("sequential",)):
    base = load_scenario()
    clk = Clock()
    s1 = solve_stage1(case.task, base.plant)
    tr = pd.DataFrame({"t_s": np.arange(len(s1.policy["v_mps"]), dtype=float), "v_mps": s1.policy["v_mps"]})
    st1 = clk.lap()
    ac_ts, _ = stage2_ac(tr, base)   # Stage II plans on Stage I's plan, as the study does
    st2 = clk.lap()
    drv = drive(s1.policy["v_mps"], case)
    st_drive = clk.lap()
    cmds = (ac_ts["w_bl_kgps"].to_numpy(), ac_ts["t_evap_sp_c"].to_numpy())
    print(f"{case.name}: {case.task.duration_s} s, {case.task.distance_m:.0f} m, {len(case.task.arrivals)} windows; "
          f"load {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"  shared: Stage I {st1[0]:6.1f} s (cpu {st1[1]:5.1f}), Stage II H-MPC {st2[0]:6.1f} s (cpu {st2[1]:5.1f})")
    if drv.drive is not None:
        print(f"  driving a plan through SUMO (each side, after planning; not in the chains below): {st_drive[0]:.1f} s")
    for b in batteries_of(battery_choice):
        scn = base.updated(battery=b)
        plant = scn.plant
        clk.lap()
        seq, _ = repair_and_replay(tr["v_mps"].to_numpy(), *cmds, scn)
        st3 = clk.lap()
        seq_wall, seq_cpu = st1[0] + st2[0] + st3[0], st1[1] + st2[1] + st3[1]
        ts = seq.timeseries
        _, _, k_cool = scenario_for(case, scn, 0.1, None)
        sc, _, _ = scenario_for(case, scn, 0.1, float(ts["t_cab_c"].to_numpy()[k_cool:].mean()), ts["p_ac_w"].to_numpy())
        warm = {"v_mps": tr["v_mps"].to_numpy(), "w_bl_kgps": cmds[0], "t_evap_sp_c": cmds[1],
                "p_eng_w": ts["p_eng_w"].to_numpy(), "soc_pct": np.append(ts["soc_pct"].to_numpy(), seq.summary["soc_end_pct"])}
        # the joint solve's starting points: the sequential solution (the study's), and/or the case's own
        # speed with the model's default start for the rest (``--start``)
        for form, start in ((f, st) for f in (mg_forms if b != "eq3" else ("convex",)) for st in starts):
            clk.lap()
            jo = solve_joint(sc, plant, warm=warm if start == "sequential" else {"v_mps": case.reference["v_mps"].to_numpy()},
                             mg_loss=form)
            jsolve = clk.lap()
            jres, _ = repair_and_replay(jo.policy["v_mps"], jo.policy["w_bl_kgps"], jo.policy["t_evap_sp_c"], scn)
            jrep = clk.lap()
            j_wall, j_cpu = jsolve[0] + jrep[0], jsolve[1] + jrep[1]
            tag = (f"[{b}" if b == "eq3" else f"[{b}, M/G loss {form}") + ("" if starts == ("sequential",) else
                                                                         f", start {start}") + "]"
            if form == mg_forms[0] and start == starts[0]:
                print(f"  [{b}] sequential chain {seq_wall:6.1f} s (cpu {seq_cpu:5.1f}; DP + replay {st3[0]:.1f} s) -> "
                      f"{seq.summary['energy_equiv_mj']:.4f} MJ")
            js = jres.summary
            print(f"  {tag} joint: build + scaling {jo.build_s:5.1f} s, IPOPT {jo.solve_s:6.1f} s "
                  f"(bridge set-up {jo.info['setup_s']:.1f} s, Ipopt {jo.info['ipopt_s']:.1f} s, {jo.iterations} iterations, "
                  f"{jo.n_vars} vars, {jo.n_cons} cons); repair + replay {jrep[0]:.1f} s -> {js['energy_equiv_mj']:.4f} MJ "
                  f"(gap {100 * (seq.summary['energy_equiv_mj'] - js['energy_equiv_mj']) / seq.summary['energy_equiv_mj']:+.2f} %, "
                  f"SOC {js['soc_start_pct']:.2f} -> {js['soc_end_pct']:.2f} %, feasible {js['feasible']})")
            print(f"  {tag} joint solve (build + IPOPT) {jo.build_s + jo.solve_s:6.1f} s wall, {jsolve[1]:6.1f} s cpu; "
                  f"joint chain / sequential chain = {j_wall / seq_wall:.2f} (wall), {j_cpu / seq_cpu:.2f} (cpu)")
            if not refine or start != "sequential":
                continue

            def score(p, scn=scn):
                r_, sol_ = repair_and_replay(p["v_mps"], p["w_bl_kgps"], p["t_evap_sp_c"], scn)
                return r_, r_.summary["energy_equiv_mj"], bool(r_.summary["feasible"]), sol_.marginal_soc_value_j_per_pct()

            clk.lap()
            ref = refine_fixed_modes(sc, plant, jo.policy, jres, lambda p: score(p)[:3])
            rw, rc = clk.lap()
            print(f"  {tag} refinement of the joint plan: {ref.rounds} round(s), {rw:6.1f} s wall ({rc:5.1f} cpu; NLP "
                  f"{ref.solve_s:.1f} s) -> {ref.energy_mj:.4f} MJ; refinement / sequential chain = {rw / seq_wall:.2f} "
                  f"(wall), {rc / seq_cpu:.2f} (cpu)")
        if refine:
            clk.lap()
            seq_sol_value = score({"v_mps": tr["v_mps"].to_numpy(), "w_bl_kgps": cmds[0], "t_evap_sp_c": cmds[1]})[3]
            clk.lap()
            co = coordinate(sc, plant, {"v_mps": tr["v_mps"].to_numpy(), "w_bl_kgps": cmds[0], "t_evap_sp_c": cmds[1]},
                            seq, seq_sol_value, score)
            cw, cc = clk.lap()
            print(f"  [{b}] coordinated chain: {co.n_rounds} round(s) ({co.stop}), {cw:6.1f} s wall ({cc:5.1f} cpu; NLP "
                  f"{co.solve_s:.1f} s) -> {co.energy_mj:.4f} MJ; coordinated / sequential chain = {cw / seq_wall:.2f} "
                  f"(wall), {cc / seq_cpu:.2f} (cpu)")

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--battery", choices=("eq3", "physical", "both"), default="both")
    ap.add_argument("--skip-corridor", action="store_true", help="skip the corridor vehicle (its SUMO runs)")
    ap.add_argument("--duration", type=int, default=0, help="UDDS window length [s] (0 = the full cycle)")
    ap.add_argument("--skip-coordinated", action="store_true",
                    help="skip the refinement and the coordinated chain")
    ap.add_argument("--mg-loss", choices=("convex", "exact", "both"), default="convex",
                    help="physical battery: the M/G loss the joint model sees (the replay is exact)")
    ap.add_argument("--start", choices=("sequential", "cycle", "both"), default="sequential",
                    help="the joint solve's start: the sequential solution (as the study), the cycle's own "
                         "speed (UDDS only), or both in turn")
    a = ap.parse_args(argv)
    forms = ("convex", "exact") if a.mg_loss == "both" else (a.mg_loss,)
    starts = ("sequential", "cycle") if a.start == "both" else (a.start,)
    if "cycle" in starts and not a.skip_corridor:
        ap.exit(2, "benchmarks/joint.py: error: --start cycle needs --skip-corridor (the corridor vehicle has no "
                   "speed of its own to start from)\n")
    try:
        cycle_case("udds", 0, a.duration, load_scenario().plant)   # a bad --duration ends here, with one line
    except ParameterError as exc:
        ap.exit(2, f"benchmarks/joint.py: error: --duration {a.duration}: {exc}\n")
    if not a.skip_corridor:
        bench_case(corridor_case(), a.battery, forms, not a.skip_coordinated)
    bench_case(cycle_case("udds", 0, a.duration, load_scenario().plant), a.battery, forms, not a.skip_coordinated,
               starts)


if __name__ == "__main__":
    main()
