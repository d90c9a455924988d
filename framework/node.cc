#include "framework/node.h"

#include "framework/virtual_force.h"

#include <algorithm>

namespace mvdc {

void Node::advance(const NodeMotion*, const AxisVector&, double, NodeMotion&, std::span<double>) const {}

void Node::command(const CommandContext&, std::span<double>, AxisVector& task_force, JointVector&) const {
  task_force.setZero();
}

unsigned Node::joint_command(const CommandContext&, std::span<double>, JointVector&, JointVector&) const {
  return kNodeLimitNone;
}

unsigned Node::limit(const LimitContext&, NodeMotion&, std::span<double>) const { return kNodeLimitNone; }

void Node::read_input(int, std::span<const double>, std::span<double> out) const {
  std::fill(out.begin(), out.end(), 0.0);
}

void Node::write_input(int, std::span<const double>, NodeMotion&, std::span<double>) const {}

void VirtualForce::read_input(int, std::span<const double>, std::span<double> out) const {
  std::fill(out.begin(), out.end(), 0.0);
}

void VirtualForce::write_input(int, std::span<const double>, std::span<double>) const {}

void VirtualForce::reset(std::span<double> state) const { std::fill(state.begin(), state.end(), 0.0); }

void VirtualForce::observe(std::span<const double>, std::span<double> out) const {
  std::fill(out.begin(), out.end(), 0.0);
}

}  // namespace mvdc
