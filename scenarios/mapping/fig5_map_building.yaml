# Paper Fig. 5: map building in the 10 m x 35 m hall. Jinny drives a loop (up the x = 6.5 m lane,
# a U-turn between the pillar rows, down the x = 3.6 m lane, a U-turn back) with its drifting
# wheel odometry while several people walk the side lanes and cross its path. `dsloc map build`
# registers every scan against all previous ones and accumulates original or modified HIMM.
# A sim scenario (no `expect:`): tests/tools/cli_map_test.cc builds the four maps and checks them.
world: ../../sim/worlds/exhibition_hall.yaml
robot: ../../robots/jinny.yaml
start: [6.5, 4.0, 90]
seed: 5
duration: 74
motion:
  segments:
    - {duration: 28, vx: 0.5}
    - {duration: 9, vx: 0.5, w_deg: 20}
    - {duration: 28, vx: 0.5}
    - {duration: 9, vx: 0.5, w_deg: 20}
pedestrians:
  walkers:
    - {start: [8.4, 3.0], route: [[8.4, 33.0], [8.4, 3.0]], loop: true, speed: 1.0}
    - {start: [1.7, 32.0], route: [[1.7, 3.0], [1.7, 32.0]], loop: true, speed: 0.9}
    - {start: [2.0, 11.0], route: [[8.0, 11.0], [2.0, 11.0]], loop: true, speed: 0.8}
    - {start: [8.0, 21.0], route: [[2.0, 21.0], [8.0, 21.0]], loop: true, speed: 0.8}
    - {start: [4.2, 33.0], route: [[6.0, 27.5], [4.2, 33.0]], loop: true, speed: 0.7}
