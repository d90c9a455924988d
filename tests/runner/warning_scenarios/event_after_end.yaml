# the run ends at 1 s; an event at 2 s never happens
duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece: {type: box, center: [0.5, 0.0, -0.55], size: [0.4, 0.2, 0.1], stiffness: 50000}
controller: ../../../graphs/mvdfc.yaml
events:
  - {time: 0.5, remove: workpiece}
  - {time: 2.0, insert: workpiece}
