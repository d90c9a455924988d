// Joint friction of a URDF arm (Gaz et al., RA-L 2019).
#pragma once

#include "framework/types.h"

namespace mvdc::sim {

/// Joint friction of Gaz et al. (RA-L 2019, Table I), per joint j:
///   tau_f,j(dq) = phi1/(1 + exp(-phi2 (dq + phi3))) - phi1/(1 + exp(-phi2 phi3)),
/// a smooth Coulomb-like torque with tau_f(0) = 0 that opposes the motion: the simulated joint
/// receives -tau_f(dq). N*m, s/rad, rad/s.
struct JointFriction {
  JointVector phi1, phi2, phi3;
  /// The Panda's identified values (7 joints).
  static JointFriction panda();
  JointVector torque(const JointVector& dq) const;  ///< tau_f (the arm gets -tau_f)
};
}  // namespace mvdc::sim
