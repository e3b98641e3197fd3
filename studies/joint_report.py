"""The outputs of ``hevptm joint`` (:mod:`hevptm.studies.joint`): ``comparison.md``, the figures and
the run's files, written only when every case has finished."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from . import io, plots

__all__ = ["comparison_markdown", "plot_comparison", "plot_drive", "write_run"]


def _departure_lines(deps: dict) -> list:
    """Plan against as-driven: one row per driven plan, then the arrival delays at the stop bars."""
    lines = ["| plan | RMS speed difference [m/s] | largest [m/s] | SUMO override [s] | capped behind a leader [s] | "
             "largest lag [m] | duration planned / driven [s] | red crossings |", "|---|---|---|---|---|---|---|---|"]
    for name, d in deps.items():
        lines.append(f"| {name} | {d['rms_speed_diff_mps']:.2f} | {d['max_abs_speed_diff_mps']:.2f} | {d['override_s']:.1f} | "
                     f"{d['capped_s']:.1f} | {d['lag_max_m']:.1f} | {d['duration_planned_s']:.0f} / "
                     f"{d['duration_driven_s']:.1f} | {d['red_crossings']} |")
    bars = [b["tls_id"] for b in next(iter(deps.values()))["stop_bars"]]
    if bars:
        lines += ["", "Arrival at each stop bar, as driven minus as planned [s]:", "",
                  "| plan | " + " | ".join(bars) + " |", "|---|" + "---|" * len(bars)]
        for name, d in deps.items():
            lines.append(f"| {name} | " + " | ".join(f"{b['delay_s']:+.1f}" for b in d["stop_bars"]) + " |")
    return lines


def comparison_markdown(summary: dict) -> str:
    lines = [f"# Joint vs sequential: {summary['case']}", "",
             f"Task: {summary['task']['duration_s']} s, {summary['task']['distance_m']:.1f} m, "
             f"{len(summary['task']['windows'])} green windows; SOC start {summary['soc_start_pct']:g} %, terminal "
             f"within {summary['soc_tol_pct']:g} %; comfort band T_LL {summary['comfort']['t_ll_c']:g} °C, T_UL "
             f"{summary['comfort']['t_ul_c']:g} °C (cool-down ramp {summary['comfort']['cooldown_rate_c_per_s']:g} K/s).",
             "", f"Scoring: {summary['driven']}.", ""]
    for bname, r in summary["batteries"].items():
        driven = bool(r["departure"]["sequential"])
        lines += [f"## Battery: {bname}", "",
                  "| case | energy, fixed factor [MJ] | energy, trip's SOC value [MJ] | fuel [g] | SOC start [%] | "
                  "SOC end [%] | A/C [MJ] | mean cabin [°C] | feasible | rank (fixed / marginal) |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        ranks = {x["case"]: x for x in r["ranking"]}
        for name in ("sequential", "joint"):
            f = r[name]
            rk = ranks[name]
            flip = " **flip**" if rk["rank_flip"] else ""
            lines.append(f"| {name}{', as driven' if driven else ''} | {f['energy_equiv_mj']:.4f} | "
                         f"{f['energy_marginal_mj']:.4f} | {f['fuel_g']:.1f} | "
                         f"{f['soc_start_pct']:.2f} | {f['soc_end_pct']:.2f} | {f['ac_energy_mj']:.4f} | "
                         f"{f['mean_cabin_c']:.2f} | {f['feasible'] and f['terminal_soc_ok']} | "
                         f"{rk['rank_fixed']:.0f} / {rk['rank_marginal']:.0f}{flip} |")
        if driven:
            for name in ("sequential", "joint"):
                f = r["planned"][name]
                lines.append(f"| {name}, as planned | {f['energy_equiv_mj']:.4f} | {f['energy_marginal_mj']:.4f} | "
                             f"{f['fuel_g']:.1f} | {f['soc_start_pct']:.2f} | {f['soc_end_pct']:.2f} | "
                             f"{f['ac_energy_mj']:.4f} | {f['mean_cabin_c']:.2f} | "
                             f"{f['feasible'] and f['terminal_soc_ok']} | not ranked |")
        if r.get("stage1_controller_energy_mj") is not None:
            lines += ["", f"For reference, the sequential chain on the eco controller's own as-driven SUMO trace (it "
                      f"re-plans in the traffic; the main study's scoring): {r['stage1_controller_energy_mj']:.4f} MJ."]
        lines += ["", f"Gap (sequential − joint) / sequential{', as driven' if driven else ''}: "
                  f"**{r['sequential_gap_pct']:.2f} %** (fixed factor), "
                  f"{r['sequential_gap_marginal_pct']:.2f} % (trip's SOC value)"
                  + (f"; as planned {r['planned']['sequential_gap_pct']:.2f} %" if driven else "")
                  + f". Relaxation objective {r['joint_relaxed_objective_mj']:.4f} MJ (not a bound: "
                  f"{summary['relaxation']}); M/G loss in the joint model: {r['joint_mg_loss']}."]
        if driven:
            lines += ["", "How far the as-driven traces depart from the plans (the last row: the eco controller's own "
                      "as-driven trace driven again as a plan, the follower's own error):", ""]
            lines += _departure_lines({**r["departure"],
                                       "eco controller's trace": summary["drive"]["follower_check"]})
        co = r.get("coordinated")
        if co:
            rec = "n/a (no gap)" if co["gap_recovered_pct"] is None else f"{co['gap_recovered_pct']:.1f} %"
            lines += ["", f"Coordinated chain ({co['note']}): **{co['energy_mj']:.4f} MJ**, share of the joint gap "
                      f"recovered {rec}; {co['rounds']} round(s), {co['stop']}; marginal value of SOC [J/%] "
                      + " → ".join(f"{x:.0f}" for x in co["value_path_j_per_pct"] if x is not None)
                      + f"; NLP time {co['nlp_s']:.1f} s against the joint model's {co['joint_nlp_s']:.1f} s "
                      f"(coupled solves and refinement), wall {co['wall_s']:.1f} s with its DP repairs."]
        rf = r["refinement"]
        path = " → ".join(f"{e:.4f}" for e in rf["energy_path_mj"])
        lines += ["", f"Returned joint plan: the **{r['joint_plan']}** plan ({r['joint_plan_note']}). Coupled NLP "
                  f"{r['coupled_energy_mj']:.4f} MJ"
                  + ("" if r["decomposition_best_energy_mj"] is None else
                     f", best decomposition ({r['decomposition_best']} frozen) {r['decomposition_best_energy_mj']:.4f} MJ")
                  + f". Fixed-mode refinement from the {rf['start']} plan, planned replays [MJ]: {path} "
                  f"({rf['rounds']} round(s), {rf['solve_s']:.1f} s; last round: {rf['steps'][-1]['status']})"
                  + ("" if rf["final_mismatch_mj"] is None else
                     f"; replay − NLP objective of the last accepted round {rf['final_mismatch_mj']:+.4f} MJ")
                  + f"; coupled relaxation's replay − objective {r['joint_relaxation_mismatch_mj']:+.4f} MJ."]
        if r["decomposition"]:
            if driven:
                lines += ["", "| coupling frozen | energy as driven [MJ] | gap kept [%] | gap lost [points] | "
                          "as planned: energy [MJ] | gap kept [%] | gap lost [points] |", "|---|---|---|---|---|---|---|"]
                for cpl, d in r["decomposition"].items():
                    lines.append(f"| {cpl} | {d['energy_mj']:.4f} | {d['gap_pct']:.2f} | {d['gap_lost_pct_points']:.2f} | "
                                 f"{d['planned_energy_mj']:.4f} | {d['planned_gap_pct']:.2f} | "
                                 f"{d['planned_gap_lost_pct_points']:.2f} |")
            else:
                lines += ["", "| coupling frozen | energy [MJ] | gap kept [%] | gap lost [points] |", "|---|---|---|---|"]
                for cpl, d in r["decomposition"].items():
                    lines.append(f"| {cpl} | {d['energy_mj']:.4f} | {d['gap_pct']:.2f} | {d['gap_lost_pct_points']:.2f} |")
            lines += ["", "A coupling's share is the gap lost when it alone is frozen; the shares need not add up "
                      "to the whole gap (the couplings interact). With *all* frozen, the joint model still re-optimizes "
                      "each stage with the plant's energy as its objective (instead of Stage I's traction proxy and "
                      "Stage II's set-point terms): the gap kept there is not a coupling effect."]
        lines.append("")
    if summary.get("agree_in_sign") is not None:
        lines.append(f"Joint advantage on Eq. (3) (restricted to its A/C domain) and on the physical battery agree in "
                     f"sign: {summary['agree_in_sign']}"
                     + (f" (as planned: {summary['agree_in_sign_planned']})." if summary.get("drive") else "."))
    return "\n".join(lines) + "\n"


def plot_comparison(runs: dict, battery: str, path: Path, title: str) -> Path:
    sel = {name: res.timeseries for (b, name), res in runs.items() if b == battery and name in ("sequential", "joint")}
    return plots.plot_timeseries(sel, path, title=title,
                                 panels=[("v_mps", "speed [m/s]"), ("p_ac_w", "A/C power [kW]"), ("soc_pct", "SOC [%]"),
                                         ("p_eng_w", "engine power [kW]"), ("t_cab_c", "cabin air [°C]")])


def plot_drive(driven: dict, labels: tuple, path: Path, title: str) -> Path:
    """Plan against as-driven speed and the position lag behind the plan, for each of ``labels``."""
    sel = {}
    for lab in labels:
        d = driven[lab]
        sel[f"{lab}: plan"] = pd.DataFrame({"t_s": np.arange(d.plan_v_mps.size, dtype=float), "v_mps": d.plan_v_mps})
        log = d.drive.log
        sel[f"{lab}: as driven"] = pd.DataFrame({"t_s": log["t_plan_s"], "v_mps": d.drive.trajectory["v_mps"].to_numpy()[
            :len(log)], "lag_m": log["lag_m"]})
    return plots.plot_timeseries(sel, path, title=title,
                                 panels=[("v_mps", "speed [m/s]"), ("lag_m", "lag behind the plan [m]")])


def write_run(out: Path, summary: dict, runs: dict, plans: dict, case, driven: dict, no_plot: bool) -> None:
    """Write every file only now, when all cases have finished."""
    for (bname, name), res in runs.items():
        d = out / "cases" / bname / name.replace(", ", "_").replace(" ", "_")
        io.write_result(d, res.summary, res.timeseries)
    io.write_csv(out / "plan.csv", pd.DataFrame(plans))
    io.write_csv(out / "reference_trace.csv", case.reference)
    for label, d in driven.items():
        if d.drive is not None:
            io.write_csv(out / "driven" / f"{label}_trace.csv", d.trace)
            io.write_csv(out / "driven" / f"{label}_trajectory.csv", d.drive.trajectory)
            io.write_csv(out / "driven" / f"{label}_follow.csv", d.drive.log)
    io.atomic_write_text(out / "comparison.md", comparison_markdown(summary))
    if not no_plot:
        for bname in summary["batteries"]:
            plot_comparison(runs, bname, out / f"joint_{bname}.png", f"{case.name}: sequential vs joint ({bname} battery)")
            if driven["sequential"].drive is not None:
                plot_drive(driven, ("sequential", f"joint_{bname}"), out / f"drive_{bname}.png",
                           f"{case.name}: plans driven through SUMO ({bname} battery)")
    io.write_json(out / "summary.json", summary)
