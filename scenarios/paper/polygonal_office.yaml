# Polygonal environments (paper Sec. III-B): PSR1 in the office world with a line feature map
# extracted from the map. Scan lines that pass eq. (5) and (6) make the geometry polygonal (P1),
# so with a static scene the net selects RISF+ASF (P9). The robot starts at a known pose (P14)
# in a room, the localizer takes over (P16) and the robot drives through the corridor into the
# next room and back. (In the 2 m corridor itself the side walls fail eq. (6): at rho = 1 m a
# wall must span 115 deg of the scan to count as longer than 2 m.)
world: ../../sim/worlds/office.yaml
robot: ../../robots/psr1.yaml
start: [2.5, 2.5, 0]
seed: 1
duration: 40
localization:
  initial_pose: known
  feature_map: true
behaviour:
  goals: [[9.0, 2.5], [2.5, 2.5]]
  speed: 0.5
expect:
  published_error: {max_below: 0.5, max_angle_below_deg: 10}
  markings:
    - {places: [P1, P3, P9]}
    - {places: [P1, P5, P7, P9, P12, P16]}
  pose_error: {final_below: 0.15, max_below: 0.5, window: [2, 40]}
  converge_before: 5
