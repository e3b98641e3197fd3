"""The README's marked result tables against the numbers of the last full ``hevptm reproduce`` run."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from hevptm.studies import reproduce
from hevptm.studies import reproduce_readme as rr

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
NUMBERS_FULL = ROOT / "data" / "reproduce" / "numbers-full.json"
OUTPUTS = ROOT / "tests" / "reproduce_outputs"

TABLE = """text before
<!-- numbers: key demo.{row}.{col}; rows a - b; cols - x y/z -->
| name | x | y → z |
|---|---|---|
| A | 1.25 | 2.0 → −0.40 |
| skipped | 9 | 9 → 9 |
| B | +3 | 24.3 [21.4] |
after
"""


def test_matching_figures_pass_and_each_one_is_held_to_half_its_last_digit():
    numbers = {"demo.a.x": 1.2549, "demo.a.y": 1.951, "demo.a.z": -0.404, "demo.b.x": 3.4, "demo.b.y": 24.26,
               "demo.b.z": 21.35}
    assert rr.check(TABLE, numbers) == []
    # just beyond half a unit of the last printed digit, in either direction
    for key, bad in (("demo.a.x", 1.2551), ("demo.a.z", -0.3949), ("demo.b.x", 3.51), ("demo.b.y", 24.36),
                     ("demo.b.z", 21.34)):
        problems = rr.check(TABLE, dict(numbers, **{key: bad}))
        assert len(problems) == 1 and key in problems[0], (key, problems)


def test_a_missing_key_and_a_cell_with_other_numbers_are_reported():
    numbers = {"demo.a.x": 1.25, "demo.a.y": 2.0, "demo.a.z": -0.4, "demo.b.x": 3.0}
    problems = rr.check(TABLE, numbers)
    # row b: y/z expects two numbers and finds two (24.3, 21.4), neither of them in numbers
    assert any("demo.b.y is not in numbers.json" in p for p in problems)
    assert any("demo.b.z is not in numbers.json" in p for p in problems)
    one = TABLE.replace("24.3 [21.4]", "24.3")
    assert any("2 numbers (y/z) expected, 1 printed" in p for p in rr.check(one, numbers))


def test_malformed_markers_are_refused_naming_the_line():
    with pytest.raises(rr.MarkError, match="line 2: rows names 3 rows, the table has 2"):
        rr.marked_tables(TABLE.replace("| skipped | 9 | 9 → 9 |\n", ""))
    with pytest.raises(rr.MarkError, match="cols names 3 columns, the table has 4"):
        rr.marked_tables(TABLE.replace("| name | x | y → z |", "| name | x | y → z | w |"))
    with pytest.raises(rr.MarkError, match="not followed by a table"):
        rr.marked_tables("<!-- numbers: key k; rows a; cols x -->\n\nno table\n")
    with pytest.raises(rr.MarkError, match="needs `key TEMPLATE"):
        rr.marked_tables("<!-- numbers: key k; rows a -->\n| x |\n|---|\n| 1 |\n")


def test_rewrite_prints_the_figures_at_the_printed_precision_and_then_checks_clean():
    numbers = {"demo.a.x": 1.2049, "demo.a.y": 2.96, "demo.a.z": -0.444, "demo.b.x": 7.6, "demo.b.y": 25.04,
               "demo.b.z": 22.0}
    new = rr.rewrite(TABLE, numbers)
    assert "| A | 1.20 | 3.0 → −0.44 |" in new
    assert "| B | +8 | 25.0 [22.0] |" in new
    assert "| skipped | 9 | 9 → 9 |" in new and new.startswith("text before") and new.endswith("after\n")
    assert rr.check(new, numbers) == []


def test_the_readme_tables_agree_with_the_last_full_run():
    """Every marked table of the README prints the figures of data/reproduce/numbers-full.json (the
    last `hevptm reproduce --profile full`) to its printed precision."""
    doc = json.loads(NUMBERS_FULL.read_text(encoding="utf-8"))
    assert doc["profile"] == "full"
    text = README.read_text(encoding="utf-8")
    tables = rr.marked_tables(text)
    marked = {t.key.split(".")[0] for t in tables}
    # the tables covered so far stay covered
    assert {"baseline", "main", "joint", "information", "corridor", "sweep", "solvers", "attribution",
            "cabin_preview", "reference", "ranges", "cabin"} <= marked, marked
    assert rr.check(text, doc["numbers"], runs=doc["runs"]) == []
    # the marked figures of runs not in it are runs of the full profile: its next run prints them
    full = {r.unit for r in reproduce.load_profiles()["full"]}
    assert set(rr.pending(text, doc["runs"])) <= full


def _formats() -> dict:
    return yaml.safe_load((OUTPUTS / "formats.yaml").read_text(encoding="utf-8"))


def _extract(f: dict) -> dict:
    ex = reproduce.registry()[f["study"]].extract
    return {k: v for d in f["dirs"] for k, v in ex(OUTPUTS / d).items()}


def _alike(rest: str, patterns) -> str:
    for pat in patterns or ():
        rest = re.sub(pat, "<row>", rest)
    return rest


def test_every_marked_key_of_a_pending_run_is_one_its_study_gives_on_real_output_files():
    """A marked figure of a run the committed full numbers do not hold yet must name a key that the
    study's extractor gives on real output files of that run's format (tests/reproduce_outputs/,
    formats.yaml), so that the rewrite after the next full run fills it; every marked cell holds as
    many figures as its column names.  (Blank cells and dashes name figures that must be absent:
    checked once the run is measured.)"""
    doc = json.loads(NUMBERS_FULL.read_text(encoding="utf-8"))
    text = README.read_text(encoding="utf-8")
    assert [p for p in rr.check(text, {}) if " expected, " in p] == []
    full = {r.unit for r in reproduce.load_profiles()["full"]}
    keys: dict = {}    # study/run -> the keys (rows made alike) of its format's files
    alike: dict = {}   # study/run -> the patterns that make rows alike
    for f in _formats().values():
        for run in f["runs"]:
            unit = f"{f['study']}/{run}"
            assert unit in full, unit
            keys.setdefault(unit, set()).update(_alike(k, f.get("rows_alike")) for k in _extract(f))
            alike.setdefault(unit, []).extend(f.get("rows_alike") or ())
    unresolved, checked = [], 0
    for line, key, printed in rr.marked_keys(text):
        study, run, rest = key.split(".", 2)
        unit = f"{study}/{run}"
        assert unit in full, (line, key)
        if unit in doc["runs"] or not printed:
            continue
        assert unit in keys, (line, key, "no output files of its format in tests/reproduce_outputs/")
        checked += 1
        if _alike(rest, alike[unit]) not in keys[unit]:
            unresolved.append(f"README line {line}: {key}")
    assert unresolved == []
    if not rr.pending(text, doc["runs"]):
        pytest.skip("every marked run is in data/reproduce/numbers-full.json (checked against it above)")
    assert checked > 0


def test_the_marked_tables_agree_with_the_real_runs_their_figures_were_entered_from():
    """Where the README's figures of a pending run were entered from the output files kept in
    tests/reproduce_outputs/ (the same command, before the full profile ran it), the marked cells print
    them: the mapping of cells to keys is right, not only the keys.  (Once numbers-full.json holds the
    run, the README prints its figures instead, checked above.)"""
    doc = json.loads(NUMBERS_FULL.read_text(encoding="utf-8"))
    text = README.read_text(encoding="utf-8")
    entered = [f for f in _formats().values()
               if f.get("entered_as") and f"{f['study']}/{f['entered_as']}" not in doc["runs"]]
    if not entered:
        pytest.skip("the runs these files stand for are all in data/reproduce/numbers-full.json")
    n = 0
    for f in entered:
        prefix = f"{f['study']}.{f['entered_as']}."
        numbers = {prefix + k: v for k, v in _extract(f).items()}
        assert rr.check(text, numbers, runs=[f"{f['study']}/{f['entered_as']}"]) == [], f["source"]
        n += sum(1 for _, key, printed in rr.marked_keys(text) if printed and key.startswith(prefix))
    assert n > 100


def _reproduce_dir(root: Path, runs: dict) -> Path:
    """A run directory of `hevptm reproduce --profile full` holding the given runs (study/run -> a
    folder of tests/reproduce_outputs/), each recorded with the figures the extractor gives on it."""
    (root / ".hevptm").mkdir(parents=True)
    (root / ".hevptm" / "run.json").write_text(json.dumps({"format": 1, "command": "reproduce", "complete": True,
                                                            "arguments": {"profile": "full"}}))
    for unit, folder in runs.items():
        shutil.copytree(OUTPUTS / folder, root / unit)
        numbers = reproduce.registry()[unit.split("/")[0]].extract(root / unit)
        (root / "units" / unit).parent.mkdir(parents=True, exist_ok=True)
        (root / "units" / f"{unit}.json").write_text(json.dumps({"numbers": numbers, "command": "hevptm ..."}))
        (root / "units" / f"{unit}.timings.json").write_text(json.dumps({"wall_s": 1.0}))
    return root


def test_the_numbers_are_read_again_from_a_reproduce_run_directory_and_a_changed_run_is_refused(tmp_path):
    """`reproduce_readme README DIR --write-numbers FILE` (reproduce_readme.renumber): the figures of every
    finished run of the profile, by the present extractors, the others listed as missing; a run whose
    files no longer give the figures it recorded is refused in one line."""
    d = _reproduce_dir(tmp_path / "full", {"information/levels-twins": "information",
                                            "solvers/all-eq3": "solvers-eq3"})
    doc = rr.renumber(d)
    assert doc["profile"] == "full" and doc["runs"] == ["information/levels-twins", "solvers/all-eq3"]
    assert "main/eq3" in doc["missing"] and len(doc["missing"]) == len(reproduce.load_profiles()["full"]) - 2
    assert doc["numbers"]["information.levels-twins.ideal_full.mean_saving_pct"] == pytest.approx(24.269, abs=1e-3)
    assert doc["numbers"]["solvers.all-eq3.speed.eq._4_fit_paper_v_p_=_d_t_arr_nlp.ipopt-casadi.iterations"] == 18
    f = tmp_path / "numbers.json"
    r = subprocess.run([sys.executable, "-m", "hevptm.studies.reproduce_readme", str(README), str(d),
                        "--write-numbers", str(f)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0 and json.loads(f.read_text()) == doc   # the README prints these two runs' figures
    assert "pending (runs not in numbers.json" in r.stderr and "information/levels-twins" not in r.stderr
    ranges = d / "information" / "levels-twins" / "ranges.csv"
    ranges.write_text(ranges.read_text().replace("24.269", "25.269", 1))
    with pytest.raises(reproduce.ReproduceError, match="levels-twins: its files give other figures than it recorded"):
        rr.renumber(d)
    r = subprocess.run([sys.executable, "-m", "hevptm.studies.reproduce_readme", str(README), str(d)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0 and "give other figures" in r.stderr
    with pytest.raises(reproduce.ReproduceError, match="not a run directory of hevptm reproduce"):
        rr.renumber(tmp_path)


DASHED = """<!-- numbers: key demo.{row}.{col}; rows a b; cols - x/y/z -->
| name | x / y / z |
|---|---|
| A | +0.09 / — / -0.54 |
| B | +0.10 / 0.20 / — |
"""


def test_a_lone_dash_is_a_figure_that_must_be_absent_and_the_rewrite_fills_it_like_its_column():
    numbers = {"demo.a.x": 0.09, "demo.a.z": -0.54, "demo.b.x": 0.1, "demo.b.y": 0.2}
    assert rr.check(DASHED, numbers) == []
    problems = rr.check(DASHED, dict(numbers, **{"demo.a.y": 0.333}))
    assert len(problems) == 1 and "demo.a.y is printed —, numbers.json 0.333" in problems[0]
    new = rr.rewrite(DASHED, dict(numbers, **{"demo.a.y": 0.333, "demo.b.z": -1.0}))
    assert "| A | +0.09 / 0.33 / -0.54 |" in new and "| B | +0.10 / 0.20 / -1.00 |" in new
    # a range's dash between numbers is not a lone dash: one figure per number
    ranged = "<!-- numbers: key k.{row}.{col}; rows a; cols - x -->\n| n | x |\n|---|---|\n| A | 3.0–3.8 |\n"
    assert len(rr.check(ranged, {"k.a.x": 3.0})) == 1


def test_figures_of_runs_not_in_numbers_json_are_pending_not_checked_and_not_rewritten():
    text = """<!-- numbers: key demo.{row}.{col}; rows one.a two.a; cols - x -->
