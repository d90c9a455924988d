// The mvdc command: exit status 2 and file:line:col on bad input, nothing written.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "test_paths.h"

namespace {

struct Result {
  int status;
  std::string output;
};

Result run(const std::string& arguments) {
  const std::string command = std::string(MVDC_CLI) + " " + arguments + " 2>&1";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(Cli, ValidateAcceptsEveryShippedGraphAndScenario) {
  for (const char* file : {"graphs/mvdfc.yaml", "graphs/series_admittance_impedance.yaml", "graphs/mvdfc_proximity.yaml",
                           "graphs/paper/paper_scenario.yaml", "graphs/paper/damping_sweep.yaml"}) {
    const Result r = run(std::string("validate ") + file);
    EXPECT_EQ(r.status, 0) << file << ": " << r.output;
  }
}

TEST(Cli, BadInputExitsTwoWithPositions) {
  const Result r = run("validate tests/runner/bad_scenarios/negative_duration.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "tests/runner/bad_scenarios/negative_duration.yaml:1:11: error: duration: must be positive, found -1\n");
}

TEST(Cli, RunWithABadSetWritesNothing) {
  mvdc::test::TempDir dir;
  const Result r = run("run graphs/paper/paper_scenario.yaml --set controller.nodes.impedance.stiffness=-1 --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("nodes.impedance.stiffness: must be non-negative, found -1"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Cli, RunWritesEveryOutput) {
  mvdc::test::TempDir dir;
  const Result r = run("run graphs/paper/paper_scenario.yaml --set duration=0.3 --no-plot --out " + (dir / "out"));
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"out/effective.yaml", "out/summary.csv", "out/default/trace.csv", "out/default/summary.json",
                        "out/default/effective.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
}

TEST(Cli, UnwritableOutputFailsBeforeAnyRun) {
  const Result r = run("run graphs/paper/paper_scenario.yaml --out /proc/mvdc-cannot-write");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("cannot create output directory '/proc/mvdc-cannot-write'"), std::string::npos) << r.output;
}

}  // namespace
