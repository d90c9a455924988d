# The Panda twin of graphs/tasks/approach_press_wipe_lift.yaml (docs/tasks.md, Phases): the
# Panda-like 7-joint arm of graphs/tasks/panda_wiping.yaml, from its "ready" pose (tool point at
# z = 0.4669 m, pointing down), approaches a horizontal workpiece in the air until the proximity
# sensor reads less than 5 mm or the tool touches, presses with 10 N until the force has settled
# within 0.1 N for 0.2 s, wipes 0.15 m along x, and lifts 2 cm. Nothing in the file knows the
# workpiece's height: the cases move it 2 cm up and down and every phase still completes (the
# trace's `phase` column: 0 approach ... 4 done; 5 abort, entered on a fault or a phase's timeout,
# must never appear).
# Measured: proximity < 5 mm at 0.89 / 1.29 / 1.69 s (higher / nominal / lower), contact 0.10 s
# later, settled 10 N at 3.46 / 3.46 / 3.30 s (the approach's target ramp ends at 1.94 s and the
# force settles after it), the wipe 3.05 s, the lift 0.21-0.22 s; done at 6.73 / 6.73 / 6.55 s.
#   The approach ramps the target down at 0.05 m/s toward z = 0.37 m (below every workpiece); the
# press softens the force_control layer's z stiffness to 20 N/m (its damping kept), so that where
# the target sits below the surface matters little (1-5 cm: at most 1 N) and the force integral holds
# 10 N; the wipe ramps the target 0.15 m along x; the lift stiffens z again with the target 6 cm
# above the highest workpiece. The chain is graphs/panda_mvdfc.yaml's, with the admittance on z only
# (graphs/tasks/panda_wiping.yaml's z_only case): x and y are position controlled by the impedance.
description: approach until proximity or contact, press 10 N until settled, wipe 0.15 m, lift 2 cm (Panda)
duration: 7.5
physics_substeps: 1

robot:
  type: urdf
  urdf: ../../models/panda/panda.urdf
  tool_link: panda_tcp           # the hand's TCP (0.1034 m beyond the flange)
  tool_offset: [0, 0, 0.02]      # m, in panda_tcp's frame: a 2 cm fixture
  tip_radius: 0.005              # m, the tool point is the sphere centre
  task_axes: [x, y, z]
  gravity_compensation: true     # as under FCI
  joint_friction: true           # Gaz et al.'s identified friction on every joint
  torque_limits: true            # 87/87/87/87/12/12/12 N*m from the URDF
  # the "ready" pose: tool point at (0.306891, 0, 0.466882) pointing straight down
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]

environment:
  objects:
    workpiece:                   # top face at z = 0.40 m (nominal), x in [0.25, 0.55]: 6.7 cm below the tool
      type: box
      center: [0.4, 0.0, 0.35]
      size: [0.3, 0.3, 0.1]      # m, full extents
      stiffness: 10000           # N/m, as graphs/paper/panda_damping.yaml
      damping: 50                # N*s/m

sensors:
  force:                         # the Panda scenarios' force estimate, with less noise: a white 0.05 N
    dead_time: 0.005             # s  (graphs/tasks/panda_wiping.yaml's) leaves a 0.1 N band on 4.6 % of
    time_constant: 0.005         # s  the samples, so "within 0.1 N for 0.2 s" would almost never hold;
    noise_std: 0.02              # N  at 0.02 N (5 sigma) it holds once the force has settled
    seed: 1
  proximity:
    - direction: [0, 0, -1]      # channel 0: straight down from the tool point
      range: 0.05                # m

controller:
  axes: [x, y, z]
  control_period: 0.001          # s
  safety:                        # the Panda's limits (docs/hardware.md, "Safety values")
    max_torque: [87, 87, 87, 87, 12, 12, 12]   # N*m per joint (the Panda's rated torques)
    max_force_age: 10            # control periods (10 ms) without a new force sample: stale
    min_manipulability: 0.005    # m^3 on x, y, z: kFaultSingularPose (docs/reliability.md, "Singular poses")
    # on the robot also max_torque_rate: 1000 N*m/s (left out here: graphs/panda_mvdfc.yaml says why)
  nodes:
    target:
      type: target
      position: [0.306891, 0.0, 0.466882]   # where the tool starts: nothing moves before the first phase
    force_control:               # eq 3, as graphs/panda_mvdfc.yaml
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: force_error_integral
          gain: [0, 0, 10]       # k_i: only z is force controlled
          desired_force: [0, 0, 10]   # N, pressing down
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
          gain: [0, 0, 1]        # z only
    impedance:                   # eq 2 with eq 8: K_di = 2000 N/m
      type: impedance
      reference: admittance
      stiffness: 2000
      damping_ratio: 1
      orientation_stiffness: 60  # N*m/rad: holds the tool pointing down
      orientation_damping: 4     # N*m*s/rad
      posture_stiffness: 10      # N*m/rad: the elbow's null-space motion, toward q at reset
      posture_damping: 2         # N*m*s/rad
  phases:
    - name: approach             # 0
      set: {target.position: [0.306891, 0.0, 0.37]}
      ramp: 1.94                 # s: 0.097 m at 0.05 m/s
      until: proximity < 0.005 or force.z > 1
      timeout: 4
      on_fault: abort
    - name: press                # 1
      set: {force_control.stiffness: [500, 500, 20], force_control.damping: [134.164, 134.164, 134.164]}
      ramp: 0.1
      until: abs(force.z - 10) < 0.1
      for: 0.2
      timeout: 5
      on_fault: abort
    - name: wipe                 # 2
      set: {target.position: [0.456891, 0.0, 0.37]}
      ramp: 3.0                  # s: 0.15 m at 0.05 m/s
      until: moved > 0.149
      timeout: 5
      on_fault: abort
    - name: lift                 # 3
      set: {force_control.stiffness: [500, 500, 500], force_control.damping_ratio: 3,
            target.position: [0.456891, 0.0, 0.48], force_control.force_error_integral.desired_force: 0}
      ramp: 0.5
      until: moved > 0.02
      timeout: 3
      on_fault: abort
    - name: done                 # 4
    - name: abort                # 5

outputs:
  trace: true
  plot: true
  manipulability: true           # the trace's manipulability column: what min_manipulability guards

expect:                          # measured at all three heights: phase 4 from 6.55-6.73 s, no fault,
  - finite == 1                  # peak 15.20 / 15.20 / 13.51 N, |f - 10| <= 0.27 N while wiping,
  - max(phase, t=7..7.5) == 4 and min(phase, t=7..7.5) == 4   # manipulability 0.066-0.151 m^3
  - max(phase, t=0..7.5) <= 4                                # never aborted
  - max(faults, t=0..7.5) == 0
  - max(f_ext.z, t=0..7.5) < 18                              # the contact without a spike
  - max(abs(f_ext.z - 10), t=3.6..6.3) < 0.35                # 10 N held while wiping (every case wipes then)
  - min(manipulability, t=0..7.5) > 0.05                     # far from min_manipulability (0.005)
cases:
  nominal: {}
  higher:                        # the workpiece 2 cm higher: top face at z = 0.42 (4.7 cm below the tool)
    environment.objects.workpiece.center: [0.4, 0.0, 0.37]
  lower:                         # 2 cm lower: z = 0.38 (8.7 cm below)
    environment.objects.workpiece.center: [0.4, 0.0, 0.33]
