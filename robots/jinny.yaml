# Jinny: the exhibition-hall guide robot, two-wheel differential drive (Lee & Chung 2006, Fig. 1).
name: jinny
drive: differential
mass: 120.0            # kg
height: 1.4            # m
footprint: {radius: 0.40}
limits: {max_linear: 0.8, max_angular: 1.2, max_linear_accel: 0.6, max_angular_accel: 1.5}
wheels: {radius: 0.10, base: 0.52}
odometry:
  left_wheel_scale: 1.003     # UMBmark Ed = right/left = 0.994
  right_wheel_scale: 0.997
  wheel_base_scale: 1.01      # Eb
  slip_k: 0.004               # sqrt(m)
  encoder_ticks_per_rev: 8192
lasers:
  - {name: front, pose: [0.25, 0.0, 0.0], height: 0.35, fov_deg: 180, resolution_deg: 1.0,
     range_min: 0.02, range_max: 8.0, noise_sd: 0.01, dropout: 0.002, rate_hz: 10}
