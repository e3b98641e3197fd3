"""The main study's four cumulative cases, scored on the plant, saved and resumed."""

import json

import pandas as pd
import pytest

from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.studies.corridor import score_trace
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


def test_physical_battery_scores_the_vehicle_block_on_the_physical_pack(tmp_path):
    """``--battery physical``: the summary's vehicle block (saved with the traces, scored there on
    Eq. 3) carries the energies of the cases, on the physical pack."""
    base = stop_and_go_trace(n_stops=2, stop_s=20, cruise_s=30)
    eco = stop_and_go_trace(n_stops=1, stop_s=15, cruise_s=50, accel_mps2=0.8, decel_mps2=0.8)
    sb, se = score_trace(base, SC), score_trace(eco, SC)          # as saved with the traces: Eq. (3)
    info = {"vehicle_id": "veh", "baseline_energy_mj": sb["energy_equiv_mj"], "eco_energy_mj": se["energy_equiv_mj"],
            "baseline_fuel_g": sb["fuel_g"], "eco_fuel_g": se["fuel_g"], "saving_pct": 0.0}
    phys = load_scenario("physical")
    s = run_sequential(base, eco, tmp_path, phys, progress=False, info=info)
    cases = {c: json.loads((tmp_path / "cases" / c / "summary.json").read_text()) for c in ("baseline", "speed")}
    v = json.loads((tmp_path / "summary.json").read_text())["vehicle"]
    assert v == s["vehicle"] and v["vehicle_id"] == "veh"
    assert v["baseline_energy_mj"] == cases["baseline"]["energy_equiv_mj"] == s["cases"]["baseline"]["energy_equiv_mj"]
    assert v["eco_energy_mj"] == cases["speed"]["energy_equiv_mj"]
    assert v["eco_fuel_g"] == cases["speed"]["fuel_g"] and v["eco_soc_end_pct"] == cases["speed"]["soc_end_pct"]
    assert v["saving_pct"] == pytest.approx(s["cases"]["speed"]["energy_saving_pct"], rel=1e-12)
    assert v["baseline_energy_mj"] != pytest.approx(sb["energy_equiv_mj"], rel=1e-6)  # not the Eq. (3) figure
