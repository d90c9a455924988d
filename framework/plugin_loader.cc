#include "framework/plugin_loader.h"

#include <dlfcn.h>

#include <filesystem>

#include <fmt/format.h>

#include "framework/plugin_api.h"

namespace mvdc {

PluginLibrary::~PluginLibrary() {
  if (handle_) dlclose(handle_);
}

std::shared_ptr<PluginLibrary> load_plugin(const std::string& path, Registry& registry) {
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error(fmt::format("plugin file '{}' does not exist", path));
  }
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw std::runtime_error(fmt::format("cannot load plugin '{}': {}", path, why ? why : "unknown error"));
  }
  // closes the library on the error paths before any of its code was registered
  std::unique_ptr<void, int (*)(void*)> guard(handle, dlclose);
  using VersionFn = std::uint32_t (*)();
  using RegisterFn = void (*)(Registry&);
  auto version = reinterpret_cast<VersionFn>(dlsym(handle, "mvdc_plugin_abi_version"));
  if (!version) {
    throw std::runtime_error(
        fmt::format("plugin '{}' has no entry point mvdc_plugin_abi_version (use MVDC_PLUGIN_ABI_EXPORT)", path));
  }
  const std::uint32_t found = version();
  if (found != kPluginAbiVersion) {
    throw std::runtime_error(
        fmt::format("plugin '{}' was built for plugin ABI version {}, this mvdc has version {}; rebuild the plugin",
                    path, found, kPluginAbiVersion));
  }
  auto register_fn = reinterpret_cast<RegisterFn>(dlsym(handle, "mvdc_register_plugin"));
  if (!register_fn) {
    throw std::runtime_error(fmt::format("plugin '{}' has no entry point mvdc_register_plugin", path));
  }
  registry.set_origin(fmt::format("plugin {}", path));
  try {
    register_fn(registry);
  } catch (const std::exception& e) {
    registry.set_origin("built-in");
    // Types registered before the failure hold code of this library: it must stay mapped for as
    // long as the registry lives, so it is deliberately never closed.
    guard.release();
    if (dynamic_cast<const DuplicateTypeError*>(&e)) {
      throw std::runtime_error(fmt::format("plugin '{}': {}", path, e.what()));
    }
    throw std::runtime_error(fmt::format("plugin '{}' failed to register: {}", path, e.what()));
  }
  registry.set_origin("built-in");
  return std::shared_ptr<PluginLibrary>(new PluginLibrary(path, guard.release()));
}

}  // namespace mvdc
