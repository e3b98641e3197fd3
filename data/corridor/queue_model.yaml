# Constants of the queue-profile prediction (hevptm.formulations.queue.QueueModelParams).
# Every entry: value, unit, source.  "SUMO corridor" = the six-signal corridor of this folder
# (corridor.rou.xml vehicle types, SUMO 1.28, 0.1 s step).
# "calibrated" = least t3 error (MAE) of the range-entry predictions of SUMO-driven probes on seeds
# 10 and 11 (hevptm.studies.queue_accuracy: 432 approaches at 300 m, 1500 s each), over a grid of
# sat_headway_s {1.3..2.1}, launch_accel_mps2 {1.6..2.4}, start_delay_s {0..1.4}, free_speed_mps
# {14.5..17}; held-out seeds 0-2: t3 MAE 1.75 -> 1.61 s, 95th percentile 4.72 -> 3.94 s (README).
queue_model:
  jam_spacing_m:        {value: 7.5, unit: m, source: "corridor.rou.xml: vehicle length 5.0 m + minGap 2.5 m (front-to-front spacing of stopped vehicles)"}
  sat_headway_s:        {value: 1.7, unit: s, source: "calibrated (see above; 1.5 before); also the headway h of the green window [t3 + h, green end] (paper §IV-A). HCM's 1.9 s is for human drivers"}
  sat_speed_mps:        {value: 8.6, unit: m/s, source: "chosen: speed of the discharging flow at the stop bar (SUMO corridor, by inspection; it enters only through the discharge wave w2 = q_s/(k_j - q_s/v_s))"}
  start_delay_s:        {value: 0.2, unit: s, source: "calibrated (see above): delay from green start to the first launch"}
  launch_accel_mps2:    {value: 2.0, unit: m/s^2, source: "calibrated (see above; 1.6 before): mean acceleration of launching background vehicles (vType accel 2.6 m/s^2 with sigma 0.5 dawdling)"}
  approach_decel_mps2:  {value: 2.5, unit: m/s^2, source: "chosen: comfortable deceleration into the queue tail (vType decel 4.5 m/s^2 is the maximum)"}
  free_speed_mps:       {value: 14.5, unit: m/s, source: "calibrated (see above; 17.0 before): the speed a background vehicle reaches unobstructed in a corridor of platoons (limit 17.88 m/s x speedFactor normc(1.0, 0.1), with dawdling)"}
  stopped_speed_mps:    {value: 0.5, unit: m/s, source: "chosen: below this a vehicle counts as standing in the queue"}
  lane_change_gain_veh: {value: 1000000.0, unit: veh, source: "measured: the join-the-shorter-queue lane-change model (gain 1, 2, 3 or 5 veh) raised the t3 MAE on seeds 10-11 (1.83 -> 1.83-2.20 s) and on seeds 0-2 (1.61 -> 1.76-2.00 s); off (1e6) by default, lane changes are handled by re-predicting when the vehicle ahead changes (hevptm.control.ecodrive)"}
