#include "studies/shard_file.h"

#include <cstdint>
#include <filesystem>

#include <fmt/format.h>

#include "runner/atomic_file.h"

namespace mvdc::sim {

ShardSlice shard_slice(int shard, int shards, long total) {
  ShardSlice s;
  s.shard = shard;
  s.shards = shards;
  s.total = total;
  s.begin = total * (shard - 1) / shards;
  s.end = total * shard / shards;
  return s;
}

std::string shard_file_text(const YAML::Node& study, const ShardSlice& slice) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "study" << YAML::Value << study << YAML::EndMap;
  return fmt::format("{}\n{}", out.c_str(), shard_runs_block(slice));
}

std::string shard_runs_block(const ShardSlice& slice) {
  return fmt::format("runs:\n  shard: {}/{}\n  begin: {}\n  end: {}\n  total: {}\n", slice.shard, slice.shards,
                     slice.begin, slice.end, slice.total);
}

void write_shard_file(const std::string& dir, const YAML::Node& study, const ShardSlice& slice) {
  write_file_atomically((std::filesystem::path(dir) / kShardFileName).string(), shard_file_text(study, slice));
}

void remove_shard_file(const std::string& dir) {
  std::error_code ec;
  std::filesystem::remove(std::filesystem::path(dir) / kShardFileName, ec);
}

std::string content_hash(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return fmt::format("{:016x}", h);
}

}  // namespace mvdc::sim
