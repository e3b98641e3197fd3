"""Fleet studies: the null test of the isolated design, the engine (serial, LocalCluster, lazy, units),
sweeps (spec, tidy table, summary, resume, pruning), the bootstrap interval, progress, and the
sequential study's saved units under changed arguments."""

from __future__ import annotations

import argparse
import json
import math
import operator
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.sim.replay import baseline_loads
from hevptm.solvers.mip import solve_mip
from hevptm.studies import cli, corridor as cs, engine, io, joint as js, progress, rundir, sequential, sweep
from hevptm.studies.cli import main
from hevptm.studies.uncertainty import bootstrap_mean_ci

SMALL = dict(vehicles=2, seed=4, batch_size=2, spacing=100.0, jitter=30.0, warmup=150.0)


def _tree(root: Path) -> dict[str, bytes]:
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file() and p.name != io.TIMINGS_FILE and p.relative_to(root).as_posix() != ".hevptm/lock"}


# --------------------------------------------------------------------------------------------
# the null test: the "eco" controller is SUMO's own driver


def test_null_controller_saves_exactly_nothing_for_every_vehicle(tmp_path):
    out = tmp_path / "null"
    s = cs.run_corridor(dict(SMALL, controller="sumo", no_plot=True, quiet=True), out)
    veh = pd.read_csv(out / "vehicles.csv")
    assert len(veh) == 2 and s["runs_simulated"] == 3
    assert (veh["saving_pct"] == 0.0).all() and (veh["fuel_saving_pct"] == 0.0).all()
    assert (veh["baseline_energy_mj"] == veh["eco_energy_mj"]).all()
    assert s["mean_saving_pct"] == 0.0 and s["max_abs_saving_pct"] == 0.0
    for vid in veh["vehicle_id"]:
        # the eco run is the baseline run: the same trace, byte for byte
        assert (out / "traces" / f"{vid}_eco.csv").read_bytes() == (out / "traces" / f"{vid}_baseline.csv").read_bytes()
    assert f"{s['mean_saving_pct']:.3f}" == "0.000"


# --------------------------------------------------------------------------------------------
# the engine


def _square(x):
    return x * x


def _fail(x):
    raise ZeroDivisionError(f"no {x}")


def test_serial_engine_runs_in_order_with_priorities_dependencies_and_errors():
    with engine.open_engine(workers=1) as eng:
        assert eng.description == "serial (this process)" and eng.n_workers == 1
        a = eng.submit(_square, 3, key="a", meta={"kind": "sq"})
        assert eng.submit(_square, 3, key="a") is a  # a pending key is the same task
        b = eng.submit(operator.add, a, 1, key="b")
        c = eng.submit(_fail, 1, key="c")
        d = eng.submit(_square, 2, key="d", priority=5)
        seen = []
        for t in eng.as_completed():
            seen.append(t.key)
            if t.key == "a":
                eng.submit(_square, t.result(), key="late")
        assert seen == ["d", "a", "b", "c", "late"]
        assert b.result() == 10 and d.result() == 4
        with pytest.raises(ZeroDivisionError, match="no 1"):
            c.result()
        costs = eng.costs()
        assert list(costs["key"]) == seen and costs.loc[costs["key"] == "c", "ok"].item() is False
        assert (costs.loc[costs["ok"], "wall_s"] >= 0).all()


def test_lazy_engine_starts_nothing_without_tasks():
    with engine.open_engine(workers=2, lazy=True) as eng:
        assert not eng.started and list(eng.as_completed()) == []
        assert eng.description.startswith("not started")
    with pytest.raises(engine.EngineError, match="--workers: expected an integer in the allowed range"):
        with engine.open_engine(workers=0):
            pass


def test_local_cluster_runs_tasks_in_worker_processes():
    with engine.open_engine(workers=2) as eng:
        assert eng.n_workers == 2 and eng.description == "LocalCluster, 2 worker processes"
        shared = eng.share({"k": 7})
        tasks = [eng.submit(_square, i, key=f"sq-{i}") for i in range(4)]
        dep = eng.submit(operator.add, tasks[3], 1, key="dep")
        bad = eng.submit(_fail, 2, key="bad")
        got = eng.submit(operator.getitem, shared, "k", key="shared")
        done = {t.key: t for t in eng.as_completed()}
        assert [done[f"sq-{i}"].result() for i in range(4)] == [0, 1, 4, 9]
        assert done["dep"].result() == 10 and done["shared"].result() == 7
        with pytest.raises(ZeroDivisionError, match="no 2"):
            bad.result()
        assert os.getpid() not in set(eng.costs()["pid"].dropna())


