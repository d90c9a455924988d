# Wiping with the Panda (docs/tasks.md, "graphs/tasks/panda_wiping.yaml"): the Panda-like 7-joint
# arm of graphs/paper/panda_damping.yaml presses 10 N down on a horizontal workpiece and draws a
# circle of 5 cm diameter on it while it presses. The MVDFC chain of graphs/panda_mvdfc.yaml on
# x, y, z (force control on z only, zeta = 3), its target replaced by a `trajectory` named `target`.
#
# The path (world, m): it starts at the tool's x, y at reset, 5 mm below the top (z = 0.42 m),
# holds there 2 s while the tool comes down and the force settles, then runs once around the
# circle centre c = (0.281891, 0), radius r = 0.025 (counter-clockwise seen from above, starting
# and ending at c + (r, 0)) in 3 s, then holds 1 s. The circle is a regular 60-gon with linear
# interpolation: waypoint k at t = 2 + 0.05 k s is c + r (cos 6k deg, sin 6k deg); the chords run
# at 2 r sin(3 deg) / 0.05 s = 0.0523 m/s, and the polygon departs from the true circle by at most
# r (1 - cos 3 deg) = 34.3 um (mid-chord; rounding the waypoints to 1 um adds < 1 um).
# The workpiece has Coulomb friction mu = 0.3: 3 N against the motion while the tool slides, turning
# with it around the circle. Two cases, the same path:
#   z_only    the admittance's delayed_external_force on z only (`gain: [0, 0, 1]`), as
#             graphs/tasks/wiping.yaml: along x and y the path is position controlled by the
#             impedance (K_di = 2000 N/m), which lags the friction by about 3 N / K_di = 1.5 mm
#   all_axes  graphs/panda_mvdfc.yaml as it is, the admittance on x, y and z: it gives way to the
#             friction by 3 N / K_da = 6 mm more, so the tool draws a smaller circle behind the
#             reference, and it stays stuck 6 mm short of the end when the path stops
description: Panda-like arm draws a 5 cm circle on a plane while pressing 10 N (MVDFC, x y z)
duration: 6.0                    # s: 2 s press, 3 s circle, 1 s hold
physics_substeps: 1

robot:
  type: urdf
  urdf: ../../models/panda/panda.urdf
  tool_link: panda_tcp           # the hand's TCP (0.1034 m beyond the flange)
  tool_offset: [0, 0, 0.02]      # m, in panda_tcp's frame: a 2 cm fixture (the paper's PLA tip)
  tip_radius: 0.005              # m, the tool point is the sphere centre
  task_axes: [x, y, z]           # world axes of the controller's task vector
  gravity_compensation: true     # as under FCI
  joint_friction: true           # Gaz et al.'s identified friction on every joint
  torque_limits: true            # 87/87/87/87/12/12/12 N*m from the URDF
  # the "ready" pose: tool point at (0.306891, 0, 0.466882) pointing straight down
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]

environment:
  objects:
    workpiece:                   # horizontal, top face at z = 0.42 m, under the whole circle
      type: box
      center: [0.35, 0.0, 0.37]
      size: [0.3, 0.3, 0.1]      # m, full extents
      stiffness: 10000           # N/m, as graphs/paper/panda_damping.yaml
      damping: 50                # N*s/m
      friction: 0.3              # Coulomb, kinetic = static: 3 N against the motion at 10 N

sensors:
  force:                         # the Panda scenarios' force estimate
    dead_time: 0.005             # s
    time_constant: 0.005         # s, first-order low-pass
    noise_std: 0.05              # N per axis
    seed: 1

