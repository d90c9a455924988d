// Finding a node of a scenario tree by its key path, for located reports of the scenario checks.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>

#include "framework/config_node.h"

namespace mvdc::sim {

// The node at `keys` under `root`, if every key exists. (Never assign one ConfigNode to another
// here: a YAML::Node assignment writes into the tree it refers to.)
inline std::optional<ConfigNode> find_path(const ConfigNode& root, const char* const* key, const char* const* end) {
  if (key == end) return root;
  if (!root.is_map()) return std::nullopt;
  const std::optional<ConfigNode> child = root.find(*key);
  if (!child) return std::nullopt;
  return find_path(*child, key + 1, end);
}
inline std::optional<ConfigNode> find_path(const ConfigNode& root, std::initializer_list<const char*> keys) {
  return find_path(root, keys.begin(), keys.end());
}

// A located report: the node at `keys` if it exists, else `fallback`.
struct Where {
  SourceMark mark;
  std::string path;
};
inline Where where(const ConfigNode& root, std::initializer_list<const char*> keys, const std::string& fallback_path) {
  if (auto n = find_path(root, keys)) return {n->mark(), n->path()};
  return {root.mark(), fallback_path};
}

}  // namespace mvdc::sim
