# every case is checked before any runs: the second case's pose is out of reach
duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
controller: ../../../graphs/mvdfc.yaml
cases:
  near: {}
  far:
    robot.initial_tool_position: [0.0, -1.5]
