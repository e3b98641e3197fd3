# The calibrated twin driver (--twin-driver calibrated): fitted SUMO car-following parameters, the real-driving
# targets, the twins' statistics and the residuals. Written by python -m
# hevptm.studies.twin_calibration; re-run it rather than editing this file.
twin_calibrated:
  car_follow_model:
    value: IDM
    unit: '-'
    source: fitted by python -m hevptm.studies.twin_calibration (coarse search on study.yaml twin_fit's grids, IDM; data/corridor/twin_calibration_search.csv)
  delta:
    value: 2.0
    unit: '-'
    source: fitted by python -m hevptm.studies.twin_calibration (coarse search on study.yaml twin_fit's grids, IDM; data/corridor/twin_calibration_search.csv)
  accel_mps2:
    value: 1.2
    unit: m/s^2
    source: fitted by python -m hevptm.studies.twin_calibration (coarse search on study.yaml twin_fit's grids, IDM; data/corridor/twin_calibration_search.csv)
  decel_mps2:
    value: 3.0
    unit: m/s^2
    source: fitted by python -m hevptm.studies.twin_calibration (coarse search on study.yaml twin_fit's grids, IDM; data/corridor/twin_calibration_search.csv)
  sigma:
    value: 0.0
    unit: '-'
    source: fitted by python -m hevptm.studies.twin_calibration (coarse search on study.yaml twin_fit's grids, IDM; data/corridor/twin_calibration_search.csv)
  tau_s:
    value: 1.0
    unit: s
    source: fitted by python -m hevptm.studies.twin_calibration (coarse search on study.yaml twin_fit's grids, IDM; data/corridor/twin_calibration_search.csv)
  action_step_s:
    value: 1.0
    unit: s
    source: fitted by python -m hevptm.studies.twin_calibration (coarse search on study.yaml twin_fit's grids, IDM; data/corridor/twin_calibration_search.csv)
reference_udds:
  accel_mean_mps2:
    value: 0.5995
    unit: m/s^2
    source: 'data/cycles/udds.csv: the EPA Urban Dynamometer Driving Schedule, derived from real Los Angeles driving (as shipped in FASTSim 3.1)'
  accel_p95_mps2:
    value: 1.4753
    unit: m/s^2
    source: 'data/cycles/udds.csv: the EPA Urban Dynamometer Driving Schedule, derived from real Los Angeles driving (as shipped in FASTSim 3.1)'
  decel_mean_mps2:
    value: 0.697
    unit: m/s^2
    source: 'data/cycles/udds.csv: the EPA Urban Dynamometer Driving Schedule, derived from real Los Angeles driving (as shipped in FASTSim 3.1)'
  decel_p95_mps2:
    value: 1.4753
    unit: m/s^2
    source: 'data/cycles/udds.csv: the EPA Urban Dynamometer Driving Schedule, derived from real Los Angeles driving (as shipped in FASTSim 3.1)'
  rpa_mps2:
    value: 0.175
    unit: m/s^2
    source: 'data/cycles/udds.csv: the EPA Urban Dynamometer Driving Schedule, derived from real Los Angeles driving (as shipped in FASTSim 3.1)'
  stops_per_km:
    value: 1.5012
    unit: 1/km
    source: 'data/cycles/udds.csv: the EPA Urban Dynamometer Driving Schedule, derived from real Los Angeles driving (as shipped in FASTSim 3.1)'
reference_tsdc_42648:
  accel_mean_mps2:
    value: 0.5675
    unit: m/s^2
    source: 'data/cycles/tsdc_42648.csv: NREL TSDC real-world GPS trip 42648 (as shipped in FASTSim 2.1.5)'
  accel_p95_mps2:
    value: 1.5344
    unit: m/s^2
    source: 'data/cycles/tsdc_42648.csv: NREL TSDC real-world GPS trip 42648 (as shipped in FASTSim 2.1.5)'
  decel_mean_mps2:
    value: 0.7071
    unit: m/s^2
    source: 'data/cycles/tsdc_42648.csv: NREL TSDC real-world GPS trip 42648 (as shipped in FASTSim 2.1.5)'
  decel_p95_mps2:
    value: 1.5511
    unit: m/s^2
    source: 'data/cycles/tsdc_42648.csv: NREL TSDC real-world GPS trip 42648 (as shipped in FASTSim 2.1.5)'
  rpa_mps2:
    value: 0.225
    unit: m/s^2
    source: 'data/cycles/tsdc_42648.csv: NREL TSDC real-world GPS trip 42648 (as shipped in FASTSim 2.1.5)'
  stops_per_km:
    value: 0.5857
    unit: 1/km
    source: 'data/cycles/tsdc_42648.csv: NREL TSDC real-world GPS trip 42648 (as shipped in FASTSim 2.1.5)'
targets:
  accel_mean_mps2:
    value: 0.5835
    unit: m/s^2
    source: 'data/corridor/study.yaml twin_fit target_accel_mean_mps2: the mean of the references udds and tsdc_42648'
  accel_p95_mps2:
    value: 1.5048
    unit: m/s^2
    source: 'data/corridor/study.yaml twin_fit target_accel_p95_mps2: the mean of the references udds and tsdc_42648'
  decel_mean_mps2:
    value: 0.702
    unit: m/s^2
    source: 'data/corridor/study.yaml twin_fit target_decel_mean_mps2: the mean of the references udds and tsdc_42648'
  decel_p95_mps2:
    value: 1.5132
    unit: m/s^2
    source: 'data/corridor/study.yaml twin_fit target_decel_p95_mps2: the mean of the references udds and tsdc_42648'
  rpa_mps2:
    value: 0.2
    unit: m/s^2
    source: 'data/corridor/study.yaml twin_fit target_rpa_mps2: the mean of the references udds and tsdc_42648'
  stops_per_km:
    value: 1.0434
    unit: 1/km
    source: 'data/corridor/study.yaml twin_fit target_stops_per_km: the mean of the references udds and tsdc_42648'
twin:
  accel_mean_mps2:
    value: 0.5917
    unit: m/s^2
    source: 'the calibrated twins'' SUMO trajectories (1 s): the study''s first batch at demand 1.0 and 0.2, SUMO seed 0'
  accel_p95_mps2:
    value: 1.1184
    unit: m/s^2
    source: 'the calibrated twins'' SUMO trajectories (1 s): the study''s first batch at demand 1.0 and 0.2, SUMO seed 0'
  decel_mean_mps2:
    value: 1.1376
    unit: m/s^2
    source: 'the calibrated twins'' SUMO trajectories (1 s): the study''s first batch at demand 1.0 and 0.2, SUMO seed 0'
  decel_p95_mps2:
    value: 2.8123
    unit: m/s^2
    source: 'the calibrated twins'' SUMO trajectories (1 s): the study''s first batch at demand 1.0 and 0.2, SUMO seed 0'
  rpa_mps2:
    value: 0.1886
    unit: m/s^2
    source: 'the calibrated twins'' SUMO trajectories (1 s): the study''s first batch at demand 1.0 and 0.2, SUMO seed 0'
  stops_per_km:
    value: 1.0597
    unit: 1/km
    source: 'the calibrated twins'' SUMO trajectories (1 s): the study''s first batch at demand 1.0 and 0.2, SUMO seed 0'
residuals:
  accel_mean_mps2_pct:
    value: 1.4011
    unit: '%'
    source: (twin - target) / target; checked, tolerance 10 %
  accel_p95_mps2_pct:
    value: -25.6801
    unit: '%'
    source: (twin - target) / target; not checked
  decel_mean_mps2_pct:
    value: 62.049
    unit: '%'
    source: (twin - target) / target; not checked
  decel_p95_mps2_pct:
    value: 85.8535
    unit: '%'
    source: (twin - target) / target; not checked
  rpa_mps2_pct:
    value: -5.6847
    unit: '%'
    source: (twin - target) / target; checked, tolerance 10 %
  stops_per_km_pct:
    value: 1.5663
    unit: '%'
    source: (twin - target) / target; checked, tolerance 10 %
