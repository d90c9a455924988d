#include "framework/diagnostics.h"

#include <fmt/format.h>

namespace mvdc {

std::string SourceMark::to_string() const {
  const std::string name = file ? *file : std::string("<input>");
  if (line <= 0) return name;
  return fmt::format("{}:{}:{}", name, line, column);
}

std::string Diagnostic::to_string() const {
  const char* kind = warning ? "warning" : "error";
  if (path.empty()) return fmt::format("{}: {}: {}", mark.to_string(), kind, message);
  return fmt::format("{}: {}: {}: {}", mark.to_string(), kind, path, message);
}

void Diagnostics::error(SourceMark mark, std::string path, std::string message) {
  list_.push_back({std::move(mark), std::move(path), std::move(message)});
}

void Diagnostics::warning(SourceMark mark, std::string path, std::string message) {
  warnings_.push_back({std::move(mark), std::move(path), std::move(message), true});
}

std::string Diagnostics::to_string() const {
  std::string out;
  for (const auto& d : list_) {
    out += d.to_string();
    out += '\n';
  }
  return out;
}

void Diagnostics::throw_if_any() const {
  if (!list_.empty()) throw ConfigError(list_);
}

namespace {
std::string join_diagnostics(const std::vector<Diagnostic>& list) {
  std::string out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (i) out += '\n';
    out += list[i].to_string();
  }
  return out;
}
}  // namespace

ConfigError::ConfigError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_diagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace mvdc
