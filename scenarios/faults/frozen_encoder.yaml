# Frozen encoder: Jinny tracks its path up the hall from a known start; from 15 s to 18 s the
# odometry reports no motion while the robot drives on at 0.5 m/s. No prediction moves the
# samples, and the scan stops agreeing with the dead-reckoning pose (the last published position,
# standing still). Once more than 10 % of the beams disagree, the localizer matches that pose
# again in a window around it (re-registration, core/LOCALIZER.md; with no reported motion any
# offset counts) and carries the samples onto a match that explains the scan better: the
# published position (P16) follows the robot through the freeze. It is never unknown (P17) and
# never 0.5 m off.
world: ../../sim/worlds/exhibition_hall.yaml
robot: ../../robots/jinny.yaml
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
  # An exact map: a convergence more than 20 % of the beams read through is not confirmed.
  ambiguity_max_long_percent: 20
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
  throughout:
    - {places: [P5, P12, P16], window: [15, 20]}
  never: [P17]
  pose_error: {max_below: 0.5, window: [0, 40]}
