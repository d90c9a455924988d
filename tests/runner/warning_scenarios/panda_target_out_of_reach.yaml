# a Panda target written in mm: [300, 0, 420] m, where the arm reaches at most 1.09 m from its
# shoulder (the bound: the lengths between its joints and to the tool point)
duration: 0.5
robot:
  type: urdf
  urdf: ../../../models/panda/panda.urdf
  tool_link: panda_tcp
  task_axes: [x, y, z]
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]
controller:
  axes: [x, y, z]
  nodes:
    target: {type: target, position: [300, 0, 420]}
    impedance:
      type: impedance
      reference: target
      stiffness: 1000
      damping_ratio: 1
      orientation_stiffness: 60
      orientation_damping: 4
