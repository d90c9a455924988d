// `mvdc merge DIR... --out DIR`: the shards of one study (folders written by `mvdc sweep --shard`,
// `mvdc stability-map --shard` or `mvdc design --shard`, e.g. the tasks of a job array) checked
// against each other and joined into the table one machine would have written, byte for byte.
#pragma once

#include <string>
#include <vector>

#include "framework/config_node.h"
#include "studies/study_kind.h"

namespace mvdc::sim {

struct MergedStudy {
  std::string kind;                       ///< study.kind, e.g. "sweep"
  const StudyKind* study_kind = nullptr;  ///< its entry in the table merge was given
  ConfigNode study;                       ///< the study mapping (of the first shard; all are equal)
  std::string table;                      ///< the merged table's text
  std::vector<ReducedFile> reduced;       ///< the kind's files reduced from the table (a sweep's pass_rate.csv)
  long total = 0;                         ///< the rows of the table: runs, cells or points
};

/// Reads every DIR/shard.yaml and DIR/<table of its kind>, checks that the kind is one of `kinds`,
/// that they are one study (every study key equal, and the kind's own check of it), that their run
/// ranges tile [0, total) with no hole and no overlap, and that each table holds exactly its rows;
/// all before writing anything. Throws ConfigError (FILE:LINE:COL) for any mismatch. Then writes
/// OUT/<table>, the kind's reduced files (a sweep with a --criterion: OUT/pass_rate.csv) and
/// OUT/shard.yaml (the whole range, as the unsharded run writes it); each atomically.
MergedStudy merge_shards(const std::vector<std::string>& dirs, const std::string& out_dir, const StudyKinds& kinds);

}  // namespace mvdc::sim
