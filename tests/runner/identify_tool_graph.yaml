# graphs/paper/panda_wrist_sensor.yaml's controller, its sensor: section without the tool: the
# graph tests/runner/identify_tool_test.cc identifies the tool for (its sign, sensor frame, gravity).
axes: [x, y, z]
control_period: 0.001
safety: {max_torque: [87, 87, 87, 87, 12, 12, 12], max_torque_rate: 1000, max_force_age: 10}
sensor:
  sign: environment_on_tool
  frame: {rpy: [0, 0, 45]}
nodes:
  target: {type: target, position: [0.306891, 0.0, 0.41]}
  impedance: {type: impedance, reference: target, stiffness: 2000, damping_ratio: 1}
