# the second waypoint is 1.7 m from the base; the arm reaches 1 m
duration: 3.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece: {type: box, center: [0.5, 0.0, -0.55], size: [0.4, 0.2, 0.1], stiffness: 50000}
controller:
  axes: [x, z]
  control_period: 0.001
  nodes:
    path:
      type: trajectory
      interpolation: linear
      start: [0.5, -0.45]
      waypoints:
        - {position: [0.6, -0.45], time: 1.0}
        - {position: [1.7, -0.45], time: 2.0}
    impedance:
      type: impedance
      reference: path
      stiffness: 5000
      damping_ratio: 1
