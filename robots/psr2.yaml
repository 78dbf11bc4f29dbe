# PSR2: smaller public service robot (delivery, floor cleaning), holonomic omnidirectional base.
# Modelled as four tangential omni wheels; one front laser (Lee & Chung 2006, Fig. 1).
name: psr2
drive: omni
mass: 90.0
height: 1.1
footprint:
  polygon: [[0.28, -0.25], [0.28, 0.25], [-0.28, 0.25], [-0.28, -0.25]]
limits: {max_linear: 0.8, max_angular: 1.2, max_linear_accel: 0.6, max_angular_accel: 1.2}
wheels: {radius: 0.07, placement_radius: 0.25, count: 4, first_angle_deg: 45}
odometry:
  wheel_scales: [1.003, 0.997, 1.002, 0.999]
  placement_radius_scale: 0.995
  slip_k: 0.005
  encoder_ticks_per_rev: 4096
lasers:
  - {name: front, pose: [0.26, 0.0, 0.0], height: 0.25, fov_deg: 180, resolution_deg: 1.0,
     range_min: 0.02, range_max: 8.0, noise_sd: 0.01, rate_hz: 10}
