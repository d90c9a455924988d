# three per-joint torque limits for the two-joint arm
duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
controller:
  axes: [x, z]
  safety:
    max_torque: [10, 10, 10]
  nodes:
    target: {type: target, position: [0.5, -0.505]}
    impedance:
      type: impedance
      reference: target
      stiffness: 5000
