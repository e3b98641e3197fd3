# hevptm reproduce (hevptm.studies.reproduce): the runs behind the README's figures, per profile.
#
#   profile -> study (a registered study of studies/reproduce.py) -> run (its name in numbers.json
#   and in the output directory) -> the options of the study's command, each {value, unit, source}.
#
# An option is the command's own (`hevptm COMMAND --help`), written without the leading dashes; a
# list is several values of one option, `true` a flag.  A string value starting with `data/` names a
# file of the installed data directory, one starting with `@out/` a folder of the reproduce run's
# own directory that several runs share (`@out/vehicles`: the store of saved corridor vehicles the
# joint fleet and the reference study take their SUMO runs from; `@out/main/eq3`: the main study's
# run directory, whose saved vehicle the joint study on the corridor reuses).  `--out`, `--quiet` and
# `--workers 1` are added by reproduce (every run is one unit on reproduce's engine).  A run missing
# from a profile is not run in it.
#
# quick: the same pipeline with small sizes (few vehicles, short cycles), a few minutes on 2 cores;
#        the baselines and the main study are the full commands (they take seconds).  The studies
#        whose smallest run needs more than a minute of CPU (attribution: eight steps of one vehicle,
#        16.5 min; reference, the joint fleet and the joint study on the corridor: a SUMO pair, Stage I
#        and the H-MPC on a whole trip, then the NLPs) are in full only: quick runs inside `make test`.
# full:  the commands whose figures the README prints: the main study and the baselines (a minute; the
#        joint study on the corridor reuses main/eq3's vehicle), then the longest runs first (the
#        engine starts the runs in this order, so the long ones do not wait behind the short ones).
quick:
  baseline:
    udds-eq3:
      cycle: {value: udds, unit: "-", source: "README, Baselines and fuel economy: UDDS row"}
      battery: {value: eq3, unit: "-", source: "README, Baselines: Eq. (3), the default battery"}
    hwfet-eq3:
      cycle: {value: hwfet, unit: "-", source: "README, Baselines and fuel economy: HWFET row"}
      battery: {value: eq3, unit: "-", source: "README, Baselines: Eq. (3)"}
    udds-physical:
      cycle: {value: udds, unit: "-", source: "README, Two battery models: hevptm simulate --cycle udds --battery physical"}
      battery: {value: physical, unit: "-", source: "README, Two battery models"}
    hwfet-physical:
      cycle: {value: hwfet, unit: "-", source: "README, Two battery models: --cycle hwfet"}
      battery: {value: physical, unit: "-", source: "README, Two battery models"}
  main:
    eq3:
      battery: {value: eq3, unit: "-", source: "README, The main study: hevptm sequential --out DIR"}
    physical:
      battery: {value: physical, unit: "-", source: "README, The main study: hevptm sequential --battery physical"}
  cabin:
    hmpc:
      cycle: {value: data/reproduce/udds_0-400s.csv, unit: "-", source: "chosen: the first 400 s of UDDS (ending at rest) instead of the whole cycle"}
      controller: {value: hmpc, unit: "-", source: "README, Stages: II-a/II-b, the H-MPC against the constant set-point"}
  corridor:
    isolated:
      vehicles: {value: 4, unit: "-", source: "chosen: one batch (one baseline and four eco SUMO runs) instead of 50 vehicles"}
      seed: {value: 0, unit: "-", source: "README, Designs: seed 0"}
      design: {value: isolated, unit: "-", source: "README, Designs: the default design"}
  ranges:
    ideal-human:
      vehicles: {value: 2, unit: "-", source: "chosen: two vehicles per range and twin driver instead of 20"}
      seed: {value: 0, unit: "-", source: "README, The corridor study: seed 0"}
      comm-range: {value: [200, 500], unit: m, source: "chosen: the shortest and the default range of the README's 200, 300, 500, 800 m"}
      twin-driver: {value: [ideal, human], unit: "-", source: "README, The corridor study: both twin drivers"}
  sweep:
    comm_range:
      spec: {value: data/sweeps/comm_range_quick.yaml, unit: "-", source: "chosen: 2 ranges x 2 seeds x 1 vehicle of data/sweeps/comm_range.yaml's 4 x 3 x 10"}
  solvers:
    all-eq3:
      stage: {value: all, unit: "-", source: "README, Solver comparison: --stage all"}
      cycle: {value: data/reproduce/udds_0-400s.csv, unit: "-", source: "chosen: the first 400 s of UDDS (ending at rest; the A/C scenario starts at 200 s with a 180-s horizon) instead of the whole cycle"}
      battery: {value: eq3, unit: "-", source: "README, Solver comparison: Eq. (3)"}
      time-limit: {value: 30, unit: s, source: "chosen: every solver call of the 400-s scenario ends well within it on 2 shared cores"}
  joint:
    udds-100s:
      duration: {value: 100, unit: s, source: "README, Joint vs sequential: UDDS 0-100 s, the shorter case (the comparison needs time after the cabin cool-down, about 75 s)"}
      battery: {value: eq3, unit: "-", source: "chosen: Eq. (3) only (the README's table has both)"}
      no-decomposition: {value: true, unit: "-", source: "chosen: the frozen-coupling solves are skipped in the quick profile"}
      no-coordinated: {value: true, unit: "-", source: "chosen: the coordinated chain is skipped in the quick profile"}
  information:
    ideal-none-full:
      vehicles: {value: 1, unit: "-", source: "chosen: one vehicle (one baseline and two eco SUMO runs) instead of 50"}
      seed: {value: 0, unit: "-", source: "README, Information levels: seed 0"}
      comm-range: {value: 500, unit: m, source: "README, Information levels: --comm-range 500"}
      twin-driver: {value: ideal, unit: "-", source: "chosen: the ideal twins only of the README's ideal, calibrated, human"}
      info: {value: [none, full], unit: "-", source: "chosen: no V2I and full information, the ends of the README's none, spat, full"}
  cabin_preview:
    udds-125s:
      cycle: {value: data/reproduce/udds_0-125s.csv, unit: "-", source: "chosen: the first 125 s of UDDS (ending at rest; the cool-down ends at about 75 s) instead of the whole cycle"}
