# Real output files of earlier runs, one folder each, for tests/test_reproduce_readme.py: the keys a
# study's extractor (studies/reproduce.py) gives on them are the keys of that study's format, which
# the README's marked tables of runs not yet in data/reproduce/numbers-full.json must use.
#
#   name -> study: the registered study whose extractor reads the files
#           dirs: folders of this directory (their keys are pooled with the study's other entries)
#           runs: the runs of the full profile (data/reproduce/profiles.yaml) they stand for
#           entered_as: the run whose figures the README prints from these very files, while
#                       numbers-full.json does not hold it (its marked figures must agree with them)
#           rows_alike: regular expressions; keys that differ only where these match have the same
#                       fields (files of a smaller run than the full profile's)
#           source: the command that wrote the files, and when
information:
  study: information
  dirs: [information]
  runs: [levels-twins]
  entered_as: levels-twins
  source: "ranges.csv of `hevptm corridor --vehicles 50 --seed 0 --comm-range 500 --twin-driver ideal calibrated human --info none spat full --workers 2 --out DIR`, 20 Dec 2026 03:00-04:04 UTC, code of commit 08a811f (README, Information levels)"
corridor:
  study: corridor
  dirs: [corridor]
  runs: [isolated, batched, isolated-20, batched-20]
  source: "summary.json of the study ideal_500m_full of the same run (50 vehicles, isolated design, seed 0, ideal twins, 500 m: the corridor study's default run); the README's designs table is of an earlier run, 14 Dec 2026 (its maximum, 51.5 %, is 51.4 % here)"
attribution:
  study: attribution
  dirs: [attribution]
  runs: [main-ideal-eq3]
  entered_as: main-ideal-eq3
  source: "steps.csv and summary.json of `hevptm attribution --vehicles 20 --seed 0 --workers 2 --out DIR`, 20 Dec 2026 04:04-04:41 UTC (its main study's vehicle gives the README's eight rows to the printed digit, its fleet the two fleet tables)"
joint-udds-100s:
  study: joint
  dirs: [joint-udds-100s]
  runs: [udds-300s, corridor]
  source: "summary.json of run joint/udds-100s (`hevptm joint --duration 100 --out DIR`, both batteries) of the `hevptm reproduce --profile full` run of 20 Dec 2026 00:52-01:06 UTC whose numbers.json is data/reproduce/numbers-full.json: the summary of every `hevptm joint` run without --vehicles"
joint-full-udds:
  study: joint
  dirs: [joint-udds-eq3, joint-udds-physical]
  runs: [udds-300s, corridor]
  source: "summary.json of `hevptm joint --duration 0 --battery eq3 --out DIR` and of `--battery physical`, 20 Dec 2026 from 04:42 UTC, code of commit a4bbf9f (README, the dominance keys on the full UDDS)"
solvers-eq3:
  study: solvers
  dirs: [solvers-eq3]
  runs: [all-eq3, all-physical]
  entered_as: all-eq3
  source: "table.csv of `hevptm solvers --stage all --cycle udds --battery eq3 --out DIR`, 20 Dec 2026 04:00-04:17 UTC (README, Solver comparison: the Eq. (3) table)"
solvers-physical:
  study: solvers
  dirs: [solvers-physical]
  runs: [all-physical]
  entered_as: all-physical
  source: "table.csv of `hevptm solvers --stage all --cycle udds --battery physical --out DIR`, 20 Dec 2026 04:18-04:26 UTC (README, Solver comparison: the physical table)"
cabin_preview:
  study: cabin_preview
  dirs: [cabin_preview]
  runs: [udds]
  entered_as: udds
  source: "preview_curve.csv and summary.json of `hevptm cabin-preview --cycle udds --out DIR`, 20 Dec 2026, finished 01:27 UTC (README, Stage II without, with and with a degraded speed preview)"
reference:
  study: reference
  dirs: [reference]
  runs: [vehicles-2]
  rows_alike: ["^(eq3|physical)[.]veh_[0-9]{3}_[0-9]+"]
  source: "approaches.csv and summary.json of `hevptm reference --vehicles 1 --max-approaches 1 --battery eq3 --out DIR`, 20 Dec 2026, finished 00:24 UTC: one approach of the full profile's ten per battery (every approach and battery has the same fields)"
sweep:
  study: sweep
  dirs: [sweep]
  runs: [comm_range]
  rows_alike: ["comm_range_m=[0-9]+"]
  source: "summary.csv of run sweep/comm_range (`hevptm sweep --spec data/sweeps/comm_range_quick.yaml`: 200 and 600 m of the full spec's 200, 400, 600 and 800 m, 2 seeds, 1 vehicle a seed; every scenario has the same fields) of a `hevptm reproduce --profile quick` run, 20 Dec 2026 00:45 UTC"
ranges:
  study: ranges
  dirs: [ranges]
  runs: [ideal-human]
  rows_alike: ["^(ideal|human)_[0-9]+m"]
  source: "ranges.csv of run ranges/ideal-human (`hevptm corridor --vehicles 2 --seed 0 --comm-range 200 500 --twin-driver ideal human`: 200 and 500 m of the full profile's 200, 300, 500 and 800 m; every range and twin driver has the same fields) of a `hevptm reproduce --profile quick` run, 20 Dec 2026 00:41 UTC"
joint-fleet:
  study: joint
  dirs: [joint-fleet]
  runs: [fleet-20]
  source: "fleet_summary.json written by studies/joint_fleet.py (`hevptm joint --source corridor --vehicles N`) for a test's fleet of three stand-in vehicles (tests/test_joint_fleet.py), 20 Dec 2026 06:48 UTC: the fields of every fleet summary, not figures of the corridor"
cabin:
  study: cabin
  dirs: [cabin]
  runs: [hmpc]
  entered_as: hmpc
  source: "summary.json of run cabin/hmpc (`hevptm cabin --cycle udds --controller hmpc --out DIR`) of the `hevptm reproduce --profile full --workers 2` run started 20 Dec 2026 05:38 UTC on the code of commit edead42 (finished before the rest of that run)"
