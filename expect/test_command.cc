#include "expect/test_command.h"

#include <algorithm>

#include <fmt/format.h>

#include "expect/case_check.h"
#include "expect/junit_report.h"
#include "framework/diagnostics.h"
#include "runner/atomic_file.h"
#include "scenario/scenario.h"
#include "studies/ordered_jobs.h"

namespace mvdc::expect {

namespace {

// every selected case of every scenario, loaded and validated; all errors at once
std::vector<sim::ScenarioCase> load_all(const TestCommand& command) {
  std::vector<Diagnostic> errors;
  std::vector<sim::ScenarioCase> out;
  std::vector<std::string> found_cases;
  std::vector<std::string> all_cases;
  const std::vector<Override> sets = parse_set_arguments(command.sets);
  for (const std::string& file : command.scenarios) {
    try {
      sim::ScenarioOptions options;
      options.sets = sets;
      const std::vector<std::string> names = sim::scenario_case_names(file);
      for (const auto& n : names)
        if (std::find(all_cases.begin(), all_cases.end(), n) == all_cases.end()) all_cases.push_back(n);
      for (const std::string& wanted : command.cases) {
        if (std::find(names.begin(), names.end(), wanted) == names.end()) continue;
        options.cases.push_back(wanted);
        found_cases.push_back(wanted);
      }
      if (!command.cases.empty() && options.cases.empty()) continue;  // none of the wanted cases here
      for (auto& c : sim::load_scenario(file, options)) out.push_back(std::move(c));
    } catch (const ConfigError& e) {
      errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  for (const std::string& wanted : command.cases) {
    if (std::find(found_cases.begin(), found_cases.end(), wanted) == found_cases.end() && errors.empty())
      errors.push_back({SourceMark{std::make_shared<const std::string>("--case " + wanted), 0, 0}, "",
                        fmt::format("no scenario has a case '{}'; cases: {}", wanted, join_names(all_cases))});
  }
  // a window must lie inside the run it reads (each message once: cases share expectations)
  Diagnostics windows;
  for (const auto& c : out)
    for (const auto& e : c.expectations) e.expression.check_windows(c.duration, windows);
  for (const auto& diag : windows.list()) {
    const auto same = [&](const Diagnostic& other) { return other.to_string() == diag.to_string(); };
    if (std::none_of(errors.begin(), errors.end(), same)) errors.push_back(diag);
  }
  if (errors.empty() &&
      std::none_of(out.begin(), out.end(), [](const sim::ScenarioCase& c) { return !c.expectations.empty(); }))
    errors.push_back({SourceMark{std::make_shared<const std::string>(join_names(command.scenarios)), 0, 0}, "expect",
                      "nothing to test: no selected case has an expectation (add an `expect:` list)"});
  if (!errors.empty()) throw ConfigError(std::move(errors));
  return out;
}

std::string result_line(const CaseResult& c, const ExpectationResult& e) {
  return fmt::format("{} {} [{}] {}: {}\n", e.pass ? "PASS" : "FAIL", e.where, c.case_name, e.expression, e.measured);
}

}  // namespace

int run_test_command(const TestCommand& command, const std::atomic<bool>* cancel, std::FILE* out) {
  std::vector<sim::ScenarioCase> all = load_all(command);
  // cases without expectations are not run
  std::vector<const sim::ScenarioCase*> jobs;
  for (const auto& c : all)
    if (!c.expectations.empty()) jobs.push_back(&c);

  // run on a pool; print each case's lines in order as soon as every earlier case has finished
  std::vector<CaseResult> results(jobs.size());
  int passed = 0, failed = 0;
  sim::run_ordered(
      jobs.size(), command.jobs, [&](std::size_t k) { results[k] = check_case(*jobs[k], cancel); },
      [&](std::size_t k) {
        const CaseResult& c = results[k];
        if (c.cancelled) return;
        for (const auto& e : c.expectations) {
          std::fputs(result_line(c, e).c_str(), out);
          ++(e.pass ? passed : failed);
        }
        std::fflush(out);
      },
      cancel);

  if (cancel && cancel->load()) {
    std::fprintf(out, "interrupted: %d passed, %d failed before the interrupt\n", passed, failed);
    return 130;
  }
  if (!command.junit.empty()) sim::write_file_atomically(command.junit, junit_xml(results));
  std::fprintf(out, "%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace mvdc::expect
