duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece:
      type: box
      center: [0.5, 0.0, -0.55]
      size: [0.4, 5e-324, 0.1]
      stiffness: 50000
controller: ../../../graphs/mvdfc.yaml
