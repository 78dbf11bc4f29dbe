name: room
boundary: [[0, 0], [10, 0], [10, 8], [0, 8]]
circles:
  - {center: [5, 4], radius: 0.5}
