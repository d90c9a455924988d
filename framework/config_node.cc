#include "framework/config_node.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace mvdc {

namespace {

SourceMark to_mark(const YAML::Mark& m, const std::shared_ptr<const std::string>& file) {
  if (m.line < 0 || m.column < 0) return SourceMark{file, 0, 0};
  return SourceMark{file, m.line + 1, m.column + 1};
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

const SourceMark* MarkOverrides::find(const YAML::Node& node) const {
  // the latest first: a second override of a path writes into the first one's node
  for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
    if (it->first.is(node)) return &it->second;
  }
  return nullptr;
}

ConfigNode::ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path, SourceMark fallback,
                       std::shared_ptr<const MarkOverrides> overrides)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), fallback_(std::move(fallback)),
      overrides_(std::move(overrides)) {}

ConfigNode ConfigNode::with_overrides(std::shared_ptr<const MarkOverrides> overrides) const {
  return ConfigNode(node_, file_, path_, fallback_, std::move(overrides));
}

SourceMark ConfigNode::mark() const {
  if (overrides_ && node_.IsDefined()) {
    if (const SourceMark* m = overrides_->find(node_)) return *m;
  }
  if (node_.IsDefined()) {
    SourceMark m = to_mark(node_.Mark(), file_);
    // An empty value ("key:" with nothing after it) has no position of its own.
    if (m.line > 0 && !node_.IsNull()) return m;
    if (m.line > 0 && fallback_.line == 0) return m;
  }
  if (fallback_.line > 0) return fallback_;
  return SourceMark{file_, 0, 0};
}

namespace {
void record_marks(const YAML::Node& original, const YAML::Node& copy, const std::shared_ptr<const std::string>& file,
                  MarkOverrides& marks) {
  if (!original.IsDefined()) return;
  const SourceMark m = to_mark(original.Mark(), file);
  if (m.line > 0 && !original.IsNull()) marks.entries.emplace_back(copy, m);
  if (original.IsSequence() && copy.IsSequence()) {
    for (std::size_t i = 0; i < original.size() && i < copy.size(); ++i)
      record_marks(original[i], copy[i], file, marks);
  } else if (original.IsMap() && copy.IsMap()) {
    auto a = original.begin();
    auto b = copy.begin();
    for (; a != original.end() && b != copy.end(); ++a, ++b) {
      record_marks(a->first, b->first, file, marks);
      record_marks(a->second, b->second, file, marks);
    }
  }
}
}  // namespace

YAML::Node clone_keeping_marks(const ConfigNode& original, MarkOverrides& marks) {
  const YAML::Node copy = YAML::Clone(original.yaml());
  record_marks(original.yaml(), copy, original.file(), marks);
  return copy;
}

ConfigNode ConfigNode::at(std::size_t i) const {
  return ConfigNode(node_[i], file_, fmt::format("{}[{}]", path_, i), mark(), overrides_);
}

std::vector<std::pair<ConfigNode, ConfigNode>> ConfigNode::entries() const {
  std::vector<std::pair<ConfigNode, ConfigNode>> out;
  if (!node_.IsMap()) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    ConfigNode k(it->first, file_, child_path(key), {}, overrides_);
    ConfigNode v(it->second, file_, child_path(key), k.mark(), overrides_);
    out.emplace_back(std::move(k), std::move(v));
  }
  return out;
}

std::optional<ConfigNode> ConfigNode::find(std::string_view key) const {
  if (!node_.IsMap()) return std::nullopt;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      ConfigNode k(it->first, file_, child_path(key), {}, overrides_);
      return ConfigNode(it->second, file_, child_path(key), k.mark(), overrides_);
    }
  }
  return std::nullopt;
}

std::string ConfigNode::child_path(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  return fmt::format("{}.{}", path_, key);
}

std::string ConfigNode::text() const { return node_.IsScalar() ? node_.Scalar() : std::string(); }

std::string ConfigNode::describe() const {
  if (is_null()) return "nothing";
  if (node_.IsMap()) return "a mapping";
  if (node_.IsSequence()) return fmt::format("a list of {}", node_.size());
  return fmt::format("'{}'", node_.Scalar());
}

