# PSR2 (holonomic) delivers between offices from a known initial pose (P14) while people walk in
# the corridor. When they crowd the laser (corruption ratio > 50 %) the scene is dynamic: the
# design of the paper's Fig. 8 skips the update and publishes dead reckoning (P4/P11/P15), then
# returns to the localizer's pose (P16). So the robot may leave P16 for P15; what the design
# promises is that its position is never unknown (never P17), the search never goes global (never
# P6) and it never falls back to random motion (never P13): it stays on planned paths (P12),
# publishing P16 or P15, with the same bounded error.
world: ../../sim/worlds/office.yaml
robot: ../../robots/psr2.yaml
start: [3.0, 6.0, 0]
seed: 1
duration: 60
localization:
  initial_pose: known
behaviour:
  goals: [[3.0, 9.5], [10.0, 2.5], [20.0, 6.0], [3.0, 6.0]]
  speed: 0.5
pedestrians:
  walkers:
    - {start: [22.0, 5.6], route: [[1.0, 5.6], [22.0, 5.6]], speed: 1.1}
    - {start: [1.0, 6.4], route: [[22.0, 6.4], [1.0, 6.4]], speed: 1.2}
    - {start: [12.0, 6.0], route: [[12.0, 9.0], [12.0, 6.0], [20.0, 6.0]], speed: 0.9}
expect:
  published_error: {max_below: 0.5, max_angle_below_deg: 10}
  markings:
    - {places: [P5, P7, P12, P16]}
  never: [P6, P13, P17]
  pose_error: {final_below: 0.2, max_below: 0.5, window: [1, 60]}
  goals_reached_at_least: 2
