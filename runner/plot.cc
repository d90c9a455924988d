#include "runner/plot.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "runner/atomic_file.h"

namespace mvdc::sim {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// The drawn columns as native doubles, `width` per row: gnuplot reads them without parsing text.
void write_binary(const std::string& path, const std::vector<double>& values) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error(fmt::format("cannot write {}", path));
  const std::size_t written = std::fwrite(values.data(), sizeof(double), values.size(), f);
  const bool closed = std::fclose(f) == 0;
  if (written != values.size() || !closed) throw std::runtime_error(fmt::format("cannot write {}", path));
}

// A data source of a plot command: column `column` (1-based) of `width` against column 1.
std::string binary_source(const std::string& path, std::size_t width, std::size_t column) {
  return fmt::format("{} binary format='%{}float64' using 1:{}", quoted(path), width, column);
}

bool run_gnuplot(const std::string& script_path, const std::string& png, std::string& error,
                 const std::vector<std::string>& data_files = {}) {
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
  for (const auto& f : data_files) std::filesystem::remove(f, ec);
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

bool plot_with_gnuplot(const std::string& script, const std::string& png, std::string& error,
                       const std::vector<std::string>& data_files) {
  if (!gnuplot_available()) {
    error = "gnuplot is not installed (apt-get install gnuplot-nox); no plot";
    return false;
  }
  const std::string script_path = fmt::format("{}.gp.tmp-{}", png, ::getpid());
  write_file_atomically(script_path, script);
  return run_gnuplot(script_path, png, error, data_files);
}

std::vector<std::string> plot_data_columns(const PlotRequest& r) {
  std::vector<std::string> columns{"t", "f_ext." + r.axis, "f_sensed." + r.axis, "ee." + r.axis};
  columns.insert(columns.end(), r.node_columns.begin(), r.node_columns.end());
  if (!r.desired_column.empty()) columns.push_back(r.desired_column);
  return columns;
}

bool plot_trace(const PlotRequest& r, std::string& error) {
  if (!gnuplot_available()) {
    error = "gnuplot is not installed (apt-get install gnuplot-nox); no plot";
    return false;
  }
  const std::string& a = r.axis;
  const std::size_t width = plot_data_columns(r).size();
  const std::string data_path = fmt::format("{}.dat.tmp-{}", r.png, ::getpid());
  const bool binary = !r.data.empty();
  // curve k of the drawn columns (0: f_ext, 1: f_sensed, 2: ee, 3...: the nodes)
  auto source = [&](std::size_t k, const std::string& column) {
    return binary ? binary_source(data_path, width, k + 2)
                  : fmt::format("{} using 't':'{}'", quoted(r.trace_csv), column);
  };
  std::string script;
  script += "set terminal pngcairo noenhanced size 1100,900 font 'Sans,10'\nset output out\n";
  script += "set datafile separator ','\nset key outside right top\nset grid\n";
  script += fmt::format("set multiplot layout 2,1 title {}\n", quoted(r.title));
  if (r.loss_time >= 0.0)
    script += fmt::format("set arrow 1 from {0},graph 0 to {0},graph 1 nohead dt 2 lc 'gray'\n", r.loss_time);
  // the events (object removals and insertions, faults, set: retunes and ramps) on both panels
  for (std::size_t k = 0; k < r.event_times.size(); ++k) {
    script += fmt::format("set arrow {0} from {1},graph 0 to {1},graph 1 nohead dt 3 lc 'dark-violet'\n", k + 2,
                          r.event_times[k]);
  }
  script += fmt::format("set ylabel 'contact force {}, {} frame (N)'\nset xlabel 't (s)'\n", a, r.frame);
  script += fmt::format("plot {} with lines lw 2 title 'true F_ext.{}', {} with lines dt 2 title 'sensed'",
                        source(0, "f_ext." + a), a, source(1, "f_sensed." + a));
  if (!r.desired_column.empty()) {
    script += fmt::format(", {} with lines lc 'black' dt 3 title 'F_d (commanded)'",
                          source(3 + r.node_columns.size(), r.desired_column));
  } else if (r.desired_force != 0.0) {
    script += fmt::format(", {} with lines lc 'black' dt 3 title 'F_d'", r.desired_force);
  }
  script += "\n";
  script += fmt::format("set ylabel 'position {}, {} frame (m)'\n", a, r.frame);
  script += fmt::format("plot {} with lines lw 2 title 'end-effector'", source(2, "ee." + a));
  for (std::size_t k = 0; k < r.node_columns.size(); ++k) {
    script += fmt::format(", {} with lines title '{}'", source(3 + k, r.node_columns[k]), r.node_columns[k]);
  }
  script += "\nunset multiplot\n";
  const std::string script_path = fmt::format("{}.gp.tmp-{}", r.png, ::getpid());
  std::vector<std::string> data_files;
  if (binary) {
    write_binary(data_path, r.data);
    data_files.push_back(data_path);
  }
  write_file_atomically(script_path, script);
  return run_gnuplot(script_path, r.png, error, data_files);
}

std::vector<std::string> path_data_columns(const PathPlotRequest& r) {
  return {"ee." + r.horizontal, "ee." + r.vertical, r.reference + "." + r.horizontal, r.reference + "." + r.vertical,
          "t"};
}

bool plot_path(const PathPlotRequest& r, std::string& error) {
  if (!gnuplot_available()) {
    error = "gnuplot is not installed (apt-get install gnuplot-nox); no plot";
    return false;
  }
  const std::vector<std::string> columns = path_data_columns(r);
  const std::string data_path = fmt::format("{}.dat.tmp-{}", r.png, ::getpid());
  const bool binary = !r.data.empty();
  // curve k: columns 2k and 2k + 1 of the drawn ones (0: the tool, 1: the reference)
  auto source = [&](std::size_t k) {
    return binary ? fmt::format("{} binary format='%{}float64' using {}:{}", quoted(data_path), columns.size(),
                                2 * k + 1, 2 * k + 2)
                  : fmt::format("{} using '{}':'{}'", quoted(r.trace_csv), columns[2 * k], columns[2 * k + 1]);
  };
  std::string script;
  script += "set terminal pngcairo noenhanced size 900,700 font 'Sans,10'\nset output out\n";
  script += "set datafile separator ','\nset key outside right top\nset grid\n";
  script += "set multiplot layout 2,1\n";
  script += fmt::format("set title {}\n", quoted(r.title + " — path"));
  script += "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n";  // no curve on the border
  if (r.equal_scale) script += "set size ratio -1\n";
  // the environment's outline (drawn outside the autoscaled range too: it does not zoom the path out)
  for (std::size_t k = 0; k < r.outlines.size(); ++k) {
    const auto& polygon = r.outlines[k];
    if (polygon.size() < 3) continue;
    script += fmt::format("set object {} polygon from {},{}", k + 1, polygon[0].first, polygon[0].second);
    for (std::size_t i = 1; i <= polygon.size(); ++i) {
      const auto& p = polygon[i % polygon.size()];
      script += fmt::format(" to {},{}", p.first, p.second);
    }
    script += " fillstyle solid 0.15 noborder fillcolor 'gray' back\n";
  }
  script += fmt::format("set xlabel '{} (m)'\nset ylabel '{} (m)'\n", r.horizontal, r.vertical);
  script += fmt::format("plot {} with lines lw 2 dt 2 title {}, {} with lines lw 1.5 title 'tool (ee)'", source(1),
                        quoted("reference (" + r.reference + ")"), source(0));
  if (!r.outlines.empty()) script += ", NaN with filledcurves fillcolor 'gray' fs solid 0.15 title 'environment'";
  script += "\n";
  // the path error against time, in mm, on the plane's axes off the metrics axis
  script += "unset object\nunset offsets\nset size noratio\nset title 'path error: tool minus reference'\n";
  script += "set xlabel 't (s)'\nset ylabel 'path error (mm)'\nplot ";
  bool first = true;
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string& axis = k == 0 ? r.horizontal : r.vertical;
    if (axis == r.metrics_axis) continue;
    const std::string difference = binary ? fmt::format("{} binary format='%{}float64' using 5:(1e3*(${}-${}))",
                                                        quoted(data_path), columns.size(), k + 1, k + 3)
                                          : fmt::format("{} using 't':(1e3*(column('{}')-column('{}')))",
                                                        quoted(r.trace_csv), columns[k], columns[k + 2]);
    script += fmt::format("{}{} with lines lw 1.5 title {}", first ? "" : ", ", difference,
                          quoted(fmt::format("{}: ee - {}", axis, r.reference)));
    first = false;
  }
  if (first) script += "0 notitle";
  script += "\nunset multiplot\n";
  const std::string script_path = fmt::format("{}.gp.tmp-{}", r.png, ::getpid());
  std::vector<std::string> data_files;
  if (binary) {
    write_binary(data_path, r.data);
    data_files.push_back(data_path);
  }
  write_file_atomically(script_path, script);
  return run_gnuplot(script_path, r.png, error, data_files);
}

