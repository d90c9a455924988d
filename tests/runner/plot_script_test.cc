// What gnuplot is told to draw: a recording stand-in for gnuplot first on PATH keeps every script
// the CLI hands it, so the tests read the titles and the key placement of the real commands.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run_cli.h"
#include "runner/runner.h"
#include "test_paths.h"

namespace mvdc::test {
namespace {

namespace fs = std::filesystem;

// Puts a `gnuplot` that copies its script (the last argument) into dir/scripts and fails (so no
// PNG is written) first on PATH for the lifetime of the object.
class RecordingGnuplot {
 public:
  explicit RecordingGnuplot(const TempDir& dir) : bin_(dir / "bin"), scripts_(dir / "scripts") {
    fs::create_directories(bin_);
    fs::create_directories(scripts_);
    const std::string tool = bin_ + "/gnuplot";
    std::ofstream(tool) << "#!/bin/sh\nfor a in \"$@\"; do last=$a; done\n"
                        << "cp \"$last\" \"" << scripts_ << "/$$-$(date +%s%N).gp\"\nexit 1\n";
    fs::permissions(tool, fs::perms::owner_all);
    const char* path = std::getenv("PATH");
    old_path_ = path ? path : "";
    ::setenv("PATH", (bin_ + ":" + old_path_).c_str(), 1);
  }
  ~RecordingGnuplot() { ::setenv("PATH", old_path_.c_str(), 1); }

  std::vector<std::string> scripts() const {
    std::vector<std::string> out;
    for (const auto& entry : fs::directory_iterator(scripts_)) out.push_back(read_text(entry.path().string()));
    return out;
  }

