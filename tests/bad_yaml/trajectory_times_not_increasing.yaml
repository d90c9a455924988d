axes: [x, z]
nodes:
  target:
    type: trajectory
    waypoints:
      - {position: [0.6, -0.45], time: 0.5}
      - {position: [0.7, -0.4], time: 0.5}
      - {position: [0.6, -0.4], time: 0.2}
  impedance:
    type: impedance
    reference: target
    stiffness: 5000
