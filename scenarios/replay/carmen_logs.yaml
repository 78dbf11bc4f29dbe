# Localizer parameters for `dsloc replay <log> --map map.yaml --localization this.yaml` on the
# CARMEN logs of DSLOC_DATASETS_DIR/carmen (all eight, one set for all): one scan every 1-3 s and
# up to 1.5 m / 80 deg of odometry between two scans. The keys are those of a scenario's
# `localization:` block (scenarios/README.md); anything not given keeps the library default.
# Unknown start (1000 samples uniform over free space). Measured: core/MAPPING.md, "Replay".
thresholds:
  # The corruption ratio is measured against the dead-reckoning pose before the update: after
  # 1 m of odometry its error alone puts more than half the beams beyond 10 % range error, and
  # the paper's 50 % would call every scan "dynamic" (P4) and skip it (P11).
  corruption_percent: 80
# More updates in a row must fail before the detector calls the robot lost (sparse scans).
lost_after_updates: 40
# Sparse scans leave the best sample too far off for the 10 % band on many beams: the
# prediction and the estimate are matched with the scan on the map's distance field
# (core/localizer/estimate_refinement.h).
estimate_refinement: true
# With the matched prediction carrying the samples, the odometry's own noise is small: at the
# default 0.05 a 1 m step spreads the heading by sqrt(0.05) rad and the cloud diffuses.
motion_noise: [0.01, 0.01, 0.01, 0.01]
