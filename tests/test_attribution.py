"""``hevptm attribution`` end to end, at its smallest honest size: one fleet vehicle of the corridor
study in real SUMO at every information level, one twin driver, one battery, the H-MPC with and
without preview, the causal splits and the DP on its as-driven trace."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from hevptm.studies import attribution, engine, io, protocol
from hevptm.studies.attribution import STEPS
from hevptm.studies.cli import main

CONFIG = dict(n_vehicles=1, twin_drivers=("ideal",), batteries=("eq3",), main_vehicle=False, no_plot=True,
              quiet=True)


class NoCompute(engine.Engine):
    """An engine that refuses every task: a run on it may only reuse saved units."""

    def submit(self, fn, *args, **kwargs):
        raise AssertionError(f"a unit was recomputed: {kwargs.get('key')}")


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("attribution") / "run"
    summary = protocol.execute(attribution.run, attribution.Config(**CONFIG), out)
    return out, summary


def test_the_table_has_every_step_in_order_and_its_increments_add_up(study):
    out, s = study
    steps = s["tables"]["eq3"]["ideal"]["steps"]
    assert [r["name"] for r in steps] == list(STEPS)
    for r in steps:
        assert {"name", "energy_mj", "saving_pct", "increment_pct_points", "ci95"} <= set(r)
        assert len(r["ci95"]) == 2 and r["vehicles"] == 1
    assert steps[0]["saving_pct"] == 0.0 and steps[0]["increment_pct_points"] == 0.0
    e_twin = steps[0]["energy_mj"]
    for prev, r in zip(steps, steps[1:]):
        assert r["saving_pct"] == pytest.approx(100.0 * (e_twin - r["energy_mj"]) / e_twin, rel=1e-12)
        assert r["increment_pct_points"] == pytest.approx(r["saving_pct"] - prev["saving_pct"], abs=1e-9)
    assert sum(r["increment_pct_points"] for r in steps) == pytest.approx(steps[-1]["saving_pct"], abs=1e-9)
    assert s["vehicles"] == 1 and s["main_vehicle"] == {} and s["dp_check_violations"] == 0
    # summary.json on disk is what run returned; steps.csv carries the same rows
    assert json.loads((out / "summary.json").read_text())["tables"] == json.loads(io.dumps_json(s["tables"]))
    csv = pd.read_csv(out / "steps.csv")  # written to 6 significant digits
    assert list(csv["name"]) == list(STEPS)
    np.testing.assert_allclose(csv["energy_mj"], [r["energy_mj"] for r in steps], rtol=1e-5)
    assert (out / "attribution.md").read_text().count("| + DP foresight |") == 1


def test_the_dp_needs_no_more_than_the_best_causal_split_on_the_same_loads(study):
    out, _ = study
    v = pd.read_csv(out / "vehicles.csv").iloc[0]
    causal = {n: v[f"{n} [MJ]"] for n in ("adaptive ECMS", "plan-preview ECMS")}
    assert v["causal_best"] == min(causal, key=causal.get)
    assert v["+ causal split"] == min(causal.values())
    # the reference: the DP itself when the split ends in its terminal window, else the DP with the
    # terminal charge only (a relaxation of both); either needs no more energy than the causal split
    assert v["dp_terminal"] in ("equal", "cost")
    if v["dp_terminal"] == "equal":
        assert v["dp_reference_mj"] == v["+ DP foresight"]
    assert v["dp_reference_mj"] <= v["+ causal split"]
    assert bool(v["dp_check_ok"])
    # the stages' energies on the vehicle are those of the table (one vehicle: the mean is the value)
    steps = pd.read_csv(out / "steps.csv").set_index("name")["energy_mj"]
    np.testing.assert_allclose([v[n] for n in STEPS], steps.loc[list(STEPS)].to_numpy(), rtol=1e-5)


def test_a_rerun_reuses_every_unit_and_writes_the_same_summary(study):
    out, s = study
    before = (out / "summary.json").read_bytes()
    again = protocol.execute(attribution.run, attribution.Config(**CONFIG), out, engine=NoCompute())
    assert io.dumps_json(again["tables"]) == io.dumps_json(s["tables"])
    assert (out / "summary.json").read_bytes() == before


def test_bad_options_are_refused_in_one_line(tmp_path, capsys):
    for argv, word in ((["--vehicles", "0"], "vehicles"), (["--vehicles", "201"], "vehicles")):
        assert main(["attribution", *argv, "--out", str(tmp_path / "x")]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and word in err[0]
    assert not (tmp_path / "x").exists()
    with pytest.raises(ValueError, match="twin"):
        attribution.Config(twin_drivers=("ideal", "ideal"))
