#include "layers/path_profile.h"

namespace mvdc {

PathProfile min_jerk(double tau) {
  const double u = 1.0 - tau;
  return {tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau), 30.0 * tau * tau * u * u,
          60.0 * tau * u * (1.0 - 2.0 * tau)};
}

void quintic(double x0, double v0, double a0, double h, double d, double* c, std::size_t stride) {
  const double d2 = d * d, d3 = d2 * d, d4 = d3 * d, d5 = d4 * d;
  c[0] = x0;
  c[stride] = v0;
  c[2 * stride] = 0.5 * a0;
  c[3 * stride] = (20.0 * h - 12.0 * v0 * d - 3.0 * a0 * d2) / (2.0 * d3);
  c[4 * stride] = (-30.0 * h + 16.0 * v0 * d + 3.0 * a0 * d2) / (2.0 * d4);
  c[5 * stride] = (12.0 * h - 6.0 * v0 * d - a0 * d2) / (2.0 * d5);
}

PathProfile quintic_at(const double* c, std::size_t stride, double t) {
  const auto k = [&](int i) { return c[static_cast<std::size_t>(i) * stride]; };
  return {k(0) + t * (k(1) + t * (k(2) + t * (k(3) + t * (k(4) + t * k(5))))),
          k(1) + t * (2.0 * k(2) + t * (3.0 * k(3) + t * (4.0 * k(4) + t * 5.0 * k(5)))),
          2.0 * k(2) + t * (6.0 * k(3) + t * (12.0 * k(4) + t * 20.0 * k(5)))};
}

}  // namespace mvdc
