axes: [x, z]
nodes:
  target:
    type: trajectory
    waypoints:
      - {position: [0.6, -0.45], time: 0.5}
      - {position: [0.7, -0.4], duration: 0.5}
      - {position: [0.7, -0.3], time: 1.5, duration: 0.5}
      - {position: [0.7, -0.2]}
      - [0.7, -0.1]
      - {position: [0.7, -0.1], time: 2, speed: 1}
  impedance:
    type: impedance
    reference: target
    stiffness: 5000
