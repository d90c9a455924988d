duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
sensors:
  wrist:
    tool_mass: 0.5
controller: ../../../graphs/mvdfc.yaml
