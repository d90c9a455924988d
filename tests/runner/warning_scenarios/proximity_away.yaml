# the proximity ray looks up, the workpiece is below
duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece: {type: box, center: [0.5, 0.0, -0.55], size: [0.4, 0.2, 0.1], stiffness: 50000}
sensors:
  proximity:
    - {direction: [0, 0, 1], range: 0.05}
controller: ../../../graphs/mvdfc_proximity.yaml
