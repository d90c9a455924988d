# mvdc run used to fail at its first step (exit 1, no position); validation now runs the arm's IK
duration: 1.0
robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]
  initial_tool_position: [1.2, -0.45]
controller: ../../../graphs/mvdfc.yaml
