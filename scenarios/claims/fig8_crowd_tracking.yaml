# Fig. 8 on a moving robot (the paper's Jinny stands; this is the case its claim is about in
# service: a tour group walks along with the guide robot). Jinny tracks a path up the hall from a
# known pose (P14 -> P16/P12); from 8 s five visitors (1 m/s) come from the sides and walk round it
# on a ring that moves with it (slots fixed in the hall's frame, 1.0-1.6 m from its centre), and
# at 40 s they walk on to the far end. When they cover more than half of the scan the scene is
# dynamic: the update is skipped and the position comes from dead reckoning (P4/P11/P15), then the
# localizer takes over again (P3/P10/P16). The claim asserted: the max error while the crowd is
# there is lower with status switching than when always updating with RISF.
#
# Measured (scenarios/README.md has the commands): the claim does NOT hold here. RISF scores the
# scan robustly enough that always updating stays within ~0.03 m, while dead reckoning drifts with
# Jinny's odometry errors once the robot moves, and the long skips can end in the lost detector
# (P17) and a wrong re-localisation. The scenario's CTest pins that known failure.
world: ../../sim/worlds/exhibition_hall.yaml
robot: ../../robots/jinny.yaml
start: [4.0, 6.5, 90]
seed: 1
duration: 75
localization:
  initial_pose: known
behaviour:
  goals: [[4.2, 27.9], [5.0, 8.0]]
  speed: 0.5
pedestrians:
  walkers:
    - {start: [1.0, 14.0], radius: 0.3, speed: 1.0,
       gather: {target: robot, ring_radius: 1.6, slot_deg: 90, from: 8, until: 40, leave_to: [1.0, 33.5]}}
    - {start: [9.0, 14.0], radius: 0.3, speed: 1.0,
       gather: {target: robot, ring_radius: 1.2, slot_deg: 45, from: 10, until: 40, leave_to: [9.0, 33.5]}}
    - {start: [1.0, 16.0], radius: 0.3, speed: 1.0,
       gather: {target: robot, ring_radius: 1.2, slot_deg: 135, from: 12, until: 40, leave_to: [1.0, 33.5]}}
    - {start: [9.0, 16.0], radius: 0.3, speed: 1.0,
       gather: {target: robot, ring_radius: 1.0, slot_deg: 10, from: 14, until: 40, leave_to: [9.0, 33.5]}}
    - {start: [1.0, 18.0], radius: 0.3, speed: 1.0,
       gather: {target: robot, ring_radius: 1.0, slot_deg: 170, from: 16, until: 40, leave_to: [1.0, 33.5]}}
expect:
  markings:
    - {places: [P2, P3, P5, P7, P10, P12, P16]}
    - {places: [P2, P4, P5, P8, P11, P12, P15], window: [8, 40]}   # the crowd: dynamic
    - {places: [P2, P3, P5, P7, P10, P12, P16], window: [8, 75]}   # the localizer again
  never: [P17]                      # the position is never unknown
  measures:
    - {measure: corruption_percent, max_above: 50, window: [16, 40]}
    # Walking back down the hall alone: the static level of the hall seen while moving (median
    # 14 %, the 5 cm map drawing pillars and tables a little differently from the world).
    - {measure: corruption_percent, max_below: 20, window: [55, 75]}
  pose_error: {max_below: 0.5, window: [16, 45]}   # while the crowd is there (and the comparison)
  beats_always_update: true
