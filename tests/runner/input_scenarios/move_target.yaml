# The target of the paper's MVDFC moved in free space by set: events (tests/runner/input_events_test.cc):
# a step at 0.5 s (between two control instants: it applies at 0.501 s), a ramp over 0.1 s at 1 s.
duration: 1.5
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
controller: ../../../graphs/mvdfc.yaml
events:
  - time: 1.0
    set:
      target.position: [0.5, -0.45]
    ramp: 0.1
  - time: 0.5005
    set:
      target.position: -0.46
