# Turning the tool in mid-air on the Panda (docs/tasks.md, "graphs/tasks/panda_orientation_track.yaml"):
# the 7-joint arm of graphs/tasks/panda_wiping.yaml holds its tool point where it starts and turns
# the tool about the world z axis (its own axis, pointing down) along a trajectory whose waypoints
# give orientations (docs/tasks.md, "Turning the tool"). The chain is graphs/panda_mvdfc.yaml's
# with its fixed target replaced by that trajectory: the orientation flows down the chain unchanged
# and the impedance's orientation hold follows it, q_ref and w_ref, instead of the orientation at
# reset. Nothing is touched, so the force layers stay at rest.
#   1. 0 to 1.5 s: a 90 deg turn (yaw -45 deg to +45 deg, the last joint from 45 deg to -45 deg)
#   2. 1.5 to 4.5 s: back through 190 deg in two 95 deg segments (yaw +45, -50, -145 deg), so the
#      reference passes 180 deg from where the segment began: the hemisphere crossing of the
#      quaternion, which the hold's error (sign taken so that w >= 0) passes without a step
# `orientation_tracking_error_max` is the largest angle between the tool and the reference.
#   stiff       the orientation hold at 150 N*m/rad, 6 N*m*s/rad: within 0.15 deg
#   panda_mvdfc graphs/panda_mvdfc.yaml's hold, 60 N*m/rad and 4 N*m*s/rad: within 0.5 deg; what
#               the tool lags by is mostly the joints' friction (joint_friction: true) over K_o
description: Panda-like arm turns its tool 90 deg and then back through 190 deg about its axis in mid-air
duration: 5.5                    # s
physics_substeps: 1

robot:
  type: urdf
  urdf: ../../models/panda/panda.urdf
  tool_link: panda_tcp           # the hand's TCP (0.1034 m beyond the flange)
  task_axes: [x, y, z]
  gravity_compensation: true
  joint_friction: true
  torque_limits: true
  # the "ready" pose: tool point at (0.306891, 0, 0.466882) pointing straight down, rpy [180, 0, -45] deg
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]

sensors:
  force:                         # the Panda scenarios' force estimate
    dead_time: 0.005             # s
    time_constant: 0.005         # s, first-order low-pass
    noise_std: 0.05              # N per axis
    seed: 1

controller:
  axes: [x, y, z]
  control_period: 0.001          # s
  safety:                        # graphs/panda_mvdfc.yaml's
    max_torque: [87, 87, 87, 87, 12, 12, 12]   # N*m
    max_force_age: 10            # control periods
  nodes:
    target:                      # X0 and the tool orientation: the tool point held, the tool turned about z
      type: trajectory
      interpolation: min_jerk
      waypoints:                 # orientations in the world (no task_frame): rpy, deg
        - {position: [0.306891, 0.0, 0.466882], time: 1.5, orientation: {rpy: [180, 0, 45]}}    # +90 deg
        - {position: [0.306891, 0.0, 0.466882], time: 3.0, orientation: {rpy: [180, 0, -50]}}   # -95 deg
        - {position: [0.306891, 0.0, 0.466882], time: 4.5, orientation: {rpy: [180, 0, -145]}}  # -95 deg
    force_control:               # eq 3, as in graphs/panda_mvdfc.yaml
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
    admittance:                  # eq 1
      type: virtual_dynamics
      reference: force_control
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: delayed_external_force
    impedance:                   # eq 2 with eq 8, and the orientation hold that follows the trajectory
      type: impedance
      reference: admittance
      stiffness: 2000
      damping_ratio: 1
      orientation_stiffness: 150 # N*m/rad (the case panda_mvdfc: 60)
      orientation_damping: 6     # N*m*s/rad, on w - w_ref (the case panda_mvdfc: 4)
      posture_stiffness: 10      # N*m/rad
      posture_damping: 2         # N*m*s/rad

outputs:
  trace: true
  plot: true
  robot_state: true              # orientation.* of the tool frame

cases:
  stiff:
    expect:
      - orientation_tracking_error_max < 0.25           # 0.152 deg
  panda_mvdfc:
    controller.nodes.impedance.orientation_stiffness: 60
    controller.nodes.impedance.orientation_damping: 4
    expect:
      - orientation_tracking_error_max < 0.55           # 0.484 deg

# Measured (docs/tasks.md), the numbers beside each line (stiff / panda_mvdfc); deterministic.
expect:
  - finite == 1
  - contact_losses == 0
  - tracking_error_max < 0.002                          # 0.00082 / 0.00084 m: the tool point stays put
  - abs(mean(2 * (orientation.x * orientation.y + orientation.w * orientation.z), t=5..5.5) + 0.5735764) < 0.002  # 3e-6 / 1.5e-5: the tool x axis's world y at yaw -145 deg, -sin 35 deg
  # no joint torque steps by more than 5 % of the largest torque between two periods, also at the
  # hemisphere crossing (a sign flip of the hold's error there would be a step of twice its torque)
  - max(max_step(tau.1, t=0..5.5), max_step(tau.2, t=0..5.5), max_step(tau.3, t=0..5.5), max_step(tau.4, t=0..5.5), max_step(tau.5, t=0..5.5), max_step(tau.6, t=0..5.5), max_step(tau.7, t=0..5.5)) < 0.05 * max(max(abs(tau.1), t=0..5.5), max(abs(tau.2), t=0..5.5), max(abs(tau.3), t=0..5.5), max(abs(tau.4), t=0..5.5), max(abs(tau.5), t=0..5.5), max(abs(tau.6), t=0..5.5), max(abs(tau.7), t=0..5.5))  # 1.7 % / 1.6 %
