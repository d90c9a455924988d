// `--set PATH=VALUE` (graph and scenario files) and scenario `cases:`: values written into a parsed YAML tree before
// validation. PATH is dotted mapping keys, with [i] for a list element (`events[0].time`).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/config_node.h"

namespace mvdc {

struct Override {
  std::string path;  ///< "controller.nodes.admittance.damping_ratio"
  YAML::Node value;  ///< parsed YAML value
  SourceMark mark;   ///< where it came from (the --set argument, or the case entry in the file)
  /// When set (cases: values written in a file), every node of the value keeps its own position
  /// in this file; otherwise all of them point at `mark`.
  std::shared_ptr<const std::string> value_file;
  /// Prefix of `path` in messages when it was stripped to address a sub-tree ("controller.").
  std::string display_prefix;
  /// The "PATH=VALUE" argument as the user gave it (shard.yaml's `sets:`); empty when built from a value.
  std::string argument;
};

/// The override of `path` with `value`, named `shown_as` in messages: every node of the value is
/// at line 1, column path.size() + 2 of that "file" (where VALUE starts in "PATH=VALUE"). The one
/// place an Override is built from a path and a value. Throws ConfigError (at column 1) when
/// `path` is not a key path.
Override make_override(const std::string& path, YAML::Node value, const std::string& shown_as);

/// make_override with `value` parsed from YAML text (`3`, `[0, 10]`, `exact`). Throws ConfigError
/// for a bad path, bad YAML or a value that contains itself.
Override parse_override(const std::string& path, const std::string& value, const std::string& shown_as);

/// Parses "PATH=VALUE" (VALUE is YAML). The mark's "file" is the argument itself. Throws
/// ConfigError for a missing '=', an empty path or bad YAML. `shown_as` names the argument in
/// messages (default "--set ARGUMENT").
Override parse_set_argument(const std::string& argument, const std::string& shown_as = {});

/// Every "PATH=VALUE" of `arguments` parsed (as --set arguments, in order). Throws ConfigError
/// listing every bad one (each message once).
std::vector<Override> parse_set_arguments(const std::vector<std::string>& arguments);

/// Writes `override` into the tree under `root` (intermediate keys must exist, except the optional
/// sections with defaults named in `creatable_sections` as dotted paths, e.g. "safety", which are
/// created; the last key may be new) and records its marks in `marks`. The value node is shared,
/// not copied: apply each parsed override to one tree only. Reports a path that does not exist to
/// `diagnostics`.
void apply_override(YAML::Node root, const Override& override, MarkOverrides& marks, Diagnostics& diagnostics,
                    const std::vector<std::string>& creatable_sections);

/// `root` with the "PATH=VALUE" arguments `sets` written into it (each parsed, then applied in
/// order to `root`'s tree itself) and their positions recorded; every bad argument or path is
/// reported to `diagnostics`. Used by `mvdc validate` and `mvdc graph` on graph files.
ConfigNode apply_set_arguments(const ConfigNode& root, const std::vector<std::string>& sets,
                               const std::vector<std::string>& creatable_sections, Diagnostics& diagnostics);

}  // namespace mvdc
