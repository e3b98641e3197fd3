# Settings of the network study (hevptm corridor --net; hevptm.sim.network.NetworkParams).
# Every entry: value, unit, source.  "chosen" marks a value we had to pick; the note says why.
network:
  grade_window_m:     {value: 60.0, unit: m, source: "chosen: the elevation along the eco route (lane shapes' z, linear between shape points, sampled every 1 m) is smoothed by a centred moving average over 60 m before the grade is taken; shorter windows pass the 1-m steps of SRTM-derived OSM elevations into the grade as spikes of tens of percent, longer ones flatten real ramps of a block"}
  vtype_length_m:     {value: 5.0, unit: m, source: "SUMO documentation, Definition of Vehicles, Vehicle Types and Routes: default vType length (passenger), used for a background type that gives none"}
  vtype_min_gap_m:    {value: 2.5, unit: m, source: "SUMO documentation, Definition of Vehicles, Vehicle Types and Routes: default vType minGap, used for a background type that gives none"}
