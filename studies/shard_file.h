// DIR/shard.yaml: what a study's output folder holds, so that `mvdc merge` can check that
// folders written by different machines (the tasks of a job array) form one complete grid.
//
//   study:            everything that defines the grid (kind, scenario and its content hash,
//     ...             --set, cases, --param, --sample/--seed/--dist, --criterion, delays);
//                     equal in every shard of one study
//   runs:             the slice in this folder: runs [begin, end) of total, from --shard K/N
//     shard: K/N
//     begin: B
//     end: E
//     total: T
//
// The file is written last, after the table is complete (and removed when a run into the folder
// starts), so its presence means the folder's table is whole.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace mvdc::sim {

inline constexpr const char* kShardFileName = "shard.yaml";

struct ShardSlice {
  int shard = 1, shards = 1;
  long begin = 0, end = 0, total = 0;  ///< runs [begin, end) of total
};

/// The run range of shard K of N over `total` runs: contiguous, in order, sizes differing by at most 1.
ShardSlice shard_slice(int shard, int shards, long total);

/// The file's text: the study mapping (block YAML) and then the runs block.
std::string shard_file_text(const YAML::Node& study, const ShardSlice& slice);
/// The runs block alone ("runs:\n  shard: K/N\n..."), the file's last lines.
std::string shard_runs_block(const ShardSlice& slice);

/// Writes DIR/shard.yaml atomically.
void write_shard_file(const std::string& dir, const YAML::Node& study, const ShardSlice& slice);

/// Removes DIR/shard.yaml if there is one (a run into DIR starts: the folder is not whole until it ends).
void remove_shard_file(const std::string& dir);

/// A hex FNV-1a 64 hash of a text (the effective scenario, to tell a changed scenario file).
std::string content_hash(const std::string& text);

}  // namespace mvdc::sim
