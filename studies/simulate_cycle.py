"""Study: a drive cycle through the baseline controllers and the plant (``hevptm simulate``)."""

from __future__ import annotations

import argparse
from pathlib import Path

from hevptm.formulations.cycles import load_trace
from hevptm.control.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.sim.simulate import simulate

from . import io, plots
from .options import (add_ambient_arguments, add_battery_argument, add_cycle_argument, add_set_point_argument,
                      add_soc0_argument, scenario_from_args)


def add_simulate_arguments(p: argparse.ArgumentParser) -> None:
    """Options of ``hevptm simulate`` (``--out`` is the command line's)."""
    add_cycle_argument(p)
    add_ambient_arguments(p)
    add_soc0_argument(p)
    add_set_point_argument(p)
    add_battery_argument(p)


def _baseline(trace, sc):
    return simulate(trace, ConstantSetpointAC.from_scenario(sc), RuleBasedSplit.from_scenario(sc), sc)


def run_simulate(args: argparse.Namespace) -> dict:
    """Simulate ``args.cycle`` and write ``summary.json``, ``timeseries.csv``, ``timings.json`` and the
    plots into ``args.out``; returns the summary."""
    sc = scenario_from_args(args)
    trace = load_trace(args.cycle, sc.plant.vehicle.speed_limit_mps)
    res = _baseline(trace, sc)
    summary = {"cycle": str(args.cycle), "controller": "constant", "method": "rule", **res.summary}
    timings = io.pop_timings(summary)
    if sc.plant.battery_model != "eq3":
        # the same run on Eq. (3), for the comparison of the two battery models
        ref = _baseline(trace, sc.updated(battery="eq3")).summary
        summary["eq3_energy_equiv_mj"] = ref["energy_equiv_mj"]
        summary["vs_eq3_pct"] = 100.0 * (res.summary["energy_equiv_mj"] / ref["energy_equiv_mj"] - 1.0)
    out = Path(args.out)
    plots.plot_each_panel(res.timeseries, out)
    plots.plot_timeseries({"baseline": res.timeseries}, out / "overview.png", title=f"{args.cycle}: baseline")
    io.write_result(out, summary, res.timeseries, timings=timings)
    return summary
