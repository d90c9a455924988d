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
controller:
  axes: [x, z]
  nodes:
    target:
      type: target
      position: [0.5, -0.505]
    admittance:                  # a full stiffness: no per-axis gain inputs
      type: virtual_dynamics
      reference: target
      stiffness: [[500, 50], [50, 500]]
      damping: 60
      virtual_forces:
        - type: delayed_external_force
    impedance:
      type: impedance
      reference: admittance
      stiffness: 5000
events:
  - time: 1.0
    set:
      admittance.stiffness: 1000
