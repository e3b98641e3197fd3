# The conditions of a run (hevptm.formulations.params.Ambient, InitialState, ComfortParams): the
# default scenario of every study, built once with the plant and the controller settings by
# hevptm.formulations.scenario.load_scenario.  Command-line options (--t-amb, --q-solar, --soc0,
# --t-sp, --t-ul, --cooldown-rate) replace single values of it.
# Every entry: value, unit, source.  "chosen" marks a value we had to pick; the note says why.
ambient:
  t_amb_c:   {value: 35.0, unit: °C, source: "chosen: hot summer afternoon (the cabin model's calibration condition, data/cabin.yaml)"}
  q_solar_w: {value: 800.0, unit: W, source: "chosen: solar gain through glazing on a clear summer afternoon (~0.5-1 kW for a sedan)"}
initial_state:
  soc_pct:   {value: 60.0, unit: "%", source: "chosen: mid-window start used by all studies (window 25-95 %, data/prius.yaml)"}
  t_cab_c:   {value: 30.0, unit: °C, source: "chosen: calibration condition (issue): cabin at 30 °C when the A/C starts"}
  t_int_c:   {value: 32.0, unit: °C, source: "chosen: interior slightly warmer than the air after a short soak"}
  t_shell_c: {value: 36.0, unit: °C, source: "chosen: shell near ambient plus solar"}
  t_evap_c:  {value: 12.0, unit: °C, source: "chosen: evaporator at its upper bound at start"}
# The comfort band: the one source of the set-point and of T_UL for the constant set-point
# controller, the A/C MPC, the joint model and the comfort figures of the studies.
comfort:
  t_sp_c:    {value: 26.0, unit: °C, source: "Paper §V: requested cabin set-point T_cab^sp = 26 °C (the constant set-point baseline tracks it)"}
  t_ll_c:    {value: 22.0, unit: °C, source: "Paper §IV-B: T_cab^LL = 22 °C"}
  t_ul_c:    {value: 27.0, unit: °C, source: "chosen: T_cab^UL = T_sp + 1 °C; the paper raises the set-point by up to 1 °C at stops"}
  cooldown_rate_c_per_s: {value: 0.04, unit: K/s, source: "chosen: during cool-down the comfort upper limit descends from the initial cabin temperature at this rate to T_UL (30 -> 27 °C in 75 s, cf. the paper's ~80 s cool-down, Fig. 9); 0 keeps T_UL constant"}
