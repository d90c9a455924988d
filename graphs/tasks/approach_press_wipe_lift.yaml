# A task driven by conditions, not times (docs/tasks.md, Phases): the planar arm approaches a
# workpiece in the air until the proximity sensor reads less than 5 mm or the tool touches, presses
# with 10 N until the force has settled within 0.1 N for 0.2 s, wipes 0.15 m along x, and lifts
# 2 cm. Nothing in the file knows the workpiece's height: the cases move it 2 cm up and down and
# every phase still completes (the trace's `phase` column: 0 approach ... 4 done; 5 abort, entered
# on a fault or a phase's timeout, must never appear).
# Measured: contact at 1.13 / 1.53 / 1.93 s (higher / nominal / lower), settled 10 N 1.2-1.5 s
# later, the wipe 3.0 s, the lift 0.12 s; the same in each case, shifted by the approach.
#   The approach ramps the target down at 0.05 m/s toward z = -0.56 (below every workpiece);
# the press softens the force_control layer's z stiffness to 20 N/m, so that where the target sits
# below the surface matters little (at most 1.6 N) and the force integral holds 10 N; the wipe
# ramps the target 0.15 m along x; the lift stiffens z again with the target 8 cm above the highest
# workpiece.
description: approach until proximity or contact, press 10 N until settled, wipe 0.15 m, lift 2 cm (planar arm)
duration: 10.0
physics_substeps: 1

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]
  link_masses: [1.0, 1.0]
  tip_radius: 0.005
  gravity_compensation: true
  initial_tool_position: [0.45, -0.42]   # 8 cm above the nominal workpiece

environment:
  objects:
    workpiece:                   # top face at z = -0.5 (nominal), x in [0.3, 0.8]
      type: box
      center: [0.55, 0.0, -0.55]
      size: [0.5, 0.2, 0.1]
      stiffness: 50000
      damping: 0

sensors:
  force:
    dead_time: 0.01              # s, the paper's T
  proximity:
    - direction: [0, 0, -1]      # channel 0: straight down from the tool point
      range: 0.05                # m

controller:
  axes: [x, z]
  control_period: 0.001
  nodes:
    target:
      type: target
      position: [0.45, -0.42]    # where the tool starts: nothing moves before the first phase
    force_control:
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: force_error_integral
          gain: [0, 20]
          desired_force: [0, 10]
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
      stiffness: 5000
      damping_ratio: 1
  phases:
    - name: approach             # 0
      set: {target.position: [0.45, -0.56]}
      ramp: 2.8                  # s: 0.14 m at 0.05 m/s
      until: proximity < 0.005 or force.z > 1
      timeout: 4
      on_fault: abort
    - name: press                # 1
      set: {force_control.stiffness: [500, 20], force_control.damping: [134.164, 134.164]}
      ramp: 0.1
      until: abs(force.z - 10) < 0.1
      for: 0.2
      timeout: 5
      on_fault: abort
    - name: wipe                 # 2
      set: {target.position: [0.6, -0.56]}
      ramp: 3.0                  # s: 0.15 m at 0.05 m/s
      until: moved > 0.149
      timeout: 5
      on_fault: abort
    - name: lift                 # 3
      set: {force_control.stiffness: [500, 500], force_control.damping_ratio: 3, target.position: [0.6, -0.40],
            force_control.force_error_integral.desired_force: 0}
      ramp: 0.5
      until: moved > 0.02
      timeout: 3
      on_fault: abort
    - name: done                 # 4
    - name: abort                # 5

expect:                          # measured at all three heights: phase 4 from 5.4-6.6 s, no fault,
  - finite == 1                  # peak 12.23 N, |f - 10| <= 0.084 N while wiping
  - max(phase, t=9.5..10) == 4 and min(phase, t=9.5..10) == 4   # every phase completed
  - max(phase, t=0..10) <= 4                                   # never aborted
  - max(faults, t=0..10) == 0
  - max(f_ext.z, t=0..10) < 15                                 # the contact without a spike
  - max(abs(f_ext.z - 10), t=3.5..5.3) < 0.2                   # 10 N held while wiping (every case wipes then)
cases:
  nominal: {}
  higher:                        # the workpiece 2 cm higher: top face at z = -0.48
    environment.objects.workpiece.center: [0.55, 0.0, -0.53]
  lower:                         # 2 cm lower: z = -0.52
    environment.objects.workpiece.center: [0.55, 0.0, -0.57]
