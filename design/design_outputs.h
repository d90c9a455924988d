// The finished design's files (docs/design.md): design.yaml (the scenario with the chosen values,
// the requirements as `expect:`), report.md and pareto.png. Each depends only on the spec, the
// seed and the candidates table, so a merge of shards writes the bytes one machine writes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "design/design_spec.h"
#include "design/design_study.h"
#include "framework/expression.h"

namespace mvdc::design {

/// The chosen point and its baseline on common samples 0..samples-1.
struct Comparison {
  long samples = 0;
  std::vector<long> chosen_passed, baseline_passed;  ///< per requirement
  long baseline_ok = 0;                              ///< samples where the baseline meets every requirement
  long both_measured = 0;                            ///< of those, where both objectives have a value
  double chosen_mean = 0.0, baseline_mean = 0.0;     ///< mean objective over those
};

struct FinishedDesign {
  const DesignSpec* spec = nullptr;
  std::uint64_t seed = 1;
  const std::vector<Candidate>* candidates = nullptr;  ///< the whole grid, in point order
  long chosen = -1;
  std::optional<Candidate> baseline;     ///< the baseline at the nominal conditions (not certified)
  std::optional<Comparison> comparison;  ///< with a chosen point and a baseline
  long runs = 0, analyses = 0;           ///< deterministic counts, the comparison included
};

/// `condition` with every name of a parameter or condition (outside windows) replaced by its value.
std::string condition_at(const Expression& condition, const DesignSpec& spec, const std::vector<std::string>& values,
                         const std::vector<std::string>& conditions);

/// design.yaml: a header comment, then `effective_yaml` (the designed case at the chosen values and
/// the nominal conditions) with `expect:` replaced by the requirements at those values.
std::string design_yaml(const FinishedDesign& design, const std::string& effective_yaml);

/// report.md.
std::string design_report(const FinishedDesign& design);

/// pareto.png: nominal delay margin (ms) against the objective, points by stage, the chosen and
/// the baseline marked. False with why in `note` (gnuplot missing, no point to draw).
bool draw_pareto(const FinishedDesign& design, const std::string& png, std::string& note);

}  // namespace mvdc::design
