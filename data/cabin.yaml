# Control-oriented A/C and cabin model (formulations/cabin.py), form of paper Eqs. (1)-(2).
# The paper's parameters (Hwang et al. 2018) are not public; these values are built from public
# sources and calibrated (checked by tests/test_physics.py) so that at 35 °C ambient a 30 °C cabin cools to
# 26 °C in 60-120 s at full blower and the steady A/C power is 1-2.5 kW.  "chosen" marks values we
# picked; "calibrated" marks values tuned to those two targets.  The calibration condition (ambient,
# solar load, initial cabin states) is the default scenario of data/scenario.yaml.
cabin:
  c_cab_jpk:        {value: 3.0e+4, unit: J/K, source: "calibrated: cabin air (~3 m^3, 3.6 kJ/K) plus fast trim and dash surfaces; FASTSim's lumped cabin uses ~1.3e+5 J/K for all masses together"}
  c_int_jpk:        {value: 1.1e+5, unit: J/K, source: "calibrated: seats and panels (~50-60 kg at ~2 kJ/(kg K)); with c_cab and c_shell the total matches FASTSim's lumped ~1.3e+5 J/K order"}
  c_shell_jpk:      {value: 6.0e+4, unit: J/K, source: "chosen: roof, doors, glazing (~60 kg effective at ~1 kJ/(kg K))"}
  ua_cab_int_wpk:   {value: 150.0, unit: W/K, source: "chosen: ~6 m^2 interior surfaces at ~25 W/(m^2 K) forced convection under blower flow"}
  ua_cab_shell_wpk: {value: 100.0, unit: W/K, source: "chosen: ~10 m^2 inner shell at ~10 W/(m^2 K) (FASTSim shell HTC ~10 W/(m^2 K))"}
  ua_shell_amb_wpk: {value: 150.0, unit: W/K, source: "chosen: ~10 m^2 outer shell at ~15 W/(m^2 K) (outside convection)"}
  solar_frac_int:   {value: 0.7, unit: "-", source: "chosen: most transmitted solar lands on the interior; the rest heats the shell"}
  q_occupant_w:     {value: 120.0, unit: W, source: "ASHRAE sensible metabolic heat of one seated driver (~120 W)"}
  recirc_frac:      {value: 0.5, unit: "-", source: "chosen: partial recirculation (50 % cabin air, 50 % fresh)"}
  ua_evap_wpk:      {value: 450.0, unit: W/K, source: "chosen: gives effectiveness 0.95 at 0.15 kg/s, typical of automotive evaporators"}
  cp_air_jpkgk:     {value: 1006.0, unit: J/(kg K), source: "specific heat of dry air at 25 °C"}
  latent_factor:    {value: 1.3, unit: "-", source: "chosen: sensible heat ratio ~0.77 of an evaporator in humid summer air"}
  tau_evap_s:       {value: 10.0, unit: s, source: "chosen: evaporator wall response under the compressor's low-level control (~10 s)"}
  carnot_frac:      {value: 0.25, unit: "-", source: "calibrated: automotive R134a systems reach ~25-35 % of Carnot COP; 0.25 puts the steady standstill A/C power at ~1.4 kW (after an hour)"}
  dt_cond_k:        {value: 15.0, unit: K, source: "chosen: condensing temperature ~15 K above ambient"}
  bl_p0_w:          {value: 20.0, unit: W, source: "chosen: blower electronics at minimum flow"}
  bl_k_w_per_kgps3: {value: 7.4e+4, unit: W/(kg/s)^3, source: "chosen: fan law scaled to ~270 W at 0.15 kg/s (typical HVAC blower 200-350 W)"}
  eta_ac_gain:      {value: 0.3, unit: "-", source: "Paper §IV-B: A/C efficiency rises ~30 % from 0 to 25 m/s"}
  eta_ac_v0_mps:    {value: 10.0, unit: m/s, source: "chosen: saturating shape of the condenser ram-air effect"}
  w_bl_min_kgps:    {value: 0.05, unit: kg/s, source: "Paper Eqs. (5)-(6)"}
  w_bl_max_kgps:    {value: 0.15, unit: kg/s, source: "Paper Eqs. (5)-(6)"}
  t_evap_sp_min_c:  {value: 3.0, unit: °C, source: "Paper Eqs. (5)-(6)"}
  t_evap_sp_max_c:  {value: 10.0, unit: °C, source: "Paper Eqs. (5)-(6)"}
  t_evap_min_c:     {value: 0.0, unit: °C, source: "Paper §IV-B (T_evap^LL)"}
  t_evap_max_c:     {value: 12.0, unit: °C, source: "Paper §IV-B (T_evap^UL)"}
