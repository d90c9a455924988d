// Prints the graph part of docs/yaml-reference.md without the simulator (`mvdc reference` prints
// the whole file: this part, then the scenario file's keys that sim/ declares).
#include <iostream>

#include "framework/reference_doc.h"

int main() {
  std::cout << mvdc::yaml_reference_markdown(mvdc::Registry::with_builtins());
  return 0;
}
