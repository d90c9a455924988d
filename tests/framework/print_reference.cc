// Prints the graph part of docs/yaml-reference.md without the simulator (`mvdc reference` prints
// the whole file: this part, then the scenario file's keys that sim/ declares).
#include <iostream>

#include "framework/reference_doc.h"
#include "layers/builtins.h"

int main() {
  std::cout << mvdc::yaml_reference_markdown(mvdc::builtin_registry());
  return 0;
}
