# Frozen encoder, a fault the localizer does NOT survive yet (pinned as a known failure): Jinny
# tracks its path up the hall from a known start; from 15 s to 18 s the odometry reports no
# motion while the robot drives on at 0.5 m/s. No prediction moves the samples (and no motion
# noise spreads them), so the estimate stays behind the robot; it is published (P16) more than
# 0.5 m off from about 1 s into the freeze while 55-72 % of the beams still agree with it, until
# the corruption ratio passes 50 % (P15). After the freeze the estimate, now 1.5 m behind along
# the aisle, is published again while 51-58 % of the beams agree. Its CTest passes while the
# published-error check fails; see scenarios/README.md (Faults).
world: ../../../sim/worlds/exhibition_hall.yaml
robot: ../../../robots/jinny.yaml
start: [4.0, 6.5, 90]
seed: 1
duration: 40
localization:
  initial_pose: known
  # kidnapped.yaml's settings: a robot that does get lost searches the hall as fig6 does.
  motion_noise: [0.1, 0.1, 0.1, 0.1]
  roughening_xy: 0.01
  roughening_deg: 0.3
  unreliable_roughening: 8
  resample_ess_fraction: 0.3
  lost_after_updates: 25
  augmented_alpha_slow: 0.01
  augmented_alpha_fast: 0.2
  spread_candidates: 20
behaviour:
  goals: [[4.2, 27.9], [5.0, 8.0]]
  speed: 0.5
  explore_speed: 0.4
faults:
  - {kind: frozen_encoder, from: 15, until: 18}
expect:
  published_error: {max_below: 0.5, max_angle_below_deg: 10}
  markings:
    - {places: [P5, P7, P12, P16], window: [0, 15]}
