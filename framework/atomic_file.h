// Outputs appear whole or not at all: write to "PATH.tmp-PID", rename over PATH on commit().
// A failed or interrupted run leaves no half-written file under the final name.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace mvdc {

class AtomicFile {
 public:
  /// Opens the temporary file; throws std::runtime_error when the directory is not writable.
  explicit AtomicFile(std::string path);
  ~AtomicFile();  ///< removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view text);
  /// Flushes and fsyncs what was written so far, ahead of commit() (which then does not fsync
  /// again unless more was written): for a file whose text is known long before it may appear.
  /// An error is reported by commit().
  void sync();
  /// Flushes, closes and renames onto the final path; throws on an I/O error.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, temp_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
  bool synced_ = false;  ///< fsynced, nothing written since
};

/// Writes a whole file atomically.
void write_file_atomically(const std::string& path, std::string_view text);

}  // namespace mvdc
