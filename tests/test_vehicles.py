"""Plants built from FASTSim vehicles (formulations/vehicles.py): the Prius reproduces the reference
plant, other hybrids stay near FASTSim's own simulation, bad files are refused naming the field."""

from __future__ import annotations

import io
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from hevptm.formulations.cycles import load_trace
from hevptm.formulations.params import ParameterError
from hevptm.formulations.scenario import load_scenario
from hevptm.formulations.vehicles import VehicleError, catalog, load_vehicle
from hevptm.control.baseline import ConstantSetpointAC, RuleBasedSplit
from hevptm.sim.simulate import simulate

DATA = Path(__file__).resolve().parents[1] / "data" / "vehicles"
SECTIONS = ("vehicle", "engine", "motor", "battery", "accounting")


def _run(sc, cycle="udds", ac=True):
    return simulate(load_trace(cycle), ConstantSetpointAC.from_scenario(sc) if ac else None,
                    RuleBasedSplit.from_scenario(sc), sc).summary


def test_prius_from_its_fastsim_file_reproduces_the_reference_plant():
    ref, fs = _run(load_scenario()), _run(load_scenario(vehicle="prius"))
    for key in ("fuel_g", "energy_equiv_mj"):
        assert fs[key] == pytest.approx(ref[key], rel=0.01)
    assert fs["battery"] == "eq3"


@pytest.mark.parametrize("name", list(catalog()))
def test_every_value_of_every_vehicle_has_a_source(name):
    b = load_vehicle(name)
    for section in SECTIONS:
        part = getattr(b.plant, section)
        missing = [f for f in type(part).__dataclass_fields__ if f"{section}.{f}" not in b.provenance]
        assert missing == [], f"{name}: {section} fields without a source"
    assert 0.0 < b.fit["engine_fuel_max_rel_err"] < 0.05
    assert b.fit["engine_peak_eff_fit"] <= b.fit["engine_peak_eff_curve"] + 1e-9
    assert b.plant.battery_model == ("eq3" if name == "prius" else "physical")


def test_eq3_is_refused_for_another_vehicle():
    with pytest.raises(ParameterError, match=r"^--battery eq3: Eq\. \(3\) is identified on the Prius, not on "
                                             r"2016 FORD C-MAX HEV; use --battery physical$"):
        load_scenario("eq3", vehicle="cmax")
    assert load_scenario("physical", vehicle="prius").plant.battery_model == "physical"


def _fastsim_reference() -> pd.DataFrame:
    return pd.read_csv(DATA / "fastsim_reference.csv", comment="#")


def test_hybrids_stay_near_fastsims_own_simulation():
    """A/C off, FASTSim with the plant's auxiliary load; both SOC-corrected by the plant's accounting."""
    ref = _fastsim_reference()
    ref = ref[(ref["aux"] == "plant") & (ref["vehicle"] != "prius")]
    assert len(set(ref["vehicle"])) >= 3 and set(ref["cycle"]) == {"udds", "hwfet"}
    diffs = {}
    for r in ref.itertuples():
        sc = load_scenario(vehicle=r.vehicle)
        ours = _run(sc, r.cycle, ac=False)
        acc = sc.plant.accounting
        fastsim_mj = r.fuel_mj + r.battery_mj / (acc.eta_engine_ref * acc.eta_engine_to_battery)
        assert ours["distance_m"] == pytest.approx(r.distance_m, rel=1e-3)
        diffs[(r.vehicle, r.cycle)] = ours["energy_equiv_mj"] / fastsim_mj - 1.0
    assert max(abs(d) for d in diffs.values()) < 0.10, diffs


# ------------------------------------------------------------------------------ bad input
def _f3(tmp_path, edit) -> Path:
    doc = yaml.safe_load((DATA / "2016_TOYOTA_Prius_Two.yaml").read_text())
    edit(doc)
    f = tmp_path / "veh.yaml"
    f.write_text(yaml.safe_dump(doc))
    return f


