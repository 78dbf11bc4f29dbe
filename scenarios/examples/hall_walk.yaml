# Jinny drives a loop through the exhibition hall while visitors walk, stroll in a group, enter
# through a spawner and gather around the robot when it stops. The main demo of `dsloc sim`.
world: ../../sim/worlds/exhibition_hall.yaml
robot: ../../robots/jinny.yaml
start: [4.0, 6.5, 90]     # x, y (m), heading (deg)
seed: 7
duration: 60              # s
motion:
  segments:
    - {duration: 20, vx: 0.6}
    - {duration: 5, vx: 0.2, w_deg: 36}
    - {duration: 10}                     # stands still: people gather
    - {duration: 5, vx: 0.2, w_deg: 36}
    - {duration: 20, vx: 0.5}
pedestrians:
  walkers:
    - {start: [1.5, 2.0], route: [[1.5, 33.0], [8.5, 33.0], [8.5, 2.0]]}
    - {start: [8.5, 30.0], route: [[8.5, 2.0], [1.5, 2.0], [1.5, 30.0]]}
    - {start: [4.0, 28.0], route: [[6.0, 11.0], [4.0, 28.0]], speed: 1.0}
  groups:
    - {size: 3, start: [3.5, 14.0], route: [[3.5, 27.5], [6.5, 27.5], [6.5, 14.0]], speed: 0.9}
  spawners:
    - {at: [5.0, 1.0], first: 2, every: 6, count: 5, loop: false, despawn_at_end: true,
       route: [[5.0, 11.0], [8.0, 33.5]]}
  gatherings:
    - {size: 4, start: [2.0, 20.0], spread: 0.8,
       gather: {target: robot, ring_radius: 1.0, from: 24, until: 34, leave_to: [1.0, 33.5]}}
