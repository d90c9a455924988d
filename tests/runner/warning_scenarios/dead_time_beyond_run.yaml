# a 10 ms dead time written as 10 (s) on a 5.5 s run: the controller never reads a contact force
duration: 5.5
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece: {type: box, center: [0.5, 0.0, -0.55], size: [0.4, 0.2, 0.1], stiffness: 50000}
sensors:
  force:
    dead_time: 10
controller: ../../../graphs/mvdfc.yaml
