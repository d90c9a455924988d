#include "expect/junit_report.h"

#include <filesystem>
#include <map>

#include <fmt/format.h>

namespace mvdc::expect {

namespace {

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

struct Suite {
  std::vector<const CaseResult*> cases;
  int tests = 0, failures = 0;
  double seconds = 0.0;
};

}  // namespace

std::string junit_xml(const std::vector<CaseResult>& results) {
  // suites in the order their scenario first appears
  std::vector<std::string> order;
  std::map<std::string, Suite> suites;
  int tests = 0, failures = 0;
  double seconds = 0.0;
  for (const CaseResult& r : results) {
    if (!suites.count(r.scenario)) order.push_back(r.scenario);
    Suite& s = suites[r.scenario];
    s.cases.push_back(&r);
    s.seconds += r.seconds;
    for (const auto& e : r.expectations) {
      ++s.tests;
      if (!e.pass) ++s.failures;
    }
  }
  for (const auto& [name, s] : suites) {
    tests += s.tests;
    failures += s.failures;
    seconds += s.seconds;
  }
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format("<testsuites name=\"mvdc test\" tests=\"{}\" failures=\"{}\" errors=\"0\" time=\"{:.3f}\">\n",
                     tests, failures, seconds);
  for (const std::string& scenario : order) {
    const Suite& s = suites[scenario];
    const std::string stem = std::filesystem::path(scenario).stem().string();
    out += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" time=\"{:.3f}\">\n",
                       xml_escape(scenario), s.tests, s.failures, s.seconds);
    for (const CaseResult* c : s.cases) {
      for (const auto& e : c->expectations) {
        const std::string head =
            fmt::format("    <testcase classname=\"{}\" name=\"{}\" file=\"{}\"", xml_escape(stem + "." + c->case_name),
                        xml_escape(e.expression), xml_escape(e.where));
        if (e.pass) {
          out += head + ">\n      <system-out>" + xml_escape(e.measured) + "</system-out>\n    </testcase>\n";
        } else {
          out += head + ">\n      <failure message=\"" + xml_escape(e.measured) + "\">" + xml_escape(e.where) + ": " +
                 xml_escape(e.expression) + ": " + xml_escape(e.measured) + "</failure>\n    </testcase>\n";
        }
      }
    }
    out += "  </testsuite>\n";
  }
  return out + "</testsuites>\n";
}

}  // namespace mvdc::expect
