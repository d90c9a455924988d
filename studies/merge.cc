#include "studies/merge.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "runner/atomic_file.h"
#include "studies/shard_file.h"

namespace mvdc::sim {

namespace {

namespace fs = std::filesystem;

struct Shard {
  std::string dir;
  std::string file;  ///< DIR/shard.yaml
  std::string text;  ///< its text
  ConfigNode study;
  SourceMark runs_mark;  ///< the `runs:` mapping, for coverage errors
  ShardSlice slice;
  std::string table_path;
  std::string table;
};

struct Scalar {
  std::string path, text;
  SourceMark mark;
};

SourceMark at(const std::string& file, int line = 1, int column = 1) {
  return SourceMark{std::make_shared<const std::string>(file), line, column};
}

// every scalar of a tree with its key path, in order (an empty list or mapping counts as a value)
void flatten(const ConfigNode& node, std::vector<Scalar>& out) {
  if (node.is_map() && node.size() > 0) {
    for (const auto& [key, value] : node.entries()) flatten(value, out);
  } else if (node.is_sequence() && node.size() > 0) {
    for (std::size_t i = 0; i < node.size(); ++i) flatten(node.at(i), out);
  } else {
    out.push_back({node.path(), node.is_map() ? "{}" : node.is_sequence() ? "[]" : node.text(), node.mark()});
  }
}

std::string read_file(const std::string& path, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = static_cast<bool>(in);
  std::ostringstream buffer;
  if (ok) buffer << in.rdbuf();
  return buffer.str();
}

std::string run_range(long first, long last) {
  return first == last ? fmt::format("run {}", first) : fmt::format("runs {} to {}", first, last);
}

Shard read_shard(const std::string& dir, const StudyKinds& kinds, Diagnostics& d) {
  Shard s;
  s.dir = dir;
  s.file = (fs::path(dir) / kShardFileName).string();
  bool ok = false;
  s.text = read_file(s.file, ok);
  if (!ok) {
    d.error(at(s.file, 1, 1), "",
            fmt::format(
                "cannot open file: not a finished shard of mvdc {} (the file is written when its table is complete)",
                study_kind_choices(kinds)));
    return s;
  }
  const ConfigNode root = load_yaml_string(s.text, s.file);
  MappingReader top(root, d);
  if (!top.ok()) return s;
  const auto study = top.require("study");
  const auto runs = top.require("runs");
  top.finish();
  if (study) {
    if (!study->is_map())
      d.error(study->mark(), study->path(), fmt::format("expected a mapping, found {}", study->describe()));
    else s.study = *study;
    const auto kind = study->is_map() ? study->find("kind") : std::nullopt;
    if (study->is_map() && !kind) d.error(study->mark(), "study", "missing required key 'kind'");
    if (kind && !find_study_kind(kinds, kind->text())) {
      d.error(kind->mark(), kind->path(),
              fmt::format("expected {}, found '{}'", study_kind_choices(kinds), kind->text()));
    }
  }
  if (runs) {
    s.runs_mark = runs->mark();
    MappingReader r(*runs, d);
    if (!r.ok()) return s;
    const auto shard = r.require("shard");
    const auto begin = r.require("begin"), end = r.require("end"), total = r.require("total");
    r.finish();
    if (shard) {
      char extra = 0;
      if (std::sscanf(shard->text().c_str(), "%d/%d%c", &s.slice.shard, &s.slice.shards, &extra) != 2 ||
          s.slice.shards < 1 || s.slice.shard < 1 || s.slice.shard > s.slice.shards) {
        d.error(shard->mark(), shard->path(), fmt::format("expected K/N with 1 <= K <= N, found '{}'", shard->text()));
      }
    }
    const auto b = begin ? read_integer(*begin, d) : std::nullopt;
    const auto e = end ? read_integer(*end, d) : std::nullopt;
    const auto t = total ? read_integer(*total, d) : std::nullopt;
    if (b && e && t) {
      s.slice.begin = b.value_or(0);
      s.slice.end = e.value_or(0);
      s.slice.total = t.value_or(0);
      if (!(0 <= s.slice.begin && s.slice.begin <= s.slice.end && s.slice.end <= s.slice.total)) {
        d.error(runs->mark(), runs->path(),
                fmt::format("expected 0 <= begin <= end <= total, found {}, {}, {}", s.slice.begin, s.slice.end,
                            s.slice.total));
      }
    }
  }
  return s;
}

// the table holds exactly the slice's rows (plus the header in shard 1), numbered if the kind's are
void check_table(Shard& s, const StudyKind& kind, Diagnostics& d) {
  s.table_path = (fs::path(s.dir) / kind.table).string();
  bool ok = false;
  s.table = read_file(s.table_path, ok);
  if (!ok) {
    d.error(at(s.table_path), "",
            "cannot open file (shard.yaml is there: the folder was changed after the shard finished)");
    return;
  }
  if (!s.table.empty() && s.table.back() != '\n') {
    d.error(at(s.table_path), "", "the last line is not terminated: the file is incomplete");
    return;
  }
  const bool header = s.slice.shard == 1;
  const long rows = static_cast<long>(std::count(s.table.begin(), s.table.end(), '\n')) - (header ? 1 : 0);
  if (rows != s.slice.end - s.slice.begin) {
    d.error(at(s.table_path), "",
            fmt::format("{} rows, but {} says {} ({} rows)", rows, s.file,
                        s.slice.end > s.slice.begin ? run_range(s.slice.begin, s.slice.end - 1) : "no runs",
                        s.slice.end - s.slice.begin));
    return;
  }
  if (!kind.numbered_rows) return;
  std::istringstream in(s.table);
  std::string line;
  int line_number = 0;
  long expected = s.slice.begin;
  while (std::getline(in, line)) {
    ++line_number;
    if (header && line_number == 1) continue;
    const std::string first = line.substr(0, line.find(','));
    if (first != std::to_string(expected)) {
      d.error(at(s.table_path, line_number, 1), "",
              fmt::format("run '{}' where run {} belongs ({} has {})", first, expected, s.file,
                          run_range(s.slice.begin, s.slice.end - 1)));
      return;
    }
    ++expected;
  }
}

// Every folder's shard.yaml, strictly; none may be the --out folder.
std::vector<Shard> read_shards(const std::vector<std::string>& dirs, const std::string& out_dir,
                               const StudyKinds& kinds, Diagnostics& d) {
  std::vector<Shard> shards;
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!out_dir.empty() && fs::exists(dir, ec) && fs::exists(out_dir, ec) && fs::equivalent(dir, out_dir, ec)) {
      d.error(at(dir), "", "is also the --out folder: merge into a new folder");
    }
    shards.push_back(read_shard(dir, kinds, d));
  }
  return shards;
}

