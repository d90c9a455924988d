# Force control on an inclined surface (docs/tasks.md, Task frames): a plane tilted 20 deg about
# the y axis, the graph's task frame aligned with it (task z = the plane's normal, task x = along
# the plane, down-slope to up-slope), 10 N along the normal and position control along the plane.
# The paper's arm, sensor and MVDFC graph (graphs/mvdfc.yaml, zeta = 3) with one key added:
# `task_frame`. Every graph position (the target) and every trace column ee.*, f_ext.*,
# f_sensed.*, f_cmd.* is in the task frame; ee_world.* and f_ext_world.* are the world's.
#
# Geometry (world x-z plane): normal n = (sin 20, cos 20); the plane passes through (0.5, -0.5),
# so offset = n.(0.5, -0.5) = -0.298836 m. The tool starts at rest 5 cm above that point along n,
# (0.517101, -0.453015) in the world; the target is 5 mm below the surface along n:
# task (x, z) = (0.640856, -0.303836), the contact point's task x = 0.640856.
description: MVDFC pressing 10 N on a plane tilted 20 deg about y, task frame aligned with it
duration: 3.0                    # s
physics_substeps: 1              # physics steps per 1 ms control period (ZOH torque)

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]       # m
  link_masses: [1.0, 1.0]        # kg, COM mid-link, I = m l^2 / 12
  tip_radius: 0.005              # m; the tool point is the sphere centre
  gravity_compensation: true
  initial_tool_position: [0.517101, -0.453015]   # world x, z: 5 cm above the plane along its normal

environment:
  objects:
    incline:                     # the half-space n.p <= offset, n = (sin 20, 0, cos 20)
      type: plane
      normal: [0.3420201433256687, 0.0, 0.9396926207859084]
      offset: -0.2988362387301199  # m
      stiffness: 50000           # N/m along the normal, the paper's K_z
      damping: 0                 # frictionless: the plane pushes only along its normal

sensors:
  force:
    dead_time: 0.01              # s, the paper's T
    cutoff_frequency: 0
    noise_std: 0

controller:
  axes: [x, z]
  control_period: 0.001          # s
  task_frame:                    # the task frame in the world: rotated 20 deg about y (x-z plane)
    rotation_axis: [0, 1, 0]
    rotation_angle: 20           # deg: task z = (sin 20, 0, cos 20) = the plane's normal
  nodes:
    target:                      # task frame: on the contact point's normal, 5 mm inside the plane
      type: target
      position: [0.640856, -0.303836]
    force_control:
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: force_error_integral
          gain: [0, 20]          # only the task z (the normal) is force controlled
          desired_force: [0, 10] # N along the normal
          enable_above: 1
          disable_below: 0.5
    admittance:
      type: virtual_dynamics
      reference: force_control
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: delayed_external_force
    impedance:
      type: impedance
      reference: admittance
      stiffness: 5000
      damping_ratio: 1

outputs:
  trace: true
  plot: true

# What it must show (tests/tasks/inclined_test.cc measures them and the world components too):
# the tool's drift along the plane (task x from the contact point) at most 1 mm over the whole run,
# the normal force within 0.1 N of 10 N at the end.
expect:
  - finite == 1
  - max(abs(ee.x - 0.640856), t=0..3) < 0.001
  - max(abs(f_ext.z - 10), t=2.5..3) < 0.1
  - abs(steady_state_error) < 0.1
