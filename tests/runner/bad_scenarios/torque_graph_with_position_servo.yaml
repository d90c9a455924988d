duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
  position_servo: {bandwidth: 30, damping_ratio: 0.7, dead_time: 0.003}
controller: ../../../graphs/mvdfc.yaml
