# The Panda pressing 10 N through a wrist force/torque sensor that has the problems of a real one
# (issue 14): a 0.5 kg tool beyond the sensor (its weight, and its inertial force while it moves,
# are in the reading), a constant bias of (2, -1, 3) N and (0.05, -0.03, 0.02) N*m, a slow drift,
# noise, and the reading in the sensor's own frame, which is turned 45 deg about the tool axis and
# turns with the flange. The graph is graphs/panda_mvdfc.yaml with a `sensor:` section that
# derives the force it regulates from that reading (docs/realtime-api.md, "Wrist force/torque
# sensors"); everything else about the run is graphs/paper/panda_damping.yaml's zeta = 3 case but
# X0, 1 cm below the surface instead of 5 mm (see the target).
# What it shows (tests/runner/wrist_sensor_scenario_test.cc, docs/reproduction.md "Panda"):
#   conditioned: frame and sign, a tare over the first 0.2 s (in the air, at rest) and the tool's
#                weight taken off with its true mass and centre of mass: the TRUE contact force
#                is held at 10 N (within 0.1 N in the last second; the drift after the tare is
#                what is left);
#   raw:         frame and sign only: the controller holds its reading, tool weight and bias
#                included, at 10 N, so the true contact force is off by the closed form
#                m |g| - (R_ws b)_z = 4.905 N + 3 N = 7.905 N: the tool's weight plus the bias's
#                world-z part (the sensor's z is the tool axis, pointing down).
description: Panda pressing 10 N through a biased, drifting, noisy wrist F/T sensor with a 0.5 kg tool
duration: 3.0                    # s
physics_substeps: 1

robot:
  type: urdf
  urdf: ../../models/panda/panda.urdf
  tool_link: panda_tcp           # the hand's TCP (0.1034 m beyond the flange)
  tool_offset: [0, 0, 0.02]      # m, in panda_tcp's frame: the tool's tip
  tip_radius: 0.005              # m
  task_axes: [x, y, z]
  gravity_compensation: true     # as under FCI, with the tool's load set (sensors.wrist adds it to the model)
  joint_friction: true
  torque_limits: true
  # the "ready" pose: tool point at (0.306891, 0, 0.466882) pointing straight down
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]

environment:
  objects:
    workpiece:                   # horizontal, top face at z = 0.42 m, under the tool
      type: box
      center: [0.35, 0.0, 0.37]
      size: [0.3, 0.3, 0.1]
      stiffness: 10000           # N/m
      damping: 50                # N*s/m

sensors:
  wrist:
    frame: {rpy: [0, 0, 45]}     # the sensor frame in panda_tcp's frame: turned 45 deg about the tool axis
    position: [0, 0, -0.03]      # m, the sensor origin in panda_tcp's frame (3 cm towards the flange)
    tool_mass: 0.5               # kg, the tool beyond the sensor
    tool_center_of_mass: [0, 0, 0.04]          # m, sensor frame (1 cm beyond the TCP)
    bias: [2, -1, 3, 0.05, -0.03, 0.02]        # N, N*m, sensor frame
    drift: [0.005, -0.005, 0.01, 0.0005, 0.0005, -0.0005]   # per s
    noise_std: 0.05              # N per force axis
    moment_noise_std: 0.002      # N*m per moment axis
    seed: 1
    dead_time: 0.005             # s, the dynamics of panda_damping.yaml's force estimate
    time_constant: 0.005         # s

controller:                      # graphs/panda_mvdfc.yaml with a `sensor:` section
  axes: [x, y, z]
  control_period: 0.001
  safety:                        # the Panda's limits (docs/hardware.md, "Safety values")
    max_torque: [87, 87, 87, 87, 12, 12, 12]   # N*m per joint (the Panda's rated torques)
    max_force_age: 10            # control periods (10 ms) without a new force sample: stale
    max_contact_force: {norm: 40, reaction: retract, distance: 0.02, speed: 0.05}   # N, m, m/s: 4x the 10 N press
    # on the robot also max_torque_rate: 1000 N*m/s (left out here: graphs/panda_mvdfc.yaml says why)
  sensor:                        # the conditioned case's; the raw case replaces it
    sign: environment_on_tool    # the sensor reads the tool's push on it: the environment's force on the tool
    frame: {rpy: [0, 0, 45]}     # as mounted
    tare: {samples: 200}         # 0.2 s in the air, at rest, before the approach
    tool: {mass: 0.5, center_of_mass: [0, 0, 0.04]}   # the true tool
  nodes:
    target:                      # X0 1 cm below the workpiece top (panda_damping.yaml: 5 mm), so that
      type: target               # the raw case's reading, -7.9 N in the air, still rises above the
      position: [0.306891, 0.0, 0.41]   # integral's 1 N switch-on (with 5 mm it settles at 0.09 N)
    force_control:
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: force_error_integral
          gain: [0, 0, 10]
          desired_force: [0, 0, 10]
          enable_above: 1
          disable_below: 0.5
    admittance:
      type: virtual_dynamics
      reference: force_control
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: delayed_external_force
    impedance:
      type: impedance
      reference: admittance
      stiffness: 2000
      damping_ratio: 1
      orientation_stiffness: 60
      orientation_damping: 4
      posture_stiffness: 10
      posture_damping: 2

metrics:
  axis: z
  desired_force: 10              # judged on the TRUE contact force (f_ext.z)

# The claims, checked by `mvdc test` (tests/runner/wrist_sensor_scenario_test.cc asserts them with
# the closed form): f_sensed.z is the force the controller derived from the reading.
expect:
  - finite == 1
  - abs(mean(f_sensed.z, t=2..3) - 10) < 0.01    # both hold what they read at 10 N
cases:
  conditioned:
    expect:
      - max(abs(f_ext.z - 10), t=2..3) < 0.1     # the TRUE force at 10 N, every sample of the last second
  raw:
    controller.sensor:           # frame and sign only: no tare, no tool compensation
      sign: environment_on_tool
      frame: {rpy: [0, 0, 45]}
    expect:
      # off by m|g| - (R_ws (b + d t))_z = 4.905 + 3 + 0.025 N (t = 2.5 s) = 7.93 N
      - abs(mean(f_ext.z, t=2..3) - 17.93) < 0.01
