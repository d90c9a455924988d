# The position interface on the Panda-like arm (docs/robots.md, "Position-controlled arms"): the
# scenario of graphs/paper/panda_damping.yaml (the 7-joint arm with its joint friction and torque
# limits, the workpiece of 10 000 N/m at z = 0.42 m, the force estimate 5 ms late and filtered)
# on an arm that takes joint positions: the MVDFC chain of graphs/panda_mvdfc.yaml on x, y, z ends
# in a joint_position_command (damped least squares over the 7 joints: the minimum-norm joint
# velocity; the servo holds every joint, so the null space and the orientation stay where the
# command leaves them), and the arm's own servo makes the torque.
#
# Tuning: a 30 Hz servo (3 ms dead time) on the Panda is far stiffer at the tool than the
# impedance's K_di = 2000 N/m (at rest the command lies 0.062 mm below the tool under 10 N: about
# 1.6e5 N/m), so the workpiece (10 000 N/m) is the soft element of the series the admittance sees,
# as with the impedance (2000 N/m and 10 000 N/m in series: 1 670 N/m; here 9 400 N/m): the paper's
# zeta = 3 still holds 10 N, within the force estimate's noise (0.05 N per axis).
# Measured: max |f - 10| over t = 2..3 s is 0.069 N, the mean 10.002 N; no limit acts.
description: MVDFC on the Panda-like arm through its joint position servo, 10 N
duration: 3.0                    # s
physics_substeps: 1

robot:
  type: urdf
  urdf: ../../models/panda/panda.urdf
  tool_link: panda_tcp
  tool_offset: [0, 0, 0.02]      # m, the 2 cm fixture
  tip_radius: 0.005
  task_axes: [x, y, z]
  gravity_compensation: true
  joint_friction: true           # the servo works against Gaz et al.'s friction
  torque_limits: true
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]
  position_servo:
    bandwidth: 30                # Hz
    damping_ratio: 0.7
    dead_time: 0.003             # s

environment:
  objects:
    workpiece:                   # horizontal, top face at z = 0.42 m, under the tool
      type: box
      center: [0.35, 0.0, 0.37]
      size: [0.3, 0.3, 0.1]
      stiffness: 10000           # N/m
      damping: 50                # N*s/m

sensors:
  force:
    dead_time: 0.005             # s
    time_constant: 0.005         # s
    noise_std: 0.05              # N per axis
    seed: 1

controller:
  axes: [x, y, z]
  control_period: 0.001
  safety:                        # docs/hardware.md, "Safety values"; the command is joint positions, so
    max_force_age: 10            # no torque limit applies (the command node's joint limits and speed do)
    max_contact_force: {norm: 40, reaction: retract, distance: 0.02, speed: 0.05}   # N, m, m/s: 4x the 10 N press
  nodes:
    target:
      type: target
      position: [0.306891, 0.0, 0.415]
    force_control:
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: force_error_integral
          gain: [0, 0, 10]
          desired_force: [0, 0, 10]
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
    command:
      type: joint_position_command
      reference: admittance
      gain: 200                  # 1/s
      dls_damping: 0.01          # m
      # the Panda's joint limits and speeds (rad, rad/s)
      joint_lower: [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
      joint_upper: [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
      max_joint_speed: [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]

outputs:
  trace: true
  plot: true

expect:
  - finite == 1
  - max(abs(f_ext.z - 10), t=2..3) < 0.2 # 0.069 N
  - abs(steady_state_error) < 0.02       # 0.0043 N
  - max(limits, t=0..3) == 0             # no joint limit or speed limit acted