def test_run_units_reuses_by_key_and_feeds_dependencies_the_saved_results(tmp_path):
    out = tmp_path / "u"
    saved = {}

    def save(name, res):
        return [io.write_json(out / f"{name}.json", res)]

    def load(name):
        p = out / f"{name}.json"
        return io.read_json(p) if p.exists() else None

    def units(rd, x):
        return [engine.Unit("a", rd.unit_key("a", x), _square, (x,)),
                engine.Unit("b", rd.unit_key("b", x), operator.add, needs=("a",),
                            prepare=lambda done: ((done["a"], 1), {}))]

    with rundir.open_run(out, "sweep") as rd, engine.Engine() as eng:
        saved.update(engine.run_units(rd, eng, units(rd, 3), save, load, quiet=True))
        assert saved == {"a": 9, "b": 10} and len(eng.costs()) == 2
    with rundir.open_run(out, "sweep") as rd, engine.Engine() as eng:
        assert engine.run_units(rd, eng, units(rd, 3), save, load, quiet=True) == saved
        assert len(eng.costs()) == 0  # everything reused
        assert engine.run_units(rd, eng, units(rd, 4), save, load, quiet=True) == {"a": 16, "b": 17}


# --------------------------------------------------------------------------------------------
# sweeps


def _spec(tmp_path: Path, grid: str, fixed: str = "") -> Path:
    p = tmp_path / f"spec{abs(hash(grid + fixed)) % 10_000}.yaml"
    p.write_text("study: corridor\ndescription: test sweep\nfixed:\n  n_vehicles: 1\n  seed: 4\n  warmup_s: 150.0\n"
                 + fixed + "grid:\n" + grid)
    return p


def test_sweep_on_a_local_cluster_table_summary_figures_resume_and_pruning(tmp_path, capsys, monkeypatch):
    spec = _spec(tmp_path, "  comm_range_m: [200, 500]\n")
    out = tmp_path / "sw"
    assert main(["sweep", "--spec", str(spec), "--out", str(out), "--workers", "2", "--quiet"]) == 0
    res = pd.read_parquet(out / "results.parquet")
    assert list(res["scenario"]) == ["comm_range_m=200", "comm_range_m=500"]
    assert list(res.columns[:2]) == ["scenario", "comm_range_m"] and "saving_pct" in res and "seed" in res
    assert len(pd.read_csv(out / "results.csv")) == 2
    summ = pd.read_csv(out / "summary.csv")
    assert list(summ["vehicles"]) == [1, 1] and list(summ["seeds"]) == [1, 1]
    assert np.allclose(summ["mean_saving_pct"], res["saving_pct"], atol=1e-4)
    assert (out / "fig_saving_vs_comm_range_m.png").stat().st_size > 5000
    t = json.loads((out / "timings.json").read_text())
    assert t["sumo_runs"] == {"baseline": 1, "eco": 2}  # the baseline run does not depend on the range: once
    assert t["engine"] == "LocalCluster, 2 worker processes"
    before = _tree(out)
    # a re-run computes nothing (and starts no cluster); the files are the same bytes
    assert main(["sweep", "--spec", str(spec), "--out", str(out), "--quiet"]) == 0
    assert _tree(out) == before and json.loads((out / "timings.json").read_text())["sumo_runs"] == \
        {"baseline": 0, "eco": 0}
    # a narrower spec reuses what it keeps and removes the rest
    spec2 = _spec(tmp_path, "  comm_range_m: [500]\n")
    assert main(["sweep", "--spec", str(spec2), "--out", str(out), "--workers", "1", "--quiet"]) == 0
    assert not (out / "scenarios" / "comm_range_m=200").exists()
    assert list(pd.read_parquet(out / "results.parquet")["scenario"]) == ["comm_range_m=500"]
    units = json.loads((out / ".hevptm" / "units.json").read_text())
    assert list(units) == ["scenarios/comm_range_m=500/seed=4/vehicles/veh_000"]
    assert json.loads((out / "timings.json").read_text())["vehicles_reused"] == 1
    kept = _tree(out)
    # a changed data file invalidates the saved vehicle: it is simulated again (to the same numbers,
    # since only a comment changed)
    data = tmp_path / "data"
    shutil.copytree(rundir.data_dir(), data)
    monkeypatch.setattr(rundir, "data_dir", lambda: data)
    (data / "corridor" / "study.yaml").write_text((data / "corridor" / "study.yaml").read_text() + "\n# edited\n")
    assert main(["sweep", "--spec", str(spec2), "--out", str(out), "--workers", "1", "--quiet"]) == 0
    t = json.loads((out / "timings.json").read_text())
    assert t["vehicles_reused"] == 0 and t["sumo_runs"] == {"baseline": 1, "eco": 1}
    assert _tree(out).keys() == kept.keys()
    assert (out / "results.csv").read_bytes() == kept["results.csv"]


