# a plane tilted 15 deg, the task frame's angle written in radians into the degree key: the task z
# is 0.26 deg off the vertical, 14.7 deg off the plane's normal
duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    incline: {type: plane, normal: [0.2588190451, 0.0, 0.9659258263], offset: -0.35355, stiffness: 50000}
controller:
  axes: [x, z]
  control_period: 0.001
  task_frame:
    rotation_axis: [0, 1, 0]
    rotation_angle: 0.2618
  nodes:
    target: {type: target, position: [0.5, -0.52]}
    impedance: {type: impedance, reference: target, stiffness: 5000, damping_ratio: 1}