// One study: every key of every shard's study equal to the first's, and the same total.
void check_one_study(const std::vector<Shard>& shards, Diagnostics& d) {
  const Shard& first = shards.front();
  std::vector<Scalar> reference;
  flatten(first.study, reference);
  for (std::size_t i = 1; i < shards.size(); ++i) {
    std::vector<Scalar> mine;
    flatten(shards[i].study, mine);
    for (std::size_t k = 0; k < std::max(mine.size(), reference.size()); ++k) {
      if (k >= mine.size()) {
        d.error(shards[i].study.mark(), reference[k].path,
                fmt::format("missing here, '{}' in {}", reference[k].text, first.file));
        break;
      }
      if (k >= reference.size() || mine[k].path != reference[k].path) {
        d.error(mine[k].mark, mine[k].path, fmt::format("not in {}: the shards are not one study", first.file));
        break;
      }
      if (mine[k].text != reference[k].text) {
        d.error(mine[k].mark, mine[k].path,
                fmt::format("'{}' here, '{}' in {}: the shards are not one study", mine[k].text, reference[k].text,
                            first.file));
        break;
      }
    }
    if (shards[i].slice.total != first.slice.total) {
      d.error(shards[i].runs_mark, "runs.total",
              fmt::format("{} here, {} in {}", shards[i].slice.total, first.slice.total, first.file));
    }
  }
}

