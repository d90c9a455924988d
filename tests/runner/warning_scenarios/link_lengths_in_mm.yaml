# link lengths written in mm
duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
  link_lengths: [500, 500]      # mm written as m
environment:
  objects:
    workpiece: {type: box, center: [0.5, 0.0, -0.55], size: [0.4, 0.2, 0.1], stiffness: 50000}
controller:
  axes: [x, z]
  nodes:
    target: {type: target, position: [0.5, -0.505]}
    impedance:
      type: impedance
      reference: target
      stiffness: 5000
      damping_ratio: 1
