#include "framework/wrench_conditioner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "framework/graph_keys.h"
#include "framework/param_decl.h"
#include "framework/task_frame.h"

namespace mvdc {

namespace {

Eigen::Vector3d vector3(const AxisVector& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// Reads one of the sub-mappings (tare, tool, low_pass, deadband) against its declaration; nothing
// when it has an error.
std::optional<ParamValues> read_section(const ConfigNode& node, const KeySection& keys, Diagnostics& diagnostics) {
  MappingReader reader(node, diagnostics);
  if (!reader.ok()) return std::nullopt;
  reader.declare_keys(keys.names());
  const std::size_t errors_at_start = diagnostics.size();
  ParamValues values = read_params(keys.keys, reader, 0, diagnostics);
  reader.finish();
  if (diagnostics.size() != errors_at_start) return std::nullopt;
  return values;
}

// |v| <= band reads 0; beyond it, v moves toward 0 by the band.
double deadband(double v, double band) {
  if (std::abs(v) <= band) return 0.0;
  return v > 0.0 ? v - band : v + band;
}

}  // namespace

SensorConditioning read_sensor_conditioning(const ConfigNode& node, const std::vector<std::string>& axis_names,
                                            double period, Diagnostics& diagnostics) {
  SensorConditioning spec;
  spec.mark = node.mark();
  MappingReader reader(node, diagnostics);
  if (!reader.ok()) return spec;
  const KeySection& keys = sensor_keys();
  reader.declare_keys(keys.names());
  const std::size_t errors_at_start = diagnostics.size();
  const ParamValues values = read_params(keys.keys, reader, 0, diagnostics);
  if (values.has("sign")) {
    spec.sign_name = values.choice("sign");
    spec.sign = spec.sign_name == "tool_on_environment" ? -1.0 : 1.0;
  }
  if (values.has("bias")) {
    const AxisVector& b = values.vector("bias");
    for (int i = 0; i < 6; ++i) spec.bias[i] = b[i];
  }
  // given and read (a value with an error has none; not given, the default is a text)
  if (values.given("gravity") && values.has("gravity")) spec.gravity = vector3(values.vector("gravity"));
  if (values.has("tool_point")) spec.tool_point = vector3(values.vector("tool_point"));
  if (auto frame = reader.take("frame")) {
    if (const std::optional<Rotation> r = read_rotation(*frame, sensor_frame_keys(), diagnostics)) {
      spec.frame_given = true;
      spec.frame = r->matrix;
      spec.frame_description = r->description;
    }
  }
  if (auto tare = reader.take("tare")) {
    if (const auto v = read_section(*tare, sensor_tare_keys(), diagnostics)) spec.tare_samples = v->integer("samples");
  }
  if (auto tool = reader.take("tool")) {
    if (const auto v = read_section(*tool, sensor_tool_keys(), diagnostics)) {
      spec.has_tool = true;
      spec.tool_mass = v->number("mass");
      spec.tool_center_of_mass = vector3(v->vector("center_of_mass"));
    }
  }
  if (auto low_pass = reader.take("low_pass")) {
    if (const auto v = read_section(*low_pass, sensor_low_pass_keys(), diagnostics)) {
      const double fc = v->number("cutoff_frequency");
      const double nyquist = 1.0 / (2.0 * period);
      if (fc >= nyquist) {
        diagnostics.error(
            v->mark("cutoff_frequency"), v->path("cutoff_frequency"),
            fmt::format("must be below the Nyquist frequency {:g} Hz (1 / (2 control_period)), found {:g}", nyquist,
                        fc));
      } else {
        spec.has_low_pass = true;
        spec.cutoff_frequency = fc;
        const double tau = 1.0 / (2.0 * std::numbers::pi * fc);  // s
        spec.alpha = -std::expm1(-period / tau);
      }
    }
  }
  if (auto band = reader.take("deadband")) {
    if (const auto v = read_section(*band, sensor_deadband_keys(), diagnostics)) {
      spec.has_deadband = true;
      spec.deadband_force = v->number("force");
      spec.deadband_moment = v->number("moment");
    }
  }
  reader.finish();
  // the graph's axes as components of the world wrench
  const std::vector<std::string>& known = task_frame_axis_names();  // x, y, z, rx, ry, rz
  for (const std::string& name : axis_names) {
    const auto it = std::find(known.begin(), known.end(), name);
    if (it == known.end()) {
      diagnostics.error(node.mark(), node.path(),
                        fmt::format("a wrist sensor gives the axes x, y, z (force) and rx, ry, rz (moment); the "
                                    "graph's axis '{}' is none of them",
                                    name));
      break;
    }
    spec.axis_component.push_back(static_cast<int>(it - known.begin()));
  }
  spec.enabled = diagnostics.size() == errors_at_start;
  return spec;
}

void WrenchConditioner::reset() {
  bias_ = spec_->bias;
  filtered_.setZero();
  tare_remaining_ = 0;
  start_tare();
}

void WrenchConditioner::start_tare() {
  if (!spec_ || spec_->tare_samples <= 0) return;
  tare_sum_.setZero();
  tare_remaining_ = spec_->tare_samples;
}

Wrench WrenchConditioner::unbiased(const Wrench& reading, const Eigen::Matrix3d& r_ws) const {
  Wrench w = spec_->sign * reading;
  if (spec_->has_tool) {
    const Eigen::Vector3d weight = spec_->tool_mass * (r_ws.transpose() * spec_->gravity);  // N, sensor frame
    w.head<3>() -= weight;
    w.tail<3>() -= spec_->tool_center_of_mass.cross(weight);  // about the sensor origin
  }
  return w;
}

WrenchConditioner::Result WrenchConditioner::condition(const Wrench& reading, const Eigen::Quaterniond& tool,
                                                       long periods, AxisVector& force) {
  const SensorConditioning& spec = *spec_;
  const Eigen::Index axes = static_cast<Eigen::Index>(spec.axis_component.size());
  if (!reading.allFinite()) {
    force.setConstant(axes, std::numeric_limits<double>::quiet_NaN());
    return Result::kBadInput;
  }
  const Eigen::Matrix3d r_ws = tool.normalized().toRotationMatrix() * spec.frame;
  const Wrench w = unbiased(reading, r_ws);
  if (tare_remaining_ > 0) {
    tare_sum_ += w;
    if (--tare_remaining_ == 0) {
      bias_ = tare_sum_ / static_cast<double>(spec.tare_samples);
      filtered_.setZero();
    }
    force.setZero(axes);
    return Result::kTaring;
  }
  Wrench c = w - bias_;
  c.tail<3>() -= spec.tool_point.cross(c.head<3>());  // moments about tool_point
  if (spec.has_low_pass) {
    for (long k = 0; k < periods; ++k) filtered_ += spec.alpha * (c - filtered_);
    c = filtered_;
  }
  if (spec.has_deadband) {
    for (int i = 0; i < 3; ++i) {
      c[i] = deadband(c[i], spec.deadband_force);
      c[i + 3] = deadband(c[i + 3], spec.deadband_moment);
    }
  }
  Wrench world;
  world.head<3>().noalias() = r_ws * c.head<3>();
  world.tail<3>().noalias() = r_ws * c.tail<3>();
  force.resize(axes);
  for (Eigen::Index a = 0; a < axes; ++a) force[a] = world[spec.axis_component[static_cast<std::size_t>(a)]];
  return Result::kForce;
}

}  // namespace mvdc
