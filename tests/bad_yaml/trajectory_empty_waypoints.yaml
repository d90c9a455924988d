axes: [x, z]
nodes:
  target:
    type: trajectory
    waypoints: []
  impedance:
    type: impedance
    reference: target
    stiffness: 5000
