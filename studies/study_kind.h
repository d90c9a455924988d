// A kind of study `mvdc merge` joins (a sweep, a stability map, a design): one declaration each,
// next to that kind's code, registered in the one table of study kinds (design::study_kinds()).
// merge checks and joins the shards the same way for every kind; what differs is here: the table
// file, whether its rows are numbered runs, the check of the study block, the files reduced from
// the merged table and what is printed and drawn once the merged folder is written.
#pragma once

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "framework/config_node.h"
#include "framework/diagnostics.h"

namespace mvdc::sim {

struct MergedStudy;

/// A file computed from a study's merged table (a sweep's pass_rate.csv).
struct ReducedFile {
  std::string name;  ///< its file name in the merged folder
  std::string text;
};

/// What the end of `mvdc merge` is given besides the merged study.
struct MergeContext {
  std::size_t shards = 0;  ///< the folders merged
  std::string out_dir;
  int jobs = 1;                                     ///< --jobs (a design's finishing runs)
  std::FILE* out = stdout;                          ///< where the report goes
  std::chrono::steady_clock::time_point started{};  ///< when the merge started (a design's wall time)
};

struct StudyKind {
  std::string name;   ///< study.kind in shard.yaml, e.g. "sweep"
  std::string table;  ///< the table file, e.g. "summary.csv"
  std::string items;  ///< what the table's rows are, plural, for the report: "runs", "cells", "points"
  /// Every row (after the header) starts with its number in the whole study (checked against the slice).
  bool numbered_rows = false;
  /// Checks the study block of the merged shards (one study, runs.total its points) before
  /// anything is written, e.g. that a map's axes make its cells; empty: nothing to check.
  std::function<void(const ConfigNode& study, long total, Diagnostics& d)> check_study = {};
  /// The files reduced from the merged table (its header included), written with it before
  /// shard.yaml; may throw. Empty: none.
  std::function<std::vector<ReducedFile>(const ConfigNode& study, const std::string& table)> reduce = {};
  /// After the merged folder is written and its first line printed: the rest of `mvdc merge`'s
  /// report and what is drawn or finished from the merged study; returns the exit status.
  std::function<int(const MergedStudy& merged, const MergeContext& context)> finish = {};
};

/// The table of study kinds, in the order the messages name them.
using StudyKinds = std::vector<const StudyKind*>;

/// The kind named `name` in `kinds`; nullptr if none.
const StudyKind* find_study_kind(const StudyKinds& kinds, const std::string& name);
/// "sweep, stability-map or design": the kinds' names for messages.
std::string study_kind_choices(const StudyKinds& kinds);

}  // namespace mvdc::sim
