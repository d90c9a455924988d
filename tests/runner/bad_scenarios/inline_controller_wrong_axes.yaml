duration: 1.0
robot:
  type: planar_2link
  initial_joint_positions: [1.2, 0.3]
controller:
  axes: [x, y, z]
  nodes:
    target: {type: target, position: [0.5, 0, -0.505]}
    impedance: {type: impedance, reference: target, stiffness: 5000}
