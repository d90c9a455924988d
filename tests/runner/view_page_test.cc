// mvdc view's page (runner/view_page.h): the embedded data, the planar arm's points, the
// refusals of a run folder without traces and of a missing bundle, and the command's exit statuses.
#include "runner/view_page.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <stdlib.h>

#include <gtest/gtest.h>

#include "run_cli.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;
using mvdc::sim::ViewerBundle;

void write(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// A bundle whose page is only the three placeholders, so that the page is the data between them.
ViewerBundle bare_bundle() { return {"<css>/*MVDC_CSS*/</css>|/*MVDC_DATA*/|<js>/*MVDC_JS*/", "JS", "CSS"}; }

std::vector<mvdc::sim::ScenarioCase> wiping_case() {
  mvdc::sim::ScenarioOptions options;
  options.cases = {"mvdfc"};
  return mvdc::sim::load_scenario(mvdc::test::source_path("graphs/tasks/wiping.yaml"), options);
}

// The numbers of the JSON array after `"key":[` in text.
std::vector<double> numbers_after(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\"" + key + "\":[");
  if (at == std::string::npos) return {};
  std::istringstream in(text.substr(at + key.size() + 4, text.find(']', at) - at - key.size() - 4));
  std::vector<double> out;
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(std::stod(cell));
  return out;
}

TEST(ViewPage, EmbedsTheTraceAsItIsAndThePlanarArmFromItsLinkLengths) {
  mvdc::test::TempDir dir;
  const std::string csv = "t,ee.x,ee.z\n0,0.4,-0.499\n0.001,0.6,-0.5\n";
  write(dir / "mvdfc/trace.csv", csv);
  const std::string page = mvdc::sim::view_page(wiping_case(), dir.path.string(), "wiping.yaml", bare_bundle());
  EXPECT_EQ(page.substr(0, 17), "<css>CSS</css>|{\"");
  EXPECT_EQ(page.substr(page.size() - 7), "|<js>JS");
  EXPECT_NE(page.find(R"("csv":"t,ee.x,ee.z\n0,0.4,-0.499\n0.001,0.6,-0.5\n")"), std::string::npos);
  EXPECT_NE(page.find(R"("world_axis":[0,2],"task_to_world":[[1,0],[0,1]],"rotated":false,"tool_prefix":"ee")"),
            std::string::npos);
  EXPECT_NE(page.find(R"("plots":["f_ext.z","ee.x"])"), std::string::npos);
  // the workpiece: centre and half extents as the scenario gives them (size 0.4 x 0.2 x 0.1 m)
  EXPECT_NE(page.find(R"("name":"workpiece","type":"box","center":[0.5,0,-0.55],"half_extents":[0.2,0.1,0.05])"),
            std::string::npos);
  // base, elbow, tool per row: the elbow 0.5 m from the base and from the tool (7 digits), below
  // the base-tool line (the elbow-down solution the run starts on)
  const std::vector<double> arm = numbers_after(page, "data");
  ASSERT_EQ(arm.size(), 18u);
  const double tools[2][2] = {{0.4, -0.499}, {0.6, -0.5}};
  for (int r = 0; r < 2; ++r) {
    const double* p = &arm[static_cast<std::size_t>(9 * r)];
    EXPECT_EQ(p[0], 0.0);
    EXPECT_EQ(p[2], 0.0);
    EXPECT_NEAR(std::hypot(p[3], p[5]), 0.5, 1e-6) << r;
    EXPECT_NEAR(std::hypot(tools[r][0] - p[3], tools[r][1] - p[5]), 0.5, 1e-6) << r;
    EXPECT_EQ(p[6], tools[r][0]);
    EXPECT_EQ(p[8], tools[r][1]);
    // cross product of base->tool and base->elbow in the x-z plane: negative = below the line
    EXPECT_LT(tools[r][0] * p[5] - tools[r][1] * p[3], 0.0) << r;
  }
}

std::vector<mvdc::sim::ScenarioCase> panda_case() {
  mvdc::sim::ScenarioOptions options;
  options.cases = {"z_only"};
  return mvdc::sim::load_scenario(mvdc::test::source_path("graphs/tasks/panda_wiping.yaml"), options);
}

// The three numbers after `"key":[` at or after `from` in text.
std::vector<double> vector_after(const std::string& text, const std::string& key, std::size_t from) {
  return numbers_after(text.substr(text.find("\"" + key + "\":[", from)), key);
}

