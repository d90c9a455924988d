# the workpiece is removed at 0.5 s: that removal is the contact loss, metrics.loss_after is not used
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
metrics:
  loss_after: 0.2