full:
  main:
    eq3:
      battery: {value: eq3, unit: "-", source: "README, The main study: hevptm sequential --out DIR"}
    physical:
      battery: {value: physical, unit: "-", source: "README, The main study: hevptm sequential --battery physical"}
  baseline:
    udds-eq3:
      cycle: {value: udds, unit: "-", source: "README, Baselines and fuel economy: UDDS row"}
      battery: {value: eq3, unit: "-", source: "README, Baselines: Eq. (3), the default battery"}
    hwfet-eq3:
      cycle: {value: hwfet, unit: "-", source: "README, Baselines and fuel economy: HWFET row"}
      battery: {value: eq3, unit: "-", source: "README, Baselines: Eq. (3)"}
    udds-physical:
      cycle: {value: udds, unit: "-", source: "README, Two battery models: hevptm simulate --cycle udds --battery physical"}
      battery: {value: physical, unit: "-", source: "README, Two battery models"}
    hwfet-physical:
      cycle: {value: hwfet, unit: "-", source: "README, Two battery models: --cycle hwfet"}
      battery: {value: physical, unit: "-", source: "README, Two battery models"}
  information:
    levels-twins:
      vehicles: {value: 50, unit: "-", source: "README, Information levels: hevptm corridor --vehicles 50 --seed 0 --comm-range 500"}
      seed: {value: 0, unit: "-", source: "README, Information levels: seed 0"}
      comm-range: {value: 500, unit: m, source: "README, Information levels: --comm-range 500"}
      twin-driver: {value: [ideal, calibrated, human], unit: "-", source: "README, Information levels: --twin-driver ideal calibrated human"}
      info: {value: [none, spat, full], unit: "-", source: "README, Information levels: --info none spat full"}
  joint:
    fleet-20:
      source: {value: corridor, unit: "-", source: "README, Over the corridor study's vehicles: hevptm joint --source corridor --vehicles 20"}
      vehicles: {value: 20, unit: "-", source: "README, Over the corridor study's vehicles: --vehicles 20"}
      battery: {value: eq3, unit: "-", source: "README, Over the corridor study's vehicles: --battery eq3"}
      no-coordinated: {value: true, unit: "-", source: "README, Over the corridor study's vehicles: --no-coordinated"}
      no-plot: {value: true, unit: "-", source: "README, Over the corridor study's vehicles: --no-plot"}
      vehicle-run: {value: "@out/vehicles", unit: "-", source: "chosen: the store of saved corridor vehicles shared with the reference study"}
    corridor:
      source: {value: corridor, unit: "-", source: "README, Joint vs sequential: hevptm joint --source corridor --out DIR (the corridor vehicle, as driven through SUMO)"}
      vehicle-run: {value: "@out/main/eq3", unit: "-", source: "chosen: the main study's saved vehicle (the same seed, release and lane) instead of two more SUMO runs"}
    udds-300s:
      duration: {value: 300, unit: s, source: "README, Joint vs sequential: hevptm joint --out DIR (UDDS 0-300 s, both batteries)"}
    udds-100s:
      duration: {value: 100, unit: s, source: "README, Joint vs sequential: hevptm joint --duration 100 --out DIR"}
  ranges:
    ideal-human:
      vehicles: {value: 20, unit: "-", source: "README, The corridor study: hevptm corridor --vehicles 20 --seed 0"}
      seed: {value: 0, unit: "-", source: "README, The corridor study: seed 0"}
      comm-range: {value: [200, 300, 500, 800], unit: m, source: "README, The corridor study: --comm-range 200 300 500 800"}
      twin-driver: {value: [ideal, human], unit: "-", source: "README, The corridor study: --twin-driver ideal human"}
  corridor:
    isolated:
      vehicles: {value: 50, unit: "-", source: "README, Designs: hevptm corridor --vehicles 50 --seed 0 --design isolated"}
      seed: {value: 0, unit: "-", source: "README, Designs: seed 0"}
      design: {value: isolated, unit: "-", source: "README, Designs: the default design"}
    batched:
      vehicles: {value: 50, unit: "-", source: "README, Designs: hevptm corridor --vehicles 50 --seed 0 --design batched"}
      seed: {value: 0, unit: "-", source: "README, Designs: seed 0"}
      design: {value: batched, unit: "-", source: "README, Designs: the earlier design, for comparison"}
    isolated-20:
      vehicles: {value: 20, unit: "-", source: "README, Designs: the 20-vehicle rows"}
      seed: {value: 0, unit: "-", source: "README, Designs: seed 0"}
      design: {value: isolated, unit: "-", source: "README, Designs"}
    batched-20:
      vehicles: {value: 20, unit: "-", source: "README, Designs: the 20-vehicle rows"}
      seed: {value: 0, unit: "-", source: "README, Designs: seed 0"}
      design: {value: batched, unit: "-", source: "README, Designs"}
  sweep:
    comm_range:
      spec: {value: data/sweeps/comm_range.yaml, unit: "-", source: "README, Sweeps: the shipped example"}
  attribution:
    main-ideal-eq3:
      vehicles: {value: 1, unit: "-", source: "README, Where the saving comes from: hevptm attribution --vehicles 1"}
      twin-driver: {value: ideal, unit: "-", source: "README, Where the saving comes from: --twin-driver ideal"}
      battery: {value: eq3, unit: "-", source: "README, Where the saving comes from: --battery eq3"}
  solvers:
    all-eq3:
      stage: {value: all, unit: "-", source: "README, Solver comparison: hevptm solvers --stage all --cycle udds"}
      cycle: {value: udds, unit: "-", source: "README, Solver comparison"}
      battery: {value: eq3, unit: "-", source: "README, Solver comparison: Eq. (3)"}
    all-physical:
      stage: {value: all, unit: "-", source: "README, Solver comparison: --battery physical"}
      cycle: {value: udds, unit: "-", source: "README, Solver comparison"}
      battery: {value: physical, unit: "-", source: "README, Solver comparison: the physical battery"}
  reference:
    vehicles-2:
      vehicles: {value: 2, unit: "-", source: "README, A global reference on single approaches: hevptm reference --out DIR (2 vehicles, both batteries, coarse and fine grids)"}
      vehicle-run: {value: "@out/vehicles", unit: "-", source: "chosen: the store of saved corridor vehicles shared with the joint fleet"}
  cabin_preview:
    udds:
      cycle: {value: udds, unit: "-", source: "README, Stage II without, with and with a degraded speed preview: hevptm cabin-preview --cycle udds"}
  cabin:
    hmpc:
      cycle: {value: udds, unit: "-", source: "README, Stages: the H-MPC on UDDS"}
      controller: {value: hmpc, unit: "-", source: "README, Stages: II-a/II-b, the H-MPC against the constant set-point"}
