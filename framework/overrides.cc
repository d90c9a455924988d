#include "framework/overrides.h"

#include <algorithm>
#include <iterator>

#include <fmt/format.h>

namespace mvdc {

namespace {

struct Segment {
  std::string key;
  std::vector<std::size_t> indices;  // key[1][2]
};

bool split_path(const std::string& path, std::vector<Segment>& out) {
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    Segment seg;
    const std::size_t bracket = part.find('[');
    seg.key = part.substr(0, bracket);
    if (seg.key.empty()) return false;
    std::size_t at = bracket;
    while (at != std::string::npos && at < part.size()) {
      const std::size_t close = part.find(']', at);
      if (part[at] != '[' || close == std::string::npos || close == at + 1) return false;
      const std::string digits = part.substr(at + 1, close - at - 1);
      // at most 9 digits: any real list is shorter, and std::stoul cannot overflow
      if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
      seg.indices.push_back(std::stoul(digits));
      at = close + 1 < part.size() ? close + 1 : std::string::npos;
    }
    out.push_back(std::move(seg));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return !out.empty();
}

// The positions of `value` and of everything inside it, each node once (YAML aliases can share a
// node many times over, or make a list that contains itself), appended to `out`. A node of a
// file's value keeps the position `known` records for it (a copy of the file's tree has none of
// its own, see clone_keeping_marks), else its own. Computed before the value is
// written into the tree: afterwards the slot it fills is the same node for yaml-cpp.
void record(const YAML::Node& value, const Override& o, const MarkOverrides& known, MarkOverrides& out,
            std::vector<YAML::Node>& seen) {
  for (const YAML::Node& n : seen) {
    if (n.is(value)) return;
  }
  seen.push_back(value);
  SourceMark m = o.mark;
  if (o.value_file) {
    if (const SourceMark* k = known.find(value)) m = *k;
    else if (value.Mark().line >= 0) m = SourceMark{o.value_file, value.Mark().line + 1, value.Mark().column + 1};
  }
  out.entries.emplace_back(value, m);
  if (value.IsSequence()) {
    for (std::size_t i = 0; i < value.size(); ++i) record(value[i], o, known, out, seen);
  } else if (value.IsMap()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      record(it->first, o, known, out, seen);
      record(it->second, o, known, out, seen);
    }
  }
}

MarkOverrides positions_of(const YAML::Node& value, const Override& o, const MarkOverrides& known) {
  MarkOverrides out;
  std::vector<YAML::Node> seen;
  record(value, o, known, out, seen);
  return out;
}

void append(MarkOverrides& marks, MarkOverrides&& more) {
  for (auto& e : more.entries) marks.entries.push_back(std::move(e));
}

}  // namespace

Override make_override(const std::string& path, YAML::Node value, const std::string& shown_as) {
  const auto file = std::make_shared<const std::string>(shown_as);
  std::vector<Segment> segments;
  if (!split_path(path, segments)) {
    throw ConfigError(
        {Diagnostic{SourceMark{file, 1, 1}, path, "not a key path (dotted keys, [i] for list elements)"}});
  }
  Override o;
  o.path = path;
  o.value = std::move(value);
  o.mark = SourceMark{file, 1, static_cast<int>(path.size()) + 2};
  return o;
}

Override parse_override(const std::string& path, const std::string& value, const std::string& shown_as) {
  // a bad path is reported before bad YAML in the value
  YAML::Node node;
  std::string yaml_error;
  try {
    node = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    yaml_error = e.msg;
  }
  Override o = make_override(path, node, shown_as);
  if (!yaml_error.empty())
    throw ConfigError({Diagnostic{o.mark, o.path, fmt::format("YAML syntax in the value: {}", yaml_error)}});
  if (const std::string problem = check_tree_shape(o.value, 100000); !problem.empty()) {
    throw ConfigError({Diagnostic{o.mark, o.path, problem}});
  }
  return o;
}

Override parse_set_argument(const std::string& argument, const std::string& shown_as) {
  const std::string shown = shown_as.empty() ? "--set " + argument : shown_as;
  const std::size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>(shown), 1, 1}, "",
                                  "expected PATH=VALUE, e.g. sensors.force.dead_time=0.02"}});
  }
  Override o = parse_override(argument.substr(0, eq), argument.substr(eq + 1), shown);
  o.argument = argument;
  return o;
}

