axes: [x, z]
nodes:
  target:
    type: trajectory
    waypoints:
      - {position: [0.6, -0.45], duration: 0}
      - {position: [0.7, -0.4], duration: -0.5}
  impedance:
    type: impedance
    reference: target
    stiffness: 5000
