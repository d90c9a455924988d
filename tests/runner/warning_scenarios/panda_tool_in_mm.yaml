# the pad's offset and radius written in mm: a 20 m offset, a 60 m pad
duration: 0.5
robot:
  type: urdf
  urdf: ../../../models/panda/panda.urdf
  tool_link: panda_tcp
  tool_offset: [0, 0, 20]
  tool: {shape: disc, radius: 30}
  task_axes: [x, y, z]
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]
controller:
  axes: [x, y, z]
  nodes:
    target: {type: target, position: [0.3, 0, 0.4]}
    impedance:
      type: impedance
      reference: target
      stiffness: 1000
      damping_ratio: 1
      orientation_stiffness: 60
      orientation_damping: 4