controller:
  axes: [x, y, z]
  control_period: 0.001          # s
  safety:                        # the Panda's limits (docs/hardware.md, "Safety values")
    max_torque: [87, 87, 87, 87, 12, 12, 12]   # N*m per joint (the Panda's rated torques)
    max_force_age: 10            # control periods (10 ms) without a new force sample: stale
    max_contact_force: {norm: 40, reaction: retract, distance: 0.02, speed: 0.05}   # N, m, m/s: 4x the 10 N press
    # on the robot also max_torque_rate: 1000 N*m/s (left out here: graphs/panda_mvdfc.yaml says why)
  nodes:
    target:                      # X0: hold at the start 2 s, one lap of the 60-gon in 3 s, hold
      type: trajectory
      interpolation: linear
      start: [0.306891, 0.0, 0.415]
      waypoints:
        - {position: [0.306891, 0.0, 0.415], time: 2.0}   # held while the tool comes down
        - {position: [0.306754, 0.002613, 0.415], time: 2.05}
        - {position: [0.306345, 0.005198, 0.415], time: 2.10}
        - {position: [0.305667, 0.007725, 0.415], time: 2.15}
        - {position: [0.304730, 0.010168, 0.415], time: 2.20}
        - {position: [0.303542, 0.012500, 0.415], time: 2.25}
        - {position: [0.302116, 0.014695, 0.415], time: 2.30}
        - {position: [0.300470, 0.016728, 0.415], time: 2.35}
        - {position: [0.298619, 0.018579, 0.415], time: 2.40}
        - {position: [0.296586, 0.020225, 0.415], time: 2.45}
        - {position: [0.294391, 0.021651, 0.415], time: 2.50}
        - {position: [0.292059, 0.022839, 0.415], time: 2.55}
        - {position: [0.289616, 0.023776, 0.415], time: 2.60}
        - {position: [0.287089, 0.024454, 0.415], time: 2.65}
        - {position: [0.284504, 0.024863, 0.415], time: 2.70}
        - {position: [0.281891, 0.025000, 0.415], time: 2.75}
        - {position: [0.279278, 0.024863, 0.415], time: 2.80}
        - {position: [0.276693, 0.024454, 0.415], time: 2.85}
        - {position: [0.274166, 0.023776, 0.415], time: 2.90}
        - {position: [0.271723, 0.022839, 0.415], time: 2.95}
        - {position: [0.269391, 0.021651, 0.415], time: 3.00}
        - {position: [0.267196, 0.020225, 0.415], time: 3.05}
        - {position: [0.265163, 0.018579, 0.415], time: 3.10}
        - {position: [0.263312, 0.016728, 0.415], time: 3.15}
        - {position: [0.261666, 0.014695, 0.415], time: 3.20}
        - {position: [0.260240, 0.012500, 0.415], time: 3.25}
        - {position: [0.259052, 0.010168, 0.415], time: 3.30}
        - {position: [0.258115, 0.007725, 0.415], time: 3.35}
        - {position: [0.257437, 0.005198, 0.415], time: 3.40}
        - {position: [0.257028, 0.002613, 0.415], time: 3.45}
        - {position: [0.256891, 0.000000, 0.415], time: 3.50}
        - {position: [0.257028, -0.002613, 0.415], time: 3.55}
        - {position: [0.257437, -0.005198, 0.415], time: 3.60}
        - {position: [0.258115, -0.007725, 0.415], time: 3.65}
        - {position: [0.259052, -0.010168, 0.415], time: 3.70}
        - {position: [0.260240, -0.012500, 0.415], time: 3.75}
        - {position: [0.261666, -0.014695, 0.415], time: 3.80}
        - {position: [0.263312, -0.016728, 0.415], time: 3.85}
        - {position: [0.265163, -0.018579, 0.415], time: 3.90}
        - {position: [0.267196, -0.020225, 0.415], time: 3.95}
        - {position: [0.269391, -0.021651, 0.415], time: 4.00}
        - {position: [0.271723, -0.022839, 0.415], time: 4.05}
        - {position: [0.274166, -0.023776, 0.415], time: 4.10}
        - {position: [0.276693, -0.024454, 0.415], time: 4.15}
        - {position: [0.279278, -0.024863, 0.415], time: 4.20}
        - {position: [0.281891, -0.025000, 0.415], time: 4.25}
        - {position: [0.284504, -0.024863, 0.415], time: 4.30}
        - {position: [0.287089, -0.024454, 0.415], time: 4.35}
        - {position: [0.289616, -0.023776, 0.415], time: 4.40}
        - {position: [0.292059, -0.022839, 0.415], time: 4.45}
        - {position: [0.294391, -0.021651, 0.415], time: 4.50}
        - {position: [0.296586, -0.020225, 0.415], time: 4.55}
        - {position: [0.298619, -0.018579, 0.415], time: 4.60}
        - {position: [0.300470, -0.016728, 0.415], time: 4.65}
        - {position: [0.302116, -0.014695, 0.415], time: 4.70}
        - {position: [0.303542, -0.012500, 0.415], time: 4.75}
        - {position: [0.304730, -0.010168, 0.415], time: 4.80}
        - {position: [0.305667, -0.007725, 0.415], time: 4.85}
        - {position: [0.306345, -0.005198, 0.415], time: 4.90}
        - {position: [0.306754, -0.002613, 0.415], time: 4.95}
        - {position: [0.306891, 0.000000, 0.415], time: 5.00}
    force_control:               # eq 3, as graphs/panda_mvdfc.yaml
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: force_error_integral
          gain: [0, 0, 10]       # k_i: only z is force controlled
          desired_force: [0, 0, 10]   # N, pressing down
          enable_above: 1
          disable_below: 0.5
    admittance:                  # eq 1
      type: virtual_dynamics
      reference: force_control
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: delayed_external_force
          gain: [0, 0, 1]        # z only: the friction on x, y is not fed to the admittance
    impedance:                   # eq 2 with eq 8: K_di = 2000 N/m
      type: impedance
      reference: admittance
      stiffness: 2000
      damping_ratio: 1
      orientation_stiffness: 60  # N*m/rad: holds the tool pointing down
      orientation_damping: 4     # N*m*s/rad
      posture_stiffness: 10      # N*m/rad: the elbow's null-space motion, toward q at reset
      posture_damping: 2         # N*m*s/rad

metrics:
  axis: z
  desired_force: 10

outputs:
  trace: true
  plot: true

cases:
  z_only:                        # the admittance on the force-controlled axis only
    expect:
      - force_rms_error_motion < 0.035                 # 0.0273 N over the lap (t = 2..5 s, in contact)
      - force_max_error_motion < 0.15                  # 0.116 N
      - path_error_rms < 0.0025                        # 2.10 mm behind the reference (tangential, x-y)
  all_axes:                      # graphs/panda_mvdfc.yaml as it is: the admittance on x, y and z
    controller.nodes.admittance.virtual_forces[0].gain: [1, 1, 1]
    expect:
      - path_error_rms > 0.005                         # 6.79 mm: the admittance gives way to the friction
      - path_error_rms < 0.008
      - force_max_error_motion < 0.2                   # 0.120 N: the press is as good as z_only's

# Measured (docs/tasks.md), the numbers beside each line. The run is deterministic (the sensor
# noise has a seed); the bounds leave 15-30 % for rounding differences between builds and no more,
# so that a change of the design fails them. tests/panda/panda_wiping_test.cc checks the geometry
# (the polygon's 34.3 um, the tool's radial deviation, the friction = mu F_n while sliding).
expect:
  - finite == 1
  - contact_losses == 0
  - abs(friction_force_mean - 3) < 0.02                # 2.993 N = mu 10 N while sliding (mean over the lap)
  - max(abs(f_ext.z - 10), t=1.5..2) < 0.1            # the press has settled before the lap
