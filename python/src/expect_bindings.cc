// mvdc.test: a scenario's `expect:` conditions checked against its runs, as `mvdc test` checks them
// (expect/case_check.h), with the GIL released while the cases run.
#include <algorithm>
#include <memory>

#include <pybind11/stl.h>

#include "expect/case_check.h"
#include "framework/diagnostics.h"
#include "python/src/bindings.h"
#include "python/src/interruptible.h"
#include "scenario/scenario.h"

namespace py = pybind11;

namespace mvdc::python {

void bind_expect(py::module_& m) {
  m.def(
      "_test",
      [](const std::string& scenario, const std::vector<std::string>& cases, const std::vector<std::string>& sets) {
        auto loaded = sim::load_scenario(
            scenario, sim::ScenarioOptions{parse_set_arguments(sets), cases});  // every error before any run
        Diagnostics windows;  // a window must lie inside the run it reads
        for (const auto& c : loaded)
          for (const auto& e : c.expectations) e.expression.check_windows(c.duration, windows);
        windows.throw_if_any();
        if (std::none_of(loaded.begin(), loaded.end(),
                         [](const sim::ScenarioCase& c) { return !c.expectations.empty(); }))
          throw ConfigError(
              {Diagnostic{SourceMark{std::make_shared<const std::string>(scenario), 0, 0}, "expect",
                          "nothing to test: no selected case has an expectation (add an `expect:` list)"}});
        const std::vector<expect::CaseResult> results = run_interruptible([&](const std::atomic<bool>* cancel) {
          std::vector<expect::CaseResult> out;
          for (const auto& c : loaded) {
            if (c.expectations.empty()) continue;  // as mvdc test: a case without expectations is not run
            out.push_back(expect::check_case(c, cancel));
            if (out.back().cancelled) break;
          }
          return out;
        });
        py::list out;
        for (const expect::CaseResult& r : results) {
          py::list expectations;
          for (const expect::ExpectationResult& e : r.expectations) {
            py::dict d;
            d["expression"] = e.expression;
            d["where"] = e.where;
            d["passed"] = e.pass;
            d["measured"] = e.measured;
            expectations.append(d);
          }
          py::dict d;
          d["case"] = r.case_name;
          d["expectations"] = expectations;
          d["run_error"] = r.run_error;
          out.append(d);
        }
        return out;
      },
      py::arg("scenario"), py::arg("cases"), py::arg("sets"));
}

}  // namespace mvdc::python
