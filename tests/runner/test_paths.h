// Paths used by the runner tests.
#pragma once

#include <filesystem>
#include <string>

#include <unistd.h>

namespace mvdc::test {

inline std::string source_path(const std::string& relative) { return std::string(MVDC_SOURCE_DIR) + "/" + relative; }

/// A fresh temporary directory, removed when the object goes.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "mvdc-test-XXXXXX").string();
    path = ::mkdtemp(pattern.data());
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

inline std::string read_text(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return {};
  std::string out;
  char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
  std::fclose(f);
  return out;
}

}  // namespace mvdc::test
