# a negative stiffness: Controller::set_input would refuse it at run time
duration: 3.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece:
      type: box
      center: [0.5, 0.0, -0.55]
      size: [0.4, 0.2, 0.1]
      stiffness: 50000
sensors:
  force:
    dead_time: 0.01
controller: ../../../graphs/mvdfc.yaml
events:
  - time: 1.0
    set:
      admittance.stiffness: -500
  - time: 2.0
    set:
      admittance.mass: [1, 0]
    ramp: 0.1
