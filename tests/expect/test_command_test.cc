// `mvdc test`: a PASS/FAIL line per expectation with the measured value and the bound, the
// closing `N passed, M failed`, exit 0/1/2, failed runs counted, JUnit XML.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "../runner/run_cli.h"
#include "../runner/test_paths.h"

namespace {

using mvdc::test::read_text;
using mvdc::test::TempDir;

using Result = mvdc::test::CliResult;

Result mvdc(const std::string& arguments) { return mvdc::test::run_cli(arguments); }

const std::string kPress = "tests/expect/scenarios/press.yaml";

std::string last_line(const std::string& text) {
  const std::size_t end = text.size() - (text.empty() || text.back() != '\n' ? 0 : 1);
  const std::size_t begin = text.rfind('\n', end - 1);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1));
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(TestCommand, EveryExpectationHoldsExitsZero) {
  const Result r = mvdc("test " + kPress + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(count(r.output, "PASS "), 7) << r.output;
  EXPECT_EQ(count(r.output, "FAIL "), 0) << r.output;
  EXPECT_EQ(last_line(r.output), "7 passed, 0 failed");
  // in file and case order whatever finishes first, with the position of each expectation
  EXPECT_EQ(r.output.rfind("PASS " + kPress + ":33:5 [zeta_3] finite == 1: finite = 1, bound == 1\n", 0), 0u)
      << r.output;
  EXPECT_NE(
      r.output.find("PASS " + kPress + ":38:9 [zeta_3] settling_time < 0.35: settling_time = 0.213, bound < 0.35\n"),
      std::string::npos)
      << r.output;
  EXPECT_LT(r.output.find("[zeta_3]"), r.output.find("[zeta_4]"));
}

TEST(TestCommand, AChangedParameterFailsWithTheMeasuredValue) {
  // the regression of docs/testing.md: zeta = 1 in both virtual layers bounces
  const Result r = mvdc("test " + kPress +
                        " --case zeta_3 --set controller.nodes.force_control.damping_ratio=1"
                        " --set controller.nodes.admittance.damping_ratio=1");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.output, "PASS " + kPress +
                          ":33:5 [zeta_3] finite == 1: finite = 1, bound == 1\n"
                          "FAIL " +
                          kPress +
                          ":34:5 [zeta_3] peak_force < 15: peak_force = 18.6257, bound < 15\n"
                          "FAIL " +
                          kPress +
                          ":38:9 [zeta_3] settling_time < 0.35: 'settling_time' has no value in this run\n"
                          "FAIL " +
                          kPress +
                          ":39:9 [zeta_3] max(abs(f_ext.z - 10), t=1.2..1.5) < 0.2: "
                          "max(abs(f_ext.z - 10), t=1.2..1.5) = 10, bound < 0.2\n"
                          "1 passed, 3 failed\n");
}

TEST(TestCommand, JUnitXmlHasATestcasePerExpectation) {
  TempDir dir;
  const Result r =
      mvdc("test " + kPress + " --set controller.nodes.admittance.damping_ratio=1 --junit " + (dir / "r.xml"));
  EXPECT_EQ(r.status, 1) << r.output;
  const std::string xml = read_text(dir / "r.xml");
  EXPECT_EQ(
      xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"mvdc test\" tests=\"7\" failures=\"",
                0),
      0u)
      << xml;
  EXPECT_EQ(count(xml, "<testcase "), 7);
  EXPECT_EQ(count(xml, "<failure "), count(r.output, "FAIL "));
  EXPECT_EQ(count(xml, "<testsuite "), 1);
  EXPECT_NE(
      xml.find("<testcase classname=\"press.zeta_3\" name=\"settling_time &lt; 0.35\" file=\"" + kPress + ":38:9\">"),
      std::string::npos)
      << xml;
  // no temporary file is left next to it
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path), std::filesystem::directory_iterator{}), 1);
}

