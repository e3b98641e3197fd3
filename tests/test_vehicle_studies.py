"""``--vehicle`` on the studies: ``sequential``, ``joint``, ``powersplit`` and ``cabin`` build their
plant from a FASTSim hybrid through their Config (part of every unit key), refuse ``--battery eq3``
on another vehicle than the Prius in one line, and the joint study's cycle window keeps its grade."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.params import ParameterError
from hevptm.studies import cabin, engine as engines, joint, powersplit, protocol, rundir, sequential
from test_protocol import _synthetic_corridor

STUDIES = {"sequential": sequential, "joint": joint, "powersplit": powersplit, "cabin": cabin}
#: the battery a study runs without --battery: the Prius's, and another vehicle's
DEFAULT_BATTERY = {"sequential": ("eq3", "physical"), "joint": ("both", "physical"),
                   "powersplit": ("eq3", "physical"), "cabin": ("eq3", "physical")}
EQ3_REFUSED = r"^--battery eq3: Eq\. \(3\) is identified on the Prius, not on 2021 Hyundai Sonata Hybrid Blue; " \
              r"use --battery physical$"


@pytest.mark.parametrize("name", list(STUDIES))
def test_the_vehicle_is_a_config_field_and_picks_the_battery(name):
    Config = STUDIES[name].Config
    prius, other = DEFAULT_BATTERY[name]
    assert Config().battery == prius and Config().vehicle is None
    c = Config(vehicle="sonata")
    assert c.battery == other and c.key_dict()["vehicle"] == "sonata"
    assert c.key_dict() != Config().key_dict()
    assert Config(vehicle="prius").battery == prius
    with pytest.raises(ParameterError, match=EQ3_REFUSED):
        Config(vehicle="sonata", battery="eq3")
    with pytest.raises(ParameterError, match=r"^--vehicle nosuch: not a vehicle the workbench ships"):
        Config(vehicle="nosuch")


def test_joint_refuses_both_batteries_on_another_vehicle():
    with pytest.raises(ParameterError, match=r"^--battery both \(eq3 and physical\): Eq\. \(3\) is identified"):
        joint.Config(vehicle="cmax", battery="both")


@pytest.mark.parametrize("command", list(STUDIES))
def test_eq3_on_another_vehicle_is_one_line_and_writes_nothing(command, tmp_path):
    out = tmp_path / "x"
    r = subprocess.run([sys.executable, "-m", "hevptm.studies.cli", command, "--vehicle", "sonata", "--battery", "eq3",
                        "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == [f"hevptm {command}: error: --battery eq3: Eq. (3) is identified on the "
                                             "Prius, not on 2021 Hyundai Sonata Hybrid Blue; use --battery physical"]
    assert not out.exists()


def test_powersplit_runs_on_the_vehicle(tmp_path):
    csv = tmp_path / "short.csv"
    stop_and_go_trace(n_stops=1).to_csv(csv, index=False)
    s = {}
    for v in (None, "sonata"):
        s[v] = protocol.execute(powersplit.run, powersplit.Config(cycle=str(csv), vehicle=v, battery="physical",
                                                                  quiet=True), tmp_path / f"ps_{v}")
    assert s["sonata"]["vehicle"] == "2021 Hyundai Sonata Hybrid Blue" and "vehicle" not in s[None]
    assert s["sonata"]["energy_equiv_mj"] != pytest.approx(s[None]["energy_equiv_mj"], rel=1e-3)
    assert s["sonata"]["saving_vs_rule_pct"] > 0.0


def test_cabin_runs_on_the_vehicle(tmp_path):
    csv = tmp_path / "short.csv"
    stop_and_go_trace(n_stops=1).to_csv(csv, index=False)
    s = protocol.execute(cabin.run, cabin.Config(cycle=str(csv), controller="constant", vehicle="sonata", no_plot=True),
                         tmp_path / "cab")
    assert s["vehicle"] == "2021 Hyundai Sonata Hybrid Blue"
    assert json.loads((tmp_path / "cab" / "summary.json").read_text())["vehicle"] == s["vehicle"]


def test_sequential_plans_and_scores_on_the_vehicle(tmp_path, monkeypatch):
    """The corridor vehicle's traces are planned on the vehicle's plant (a unit of its own) and the
    four cases are scored on it."""
    calls, scored = [], []

    def fake_traces(seed, release_s, lane, engine=None, scenario=None):
        calls.append(None if scenario is None else scenario.plant.origin.name)
        base, eco, info = _synthetic_corridor()
        return base, eco, dict(info, seed=seed, release_s=release_s, lane=lane)

    def fake_cases(base, eco, out_dir, scenario, **kw):
        scored.append(scenario.plant)
        return {"cases": {}}

    monkeypatch.setattr(sequential, "one_vehicle_traces", fake_traces)
    monkeypatch.setattr(sequential, "run_sequential", fake_cases)
    out = tmp_path / "s"
    protocol.execute(sequential.run, sequential.Config(vehicle="sonata", quiet=True), out)
    assert calls == ["2021 Hyundai Sonata Hybrid Blue"]
    assert scored[-1].origin.name == "2021 Hyundai Sonata Hybrid Blue" and scored[-1].battery_model == "physical"
    # the reference plant's traces are another unit (planned on data/), recomputed, not reused
    with rundir.open_run(out, "sequential", reopen=True) as rd:
        sequential.vehicle_traces(rd, 1, 600.0, 0, engines.Engine(), quiet=True)
        sequential.vehicle_traces(rd, 1, 600.0, 0, engines.Engine(), quiet=True,
                                  scenario=sequential.traces_scenario("sonata"))
    assert calls == ["2021 Hyundai Sonata Hybrid Blue", None, "2021 Hyundai Sonata Hybrid Blue"]


def test_joint_cycle_window_keeps_the_grade(tmp_path):
    tr = stop_and_go_trace(n_stops=2)
    grade = np.where(np.arange(len(tr)) % 50 < 25, 2.0, -1.0)
    csv = tmp_path / "hill.csv"
    tr.assign(grade_pct=grade).to_csv(csv, index=False)
    plant = sequential.traces_scenario("sonata").plant
    case = joint.cycle_case(str(csv), 10, 120, plant)
    np.testing.assert_allclose(np.asarray(case.task.grade_rad), grade[10:130] / 100.0)
    np.testing.assert_array_equal(case.reference["grade_pct"].to_numpy(), grade[10:130])
    flat = joint.cycle_case("udds", 0, 60, plant)
    assert flat.task.grade_rad == () and "grade_pct" not in flat.reference.columns
