"""The main study (`hevptm demo`, run once through the installed console script): its files, the four
cumulative cases on the real SUMO traces of the main study's vehicle, pinned to the figures the README
prints at the precision it prints them, and resume.

One run of the demo (about a minute of CPU) serves every assertion of this module.
"""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from hevptm.control.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.formulations.cycles import stop_and_go_trace
from hevptm.formulations.scenario import load_scenario
from hevptm.studies.corridor import score_trace
from hevptm.sim.simulate import simulate
from hevptm.studies import io
from hevptm.studies.sequential import CASES, run_sequential

SC = load_scenario()


HEVPTM = Path(sys.executable).with_name("hevptm")  # the console script of the environment running the tests


def printed(x: float, decimals: int) -> str:
    """``x`` as the README prints it (``decimals`` after the point)."""
    return f"{x:.{decimals}f}"


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo") / "demo"
    assert HEVPTM.is_file(), f"no console script {HEVPTM}: install the project (make venv)"
    run = subprocess.run([str(HEVPTM), "demo", "--out", str(out)], capture_output=True, text=True, timeout=3600)
    assert run.returncode == 0, run.stderr[-3000:]
    return out, run.stdout


def _case(out: Path, name: str) -> dict:
    return json.loads((out / "sequential" / "cases" / name / "summary.json").read_text())


def test_demo_writes_both_studies(demo):
    out, stdout = demo
    assert f"baseline on UDDS -> {out / 'udds_baseline'}" in stdout
    assert f"sequential study -> {out / 'sequential'}" in stdout
    for f in ("summary.json", "timeseries.csv", "overview.png"):
        assert (out / "udds_baseline" / f).is_file(), f
    for f in ("stages.csv", "stages.md", "summary.json", "trace_baseline.csv", "trace_eco.csv", "vehicle.json",
              "sequential_traces.png", "sequential_savings.png"):
        assert (out / "sequential" / f).is_file(), f
    for marker in (out / "udds_baseline", out / "sequential"):
        assert json.loads((marker / ".hevptm" / "run.json").read_text())["complete"]


def test_udds_baseline_as_printed(demo):
    """README "Baselines and fuel economy", UDDS row."""
    s = json.loads((demo[0] / "udds_baseline" / "summary.json").read_text())
    assert printed(s["fuel_g"], 1) == "353.0"
    assert printed(s["soc_end_pct"], 2) == "59.87"
    assert printed(s["energy_equiv_mj"], 2) == "15.05"
    assert printed(s["fuel_economy_mpg"], 1) == "59.5"
    assert printed(s["ac_energy_mj"], 2) == "2.09"


# README "The main study": case -> fuel [g], SOC end [%], equivalent energy [MJ], A/C [MJ], mean cabin [°C],
# energy saving [%], saving with the SOC at the trip's marginal value [%]
MAIN_STUDY = {
    "baseline": ("102.7", "55.12", "4.712", "0.573", "26.42", "0.0", "0.0"),
    "speed": ("82.3", "53.99", "3.923", "0.582", "26.41", "16.7", "16.4"),
    "speed_cooling": ("80.1", "53.98", "3.828", "0.523", "26.73", "18.8", "18.6"),
    "sequential": ("86.0", "59.91", "3.670", "0.523", "26.73", "22.1", "22.4"),
}


def test_main_study_table_as_printed(demo):
    out = demo[0]
    assert tuple(MAIN_STUDY) == tuple(CASES)
    base = _case(out, "baseline")
    for name, row in MAIN_STUDY.items():
        s = _case(out, name)
        saving = 100.0 * (1 - s["energy_equiv_mj"] / base["energy_equiv_mj"])
        marginal = 100.0 * (1 - s["energy_marginal_mj"] / base["energy_marginal_mj"])
        got = (printed(s["fuel_g"], 1), printed(s["soc_end_pct"], 2), printed(s["energy_equiv_mj"], 3),
               printed(s["ac_energy_mj"], 3), printed(s["mean_cabin_c"], 2), printed(saving, 1),
               printed(marginal, 1))
        assert got == row, name
        assert s["feasible"]
    summary = json.loads((out / "sequential" / "summary.json").read_text())
    assert summary["energy_saving_pct"]["speed"] == pytest.approx(
        100.0 * (1 - _case(out, "speed")["energy_equiv_mj"] / base["energy_equiv_mj"]), rel=1e-12)


