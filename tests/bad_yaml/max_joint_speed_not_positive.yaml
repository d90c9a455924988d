axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  command:
    type: joint_position_command
    reference: target
    max_joint_speed: [2, 0]