// The shards in run order; their ranges must tile [0, total): no hole, no overlap.
std::vector<Shard*> tiled_order(std::vector<Shard>& shards, Diagnostics& d) {
  std::vector<Shard*> order;
  for (auto& s : shards) order.push_back(&s);
  std::stable_sort(order.begin(), order.end(), [](const Shard* a, const Shard* b) {
    return a->slice.begin != b->slice.begin ? a->slice.begin < b->slice.begin : a->slice.end < b->slice.end;
  });
  const long total = shards.front().slice.total;
  long covered = 0;
  const Shard* previous = nullptr;
  for (const Shard* s : order) {
    if (s->slice.begin > covered) {
      d.error(
          s->runs_mark, "runs",
          fmt::format("no shard has {} (the study has runs 0 to {}, this shard {})",
                      run_range(covered, s->slice.begin - 1), total - 1, run_range(s->slice.begin, s->slice.end - 1)));
    } else if (s->slice.begin < covered && s->slice.end > s->slice.begin) {
      d.error(s->runs_mark, "runs",
              fmt::format("{} of this shard also in {}", run_range(s->slice.begin, std::min(covered, s->slice.end) - 1),
                          previous->file));
    }
    if (s->slice.end > covered) {
      covered = s->slice.end;
      previous = s;
    }
  }
  if (covered < total) {
    d.error(order.back()->runs_mark, "runs",
            fmt::format("no shard has {} (the study has runs 0 to {}, the last shard given ends at {})",
                        run_range(covered, total - 1), total - 1, covered - 1));
  }
  return order;
}

// The merged table, the files reduced from it and the study (as the first shard wrote it, so that
// the file equals the unsharded run's, with the whole range) into `out_dir`.
void write_merged(const MergedStudy& merged, const Shard& first, const std::string& out_dir) {
  fs::create_directories(out_dir);
  write_file_atomically((fs::path(out_dir) / merged.study_kind->table).string(), merged.table);
  for (const ReducedFile& f : merged.reduced) write_file_atomically((fs::path(out_dir) / f.name).string(), f.text);
  const std::size_t runs_at = first.text.rfind("\nruns:\n");
  const ShardSlice whole = shard_slice(1, 1, merged.total);
  write_file_atomically((fs::path(out_dir) / kShardFileName).string(),
                        runs_at == std::string::npos ? shard_file_text(first.study.yaml(), whole)
                                                     : first.text.substr(0, runs_at + 1) + shard_runs_block(whole));
}

}  // namespace

MergedStudy merge_shards(const std::vector<std::string>& dirs, const std::string& out_dir, const StudyKinds& kinds) {
  Diagnostics d;
  if (dirs.empty()) {
    d.error(at("mvdc merge"), "", "no shard folders given");
    d.throw_if_any();
  }
  std::vector<Shard> shards = read_shards(dirs, out_dir, kinds, d);
  d.throw_if_any();
  check_one_study(shards, d);
  d.throw_if_any();
  const std::vector<Shard*> order = tiled_order(shards, d);
  d.throw_if_any();
  const Shard& first = shards.front();
  const long total = first.slice.total;
  MergedStudy merged;
  merged.kind = first.study.find("kind")->text();
  merged.study_kind = find_study_kind(kinds, merged.kind);
  const StudyKind& kind = *merged.study_kind;
  if (kind.check_study) {
    kind.check_study(first.study, total, d);
    d.throw_if_any();
  }

  // each table holds its rows
  merged.study = first.study;
  merged.total = total;
  for (Shard* s : order) check_table(*s, kind, d);
  d.throw_if_any();
  for (const Shard* s : order) merged.table += s->table;

  // the files the kind reduces from the whole table
  if (kind.reduce) merged.reduced = kind.reduce(merged.study, merged.table);

  // all checked: write
  write_merged(merged, first, out_dir);
  return merged;
}

}  // namespace mvdc::sim
