axes: [x, y, z]
nodes:
  path:
    type: trajectory
    waypoints:
      - {position: [0.5, 0.0, 0.3], time: 1.0, orientation: {rpy: [0, 90]}}
      - {position: [0.5, 0.0, 0.3], time: 2.0, orientation: {rotation_axis: [0, 0, 1]}}
      - {position: [0.5, 0.0, 0.3], time: 3.0, orientation: {rotaton_axis: [0, 0, 1]}}
  impedance:
    type: impedance
    reference: path
    stiffness: 1000
    orientation_stiffness: 10