def test_sequential_increments_on_the_sumo_traces(demo):
    """Eco-cooling adds 2.0 points, the DP split 3.3 (22.11 - 18.76 %; the README's text says 3.4); the DP
    ends at its terminal condition, the rule 6.0 points low; the
    main study's eco vehicle crosses no red light, nor does its twin."""
    out = demo[0]
    summary = json.loads((out / "sequential" / "summary.json").read_text())
    assert printed(summary["eco_cooling_increment_pct"], 1) == "2.0"
    assert printed(summary["power_split_increment_pct"], 1) == "3.3"
    assert abs(_case(out, "sequential")["soc_end_pct"] - 60.0) <= 0.1
    assert printed(60.0 - _case(out, "speed_cooling")["soc_end_pct"], 1) == "6.0"
    vehicle = summary["vehicle"]
    assert vehicle["sumo_seed"] == 1 and vehicle["release_s"] == 600.0 and vehicle["lane"] == 0
    assert vehicle["eco_red_crossings"] == 0 and vehicle["baseline_red_crossings"] == 0
    assert vehicle == json.loads((out / "sequential" / "vehicle.json").read_text())


def test_physical_battery_column_of_the_first_two_cases(demo):
    """The physical-battery column of the main study for the cases that are plant runs of the saved
    traces (the A/C and power-split cases need the H-MPC again and are not repeated here)."""
    d = demo[0] / "sequential"
    base = io.read_csv(d / "trace_baseline.csv", "saved trace", exact=True)
    eco = io.read_csv(d / "trace_eco.csv", "saved trace", exact=True)
    sc = load_scenario(battery="physical")
    rows = {}
    for name, trace in (("baseline", base), ("speed", eco)):
        rows[name] = simulate(trace, ConstantSetpointAC.from_scenario(sc), RuleBasedSplit.from_scenario(sc), sc).summary
    got = {n: (printed(s["fuel_g"], 1), printed(s["soc_end_pct"], 2), printed(s["energy_equiv_mj"], 3))
           for n, s in rows.items()}
    assert got == {"baseline": ("103.6", "55.09", "4.828"), "speed": ("88.6", "54.19", "4.264")}
    saving = 100.0 * (1 - rows["speed"]["energy_equiv_mj"] / rows["baseline"]["energy_equiv_mj"])
    assert printed(saving, 1) == "11.7"


def test_replayed_ac_and_files_of_every_case(demo):
    out = demo[0] / "sequential"
    table = pd.read_csv(out / "stages.csv")
    assert list(table["case"]) == list(CASES)
    for c in CASES:
        assert (out / "cases" / c / "summary.json").exists() and (out / "cases" / c / "timeseries.csv").exists()
    assert (out / "sequential_traces.png").stat().st_size > 1000
    assert (out / "sequential_savings.png").stat().st_size > 1000
    assert json.loads((out / "summary.json").read_text())["energy_saving_pct"]["baseline"] == 0.0
    # the DP case replays the H-MPC's A/C: same cabin, same A/C power
    seq = pd.read_csv(out / "cases" / "sequential" / "timeseries.csv")
    cool = pd.read_csv(out / "cases" / "speed_cooling" / "timeseries.csv")
    pd.testing.assert_series_equal(seq["t_cab_c"], cool["t_cab_c"], rtol=1e-6)


def test_rerun_resumes_without_recomputing(demo, capsys):
    out = demo[0] / "sequential"
    before = json.loads((out / "summary.json").read_text())
    base = io.read_csv(out / "trace_baseline.csv", "saved trace", exact=True)
    eco = io.read_csv(out / "trace_eco.csv", "saved trace", exact=True)
    s2 = run_sequential(base, eco, out, SC, progress=True, info=before["vehicle"])
    assert capsys.readouterr().out.count("loaded from") == len(CASES)
    assert s2["energy_saving_pct"] == before["energy_saving_pct"]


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
