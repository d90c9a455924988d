#include "runner/run_outputs.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

namespace mvdc::sim {

namespace fs = std::filesystem;

const std::vector<std::string>& run_files() {
  static const std::vector<std::string> files{"effective.yaml", "summary.csv", "summary.partial.csv", "comparison.png"};
  return files;
}

const std::vector<std::string>& case_files() {
  static const std::vector<std::string> files{"effective.yaml", "summary.json", "trace.csv", "trace.png", "path.png"};
  return files;
}

namespace {

void remove_file(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(file, ec))) return;
  if (!fs::remove(file, ec) && ec)
    throw std::runtime_error(fmt::format("cannot remove '{}' of an earlier run: {}", file.string(), ec.message()));
}

}  // namespace

void clear_previous_run(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> case_dirs;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    std::error_code kind;
    if (entry.is_directory(kind) && !entry.is_symlink(kind) &&
        fs::is_regular_file(entry.path() / "effective.yaml", kind))
      case_dirs.push_back(entry.path());
  }
  if (ec) throw std::runtime_error(fmt::format("cannot list output directory '{}': {}", dir, ec.message()));
  for (const std::string& name : run_files()) remove_file(fs::path(dir) / name);
  for (const fs::path& case_dir : case_dirs) {
    for (const std::string& name : case_files()) remove_file(case_dir / name);
    std::error_code empty;
    if (fs::is_empty(case_dir, empty)) fs::remove(case_dir, empty);
  }
}

}  // namespace mvdc::sim
