#include "framework/csv_format.h"

#include <fmt/compile.h>
#include <fmt/format.h>

namespace mvdc {

char* write_csv_number(char* out, double value) {
  // "{}" on a double: the shortest round-trip form (Dragonbox), compiled, straight into the buffer
  return fmt::format_to(out, FMT_COMPILE("{}"), value);
}

std::string csv_header(const std::vector<std::string>& columns) {
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) header += ',';
    header += columns[i];
  }
  header += '\n';
  return header;
}

}  // namespace mvdc
