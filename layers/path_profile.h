// The timing profiles of a trajectory's segments and goals (layers/trajectory.h): the
// rest-to-rest min-jerk profile and the quintic from any position, velocity and acceleration to
// rest. No allocation.
#pragma once

#include <cstddef>

namespace mvdc {

/// A profile's value and its first two derivatives.
struct PathProfile {
  double s, ds, dds;
};

/// The rest-to-rest min-jerk profile s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 and its derivatives in
/// tau, tau in [0, 1].
PathProfile min_jerk(double tau);

/// The quintic from (x0, v0, a0) at t = 0 to (x0 + h, 0, 0) at t = d (s): its coefficients c0..c5
/// (x(t) = sum c_k t^k), written to c[k * stride].
void quintic(double x0, double v0, double a0, double h, double d, double* c, std::size_t stride);

/// A quintic's value and first two derivatives at t (its coefficients at c[k * stride]).
PathProfile quintic_at(const double* c, std::size_t stride, double t);

}  // namespace mvdc