TEST(ViewPage, AUrdfArmComesWithItsUrdfAndTheForwardKinematicsOfTheTracedJoints) {
  mvdc::test::TempDir dir;
  // row 0 at q = 0, row 1 with q1 = pi/2 (the whole arm turned a quarter about the world z)
  write(dir / "z_only/trace.csv",
        "t,ee.x,ee.y,ee.z,q.1,q.2,q.3,q.4,q.5,q.6,q.7\n0,0.1,0,0.8,0,0,0,0,0,0,0\n"
        "0.001,0,0.1,0.8,1.5707963267948966,0,0,0,0,0,0\n");
  const std::string page = mvdc::sim::view_page(panda_case(), dir.path.string(), "panda", bare_bundle());
  EXPECT_NE(page.find(R"("arm":{"points_per_row":0,"note":"","data":[]},"urdf":{"text":"<?xml version=\"1.0\"?>\n)"),
            std::string::npos);
  // the URDF's comments are written so that the browser reads the script as JSON
  EXPECT_EQ(page.find("<!--"), std::string::npos);
  EXPECT_NE(page.find(R"(\u003c!--)"), std::string::npos);
  EXPECT_NE(page.find(R"("base_link":"panda_link0","joints":["panda_joint1","panda_joint2","panda_joint3",)"
                      R"("panda_joint4","panda_joint5","panda_joint6","panda_joint7"],"base_position":[0,0,0])"),
            std::string::npos);
  // the rows of the self-check: 0, 2 / 2 and 2 - 1
  const std::size_t fk = page.find(R"("fk":[{"row":0,"links":{"panda_link0":[0,0,0],"panda_link1":[0,0,0.333])");
  ASSERT_NE(fk, std::string::npos);
  EXPECT_NE(page.find(R"({"row":1,"links")", fk), std::string::npos);
  // the Panda's modified DH table at q = 0: frame 7 at (a4 + a5 + a7, 0, d1 + d3 + d5) = (0.088, 0,
  // 1.033) m with z7 down, the flange 0.107 m below it, the TCP 0.1034 m beyond the flange; q1 = pi/2
  // turns the arm onto y
  const std::vector<double> frame7 = vector_after(page, "panda_link7", fk);
  const std::vector<double> tcp0 = vector_after(page, "panda_tcp", fk);
  const std::size_t row1 = page.find(R"({"row":1,)", fk);
  const std::vector<double> tcp1 = vector_after(page, "panda_tcp", row1);
  ASSERT_EQ(frame7.size(), 3u);
  ASSERT_EQ(tcp0.size(), 3u);
  ASSERT_EQ(tcp1.size(), 3u);
  EXPECT_NEAR(frame7[0], 0.088, 1e-12);
  EXPECT_NEAR(frame7[1], 0.0, 1e-12);
  EXPECT_NEAR(frame7[2], 0.333 + 0.316 + 0.384, 1e-12);
  EXPECT_NEAR(tcp0[0], 0.088, 1e-12);
  EXPECT_NEAR(tcp0[1], 0.0, 1e-12);
  EXPECT_NEAR(tcp0[2], 0.926 - 0.1034, 1e-12);
  EXPECT_NEAR(tcp1[0], 0.0, 1e-12);
  EXPECT_NEAR(tcp1[1], 0.088, 1e-12);
  EXPECT_NEAR(tcp1[2], 0.926 - 0.1034, 1e-12);
}

TEST(ViewPage, AUrdfArmWithoutTracedJointsIsNotDrawnAndThePageSaysWhy) {
  mvdc::test::TempDir dir;
  write(dir / "z_only/trace.csv", "t,ee.x,ee.y,ee.z\n0,0.1,0,0.8\n");
  const std::string page = mvdc::sim::view_page(panda_case(), dir.path.string(), "panda", bare_bundle());
  EXPECT_NE(page.find(R"("arm":{"points_per_row":0,"note":"the arm is not drawn: its joints are not in the trace )"
                      R"j((outputs.robot_state: true traces q.*)","data":[]},"urdf":null,)j"),
            std::string::npos);
}

TEST(ViewPage, NoTextOfTheDataEndsThePageScript) {
  mvdc::test::TempDir dir;
  write(dir / "mvdfc/trace.csv", "t,ee.x,ee.z\n0,0.4,-0.499\n");
  const std::string page = mvdc::sim::view_page(wiping_case(), dir.path.string(), "a</script>b", bare_bundle());
  EXPECT_NE(page.find(R"("title":"a<\/script>b")"), std::string::npos);
  EXPECT_EQ(page.find("</script"), std::string::npos);
}

TEST(ViewPage, RefusesARunWithoutTraces) {
  mvdc::test::TempDir dir;
  try {
    mvdc::sim::view_page(wiping_case(), dir.path.string(), "t", bare_bundle());
    FAIL() << "no error";
  } catch (const mvdc::sim::ViewError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path.string() +
                                         ": error: no case of the run has a trace (mvdc run writes DIR/<case>/"
                                         "trace.csv; outputs.trace: false writes none)");
  }
}

