// Force feedback of the wrong sign (kFaultWrongForceSign): the paper scenario with the force the
// controller reads negated drives the tool into the workpiece; the fault stops it early, with zero
// torque until reset. The right sign never trips it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "framework/controller.h"
#include "sim/runner/closed_loop.h"
#include "sim/runner/robot_spec.h"
#include "sim/runner/runner.h"
#include "sim/simulation.h"

namespace mvdc::sim {
namespace {

struct SignRun {
  double trip_time = -1.0;          ///< s, first step reporting kFaultWrongForceSign (-1: none)
  double peak_force = 0.0;          ///< N, largest true contact force |F_z| over the run
  double peak_force_at_trip = 0.0;  ///< N, largest true |F_z| up to the trip
  double peak_torque = 0.0;         ///< N*m, largest |tau_j| commanded over the run
  long torque_after_trip = 0;       ///< steps after the trip with a nonzero torque
};

// The paper scenario's loop (graphs/paper/paper_scenario.yaml) with the sensor output times `sign`.
SignRun run_paper(double sign, double duration) {
  ScenarioOptions options;
  options.sets = {"duration=" + std::to_string(duration)};
  const ScenarioCase c =
      load_scenario(std::string(MVDC_SOURCE_DIR) + "/graphs/paper/paper_scenario.yaml", options).front();
  SimulationConfig config;
  config.control_dt = c.control_period;
  config.substeps = c.physics_substeps;
  config.gravity = c.gravity;
  config.force_sensor = c.force_sensor;
  Simulation sim(config, robot_factory(c.robot));
  for (const ObjectSpec& o : c.objects)
    sim.environment().add_box(o.center, o.half_extents, o.contact, Eigen::Quaterniond(o.rotation));
  const int joints = sim.robot().dof();
  sim.set_joint_state(initial_joint_positions(sim.robot(), c.robot), JointVector::Zero(joints));
  Controller controller(c.graph, joints);
  RobotState robot;
  robot.resize(c.graph->axes(), joints);
  sim.fill_state(robot);
  controller.reset(robot);
  SensorSignals seen(c.graph->axes());
  SignRun run;
  const long steps = std::lround(duration / c.control_period);
  for (long k = 0; k < steps; ++k) {
    sim.fill_state(robot);
    seen = sim.sensed();
    seen.force *= sign;
    const ControlOutput& out = controller.step(robot, seen, c.control_period);
    const double force = std::abs(sim.true_force()[1]);
    run.peak_force = std::max(run.peak_force, force);
    if (run.trip_time < 0.0) run.peak_force_at_trip = run.peak_force;
    if ((out.faults & kFaultWrongForceSign) && run.trip_time < 0.0)
      run.trip_time = static_cast<double>(k) * c.control_period;
    if (run.trip_time >= 0.0 && out.torque.cwiseAbs().maxCoeff() > 0.0) ++run.torque_after_trip;
    run.peak_torque = std::max(run.peak_torque, out.torque.cwiseAbs().maxCoeff());
    sim.advance(out.torque);
  }
  return run;
}

TEST(WrongForceSign, FlippedSignFaultsBeforeTheForceRunsAway) {
  const SignRun run = run_paper(-1.0, 3.0);
  std::printf("wrong sign: trip at %.3f s, peak |F| %.1f N at the trip, %.1f N over the run, peak torque %.1f N*m\n",
              run.trip_time, run.peak_force_at_trip, run.peak_force, run.peak_torque);
  ASSERT_GE(run.trip_time, 0.0);
  EXPECT_LT(run.trip_time, 0.75);           // contact at 0.633 s; 0.720 s measured
  EXPECT_LT(run.peak_force_at_trip, 80.0);  // 66.9 N measured
  EXPECT_LT(run.peak_force, 80.0);          // 69.2 N measured: zero torque from the trip on
  EXPECT_EQ(run.torque_after_trip, 0);
}

TEST(WrongForceSign, RightSignNeverTrips) {
  const SignRun run = run_paper(1.0, 3.0);
  EXPECT_LT(run.trip_time, 0.0);
  EXPECT_NEAR(run.peak_force, 10.25, 0.5);  // 2.5 % overshoot of 10 N
}

}  // namespace
}  // namespace mvdc::sim
