"""Run directories: configuration keys, staged and resumable runs, kill -9 and re-run."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.params import load_plant
from hevptm.formulations.scenario import load_scenario
from hevptm.studies import io, rundir
from hevptm.studies.sequential import CASES, run_sequential

SC = load_scenario()


def _tree(root: Path) -> dict[str, bytes]:
    """Every file under ``root`` but the wall-clock timings and the (empty or stale) lock file."""
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file() and p.name != io.TIMINGS_FILE and p.relative_to(root).as_posix() != ".hevptm/lock"}


# --------------------------------------------------------------------------------------------
# keys


def test_fingerprint_is_content_based():
    df = pd.DataFrame({"t_s": [0.0, 1.0], "v_mps": [0.0, 1.5]})
    assert rundir.fingerprint({"a": 1, "b": [1.0, None]}) == rundir.fingerprint({"b": [1.0, None], "a": 1})
    assert rundir.fingerprint(df) == rundir.fingerprint(df.copy())
    changed = df.copy()
    changed.loc[1, "v_mps"] = 1.5000000001
    assert rundir.fingerprint(df) != rundir.fingerprint(changed)
    plant = load_plant()
    assert rundir.fingerprint(plant) == rundir.fingerprint(load_plant())
    sc = load_scenario()
    assert rundir.fingerprint(sc) == rundir.fingerprint(load_scenario())
    warmer = sc.updated(t_amb_c=sc.ambient.t_amb_c + 0.5)
    assert rundir.fingerprint(sc) != rundir.fingerprint(warmer)
    heavier = plant.replace(vehicle=plant.vehicle.replace(mass_kg=plant.vehicle.mass_kg + 1.0))
    assert rundir.fingerprint(plant) != rundir.fingerprint(heavier)
    assert rundir.fingerprint(1) != rundir.fingerprint(1.5) != rundir.fingerprint("1.5")
    with pytest.raises(TypeError, match="cannot fingerprint"):
        rundir.fingerprint(object())


def test_file_contents_and_data_files_enter_the_key(tmp_path, monkeypatch):
    f = tmp_path / "trace.csv"
    f.write_text("t_s,v_mps\n0,0\n1,1\n")
    k1 = rundir.config_key("simulate", {"cycle": str(f)}, [f])
    f.write_text("t_s,v_mps\n0,0\n1,2\n")
    assert rundir.config_key("simulate", {"cycle": str(f)}, [f]) != k1
    data = tmp_path / "data"
    data.mkdir()
    (data / "cabin.yaml").write_text("cabin: {t_amb_c: {value: 35.0}}\n")
    (data / "README.md").write_text("documentation does not count\n")
    monkeypatch.setattr(rundir, "data_dir", lambda: data)
    v1 = rundir.data_version()
    (data / "README.md").write_text("edited\n")
    assert rundir.data_version() == v1
    (data / "cabin.yaml").write_text("cabin: {t_amb_c: {value: 30.0}}\n")
    assert rundir.data_version() != v1
    assert len(rundir.code_version()) == 64 and rundir.code_version() == rundir.code_version()


# --------------------------------------------------------------------------------------------
# staged runs


def test_staged_run_commits_on_success_only(tmp_path):
    out = tmp_path / "o"
    with rundir.open_run(out, "simulate", config={"cycle": "a"}, staged=True) as rd:
        assert rd.work != rd.path
        io.write_json(rd.work / "summary.json", {"cycle": "a"})
        io.write_csv(rd.work / "only_in_a.csv", pd.DataFrame({"x": [1]}))
        assert not (out / "summary.json").exists()  # nothing visible before the run succeeds
    assert json.loads((out / "summary.json").read_text()) == {"cycle": "a"}
    marker = json.loads((out / ".hevptm" / "run.json").read_text())
    assert marker["command"] == "simulate" and marker["complete"] and marker["config"] == {"cycle": "a"}
    assert marker["files"] == ["only_in_a.csv", "summary.json"]

    with pytest.raises(RuntimeError, match="solver"):
        with rundir.open_run(out, "simulate", config={"cycle": "b"}, staged=True) as rd:
            io.write_json(rd.work / "summary.json", {"cycle": "b"})
            raise RuntimeError("solver failed")
    assert json.loads((out / "summary.json").read_text()) == {"cycle": "a"}  # the old result stands
    assert not (out / ".hevptm" / "stage").exists()

    with rundir.open_run(out, "simulate", config={"cycle": "b"}, staged=True) as rd:
        io.write_json(rd.work / "summary.json", {"cycle": "b"})
    assert not (out / "only_in_a.csv").exists()  # the previous run's files it did not rewrite are gone
    assert json.loads((out / ".hevptm" / "run.json").read_text())["files"] == ["summary.json"]


def test_failed_first_run_removes_its_directory(tmp_path):
    with pytest.raises(ValueError):
        with rundir.open_run(tmp_path / "new" / "o", "simulate", staged=True):
            raise ValueError("bad trace")
    assert not (tmp_path / "new" / "o").exists()


def test_reentrant_and_stale_leftovers(tmp_path):
    out = tmp_path / "o"
    with rundir.open_run(out, "sequential") as rd:
        with rundir.open_run(out, "sequential") as inner:
            assert inner is rd
        with pytest.raises(rundir.RunDirError, match="open for `hevptm sequential`"):
            with rundir.open_run(out, "corridor"):
                pass
        io.write_json(rd.path / "a.json", {})
    # what a killed run leaves: a temporary file and a stage
    (out / "cases").mkdir()
    (out / "cases" / ".timeseries.csv.x1y2.part").write_text("half")
    (out / ".hevptm" / "stage").mkdir()
    with rundir.open_run(out, "sequential"):
        pass
    assert not (out / "cases" / ".timeseries.csv.x1y2.part").exists() and not (out / ".hevptm" / "stage").exists()


# --------------------------------------------------------------------------------------------
# units


def test_units_are_reused_only_for_their_key(tmp_path):
    out = tmp_path / "o"
    with rundir.open_run(out, "sweep") as rd:
        k1 = rd.unit_key("u1", {"seed": 1})
        assert not rd.unit_done("u1", k1) and not rd.unit_recorded("u1")
        rd.start_unit("u1")
        rd.finish_unit("u1", k1, [io.write_json(out / "u1.json", {"seed": 1})])
    with rundir.open_run(out, "sweep") as rd:
        assert rd.unit_done("u1", rd.unit_key("u1", {"seed": 1}))
        k7 = rd.unit_key("u1", {"seed": 7})
        assert k7 != k1 and rd.unit_recorded("u1") and not rd.unit_done("u1", k7)
        rd.start_unit("u1")  # a rewrite that is killed now leaves no valid unit
    with rundir.open_run(out, "sweep") as rd:
        assert not rd.unit_recorded("u1")


def test_corrupted_unit_index_recomputes(tmp_path, capsys):
    out = tmp_path / "o"
    with rundir.open_run(out, "sweep") as rd:
        rd.finish_unit("u1", rd.unit_key("u1"), [io.write_json(out / "u1.json", {})])
    (out / ".hevptm" / "units.json").write_text("{oops")
    with rundir.open_run(out, "sweep") as rd:
        assert not rd.unit_recorded("u1")
    assert "units.json is corrupted" in capsys.readouterr().out


# --------------------------------------------------------------------------------------------
# the sequential study: stale cases, kill -9


BASE = dict(n_stops=1, stop_s=8, cruise_s=10)
ECO = dict(n_stops=1, stop_s=6, cruise_s=12, accel_mps2=0.8, decel_mps2=0.8)

# The study killed with kill -9 holds still once two of its cases are saved and recorded (it announces
# it in a file and sleeps), so the kill always finds the same state, whatever the machine's load.
STUDY = f"""
import sys, time
from pathlib import Path
from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.studies import rundir
from hevptm.studies.sequential import run_sequential
finish, finished = rundir.RunDir.finish_unit, []
def finish_then_hold(self, name, key, *files):
    finish(self, name, key, *files)
    finished.append(name)
    if len(finished) == 2:
        Path(sys.argv[2]).write_text(" ".join(finished))
        time.sleep(3600)