bool plot_force_comparison(const std::vector<std::pair<std::string, std::string>>& traces, const std::string& axis,
                           double desired_force, const std::string& title, const std::string& png, std::string& error) {
  if (!gnuplot_available()) {
    error = "gnuplot is not installed (apt-get install gnuplot-nox); no plot";
    return false;
  }
  std::string script = "set terminal pngcairo noenhanced size 1100,600 font 'Sans,10'\nset output out\n";
  script += "set datafile separator ','\nset key outside right top\nset grid\n";
  script += fmt::format("set title {}\nset xlabel 't (s)'\nset ylabel 'true contact force {} (N)'\nplot ",
                        quoted(title), axis);
  for (std::size_t i = 0; i < traces.size(); ++i) {
    script += fmt::format("{}{} using 't':'f_ext.{}' with lines lw 1.5 title {}", i ? ", " : "",
                          quoted(traces[i].second), axis, quoted(traces[i].first));
  }
  if (desired_force != 0.0) script += fmt::format(", {} with lines lc 'black' dt 3 title 'F_d'", desired_force);
  script += "\n";
  const std::string script_path = fmt::format("{}.gp.tmp-{}", png, ::getpid());
  write_file_atomically(script_path, script);
  return run_gnuplot(script_path, png, error);
}

bool plot_force_comparison(const std::vector<ComparisonTrace>& traces, const std::string& axis, double desired_force,
                           const std::string& title, const std::string& png, std::string& error,
                           const ComparisonTrace& commanded) {
  if (!gnuplot_available()) {
    error = "gnuplot is not installed (apt-get install gnuplot-nox); no plot";
    return false;
  }
  std::string script = "set terminal pngcairo noenhanced size 1100,600 font 'Sans,10'\nset output out\n";
  script += "set datafile separator ','\nset key outside right top\nset grid\n";
  script += fmt::format("set title {}\nset xlabel 't (s)'\nset ylabel 'true contact force {} (N)'\nplot ",
                        quoted(title), axis);
  std::vector<std::string> data_files;
  data_files.reserve(traces.size() + 1);
  for (std::size_t i = 0; i < traces.size(); ++i) {
    data_files.push_back(fmt::format("{}.dat{}.tmp-{}", png, i, ::getpid()));
    script += fmt::format("{}{} with lines lw 1.5 title {}", i ? ", " : "", binary_source(data_files.back(), 2, 2),
                          quoted(traces[i].label));
  }
  if (!commanded.time_force.empty()) {
    data_files.push_back(fmt::format("{}.dat{}.tmp-{}", png, traces.size(), ::getpid()));
    script += fmt::format(", {} with lines lc 'black' dt 3 title {}", binary_source(data_files.back(), 2, 2),
                          quoted(fmt::format("F_d (commanded, {})", commanded.label)));
  } else if (desired_force != 0.0) {
    script += fmt::format(", {} with lines lc 'black' dt 3 title 'F_d'", desired_force);
  }
  script += "\n";
  for (std::size_t i = 0; i < traces.size(); ++i) write_binary(data_files[i], traces[i].time_force);
  if (!commanded.time_force.empty()) write_binary(data_files.back(), commanded.time_force);
  const std::string script_path = fmt::format("{}.gp.tmp-{}", png, ::getpid());
  write_file_atomically(script_path, script);
  return run_gnuplot(script_path, png, error, data_files);
}

}  // namespace mvdc::sim
