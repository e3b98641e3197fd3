"""The main study's four cumulative cases, scored on the plant, saved and resumed."""

import json

import pandas as pd
import pytest

from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.studies.sequential import CASES, run_sequential

SC = load_scenario()


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("seq")
    base = stop_and_go_trace(n_stops=3, stop_s=30, cruise_s=30)
    eco = stop_and_go_trace(n_stops=2, stop_s=15, cruise_s=45, accel_mps2=0.8, decel_mps2=0.8)
    s = run_sequential(base, eco, out, SC, progress=False)
    return out, base, eco, s


def test_every_case_written_and_table_complete(study):
    out, _, _, s = study
    table = pd.read_csv(out / "stages.csv")
    assert list(table["case"]) == list(CASES)
    for c in CASES:
        assert (out / "cases" / c / "summary.json").exists() and (out / "cases" / c / "timeseries.csv").exists()
    assert (out / "sequential_traces.png").stat().st_size > 1000
    assert (out / "sequential_savings.png").stat().st_size > 1000
    assert json.loads((out / "summary.json").read_text())["energy_saving_pct"]["baseline"] == 0.0


def test_stage_increments_have_the_papers_sign(study):
    out, _, _, s = study
    e = s["energy_saving_pct"]
    # eco-cooling and DP each lower the equivalent energy on the same eco speed trace
    assert e["speed_cooling"] > e["speed"]
    assert e["sequential"] > e["speed_cooling"]
    seq = pd.read_csv(out / "cases" / "sequential" / "timeseries.csv")
    cool = pd.read_csv(out / "cases" / "speed_cooling" / "timeseries.csv")
    pd.testing.assert_series_equal(seq["t_cab_c"], cool["t_cab_c"], rtol=1e-6)  # same A/C, replayed
    assert abs(json.loads((out / "cases" / "sequential" / "summary.json").read_text())["soc_end_pct"] - 60.0) <= 0.15


def test_rerun_resumes_without_recomputing(study, capsys):
    out, base, eco, s = study
    s2 = run_sequential(base, eco, out, SC, progress=True)
    assert capsys.readouterr().out.count("loaded from") == len(CASES)
    assert s2["energy_saving_pct"] == pytest.approx(s["energy_saving_pct"])
