// Every ```yaml block of docs/hardware.md (extracted by tests/docs/doc_blocks.cmake, its line
// numbers the page's) is a graph the loader accepts with the built-in types.
#include <cstdio>
#include <sstream>
#include <string>

#include "framework/graph_builder.h"
#include "layers/builtins.h"

int main() {
  std::istringstream names(MVDC_HW_GRAPHS);
  int loaded = 0, failed = 0;
  for (std::string name; std::getline(names, name, ',');) {
    const std::string path = std::string(MVDC_HW_DIR) + "/" + name + ".yaml";
    try {
      const auto graph = mvdc::load_graph_file(path, mvdc::builtin_registry());
      std::printf("%s.yaml: %zu nodes on %d axes\n", name.c_str(), graph->nodes().size(), graph->axes());
      ++loaded;
    } catch (const std::exception& e) {
      std::printf("%s.yaml: %s\n", name.c_str(), e.what());
      ++failed;
    }
  }
  std::printf("%d graphs loaded, %d refused\n", loaded, failed);
  return failed == 0 && loaded > 0 ? 0 : 1;
}
