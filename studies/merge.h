// `mvdc merge DIR... --out DIR`: the shards of one study (folders written by `mvdc sweep --shard`,
// `mvdc stability-map --shard` or `mvdc design --shard`, e.g. the tasks of a job array) checked
// against each other and joined into the table one machine would have written, byte for byte.
#pragma once

#include <string>
#include <vector>

#include "framework/config_node.h"

namespace mvdc::sim {

struct MergedStudy {
  std::string kind;       ///< "sweep" | "stability-map" | "design"
  ConfigNode study;       ///< the study mapping (of the first shard; all are equal)
  std::string table;      ///< the merged table's text
  std::string pass_rate;  ///< pass_rate.csv text (a sweep with a --criterion), else empty
  long total = 0;         ///< runs (sweep) or cells (stability map)
};

/// The table file of a study kind: summary.csv (sweep), stability_map.csv (stability map) or
/// candidates.csv (design).
std::string table_file_name(const std::string& kind);

/// Reads every DIR/shard.yaml and DIR/<table>, checks that they are one study (every study key
/// equal), that their run ranges tile [0, total) with no hole and no overlap, and that each table
/// holds exactly its rows; all before writing anything. Throws ConfigError (FILE:LINE:COL) for
/// any mismatch. Then writes OUT/<table>, OUT/shard.yaml (the whole range, as the unsharded run
/// writes it) and, for a sweep with a --criterion, OUT/pass_rate.csv; each atomically.
MergedStudy merge_shards(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace mvdc::sim
