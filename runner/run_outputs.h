// The files `mvdc run` writes into its output directory, and clearing what an earlier run left
// there, so that a rerun never leaves an old plot beside a new trace or an old case folder beside
// a summary that no longer lists it (docs/scenarios.md, `mvdc run`).
#pragma once

#include <string>
#include <vector>

namespace mvdc::sim {

/// The files of DIR itself a run writes (or, failing, leaves out): effective.yaml, summary.csv,
/// summary.partial.csv, comparison.png.
const std::vector<std::string>& run_files();
/// The files a run writes into DIR/<case>/: effective.yaml, summary.json, trace.csv, trace.png, path.png.
const std::vector<std::string>& case_files();

/// Removes from `dir` what an earlier run wrote: run_files() in `dir`, and case_files() in every
/// folder directly under it that holds a case's effective.yaml, then that folder when nothing else
/// is left in it. Any other file or folder (a user's own) is kept. A missing `dir` is no error;
/// a file that cannot be removed throws std::runtime_error naming it.
void clear_previous_run(const std::string& dir);

}  // namespace mvdc::sim
