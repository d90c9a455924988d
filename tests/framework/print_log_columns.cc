// Prints docs/scenarios.md (argv[1]) with its column tables regenerated from framework/log_schema.cc:
//   mvdc_print_log_columns docs/scenarios.md > new && mv new docs/scenarios.md
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "framework/log_schema.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: mvdc_print_log_columns docs/scenarios.md\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::cerr << argv[1] << ": error: cannot open file\n";
    return 2;
  }
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::cout << mvdc::log_schema::with_generated_tables(page);
  return 0;
}
