name: bot
mass: 30
footprint: {radius: 0.3}
limits: {max_linear: 1.0, max_angular: 2.0, max_linear_accel: 1.0, max_angular_accel: 3.0}
wheels: {radius: 0.1, base: 0.4}
lasers:
  - {name: front, pose: [0.2, 0, 0], fov_deg: 180, resolution_deg: 2, range_max: 8,
     rate_hz: 10}
