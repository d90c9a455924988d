// What gnuplot is told to draw: a recording stand-in for gnuplot first on PATH keeps every script
// the CLI hands it, so the tests read the titles and the key placement of the real commands.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run_cli.h"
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

}  // namespace
}  // namespace mvdc::test
