duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece:
      type: cylinder
      center: [0.5, 0.0, -0.55]
      radius: 0.05
      length: 5e-324
      axis: [0, 1, 0]
      stiffness: 50000
controller: ../../../graphs/mvdfc.yaml
