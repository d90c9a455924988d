// The test program of one docs/hardware.md C++ example (tests/docs/CMakeLists.txt): the
// example's own main() is renamed mvdc_doc_example_main when its block is extracted; this one sets
// the fakes up (tests/docs/hardware_fakes.h), runs it, and checks what the simulated arm saw.
//
//   docs_hardware_NAME [--cycles N] [--force F --tolerance T] [--log FILE] [--param NAME=VALUE]... -- ARGS...
//
// Passes when the example returns 0, ran all N control cycles (an example stops its loop on a
// fault: an early stop fails), every command was finite, the true contact force at the end is
// within T of F (N), and the log FILE it wrote has a header and N rows whose faults column is 0.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/docs/hardware_fakes.h"

int mvdc_doc_example_main(int argc, char** argv);

namespace {

// The rows of a CSV log and how many of them have a non-zero `faults` column; -1 rows: no file,
// or no faults column.
std::pair<long, long> log_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return {-1, 0};
  std::istringstream header(line);
  int column = -1, i = 0;
  for (std::string name; std::getline(header, name, ','); ++i) {
    if (name == "faults") column = i;
  }
  if (column < 0) return {-1, 0};
  long rows = 0, faulty = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::istringstream fields(line);
    std::string field;
    for (int c = 0; c <= column; ++c) std::getline(fields, field, ',');
    if (std::strtod(field.c_str(), nullptr) != 0.0) ++faulty;
  }
  return {rows, faulty};
}

}  // namespace

int main(int argc, char** argv) {
  double force = NAN, tolerance = NAN;
  std::string log;
  std::vector<char*> args{argv[0]};
  int i = 1;
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;
    if (i + 1 >= argc) {
      std::fprintf(stderr, "%s: %s needs a value\n", argv[0], a.c_str());
      return 2;
    }
    const std::string v = argv[++i];
    if (a == "--cycles") fake::setup().cycles = std::stoi(v);
    else if (a == "--force") force = std::stod(v);
    else if (a == "--tolerance") tolerance = std::stod(v);
    else if (a == "--log") log = v;
    else if (a == "--param" && v.find('=') != std::string::npos)
      fake::setup().parameters[v.substr(0, v.find('='))] = v.substr(v.find('=') + 1);
    else {
      std::fprintf(stderr, "%s: unknown option %s\n", argv[0], a.c_str());
      return 2;
    }
  }
  for (++i; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  const int status = mvdc_doc_example_main(static_cast<int>(args.size()) - 1, args.data());
  const fake::Result& r = fake::result();
  std::printf("example: exit status %d, %d of %d cycles, commands %s, largest |command| %.6g, contact force %.6f N\n",
              status, r.cycles, fake::setup().cycles, r.finite ? "finite" : "NOT FINITE", r.max_command,
              r.contact_force);
  bool ok = status == 0 && r.cycles == fake::setup().cycles && !r.stopped_early && r.finite;
  if (!std::isnan(force)) {
    const bool reached = std::abs(r.contact_force - force) <= tolerance;
    std::printf("example: contact force %.6f N, expected %g +- %g N: %s\n", r.contact_force, force, tolerance,
                reached ? "ok" : "FAILED");
    ok = ok && reached;
  }
  if (!log.empty()) {
    const auto [rows, faulty] = log_rows(log);
    const bool whole = rows == fake::setup().cycles && faulty == 0;
    std::printf("example: %s: %ld rows, %ld with faults, expected %d rows without: %s\n", log.c_str(), rows, faulty,
                fake::setup().cycles, whole ? "ok" : "FAILED");
    ok = ok && whole;
  }
  std::printf("example: %s\n", ok ? "passed" : "FAILED");
  return ok ? 0 : 1;
}
