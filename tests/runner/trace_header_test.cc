// trace.csv opens in PlotJuggler as it is (docs/viewer.md): its header is plain names, `t` first,
// each name once, no units or spaces, for every case of every shipped scenario.
#include <filesystem>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include "runner/runner.h"
#include "scenario/scenario.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;

TEST(TraceHeader, IsPlainNamesWithTimeFirstInEveryShippedScenario) {
  const std::regex plain("[A-Za-z0-9_]+(\\.[A-Za-z0-9_]+)*");
  int scenarios = 0, cases = 0;
  for (const char* folder : {"graphs/tasks", "graphs/paper"}) {
    for (const auto& entry : fs::directory_iterator(mvdc::test::source_path(folder))) {
      if (entry.path().extension() != ".yaml") continue;
      ++scenarios;
      for (const auto& c : mvdc::sim::load_scenario(entry.path().string(), {})) {
        ++cases;
        const std::vector<std::string> columns = mvdc::sim::trace_columns(c);
        const std::string where = entry.path().filename().string() + " case " + c.name;
        ASSERT_FALSE(columns.empty()) << where;
        EXPECT_EQ(columns.front(), "t") << where;
        EXPECT_EQ(std::set<std::string>(columns.begin(), columns.end()).size(), columns.size())
            << where << ": a name twice";
        for (const auto& name : columns) EXPECT_TRUE(std::regex_match(name, plain)) << where << ": '" << name << "'";
      }
    }
  }
  EXPECT_GE(scenarios, 18);  // the shipped tasks and paper scenarios
  EXPECT_GE(cases, 30);
}

}  // namespace
