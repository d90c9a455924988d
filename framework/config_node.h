// A YAML value with its file, its key path and its source position; strict readers on top.
//
// yaml-cpp 0.7 facts that shape this file (docs/architecture.md): operator[] on a non-const node
// inserts missing keys, so only const access is used; duplicate keys are accepted silently, so
// MappingReader detects them; marks are 0-based and carry no file name, so a ConfigNode carries it.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "framework/diagnostics.h"

namespace mvdc {

/// Positions of values that did not come from the file they sit in (command-line `--set`
/// overrides, scenario `cases:`): looked up by node identity before the node's own mark.
struct MarkOverrides {
  std::vector<std::pair<YAML::Node, SourceMark>> entries;
  const SourceMark* find(const YAML::Node& node) const;
};

class ConfigNode {
 public:
  ConfigNode() = default;
  ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path, SourceMark fallback = {},
             std::shared_ptr<const MarkOverrides> overrides = nullptr);
  /// The same value, with marks of overridden values taken from `overrides`.
  ConfigNode with_overrides(std::shared_ptr<const MarkOverrides> overrides) const;

  const YAML::Node& yaml() const { return node_; }
  const std::string& path() const { return path_; }
  const std::shared_ptr<const std::string>& file() const { return file_; }
  /// Position of this value (or of its key, when the value has none, e.g. an empty value).
  SourceMark mark() const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return !node_.IsDefined() || node_.IsNull(); }
  std::size_t size() const { return node_.size(); }

  /// Element i of a sequence; path "path[i]".
  ConfigNode at(std::size_t i) const;
  /// Entries of a mapping in file order, duplicates included: (key node, value node).
  std::vector<std::pair<ConfigNode, ConfigNode>> entries() const;
  /// The first value under `key` in a mapping, if present.
  std::optional<ConfigNode> find(std::string_view key) const;
  /// Path of a child key: "nodes" + "mass" = "nodes.mass".
  std::string child_path(std::string_view key) const;
  /// The scalar text ("" for non-scalars).
  std::string text() const;
  /// A short description of what this value is, for "expected X, found Y" messages.
  std::string describe() const;

 private:
  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
  SourceMark fallback_;
  std::shared_ptr<const MarkOverrides> overrides_;
};

/// A deep copy of `original`'s tree (to write overrides into without touching the original) that
/// keeps every value's position: YAML::Clone drops them, so they are recorded in `marks`; use the
/// copy through `with_overrides` with those marks.
YAML::Node clone_keeping_marks(const ConfigNode& original, MarkOverrides& marks);

/// Checks that a parsed tree is a finite tree: YAML aliases may make a value contain itself, or
/// share nodes so often that walking it would take exponential time. Returns "" when fine, else
/// what is wrong. At most `limit` node visits.
std::string check_tree_shape(const YAML::Node& root, std::size_t limit = 1000000);

/// How many YAML texts load_yaml_file and load_yaml_string have parsed in this process (tests
/// count the parses of one scenario load with it).
std::size_t yaml_parse_count();

/// Parses a YAML file. A missing file, a syntax error or a value that contains itself (aliases)
/// throws ConfigError with its position.
ConfigNode load_yaml_file(const std::string& path);
/// Parses YAML text; `name` stands for the file name in messages.
ConfigNode load_yaml_string(const std::string& text, const std::string& name);

/// Reads a mapping strictly: reports duplicate keys at once, missing required keys as asked,
/// and every key not taken as unknown (with the closest valid key as a suggestion).
class MappingReader {
 public:
  /// Reports "expected a mapping" when `node` is not one (and then reads nothing).
  MappingReader(const ConfigNode& node, Diagnostics& diagnostics);

  bool ok() const { return ok_; }
  const ConfigNode& node() const { return node_; }
  /// The value of `key` if present; marks the key as known.
  std::optional<ConfigNode> take(std::string_view key);
  /// The value of `key`; reports "missing required key" when absent.
  std::optional<ConfigNode> require(std::string_view key, std::string_view what = {});
  /// Marks `key` as known without reading it.
  void allow(std::string_view key);
  /// Reports every key that was neither taken nor allowed.
  void finish();
  /// Binds the reader to a declaration (framework/param_decl.h, KeySection): from now on taking
  /// or allowing a key that is not in `names` is a programming error (std::logic_error), so every
  /// key a parser accepts is one the YAML reference lists.
  void declare_keys(std::vector<std::string> names);

 private:
  ConfigNode node_;
  Diagnostics& diagnostics_;
  bool ok_ = false;
  std::vector<std::pair<ConfigNode, ConfigNode>> entries_;
  std::vector<std::string> known_;
  std::vector<std::string> declared_;
  bool bound_ = false;
};

/// Typed scalar readers; each reports a diagnostic and returns nullopt on a wrong type.
std::optional<double> read_number(const ConfigNode& node, Diagnostics& diagnostics);
std::optional<long> read_integer(const ConfigNode& node, Diagnostics& diagnostics);
std::optional<bool> read_bool(const ConfigNode& node, Diagnostics& diagnostics);
std::optional<std::string> read_string(const ConfigNode& node, Diagnostics& diagnostics);
/// A number > 0 (reports "must be positive, found X").
std::optional<double> read_positive(const ConfigNode& node, Diagnostics& diagnostics);
/// A number >= 0 (reports "must be non-negative, found X").
std::optional<double> read_non_negative(const ConfigNode& node, Diagnostics& diagnostics);
std::optional<std::vector<std::string>> read_string_list(const ConfigNode& node, Diagnostics& diagnostics);

/// The closest name to `word` among `candidates` (edit distance <= 2), or "".
std::string closest_name(std::string_view word, const std::vector<std::string>& candidates);
/// " (did you mean 'NAME'?)" for the closest candidate, or "" when none is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);
/// "a, b, c"
std::string join_names(const std::vector<std::string>& names);

}  // namespace mvdc
