# Delayed scans: Jinny tracks its path up the hall from a known start; from 15 s to 30 s every
# scan reaches the localizer 0.3 s after it was taken, with the odometry of its arrival (0.15 m
# further on at 0.5 m/s, up to 20 deg turned at the goal); after the span the held scans arrive
# first. The localizer keeps tracking: local (P5) and on its path (P12) throughout, publishing
# its pose (P16) or, while a late scan reads as a dynamic scene, dead reckoning (P15); never
# unknown, never 0.5 m off, and back in P16 when the scans are on time again.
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
  - {kind: scan_delay, from: 15, until: 30, delay: 0.3}
expect:
  published_error: {max_below: 0.5, max_angle_below_deg: 10}
  markings:
    - {places: [P5, P7, P12, P16], window: [0, 15]}
  throughout:
    - {places: [P5, P12], window: [15, 40]}
    - {places: [P16], window: [32, 40]}
  never: [P17]
  pose_error: {max_below: 0.5, window: [0, 40]}
