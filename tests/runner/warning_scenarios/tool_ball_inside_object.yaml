# a ball tip of 1 cm radius whose centre starts 5 mm above the workpiece: the ball is 5 mm inside
# (the target lifts it clear)
duration: 1.0
robot:
  type: urdf
  urdf: ../../../models/panda/panda.urdf
  tool_link: panda_tcp
  tool_offset: [0, 0, 0.02]      # m: the ball's centre, 2 cm beyond the TCP
  tool: {shape: sphere, radius: 0.01}
  # the "ready" pose: tool point at (0.306891, 0, 0.466882)
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]
environment:
  objects:
    workpiece: {type: plane, normal: [0, 0, 1], offset: 0.461882, stiffness: 10000}
controller:
  axes: [x, y, z]
  nodes:
    target: {type: target, position: [0.306891, 0, 0.52]}
    impedance: {type: impedance, reference: target, stiffness: 1000, damping: 60, orientation_stiffness: 60, orientation_damping: 4}
