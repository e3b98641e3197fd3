"""`hevptm reproduce --profile quick`, run once through the installed console script: every study of
the profile as a unit, report.md and numbers.json, the figures against ranges the studies must meet,
the runs shared with the full profile against the README, resume, and bad input.

One run of the quick profile serves every assertion of this module.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from hevptm.studies import reproduce
from hevptm.studies import reproduce_readme as rr
from hevptm.studies.cli import command_options

HEVPTM = Path(sys.executable).with_name("hevptm")  # the console script of the environment running the tests
ROOT = Path(__file__).resolve().parents[1]
PROFILES = reproduce.load_profiles(options_of=command_options)


def _hevptm(*argv, timeout=3600):
    return subprocess.run([str(HEVPTM), *map(str, argv)], capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    assert HEVPTM.is_file(), f"no console script {HEVPTM}: install the project (make venv)"
    out = tmp_path_factory.mktemp("reproduce") / "quick"
    run = _hevptm("reproduce", "--profile", "quick", "--workers", "1", "--out", out)
    assert run.returncode == 0, run.stderr[-3000:]
    doc = json.loads((out / "numbers.json").read_text())
    return out, doc, run.stdout


def test_every_run_of_the_profile_is_a_finished_unit(quick):
    out, doc, stdout = quick
    units = sorted(r.unit for r in PROFILES["quick"])
    assert doc["profile"] == "quick" and doc["missing"] == [] and doc["runs"] == units
    # every registered study has a run in the full profile; the quick profile runs those of them whose
    # smallest run fits in it (the others are named in the profiles file's header)
    assert {r.study for r in PROFILES["full"]} == set(reproduce.registry())
    assert {r.study for r in PROFILES["quick"]} <= set(reproduce.registry())
    assert {"information", "cabin_preview"} <= {r.study for r in PROFILES["quick"]}
    recorded = json.loads((out / ".hevptm" / "units.json").read_text())
    assert sorted(recorded) == units
    for u in units:
        marker = json.loads((out / u / ".hevptm" / "run.json").read_text())
        assert marker["complete"], u
    assert f"reproduce (quick: {len(units)} runs" in stdout


def test_the_report_names_command_key_machine_and_load_of_every_run(quick):
    out, doc, _ = quick
    report = (out / "report.md").read_text()
    assert report.startswith("# hevptm reproduce: profile `quick`")
    for r in PROFILES["quick"]:
        marker = json.loads((out / r.unit / ".hevptm" / "run.json").read_text())
        rec = json.loads((out / "units" / f"{r.unit}.json").read_text())
        assert rec["config_key"] == marker["key"], r.unit
        assert f"Configuration key: `{marker['key']}`" in report, r.unit
        assert f"Command: `{rec['command']}`" in report, r.unit
        assert rec["command"].startswith(f"hevptm {r.command} ") and f"--out {out / r.unit}" in rec["command"]
    assert "load average" in report and "Machine:" in report
    # the studies' own tables and figures are in it
    for table in ("stages.md", "ranges.md", "table.md", "comparison.md"):
        assert f"/{table}`:" in report, table
    assert "![main/eq3/sequential_savings.png](main/eq3/sequential_savings.png)" in report
    timings = json.loads((out / "timings.json").read_text())
    assert set(timings["runs"]) == set(doc["runs"])
    assert all(t["wall_s"] > 0 and len(t["load_before"]) == 3 for t in timings["runs"].values())


def test_the_runs_shared_with_the_full_profile_agree_with_the_readme(quick):
    """The baselines and the main study are the same commands in both profiles: the README's marked
    tables of them must print what the present code computes."""
    _, doc, _ = quick
    full = {r.unit: r.options for r in PROFILES["full"]}
    shared = {r.unit for r in PROFILES["quick"] if full.get(r.unit) == r.options}
    assert {"baseline/udds-eq3", "baseline/hwfet-eq3", "main/eq3", "main/physical"} <= shared
    text = (ROOT / "README.md").read_text()
    tables = [t for t in rr.marked_tables(text) if t.key.split(".")[0] in {u.split("/")[0] for u in shared}]
    assert tables
    prefixes = tuple(u.replace("/", ".") + "." for u in shared)
    numbers = {k: v for k, v in doc["numbers"].items() if k.startswith(prefixes)}
    # the other marked tables print runs of other sizes (or not in the quick profile): left to
    # tests/test_reproduce_readme.py
    problems = [p for p in rr.check(text, numbers) if any(f": {pre}" in p for pre in prefixes)]
    assert problems == []
    assert any(p.startswith(prefixes) for p in numbers)


def test_quick_figures_within_the_ranges_the_studies_must_meet(quick):
    n = quick[1]["numbers"]
    # Main study (eq3 and physical): each stage adds a saving (the paper's shape; README: +2.0 and +3.3 points
    # on eq3), and the eco speed alone saves more than 5 % (README 16.7 % / 11.7 %).
    for b in ("eq3", "physical"):
        assert n[f"main.{b}.speed.energy_saving_pct"] > 5.0
        assert n[f"main.{b}.speed_cooling.energy_saving_pct"] > n[f"main.{b}.speed.energy_saving_pct"]
        assert n[f"main.{b}.sequential.energy_saving_pct"] > n[f"main.{b}.speed_cooling.energy_saving_pct"]
    # Eco-cooling: the H-MPC needs less A/C energy than the constant set-point on the same trace, with no
    # failed solve, and keeps the mean cabin temperature after the cool-down within the comfort band
    # (T_UL 27 °C, data/scenario.yaml).
    assert n["cabin.hmpc.ac_energy_saving_pct"] > 0.0
    assert n["cabin.hmpc.failed_solves"] == 0
    assert 22.0 <= n["cabin.hmpc.mean_cabin_after_cooldown_c"] <= 27.0
    # Corridor, isolated design, one batch of 4 (seed 0): every vehicle saves against its twin (README: none
    # of 50 is worse, the lowest saves 7.2 %) and none crosses on red.
    assert n["corridor.isolated.vehicles"] == 4
    assert n["corridor.isolated.n_negative"] == 0 and n["corridor.isolated.min_saving_pct"] > 0.0
    assert n["corridor.isolated.mean_saving_pct"] > 5.0
    assert n["corridor.isolated.eco_red_crossings"] == 0
    # Ranges: no red crossing and no failed vehicle anywhere; human twins (who dawdle) lose more than ideal
    # ones at the same range, and a longer range saves at least as much (README: 8.9 → 22.8 % ideal,
    # 32.6 → 43.1 % human from 200 to 500 m).
    for tw in ("ideal", "human"):
        for rng in ("200m", "500m"):
            assert n[f"ranges.ideal-human.{tw}_{rng}.eco_red_crossings"] == 0
            assert n[f"ranges.ideal-human.{tw}_{rng}.failed_vehicles"] == 0
        assert n[f"ranges.ideal-human.{tw}_500m.mean_saving_pct"] >= n[f"ranges.ideal-human.{tw}_200m.mean_saving_pct"]
    for rng in ("200m", "500m"):
        assert n[f"ranges.ideal-human.human_{rng}.mean_saving_pct"] > n[f"ranges.ideal-human.ideal_{rng}.mean_saving_pct"]
    # Sweep: 2 ranges x 2 seeds x 1 vehicle, none failed; the interval holds the mean.
    sweep = {k.split(".")[2] for k in n if k.startswith("sweep.comm_range.")}
    assert len(sweep) == 2
    for sc in sweep:
        p = f"sweep.comm_range.{sc}."
        assert n[p + "vehicles"] == 2 and n[p + "seeds"] == 2 and n[p + "failed_vehicles"] == 0
        assert n[p + "mean_saving_ci95_lo_pct"] <= n[p + "mean_saving_pct"] <= n[p + "mean_saving_ci95_hi_pct"]
    # Solvers on UDDS 0-400 s: the finest DP is the reference (0 %); no split is more than its grid error below
    # it (README: ECMS -0.001 %, the convex split -0.003 %), and the rule costs more than it.
    split = {k: v for k, v in n.items() if k.startswith("solvers.all-eq3.split.") and k.endswith(".vs_dp_pct")}
    assert len(split) >= 8
    assert min(split.values()) > -0.05
    assert n["solvers.all-eq3.split.rule-based_load_leveling.numpy.vs_dp_pct"] > 1.0
    # Joint on UDDS 0-100 s: the returned plan is never worse than the sequential chain (it is one of its
    # candidates), and its replay is admissible.
    assert n["joint.udds-100s.eq3.joint_energy_mj"] <= n["joint.udds-100s.eq3.sequential_energy_mj"] * (1 + 1e-9)
    assert n["joint.udds-100s.eq3.sequential_gap_pct"] >= -1e-7
    assert n["joint.udds-100s.eq3.joint_replay_ok"] is True
    # Information levels, the first vehicle against ideal twins (seed 0, 500 m): with full information it
    # saves against its twin (README, 50 vehicles: none worse, the lowest 7.2 %) and more than without V2I
    # (README: 24.3 % against 7.5 % on average; this vehicle 31.2 % against 13.8 % on 20 Dec 2026), and no eco
    # vehicle crosses on red at either level.
    p = "information.ideal-none-full."
    for info in ("none", "full"):
        assert n[p + f"ideal_{info}.vehicles"] == 1 and n[p + f"ideal_{info}.failed_vehicles"] == 0
        assert n[p + f"ideal_{info}.eco_red_crossings"] == 0
    assert n[p + "ideal_full.mean_saving_pct"] > 5.0
    assert n[p + "ideal_full.mean_saving_pct"] > n[p + "ideal_none.mean_saving_pct"]
    # The preview curve on UDDS 0-125 s: every H-MPC run, with any preview or none, needs less A/C energy than
    # the PI (README, whole UDDS: 10.7-12.7 %), without a failed solve, the cabin after the cool-down kept
    # below T_UL (27 °C, data/scenario.yaml).
    runs = {k.split(".")[2] for k in n if k.startswith("cabin_preview.udds-125s.h-mpc")}
    assert len(runs) == 9
    for r in runs:
        q = f"cabin_preview.udds-125s.{r}."
        assert n[q + "ac_energy_saving_pct"] > 0.0 and n[q + "failed_solves"] == 0
        assert n[q + "mean_cabin_after_cooldown_c"] <= 27.0


def test_a_rerun_reuses_every_unit_and_writes_the_same_numbers(quick):
    out, doc, _ = quick
    before = (out / "numbers.json").read_bytes()
    run = _hevptm("reproduce", "--profile", "quick", "--workers", "1", "--out", out, timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    assert run.stdout.count(" reused") == len(doc["runs"]), run.stdout
    assert (out / "numbers.json").read_bytes() == before


def test_bad_input_is_one_line(quick, tmp_path):
    out = quick[0]
    r = _hevptm("reproduce", "--profile", "quick", "--only", "nonsense", "--out", tmp_path / "x", timeout=120)
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0
    assert "--only nonsense: not a study of profile quick" in r.stderr
    r = _hevptm("reproduce", "--profile", "full", "--out", out, timeout=120)  # another profile into the quick dir
    assert r.returncode == 2 and "profile: 'quick' there, 'full' here" in r.stderr.replace('"', "'"), r.stderr


@pytest.mark.parametrize("text, message", [
    ("quick:\n  nosuch:\n    a: {}\n", "quick.nosuch: unknown study"),
    ("quick:\n  baseline:\n    a:\n      cycle: udds\n", "quick.baseline.a.cycle: expected {value, unit, source}"),
    ("quick:\n  baseline:\n    a:\n      cyc: {value: udds, unit: '-', source: x}\n",
     "`hevptm simulate` has no option --cyc"),
    ("quick:\n  baseline:\n    a:\n      out: {value: x, unit: '-', source: x}\n", "set by hevptm reproduce"),
    ("quick:\n  baseline:\n    a.b: {}\n", "a run's name may hold"),
    ("slow: {}\n", "expected the profiles ['quick', 'full']"),
    ("quick:\n  baseline:\n    a:\n      cycle: {value: data/nosuch.csv, unit: '-', source: x}\n",
     "data/nosuch.csv is not a file of the data directory"),
])
def test_malformed_profiles_are_refused_naming_the_field(tmp_path, text, message):
    f = tmp_path / "profiles.yaml"
    f.write_text(text)
    with pytest.raises(reproduce.ReproduceError, match=None) as exc:
        reproduce.load_profiles(f, options_of=command_options)
    assert message in str(exc.value)
