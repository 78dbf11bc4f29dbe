# Paper Fig. 6: from global positioning to local tracking. Jinny in the 10 m x 35 m hall does not
# know where it is; 1000 samples start uniformly over the free space. It explores randomly (P13)
# while the position is unknown (P17); the estimate becomes reliable (P7) while the samples are
# still spread (P6), then the samples converge (P5) and the localizer's pose is published (P16),
# and the robot tracks planned paths (P12). No marking is scripted: each comes from the measures.
world: ../../sim/worlds/exhibition_hall.yaml
robot: ../../robots/jinny.yaml
start: [3.9, 14.5, -1]
seed: 1
duration: 120
localization:
  initial_pose: unknown
  samples: {global: 1000, local: 300}
  # Global search in a hall with look-alike places: more motion noise than for tracking, a
  # larger jitter while the estimate is unreliable (P8) so a cloud that collapsed next to the
  # true pose can still reach it, a patient lost detector, and Augmented MCL's random samples
  # when the scores fall (fresh hypotheses after a wrong convergence). The start, respreads and
  # random samples are drawn from 20 x as many uniform poses weighed by the scan.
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
expect:
  published_error: {max_below: 0.5, max_angle_below_deg: 10}
  markings:
    - {places: [P2, P3, P6, P8, P10, P13, P17]}
    - {places: [P2, P3, P6, P7, P10, P13, P17]}
    - {places: [P2, P3, P5, P7, P10, P12, P16]}
  pose_error: {final_below: 0.10, final_angle_below_deg: 3}
