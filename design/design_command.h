// `mvdc design SPEC --out DIR [--jobs N] [--shard K/N] [--seed S]` (docs/design.md) and `mvdc merge`
// of design shards: the CLI's bodies.
#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "studies/study_kind.h"

namespace mvdc::design {

struct DesignCommand {
  std::string spec;
  std::string out_dir;  ///< empty: out/<spec's stem>_design
  int jobs = 1;
  std::string shard;  ///< "K/N"; empty: the whole grid
  std::uint64_t seed = 1;
  bool werror = false;  ///< the spec's warnings are errors (exit status 2, nothing run)
};

/// Exit status: 0 a design was chosen (or a shard finished), 1 no point meets the requirements,
/// 130 interrupted. Bad input throws ConfigError before anything runs (exit status 2). Progress
/// on stderr; the summary (stages, the chosen point, wall time and core-seconds) on `out`.
int run_design_command(const DesignCommand& command, const std::atomic<bool>* cancel, std::FILE* out = stdout);

/// `mvdc merge DIR... --out DIR`: sim::merge_shards of the study kinds (study_kinds()), the line
/// "N shards, T runs; merged into TABLE", then the kind's finish (a sweep's pass rates, a map's
/// PNG, a design finished as run_design_command finishes it, with its exit status). Bad input
/// throws ConfigError before anything is written.
int run_merge_command(const std::vector<std::string>& dirs, const std::string& out_dir, int jobs,
                      std::FILE* out = stdout);

/// The design as a study kind (`mvdc merge`): candidates.csv, one numbered row per point; the
/// study names its spec, seed and spec_hash, from which the merged candidates are finished.
const sim::StudyKind& design_study_kind();

}  // namespace mvdc::design
