duration: 1.0
robot:
  type: urdf
  urdf: ../../../models/panda/panda.urdf
  tool_link: panda_tcp
  tool_offset: [0, 0, 0.02]
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]
controller:
  axes: [x, y, z]
  sensor: {tool: {mass: 0.5, center_of_mass: [0, 0, 0.04]}}
  nodes:
    target: {type: target, position: [0.306891, 0.0, 0.41]}
    impedance: {type: impedance, reference: target, stiffness: 2000, damping_ratio: 1}
