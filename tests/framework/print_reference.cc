// Prints docs/yaml-reference.md without the simulator: mvdc_print_reference > docs/yaml-reference.md
#include <iostream>

#include "framework/reference_doc.h"

int main() {
  std::cout << mvdc::yaml_reference_markdown(mvdc::Registry::with_builtins());
  return 0;
}
