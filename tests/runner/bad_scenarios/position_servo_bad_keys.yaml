duration: 1.0
robot:
  type: urdf
  urdf: ../../../models/panda/panda.urdf
  tool_link: panda_tcp
  initial_joint_positions: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
  position_servo:
    damping_ratio: -1
    bandwith: 30
controller:
  axes: [x, y, z]
  nodes:
    target: {type: target, position: [0.5, 0, 0.3]}
    command: {type: joint_position_command, reference: target}