 private:
  std::string bin_, scripts_, old_path_;
};

std::string line_starting(const std::string& text, const std::string& prefix) {
  const std::size_t at = text.find("\n" + prefix);
  if (at == std::string::npos) return {};
  return text.substr(at + 1, text.find('\n', at + 1) - at - 1);
}

TEST(PlotScript, SweepRunPlotsNameTheirParameterValues) {
  TempDir dir;
  const RecordingGnuplot gnuplot(dir);
  const CliResult r = run_cli(
      "sweep graphs/paper/paper_scenario.yaml --param sensors.force.dead_time=0.005,0.01 "
      "--set duration=0.05 --traces --out " +
      (dir / "out"));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto scripts = gnuplot.scripts();
  ASSERT_EQ(scripts.size(), 2u) << r.output;  // one trace plot per run
  std::vector<std::string> titles;
  for (const auto& s : scripts) titles.push_back(line_starting(s, "set multiplot"));
  std::sort(titles.begin(), titles.end());
  EXPECT_NE(titles[0].find("sensors.force.dead_time=0.005"), std::string::npos) << titles[0];
  EXPECT_NE(titles[1].find("sensors.force.dead_time=0.01"), std::string::npos) << titles[1];
}

TEST(PlotScript, StabilityMapKeySitsInItsOwnBandBelowTheAxisLabel) {
  TempDir dir;
  const RecordingGnuplot gnuplot(dir);
  const CliResult r = run_cli(
      "stability-map graphs/paper/damping_sweep.yaml --param case=zeta_1,zeta_2 "
      "--delay 0:0.01:0.005 --out " +
      (dir / "map"));
  const auto scripts = gnuplot.scripts();
  ASSERT_EQ(scripts.size(), 1u) << r.output;
  const std::string& s = scripts.front();
  // one predicted-margin entry: a bottom margin of 4 + 1 lines, the key anchored at the bottom
  // edge of the picture (below the x label), never `set key below` or inside the plot
  EXPECT_NE(s.find("\nset bmargin 5\n"), std::string::npos) << s;
  EXPECT_EQ(line_starting(s, "set key"), "set key at screen 0.5, 0.01 center bottom vertical Left reverse samplen 3")
      << s;
  EXPECT_LT(s.find("set xlabel"), s.find("set key")) << s;
}

// trace.png draws what was commanded: F_d from the desired.z column of a force profile, the events
// as marks on both panels, and axis labels that name the frame (issue 34).
TEST(PlotScript, TracePlotDrawsTheCommandedForceAndTheEvents) {
  TempDir dir;
  const RecordingGnuplot gnuplot(dir);
  const CliResult r = run_cli("run graphs/tasks/retune.yaml --case instant --set duration=2.5 --out " + (dir / "out"));
  const auto scripts = gnuplot.scripts();
  ASSERT_EQ(scripts.size(), 1u) << r.output;
  const std::string& s = scripts.front();
  EXPECT_EQ(line_starting(s, "set ylabel"), "set ylabel 'contact force z, world frame (N)'") << s;
  EXPECT_NE(s.find("\nset ylabel 'position z, world frame (m)'\n"), std::string::npos) << s;
  // the retune at t = 2 s
  EXPECT_EQ(line_starting(s, "set arrow 2"), "set arrow 2 from 2,graph 0 to 2,graph 1 nohead dt 3 lc 'dark-violet'")
      << s;
  // t, f_ext.z, f_sensed.z, ee.z, force_control.z, admittance.z, then the commanded force: column 7
  EXPECT_NE(s.find("binary format='%7float64' using 1:7 with lines lc 'black' dt 3 title 'F_d (commanded)'"),
            std::string::npos)
      << s;
}

// A case whose reference is a trajectory gets path.png beside trace.png: the tool against the
// reference in the task plane, fed only those four columns, equal to trace.csv's.
TEST(PlotScript, PathPlotDrawsTheToolAndTheTrajectoryInTheTaskPlane) {
  TempDir dir;
  const RecordingGnuplot gnuplot(dir);
  const CliResult r = run_cli("run tests/runner/motion_scenarios/wipe_plane.yaml --out " + (dir / "out"));
  const auto scripts = gnuplot.scripts();
  ASSERT_EQ(scripts.size(), 2u) << r.output;  // trace.png and path.png
  const std::string& s = scripts[0].find(" — path'") != std::string::npos ? scripts[0] : scripts[1];
  const std::string& trace = &s == &scripts[0] ? scripts[1] : scripts[0];
  EXPECT_EQ(line_starting(s, "set title"), "set title 'wipe_plane.yaml — default — path'") << s;
  EXPECT_EQ(line_starting(s, "set xlabel"), "set xlabel 'x (m)'") << s;
  EXPECT_EQ(line_starting(s, "set ylabel"), "set ylabel 'z (m)'") << s;
  EXPECT_EQ(s.find("set size ratio"), std::string::npos) << s;  // the plane holds the pressing axis z
  const std::string plot = line_starting(s, "plot ");
  const std::string data = (dir / "out/default/path.png.dat.tmp-");
  EXPECT_EQ(plot.rfind("plot '" + data, 0), 0u) << plot;
  EXPECT_NE(plot.find("binary format='%5float64' using 3:4 with lines lw 2 dt 2 title 'reference (target)', '" + data),
            std::string::npos)
      << plot;
  EXPECT_NE(plot.find("binary format='%5float64' using 1:2 with lines lw 1.5 title 'tool (ee)'"), std::string::npos)
      << plot;
  // the floor z <= -0.5 behind the path: a strip whose top edge is the surface line (10 m by 5 m)
  EXPECT_EQ(line_starting(s, "set object 1 polygon"),
            "set object 1 polygon from 5,-0.5 to -5,-0.5 to -5,-5.5 to 5,-5.5 to 5,-0.5 fillstyle solid 0.15 "
            "noborder fillcolor 'gray' back")
      << s;
  // below it the path error against t in mm, on x only (z is the metrics axis)
  EXPECT_NE(s.find("\nset ylabel 'path error (mm)'\nplot '" + data), std::string::npos) << s;
  EXPECT_NE(s.find("binary format='%5float64' using 5:(1e3*($1-$3)) with lines lw 1.5 title 'x: ee - target'\n"),
            std::string::npos)
      << s;
  EXPECT_EQ(s.find("($2-$4)"), std::string::npos) << s;
  // trace.png is drawn as before (t, f_ext.z, f_sensed.z, ee.z: no virtual node in this graph)
  EXPECT_NE(trace.find("binary format='%4float64' using 1:2 with lines lw 2 title 'true F_ext.z'"), std::string::npos)
      << trace;

  // what gnuplot was fed (left behind by the failing stand-in): ee.x, ee.z, target.x, target.z, t of every row
  const std::string data_file = plot.substr(6, plot.find('\'', 6) - 6);
  std::ifstream in(data_file, std::ios::binary);
  ASSERT_TRUE(in) << data_file;
  std::vector<double> fed;
  double v = 0.0;
  while (in.read(reinterpret_cast<char*>(&v), sizeof v)) fed.push_back(v);
  std::ifstream csv(dir / "out/default/trace.csv");
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::vector<std::size_t> columns;
  for (const char* name : {"ee.x", "ee.z", "target.x", "target.z", "t"})
    columns.push_back(static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin()));
  std::vector<double> expected;
  while (std::getline(csv, line)) {
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    for (std::size_t c : columns) expected.push_back(std::stod(fields.at(c)));
  }
  ASSERT_EQ(expected.size(), 900u * 5u);
  EXPECT_EQ(fed, expected);
}

TEST(PlotScript, PathPlotPlaneIsTheTwoAxesOrThoseBesidesTheMetricsAxis) {
  const auto two =
      sim::path_plot(sim::load_scenario(source_path("tests/runner/motion_scenarios/wipe_plane.yaml"), {})[0]);
  ASSERT_TRUE(two.has_value());
  EXPECT_EQ(sim::path_data_columns(*two), (std::vector<std::string>{"ee.x", "ee.z", "target.x", "target.z", "t"}));
  EXPECT_FALSE(two->equal_scale);
  const auto three =
      sim::path_plot(sim::load_scenario(source_path("tests/runner/motion_scenarios/square_xyz.yaml"), {})[0]);
  ASSERT_TRUE(three.has_value());
  EXPECT_EQ(sim::path_data_columns(*three), (std::vector<std::string>{"ee.x", "ee.y", "target.x", "target.y", "t"}));
  EXPECT_TRUE(three->equal_scale);
  // a fixed target: no path plot
  EXPECT_FALSE(sim::path_plot(sim::load_scenario(source_path("graphs/paper/paper_scenario.yaml"), {})[0]).has_value());
}

}  // namespace
}  // namespace mvdc::test
