# The default campaign of workflow/Snakefile: small enough to run in a few minutes on 2 cores,
# large enough for the calibrator's defaults (Huber loss, cubic linearity correction, which
# needs >= 4 beam energies with >= 50 selected training events each: measured with this
# file, 2280 of the 5000 simulated pions are selected even-numbered training events, about
# 460 per energy). docs/CAMPAIGNS.md explains every key.
#
# Relative paths: `sdhcal` and the *_flagfiles are taken relative to the repository root
# (the folder above workflow/) when they are not absolute; `results` and `hit_files` are
# relative to the working directory (the repository root when run as documented).

# The sdhcal binary (built by `./dev build`).
sdhcal: build/sdhcal

# Every output goes below this folder.
results: campaign

# Base seed. File f of run r is simulated with seed = seed * 10^9 + r * 1000 + f, so every
# file has its own seed, fixed by the configuration alone.
seed: 1

# Cascade model of the simulated runs (sdhcal simulate --model).
model: baseline

# Beam runs: one run per particle and energy (integer GeV). events_per_energy is split over
# files_per_energy files (the first files get one event more when it does not divide).
# Calibration and the report use the pi- runs; separation needs e- and pi-.
campaign:
  pi-:
    energies: [10, 20, 30, 50, 80]
    events_per_energy: 1000
    files_per_energy: 2
  e-:
    energies: [10, 30, 50]
    events_per_energy: 400
    files_per_energy: 1

# Existing hit files (real beam runs, .slcio / .h5 / .csv) used instead of simulating, per
# particle and energy; that energy must be listed under campaign. The files must carry
# `particle` and `energy_gev` in their run metadata (sdhcal reads them from there). Their
# outputs go under sample name `data_label` instead of the model name. Example:
#   hit_files:
#     pi-:
#       10: [/data/sdhcal/run730716.slcio, /data/sdhcal/run730717.slcio]
hit_files: {}
data_label: data

# Split every hit file into this many contiguous event ranges, one reco/effmap job each,
# merged with `sdhcal merge` into exactly what one job writes. 1 = no sharding (and no use of
# `sdhcal merge`).
shards_per_file: 1

# Track-observable comparison (sdhcal compare): the campaign's pi- runs are the reference;
# each model listed here is simulated at these energies and compared with it. models: []
# compares the campaign's pi- energies only.
compare:
  models: [high_multiplicity]
  energies: [10, 50]
  events_per_energy: 500
  files_per_energy: 1

# sdhcal evaluate (HT tracks against the simulation truth) for every simulated run.
evaluate: true

# Flag files (configs/*.flags) and extra flags, per step. The reco flags also go to effmap
# and evaluate, which reconstruct the tracks again.
simulate_flagfiles: [configs/sdhcal2012.flags]
simulate_flags: []
reco_flagfiles: [configs/sdhcal2012.flags, configs/hough_paper.flags]
reco_flags: []
effmap_flags: []
evaluate_flags: []
# Empty: the calibrator's defaults. The paper's plain least chi2: [configs/calib_paper.flags].
calibrate_flagfiles: []
calibrate_flags: []
report_flags: []
separation_flags: []
compare_flags: []

# Resources per rule: threads (sdhcal --threads; outputs do not depend on it), memory in MB
# and run time in minutes (what the Slurm profile asks sbatch for).
threads:
  simulate: 1
  reco: 1
  merge: 1
  effmap: 1
  evaluate: 1
  calibrate: 1
  report: 2
  separation: 1
  compare: 1
mem_mb:
  default: 1000
runtime_min:
  default: 30
  report: 60