TEST(ViewPage, RefusesATraceWithoutTheToolColumns) {
  mvdc::test::TempDir dir;
  write(dir / "mvdfc/trace.csv", "t,ee.x\n0,0.4\n");
  try {
    mvdc::sim::view_page(wiping_case(), dir.path.string(), "t", bare_bundle());
    FAIL() << "no error";
  } catch (const mvdc::sim::ViewError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir / "mvdfc/trace.csv" + ": error: the trace has no column ee.z (case mvdfc's tool)");
  }
}

TEST(ViewPage, RefusesARowOfTheWrongWidth) {
  mvdc::test::TempDir dir;
  write(dir / "mvdfc/trace.csv", "t,ee.x,ee.z\n0,0.4,-0.499\n0.001,0.4\n");
  try {
    mvdc::sim::view_page(wiping_case(), dir.path.string(), "t", bare_bundle());
    FAIL() << "no error";
  } catch (const mvdc::sim::ViewError& e) {
    EXPECT_EQ(std::string(e.what()), dir / "mvdfc/trace.csv" + ":3: error: 2 values, the header has 3 columns");
  }
}

TEST(ViewPage, AMissingBundleSaysWhy) {
  mvdc::test::TempDir dir;
  try {
    mvdc::sim::read_viewer_bundle(dir.path.string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "the viewer bundle has no page.html in '" + dir.path.string() +
                                         "': mvdc was built without node, npm or esbuild (scripts/setup.sh installs "
                                         "them; then build again), or set MVDC_VIEWER_DIR to a built bundle");
  }
}

TEST(ViewCommand, ANonFolderIsBadInputAndNothingIsWritten) {
  mvdc::test::TempDir dir;
  const auto r = mvdc::test::run_cli("view " + (dir / "missing") + " --out " + (dir / "v.html"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, dir / "missing" + ": error: not a folder (give the output directory of mvdc run)\n");
  EXPECT_FALSE(fs::exists(dir / "v.html"));
}

// mvdc with MVDC_VIEWER_DIR set to `bundle_dir` (the command reads it from its environment).
mvdc::test::CliResult run_with_bundle_dir(const std::string& bundle_dir, const std::string& arguments) {
  ::setenv("MVDC_VIEWER_DIR", bundle_dir.c_str(), 1);
  auto r = mvdc::test::run_cli(arguments);
  ::unsetenv("MVDC_VIEWER_DIR");
  return r;
}

TEST(ViewCommand, RunViewAndViewWriteTheSamePage) {
  mvdc::test::TempDir dir;
  const ViewerBundle b = bare_bundle();
  write(dir / "bundle/page.html", b.html);
  write(dir / "bundle/viewer.js", b.js);
  write(dir / "bundle/viewer.css", b.css);
  const auto r = run_with_bundle_dir(
      dir / "bundle",
      "run graphs/paper/paper_scenario.yaml --set duration=0.05 --no-plot --view --out " + (dir / "out"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("view in " + (dir / "out/view.html") + "\n"), std::string::npos) << r.output;
  const auto v = run_with_bundle_dir(dir / "bundle", "view " + (dir / "out") + " --out " + (dir / "v.html"));
  ASSERT_EQ(v.status, 0) << v.output;
  EXPECT_EQ(v.output, "view in " + (dir / "v.html") + "\n");
  // the same data but the title: the scenario's file name from run, the folder's from view
  std::string from_run = mvdc::test::read_text(dir / "out/view.html");
  std::string from_view = mvdc::test::read_text(dir / "v.html");
  const std::string run_title = R"("title":"paper_scenario.yaml")", view_title = R"("title":"out")";
  ASSERT_NE(from_run.find(run_title), std::string::npos);
  ASSERT_NE(from_view.find(view_title), std::string::npos);
  from_run.replace(from_run.find(run_title), run_title.size(), view_title);
  EXPECT_EQ(from_run, from_view);
}

TEST(ViewCommand, AMissingBundleStopsARunBeforeItStarts) {
  mvdc::test::TempDir dir;
  const auto r = run_with_bundle_dir(
      dir.path.string(),
      "run graphs/paper/paper_scenario.yaml --set duration=0.05 --no-plot --view --out " + (dir / "out"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.output, "mvdc: error: the viewer bundle has no page.html in '" + dir.path.string() +
                          "': mvdc was built without node, npm or esbuild (scripts/setup.sh installs them; then build "
                          "again), or set MVDC_VIEWER_DIR to a built bundle\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
