# a target written in mm: 500 m away, where the 2-link arm reaches 1 m
duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece: {type: box, center: [0.5, 0.0, -0.55], size: [0.4, 0.2, 0.1], stiffness: 50000}
controller:
  axes: [x, z]
  nodes:
    target: {type: target, position: [500, -505]}
    impedance:
      type: impedance
      reference: target
      stiffness: 5000
      damping_ratio: 1