namespace {

// Depth-first walk with the current path on a stack: a node on its own path is a cycle.
bool walk_tree(const YAML::Node& node, std::vector<YAML::Node>& path, std::size_t& visits, std::size_t limit,
               std::string& problem) {
  if (++visits > limit) {
    problem = fmt::format("the document expands to more than {} values (YAML aliases)", limit);
    return false;
  }
  for (const YAML::Node& p : path) {
    if (p.is(node)) {
      problem = "a YAML alias makes a value contain itself";
      return false;
    }
  }
  if (!node.IsSequence() && !node.IsMap()) return true;
  path.push_back(node);
  bool ok = true;
  if (node.IsSequence()) {
    for (std::size_t i = 0; ok && i < node.size(); ++i) ok = walk_tree(node[i], path, visits, limit, problem);
  } else {
    for (auto it = node.begin(); ok && it != node.end(); ++it) {
      ok = walk_tree(it->first, path, visits, limit, problem) && walk_tree(it->second, path, visits, limit, problem);
    }
  }
  path.pop_back();
  return ok;
}

std::atomic<std::size_t> g_parse_count{0};

ConfigNode parse_text(const std::string& text, const std::string& name) {
  g_parse_count.fetch_add(1, std::memory_order_relaxed);
  auto file = std::make_shared<const std::string>(name);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError({Diagnostic{to_mark(e.mark, file), "", fmt::format("YAML syntax: {}", e.msg)}});
  }
  const std::string problem = check_tree_shape(root);
  if (!problem.empty()) throw ConfigError({Diagnostic{SourceMark{file, 1, 1}, "", problem}});
  return ConfigNode(root, file, "", SourceMark{file, 1, 1});
}

}  // namespace

std::string check_tree_shape(const YAML::Node& root, std::size_t limit) {
  std::vector<YAML::Node> path;
  std::size_t visits = 0;
  std::string problem;
  walk_tree(root, path, visits, limit, problem);
  return problem;
}

std::size_t yaml_parse_count() { return g_parse_count.load(std::memory_order_relaxed); }

ConfigNode load_yaml_file(const std::string& path) {
  // a folder opens as a stream on Linux and reads as nothing: say what it is
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>(path), 0, 0}, "",
                                  "is a directory, not a YAML file"}});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ConfigError(
        {Diagnostic{SourceMark{std::make_shared<const std::string>(path), 0, 0}, "", "cannot open file"}});
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_text(buffer.str(), path);
}

ConfigNode load_yaml_string(const std::string& text, const std::string& name) { return parse_text(text, name); }

MappingReader::MappingReader(const ConfigNode& node, Diagnostics& diagnostics)
    : node_(node), diagnostics_(diagnostics) {
  // an empty value or an empty file reads as an empty mapping: its missing keys are reported
  if (node.is_null()) {
    ok_ = true;
    return;
  }
  if (!node.is_map()) {
    diagnostics_.error(node.mark(), node.path(), fmt::format("expected a mapping, found {}", node.describe()));
    return;
  }
  ok_ = true;
  entries_ = node.entries();
  // duplicate keys: yaml-cpp 0.7 keeps both silently
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (entries_[i].first.text() == entries_[j].first.text()) {
        const SourceMark first = entries_[j].first.mark();
        diagnostics_.error(
            entries_[i].first.mark(), entries_[i].first.path(),
            fmt::format("duplicate key '{}' (first defined at line {})", entries_[i].first.text(), first.line));
        break;
      }
    }
  }
}

std::optional<ConfigNode> MappingReader::take(std::string_view key) {
  allow(key);
  if (!ok_) return std::nullopt;
  return node_.find(key);
}

std::optional<ConfigNode> MappingReader::require(std::string_view key, std::string_view what) {
  auto v = take(key);
  if (!v && ok_) {
    diagnostics_.error(
        node_.mark(), node_.child_path(key),
        what.empty() ? std::string("missing required key") : fmt::format("missing required key ({})", what));
  }
  return v;
}

