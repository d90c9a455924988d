// The `mvdc` program: answers `mvdc --version` itself, and loads the command module (mvdc_cli.so:
// every command, with libmvdc and libmvdc_builtins linked in) for everything else. The program
// links only the C library, so that a process that needs no command (a version check, a shell's
// probe) maps nothing of Bullet, urdfdom, yaml-cpp or the C++ library (docs/performance.md). The
// module lies at MVDC_CLI_MODULE, a path relative to this program's own file (/proc/self/exe, its
// links resolved), the same in the build tree and under an install prefix.
#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "tools/cli/version_line.h"

namespace {

// The command module's path relative to this program's resolved file, in `relative`, and resolved
// (no `..`, no links) in `path`; false with errno when either cannot be formed.
bool module_path(char (&relative)[PATH_MAX], char (&path)[PATH_MAX]) {
  const ssize_t n = readlink("/proc/self/exe", relative, sizeof relative - 1);
  if (n < 0) return false;
  if (n == 0 || static_cast<std::size_t>(n) >= sizeof relative - 1) {  // empty, or possibly cut short
    relative[0] = '\0';
    errno = n == 0 ? ENOENT : ENAMETOOLONG;
    return false;
  }
  relative[n] = '\0';
  char* slash = std::strrchr(relative, '/');
  if (slash == nullptr) {
    errno = ENOENT;
    return false;
  }
  const std::size_t dir = static_cast<std::size_t>(slash - relative) + 1;
  if (std::snprintf(relative + dir, sizeof relative - dir, "%s", MVDC_CLI_MODULE) >=
      static_cast<int>(sizeof relative - dir)) {
    errno = ENAMETOOLONG;
    return false;
  }
  return realpath(relative, path) != nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "--version") == 0) return std::puts(mvdc::cli::version_line().text) < 0 ? 1 : 0;
  char relative[PATH_MAX] = "", path[PATH_MAX];
  if (!module_path(relative, path)) {
    std::fprintf(stderr, "mvdc: error: cannot find the command module %s: %s\n",
                 relative[0] != '\0' ? relative : MVDC_CLI_MODULE, std::strerror(errno));
    return 1;
  }
  // RTLD_GLOBAL: a plugin's undefined mvdc symbols bind to the module, whose soname is libmvdc's
  void* module = dlopen(path, RTLD_LAZY | RTLD_GLOBAL);
  if (module == nullptr) {
    std::fprintf(stderr, "mvdc: error: cannot load the command module: %s\n", dlerror());
    return 1;
  }
  using Main = int (*)(int, char**);
  const auto cli_main = reinterpret_cast<Main>(dlsym(module, "mvdc_cli_main"));
  if (cli_main == nullptr) {
    std::fprintf(stderr, "mvdc: error: %s has no mvdc_cli_main: %s\n", path, dlerror());
    return 1;
  }
  return cli_main(argc, argv);
}
