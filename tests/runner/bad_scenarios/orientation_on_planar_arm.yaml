duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, 0.3]
controller:
  axes: [x, z]
  nodes:
    target:
      type: trajectory
      waypoints:
        - {position: [0.6, 0.3], time: 0.5, orientation: {rpy: [0, 30, 0]}}
    impedance: {type: impedance, reference: target, stiffness: 1000, damping: 60, orientation_stiffness: 10}
