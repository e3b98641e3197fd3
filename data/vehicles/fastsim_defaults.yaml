# Values a FASTSim vehicle file does not carry, used by formulations/vehicles.py.
# Every entry: value, unit, source.
#
# Section `plant`: what the plant needs beyond FASTSim's fields (other such values are the
# reference plant's, data/prius.yaml; formulations/vehicles.py records which).
# Section `fastsim2`: FASTSim 2.1.5's built-in curves (fastsim/parameters.py), which a database row
# uses when its own columns (fc_eff_map, fc_pwr_out_perc, mc_eff_map, mc_pwr_out_perc) are empty.
plant:
  p_min_on_frac: {value: 0.0423, unit: "-", source: "chosen: the reference plant's 3 kW lowest engine-on power as a share of its 71 kW rating (data/prius.yaml engine.p_min_on_w)"}
fastsim2:
  fc_pwr_out_perc:      {value: [0.0, 0.005, 0.015, 0.04, 0.06, 0.10, 0.14, 0.20, 0.40, 0.60, 0.80, 1.00], unit: "-", source: "FASTSim 2.1.5 parameters.fc_pwr_out_perc"}
  fc_eff_map_si:        {value: [0.10, 0.12, 0.16, 0.22, 0.28, 0.33, 0.35, 0.36, 0.35, 0.34, 0.32, 0.30], unit: "-", source: "FASTSim 2.1.5 parameters.fc_eff_map_si"}
  fc_eff_map_atkinson:  {value: [0.10, 0.12, 0.28, 0.35, 0.375, 0.39, 0.40, 0.40, 0.38, 0.37, 0.36, 0.35], unit: "-", source: "FASTSim 2.1.5 parameters.fc_eff_map_atk"}
  fc_eff_map_diesel:    {value: [0.10, 0.14, 0.20, 0.26, 0.32, 0.39, 0.41, 0.42, 0.41, 0.38, 0.36, 0.34], unit: "-", source: "FASTSim 2.1.5 parameters.fc_eff_map_diesel"}
  mc_pwr_out_perc:      {value: [0.00, 0.02, 0.04, 0.06, 0.08, 0.10, 0.20, 0.40, 0.60, 0.80, 1.00], unit: "-", source: "FASTSim 2.1.5 parameters.mc_pwr_out_perc"}
  mc_large_baseline_eff: {value: [0.83, 0.85, 0.87, 0.89, 0.90, 0.91, 0.93, 0.94, 0.94, 0.93, 0.92], unit: "-", source: "FASTSim 2.1.5 parameters.large_baseline_eff"}
  mc_small_baseline_eff: {value: [0.12, 0.16, 0.21, 0.29, 0.35, 0.42, 0.75, 0.92, 0.93, 0.93, 0.92], unit: "-", source: "FASTSim 2.1.5 parameters.small_baseline_eff"}
  mc_modern_max:        {value: 0.95, unit: "-", source: "FASTSim 2.1.5 parameters.modern_max (the large-motor curve is raised so that its peak is this)"}
  mc_small_motor_kw:    {value: 7.5, unit: kW, source: "FASTSim 2.1.5 Vehicle.set_derived small_motor_power_kw"}
  mc_large_motor_kw:    {value: 75.0, unit: kW, source: "FASTSim 2.1.5 Vehicle.set_derived large_motor_power_kw"}