@pytest.mark.parametrize("edit, msg", [
    (lambda d: d["chassis"].pop("drag_coef"), "field chassis.drag_coef is missing"),
    (lambda d: d["chassis"].update(drag_coef=5.0), r"chassis.drag_coef = 5.0 - is outside|chassis.drag_coef = 5.0 is outside"),
    (lambda d: d["chassis"].update(drag_coef="high"), "field chassis.drag_coef = 'high' is not a number"),
    (lambda d: d.update(pt_type={"Conv": {}}), r"pt_type is 'Conv'; the plant models hybrids \(pt_type HEV\) only"),
    (lambda d: d["pt_type"]["HEV"]["fc"]["eff_interp_from_pwr_out"]["data"]["values"].pop(),
     "engine curve needs equal lengths"),
    (lambda d: d.update(mass_kilograms=None), "field mass_kilograms is empty"),
])
def test_bad_fastsim3_files_get_one_line_naming_the_field(tmp_path, edit, msg):
    f = _f3(tmp_path, edit)
    with pytest.raises(VehicleError, match=msg) as e:
        load_vehicle(f)
    assert "\n" not in str(e.value)


def test_a_user_fastsim3_file_builds_like_the_catalog_but_without_eq3(tmp_path):
    f = _f3(tmp_path, lambda d: None)
    b, c = load_vehicle(f), load_vehicle("prius")
    assert b.plant.vehicle == c.plant.vehicle and b.plant.motor == c.plant.motor
    assert b.plant.battery_model == "physical"
    assert b.plant.battery.p_dis_max_w == pytest.approx(53000.0 / 0.92)  # 1000 kW in the file: no limit


def test_fastsim2_rows_are_picked_and_checked(tmp_path):
    db = DATA / "FASTSim_py_veh_db_hybrids.csv"
    a, b = load_vehicle(f"{db}@9").plant, load_vehicle("cmax").plant
    assert all(getattr(a, s) == getattr(b, s) for s in SECTIONS) and a.battery_ecm == b.battery_ecm
    with pytest.raises(VehicleError, match=r"holds 6 vehicles; pick one with .*@N"):
        load_vehicle(db)
    with pytest.raises(VehicleError, match="no row with selection 99"):
        load_vehicle(f"{db}@99")
    df = pd.read_csv(db, dtype=str, keep_default_na=False)
    row = df[df["selection"] == "9"].copy()
    for col, val, msg in (("veh_pt_type", "Conv", "veh_pt_type is 'Conv'"),
                          ("fc_eff_type", "H2FC", "fc_eff_type is 'H2FC'"),
                          ("wheel_rr_coef", "", "field wheel_rr_coef is empty"),
                          ("fc_eff_map", "[0.1, 0.2", "field fc_eff_map = '[0.1, 0.2' is not a list")):
        bad = row.copy()
        bad[col] = val
        f = tmp_path / "row.csv"
        buf = io.StringIO()
        bad.to_csv(buf, index=False)
        f.write_text(buf.getvalue())
        with pytest.raises(VehicleError, match=msg.replace("[", r"\[")):
            load_vehicle(f)


def test_unknown_vehicle_is_one_line():
    with pytest.raises(VehicleError, match=r"--vehicle nope: not a vehicle the workbench ships \(prius, "):
        load_vehicle("nope")


def test_cli_lists_and_refuses(tmp_path):
    cmd = [sys.executable, "-m", "hevptm.studies.cli"]
    out = subprocess.run(cmd + ["vehicles"], capture_output=True, text=True, check=True).stdout
    for name in catalog():
        assert f"\n{name} " in "\n" + out
    r = subprocess.run(cmd + ["simulate", "--vehicle", "sonata", "--battery", "eq3", "--out", str(tmp_path / "x")],
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == ["hevptm simulate: error: --battery eq3: Eq. (3) is identified on the "
                                             "Prius, not on 2021 Hyundai Sonata Hybrid Blue; use --battery physical"]
