# Two-layer (hierarchical) A/C MPC for eco-cooling, paper §IV-B, Eqs. (5)-(6)
# (formulations/ac_mpc.py, solvers/hmpc.py).  "Paper" = value stated in the paper; "chosen" =
# picked by us (the paper does not publish B, D, lambda, w_c); "tuned" = chosen by closed-loop
# trials on UDDS at 35 °C / 800 W solar (see the Stage II report in the commit message).
ac_mpc:
  t_sp_c:             {value: 26.0,   unit: °C,       source: "Paper §V: requested cabin set-point T_cab^sp = 26 °C"}
  t_ll_c:             {value: 22.0,   unit: °C,       source: "Paper §IV-B: T_cab^LL = 22 °C"}
  t_ul_offset_c:      {value: 1.0,    unit: K,        source: "chosen (issue default): T_cab^UL = T_cab^sp + 1 °C; the paper raises the set-point by up to 1 °C at stops"}
  cooldown_rate_c_per_s: {value: 0.04, unit: K/s, source: "chosen: during cool-down the comfort upper limit descends from the initial cabin temperature at this rate to T_UL (30 -> 27 °C in 75 s, cf. the paper's ~80 s cool-down, Fig. 9); 0 keeps T_UL constant"}
  eps_max_c:          {value: 3.0,    unit: K,        source: "Paper Eq. (5): 0 <= eps <= 3 °C"}
  h_long_s:           {value: 180.0,  unit: s,        source: "Paper §IV-B: H_l = 180 s"}
  h_short_s:          {value: 30.0,   unit: s,        source: "Paper §IV-B: H_s = 30 s"}
  dt_sched_s:         {value: 5.0,    unit: s,        source: "chosen: scheduling-layer model step (explicit Euler of Eq. (1) at 5 s, inputs held per step); 36 steps span H_l and keep the solve under ~40 ms"}
  b_ioch_wk:          {value: 400.0,  unit: W K,      source: "tuned: IOCH weight B of Eq. (5)"}
  d_ioch_k:           {value: 0.5,    unit: K,        source: "chosen: IOCH constant D > 0 of Eq. (5)"}
  lambda_sp_w_per_k2: {value: 400.0,  unit: W/K^2,    source: "tuned: set-point weight lambda of Eq. (5), per second of horizon"}
  rho_eps_w_per_k:    {value: 2.0,    unit: W/K,      source: "chosen (not in the paper): tiny linear cost on eps that makes eps unique where eta_AC = 1 (the IOCH term vanishes there): the scheduled bound then rises to T_UL at stops"}
  w_viol_w_per_k:     {value: 5000.0, unit: W/K,      source: "chosen: exact-penalty weight of the comfort-bound violation slack (soft T_LL/T_UL bounds keep Eq. (5) feasible during cool-down)"}
  w_c_w_per_k2:       {value: 20000.0, unit: W/K^2,   source: "tuned: tracking weight w_c of Eq. (6)"}
  qp_r_wbl_w_per_kgps2: {value: 2.0e+5, unit: W/(kg/s)^2, source: "tuned: QP piloting trust-region weight on blower-flow moves away from the linearization point"}
  qp_r_tsp_w_per_k2:  {value: 20.0,   unit: W/K^2,    source: "tuned: QP piloting trust-region weight on evaporator set-point moves away from the linearization point"}
  ipopt_max_iter:     {value: 100,    unit: "-",      source: "chosen: IPOPT iteration cap per receding-horizon solve (non-convergence counts as a failed solve)"}
  ipopt_tol:          {value: 1.0e-6, unit: "-",      source: "chosen: IPOPT tol"}
