duration: 1.0
robot:
  type: urdf
  urdf: ../../../models/panda/panda.urdf
  tool_link: panda_tcp
  tool_offset: [0, 0, 0.02]
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]
sensors:
  wrist:
    tool_mass: 0.5
controller: ../../../graphs/panda_mvdfc.yaml
