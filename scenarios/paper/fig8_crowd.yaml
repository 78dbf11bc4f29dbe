# Paper Fig. 8: Jinny stands while tracking; one visitor comes close (corruption ratio ~13 %),
# more gather (~30-49 %, still static and reliable), a crowd surrounds the robot (> 50 %: dynamic,
# the update is skipped and the position comes from dead reckoning, P4/P11/P15), then everyone
# leaves (back to the static level, ~5 % here) and the localizer takes over again (P3/P10/P16).
world: ../../sim/worlds/exhibition_hall.yaml
robot: ../../robots/jinny.yaml
start: [5.0, 18.0, 90]
seed: 1
duration: 60
motion:
  segments: [{duration: 60}]       # standing
localization:
  initial_pose: known
pedestrians:
  walkers:
    - {start: [1.5, 30.0], radius: 0.3, speed: 1.0,
       gather: {target: robot, ring_radius: 1.6, slot_deg: 90, from: 0, until: 38, leave_to: [2.0, 1.5]}}
    - {start: [8.5, 30.0], radius: 0.3, speed: 1.0,
       gather: {target: robot, ring_radius: 1.2, slot_deg: 45, from: 12, until: 38, leave_to: [8.0, 1.5]}}
    - {start: [1.5, 30.5], radius: 0.3, speed: 1.0,
       gather: {target: robot, ring_radius: 1.2, slot_deg: 135, from: 12, until: 38, leave_to: [2.0, 1.5]}}
    - {start: [8.5, 30.5], radius: 0.3, speed: 1.0,
       gather: {target: robot, ring_radius: 1.0, slot_deg: 10, from: 22, until: 38, leave_to: [8.0, 1.5]}}
    - {start: [1.5, 31.0], radius: 0.3, speed: 1.0,
       gather: {target: robot, ring_radius: 1.0, slot_deg: 170, from: 22, until: 38, leave_to: [2.0, 1.5]}}
expect:
  published_error: {max_below: 0.5, max_angle_below_deg: 10}
  markings:
    - {places: [P2, P3, P5, P7, P10, P12, P16]}
    - {places: [P2, P4, P5, P8, P11, P12, P15]}
    # Back to the localizer once the crowd leaves (38 s), for good. While it stands round the
    # robot near the threshold the net may return to P16 for a scan or two (Fig. 8(b): 49.8 % is
    # still static); those returns are not this one, hence the window.
    - {places: [P2, P3, P5, P7, P10, P12, P16], window: [38, 60], stay: true}
  measures:
    - {measure: corruption_percent, max_above: 50, window: [22, 38]}
    # After the crowd left: back to the static level of this hall (pillar and table silhouettes
    # that the 5 cm map draws a little differently from the world: ~4-9 % of the beams).
    - {measure: corruption_percent, max_below: 12, window: [50, 60]}
  pose_error: {window: [24, 45]}    # while the crowd is there: the window of the comparison below
  # The robot stands, so dead reckoning is exact and skipping the crowded scans can only keep the
  # estimate where it was; always updating with RISF rarely hurts here either. What this asserts
  # is that switching is not worse (a tie within 1 mm counts, and says "a tie, no gain"), not
  # that it is better: scenarios/claims/fig8_crowd_tracking.yaml compares the two on a moving robot.
  not_worse_than_always_update: {tie_within: 0.001}
