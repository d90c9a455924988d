duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, 0.3]
  tool: {shape: disc, radius: 0.03}
controller:
  axes: [x, z]
  nodes:
    target: {type: target, position: [0.5, 0.3]}
    impedance: {type: impedance, reference: target, stiffness: 1000, damping: 60}
