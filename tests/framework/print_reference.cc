// Prints docs/yaml-reference.md without the simulator: mvdc_print_reference > docs/yaml-reference.md
#include <iostream>

#include "framework/reference_doc.h"
#include "layers/builtins.h"

int main() {
  std::cout << mvdc::yaml_reference_markdown(mvdc::builtin_registry());
  return 0;
}
