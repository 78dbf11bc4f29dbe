# Kidnapped robot (not in the paper). Jinny starts from a known pose (P14 -> P16/P12)
# and tracks planned paths up the hall; at 20 s it is carried to the far end and turned round
# (teleported: the odometry does not notice). The scan no longer fits the estimate, the lost
# detector spreads the samples again, the net leaves P16 for P6/P17 and random motion (P13), and
# the robot localises again (back to P16/P12). No marking is scripted: each comes from the measures.
world: ../../sim/worlds/exhibition_hall.yaml
robot: ../../robots/jinny.yaml
start: [4.0, 6.5, 90]
seed: 1
duration: 90
localization:
  initial_pose: known
  # The global re-search uses fig6_global_to_local's settings, and draws the respread (and
  # Augmented MCL's random samples) from 20 x 1000 uniform poses weighed by the scan.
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
events:
  - {at: 20, kidnap: [7.0, 28.5, 180]}
expect:
  published_error: {max_below: 0.5, max_angle_below_deg: 10}
  markings:
    - {places: [P5, P7, P12, P16], window: [0, 20]}
    - {places: [P6, P13, P17], window: [20, 30]}
    - {places: [P5, P7, P12, P16], window: [20, 90]}
  pose_error: {max_below: 0.3, window: [1, 20], final_below: 0.10, final_angle_below_deg: 3}
