#include "studies/sweep_plan.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "scenario/expectations.h"
#include "scenario/overrides.h"
#include "studies/distribution.h"

namespace mvdc::sim {

namespace {

ConfigError argument_error(const std::string& flag, const std::string& argument, const std::string& message) {
  return ConfigError({Diagnostic{
      SourceMark{std::make_shared<const std::string>(argument.empty() ? flag : flag + " " + argument), 1, 1}, "",
      message}});
}

// The study's values as overrides, each --param value and --dist choice parsed once (when a run of
// this shard first takes it) and a drawn number written as the scalar it is; a bad one is reported
// as a run's load reported it, every message once in run order (throw_if_any).
class StudyValues {
 public:
  explicit StudyValues(const SweepOptions& o) : o_(o), params_(o.params.size()), choices_(o.dists.size()) {}

  // --param number p at `value` (one of its values)
  void add_param(std::size_t p, const std::string& value, std::vector<Override>& out) {
    auto it = params_[p].find(value);
    if (it == params_[p].end()) {
      std::optional<Override> parsed =
          attempt([&] { return parse_override(o_.params[p].path, value, o_.params[p].shown()); });
      if (!parsed) return;
      it = params_[p].emplace(value, std::move(*parsed)).first;
    }
    out.push_back(it->second);
  }

  // --dist number d's draw `value` for `sample`, named by its --dist and sample in messages
  void add_draw(std::size_t d, long sample, const std::string& value, std::vector<Override>& out) {
    const Distribution& dist = o_.dists[d];
    const std::string shown = fmt::format("--dist {} sample {} ({}={})", dist.text, sample, dist.path, value);
    if (dist.kind != Distribution::Kind::kChoice) {
      // a number drawn: its shortest exact decimal as a scalar, as the YAML of that text would be
      if (auto o = attempt([&] { return make_override(dist.path, YAML::Node(value), shown); })) out.push_back(*o);
      return;
    }
    auto it = choices_[d].find(value);
    if (it == choices_[d].end()) {
      std::optional<Override> parsed = attempt([&] { return parse_override(dist.path, value, shown); });
      if (!parsed) return;
      it = choices_[d].emplace(value, std::move(*parsed)).first;
    }
    out.push_back(it->second);
    out.back().mark.file = std::make_shared<const std::string>(shown);  // this run's sample
  }

  void throw_if_any() const {
    if (!errors_.empty()) throw ConfigError(errors_);
  }

 private:
  template <typename Build>
  std::optional<Override> attempt(Build build) {
    try {
      return build();
    } catch (const ConfigError& e) {
      for (const Diagnostic& diag : e.diagnostics()) {
        const std::string text = diag.to_string();
        if (std::none_of(errors_.begin(), errors_.end(), [&](const Diagnostic& x) { return x.to_string() == text; }))
          errors_.push_back(diag);
      }
      return std::nullopt;
    }
  }