// An arm started out of reach is refused before any run (a failure inside a run counts against
// that run's expectations only: CheckCase.AFailingRunFailsEveryExpectationWithItsMessage).
TEST(TestCommand, AnUnreachableStartIsAConfigurationErrorBeforeAnyRun) {
  TempDir dir;
  std::string text = read_text(mvdc::test::source_path(kPress));
  const std::string from = "initial_tool_position: [0.5, -0.45]";
  text.replace(text.find(from), from.size(), "initial_tool_position: [2.5, 0]");
  const std::string controller = "controller: ../../../graphs/mvdfc.yaml";
  text.replace(text.find(controller), controller.size(), "controller: " + mvdc::test::source_path("graphs/mvdfc.yaml"));
  std::ofstream(dir / "far.yaml") << text;
  const Result r = mvdc("test " + (dir / "far.yaml") + " " + kPress + " --case zeta_4");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(count(r.output, "PASS "), 0) << r.output;
  EXPECT_NE(r.output.find("far.yaml:12:26: error: robot.initial_tool_position: (x, z) = (2.5, 0) m is out of reach"),
            std::string::npos)
      << r.output;
}

TEST(TestCommand, BadExpectationsExitTwoBeforeAnyRun) {
  TempDir dir;
  const Result r = mvdc("test " + kPress + " --set 'expect=setling_time < 1 or max(f_ext.y, t=0..2) < 1' --junit " +
                        (dir / "r.xml"));
  EXPECT_EQ(r.status, 2) << r.output;
  const std::string set = "--set expect=setling_time < 1 or max(f_ext.y, t=0..2) < 1";
  EXPECT_EQ(r.output, set + ":1:8: error: expect: unknown metric 'setling_time' (did you mean 'settling_time'?)\n" +
                          set + ":1:32: error: expect: unknown trace column 'f_ext.y' (did you mean 'f_ext.x'?)\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "r.xml"));
  // a window past the run's end: an error of `mvdc test` (a shorter `mvdc run` still runs), once
  // however many cases share it
  const Result w = mvdc("test " + kPress + " --set duration=1");
  EXPECT_EQ(w.status, 2) << w.output;
  EXPECT_EQ(w.output,
            kPress + ":39:32: error: cases.zeta_3.expect[1]: window t=1.2..1.5 ends after the run's duration (1 s)\n");
  const Result both = mvdc("test " + kPress + " --set duration=1 --set 'expect=max(f_ext.x, t=0.5..2) < 1'");
  EXPECT_EQ(both.status, 2) << both.output;
  EXPECT_EQ(both.output,
            "--set expect=max(f_ext.x, t=0.5..2) < 1:1:21: error: expect: window t=0.5..2 ends after the run's "
            "duration (1 s)\n" +
                kPress +
                ":39:32: error: cases.zeta_3.expect[1]: window t=1.2..1.5 ends after the run's duration (1 s)\n");
  // a syntax error
  const Result s = mvdc("test " + kPress + " --set 'expect=settling_time <'");
  EXPECT_EQ(s.status, 2) << s.output;
  EXPECT_EQ(s.output,
            "--set expect=settling_time <:1:23: error: expect: expected a number, a name or '(', found the end "
            "of the expression\n");
}

TEST(TestCommand, UnknownCaseAndNothingToTestExitTwo) {
  Result r = mvdc("test " + kPress + " --case zeta_9");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output, "--case zeta_9: error: no scenario has a case 'zeta_9'; cases: zeta_3, zeta_4\n");
  r = mvdc("test graphs/paper/paper_scenario.yaml --set 'expect=[]'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output, "--set expect=[]:1:8: error: expect: an empty list; give at least one condition\n");
  // the paper scenario without its expect: list
  TempDir dir;
  std::string text = read_text(mvdc::test::source_path("graphs/paper/paper_scenario.yaml"));
  text = text.substr(0, text.find("\nexpect:"));
  const std::string controller = "controller: ../mvdfc.yaml";
  text.replace(text.find(controller), controller.size(), "controller: " + mvdc::test::source_path("graphs/mvdfc.yaml"));
  std::ofstream(dir / "plain.yaml") << text;
  r = mvdc("test " + (dir / "plain.yaml"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output,
            (dir / "plain.yaml") +
                ": error: expect: nothing to test: no selected case has an expectation (add an `expect:` list)\n");
  r = mvdc("test no_such_file.yaml");
  EXPECT_EQ(r.status, 2) << r.output;
}

}  // namespace
