// Source positions and configuration errors: `FILE:LINE:COL: error: KEY.PATH: message`.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace mvdc {

/// A position in a configuration file, 1-based line and column (0 = unknown).
struct SourceMark {
  std::shared_ptr<const std::string> file;  ///< file name as given by the user
  int line = 0;
  int column = 0;

  std::string to_string() const;  ///< "file:line:col" (or "file" / "<input>" when unknown)
};

/// One configuration error (or warning): where, which key path, what is wrong.
struct Diagnostic {
  SourceMark mark;
  std::string path;     ///< dotted key path, e.g. "nodes.admittance.stiffness"
  std::string message;  ///< what was expected and what was found
  /// A warning: valid, but almost certainly not what was meant (docs/reliability.md lists them).
  bool warning = false;

  std::string to_string() const;  ///< "file:line:col: error: path: message" (or "warning:")
};

/// Collects all errors of one pass, so a user sees every mistake of a file at once.
class Diagnostics {
 public:
  void error(SourceMark mark, std::string path, std::string message);
  /// Records a warning; warnings never make throw_if_any() throw.
  void warning(SourceMark mark, std::string path, std::string message);
  const std::vector<Diagnostic>& warnings() const { return warnings_; }
  bool empty() const { return list_.empty(); }
  std::size_t size() const { return list_.size(); }
  const std::vector<Diagnostic>& list() const { return list_; }
  std::string to_string() const;  ///< one diagnostic per line
  /// Throws ConfigError with every collected diagnostic if there is any.
  void throw_if_any() const;

 private:
  std::vector<Diagnostic> list_;
  std::vector<Diagnostic> warnings_;
};

/// Thrown by every loader for bad input; what() holds all diagnostics, one per line.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace mvdc
