# Localizer parameters for `dsloc replay <log> --map map.yaml --localization this.yaml` on the
# CARMEN logs of DSLOC_DATASETS_DIR/carmen (Intel, ACES, Freiburg 101): one scan every 1-3 s and
# up to 1 m / 30 deg of odometry between two scans. The keys are those of a scenario's
# `localization:` block (scenarios/README.md); anything not given keeps the library default.
thresholds:
  # The corruption ratio is measured against the dead-reckoning pose before the update: after
  # 1 m of odometry its error alone puts more than half the beams beyond 10 % range error, and
  # the paper's 50 % would call every scan "dynamic" (P4) and skip it (P11).
  corruption_percent: 80
# More updates in a row must fail before the detector calls the robot lost (sparse scans).
lost_after_updates: 40
