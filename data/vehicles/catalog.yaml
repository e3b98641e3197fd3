# The hybrids the workbench ships (`hevptm vehicles` lists them; `--vehicle NAME` builds one).
# Each entry names a file copied from FASTSim (see README.md in this folder for how each was
# obtained) and, for a FASTSim 2 database file, the row (`selection`).  `eq3: true` marks the one
# vehicle whose battery the paper's Eq. (3) was identified on (the Prius); every other vehicle runs
# the physical battery.  `reference_fields` are values taken from the reference plant
# (data/prius.yaml) instead of the FASTSim file, each for the reason given in data/prius.yaml.
vehicles:
  prius:
    title: 2016 Toyota Prius Two
    file: 2016_TOYOTA_Prius_Two.yaml
    source: "FASTSim 3.1.0 resource 2016_TOYOTA_Prius_Two.yaml (Vehicle.from_resource(...).to_yaml())"
    eq3: true
    reference_fields: [engine.p_min_on_w, battery.p_dis_max_w, battery.p_chg_max_w]
  sonata:
    title: 2021 Hyundai Sonata Hybrid Blue
    file: 2021_Hyundai_Sonata_Hybrid_Blue_thrml.yaml
    source: "FASTSim 3.1.0 resource 2021_Hyundai_Sonata_Hybrid_Blue_thrml.yaml (Vehicle.from_resource(...).to_yaml())"
    eq3: false
  cmax:
    title: 2016 Ford C-MAX HEV
    file: FASTSim_py_veh_db_hybrids.csv
    row: 9
    source: "FASTSim 2.1.5 resources/FASTSim_py_veh_db.csv, selection 9"
    eq3: false
  optima:
    title: 2016 Kia Optima Hybrid
    file: FASTSim_py_veh_db_hybrids.csv
    row: 10
    source: "FASTSim 2.1.5 resources/FASTSim_py_veh_db.csv, selection 10"
    eq3: false
  highlander:
    title: 2016 Toyota Highlander Hybrid
    file: FASTSim_py_veh_db_hybrids.csv
    row: 11
    source: "FASTSim 2.1.5 resources/FASTSim_py_veh_db.csv, selection 11"
    eq3: false
  yaris:
    title: 2022 Toyota Yaris Hybrid Mid
    file: FASTSim_py_veh_db_hybrids.csv
    row: 35
    source: "FASTSim 2.1.5 resources/FASTSim_py_veh_db.csv, selection 35"
    eq3: false
  prius-f2:
    title: 2016 Toyota Prius Two FWD (FASTSim 2 row)
    file: FASTSim_py_veh_db_hybrids.csv
    row: 36
    source: "FASTSim 2.1.5 resources/FASTSim_py_veh_db.csv, selection 36"
    eq3: false
  corolla-cross:
    title: Toyota Corolla Cross Hybrid
    file: FASTSim_py_veh_db_hybrids.csv
    row: 55
    source: "FASTSim 2.1.5 resources/FASTSim_py_veh_db.csv, selection 55"
    eq3: false
