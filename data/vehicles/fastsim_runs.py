"""FASTSim's own simulation of the shipped hybrids on UDDS and HWFET -> fastsim_reference.csv.

Run it with FASTSim installed in a throwaway environment outside the project (the workbench never
imports FASTSim); the two FASTSim releases are the same package and cannot share one environment,
so run it twice::

    python3 -m venv /tmp/fs3 && /tmp/fs3/bin/pip install fastsim==3.1.0 pyyaml
    python3 -m venv /tmp/fs2 && /tmp/fs2/bin/pip install fastsim==2.1.5
    /tmp/fs3/bin/python data/vehicles/fastsim_runs.py   # the FASTSim 3 vehicle files
    /tmp/fs2/bin/python data/vehicles/fastsim_runs.py   # the FASTSim 2 database rows

Each run replaces its own release's rows of ``fastsim_reference.csv`` (one row per vehicle x
cycle x aux setting).  What is run:

* the vehicle file as shipped here (``catalog.yaml``), with the A/C off: FASTSim 3's cabin, HVAC
  and thermal models are removed (hot engine and battery, no HVAC load: the plant has no engine or
  battery thermal model), FASTSim 2 has none; a battery efficiency tabulated over C-rate and
  temperature (the Sonata's) needs the removed thermal model and is replaced by a constant 0.98
  (the table's value near 1 C at 23-30 degC);
* the cycle FASTSim ships (``udds``, ``hwfet``), no grade;
* the auxiliary load twice: as the file gives it (``aux = file``) and set to the plant's electrical
  auxiliary load (``aux = plant``, ``battery_ecm.aux_w`` of data/battery_ecm.yaml), so that the
  comparison separates the auxiliary-load assumption from the powertrain models;
* SOC-corrected by FASTSim's own charge balance: FASTSim iterates the initial SOC until the final SOC
  equals it (FASTSim 3: ``balance_soc``, allowed 50 iterations; FASTSim 2: ``sim_drive()`` for a
  hybrid); the residual battery energy drawn is reported (``battery_mj``) beside the fuel energy
  (``fuel_mj``).  Where FASTSim 3's balance does not converge, the run starts from the file's SOC
  (``soc_balanced = false``) and the residual is larger; the comparison charges it like the plant's.
"""

from __future__ import annotations

import csv
import os
from pathlib import Path

import fastsim
import yaml

HERE = Path(__file__).resolve().parent
OUT = HERE / "fastsim_reference.csv"
COLUMNS = ["vehicle", "cycle", "aux", "aux_w", "fastsim_version", "fuel_mj", "battery_mj", "distance_m",
           "soc_start", "soc_end", "soc_balanced"]
TEXT_COLUMNS = ("vehicle", "cycle", "aux", "fastsim_version", "soc_balanced")
CYCLES = ("udds", "hwfet")


def _plant_aux_w() -> float:
    doc = yaml.safe_load((HERE.parent / "battery_ecm.yaml").read_text())
    return float(doc["battery_ecm"]["aux_w"]["value"])


def _run_fastsim3(entry: dict, cycle: str, aux_w: float | None) -> dict:
    doc = yaml.safe_load((HERE / entry["file"]).read_text())
    hev = doc["pt_type"]["HEV"]
    doc["cabin"], doc["hvac"] = "None", "None"
    hev["res"]["thrml"], hev["fc"]["thrml"] = "None", "None"
    for key in ("temp_fc_forced_on_kelvin", "temp_fc_allowed_off_kelvin"):
        hev["pt_cntrl"]["RGWDB"][key] = None
    res_eff = hev["res"]["eff_interp"]
    if not (isinstance(res_eff, dict) and "Constant" in res_eff):  # a C-rate x temperature table needs a temperature
        hev["res"]["eff_interp"] = {"Constant": 0.98}
    if aux_w is not None:
        doc["pwr_aux_base_watts"] = aux_w
    hev["sim_params"]["soc_balance_iter_err"] = 50  # FASTSim's default 5 iterations do not balance every run
    balanced = True
    try:
        sd = fastsim.SimDrive(fastsim.Vehicle.from_yaml(yaml.safe_dump(doc)), fastsim.Cycle.from_resource(f"{cycle}.csv"))
        sd.walk()
    except RuntimeError as exc:  # the balance does not converge: one run from the file's SOC, residual reported
        if "SOC balancing" not in str(exc):
            raise
        hev["sim_params"]["balance_soc"], balanced = False, False
        sd = fastsim.SimDrive(fastsim.Vehicle.from_yaml(yaml.safe_dump(doc)), fastsim.Cycle.from_resource(f"{cycle}.csv"))
        sd.walk()
    d = sd.to_dict()
    h = d["veh"]["pt_type"]["HEV"]
    soc = h["res"]["history"]["soc"]
    return {"aux_w": d["veh"]["pwr_aux_base_watts"], "fuel_mj": h["fc"]["state"]["energy_fuel_joules"] / 1e6,
            "battery_mj": h["res"]["state"]["energy_out_chemical_joules"] / 1e6,
            "distance_m": d["veh"]["state"]["dist_meters"], "soc_start": soc[0], "soc_end": soc[-1],
            "soc_balanced": balanced}


def _run_fastsim2(entry: dict, cycle: str, aux_w: float | None) -> dict:
    veh = fastsim.vehicle.Vehicle.from_vehdb(int(entry["row"]), veh_file=str(HERE / entry["file"]))
    if aux_w is not None:
        veh.aux_kw = aux_w / 1e3
    sd = fastsim.simdrive.SimDrive(fastsim.cycle.Cycle.from_file(cycle), veh)
    sd.sim_drive()
    return {"aux_w": veh.aux_kw * 1e3, "fuel_mj": sd.fuel_kj / 1e3, "battery_mj": sd.ess_dischg_kj / 1e3,
            "distance_m": float(sd.dist_m.sum()), "soc_start": float(sd.soc[0]), "soc_end": float(sd.soc[-1]),
            "soc_balanced": True}


def main() -> None:
    version = fastsim.__version__
    major = int(version.split(".")[0])
    entries = yaml.safe_load((HERE / "catalog.yaml").read_text())["vehicles"]
    mine = {k: e for k, e in entries.items() if (e["file"].endswith(".csv")) == (major == 2)}
    run = _run_fastsim2 if major == 2 else _run_fastsim3
    rows = []
    for key, e in mine.items():
        for cycle in CYCLES:
            for aux, aux_w in (("file", None), ("plant", _plant_aux_w())):
                r = run(e, cycle, aux_w)
                rows.append({"vehicle": key, "cycle": cycle, "aux": aux, "fastsim_version": version, **r})
                print(f"{key:14s} {cycle:6s} aux {aux:5s} fuel {r['fuel_mj']:.3f} MJ", flush=True)
    kept = []
    if OUT.exists():
        with OUT.open() as f:
            kept = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))
                    if int(r["fastsim_version"].split(".")[0]) != major]
    tmp = OUT.with_suffix(".tmp")
    with tmp.open("w", newline="") as f:
        f.write("# FASTSim's own simulation of data/vehicles (A/C off, charge-balanced); written by "
                "data/vehicles/fastsim_runs.py (see its docstring)\n")
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        w.writeheader()
        for r in sorted(kept + rows, key=lambda r: (r["vehicle"], r["cycle"], r["aux"])):
            w.writerow({k: (f"{float(r[k]):.6g}" if k not in TEXT_COLUMNS else str(r[k]).lower())
                        for k in COLUMNS})
    os.replace(tmp, OUT)


if __name__ == "__main__":
    main()
