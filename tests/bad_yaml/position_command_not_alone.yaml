axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  command:
    type: joint_position_command
    reference: target
  impedance:
    type: impedance
    reference: target
    stiffness: 5000
    damping: 100
