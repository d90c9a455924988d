duration: 0
physics_substeps: 0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
  initial_joint_positions: [0, 0]
sensors:
  force: {dead_time: -0.01, noise_std: loud}
controller: ../../../graphs/mvdfc.yaml
outputs: {trace: maybe}
