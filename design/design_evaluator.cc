#include "design/design_evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "scenario/expectations.h"
#include "studies/distribution.h"
#include "studies/pass_rate.h"

namespace mvdc::design {

namespace {

bool reads_metric(const Expression& e) {
  const auto names = sim::summary_metric_names();
  return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return e.reads_value(n); });
}

// the parameters' and conditions' own names as values
void set_names(const DesignSpec& spec, const std::vector<std::string>& values,
               const std::vector<std::string>& conditions, expect::RunValues& out) {
  for (std::size_t p = 0; p < spec.parameters.size(); ++p) out.set(spec.parameters[p].name, named_value(values[p]));
  for (std::size_t i = 0; i < spec.conditions.size(); ++i) out.set(spec.conditions[i].name, named_value(conditions[i]));
}

double objective_of(const DesignSpec& spec, const expect::CaseEvaluation& e, std::string* why) {
  if (!e.run_error.empty()) {
    if (why) *why = e.run_error;
    return std::nan("");
  }
  if (!e.analysis_error.empty() && expect::reads_analysis(spec.objective.expression)) {
    if (why) *why = e.analysis_error;
    return std::nan("");
  }
  try {
    const double v = spec.objective.expression.evaluate(e.values);
    if (!std::isfinite(v) && why) *why = fmt::format("the objective {} is {}", spec.objective.expression.text(), v);
    return std::isfinite(v) ? v : std::nan("");
  } catch (const ExpressionError& error) {
    if (why) *why = fmt::format("the objective: {}", error.what());
    return std::nan("");
  }
}

}  // namespace

sim::ScenarioCase load_point(sim::ScenarioSource& source, const DesignSpec& spec,
                             const std::vector<std::string>& values, const std::vector<std::string>& conditions,
                             const std::string& label) {
  sim::ScenarioOptions options;
  options.sets = spec.sets;
  if (!spec.case_name.empty()) options.cases = {spec.case_name};
  // a value that does not parse is reported with the load's errors, as the load finds them without it
  std::vector<Diagnostic> errors;
  auto add = [&](const std::string& path, const std::string& value, const std::string& shown_as) {
    try {
      options.params.push_back(parse_override(path, value, shown_as));
    } catch (const ConfigError& e) {
      errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  };
  for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
    for (const std::string& path : spec.parameters[p].paths)
      add(path, values[p],
          fmt::format("{} parameters.{} = {} ({}={})", spec.file, spec.parameters[p].name, values[p], path, values[p]));
  }
  for (std::size_t i = 0; i < spec.conditions.size(); ++i) {
    const std::string& path = spec.conditions[i].distribution.path;
    add(path, conditions[i],
        fmt::format("{} conditions.{} {} ({}={})", spec.file, spec.conditions[i].name, label, path, conditions[i]));
  }
  try {
    std::vector<sim::ScenarioCase> cases = source.load(options);
    if (errors.empty()) return std::move(cases.front());
  } catch (const ConfigError& e) {
    errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
  }
  throw ConfigError(std::move(errors));
}

StudyPlan make_plan(const DesignSpec& spec, std::uint64_t seed) {
  StudyPlan plan;
  plan.spec = &spec;
  plan.seed = seed;
  plan.grid = design_grid(spec);
  for (const DesignRequirement& r : spec.requirements) {
    plan.screened.push_back(r.condition.windows().empty() && !reads_metric(r.condition));
    plan.sample_analysis = plan.sample_analysis || expect::reads_analysis(r.condition);
    plan.keep_trace = plan.keep_trace || !r.condition.windows().empty();
  }
  plan.objective_analysis = expect::reads_analysis(spec.objective.expression);
  plan.keep_trace = plan.keep_trace || !spec.objective.expression.windows().empty();
  return plan;
}

sim::ScenarioSource SourcePool::take() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!free_.empty()) {
      sim::ScenarioSource s = std::move(free_.back());
      free_.pop_back();
      return s;
    }
  }
  return sim::ScenarioSource(path_);
}

