# a Panda path's second waypoint 2 m from the shoulder; the arm reaches at most 1.09 m from it
duration: 3.0
robot:
  type: urdf
  urdf: ../../../models/panda/panda.urdf
  tool_link: panda_tcp
  task_axes: [x, y, z]
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]
controller:
  axes: [x, y, z]
  nodes:
    path:
      type: trajectory
      start: [0.306891, 0, 0.486882]
      waypoints:
        - {position: [0.4, 0, 0.486882], time: 1.0}
        - {position: [2.0, 0, 0.486882], time: 2.0}
    impedance:
      type: impedance
      reference: path
      stiffness: 1000
      damping_ratio: 1
      orientation_stiffness: 60
      orientation_damping: 4
