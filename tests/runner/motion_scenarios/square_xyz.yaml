# A three-axis graph with a moving reference (tests/runner/plot_script_test.cc): the Panda-like
# arm's reference runs around a 2 cm square in the x-y plane in 0.2 s, nothing to touch (too fast
# to follow: the tool cuts the corners). Its path plot is the x-y plane (the axes besides the
# metrics axis z), drawn to equal scale.
description: a square in the x-y plane under a plain impedance, Panda-like arm
duration: 0.2                    # s
physics_substeps: 1

robot:
  type: urdf
  urdf: ../../../models/panda/panda.urdf
  tool_link: panda_tcp
  tool_offset: [0, 0, 0.02]      # m
  tip_radius: 0.005              # m
  task_axes: [x, y, z]
  gravity_compensation: true
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]

controller:
  axes: [x, y, z]
  control_period: 0.001          # s
  nodes:
    target:                      # from the tool at reset around a 2 cm square
      type: trajectory
      interpolation: linear
      waypoints:
        - {position: [0.326891, 0.0, 0.46], duration: 0.05}
        - {position: [0.326891, 0.02, 0.46], duration: 0.05}
        - {position: [0.306891, 0.02, 0.46], duration: 0.05}
        - {position: [0.306891, 0.0, 0.46], duration: 0.05}
    impedance:
      type: impedance
      reference: target
      stiffness: 2000
      damping_ratio: 1
      orientation_stiffness: 60
      orientation_damping: 4
      posture_stiffness: 10
      posture_damping: 2

metrics:
  axis: z
  desired_force: 10              # N
