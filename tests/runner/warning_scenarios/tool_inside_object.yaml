# the tool point starts 2 cm below the workpiece's top face
duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.52]
environment:
  objects:
    workpiece: {type: box, center: [0.5, 0.0, -0.55], size: [0.4, 0.2, 0.1], stiffness: 50000}
controller: ../../../graphs/mvdfc.yaml