rundir.RunDir.finish_unit = finish_then_hold
run_sequential(stop_and_go_trace(**{BASE!r}), stop_and_go_trace(**{ECO!r}), sys.argv[1], load_scenario(), progress=False)
"""


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    out = tmp_path_factory.mktemp("seq") / "a"
    s = run_sequential(stop_and_go_trace(**BASE), stop_and_go_trace(**ECO), out, SC, progress=False)
    return out, s


def _units(out: Path) -> dict:
    try:
        return json.loads((out / ".hevptm" / "units.json").read_text())
    except (FileNotFoundError, json.JSONDecodeError):
        return {}


def test_kill_9_then_rerun_gives_the_same_files(uninterrupted, tmp_path):
    a, _ = uninterrupted
    b, holding = tmp_path / "b", tmp_path / "holding"
    proc = subprocess.Popen([sys.executable, "-c", STUDY, str(b), str(holding)])
    try:
        while not holding.exists() and proc.poll() is None:
            time.sleep(0.05)
        ended_first = proc.poll()
        os.kill(proc.pid, signal.SIGKILL)
    finally:
        proc.wait()
    assert ended_first is None, f"the study ended (exit code {ended_first}) before it held still"
    saved = holding.read_text().split()
    assert not (b / "summary.json").exists() and sorted(_units(b)) == sorted(saved) and len(saved) == 2
    run_sequential(stop_and_go_trace(**BASE), stop_and_go_trace(**ECO), b, SC, progress=False)
    ta, tb = _tree(a), _tree(b)
    assert sorted(ta) == sorted(tb)
    assert [f for f in ta if ta[f] != tb[f]] == []
    assert (a / "cases" / "speed_cooling" / io.TIMINGS_FILE).exists()  # wall-clock times kept apart


def test_identical_runs_are_byte_identical_and_a_rerun_loads(uninterrupted, tmp_path, capsys):
    a, s = uninterrupted
    before = _tree(a)
    s2 = run_sequential(stop_and_go_trace(**BASE), stop_and_go_trace(**ECO), a, SC, progress=True)
    assert capsys.readouterr().out.count("loaded from") == len(CASES)
    assert s2 == s and _tree(a) == before


def test_another_configuration_recomputes_the_cases(uninterrupted, tmp_path, capsys):
    a, s = uninterrupted
    c = tmp_path / "c"
    subprocess.run(["cp", "-a", str(a), str(c)], check=True)
    warmer = SC.updated(t_amb_c=40.0)
    s2 = run_sequential(stop_and_go_trace(**BASE), stop_and_go_trace(**ECO), c, warmer, progress=True)
    out = capsys.readouterr().out
    assert out.count("(the saved one was made by another configuration)") == len(CASES) and "loaded from" not in out
    assert s2 != s
    new, old = (json.loads((d / "cases" / "baseline" / "summary.json").read_text()) for d in (c, a))
    assert new["t_amb_c"] == 40.0 and old["t_amb_c"] == 35.0
    assert new["ac_energy_mj"] > old["ac_energy_mj"]  # more cooling at 40 °C


def test_corrupted_saved_case_is_recomputed(uninterrupted, tmp_path, capsys):
    a, s = uninterrupted
    c = tmp_path / "c"
    subprocess.run(["cp", "-a", str(a), str(c)], check=True)
    (c / "cases" / "speed" / "summary.json").write_text('{"fuel_g": 12')
    s2 = run_sequential(stop_and_go_trace(**BASE), stop_and_go_trace(**ECO), c, SC, progress=True)
    out = capsys.readouterr().out
    assert f"saved file {c / 'cases' / 'speed' / 'summary.json'} differs from what was saved" in out
    assert "case speed ..." in out and out.count("loaded from") == len(CASES) - 1
    assert s2 == s and _tree(c) == _tree(a)


@pytest.mark.parametrize("tamper", ["truncated", "edited", "deleted"])
def test_a_unit_whose_files_changed_is_recomputed(uninterrupted, tmp_path, capsys, tamper):
    """The content hash recorded with each case: a truncated time series or an edited summary is named
    and that case alone recomputed; the directory ends as the uninterrupted run left it."""
    a, s = uninterrupted
    c = tmp_path / "c"
    subprocess.run(["cp", "-a", str(a), str(c)], check=True)
    ts, summ = c / "cases" / "speed" / "timeseries.csv", c / "cases" / "speed" / "summary.json"
    if tamper == "truncated":
        ts.write_text("".join(ts.read_text().splitlines(keepends=True)[:10]))  # still a valid CSV
    elif tamper == "edited":
        summ.write_text(json.dumps(dict(json.loads(summ.read_text()), fuel_g=1.0), indent=2) + "\n")
    else:
        ts.unlink()
    s2 = run_sequential(stop_and_go_trace(**BASE), stop_and_go_trace(**ECO), c, SC, progress=True)
    out = capsys.readouterr().out
    named = {"truncated": f"saved file {ts} differs", "edited": f"saved file {summ} differs",
             "deleted": f"saved file {ts} is missing"}[tamper]
    assert named in out and "case speed ..." in out and out.count("loaded from") == len(CASES) - 1
    assert "made by another configuration" not in out
    assert s2 == s and _tree(c) == _tree(a)


def test_prune_removes_only_recorded_files_whatever_the_working_directory(tmp_path, monkeypatch):
    """A relative run directory: the files of the run are kept (paths compared resolved), a file of an
    earlier run that this one did not write goes, and a file no run wrote stays."""
    monkeypatch.chdir(tmp_path)
    with rundir.open_run("rel", "sweep") as rd:
        assert rd.path == tmp_path / "rel"
        rd.finish_unit("u1", rd.unit_key("u1"), [io.write_json(Path("rel") / "u" / "u1.json", {})])
        rd.prune([Path("rel") / "u" / "u1.json", io.write_json(Path("rel") / "old.json", {})], units={"u1"})
    (tmp_path / "rel" / "mine.txt").write_text("a note of the user")
    with rundir.open_run("./rel/../rel", "sweep") as rd:
        removed = rd.prune([io.write_json(Path("rel") / "summary.json", {})], units=set())
    assert removed == ["old.json", "u/u1.json"]
    assert sorted(p.relative_to(tmp_path / "rel").as_posix() for p in (tmp_path / "rel").rglob("*")
                  if p.is_file() and rundir.META_DIR not in p.parts) == ["mine.txt", "summary.json"]
    marker = json.loads((tmp_path / "rel" / rundir.META_DIR / "run.json").read_text())
    assert marker["files"] == ["summary.json"] and _units(tmp_path / "rel") == {}


def test_other_arguments_are_refused_or_replaced(tmp_path, capsys):
    out = tmp_path / "o"
    with rundir.open_run(out, "corridor") as rd:
        rd.check_arguments({"n_vehicles": 2, "seed": 0})
    with pytest.raises(rundir.RunDirError, match=r"other arguments \(n_vehicles: 2 there, 1 here; seed: 0 there, 3 here\)"):
        with rundir.open_run(out, "corridor") as rd:
            rd.check_arguments({"n_vehicles": 1, "seed": 3})
    with rundir.open_run(out, "corridor") as rd:  # the same arguments resume it
        rd.check_arguments({"seed": 0, "n_vehicles": 2})
    with rundir.open_run(out, "corridor") as rd:
        rd.check_arguments({"n_vehicles": 2, "seed": 5}, refuse=False)
    assert "seed: 0 there, 5 here); its results are replaced" in capsys.readouterr().out
    assert json.loads((out / rundir.META_DIR / "run.json").read_text())["arguments"] == {"n_vehicles": 2, "seed": 5}
