# A tool wiping a frictionless plane (tests/runner/motion_metrics_test.cc): the paper's planar arm
# under a plain impedance (K = 5000 N/m, zeta 1) whose reference, a linear `trajectory`, sits 2 mm
# below the plane at z = -0.5 m: held for 0.2 s, then 5 cm along x at 0.1 m/s (t = 0.2..0.7 s),
# then held. In contact the impedance and the plane (50000 N/m) are springs in series:
# f = 5000 * 50000 / 55000 * 0.002 = 9.0909 N, 0.909 N short of the metrics' 10 N.
description: impedance wiping 5 cm over a plane at 0.1 m/s, reference 2 mm into it
duration: 0.9                    # s
physics_substeps: 1

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]       # m
  link_masses: [1.0, 1.0]        # kg
  tip_radius: 0.005              # m
  gravity_compensation: true
  initial_tool_position: [0.45, -0.499]   # at rest, 1 mm above the plane

environment:
  objects:
    floor:                       # the half-space z <= -0.5
      type: plane
      normal: [0, 0, 1]
      offset: -0.5               # m
      stiffness: 50000           # N/m
      damping: 0

sensors:
  force:
    dead_time: 0
    cutoff_frequency: 0
    noise_std: 0

controller:
  axes: [x, z]
  control_period: 0.001          # s
  nodes:
    target:
      type: trajectory
      interpolation: linear
      start: [0.45, -0.502]
      waypoints:
        - {position: [0.45, -0.502], time: 0.2}   # held
        - {position: [0.50, -0.502], time: 0.7}   # 5 cm along x at 0.1 m/s
    impedance:
      type: impedance
      reference: target
      stiffness: 5000
      damping_ratio: 1

metrics:
  axis: z
  desired_force: 10              # N

outputs:
  trace: true
  plot: true
