// A scenario's `sensors:`: the force sensor, proximity sensors and the wrist force/torque sensor.
#include <string>

#include <fmt/format.h>

#include "scenario/robots/robot_type.h"
#include "scenario/scenario_keys.h"
#include "scenario/scenario_sections.h"

namespace mvdc::sim::scenario_sections {

namespace {

// `sensors.wrist`; adds the tool to the arm's model (robot read before).
void read_wrist_sensor(const ConfigNode& node, ScenarioCase& c, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  const KeySection& keys = scenario_keys::wrist_sensor();
  r.declare_keys(keys.names());
  WristSensorParams p;
  if (auto n = r.take("frame")) {
    if (auto rotation = read_rotation(*n, scenario_keys::wrist_sensor_frame(), d)) p.rotation = rotation->matrix;
  }
  const ParamValues v = read_params(keys.keys, r, 0, d);
  auto vec3 = [&](const char* key) {
    const AxisVector& x = v.vector(key);
    return Eigen::Vector3d(x[0], x[1], x[2]);
  };
  auto wrench = [&](const char* key) {
    const AxisVector& x = v.vector(key);
    Wrench w;
    for (int i = 0; i < 6; ++i) w[i] = x[i];
    return w;
  };
  if (v.has("position")) p.position = vec3("position");
  if (v.has("tool_mass")) p.tool_mass = v.number("tool_mass");
  if (v.has("tool_center_of_mass")) p.tool_center_of_mass = vec3("tool_center_of_mass");
  if (v.has("bias")) p.bias = wrench("bias");
  if (v.has("drift")) p.drift = wrench("drift");
  if (v.has("noise_std")) p.noise_std = v.number("noise_std");
  if (v.has("moment_noise_std")) p.moment_noise_std = v.number("moment_noise_std");
  if (v.has("seed")) p.seed = static_cast<std::uint64_t>(v.integer("seed"));
  if (v.has("dead_time")) p.dead_time = v.number("dead_time");
  if (v.has("time_constant")) p.time_constant = v.number("time_constant");
  r.finish();
  if (const RobotType* type = find_robot_type(c.robot.type); !type || !type->orientation) {
    d.error(node.mark(), node.path(),
            fmt::format("a wrist force/torque sensor needs a robot with an orientation (type: urdf); the robot is {}",
                        c.robot.type));
    return;
  }
  if (!c.robot.urdf.chain) return;  // the robot's error is reported
  // the tool on the tool link: its CoM in the tool-link frame
  const Eigen::Vector3d com = p.position + p.rotation * p.tool_center_of_mass;
  c.robot.urdf.chain = c.robot.urdf.chain->with_payload(p.tool_mass, com);
  c.wrist = p;
}

}  // namespace

void read_sensors(const ConfigNode& node, ScenarioCase& c, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  r.declare_keys(scenario_keys::sensors().names());
  if (auto force = r.take("force")) {
    MappingReader f(*force, d);
    if (f.ok()) {
      const KeySection& keys = scenario_keys::force_sensor();
      f.declare_keys(keys.names());
      const ParamValues v = read_params(keys.keys, f, 0, d);
      ForceSensorParams& p = c.force_sensor;
      if (v.has("dead_time")) p.dead_time = v.number("dead_time");
      if (v.has("cutoff_frequency")) p.cutoff_hz = v.number("cutoff_frequency");
      if (v.has("time_constant")) p.time_constant = v.number("time_constant");
      if (v.has("noise_std")) p.noise_std = v.number("noise_std");
      if (v.has("seed")) p.seed = static_cast<std::uint64_t>(v.integer("seed"));
      if (v.has("sample")) {
        p.sample =
            v.choice("sample") == "control_instant" ? ForceSampling::kControlInstant : ForceSampling::kPreviousStep;
      }
      if (p.cutoff_hz > 0.0 && p.time_constant > 0.0) {
        d.error(force->mark(), force->child_path("time_constant"),
                "give either cutoff_frequency or time_constant, not both");
      }
      f.finish();
    }
  }
  if (auto list = r.take("proximity")) {
    if (!list->is_sequence()) {
      d.error(list->mark(), list->path(),
              fmt::format("expected a list of proximity sensors, found {}", list->describe()));
    } else {
      for (std::size_t i = 0; i < list->size(); ++i) {
        MappingReader p(list->at(i), d);
        if (!p.ok()) continue;
        p.declare_keys(scenario_keys::proximity_sensor().names());
        ProximitySpec spec;
        if (auto n = p.require("direction", "a world-frame direction from the tool")) {
          if (auto v = read_fixed<3>(*n, d)) {
            if (v->norm() > 0.0) spec.direction = v->normalized();
            else d.error(n->mark(), n->path(), "must not be zero");
          }
        }
        if (auto n = p.require("range", "m")) {
          if (auto v = read_positive(*n, d)) spec.range = *v;
        }
        p.finish();
        c.proximity.push_back(spec);
      }
      if (c.proximity.size() > static_cast<std::size_t>(kMaxProximityChannels)) {
        d.error(list->mark(), list->path(), fmt::format("at most {} proximity sensors", kMaxProximityChannels));
      }
    }
  }
  if (auto wrist = r.take("wrist")) read_wrist_sensor(*wrist, c, d);
  r.finish();
}

}  // namespace mvdc::sim::scenario_sections
