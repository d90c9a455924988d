#include "framework/plugin_policy.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

namespace mvdc {

namespace {

namespace fs = std::filesystem;

// A colon-separated list of directories from the environment; empty entries are skipped.
std::vector<std::string> directories_from(const char* variable) {
  std::vector<std::string> out;
  const char* value = std::getenv(variable);
  if (!value) return out;
  const std::string text(value);
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(':', start), text.size());
    if (end > start) out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

// `dir` with every symbolic link followed, or nothing when it does not exist.
std::optional<fs::path> resolved_directory(const fs::path& dir) {
  std::error_code ec;
  fs::path real = fs::canonical(dir, ec);
  if (ec || !fs::is_directory(real, ec)) return std::nullopt;
  return real;
}

// Whether `file` (resolved) lies in `dir` (resolved) or below it.
bool lies_in(const fs::path& file, const fs::path& dir) {
  return std::mismatch(dir.begin(), dir.end(), file.begin(), file.end()).first == dir.end();
}

std::string how_to_trust(const fs::path& dir) {
  return fmt::format(
      "; to load it, trust its directory: --trust {0} or MVDC_TRUSTED_DIRS={0} (the graph's own directory: "
      "--trust-graph-dir)",
      dir.string());
}

std::mutex& default_policy_mutex() {
  static std::mutex m;
  return m;
}

std::optional<PluginPolicy>& default_policy_slot() {
  static std::optional<PluginPolicy> policy;
  return policy;
}

}  // namespace

PluginPolicy PluginPolicy::from_environment() {
  PluginPolicy policy;
  policy.search_path = directories_from("MVDC_PLUGIN_PATH");
  policy.search_path.push_back(installed_plugin_dir());
  policy.trusted_dirs = directories_from("MVDC_TRUSTED_DIRS");
  return policy;
}

std::string installed_plugin_dir() { return MVDC_INSTALLED_PLUGIN_DIR; }

PluginPolicy default_plugin_policy() {
  std::lock_guard<std::mutex> lock(default_policy_mutex());
  const auto& slot = default_policy_slot();
  return slot ? *slot : PluginPolicy::from_environment();
}

void set_default_plugin_policy(PluginPolicy policy) {
  std::lock_guard<std::mutex> lock(default_policy_mutex());
  default_policy_slot() = std::move(policy);
}

bool is_plugin_name(const std::string& entry) {
  return entry.find('/') == std::string::npos && !(entry.size() >= 3 && entry.ends_with(".so"));
}

std::string resolve_plugin_file(const std::string& entry, const std::string& base_dir, const PluginPolicy& policy) {
  std::vector<fs::path> trusted;  // resolved
  for (const auto& d : policy.search_path)
    if (auto real = resolved_directory(d)) trusted.push_back(*real);
  for (const auto& d : policy.trusted_dirs)
    if (auto real = resolved_directory(d)) trusted.push_back(*real);
  if (policy.trust_graph_dir)
    if (auto real = resolved_directory(base_dir)) trusted.push_back(*real);

  std::error_code ec;
  fs::path given;  // the entry as a file, before links are followed
  if (is_plugin_name(entry)) {
    const std::string file = entry + ".so";
    for (const auto& d : policy.search_path) {
      const fs::path candidate = fs::path(d) / file;
      if (fs::exists(candidate, ec)) {
        given = candidate.lexically_normal();
        break;
      }
    }
    if (given.empty()) {
      std::string dirs;
      for (const auto& d : policy.search_path) dirs += (dirs.empty() ? "" : ":") + d;
      throw std::runtime_error(
          fmt::format("plugin '{}' not found: no {} in the plugin search path ({}); add the directory that holds "
                      "it to MVDC_PLUGIN_PATH",
                      entry, file, dirs));
    }
  } else {
    given = fs::path(entry);
    if (given.is_relative()) given = fs::path(base_dir) / given;
    given = given.lexically_normal();
    if (!fs::exists(given, ec))
      throw std::runtime_error(fmt::format("plugin file '{}' does not exist", given.string()));
  }
  const fs::path real = fs::canonical(given, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot resolve plugin '{}': {}", given.string(), ec.message()));
  if (std::any_of(trusted.begin(), trusted.end(), [&](const fs::path& dir) { return lies_in(real, dir); })) {
    return real.string();
  }
  const fs::path absolute = fs::absolute(given, ec).lexically_normal();
  if (real != absolute) {
    throw std::runtime_error(fmt::format("plugin '{}' resolves to '{}', which is not in a trusted directory{}",
                                         given.string(), real.string(), how_to_trust(real.parent_path())));
  }
  // not a link: the directory as the entry spells it is the one to trust
  const fs::path dir = given.has_parent_path() ? given.parent_path() : fs::path(".");
  throw std::runtime_error(
      fmt::format("plugin '{}' is not in a trusted directory{}", given.string(), how_to_trust(dir)));
}

}  // namespace mvdc
