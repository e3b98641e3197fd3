# Defaults of the corridor study (hevptm.studies.corridor.CorridorConfig) and the twins' drivers.
# Every entry: value, unit, source.  "chosen" marks a value we had to pick; the note says why.
study:
  n_vehicles:     {value: 50, unit: "-", source: "Paper §V: fifty vehicles"}
  seed:           {value: 0, unit: "-", source: "chosen"}
  batch_size:     {value: 5, unit: "-", source: "chosen: eco vehicles per pair of SUMO runs (a run costs about the same with one or five; see studies/corridor.py)"}
  spacing_s:      {value: 120.0, unit: s, source: "chosen: release spacing within a batch, more than one 100-s signal cycle"}
  jitter_s:       {value: 60.0, unit: s, source: "chosen: uniform random release offset"}
  warmup_s:       {value: 300.0, unit: s, source: "chosen: background traffic before the first release (queues reach their cyclic state in 2-3 cycles)"}
  comm_range_m:   {value: 500.0, unit: m, source: "chosen: V2I range; the paper gives none; links are 520-560 m (README: results at 200, 300, 500 and 800 m)"}
  demand_scale:   {value: 1.0, unit: "-", source: "data/corridor/README.md: PM-peak demand as calibrated"}
  direction:      {value: eb, unit: "-", source: "Paper §II: the PM peak direction (eastbound here)"}
  trip_budget_s:  {value: 1500.0, unit: s, source: "chosen: simulated time allowed after the last release of a run (a trip takes about 300 s)"}
  twin_driver:    {value: ideal, unit: "-", source: "chosen: twins drive the eco vehicle type without imperfection (see twin_human for the alternative)"}
  max_attempts:   {value: 3, unit: "-", source: "chosen: SUMO seeds tried for a vehicle at most (the first and two others) before it counts as failed"}
  design:         {value: isolated, unit: "-", source: "chosen: a vehicle's eco run is its batch's baseline run with only that vehicle switched to eco-driving (batched: one eco run per batch, the eco vehicles change the traffic for each other)"}
  controller:     {value: ecodrive, unit: "-", source: "chosen: the eco-driving controller (sumo: the null controller, SUMO's own driver; every saving of the isolated design is then 0)"}
  battery:        {value: eq3, unit: "-", source: "Paper Eq. (3): the plant's battery model for scoring (physical: data/battery_ecm.yaml)"}
# The twins' SUMO driver (hevptm.sim.sumo.DriverParams).
twin_ideal:
  sigma:          {value: 0.0, unit: "-", source: "corridor.rou.xml vType eco: sigma 0 (no driver imperfection)"}
  action_step_s:  {value: 0.1, unit: s, source: "SUMO default: the driver decides every simulation step (0.1 s)"}
  tau_s:          {value: 1.0, unit: s, source: "corridor.rou.xml vType eco: tau 1.0 s"}
twin_human:
  sigma:          {value: 0.5, unit: "-", source: "SUMO Krauss default driver imperfection sigma = 0.5 (also the corridor's background drivers)"}
  action_step_s:  {value: 1.0, unit: s, source: "SUMO documentation, Car-Following Models: a longer actionStepLength delays the driver's reaction and models reaction time; 1.0 s chosen as a typical human reaction time (0.7-1.5 s are reported)"}
  tau_s:          {value: 1.2, unit: s, source: "chosen: a human following headway a little above the eco type's 1.0 s (SUMO default 1.0 s; observed urban time headways 1-2 s)"}
# Scoring: stop detection on the 0.1-s trajectories (hysteresis).
scoring:
  stop_speed_mps: {value: 0.5, unit: m/s, source: "chosen: a stop starts below this speed"}
  go_speed_mps:   {value: 2.0, unit: m/s, source: "chosen: a stop ends above this speed (creeping in a queue is one stop)"}
