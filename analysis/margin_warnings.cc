#include "analysis/margin_warnings.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "analysis/analyze.h"
#include "analysis/sensor_chain.h"
#include "framework/config_node.h"
#include "framework/overrides.h"

namespace mvdc::analysis {

namespace {

// The loop's dead time and sampled margin only: not the spectral radius at the configured dead time,
// whose augmented matrix grows with it (a dead time meant in ms but written in s is its own warning).
struct Margin {
  LinearizedCase lin;
  DelayMargin sampled;
};

std::optional<Margin> try_analyze(const sim::ScenarioCase& c) {
  try {
    Margin m{linearize(c), {}};
    m.sampled = discrete_delay_margin(m.lin.loop.Phi, m.lin.loop.Gamma, m.lin.loop.Cd, m.lin.control_period);
    return m;
  } catch (const ConfigError&) {
    return std::nullopt;  // a refusal is analyze's to report, not validate's
  }
}

// The margin of a report, nullopt when it has none to compare with (delay-independent).
std::optional<double> margin_of(const Margin& r) {
  if (r.sampled.kind == DelayMargin::Kind::kDelayIndependent) return std::nullopt;
  return r.sampled.kind == DelayMargin::Kind::kUnstableWithoutDelay ? 0.0 : r.sampled.margin;
}

// Where the case's dead time is given: the case's own override, else sensors.SENSOR.dead_time
// (SENSOR: force, or wrist when the controller reads it), else the file.
SourceMark dead_time_mark(const ConfigNode& root, const std::string& case_name, const std::string& sensor) {
  if (auto cases = root.find("cases")) {
    if (auto mine = cases->find(case_name); mine && mine->is_map()) {
      if (auto v = mine->find("sensors." + sensor + ".dead_time")) return v->mark();
      if (auto s = mine->find("sensors"); s && s->is_map())
        if (auto f = s->find(sensor); f && f->is_map())
          if (auto v = f->find("dead_time")) return v->mark();
    }
  }
  if (auto s = root.find("sensors"); s && s->is_map())
    if (auto f = s->find(sensor); f && f->is_map())
      if (auto v = f->find("dead_time")) return v->mark();
  return root.mark();
}

std::string ms(double seconds) { return fmt::format("{:.2f} ms", seconds * 1e3); }

// How a dead time T stands against a margin m, or "" when it is comfortably inside.
std::string against(double T, double m) {
  if (m <= 0.0) return "the loop is predicted unstable without any delay (margin 0)";
  if (T >= m) return fmt::format("the loop dead time {} is beyond the predicted delay margin {}", ms(T), ms(m));
  if (T > kMarginHeadroom * m)
    return fmt::format("the loop dead time {} is within {:.0f} % of the predicted delay margin {}", ms(T),
                       100.0 * (1.0 - kMarginHeadroom), ms(m));
  return "";
}

// A `set:` input "NODE.KEY" as the override of the node's parameter KEY, when it is one.
std::optional<Override> parameter_override(const Graph& graph, const sim::InputSetting& s) {
  const auto dot = s.name.find('.');
  if (dot == std::string::npos || s.name.find('.', dot + 1) != std::string::npos) return std::nullopt;
  const std::string node = s.name.substr(0, dot), key = s.name.substr(dot + 1);
  const auto it =
      std::find_if(graph.nodes().begin(), graph.nodes().end(), [&](const GraphNode& g) { return g.name == node; });
  if (it == graph.nodes().end() || !it->params.has(key)) return std::nullopt;
  // each number as the 17 digits that give it back exactly
  YAML::Node list(YAML::NodeType::Sequence);
  for (const double v : s.values) list.push_back(YAML::Node(fmt::format("{:.17g}", v)));
  try {
    return make_override(fmt::format("controller.nodes.{}.{}", node, key), list, "the retune of " + s.name);
  } catch (const ConfigError&) {
    return std::nullopt;  // a name that makes no key path: not a parameter's override
  }
}

}  // namespace

std::vector<Diagnostic> margin_warnings(const sim::ScenarioCase& c, const std::vector<Override>& sets) {
  std::vector<Diagnostic> out;
  if (!c.graph) return out;
  const auto report = try_analyze(c);
  if (!report) return out;
  const ConfigNode root = load_yaml_file(c.source);
  const double T = report->lin.dead_time;
  if (T >= c.duration) return out;  // never reads a force: the load's own warning says so
  if (const auto m = margin_of(*report)) {
    const std::string text = against(T, *m);
    if (!text.empty()) {
      out.push_back(Diagnostic{dead_time_mark(root, c.name, loop_sensor(c)), loop_dead_time_key(c),
                               fmt::format("case {}: {} (mvdc analyze): the force loop is expected to {}", c.name, text,
                                           T >= *m ? "oscillate" : "ring, with no room for the model's error"),
                               true});
    }
  }
  // each scheduled retune, with every earlier one applied
  std::vector<Override> applied = sets;
  double before = margin_of(*report).value_or(INFINITY);
  const auto events = root.find("events");
  for (std::size_t k = 0; k < c.events.size(); ++k) {
    const sim::EventSpec& e = c.events[k];
    if (e.action != sim::EventSpec::Action::kSet) continue;
    bool any = false;
    for (const sim::InputSetting& s : e.inputs) {
      if (auto o = parameter_override(*c.graph, s)) {
        applied.push_back(*o);
        any = true;
      }
    }
    if (!any) continue;
    std::optional<Margin> after;
    try {
      const auto loaded = sim::load_scenario(c.source, sim::ScenarioOptions{applied, {c.name}});
      after = try_analyze(loaded.front());
    } catch (const ConfigError&) {
      continue;  // a value the file's parameter does not take: the run reports what it does
    }
    if (!after) continue;
    const auto m = margin_of(*after);
    const double now = m.value_or(INFINITY);
    const std::string text = m ? against(after->lin.dead_time, *m) : "";
    if (!text.empty() && now < before) {
      // the event's entry in the file (events are listed in time order)
      SourceMark mark = root.mark();
      std::string path = "events";
      if (events && events->is_sequence()) {
        for (std::size_t i = 0; i < events->size(); ++i) {
          const ConfigNode ev = events->at(i);
          const auto t = ev.is_map() ? ev.find("time") : std::nullopt;
          if (t && ev.find("set") && std::abs(std::strtod(t->text().c_str(), nullptr) - e.time) < 1e-12) {
            mark = ev.find("set")->mark();
            path = ev.find("set")->path();
            break;
          }
        }
      }
      out.push_back(Diagnostic{
          mark, path,
          fmt::format("case {}: this retune at t = {:g} s takes the predicted delay margin from {} to {}: {} (mvdc "
                      "analyze with its values as --set)",
                      c.name, e.time, std::isfinite(before) ? ms(before) : std::string("none (delay-independent)"),
                      ms(now), text),
          true});
    }
    before = now;
  }
  return out;
}

void append_margin_warnings(const std::vector<sim::ScenarioCase>& cases, const std::vector<Override>& sets,
                            std::vector<Diagnostic>& warnings) {
  for (const sim::ScenarioCase& c : cases) {
    for (Diagnostic& d : margin_warnings(c, sets)) {
      const bool seen = std::any_of(warnings.begin(), warnings.end(),
                                    [&](const Diagnostic& w) { return w.to_string() == d.to_string(); });
      if (!seen) warnings.push_back(std::move(d));
    }
  }
}

}  // namespace mvdc::analysis
