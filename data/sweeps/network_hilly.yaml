# Example sweep on a user's network (hevptm sweep --spec data/sweeps/network_hilly.yaml --out DIR):
# the communication range on data/networks/hilly (SUMO's netgenerate random network with a stated
# elevation, 2818-m eco route through 8 fixed-time signals, smoothed grade -6.2 ... +4.2 %; its
# README), each range on two seeds. The network options are hevptm corridor --net's, in 'fixed' only
# (one network per spec); relative paths are taken from this file's folder.
study: corridor
description: "hilly network: communication range 200 and 500 m x 2 seeds, 2 vehicles per seed (isolated design)"
fixed:
  net: ../networks/hilly/hilly.net.xml
  routes: ../networks/hilly/hilly.rou.xml
  eco_from: "-1273"     # the eco route: SUMO's shortest path from this edge to eco_to (or eco_route: "E1 E2 ...")
  eco_to: "1262"
  n_vehicles: 2         # per seed: one batch of two
  design: isolated
grid:
  comm_range_m: [200, 500]   # [m]; 500 m is the study's default
  seed: [0, 1]               # replicates: the interval is a bootstrap over seeds and vehicles
