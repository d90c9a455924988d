#include "runner/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "framework/task_frame.h"
#include "scenario/robot_spec.h"
#include "scenario/shapes/shape_type.h"

namespace mvdc::sim {

namespace {

SimulationConfig simulation_config(const ScenarioCase& c) {
  SimulationConfig config;
  config.control_dt = c.control_period;
  config.substeps = c.physics_substeps;
  config.gravity = c.gravity;
  config.force_sensor = c.force_sensor;
  config.wrist = c.wrist;
  config.tool = c.robot.tool;
  return config;
}

}  // namespace

int first_source_node(const Graph& graph) {
  for (std::size_t i = 0; i < graph.nodes().size(); ++i)
    if (graph.nodes()[i].role == NodeRole::kSource) return static_cast<int>(i);
  return -1;
}

ClosedLoop::ClosedLoop(const ScenarioCase& c)
    : case_(c), sim_(simulation_config(c), robot_factory(c.robot)), joints_(sim_.robot().dof()),
      controller_(c.graph, joints_), seen_(c.graph->axes()) {
  const Graph& graph = *c.graph;
  const int axes = graph.axes();
  for (const ObjectSpec& o : c.objects) {
    Environment& env = sim_.environment();
    const Environment::ObjectId id = shape_type(o).add(env, o);
    if (!o.present) sim_.environment().remove(id);
    ids_.push_back(id);
  }
  for (const ProximitySpec& p : c.proximity) sim_.add_proximity_sensor(p.direction, p.range);
  for (const EventSpec& e : c.events) {
    if (e.action == EventSpec::Action::kFault) {
      int component = -1;
      if (e.channel >= 0 && e.sensor == EventSpec::Sensor::kForce) {
        const std::vector<std::string>& names = task_frame_axis_names();  // x, y, z, rx, ry, rz: the wrench's order
        const auto it = std::find(names.begin(), names.end(), graph.axis_names()[static_cast<std::size_t>(e.channel)]);
        component = it == names.end() ? -1 : static_cast<int>(it - names.begin());
      }
      faults_.push_back({&e, false, {}, component});
    }
    for (const InputSetting& setting : e.inputs) event_inputs_.push_back(controller_.input_id(setting.name));
  }
  JointVector q0;
  try {
    q0 = initial_joint_positions(sim_.robot(), c.robot);
  } catch (const std::exception& e) {
    throw std::runtime_error(
        fmt::format("{}: robot: initial configuration: {}", c.source, e.what()));  // checked at load
  }
  sim_.set_joint_state(q0, JointVector::Zero(joints_));
  robot_.resize(axes, joints_);
  sim_.fill_state(robot_);
  controller_.reset(robot_);
  // a position graph drives the arm through its servo (both or neither: checked at load)
  const bool position = controller_.state().output.position_command();
  if (position != c.robot.position_servo.has_value()) {
    throw std::runtime_error(fmt::format("{}: robot: {}", c.source,
                                         position ? "the graph commands joint positions: the arm needs a position_servo"
                                                  : "a position_servo needs a graph that commands joint positions"));
  }
  if (position) {
    servo_.emplace(*c.robot.position_servo, c.control_period, joints_, mass_matrix_function(c.robot));
    servo_->reset(q0);
  }

  steps_ = std::lround(c.duration / c.control_period);
  x_task_.setZero(axes);
  tracked_node_ = first_source_node(graph);
  const int tracked_axes = tracked_node_ >= 0 ? graph.nodes()[static_cast<std::size_t>(tracked_node_)].axes() : 0;
  reference_offset_.setZero(tracked_axes);
  reference_velocity_.setZero(tracked_axes);
}

void ClosedLoop::add_observer(StepObserver& observer) {
  if (observer_count_ == kMaxObservers)
    throw std::logic_error(fmt::format("ClosedLoop: more than {} step observers", kMaxObservers));
  observers_[static_cast<std::size_t>(observer_count_++)] = &observer;
}

void ClosedLoop::apply_faults(const SensorSignals& real) {
  seen_ = real;
  for (ActiveFault& a : faults_) {
    const EventSpec& e = *a.event;
    const bool on = t_ + 1e-9 >= e.time && t_ + 1e-9 < e.time + e.duration;
    if (!on) {
      a.started = false;
      continue;
    }
    if (!a.started) {
      a.held = real;
      a.started = true;
    }
    const bool force = e.sensor == EventSpec::Sensor::kForce;
    if (force && case_.graph->has_sensor()) {
      // the controller derives its force from the wrist reading (and ignores `force`)
      for (int k = 0; k < 6; ++k) {
        if (a.wrench_component >= 0 && k != a.wrench_component) continue;
        double& value = seen_.wrench[k];
        switch (e.fault) {
          case EventSpec::Fault::kNaN: value = std::numeric_limits<double>::quiet_NaN(); break;
          case EventSpec::Fault::kFreeze:
          case EventSpec::Fault::kDropout: value = a.held.wrench[k]; break;
          case EventSpec::Fault::kSpike: value += e.magnitude; break;
        }
      }
      if (e.fault == EventSpec::Fault::kDropout) seen_.force_sample = a.held.force_sample;
      continue;
    }
    const int count = force ? static_cast<int>(real.force.size()) : kMaxProximityChannels;
    for (int k = 0; k < count; ++k) {
      if (e.channel >= 0 && k != e.channel) continue;
      double& value = force ? seen_.force[k] : seen_.proximity[static_cast<std::size_t>(k)];
      const double held = force ? a.held.force[k] : a.held.proximity[static_cast<std::size_t>(k)];
      switch (e.fault) {
        case EventSpec::Fault::kNaN: value = std::numeric_limits<double>::quiet_NaN(); break;
        case EventSpec::Fault::kFreeze:
        case EventSpec::Fault::kDropout: value = held; break;
        case EventSpec::Fault::kSpike: value += e.magnitude; break;
      }
    }
    // a dropout delivers no new samples: the counter stops
    if (force && e.fault == EventSpec::Fault::kDropout) seen_.force_sample = a.held.force_sample;
  }
}

void ClosedLoop::step() {
  const ScenarioCase& c = case_;
  t_ = static_cast<double>(step_) * c.control_period;
  // scheduled object and input events at or before this control instant (faults act through apply_faults)
  while (next_event_ < c.events.size() && c.events[next_event_].time <= t_ + 1e-9) {
    const EventSpec& e = c.events[next_event_++];
    if (e.action == EventSpec::Action::kFault) continue;
    if (e.action == EventSpec::Action::kSet) {
      // applied by this step's controller at the start of its period (checked at load); a value
      // refused anyway (a hand-made case) changes nothing and is counted by the controller, which
      // reports it in the next step's limits (kLimitInputRejected) and the summary (rejected_inputs)
      for (const InputSetting& setting : e.inputs)
        controller_.set_input(event_inputs_[next_event_input_++], setting.values, e.ramp);
      continue;
    }
    const auto id = ids_[static_cast<std::size_t>(e.object_index)];
    if (e.action == EventSpec::Action::kRemove) sim_.environment().remove(id);
    else sim_.environment().insert(id);
  }
  sim_.fill_state(robot_);
  // the tool in the graph's task frame, when it has one (the axes its references are written in)
  x_task_ = c.graph->task_frame().to_task(robot_.x);
  // the tool against its reference at this instant (before the step advances it one period), in
  // the task frame the reference is written in
  if (tracked_node_ >= 0) {
    const GraphNode& node = c.graph->nodes()[static_cast<std::size_t>(tracked_node_)];
    const NodeMotion& ref = controller_.motion(tracked_node_);
    for (int a = 0; a < node.axes(); ++a) {
      reference_offset_[a] = x_task_[node.axis_index[static_cast<std::size_t>(a)]] - ref.x[a];
      reference_velocity_[a] = ref.dx[a];
    }
    if (ref.has_orientation && robot_.has_orientation)
      reference_orientation_error_ = Eigen::AngleAxisd(ref.orientation.conjugate() * robot_.orientation).angle();
  }
  apply_faults(sim_.sensed());
  out_ = &controller_.step(robot_, seen_, c.control_period);
  if (!out_->ok()) ++fault_steps_;
  // a position graph: the servo's torque from the joint commands (through its dead time)
  if (servo_) servo_->step(out_->joint_position, out_->joint_velocity, robot_.q, robot_.dq);
  in_contact_ = sim_.environment().in_contact();

  for (int k = 0; k < observer_count_; ++k) observers_[static_cast<std::size_t>(k)]->on_step(*this);
  sim_.advance(servo_ ? servo_->torque() : out_->torque);
  ++step_;
}

bool ClosedLoop::run(const std::atomic<bool>* cancel) {
  while (!finished()) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return false;
    step();
  }
  return true;
}

}  // namespace mvdc::sim