void SourcePool::give_back(sim::ScenarioSource source) {
  std::lock_guard<std::mutex> lock(mutex_);
  free_.push_back(std::move(source));
}

std::vector<std::string> nominal_conditions(const DesignSpec& spec) {
  std::vector<std::string> out;
  for (const DesignCondition& c : spec.conditions) out.push_back(c.nominal);
  return out;
}

std::vector<std::string> sample_conditions(const DesignSpec& spec, std::uint64_t seed, long sample) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < spec.conditions.size(); ++i)
    out.push_back(sim::draw(spec.conditions[i].distribution, seed, static_cast<std::uint64_t>(sample), i));
  return out;
}

double named_value(const std::string& text) {
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() ? v : std::nan("");
}

void check_loads(const StudyPlan& plan, SourcePool& pool, const std::vector<std::string>& values, long samples) {
  const DesignSpec& spec = *plan.spec;
  PooledSource source(pool);
  std::vector<Diagnostic> errors;
  auto load = [&](const std::vector<std::string>& conditions, const std::string& label) {
    try {
      load_point(source.get(), spec, values, conditions, label);
    } catch (const ConfigError& e) {
      for (const Diagnostic& d : e.diagnostics()) {
        const std::string text = d.to_string();
        if (std::none_of(errors.begin(), errors.end(), [&](const Diagnostic& x) { return x.to_string() == text; }))
          errors.push_back(d);
      }
    }
  };
  load(nominal_conditions(spec), "nominal");
  for (long s = 0; s < samples && !spec.conditions.empty(); ++s)
    load(sample_conditions(spec, plan.seed, s), fmt::format("sample {}", s));
  if (!errors.empty()) throw ConfigError(std::move(errors));
}

bool evaluate_nominal(const StudyPlan& plan, SourcePool& pool, long point, const std::vector<std::string>& values,
                      const std::atomic<bool>* cancel, StudyCounters& counters, Candidate& out, bool& to_certify) {
  to_certify = false;
  const DesignSpec& spec = *plan.spec;
  const std::size_t requirements = spec.requirements.size();
  out = Candidate{};
  out.point = point;
  out.values = values;
  out.analysis.assign(sim::analysis_metric_names().size(), std::nan(""));
  out.metrics.assign(sim::summary_metric_names().size(), std::nan(""));
  out.objective = std::nan("");
  out.nominal_pass.assign(requirements, -1);
  out.passed.assign(requirements, 0);

  PooledSource source(pool);
  const std::vector<std::string> nominal = nominal_conditions(spec);
  const sim::ScenarioCase c = load_point(source.get(), spec, values, nominal, "nominal");
  expect::CaseEvaluation evaluation;
  set_names(spec, values, nominal, evaluation.values);

  // 1. screen: the analysis at the nominal conditions
  out.stage = Stage::kScreenedOut;
  expect::analyse_for_conditions(c, evaluation);
  ++counters.analyses;
  const auto analysis_names = sim::analysis_metric_names();
  for (std::size_t k = 0; k < analysis_names.size(); ++k) out.analysis[k] = evaluation.values.get(analysis_names[k]);
  if (!evaluation.analysis_error.empty()) out.note = evaluation.analysis_error;
  for (std::size_t r = 0; r < requirements; ++r) {
    if (!plan.screened[r]) continue;
    const ExpressionOutcome o = expect::judge_condition(spec.requirements[r].condition, evaluation);
    out.nominal_pass[r] = o.pass ? 1 : 0;
    if (!o.pass && out.failed_requirement < 0) {
      out.failed_requirement = static_cast<int>(r);
      out.note = o.measured;
    }
  }
  if (out.failed_requirement >= 0) return true;

  // 2. nominal: one run, every requirement, the objective
  out.stage = Stage::kNominalFailed;
  if (!expect::run_for_conditions(c, plan.keep_trace, cancel, evaluation)) return false;
  ++counters.runs;
  const auto metric_names = sim::summary_metric_names();
  for (std::size_t k = 0; k < metric_names.size(); ++k) out.metrics[k] = evaluation.values.get(metric_names[k]);
  for (std::size_t r = 0; r < requirements; ++r) {
    const ExpressionOutcome o = expect::judge_condition(spec.requirements[r].condition, evaluation);
    out.nominal_pass[r] = o.pass ? 1 : 0;
    if (!o.pass && out.failed_requirement < 0) {
      out.failed_requirement = static_cast<int>(r);
      out.note = o.measured;
    }
  }
  std::string why;
  out.objective = objective_of(spec, evaluation, &why);
  if (out.failed_requirement >= 0) return true;
  if (std::isnan(out.objective)) {
    out.note = why.empty() ? "the objective has no value" : why;
    return true;
  }
  out.note = evaluation.analysis_error;
  out.stage = Stage::kUndecided;  // certification decides
  to_certify = true;
  return true;
}