std::vector<Override> parse_set_arguments(const std::vector<std::string>& arguments) {
  std::vector<Override> out;
  std::vector<Diagnostic> errors;
  for (const std::string& a : arguments) {
    try {
      out.push_back(parse_set_argument(a));
    } catch (const ConfigError& e) {
      // each message once, as a load reports its errors
      for (const Diagnostic& diag : e.diagnostics()) {
        const std::string text = diag.to_string();
        if (std::none_of(errors.begin(), errors.end(), [&](const Diagnostic& x) { return x.to_string() == text; }))
          errors.push_back(diag);
      }
    }
  }
  if (!errors.empty()) throw ConfigError(std::move(errors));
  return out;
}

void apply_override(YAML::Node root, const Override& override, MarkOverrides& marks, Diagnostics& diagnostics,
                    const std::vector<std::string>& creatable_sections) {
  const std::string shown = override.display_prefix + override.path;
  std::vector<Segment> segments;
  if (!split_path(override.path, segments)) {
    diagnostics.error(override.mark, shown, "not a key path (dotted keys, [i] for list elements)");
    return;
  }
  YAML::Node node = root;
  std::string walked;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Segment& seg = segments[s];
    const bool last_key = s + 1 == segments.size() && seg.indices.empty();
    walked += (walked.empty() ? override.display_prefix : ".") + seg.key;
    if (!node.IsMap()) {
      diagnostics.error(override.mark, shown,
                        fmt::format("'{}' is not a mapping", walked.substr(0, walked.rfind('.'))));
      return;
    }
    const YAML::Node& const_node = node;
    const bool exists = static_cast<bool>(const_node[seg.key]);
    if (!exists && !last_key) {
      // an optional section with defaults may be absent from the file: create it
      const bool optional_section =
          seg.indices.empty() &&
          std::find(creatable_sections.begin(), creatable_sections.end(), walked) != creatable_sections.end();
      if (!optional_section) {
        std::vector<std::string> keys;
        for (auto it = const_node.begin(); it != const_node.end(); ++it)
          if (it->first.IsScalar()) keys.push_back(it->first.Scalar());
        diagnostics.error(override.mark, shown,
                          fmt::format("no key '{}' to set{}", walked, did_you_mean(seg.key, keys)));
        return;
      }
      node[seg.key] = YAML::Node(YAML::NodeType::Map);
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it->first.IsScalar() && it->first.Scalar() == seg.key) {
          marks.entries.emplace_back(it->first, override.mark);
          marks.entries.emplace_back(it->second, override.mark);
        }
      }
    }
    if (last_key) {
      MarkOverrides positions = positions_of(override.value, override, marks);
      node[seg.key] = override.value;
      // record both the value and its key (a new key has no position of its own)
      append(marks, std::move(positions));
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it->first.IsScalar() && it->first.Scalar() == seg.key) marks.entries.emplace_back(it->first, override.mark);
      }
      return;
    }
    YAML::Node child = node[seg.key];
    node.reset(child);
    for (std::size_t k = 0; k < seg.indices.size(); ++k) {
      const std::size_t i = seg.indices[k];
      walked += fmt::format("[{}]", i);
      if (!node.IsSequence() || i >= node.size()) {
        diagnostics.error(override.mark, shown, fmt::format("no list element '{}' to set", walked));
        return;
      }
      if (s + 1 == segments.size() && k + 1 == seg.indices.size()) {
        MarkOverrides positions = positions_of(override.value, override, marks);
        node[i] = override.value;
        append(marks, std::move(positions));
        return;
      }
      YAML::Node element = node[i];
      node.reset(element);
    }
  }
}

ConfigNode apply_set_arguments(const ConfigNode& root, const std::vector<std::string>& sets,
                               const std::vector<std::string>& creatable_sections, Diagnostics& diagnostics) {
  auto marks = std::make_shared<MarkOverrides>();
  for (const std::string& s : sets) {
    try {
      apply_override(root.yaml(), parse_set_argument(s), *marks, diagnostics, creatable_sections);
    } catch (const ConfigError& e) {
      for (const auto& diag : e.diagnostics()) diagnostics.error(diag.mark, diag.path, diag.message);
    }
  }
  return root.with_overrides(marks);
}

}  // namespace mvdc
