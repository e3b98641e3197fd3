# Parameters of the plant: a 4th-generation Toyota Prius class power-split HEV.
# Every entry: value, unit, source.  "chosen" marks a value we had to pick; the note says why.
# FASTSim = NREL FASTSim 3.1 (PyPI "fastsim"), vehicle file 2016_TOYOTA_Prius_Two.yaml.
# Paper = Amini et al., "Sequential Optimization of Speed, Thermal Load, and Power Split in
#         Connected HEVs", American Control Conference (ACC) 2019.

vehicle:
  mass_kg:            {value: 1635.0, unit: kg, source: "FASTSim mass_kilograms (glider 1250 + powertrain + cargo 136.8)"}
  wheel_inertia_kgm2: {value: 0.815, unit: kg m^2, source: "FASTSim chassis.wheel_inertia_kilogram_square_meters (per wheel)"}
  n_wheels:           {value: 4, unit: "-", source: "FASTSim chassis.num_wheels"}
  wheel_radius_m:     {value: 0.3175, unit: m, source: "FASTSim chassis.wheel_radius_meters"}
  drag_coef:          {value: 0.306, unit: "-", source: "FASTSim chassis.drag_coef"}
  frontal_area_m2:    {value: 2.22, unit: m^2, source: "FASTSim chassis.frontal_area_square_meters"}
  rr_coef:            {value: 0.0064, unit: "-", source: "FASTSim chassis.wheel_rr_coef"}
  air_density_kgpm3:  {value: 1.2, unit: kg/m^3, source: "standard air at 20 °C, 101.3 kPa (chosen)"}
  gravity_mps2:       {value: 9.81, unit: m/s^2, source: "standard gravity"}
  trans_eff:          {value: 0.98, unit: "-", source: "FASTSim transmission.eff_interp"}
  speed_limit_mps:    {value: 40.0, unit: m/s, source: "upper bound for input validation (chosen; 144 km/h)"}

engine:
  p_max_w:      {value: 71000.0, unit: W, source: "FASTSim fc.pwr_out_max_watts (2ZR-FXE, 71 kW)"}
  p_min_on_w:   {value: 3000.0, unit: W, source: "chosen: below ~4 % of rated power FASTSim's efficiency curve drops under 33 %; the engine is not run there"}
  # Fuel power on the optimal operating line, P_fuel = a0 + a1 P + a2 P^2 [W], least-squares fit of
  # P / eff(P/Pmax) to FASTSim fc.eff_interp_from_pwr_out (eff_curve_* below); see data/README.md.
  # Fit: non-negative least squares on the relative error, P in [3, 71] kW, 300 points; max relative
  # error 3.6 %, peak fitted efficiency 0.371 at ~11 kW (FASTSim curve: 0.38 at 10-14 kW).
  # tests/test_data_files.py repeats the fit from eff_curve_* and checks these coefficients.
  fuel_a0_w:     {value: 1145.788, unit: W, source: "fit to FASTSim fc curve (see above)"}
  fuel_a1:       {value: 2.4877359, unit: "-", source: "fit to FASTSim fc curve (see above)"}
  fuel_a2_per_w: {value: 9.3846225e-6, unit: 1/W, source: "fit to FASTSim fc curve (see above)"}
  eff_curve_frac:  {value: [0.0, 0.005, 0.015, 0.04, 0.06, 0.1, 0.14, 0.2, 0.4, 0.6, 0.8, 1.0], unit: "-", source: "FASTSim fc.eff_interp_from_pwr_out grid (power / 71 kW)"}
  eff_curve_eff:   {value: [0.08, 0.1, 0.26, 0.33, 0.355, 0.37, 0.38, 0.38, 0.35, 0.34, 0.33, 0.32], unit: "-", source: "FASTSim fc.eff_interp_from_pwr_out values"}
  speed_idle_rpm: {value: 1000.0, unit: rpm, source: "chosen: representative lowest speed of the 2ZR-FXE on its optimal operating line"}
  speed_max_rpm:  {value: 5200.0, unit: rpm, source: "Toyota 2016 Prius spec: 71 kW at 5200 rpm"}
  fuel_lhv_jpkg:  {value: 42.6e+6, unit: J/kg, source: "lower heating value of US E10 gasoline (chosen, typical 42.4-43.0 MJ/kg)"}
  fuel_density_kgpl: {value: 0.745, unit: kg/L, source: "US E10 gasoline density (chosen, typical 0.74-0.75 kg/L)"}

