# A polishing pad on the Panda (docs/tasks.md, "graphs/tasks/panda_pad.yaml"): the Panda-like
# 7-joint arm of graphs/tasks/panda_wiping.yaml carries a flat disc of 3 cm radius instead of a
# tool point (`robot.tool`, docs/robots.md) and presses it 10 N down with graphs/panda_mvdfc.yaml
# onto a workpiece whose top is tilted by 3 deg about the world x axis (it rises towards +y).
# The pad starts level, pointing straight down, so it meets the slope with its uphill rim, and the
# contact's moment about the tool point (the trace's f_ext.rx, N*m) tries to lay it flat. The
# controller's axes are x, y, z only: what holds the pad's orientation is the impedance's
# orientation hold, which decides how far the moment turns it.
#   held       graphs/panda_mvdfc.yaml as it is (orientation_stiffness 60 N*m/rad): the pad stays
#              nearly level and rides on its uphill rim, 3 deg off the surface
#   compliant  a soft orientation hold (2 N*m/rad, 0.5 N*m*s/rad, a compliant wrist): the
#              contact's tilt stiffness, K r^2 / 4 = 2.25 N*m/rad fully in contact
#              (docs/simulator.md), turns the pad about half way onto the slope (1.57 of 3 deg)
# The moment the workpiece feels from a tilted pad is what a moment-controlled graph would drive
# to 0; this scenario shows the contact model it would act on.
description: Panda-like arm presses a 3 cm pad 10 N onto a workpiece tilted by 3 deg (held vs compliant wrist)
duration: 3.0                    # s
physics_substeps: 1

robot:
  type: urdf
  urdf: ../../models/panda/panda.urdf
  tool_link: panda_tcp           # the hand's TCP (0.1034 m beyond the flange)
  tool_offset: [0, 0, 0.02]      # m, in panda_tcp's frame: the pad's face centre, 2 cm beyond the TCP
  task_axes: [x, y, z]
  gravity_compensation: true
  joint_friction: true
  torque_limits: true
  tool: {shape: disc, radius: 0.03}   # m; the face lies in panda_tcp's x-y plane, its axis panda_tcp's z
  # the "ready" pose: tool point at (0.306891, 0, 0.466882) pointing straight down
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]

environment:
  objects:
    workpiece:                   # a half-space whose surface is 3 deg from horizontal, rising towards +y
      type: plane
      normal: [0.0, -0.052335956242943835, 0.9986295347545738]   # (0, -sin 3 deg, cos 3 deg)
      offset: 0.41962413050387193  # m: the surface at z = 0.4202 m under the tool point (y = 0)
      stiffness: 10000           # N/m, as graphs/tasks/panda_wiping.yaml
      damping: 50                # N*s/m

sensors:
  force:                         # the Panda scenarios' force estimate
    dead_time: 0.005             # s
    time_constant: 0.005         # s, first-order low-pass
    noise_std: 0.05              # N per axis
    seed: 1

controller: ../panda_mvdfc.yaml

metrics:
  axis: z
  desired_force: 10

outputs:
  trace: true
  plot: true
  robot_state: true              # orientation.* of the tool frame (the pad's axis is its z)

# The pad's turn towards the slope is read from the tool axis z_t (the trace's orientation.*
# quaternion): its world y component 2 (q_y q_z - q_w q_x) is sin(turn) for a turn about x, 0 at
# the level start, sin 3 deg = 0.0523 when the pad lies on the slope.
cases:
  held:
    expect:
      - mean(2 * (orientation.y * orientation.z - orientation.w * orientation.x), t=2.5..3) > 0.0013   # 0.00166: turned 0.095 deg
      - mean(2 * (orientation.y * orientation.z - orientation.w * orientation.x), t=2.5..3) < 0.0021
      - mean(f_ext.rx, t=2.5..3) > 0.085           # 0.0989 N*m: the moment that turns it, about the world x
      - mean(f_ext.rx, t=2.5..3) < 0.115
  compliant:
    controller.nodes.impedance.orientation_stiffness: 2
    controller.nodes.impedance.orientation_damping: 0.5
    expect:
      - mean(2 * (orientation.y * orientation.z - orientation.w * orientation.x), t=2.5..3) > 0.024   # 0.0273: turned 1.57 deg
      - mean(2 * (orientation.y * orientation.z - orientation.w * orientation.x), t=2.5..3) < 0.030
      - mean(f_ext.rx, t=2.5..3) > 0.048           # 0.0563 N*m
      - mean(f_ext.rx, t=2.5..3) < 0.065

# Measured (docs/tasks.md), the numbers beside each line; deterministic (the sensor noise has a seed).
expect:
  - finite == 1
  - contact_losses == 0
  - max(abs(f_ext.z - 10), t=2.5..3) < 0.05          # 0.0225 / 0.0277 N: the press holds 10 N
  - max(abs(f_ext.rz), t=2.5..3) < 0.005              # 0.0000 / 0.0008 N*m: no twist about the pad's axis
