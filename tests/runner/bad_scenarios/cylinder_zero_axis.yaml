duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece:
      type: cylinder
      center: [0.5, 0.0, -0.8]
      radius: 0.3
      length: 0.4
      axis: [0, 0, 0]
      stiffness: 50000
sensors:
  force:
    dead_time: 0.01
controller: ../../../graphs/mvdfc.yaml
