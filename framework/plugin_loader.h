// Loads plugin shared libraries (dlopen) and lets them register their types.
#pragma once

#include <memory>
#include <string>

#include "framework/registry.h"

namespace mvdc {

/// A loaded plugin library; unloaded (dlclose) when the last owner goes away. Every object built
/// from its types must be destroyed before it, so a Graph keeps its plugins alive.
class PluginLibrary {
 public:
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;
  ~PluginLibrary();
  const std::string& path() const { return path_; }

 private:
  friend std::shared_ptr<PluginLibrary> load_plugin(const std::string&, Registry&);
  PluginLibrary(std::string path, void* handle) : path_(std::move(path)), handle_(handle) {}
  std::string path_;
  void* handle_;
};

/// Opens `path`, checks the ABI version and calls its registration. Throws std::runtime_error
/// with a user-facing message for: a missing or unloadable file, a missing entry point, an ABI
/// version mismatch, or a type name that is already registered.
std::shared_ptr<PluginLibrary> load_plugin(const std::string& path, Registry& registry);

}  // namespace mvdc
