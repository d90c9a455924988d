# The position interface (docs/robots.md, "Position-controlled arms"): the paper scenario
# (graphs/paper/paper_scenario.yaml: the 2-link arm, the workpiece of 50 000 N/m at z = -0.5, the
# force sensor 10 ms late) on an arm that takes joint positions, not torques. The MVDFC chain of
# graphs/mvdfc.yaml ends in a joint_position_command instead of the impedance: the command follows
# the admittance by damped-least-squares differential IK, and the arm's own servo
# (robot.position_servo: tau = M(q) (w^2 (q_d - q) + 2 zeta w (dq_d - dq)) after its dead time)
# makes the torque.
#
# Tuning. In contact the servo plays the impedance's part: its stiffness at the tool is
# Lambda_z w^2, with Lambda_z = 1/3 kg the arm's task inertia along z at the contact pose — 11 800 N/m
# for a 30 Hz servo, 32 900 N/m for 50 Hz, against the impedance's K_di = 5000 N/m. The admittance
# layer sees the environment through it (in series with 50 000 N/m: 9 500 N/m at 30 Hz, 20 000 N/m
# at 50 Hz, 4 500 N/m with the impedance), so the stiffer the servo, the higher its loop's crossover
# and the more the sensor's 10 ms, the servo's dead time and its lag cost in phase.
#   servo_30hz   30 Hz, zeta 0.7, 3 ms of dead time (a UR-like servo): the paper's gains (zeta = 3 in
#                both layers) still hold 10 N;
#   servo_50hz   50 Hz, zeta 0.7, 2 ms: with the paper's gains the contact rings and breaks (19 N
#                peak to peak to the end, contact lost); zeta = 6 in both layers moves the crossover
#                down and holds 10 N.
# In the steady state the tool rests 0.2 mm into the workpiece (10 N / 50 000 N/m) and the command
# (the admittance) 0.844 mm (30 Hz) or 0.304 mm (50 Hz) below it: 10 N over the servo's stiffness.
# The command's gain k = 200 1/s only removes the first-order step's residue (its state is the
# command, not the measured tool: layers/joint_position_command.h); lambda = 0.01 m is far from
# the arm's singularities here (J J^T ~ 0.25 m^2).
description: MVDFC on the paper's 2-link arm through its joint position servo, dead time 10 ms, 10 N
duration: 3.0                    # s
physics_substeps: 1              # physics steps per 1 ms control period (ZOH torque)

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]       # m
  link_masses: [1.0, 1.0]        # kg, COM mid-link, I = m l^2 / 12
  tip_radius: 0.005              # m; the tool point is the sphere centre
  gravity_compensation: true     # the servo's torque is added on top
  initial_tool_position: [0.5, -0.45]   # at rest, 5 cm above the workpiece
  position_servo:
    bandwidth: 30                # Hz
    damping_ratio: 0.7
    dead_time: 0.003             # s, the servo's own (3 control periods)

environment:
  objects:
    workpiece:                   # top face at z = -0.5, x in [0.3, 0.7]
      type: box
      center: [0.5, 0.0, -0.55]
      size: [0.4, 0.2, 0.1]      # m, full extents
      stiffness: 50000           # N/m, the paper's K_z
      damping: 0

sensors:
  force:
    dead_time: 0.01              # s, the paper's T
    cutoff_frequency: 0
    noise_std: 0

controller:
  axes: [x, z]
  control_period: 0.001          # s
  nodes:
    target:                      # X0, 5 mm below the workpiece surface
      type: target
      position: [0.5, -0.505]
    force_control:               # eq 3
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: force_error_integral
          gain: [0, 20]
          desired_force: [0, 10] # N
          enable_above: 1
          disable_below: 0.5
    admittance:                  # eq 1
      type: virtual_dynamics
      reference: force_control
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: delayed_external_force
    command:                     # the joint position and velocity command the servo follows
      type: joint_position_command
      reference: admittance
      gain: 200                  # 1/s
      dls_damping: 0.01          # m
      joint_lower: [-3.0, -3.0]  # rad
      joint_upper: [3.0, 3.0]
      max_joint_speed: 3         # rad/s

outputs:
  trace: true
  plot: true

# Measured: the numbers beside each line (30 Hz; 50 Hz). Deterministic runs; the bounds leave room.
expect:
  - finite == 1
  - max(abs(f_ext.z - 10), t=2..3) < 0.2 # the steady state: 10 N within 0.2 N (3.4e-7 N; 1.7e-6 N)
  - abs(steady_state_error) < 0.05       # 0.0000 N
  - late_ripple < 0.01                   # 0.0000 N
  - max(limits, t=0..3) == 0             # no joint limit acted

cases:
  servo_30hz: {}
  servo_50hz:
    robot.position_servo.bandwidth: 50
    robot.position_servo.dead_time: 0.002
    controller.nodes.force_control.damping_ratio: 6
    controller.nodes.admittance.damping_ratio: 6
