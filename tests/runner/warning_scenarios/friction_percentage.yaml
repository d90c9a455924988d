# a friction coefficient of 0.4 written as a percentage
duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece: {type: box, center: [0.5, 0.0, -0.55], size: [0.4, 0.2, 0.1], stiffness: 50000, friction: 40}
    rough: {type: box, center: [0.9, 0.0, -0.55], size: [0.2, 0.2, 0.1], stiffness: 50000, friction: 0.3,
            static_friction: 3}
controller: ../../../graphs/mvdfc.yaml