void MappingReader::declare_keys(std::vector<std::string> names) {
  declared_ = std::move(names);
  bound_ = true;
  for (const std::string& k : known_) allow(k);
}

void MappingReader::allow(std::string_view key) {
  if (bound_ && std::find(declared_.begin(), declared_.end(), key) == declared_.end()) {
    throw std::logic_error(fmt::format("key '{}' of '{}' is read but not declared", key, node_.path()));
  }
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
}

void MappingReader::finish() {
  if (!ok_) return;
  for (const auto& [k, v] : entries_) {
    const std::string key = k.text();
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    const std::string near = closest_name(key, known_);
    std::vector<std::string> sorted = known_;
    std::sort(sorted.begin(), sorted.end());
    std::string message = near.empty() ? fmt::format("unknown key '{}'", key)
                                       : fmt::format("unknown key '{}' (did you mean '{}'?)", key, near);
    message += fmt::format("; valid keys: {}", join_names(sorted));
    diagnostics_.error(k.mark(), k.path(), message);
  }
}

std::optional<double> read_number(const ConfigNode& node, Diagnostics& diagnostics) {
  double value = 0.0;
  if (node.is_scalar()) {
    const std::string& s = node.yaml().Scalar();
    // yaml-cpp would accept "true" as nothing numeric; reject booleans and text explicitly
    if (YAML::convert<double>::decode(node.yaml(), value) && s != "true" && s != "false") {
      if (!std::isfinite(value)) {
        diagnostics.error(node.mark(), node.path(), fmt::format("expected a finite number, found '{}'", s));
        return std::nullopt;
      }
      return value;
    }
  }
  diagnostics.error(node.mark(), node.path(), fmt::format("expected a number, found {}", node.describe()));
  return std::nullopt;
}

std::optional<double> read_positive(const ConfigNode& node, Diagnostics& diagnostics) {
  auto v = read_number(node, diagnostics);
  if (v && !(*v > 0.0)) {
    diagnostics.error(node.mark(), node.path(), fmt::format("must be positive, found {:g}", *v));
    return std::nullopt;
  }
  return v;
}

std::optional<double> read_non_negative(const ConfigNode& node, Diagnostics& diagnostics) {
  auto v = read_number(node, diagnostics);
  if (v && !(*v >= 0.0)) {
    diagnostics.error(node.mark(), node.path(), fmt::format("must be non-negative, found {:g}", *v));
    return std::nullopt;
  }
  return v;
}

std::optional<long> read_integer(const ConfigNode& node, Diagnostics& diagnostics) {
  long value = 0;
  if (node.is_scalar() && YAML::convert<long>::decode(node.yaml(), value)) return value;
  diagnostics.error(node.mark(), node.path(), fmt::format("expected an integer, found {}", node.describe()));
  return std::nullopt;
}

std::optional<bool> read_bool(const ConfigNode& node, Diagnostics& diagnostics) {
  bool value = false;
  if (node.is_scalar() && YAML::convert<bool>::decode(node.yaml(), value)) return value;
  diagnostics.error(node.mark(), node.path(), fmt::format("expected true or false, found {}", node.describe()));
  return std::nullopt;
}

std::optional<std::string> read_string(const ConfigNode& node, Diagnostics& diagnostics) {
  if (node.is_scalar() && !node.is_null()) return node.yaml().Scalar();
  diagnostics.error(node.mark(), node.path(), fmt::format("expected a name, found {}", node.describe()));
  return std::nullopt;
}

std::optional<std::vector<std::string>> read_string_list(const ConfigNode& node, Diagnostics& diagnostics) {
  if (!node.is_sequence()) {
    diagnostics.error(node.mark(), node.path(), fmt::format("expected a list of names, found {}", node.describe()));
    return std::nullopt;
  }
  std::vector<std::string> out;
  bool ok = true;
  for (std::size_t i = 0; i < node.size(); ++i) {
    auto s = read_string(node.at(i), diagnostics);
    if (s) out.push_back(*s);
    else ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

std::string closest_name(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string near = closest_name(word, candidates);
  return near.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", near);
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out += ", ";
    out += names[i];
  }
  return out;
}

}  // namespace mvdc
