// Prints docs/scenarios.md (argv[1]) with its metrics table regenerated from runner/metric_schema.cc:
//   mvdc_print_metrics_table docs/scenarios.md > new && mv new docs/scenarios.md
#include <iostream>

#include "runner/metric_schema.h"
#include "test_paths.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: mvdc_print_metrics_table docs/scenarios.md\n";
    return 2;
  }
  const std::string page = mvdc::test::read_text(argv[1]);
  if (page.empty()) {
    std::cerr << argv[1] << ": error: cannot open file\n";
    return 2;
  }
  std::cout << mvdc::sim::metric_schema::with_generated_metrics_table(page);
  return 0;
}