| name | x |
|---|---|
| A | 1.0 |
| B | 2.0 |
"""
    numbers = {"demo.one.a.x": 1.04, "demo.two.a.x": 9.0}
    assert len(rr.check(text, numbers)) == 1
    assert rr.check(text, numbers, runs=["demo/one"]) == []
    assert rr.pending(text, ["demo/one"]) == {"demo/two": 1}
    assert "| B | 2.0 |" in rr.rewrite(text, numbers, runs=["demo/one"])
    assert "| B | 9.0 |" in rr.rewrite(text, numbers)
    assert rr.marked_keys(text) == [(4, "demo.one.a.x", True), (5, "demo.two.a.x", True)]


def test_a_table_of_dashes_is_filled_at_the_decimals_its_marker_names():
    text = """<!-- numbers: key demo.{row}.{col}; rows a b; cols - x:1/y:1 z:+1 n:0 -->
| name | x [y] | z | n |
|---|---|---|---|
| A | — [—] | — | — |
| B | — [—] | — | — |
"""
    numbers = {"demo.a.x": 24.27, "demo.a.y": -0.04, "demo.a.z": 3.35, "demo.a.n": 0,
               "demo.b.x": -3.26, "demo.b.y": 7.0, "demo.b.z": -0.26, "demo.b.n": 11}
    assert rr.check(text, {}) == []   # no figure yet: the dashes agree
    assert len(rr.check(text, numbers)) == 8
    new = rr.rewrite(text, numbers)
    assert "| A | 24.3 [0.0] | +3.4 | 0 |" in new and "| B | -3.3 [7.0] | -0.3 | 11 |" in new
    assert rr.check(new, numbers) == []
    assert {k for _, k, expected in rr.marked_keys(text) if expected} == set(numbers)  # dashes to be filled
    with pytest.raises(rr.MarkError, match="a name is KEY or KEY:N or KEY:\\+N"):
        rr.check(text.replace("n:0", "n:x"), {})