HOLD = """
import sys
from hevptm.studies import rundir
with rundir.open_run(sys.argv[1], sys.argv[2]):
    print("held", flush=True)
    sys.stdin.read()
"""


@pytest.mark.parametrize("command", ["sweep", "corridor"])
def test_a_second_run_into_a_directory_in_use_is_refused(tmp_path, capsys, command):
    spec = _spec(tmp_path, "  comm_range_m: [200]\n")
    out = tmp_path / "busy"
    holder = subprocess.Popen([sys.executable, "-c", HOLD, str(out), command], stdin=subprocess.PIPE,
                              stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        argv = (["sweep", "--spec", str(spec)] if command == "sweep" else ["corridor", "--vehicles", "1"])
        assert main([*argv, "--out", str(out), "--workers", "1", "--quiet"]) == 2
        err = capsys.readouterr().err.strip().splitlines()[-1]
        assert f"is in use by another run (pid {holder.pid}, hevptm {command})" in err, err
        assert sorted(p.name for p in out.iterdir()) == [".hevptm"]  # nothing was written
    finally:
        holder.kill()
        holder.wait()


@pytest.mark.parametrize("grid, fixed, message", [
    ("  comm_range: [200]\n", "", "grid: unknown setting(s) ['comm_range']"),
    ("  comm_range_m: []\n", "", "grid.comm_range_m must be a non-empty list"),
    ("  comm_range_m: [200, 200]\n", "", "grid.comm_range_m repeats a value"),
    ("  demand_scale: [1.0]\n", "  comm_range_m: 10\n", "comm_range_m = 10 m is outside the allowed range"),
    ("  n_vehicles: [2]\n", "", "['n_vehicles'] in both 'fixed' and 'grid'"),
    ("  ecodrive.cruise_speed_frac: [2.0]\n", "", "cruise_speed_frac"),
])
def test_bad_sweep_specs_are_refused_before_anything_runs(tmp_path, capsys, grid, fixed, message):
    spec = _spec(tmp_path, grid, fixed)
    out = tmp_path / "o"
    assert main(["sweep", "--spec", str(spec), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert err.startswith("hevptm sweep: error: --spec") and message in err, err
    assert not out.exists()


def test_shipped_example_spec_is_valid():
    spec = sweep.load_spec(rundir.data_dir() / sweep.SPEC_EXAMPLE)
    assert spec.grid == {"comm_range_m": [200, 400, 600, 800], "seed": [0, 1, 2]} and spec.params == ["comm_range_m"]
    scens = sweep.scenarios(spec)
    assert [sc.name for sc in scens] == [f"comm_range_m={r}" for r in (200, 400, 600, 800)]
    assert all(len(sc.studies) == 3 and sc.studies[0].cfg.n_vehicles == 10 for sc in scens)


# --------------------------------------------------------------------------------------------
# the bootstrap interval


def test_bootstrap_interval_one_seed_and_two_stage():
    rng = np.random.default_rng(1)
    x = rng.normal(10.0, 4.0, 40)
    m, lo, hi = bootstrap_mean_ci(x)
    assert m == pytest.approx(x.mean()) and lo < m < hi
    se = x.std(ddof=1) / math.sqrt(len(x))
    assert hi - lo == pytest.approx(2 * 1.96 * se, rel=0.15)  # close to the normal interval
    assert bootstrap_mean_ci(x) == (m, lo, hi)  # reproducible
    # seeds whose traffic differs widen the interval over the one that ignores them
    g = np.repeat([0, 1, 2], 20)
    y = np.r_[rng.normal(5, 1, 20), rng.normal(10, 1, 20), rng.normal(15, 1, 20)]
    _, lo1, hi1 = bootstrap_mean_ci(y)
    _, lo3, hi3 = bootstrap_mean_ci(y, g)
    assert hi3 - lo3 > 3 * (hi1 - lo1)
    assert math.isnan(bootstrap_mean_ci([3.0])[1]) and bootstrap_mean_ci([3.0])[0] == 3.0
    with pytest.raises(ValueError, match="level"):
        bootstrap_mean_ci(x, level=1.5)


# --------------------------------------------------------------------------------------------
# progress


def test_progress_is_off_when_not_a_terminal_or_quiet(capsys):
    assert not progress.enabled(quiet=False)  # pytest's stderr is not a terminal
    assert not progress.enabled(quiet=True, stream=sys.__stderr__)
    with progress.bar(total=3, desc="x") as pb:
        assert pb.disable
        pb.update()
    progress.say("a line")
    progress.say("not this", quiet=True)
    out = capsys.readouterr()
    assert out.out == "a line\n" and "x" not in out.err


def test_steps_bar_advances_per_phase_prints_lines_and_is_silent_when_quiet(capsys):
    with progress.Steps(5, "x", prefix="  s: ") as steps:
        steps("one")
        steps("two")
        assert steps.done == 1 and steps.pb.total == 5 and steps.pb.disable  # not a terminal here
    assert steps.done == 2 and steps.pb.total == 2  # completed on exit: the estimate was long
    assert capsys.readouterr().out == "  s: one\n  s: two\n"
    with progress.Steps(2, "x", quiet=True) as steps:
        steps("hidden")
    assert capsys.readouterr().out == ""
    with pytest.raises(ZeroDivisionError):
        with progress.Steps(3, "x", quiet=True) as steps:
            steps("a")
            1 / 0
    assert steps.pb.total == 3  # a failed run leaves the estimate


def test_joint_takes_quiet_and_estimates_its_phases():
    a = vars(js.add_joint_arguments(argparse.ArgumentParser()).parse_args(["--quiet"]))
    assert a["quiet"] is True
    assert js._estimated_steps(dict(a, battery="both", no_decomposition=False), corridor=False) == 2 + 2 * (9 + 1)
    assert js._estimated_steps(dict(a, battery="eq3", no_decomposition=True), corridor=True) == 2 + 4 + (4 + 1) + (2 + 1)
    # without the coordinated chain: one solve per battery fewer, and on the corridor one drive fewer
    assert js._estimated_steps(dict(a, battery="eq3", no_decomposition=True, no_coordinated=True), corridor=True) == 2 + 4 + 4 + 2


def test_milp_reports_progress_and_gives_the_same_answer():
    sc = load_scenario()
    loads = baseline_loads(stop_and_go_trace(n_stops=2), sc)
    split = (loads["p_trac_w"], loads["p_ac_w"], sc.plant, sc.initial.soc_pct)
    events = []
    r0 = solve_mip(*split, time_limit_s=30)
    r = solve_mip(*split, time_limit_s=30, progress=lambda **e: events.append(e))
    assert r.incumbent_j == r0.incumbent_j and r.gap == r0.gap
    assert events[-1]["done"] and events[-1]["gap"] == r.gap and events[-1]["nodes"] == r.nodes
    assert all(e["time_s"] >= 0 for e in events)
    bar = progress.MIPProgress(30, 0.005, quiet=True)  # the bar's callback takes what the solver gives
    solve_mip(*split, time_limit_s=30, progress=bar)
    assert bar.events >= 1


# --------------------------------------------------------------------------------------------
# sequential: saved units under other arguments, other data files


def _fake_traces(seed, release_s, lane, engine=None, **_):
    base = stop_and_go_trace(n_stops=1, stop_s=8, cruise_s=10 + seed % 5)
    eco = stop_and_go_trace(n_stops=1, stop_s=6, cruise_s=12 + lane, accel_mps2=0.8, decel_mps2=0.8)
    return base, eco, {"vehicle_id": "veh", "sumo_seed": seed, "release_s": release_s, "lane": lane, "crossings": []}


def test_sequential_with_other_arguments_recomputes_instead_of_reusing(tmp_path, monkeypatch, capsys):
    """The issue's case: --seed 1 then --seed 7 --lane 1 --release 900 into the same --out."""
    monkeypatch.setattr(sequential, "one_vehicle_traces", _fake_traces)
    out = tmp_path / "X"
    assert main(["sequential", "--out", str(out), "--seed", "1", "--workers", "1"]) == 0
    first = json.loads((out / "summary.json").read_text())
    capsys.readouterr()
    assert main(["sequential", "--out", str(out), "--seed", "7", "--lane", "1", "--release", "900",
                 "--workers", "1"]) == 0
    text = capsys.readouterr().out
    assert "loaded from" not in text and text.count("(the saved one was made by another configuration)") == 4
    second = json.loads((out / "summary.json").read_text())
    assert second["vehicle"]["sumo_seed"] == 7 and second["vehicle"]["lane"] == 1
    assert second["energy_saving_pct"] != first["energy_saving_pct"]
    fresh = tmp_path / "fresh"
    assert main(["sequential", "--out", str(fresh), "--seed", "7", "--lane", "1", "--release", "900",
                 "--workers", "1"]) == 0
    assert json.loads((fresh / "summary.json").read_text()) == second
    # a changed data file invalidates every saved unit
    data = tmp_path / "data"
    shutil.copytree(rundir.data_dir(), data)
    monkeypatch.setattr(rundir, "data_dir", lambda: data)
    (data / "cabin.yaml").write_text((data / "cabin.yaml").read_text() + "\n# edited\n")
    capsys.readouterr()
    assert main(["sequential", "--out", str(out), "--seed", "7", "--lane", "1", "--release", "900",
                 "--workers", "1"]) == 0
    text = capsys.readouterr().out
    assert "loaded from" not in text and text.count("(the saved one was made by another configuration)") == 4
