# Odometry slip burst, a fault the localizer does NOT survive yet (pinned as a known failure):
# Jinny tracks its path up the hall from a known start; from 15 s to 18 s the wheels spin and the
# odometry reports 3 x the motion made. Every sample is predicted 3 x too far (the motion noise
# scales with the reported motion, so the cloud does not cover the truth), the scan update lags
# behind, and for a few scans the estimate is published (P16) 0.5-0.75 m off while 60-70 % of the
# beams still agree with it (reliability >= 50 %) and the corruption ratio against dead
# reckoning stays below 50 % (the dead-reckoning pose is reset to the estimate on every P16
# scan). Its CTest passes while the published-error check fails; see scenarios/README.md (Faults).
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
  - {kind: odometry_slip, from: 15, until: 18, factor: 3}
expect:
  published_error: {max_below: 0.5, max_angle_below_deg: 10}
  markings:
    - {places: [P5, P7, P12, P16], window: [0, 15]}
