axes: [x, y, z]
nodes:
  path:
    type: trajectory
    waypoints:
      - {position: [0.5, 0.0, 0.3], time: 1.0, orientation: {rpy: [0, 0, 90]}}
  impedance:
    type: impedance
    reference: path
    stiffness: 1000
