axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  command:
    type: joint_position_command
    reference: target
    joint_lower: [-1, 0.4]
    joint_upper: [1, 0.5]
