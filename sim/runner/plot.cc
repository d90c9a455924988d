#include "sim/runner/plot.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "sim/runner/atomic_file.h"

namespace mvdc::sim {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

bool run_gnuplot(const std::string& script_path, const std::string& png, std::string& error) {
  const std::string temp_png = fmt::format("{}.tmp-{}", png, ::getpid());
  const std::string command = fmt::format("gnuplot -e \"out={}\" {} 2>&1", quoted(temp_png), quoted(script_path));
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) {
    error = "cannot start gnuplot";
    return false;
  }
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  const int status = ::pclose(pipe);
  std::error_code ec;
  if (status != 0 || !std::filesystem::exists(temp_png)) {
    std::filesystem::remove(temp_png, ec);
    error = fmt::format("gnuplot failed: {}", output);
    return false;
  }
  std::filesystem::rename(temp_png, png, ec);
  if (ec) {
    error = ec.message();
    return false;
  }
  std::filesystem::remove(script_path, ec);
  return true;
}

}  // namespace

// Searches PATH itself: std::system() would ignore SIGINT while its shell runs, and an
// interrupt arriving then would be lost.
bool gnuplot_available() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t colon = dirs.find(':', start);
    const std::string dir = dirs.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return true;
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return false;
}

bool plot_trace(const PlotRequest& r, std::string& error) {
  if (!gnuplot_available()) {
    error = "gnuplot is not installed (apt-get install gnuplot-nox); no plot";
    return false;
  }
  const std::string& a = r.axis;
  std::string script;
  script += "set terminal pngcairo noenhanced size 1100,900 font 'Sans,10'\nset output out\n";
  script += "set datafile separator ','\nset key outside right top\nset grid\n";
  script += fmt::format("set multiplot layout 2,1 title {}\n", quoted(r.title));
  if (r.loss_time >= 0.0) script += fmt::format("set arrow 1 from {0},graph 0 to {0},graph 1 nohead dt 2 lc 'gray'\n", r.loss_time);
  script += fmt::format("set ylabel 'force {} (N)'\nset xlabel 't (s)'\n", a);
  script += fmt::format("plot {0} using 't':'f_ext.{1}' with lines lw 2 title 'true F_ext.{1}', "
                        "{0} using 't':'f_sensed.{1}' with lines dt 2 title 'sensed'",
                        quoted(r.trace_csv), a);
  if (r.desired_force != 0.0) script += fmt::format(", {} with lines lc 'black' dt 3 title 'F_d'", r.desired_force);
  script += "\n";
  script += fmt::format("set ylabel 'position {} (m)'\n", a);
  script += fmt::format("plot {0} using 't':'ee.{1}' with lines lw 2 title 'end-effector'", quoted(r.trace_csv), a);
  for (const auto& c : r.node_columns) script += fmt::format(", {} using 't':'{}' with lines title '{}'", quoted(r.trace_csv), c, c);
  script += "\nunset multiplot\n";
  const std::string script_path = fmt::format("{}.gp.tmp-{}", r.png, ::getpid());
  write_file_atomically(script_path, script);
  return run_gnuplot(script_path, r.png, error);
}

bool plot_force_comparison(const std::vector<std::pair<std::string, std::string>>& traces,
                           const std::string& axis, double desired_force, const std::string& title,
                           const std::string& png, std::string& error) {
  if (!gnuplot_available()) {
    error = "gnuplot is not installed (apt-get install gnuplot-nox); no plot";
    return false;
  }
  std::string script = "set terminal pngcairo noenhanced size 1100,600 font 'Sans,10'\nset output out\n";
  script += "set datafile separator ','\nset key outside right top\nset grid\n";
  script += fmt::format("set title {}\nset xlabel 't (s)'\nset ylabel 'true contact force {} (N)'\nplot ", quoted(title), axis);
  for (std::size_t i = 0; i < traces.size(); ++i) {
    script += fmt::format("{}{} using 't':'f_ext.{}' with lines lw 1.5 title {}", i ? ", " : "", quoted(traces[i].second), axis,
                          quoted(traces[i].first));
  }
  if (desired_force != 0.0) script += fmt::format(", {} with lines lc 'black' dt 3 title 'F_d'", desired_force);
  script += "\n";
  const std::string script_path = fmt::format("{}.gp.tmp-{}", png, ::getpid());
  write_file_atomically(script_path, script);
  return run_gnuplot(script_path, png, error);
}

}  // namespace mvdc::sim
