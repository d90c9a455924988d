duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
controller:
  axes: [x, z]
  nodes:
    target: {type: target, position: [0.5, -0.505]}
    command: {type: joint_position_command, reference: target}