  const SweepOptions& o_;
  std::vector<std::map<std::string, Override>> params_, choices_;  // parsed, by value text
  std::vector<Diagnostic> errors_;
};

}  // namespace

// the flags that must go together, checked before anything is loaded
void check_sweep_options(const SweepOptions& o) {
  if (o.samples > 0 && o.dists.empty())
    throw argument_error("--sample", std::to_string(o.samples), "needs at least one --dist PATH=NAME(ARGS)");
  if (o.samples <= 0 && !o.dists.empty())
    throw argument_error("--dist", o.dists.front().text, "needs --sample N (the number of draws)");
  if (o.params.empty() && o.samples <= 0)
    throw argument_error("--param", "", "a sweep needs --param PATH=v1,v2,... or --sample N with --dist");
  for (const auto& d : o.dists) {
    for (const auto& p : o.params) {
      if (p.path == d.path) throw argument_error("--dist", d.text, fmt::format("{} is also a --param", d.path));
    }
  }
  if (o.criterion) {
    Diagnostics d;
    o.criterion->check_names(ExpressionNames{summary_metric_names(), "metric", std::nullopt}, d);
    o.criterion->check_is_condition(d);
    d.throw_if_any();
  }
}

// the grid, refused before anything is loaded when this shard would hold too many runs
SweepGrid sweep_grid(const SweepOptions& o, std::size_t case_count) {
  std::vector<long> sizes = {static_cast<long>(case_count)};
  for (const auto& p : o.params) sizes.push_back(static_cast<long>(p.values.size()));
  sizes.push_back(std::max(1L, o.samples));
  SweepGrid g;
  try {
    g.points = studies::Grid(sizes, kMaxSweepRuns, o.shards);
  } catch (const studies::GridTooLarge& e) {
    const double total_size = e.points();
    std::string flags;
    for (const auto& p : o.params) flags += fmt::format("{}{} values", flags.empty() ? "" : " x ", p.values.size());
    if (o.samples > 0) flags += fmt::format("{}{} samples", flags.empty() ? "" : " x ", o.samples);
    throw ConfigError({Diagnostic{
        SourceMark{std::make_shared<const std::string>(o.params.empty() ? "--sample" : "--param"), 0, 0}, "",
        fmt::format("{} case{} x {} = {:.4g} runs, {:.4g} in this shard; a sweep runs at most {} per shard "
                    "(every run is loaded and validated before the first starts): split it with --shard K/N",
                    case_count, case_count == 1 ? "" : "s", flags, total_size, total_size / o.shards, kMaxSweepRuns)}});
  }
  const long total = g.points.size();
  if (o.shards > total) {
    throw argument_error("--shard", fmt::format("{}/{}", o.shard, o.shards),
                         fmt::format("the study has {} runs: at most {} shards", total, total));
  }
  g.slice = shard_slice(o.shard, o.shards, total);
  return g;
}

SweepPlan plan_runs(const SweepOptions& o, const std::vector<std::string>& cases, const SweepGrid& g) {
  SweepPlan plan;
  StudyValues parsed(o);
  for (long index = g.slice.begin; index < g.slice.end; ++index) {
    SweepRun run;
    run.index = index;
    const std::vector<long> at = g.points.at(index);  // case, each param's value, sample
    run.case_name = cases[static_cast<std::size_t>(at.front())];
    ScenarioOptions so = o.scenario;
    so.cases = {run.case_name};
    if (o.samples > 0) run.sample = at.back();
    std::vector<std::string> values(o.params.size());
    for (std::size_t p = 0; p < o.params.size(); ++p)
      values[p] = o.params[p].values[static_cast<std::size_t>(at[p + 1])];
    // the draws first (as --set would apply them), each shown as its --dist and sample in messages
    for (std::size_t d = 0; d < o.dists.size(); ++d) {
      run.draws.push_back(draw(o.dists[d], o.seed, static_cast<std::uint64_t>(run.sample), d));
      parsed.add_draw(d, run.sample, run.draws.back(), so.params);
    }
    for (std::size_t p = 0; p < o.params.size(); ++p) parsed.add_param(p, values[p], so.params);
    run.values = values;
    plan.runs.push_back(std::move(run));
    plan.options.push_back(std::move(so));
  }
  parsed.throw_if_any();
  return plan;
}

SweepParam parse_sweep_param(const std::string& argument) {
  const std::size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == argument.size()) {
    throw argument_error("--param", argument,
                         "expected PATH=v1,v2,... e.g. controller.nodes.admittance.damping_ratio=1,2,3");
  }
  SweepParam p;
  p.given = argument;
  p.path = argument.substr(0, eq);
  std::string current;
  int depth = 0;
  for (char c : argument.substr(eq + 1)) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      p.values.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  p.values.push_back(current);
  for (const auto& v : p.values) {
    if (v.empty()) throw argument_error("--param", argument, "empty value in the list");
  }
  return p;
}

std::string SweepParam::shown() const {
  if (!given.empty()) return "--param " + given;
  std::string out = "--param " + path + "=";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? "," : "") + values[i];
  return out;
}

std::pair<int, int> parse_shard(const std::string& argument) {
  int k = 0, n = 0;
  char extra = 0;
  if (std::sscanf(argument.c_str(), "%d/%d%c", &k, &n, &extra) != 2 || n < 1 || k < 1 || k > n) {
    throw argument_error("--shard", argument, "expected K/N with 1 <= K <= N, e.g. 2/4");
  }
  return {k, n};
}

}  // namespace mvdc::sim
