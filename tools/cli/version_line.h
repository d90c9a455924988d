// The one line `mvdc --version` prints, e.g. "mvdc 0.1.0 (plugin ABI 5)": written by the launcher
// (which links nothing but the C library) and by the command module's --version flag alike.
#pragma once

#include <cstdio>

#include "framework/plugin_abi_version.h"

namespace mvdc::cli {

struct VersionLine {
  char text[64];
};

/// The version (MVDC_VERSION, the project's) and the plugin ABI version a plugin must have.
inline VersionLine version_line() {
  VersionLine line{};
  std::snprintf(line.text, sizeof line.text, "mvdc %s (plugin ABI %u)", MVDC_VERSION,
                static_cast<unsigned>(kPluginAbiVersion));
  return line;
}

}  // namespace mvdc::cli
