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
  info:           {value: full, unit: "-", source: "chosen: the controller's information (hevptm.control.information): full = SPaT from the communication range and queue prediction (spat: SPaT, no queue prediction; none: no V2I, the signal seen within data/corridor/ecodrive.yaml information.sight_distance_m)"}
  battery:        {value: eq3, unit: "-", source: "Paper Eq. (3): the plant's battery model for scoring (physical: data/battery_ecm.yaml)"}
# The main study's vehicle (hevptm.studies.sequential.MainVehicle): hevptm demo, sequential, joint --source corridor.
main_vehicle:
  seed:           {value: 1, unit: "-", source: "chosen: the SUMO seed of the main study's corridor run"}
  release_s:      {value: 600.0, unit: s, source: "chosen: released after the background traffic has built up (warmup_s 300 s and three 100-s signal cycles)"}
  lane:           {value: 0, unit: "-", source: "chosen: the right entry lane"}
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
# The fit of the calibrated twin driver (hevptm.studies.twin_calibration.TwinFitParams): result in twin_calibration.yaml.
twin_fit:
  car_follow_model:       {value: IDM, unit: "-", source: "chosen: the model fitted. A Krauss driver launches at its maximum acceleration, so it can match the mean positive acceleration only with uniformly gentle launches (95th percentile 0.60 against 1.5 m/s^2 in the first fit, data/corridor/twin_calibration_search.csv before this fit); the IDM's acceleration falls as the speed nears the desired one (exponent delta), so strong starts and a low mean can coexist (Krauss: the grids accel_grid_mps2 ... tau_grid_s below)"}
  accel_threshold_mps2:   {value: 0.1, unit: m/s^2, source: "chosen: a 1-s step accelerates (decelerates) beyond +-0.1 m/s^2, the usual threshold of driving-cycle statistics that keeps cruising noise out"}
  free_flow_demand_scale: {value: 0.2, unit: "-", source: "chosen: free flow is a fifth of the PM-peak demand (queues of a few vehicles at most); the queued condition is the study's demand 1.0"}
  sumo_seed:              {value: 0, unit: "-", source: "chosen: one SUMO seed per condition (the study's first batch of five vehicles)"}
  tolerance_pct:          {value: 10.0, unit: "%", source: "issue 19: the calibrated twin's RPA, mean positive acceleration and stops per km each within 10 % of its target (below), |twin - target| / target"}
  idm_accel_grid_mps2:    {value: [1.2, 1.6, 2.0], unit: m/s^2, source: "chosen: IDM maximum acceleration tried, around the references' 95th percentile of positive accelerations (1.48-1.53 m/s^2); first stage, with each delta"}
  idm_delta_grid:         {value: [1.0, 2.0, 4.0], unit: "-", source: "chosen: IDM acceleration exponent tried (SUMO and Treiber's default 4; 1 makes the acceleration fall linearly with speed, free-road mean about (a - 0.1) / ln(a / 0.1))"}
  idm_decel_grid_mps2:    {value: [1.5, 2.0, 3.0], unit: m/s^2, source: "chosen: IDM comfortable deceleration tried (Treiber's 1.5-2 m/s^2 for city traffic); the first stage uses the middle one, the second tries all with each idm_tau_grid_s"}
  idm_tau_grid_s:         {value: [1.0, 1.4], unit: s, source: "chosen: IDM desired headway tried (the eco type's 1.0 s; observed urban headways 1-2 s); the first stage uses the first"}
  idm_action_step_s:      {value: 1.0, unit: s, source: "as twin_human: a 1.0-s action step, a typical human reaction time (0.7-1.5 s are reported)"}
  # Targets of the fit, defined before the fit is run: the mean of the two real-world-derived urban references
  # (hevptm.studies.twin_calibration.REFERENCES: the UDDS, derived from real Los Angeles driving, and the NREL TSDC GPS
  # trip 42648), each statistic by driving_statistics on the shipped 1-s cycles (data/cycles/udds.csv,
  # data/cycles/tsdc_42648.csv) with the threshold above and the scoring section's stop hysteresis. Why the mean:
  # both references are real urban driving and neither is this corridor, so neither is preferred (equal weights);
  # they differ by 29 % in RPA and 2.6x in stops per km, so no driver is within 10 % of both, and a target "inside
  # their range" is met by copying either one. The mean is the one point that is no further from either than half
  # their spread. The 10 % tolerance is tighter than that half-spread for RPA (12.5 %) and stops per km (44 %).
  target_accel_mean_mps2: {value: 0.5835, unit: m/s^2, source: "mean of the references: UDDS 0.5995, TSDC 42648 0.5675 (mean positive acceleration, steps above the threshold)"}
  target_accel_p95_mps2:  {value: 1.5048, unit: m/s^2, source: "mean of the references: UDDS 1.4753, TSDC 42648 1.5344 (95th percentile of the positive accelerations; not checked, a quarter weight in the objective)"}
  target_decel_mean_mps2: {value: 0.7020, unit: m/s^2, source: "mean of the references: UDDS 0.6970, TSDC 42648 0.7071 (mean deceleration; not checked, a quarter weight in the objective)"}
  target_decel_p95_mps2:  {value: 1.5132, unit: m/s^2, source: "mean of the references: UDDS 1.4753, TSDC 42648 1.5511 (95th percentile of the decelerations; not checked, a quarter weight in the objective)"}
  target_rpa_mps2:        {value: 0.2000, unit: m/s^2, source: "mean of the references: UDDS 0.1750, TSDC 42648 0.2250 (relative positive acceleration, sum(v a+ dt) / distance)"}
  target_stops_per_km:    {value: 1.0434, unit: 1/km, source: "mean of the references: UDDS 1.5012, TSDC 42648 0.5857 (stops per km, the scoring section's stop hysteresis)"}
  accel_grid_mps2:        {value: [0.6, 0.8, 1.0, 1.2], unit: m/s^2, source: "chosen: SUMO maximum acceleration tried (the vehicle type's 2.6 m/s^2 and 1.4-1.8 gave mean positive accelerations 0.64-0.95 m/s^2 against the 0.58 target in a first search)"}
  sigma_grid:             {value: [0.1, 0.3, 0.5], unit: "-", source: "chosen: Krauss imperfection tried (SUMO default 0.5; 0.8 raised the RPA above 0.25 m/s^2 in a first search)"}
  decel_grid_mps2:        {value: [2.0, 3.0, 4.5], unit: m/s^2, source: "chosen: SUMO deceleration tried, up to the vehicle type's 4.5"}
  action_step_grid_s:     {value: [1.0, 0.5], unit: s, source: "chosen: action step (reaction time) tried, the first in the first stage; 0.7-1.5 s reaction times are reported"}
  tau_grid_s:             {value: [1.0, 1.4, 1.8], unit: s, source: "chosen: desired headway tried (observed urban headways 1-2 s)"}
