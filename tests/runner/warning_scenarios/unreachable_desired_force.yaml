# pulling (-10 N on z) on a workpiece the tool rests on: it can only push up
duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece: {type: box, center: [0.5, 0.0, -0.55], size: [0.4, 0.2, 0.1], stiffness: 50000}
controller: ../../../graphs/mvdfc.yaml
cases:
  pull:
    controller.nodes.force_control.virtual_forces[0].desired_force: [0, -10]
