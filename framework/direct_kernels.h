// Direct kernels: what a node or virtual-force type may offer the execution plan
// (framework/execution_plan.h) instead of its virtual member functions.
//
// A type that inherits DirectForce or DirectNode besides VirtualForce or Node hands the plan, once,
// at Controller construction, plain function pointers to kernels specialised for the node's axis
// count; the plan then calls them with a few pointers (no context object, no try/catch: a direct
// kernel must not throw). A kernel computes exactly what the virtual member function computes, bit
// for bit (the types implement one with the other). The capability is a separate base class, not
// a virtual function of Node or VirtualForce, so that the plugin interface stays as it is: a
// plugin's types are called through their virtual functions, as before.
#pragma once

#include "framework/node_motion.h"
#include "framework/robot_state.h"

namespace mvdc {

class Node;
class VirtualForce;

/// What a force kernel reads and writes; everything on the owning node's axes.
struct ForceKernelArgs {
  const double* sensed_force;  ///< N (ForceContext::sensed_force)
  const double* proximity;     ///< the step's sanitised distances, m (SensorSignals::proximity)
  const NodeMotion* self;      ///< the owning node's motion at the start of the period
  double dt;                   ///< control period, s
  double* state;               ///< the force's state (VirtualForce::state_size() doubles)
  double* force;               ///< out, N: every axis written (VirtualForce::compute)
  double* observables;         ///< out, or null: VirtualForce::observe() of the new state
};
using ForceKernel = void (*)(const VirtualForce& force, const ForceKernelArgs& args);

class DirectForce {
 public:
  /// The kernel for a node of `axes` axes (VirtualForce::compute, then, when
  /// ForceKernelArgs::observables is set, VirtualForce::observe); null for none.
  virtual ForceKernel force_kernel(int axes) const = 0;

 protected:
  ~DirectForce() = default;
};

/// Virtual-object limits for an advance kernel (Node::limit, LimitContext).
struct AdvanceLimits {
  const AxisVector* tool_position;  ///< m, node axes
  double max_speed;                 ///< m/s, 0 = none
  double max_offset;                ///< m, 0 = none
};

/// What an advance kernel reads and writes (Node::advance, then Node::limit).
struct AdvanceKernelArgs {
  const NodeMotion* reference;  ///< already advanced (null for sources)
  const double* force;          ///< the summed virtual force, N, node axes
  NodeMotion* self;
  double* state;
  const AdvanceLimits* limits;  ///< null: no limits
};
/// Returns the NodeLimit bits of the limits that acted.
using AdvanceKernel = unsigned (*)(const Node& node, const AdvanceKernelArgs& args);

/// What a command kernel reads and writes (Node::command).
struct CommandKernelArgs {
  const RobotState* robot;
  const NodeMotion* reference;
  const AxisVector* tool_position;
  const AxisVector* tool_velocity;
  const TaskJacobian* jacobian;
  double dt;
  double* state;
  AxisVector* task_force;  ///< out, N, node axes (sized): every entry written
  JointVector* torque;     ///< out, N*m, all joints (sized): every entry written
};
using CommandKernel = void (*)(const Node& node, const CommandKernelArgs& args);

class DirectNode {
 public:
  /// Whether advance() never changes anything (a fixed source): the plan skips it.
  virtual bool fixed() const { return false; }
  /// Node::advance (and Node::limit) for `axes` axes; null for none.
  virtual AdvanceKernel advance_kernel(int) const { return nullptr; }
  /// Node::command for `axes` axes; null for none.
  virtual CommandKernel command_kernel(int) const { return nullptr; }

 protected:
  ~DirectNode() = default;
};

}  // namespace mvdc