motor:
  p_max_w:        {value: 53000.0, unit: W, source: "FASTSim em.pwr_out_max_watts (MG2, 53 kW)"}
  p_regen_max_w:  {value: 53000.0, unit: W, source: "chosen equal to the motoring limit (MG2 rating)"}
  eff_curve_frac: {value: [0.0, 0.02, 0.04, 0.06, 0.08, 0.1, 0.2, 0.4, 0.6, 0.8, 1.0], unit: "-", source: "FASTSim em.eff_interp_achieved grid (power / 53 kW)"}
  eff_curve_eff:  {value: [0.85, 0.85, 0.87, 0.89, 0.9, 0.91, 0.93, 0.94, 0.94, 0.93, 0.92], unit: "-", source: "FASTSim em.eff_interp_achieved values"}
  # Smooth M/G loss model (one expression for NumPy and Pyomo): P_elec = P + c0 s/(s + P_knee) + c1 s + c2 P^2,
  # s = sqrt(P^2 + w^2) - w (a smooth |P|).  Non-negative least squares on the relative loss, fitted to the mean
  # of the motoring loss P (1/eta - 1) and the generating loss |P| (1 - eta) of the FASTSim curve above on
  # 0.5-100 % of 53 kW (powertrain.fit_motor_loss reproduces it); efficiency within 0.017 of the curve there.
  loss_c0_w:      {value: 268.835, unit: W, source: "fit to FASTSim em curve (see above)"}
  loss_c1:        {value: 0.0443139, unit: "-", source: "fit to FASTSim em curve (see above)"}
  loss_c2_per_w:  {value: 4.98210e-7, unit: 1/W, source: "fit to FASTSim em curve (see above)"}
  loss_knee_w:    {value: 1000.0, unit: W, source: "chosen: no-load loss fades in over ~1 kW so that an idle M/G loses nothing"}
  loss_smooth_w:  {value: 100.0, unit: W, source: "chosen: width of the smooth |P| (a differentiable kink at 0)"}

battery:
  # Paper Eq. (3): SOC(k+1) = SOC(k) + {xi1 P_MG + xi2 P_MG^2 + xi3 P_MG P_AC + xi4 P_AC + xi5 P_AC^2 + xi6 (A/C on);
  #                                      xi7 P_MG + xi8 P_MG^2 + xi9 (A/C off)}, SOC in %, P in W, dt = 1 s.
  xi:             {value: [-4.74e-5, -4.11e-10, 6.17e-9, -3.8e-5, 8.63e-9, -0.03, -4.46e-5, -4.84e-10, -0.01], unit: "%/W, %/W^2, %/W^2, %/W, %/W^2, %, %/W, %/W^2, %", source: "Paper Eq. (3), identified on a 2017 Prius"}
  dt_s:           {value: 1.0, unit: s, source: "Paper Eq. (3) sampling time"}
  soc_min_pct:    {value: 25.0, unit: "%", source: "FASTSim res.min_soc"}
  soc_max_pct:    {value: 95.0, unit: "%", source: "FASTSim res.max_soc"}
  p_dis_max_w:    {value: 27000.0, unit: W, source: "chosen: representative peak power of the 4th-gen Prius NiMH pack (~25-30 kW); FASTSim's 1 MW is a placeholder"}
  p_chg_max_w:    {value: 27000.0, unit: W, source: "chosen, as p_dis_max_w"}
  capacity_j:     {value: 2.7e+6, unit: J, source: "FASTSim res.energy_capacity_joules (reported; the accounting uses the Eq. (3) equivalent below)"}

accounting:
  # Battery energy per SOC percent implied by Eq. (3): dSOC = xi7 * P * 1 s for small P, i.e. 1 % = 1/|xi7| J.
  # The equivalent energy charges a net SOC deficit with the fuel energy needed to restore it.
  eta_engine_ref:        {value: 0.38, unit: "-", source: "FASTSim peak engine efficiency (fc curve maximum)"}
  eta_engine_to_battery: {value: 0.85, unit: "-", source: "chosen: generator (FASTSim em ~0.9-0.94) times battery charge path (~0.92)"}
  aux_base_w:            {value: 0.0, unit: W, source: "chosen 0: Eq. (3) already contains the base electrical load in xi6/xi9 (FASTSim lists 1050 W aux)"}
  soc_tol_pct:           {value: 0.1, unit: "%", source: "chosen: the terminal SOC window of the charge-sustaining splits (DP, MILP, convex, NLP, ECMS tuning, joint) and the band within which compared runs count as ending at the same SOC (issue 8)"}
