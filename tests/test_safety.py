"""Nothing lost, nothing silently wrong: a relative ``--out`` writes the same files as an absolute one
for every command, a directory of other arguments is refused, tampered saved units are recomputed.

SUMO runs are replaced by the stand-in of ``test_corridor`` (and the corridor vehicle's traces by
synthetic ones) where a real run is not the point; one real corridor run uses a relative ``--out``.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.studies import cli, io
from hevptm.studies import corridor as cs
from hevptm.studies.cli import main
from test_corridor import _fake_run

SHORT = dict(n_stops=1, stop_s=8, cruise_s=10)
ECO = dict(n_stops=1, stop_s=6, cruise_s=12, accel_mps2=0.8, decel_mps2=0.8)
SPEC = "study: corridor\nfixed:\n  n_vehicles: 1\n  batch_size: 1\ngrid:\n  seed: [0, 1]\n"


RERUN = ("simulate", "corridor", "sweep", "sequential", "demo")  # re-run into the same directory as well


def _files(root: Path) -> list[str]:
    return sorted(p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file())


def _fake_traces(seed, release_s, lane, engine=None):
    """The corridor vehicle's two traces replaced by synthetic ones (a SUMO run is not the point here)."""
    return stop_and_go_trace(**SHORT), stop_and_go_trace(**ECO), {"seed": seed, "release_s": release_s}


@pytest.fixture
def stand_ins(monkeypatch, tmp_path):
    monkeypatch.setattr(cs, "simulate_run", _fake_run()[0])
    monkeypatch.setattr(cli, "one_vehicle_traces", _fake_traces)
    cycle = tmp_path / "short.csv"
    io.write_csv(cycle, stop_and_go_trace(**SHORT))
    (tmp_path / "spec.yaml").write_text(SPEC)
    return tmp_path


def _commands(tmp: Path) -> dict[str, list[str]]:
    cyc = str(tmp / "short.csv")
    return {
        "simulate": ["simulate", "--cycle", cyc],
        "cabin": ["cabin", "--cycle", cyc, "--controller", "constant", "--no-plot"],
        "powersplit": ["powersplit", "--cycle", cyc],
        "corridor": ["corridor", "--vehicles", "1", "--workers", "1", "--quiet"],
        "sweep": ["sweep", "--spec", str(tmp / "spec.yaml"), "--workers", "1", "--quiet", "--no-plot"],
        "sequential": ["sequential", "--workers", "1", "--quiet"],
        "demo": ["demo", "--workers", "1", "--quiet"],
        "solvers": ["solvers", "--stage", "speed", "--solvers", "ipopt-casadi", "--quiet"],
        "joint": ["joint", "--duration", "100", "--battery", "eq3", "--no-plot", "--no-decomposition"],
    }


@pytest.mark.parametrize("command", ["simulate", "cabin", "powersplit", "corridor", "sweep", "sequential", "demo",
                                     "solvers", "joint"])
def test_a_relative_out_writes_what_an_absolute_one_writes(stand_ins, monkeypatch, capsys, command):
    argv = _commands(stand_ins)[command]
    cwd = stand_ins / "cwd"
    cwd.mkdir()
    monkeypatch.chdir(cwd)
    assert main(argv + ["--out", "results/x"]) == 0
    if command in RERUN:
        assert main(argv + ["--out", "results/x"]) == 0  # a re-run (resume or replace) keeps them too
    assert main(argv + ["--out", str(stand_ins / "abs")]) == 0
    capsys.readouterr()
    rel, absolute = _files(cwd / "results" / "x"), _files(stand_ins / "abs")
    assert len([f for f in rel if not f.startswith(".hevptm/")]) >= 2 and rel == absolute
    listed = []  # every run directory (demo: two nested ones) lists the files it holds
    for m in (cwd / "results" / "x").rglob("run.json"):
        listed += [m.parent.parent / f for f in json.loads(m.read_text())["files"]]
    assert listed and all(f.is_file() for f in listed)


def test_export_to_a_relative_file(monkeypatch, tmp_path, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["export", "--model", "powersplit_mip", "--format", "md", "--out", "m/model.md"]) == 0
    assert (tmp_path / "m" / "model.md").stat().st_size > 0


def test_a_real_corridor_run_into_a_relative_out_keeps_its_results(tmp_path):
    """The issue's case: `hevptm corridor --vehicles 1 --workers 1 --quiet --no-plot --out r1` from a
    scratch directory once left only the bookkeeping."""
    exe = Path(sys.executable).with_name("hevptm")
    proc = subprocess.run([str(exe), "corridor", "--vehicles", "1", "--workers", "1", "--quiet", "--no-plot",
                           "--out", "r1"], cwd=tmp_path, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr
    got = [f for f in _files(tmp_path / "r1") if not f.startswith(".hevptm/")]
    assert got == ["crossings.csv", "overrides.csv", "plans.csv", "queue_predictions.csv", "report.md", "summary.json",
                   "timings.json", "traces/veh_000_baseline.csv", "traces/veh_000_eco.csv", "vehicles.csv",
                   "vehicles/veh_000.json"]
    assert json.loads((tmp_path / "r1" / ".hevptm" / "run.json").read_text())["files"] == got
