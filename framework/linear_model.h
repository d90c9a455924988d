// What node and virtual-force types declare about themselves for the stability analysis
// (docs/analysis.md): their dynamics as linear models at an operating point, and which force a
// virtual force regulates (for the metrics and the scenario checks). A type that declares no
// linear model is opaque to the analysis ("cannot linearise TYPE (node NAME)").
//
// Everything is on the owning node's axes, SI units. None of this runs in the control step.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/msd_integrator.h"
#include "framework/types.h"

namespace mvdc {

/// A node's dynamics as the analysis sees them.
struct NodeLinearModel {
  enum class Kind {
    kFixedPoint,        ///< a source at `position` (m), at rest
    kMassSpringDamper,  ///< M e'' + D e' + K e = sum of the node's virtual forces, e = x - x_ref
    kTaskImpedance,     ///< the command on the tool: F = -D (x' - x_ref') - K (x - x_ref)
    /// joint positions for the arm's servo by damped-least-squares differential IK on an
    /// integrated command q_c: dq = J^T (J J^T + lambda^2 I)^-1 (x_ref' + k (x_ref - x_c)),
    /// x_c = x + J (q_c - q), q_c += dq dt (layers/joint_position_command.h)
    kJointPositionCommand,
  };
  Kind kind = Kind::kFixedPoint;
  AxisVector position;                  ///< kFixedPoint, m
  AxisMatrix mass, damping, stiffness;  ///< kMassSpringDamper: M (kg), D (N*s/m), K (N/m); kTaskImpedance: D, K
  Integrator integrator = Integrator::kSemiImplicitEuler;  ///< kMassSpringDamper: how one control period is stepped
  /// kTaskImpedance: its joint-space terms, N*m/rad and N*m*s/rad (layers/impedance.h)
  double posture_stiffness = 0.0, posture_damping = 0.0, orientation_stiffness = 0.0, orientation_damping = 0.0;
  /// kJointPositionCommand: k (1/s, node axes) and lambda (m)
  AxisVector command_gain;
  double dls_damping = 0.0;
  std::vector<std::string> notes;  ///< what the model leaves out (e.g. a null-space posture term)
};

struct ForceLinearModel;

/// Where a virtual force is linearised: the static operating point of the closed loop.
struct ForceOperatingPoint {
  AxisVector sensed_force;            ///< N, the sensed force at the point (node axes)
  std::span<const double> proximity;  ///< m, SensorSignals::proximity at the point (+inf: no reading)
  double dt = 0.0;                    ///< control period, s
  /// This force's model at the previous estimate of the point (null at the first): lets a switch
  /// with hysteresis (on above one level, off below a lower one) stay on once it is on.
  const ForceLinearModel* previous = nullptr;
};

/// A virtual force linearised at an operating point, affine in its inputs: the sensed force s
/// (N, after `dead_time_samples` control periods of its own delay) and the owning node's own
/// absolute velocity v (m/s); z its internal state (nz doubles), F its output (N):
///
///   continuous:                   z' = A z + Bs s + Bv v + c        F = C z + Ds s + Dv v + f0
///   one control period, as        z+ = Ad z + Bsd s + Bvd v + cd    F = C z+ + Ds s + Dv v + f0
///   compute() runs it:
///
/// with s and v of the start of the period. At rest (v = 0) the static equations are z' = 0.
struct ForceLinearModel {
  int dead_time_samples = 0;
  Eigen::MatrixXd A, Bs, Bv, C, Ds, Dv;  ///< nz x nz, nz x n, nz x n, n x nz, n x n, n x n
  Eigen::MatrixXd Ad, Bsd, Bvd;          ///< nz x nz, nz x n, nz x n
  Eigen::VectorXd c, cd;                 ///< nz
  Eigen::VectorXd f0;                    ///< n, N (the output at z = 0, s = 0, v = 0)
  std::vector<int> state_axis;           ///< node axis of each state (-1: none)
  std::vector<std::string> state_names;  ///< e.g. "integral.z"
  std::vector<std::string> notes;        ///< assumptions taken at this point

  /// A model without state on n axes (all matrices sized, zero).
  static ForceLinearModel stateless(int n);
  /// A model with nz states on n axes (all matrices sized, zero).
  static ForceLinearModel with_states(int n, int nz);
  int states() const { return static_cast<int>(A.rows()); }
  /// Whether the output depends on the sensed force (a force-feedback path).
  bool reads_force() const { return Ds.cwiseAbs().sum() > 0.0 || Bs.cwiseAbs().sum() > 0.0; }
};

/// A virtual force that drives the sensed force toward `desired_force` (N, node axes) on the axes
/// where it is non-zero; `parameter` names the key that gives it (for located messages).
struct ForceRegulation {
  AxisVector desired_force;
  std::string parameter;
};

inline ForceLinearModel ForceLinearModel::with_states(int n, int nz) {
  ForceLinearModel m;
  m.A = Eigen::MatrixXd::Zero(nz, nz);
  m.Bs = m.Bv = Eigen::MatrixXd::Zero(nz, n);
  m.C = Eigen::MatrixXd::Zero(n, nz);
  m.Ds = m.Dv = Eigen::MatrixXd::Zero(n, n);
  m.Ad = Eigen::MatrixXd::Zero(nz, nz);
  m.Bsd = m.Bvd = Eigen::MatrixXd::Zero(nz, n);
  m.c = m.cd = Eigen::VectorXd::Zero(nz);
  m.f0 = Eigen::VectorXd::Zero(n);
  m.state_axis.assign(static_cast<std::size_t>(nz), -1);
  m.state_names.assign(static_cast<std::size_t>(nz), std::string());
  return m;
}

inline ForceLinearModel ForceLinearModel::stateless(int n) { return with_states(n, 0); }

}  // namespace mvdc
