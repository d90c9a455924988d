#include "virtual_forces/proximity_force.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace mvdc {

double ProximityForce::damping_at(double distance) const {
  if (!(distance < p_.range)) return 0.0;  // beyond range, +inf or NaN: no reading
  const double closeness = 1.0 - std::max(distance, 0.0) / p_.range;
  return p_.damping * std::pow(closeness, p_.exponent);
}

void ProximityForce::do_compute(const ForceContext& context, std::span<double>, AxisVector& force) const {
  const double c = damping_at(context.sensors.proximity[static_cast<std::size_t>(p_.channel)]);
  const double approach = context.self.dx.dot(p_.direction);
  if (c > 0.0 && approach > 0.0) force = -c * approach * p_.direction;
}

void ProximityForce::kernel(const VirtualForce& force, const ForceKernelArgs& args) {
  const ProximityForce& self = static_cast<const ProximityForce&>(force);
  const Params& p = self.p_;
  const double c = self.damping_at(args.proximity[static_cast<std::size_t>(p.channel)]);
  const double approach = args.self->dx.dot(p.direction);
  const bool braking = c > 0.0 && approach > 0.0;
  const double s = -c * approach;  // as do_compute's (-c * approach) * u
  for (Eigen::Index a = 0; a < p.direction.size(); ++a) args.force[a] = braking ? s * p.direction[a] : 0.0;
}

ForceKernel ProximityForce::force_kernel(int) const { return &kernel; }

std::optional<ForceLinearModel> ProximityForce::linear_model(const ForceOperatingPoint& point) const {
  const int n = static_cast<int>(p_.direction.size());
  ForceLinearModel m = ForceLinearModel::stateless(n);
  const auto channel = static_cast<std::size_t>(p_.channel);
  const double d =
      channel < point.proximity.size() ? point.proximity[channel] : std::numeric_limits<double>::infinity();
  const double c = damping_at(d);
  m.Dv = -0.5 * c * p_.direction * p_.direction.transpose();
  if (c > 0.0) {
    m.notes.push_back(
        fmt::format("the proximity brake reads {:.3g} m at the operating point: c = {:.4g} N*s/m, linearised as the "
                    "damper c/2 along its direction (it brakes approach only)",
                    d, c));
  }
  return m;
}

VirtualForceType proximity_force_type() {
  VirtualForceType t;
  t.name = "proximity";
  t.summary =
      "a damper on the approach speed toward a sensed object, growing as the distance shrinks (preemptive impact reduction); "
      "the speed is this node's own absolute velocity along the direction (not the tool's, not relative to its reference)";
  t.params = {
      with_default(non_negative(integer_param("channel", "proximity channel index in SensorSignals::proximity")), 0.0),
      required(axis_vector_param("direction", "", "sensing direction u (normalized), from the tool toward the object")),
      required(positive(number_param("range", "m", "distance at which braking starts"))),
      required(non_negative(number_param("damping", "N*s/m", "c_max, the damping at zero distance"))),
      with_default(positive(number_param("exponent", "", "shape p of c(d) = c_max (1 - d/range)^p")), 2.0),
  };
  t.make = [](const BuildContext& ctx) -> std::unique_ptr<VirtualForce> {
    ProximityForce::Params p;
    p.channel = static_cast<int>(ctx.params.integer("channel"));
    if (p.channel >= kMaxProximityChannels) {
      ctx.error("channel", fmt::format("must be below {}, found {}", kMaxProximityChannels, p.channel));
      return nullptr;
    }
    p.direction = ctx.params.vector("direction");
    const double norm = p.direction.norm();
    if (!(norm > 0.0)) {
      ctx.error("direction", "must not be zero");
      return nullptr;
    }
    p.direction /= norm;
    p.range = ctx.params.number("range");
    p.damping = ctx.params.number("damping");
    p.exponent = ctx.params.number("exponent");
    return std::make_unique<ProximityForce>(std::move(p));
  };
  return t;
}

}  // namespace mvdc
