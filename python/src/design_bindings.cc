// mvdc.design: `mvdc design SPEC` (design/design_study.h) with the GIL released and Ctrl-C
// stopping it. python/mvdc/design.py shapes the rows into candidates.csv's columns.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include "design/design_spec.h"
#include "design/design_study.h"
#include "design/design_table.h"
#include "python/src/bindings.h"
#include "python/src/interruptible.h"
#include "scenario/expectations.h"
#include "studies/pass_rate.h"
#include "studies/sweep.h"

namespace py = pybind11;

namespace mvdc::python {

namespace {

// One candidate: (point, values, stage, analysis, metrics, objective, nominal_pass, samples,
// [(passed, wilson_low, wilson_high)], failed_requirement (-1: none), note)
py::tuple candidate_tuple(const design::Candidate& c) {
  py::list passed;
  for (long k : c.passed) {
    const sim::WilsonInterval w = c.samples > 0 ? sim::wilson_interval(k, c.samples) : sim::WilsonInterval{};
    passed.append(py::make_tuple(k, w.low, w.high));
  }
  return py::make_tuple(c.point, c.values, std::string(design::stage_name(c.stage)), c.analysis, c.metrics, c.objective,
                        c.nominal_pass, c.samples, passed, c.failed_requirement, c.note);
}

}  // namespace

void bind_design(py::module_& m) {
  m.def(
      "_design",
      [](const std::string& spec_path, const std::string& out, int jobs, std::uint64_t seed, const std::string& shard) {
        if (jobs < 1) throw py::value_error(fmt::format("design: jobs must be at least 1, found {}", jobs));
        // "K/N" as --shard (ConfigError for a bad one); empty: the whole grid
        const std::pair<int, int> slice = shard.empty() ? std::pair<int, int>{1, 1} : sim::parse_shard(shard);
        std::vector<Diagnostic> warnings;
        design::DesignSpec spec;
        // the spec is read on the worker too: loading its scenario can take a while
        const design::DesignResult r = run_interruptible([&](const std::atomic<bool>* cancel) {
          spec = design::load_design_spec(spec_path, &warnings);
          design::DesignOptions o;
          o.jobs = jobs;
          o.seed = seed;
          o.shard = slice.first;
          o.shards = slice.second;
          o.out_dir = out;
          o.progress = false;
          o.cancel = cancel;
          return design::run_design(spec, o);
        });
        py::dict d;
        std::vector<std::string> parameters, requirements;
        std::vector<double> probabilities;
        for (const auto& p : spec.parameters) parameters.push_back(p.name);
        for (const auto& q : spec.requirements) {
          requirements.push_back(q.name);
          probabilities.push_back(q.probability);
        }
        std::vector<std::string> warning_texts;
        for (const auto& w : warnings) warning_texts.push_back(w.to_string());
        py::list candidates;
        for (const auto& c : r.candidates) candidates.append(candidate_tuple(c));
        d["parameters"] = parameters;
        d["requirements"] = requirements;
        d["probabilities"] = probabilities;
        d["columns"] = design::candidates_columns(spec);
        d["analysis_names"] = sim::analysis_metric_names();
        d["metric_names"] = sim::summary_metric_names();
        d["candidates"] = candidates;
        d["finished"] = r.finished;
        d["chosen"] = r.chosen;
        d["design_yaml"] = r.design_yaml;
        d["report"] = r.report;
        d["runs"] = r.runs;
        d["analyses"] = r.analyses;
        d["core_seconds"] = r.core_seconds;
        d["warnings"] = warning_texts;
        return d;
      },
      py::arg("spec"), py::arg("out"), py::arg("jobs"), py::arg("seed"), py::arg("shard"));
}

}  // namespace mvdc::python
