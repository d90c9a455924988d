duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece:
      type: plane
      normal: [0, 0, 1]
      offset: -0.5
      stiffness: 50000
      friction: 0.4
      static_friction: 0.3
sensors:
  force:
    dead_time: 0.01
controller: ../../../graphs/mvdfc.yaml