bool add_batch(const DesignSpec& spec, const std::vector<SampleOutcome>& batch, Candidate& out) {
  const std::size_t requirements = spec.requirements.size();
  for (const SampleOutcome& sample : batch)
    for (std::size_t r = 0; r < requirements; ++r) out.passed[r] += sample.pass[r] ? 1 : 0;
  out.samples += static_cast<long>(batch.size());
  bool certified = true;
  int failed = -1;
  for (std::size_t r = 0; r < requirements; ++r) {
    const sim::WilsonInterval w = sim::wilson_interval(out.passed[r], out.samples);
    const double p = spec.requirements[r].probability;
    if (w.low < p) certified = false;
    if (w.high < p && failed < 0) failed = static_cast<int>(r);
  }
  if (certified) {
    out.stage = Stage::kCertified;
    return true;
  }
  if (failed >= 0) {
    out.stage = Stage::kRejected;
    out.failed_requirement = failed;
    return true;
  }
  if (out.samples < spec.max_samples) return false;
  out.stage = Stage::kUndecided;
  for (std::size_t r = 0; r < requirements; ++r) {
    const sim::WilsonInterval w = sim::wilson_interval(out.passed[r], out.samples);
    if (w.low < spec.requirements[r].probability) {
      out.note =
          fmt::format("requirement {}: after {} samples its Wilson 95 % interval [{:.4g}, {:.4g}] still contains {}",
                      r + 1, out.samples, w.low, w.high, spec.requirements[r].probability);
      break;
    }
  }
  return true;
}

long next_batch(const DesignSpec& spec, const Candidate& c) {
  return std::min(std::max(1L, spec.batch), spec.max_samples - c.samples);
}

std::optional<SampleOutcome> evaluate_sample(const StudyPlan& plan, sim::ScenarioSource& source,
                                             const std::vector<std::string>& values, long sample, bool objective,
                                             const std::atomic<bool>* cancel, StudyCounters& counters) {
  const DesignSpec& spec = *plan.spec;
  const std::vector<std::string> conditions = sample_conditions(spec, plan.seed, sample);
  const sim::ScenarioCase c = load_point(source, spec, values, conditions, fmt::format("sample {}", sample));
  expect::CaseEvaluation evaluation;
  set_names(spec, values, conditions, evaluation.values);
  if (plan.sample_analysis || (objective && plan.objective_analysis)) {
    expect::analyse_for_conditions(c, evaluation);
    ++counters.analyses;
  }
  if (!expect::run_for_conditions(c, plan.keep_trace, cancel, evaluation)) return std::nullopt;
  ++counters.runs;
  SampleOutcome out;
  for (const DesignRequirement& r : spec.requirements)
    out.pass.push_back(expect::judge_condition(r.condition, evaluation).pass);
  out.objective = objective ? objective_of(spec, evaluation, nullptr) : std::nan("");
  return out;
}

}  // namespace mvdc::design
