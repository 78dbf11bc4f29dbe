# PSR1: public service robot (delivery, patrol), active-caster holonomic omnidirectional base.
# Modelled as three tangential omni wheels; front and rear lasers (Lee & Chung 2006, Fig. 1).
name: psr1
drive: omni
mass: 150.0
height: 1.3
footprint:
  polygon: [[0.35, -0.30], [0.35, 0.30], [-0.35, 0.30], [-0.35, -0.30]]
limits: {max_linear: 0.7, max_angular: 1.0, max_linear_accel: 0.5, max_angular_accel: 1.0}
wheels: {radius: 0.08, placement_radius: 0.30, count: 3, first_angle_deg: 0}
odometry:
  wheel_scales: [1.004, 0.998, 1.001]
  placement_radius_scale: 1.008
  slip_k: 0.005
  encoder_ticks_per_rev: 4096
lasers:
  - {name: front, pose: [0.33, 0.0, 0.0], height: 0.30, fov_deg: 180, resolution_deg: 1.0,
     range_min: 0.02, range_max: 8.0, noise_sd: 0.01, rate_hz: 10}
  - {name: rear, pose: [-0.33, 0.0, 180.0], height: 0.30, fov_deg: 180, resolution_deg: 1.0,
     range_min: 0.02, range_max: 8.0, noise_sd: 0.01, rate_hz: 10}
