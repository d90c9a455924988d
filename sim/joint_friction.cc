#include "sim/joint_friction.h"

#include <cmath>

namespace mvdc::sim {

JointFriction JointFriction::panda() {
  // Gaz, Cognetti, Oliva, Robuffo Giordano, De Luca, RA-L 2019, Table I.
  JointFriction f;
  f.phi1.resize(7);
  f.phi2.resize(7);
  f.phi3.resize(7);
  f.phi1 << 0.54615, 0.87224, 0.64068, 1.2794, 0.83904, 0.30301, 0.56489;
  f.phi2 << 5.1181, 9.0657, 10.136, 5.5903, 8.3469, 17.133, 10.336;
  f.phi3 << 0.039533, 0.025882, -0.04607, 0.036194, 0.026226, -0.021047, 0.0035526;
  return f;
}

JointVector JointFriction::torque(const JointVector& dq) const {
  JointVector t(dq.size());
  for (int j = 0; j < dq.size(); ++j) {
    t[j] = phi1[j] / (1.0 + std::exp(-phi2[j] * (dq[j] + phi3[j]))) - phi1[j] / (1.0 + std::exp(-phi2[j] * phi3[j]));
  }
  return t;
}

}  // namespace mvdc::sim
