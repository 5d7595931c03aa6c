# The campaign of tests/cluster/slurm_local.sh (given with --configfile on top of config.yaml):
# 2 energies x 2 files x 200 events of pi- and of e-. With 2 beam energies the calibrator's
# default cubic linearity correction cannot be fitted (it needs 4 energies); a linear one in
# ln E (degree 1, two peaks) can, and keeps the correction code path in the test.
campaign:
  pi-:
    energies: [10, 40]
    events_per_energy: 400
    files_per_energy: 2
  e-:
    energies: [10, 40]
    events_per_energy: 400
    files_per_energy: 2
compare:
  models: []
calibrate_flags: [--linearity_degree=1]
