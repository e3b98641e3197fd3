# Example sweep (hevptm sweep --spec data/sweeps/comm_range.yaml --out DIR): the communication range
# from 200 to 800 m, each on three seeds (three background traffics and release schedules).
# Keys: the corridor study's settings (data/corridor/study.yaml, section study) and controller options
# written ecodrive.<option> (data/corridor/ecodrive.yaml). Values not given are the study's defaults.
study: corridor
description: "communication range 200-800 m x 3 seeds, 10 vehicles per seed (isolated design)"
fixed:
  n_vehicles: 10        # per seed: two batches of five (README: the sweep's table and figures)
  design: isolated
grid:
  comm_range_m: [200, 400, 600, 800]   # [m]; the paper gives no range, links are 520-560 m
  seed: [0, 1, 2]                      # replicates: the interval is a bootstrap over seeds and vehicles
