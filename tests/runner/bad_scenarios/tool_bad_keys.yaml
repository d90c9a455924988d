duration: 1.0
robot:
  type: urdf
  urdf: ../../../models/panda/panda.urdf
  tool_link: panda_tcp
  initial_joint_positions: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
  tool:
    shape: cube
    radius: -0.03
    ring_points: 2
controller:
  axes: [x, y, z]
  nodes:
    target: {type: target, position: [0.3, 0, 0.4]}
    impedance: {type: impedance, reference: target, stiffness: 1000, damping: 60}
