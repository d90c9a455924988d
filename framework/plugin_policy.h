// Which plugin libraries opening a graph may load (docs/plugins.md, "Trust"): a graph names a
// plugin, found in the plugin search path, or gives a path, loaded only from a trusted directory.
#pragma once

#include <string>
#include <vector>

namespace mvdc {

/// Where the `plugins:` entries of a graph may come from. Fail-closed: a library outside every
/// trusted directory is never opened, so reading a file from elsewhere runs no code of its own.
struct PluginPolicy {
  /// false: no library is loaded at all (`--no-plugins`, the fuzz harnesses); the builder then
  /// checks what it can and notes the types it cannot know.
  bool load = true;
  /// Directories searched, in order, for a plugin named without a path (`plugins: [deadband]`
  /// is `deadband.so`): MVDC_PLUGIN_PATH, then the installed plugin directory. Trusted.
  std::vector<std::string> search_path;
  /// Directories a plugin given by path may be loaded from (`--trust DIR`, MVDC_TRUSTED_DIRS).
  std::vector<std::string> trusted_dirs;
  /// Also trust the directory of the graph file being read (`--trust-graph-dir`).
  bool trust_graph_dir = false;

  /// MVDC_PLUGIN_PATH (colon-separated) and installed_plugin_dir() as the search path,
  /// MVDC_TRUSTED_DIRS (colon-separated) as the trusted directories; nothing else trusted.
  static PluginPolicy from_environment();
};

/// The installed plugin directory, `<prefix>/<libdir>/mvdc/plugins` of this build.
std::string installed_plugin_dir();

/// The policy graphs are built with unless the caller passes one: from_environment(), read at
/// each call, until a program replaces it with set_default_plugin_policy() (the mvdc command
/// does, from its flags, before it reads any file). Both are thread-safe.
PluginPolicy default_plugin_policy();
void set_default_plugin_policy(PluginPolicy policy);

/// True for a `plugins:` entry that is a name (no `/`, not ending in `.so`), false for a path.
bool is_plugin_name(const std::string& entry);

/// The file a `plugins:` entry loads, fully resolved (every symbolic link followed): a name is
/// NAME.so in the first search directory that has it, a relative path is taken from `base_dir`
/// (the graph file's directory). The resolved file must lie in a search directory, a trusted
/// directory, or with `trust_graph_dir` in `base_dir`, each itself resolved. Throws
/// std::runtime_error with the user-facing message (docs/plugins.md lists them).
std::string resolve_plugin_file(const std::string& entry, const std::string& base_dir, const PluginPolicy& policy);

}  // namespace mvdc
