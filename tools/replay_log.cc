#include "tools/replay_log.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string_view>
#include <unordered_map>

#include <fmt/format.h>

#include "framework/log_schema.h"
#include "runner/csv_fields.h"

namespace mvdc::sim {

namespace {

namespace ls = log_schema;

constexpr double kTimeTolerance = 1e-9;  // s: how far a row's t may be from t_0 + k * period
// m: how far a logged ee.* may be from the graph's task frame applied to the logged ee_world.*
constexpr double kFrameTolerance = 1e-6;

// How a used column's values are checked.
enum class Kind {
  kFinite,   // t, the robot state, the recorded commands
  kData,     // sensed force, wrench, proximity: inf and nan are data (the controller faults on them)
  kCounter,  // force_sample: a whole number >= 0
};

class Columns {
 public:
  Columns(std::string path, std::vector<std::string> names, std::string needs)
      : path_(std::move(path)), names_(std::move(names)), needs_(std::move(needs)) {
    for (std::size_t i = 0; i < names_.size(); ++i) index_.emplace(names_[i], static_cast<int>(i));
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw LogError(fmt::format("{}:1: error: {}", path_, message));
  }
  bool has(const std::string& name) const { return index_.count(name) > 0; }
  int find(const std::string& name) const {
    const auto it = index_.find(name);
    return it == index_.end() ? -1 : it->second;
  }
  // the header index of a required column
  int require(const std::string& name) const {
    const int i = find(name);
    if (i < 0) fail(fmt::format("missing column '{}'; replay needs {} (docs/replay.md)", name, needs_));
    return i;
  }
  // how many names are PREFIX<n> with n a whole number >= 0
  int count_numbered(const std::string& prefix) const {
    int n = 0;
    for (const std::string& name : names_) {
      if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string_view rest = std::string_view(name).substr(prefix.size());
      if (rest.find_first_not_of("0123456789") == std::string_view::npos) ++n;
    }
    return n;
  }

  // what each used column is: its header index and check, in the order of a row's values
  struct Used {
    int header;
    Kind kind;
  };
  std::vector<Used> used;
  // appends the used columns `names`, returning the first one's value index
  int use(const std::vector<std::string>& names, Kind kind) {
    const int first = static_cast<int>(used.size());
    for (const std::string& name : names) used.push_back({require(name), kind});
    return first;
  }
  const std::string& name(int header) const { return names_[static_cast<std::size_t>(header)]; }
  std::size_t size() const { return names_.size(); }

 private:
  std::string path_;
  std::vector<std::string> names_;
  std::unordered_map<std::string, int> index_;
  std::string needs_;
};

std::vector<std::string> numbered(const std::string& prefix, int count, int first = 1) {
  std::vector<std::string> out;
  for (int k = 0; k < count; ++k) out.push_back(fmt::format("{}{}", prefix, first + k));
  return out;
}

std::vector<std::string> on_axes(const std::string& prefix, const std::vector<std::string>& axes) {
  std::vector<std::string> out;
  for (const std::string& a : axes) out.push_back(prefix + a);
  return out;
}

// The header's column names: each named, none twice.
std::vector<std::string> header_names(const std::string& path, const std::vector<std::string_view>& lines) {
  if (lines.empty()) throw LogError(path + ":1: error: empty file: the first line must name the columns");
  const auto header_fields = split_fields(lines.front());
  if (header_fields.size() == 1 && header_fields.front().empty())
    throw LogError(path + ":1: error: the first line is empty: it must name the columns");
  std::vector<std::string> names;
  std::unordered_map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < header_fields.size(); ++i) {
    const std::string name(header_fields[i]);
    if (name.empty()) throw LogError(fmt::format("{}:1: error: column {} has no name", path, i + 1));
    const auto [it, added] = seen.emplace(name, i);
    if (!added)
      throw LogError(fmt::format("{}:1: error: column '{}' is named twice (columns {} and {})", path, name,
                                 it->second + 1, i + 1));
    names.push_back(name);
  }
  return names;
}

// Which columns hold the task quantities: world-frame ones, from the *_world columns for a graph
// with a rotated task frame, and for any graph when the log has them (a log recorded with a
// rotated task frame has ee.*, ee_velocity.*, f_sensed.* in that frame).
struct TaskColumns {
  bool log_has_world = false;
  std::string ee, ee_velocity, force;  // prefixes
  std::string needs;                   // what replay needs, for the errors
};
TaskColumns task_columns(const Graph& graph, const std::vector<std::string>& names) {
  TaskColumns c;
  const bool rotated = graph.task_frame().rotated;
  for (const std::string& name : names)
    c.log_has_world = c.log_has_world || name.rfind(ls::prefix(ls::kEeWorld), 0) == 0;
  const bool world = rotated || c.log_has_world;
  c.ee = ls::prefix(world ? ls::kEeWorld : ls::kEe);
  c.ee_velocity = ls::prefix(world ? ls::kEeVelocityWorld : ls::kEeVelocity);
  c.force = ls::prefix(world ? ls::kFSensedWorld : ls::kFSensed);
  std::string axis_list;
  for (const std::string& a : graph.axis_names()) axis_list += (axis_list.empty() ? "" : ", ") + a;
  c.needs = fmt::format(
      "t, q.<j>, dq.<j>, {}<axis>, {}<axis>, J.<axis>.<j> and {}<axis> or the raw wrench.fx .. wrench.tz "
      "(axes {})",
      c.ee, c.ee_velocity, c.force, axis_list);
  return c;
}

// The number of joints: the q.<j> columns, at least one and at most kMaxJoints.
int joint_count(const Columns& columns, const std::string& needs) {
  const int joints = columns.count_numbered(ls::prefix(ls::kQ));
  if (joints == 0) {
    columns.fail(
        "no robot state columns (q.<j>, dq.<j>, J.<axis>.<j>): a trace.csv has them when its scenario runs with "
        "`outputs.robot_state: true` (mvdc run --set outputs.robot_state=true); replay needs " +
        needs + " (docs/replay.md)");
  }
  if (joints > kMaxJoints) columns.fail(fmt::format("{} joints (q.1 .. q.{}): at most {}", joints, joints, kMaxJoints));
  return joints;
}

// A per-joint family PREFIX<j> has exactly the q.<j> columns' count; false when an optional one
// is absent.
bool joint_family(const Columns& columns, const std::string& prefix, int joints, bool required) {
  const int n = columns.count_numbered(prefix);
  if (n == 0 && !required) return false;
  if (n != joints && n != 0)
    columns.fail(fmt::format("the joint columns disagree: {} q.<j> columns, but {} {}<j> columns", joints, n, prefix));
  for (const std::string& name : numbered(prefix, joints)) columns.require(name);
  return true;
}

// The orientation of an arm that reports it: all of its columns or none; the first value's index, or -1.
int use_orientation(Columns& columns, int joints) {
  std::vector<std::string> orientation_names = ls::names(ls::kOrientation, {});
  ls::append(orientation_names, ls::kAngularVelocity, {});
  bool any_orientation = false;
  for (const std::string& name : orientation_names) any_orientation = any_orientation || columns.has(name);
  for (std::size_t c = 0; c < ls::kJAngular.components.size(); ++c)
    any_orientation = any_orientation || columns.count_numbered(ls::component(ls::kJAngular, c)) > 0;
  if (!any_orientation) return -1;
  const int orientation = columns.use(orientation_names, Kind::kFinite);
  for (std::size_t c = 0; c < ls::kJAngular.components.size(); ++c) {
    const std::string prefix = ls::component(ls::kJAngular, c);
    joint_family(columns, prefix, joints, true);
    columns.use(numbered(prefix, joints), Kind::kFinite);
  }
  return orientation;
}

// Proximity channels 0..7, each optional: per channel its value's index, or -1.
std::vector<int> use_proximity(Columns& columns) {
  std::vector<int> proximity(kMaxProximityChannels, -1);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string& name = columns.name(static_cast<int>(i));
    const std::string prefix = ls::prefix(ls::kProximity);
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string_view channel = std::string_view(name).substr(prefix.size());
    if (channel.empty() || channel.find_first_not_of("0123456789") != std::string_view::npos) continue;
    const int p = std::atoi(std::string(channel).c_str());
    if (channel.size() > 1 || p >= kMaxProximityChannels)
      columns.fail(
          fmt::format("column '{}': the controller reads proximity channels 0 .. {}", name, kMaxProximityChannels - 1));
    proximity[static_cast<std::size_t>(p)] = columns.use({name}, Kind::kData);
  }
  return proximity;
}

// One row's used values into `row`, each checked as its column's kind.
void parse_row(const std::string& path, int line, std::string_view text_line, const Columns& columns, double* row) {
  if (trim_field(text_line).empty())
    throw LogError(fmt::format("{}:{}: error: empty line (the header names {} columns)", path, line, columns.size()));
  const auto fields = split_fields(text_line);
  if (fields.size() != columns.size()) {
    throw LogError(fmt::format("{}:{}: error: {} field{}, but the header names {} columns{}", path, line, fields.size(),
                               fields.size() == 1 ? "" : "s", columns.size(),
                               fields.size() < columns.size() ? " (a truncated row?)" : ""));
  }
  for (std::size_t u = 0; u < columns.used.size(); ++u) {
    const Columns::Used& used = columns.used[u];
    const std::string_view field = fields[static_cast<std::size_t>(used.header)];
    const std::string& name = columns.name(used.header);
    double v = 0.0;
    if (!parse_number(field, v))
      throw LogError(fmt::format("{}:{}: error: column '{}': '{}' is not a number", path, line, name, field));
    if (used.kind == Kind::kFinite && !std::isfinite(v)) {
      throw LogError(fmt::format(
          "{}:{}: error: column '{}': '{}' is not finite (t, the robot state and the recorded commands must be)", path,
          line, name, field));
    }
    if (used.kind == Kind::kCounter && !(v >= 0.0 && v <= 9007199254740992.0 && v == std::floor(v)))
      throw LogError(
          fmt::format("{}:{}: error: column '{}': '{}' is not a whole number >= 0", path, line, name, field));
    row[u] = v;
  }
}

// Row r's t (s) against the rows before: increasing, evenly spaced at the graph's control period.
void check_time(const std::string& path, int line, std::size_t r, double t, double before, double first,
                double period) {
  const double expected = first + static_cast<double>(r) * period;
  if (!(t > before)) {
    throw LogError(
        fmt::format("{}:{}: error: t = {} s does not increase (the row before has t = {} s)", path, line, t, before));
  }
  if (std::abs(t - expected) > kTimeTolerance) {
    throw LogError(fmt::format(
        "{}:{}: error: t = {} s, expected {} s: the rows must be one control period ({} s, the graph's) apart", path,
        line, t, expected, period));
  }
}

}  // namespace

ReplayLog ReplayLog::read(const std::string& path, const Graph& graph) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw LogError(path + ": error: is a directory, not a CSV file");
  std::string text;
  const std::vector<std::string_view> lines = read_log_lines(path, text);
  const std::vector<std::string> names = header_names(path, lines);

  // the columns this graph needs
  const std::vector<std::string>& axes = graph.axis_names();
  const TaskColumns task = task_columns(graph, names);
  Columns columns(path, names, task.needs);

  ReplayLog log;
  log.path_ = path;
  log.axes_ = static_cast<int>(axes.size());
  log.t_ = columns.use(ls::names(ls::kT, {}), Kind::kFinite);
  const int joints = joint_count(columns, task.needs);
  log.joints_ = joints;
  joint_family(columns, ls::prefix(ls::kQ), joints, true);
  log.q_ = columns.use(numbered(ls::prefix(ls::kQ), joints), Kind::kFinite);
  joint_family(columns, ls::prefix(ls::kDq), joints, true);
  log.dq_ = columns.use(numbered(ls::prefix(ls::kDq), joints), Kind::kFinite);
  log.x_ = columns.use(on_axes(task.ee, axes), Kind::kFinite);
  log.dx_ = columns.use(on_axes(task.ee_velocity, axes), Kind::kFinite);
  for (const std::string& a : axes) joint_family(columns, ls::prefix(ls::kJ) + a + ".", joints, true);
  log.J_ = static_cast<int>(columns.used.size());
  for (const std::string& a : axes) columns.use(numbered(ls::prefix(ls::kJ) + a + ".", joints), Kind::kFinite);

  // the force: the sensed force, or (a graph with sensor:) the raw wrench; both when both are there
  const std::vector<std::string> wrench = ls::names(ls::kWrench, {});
  bool any_wrench = false;
  for (const std::string& name : wrench) any_wrench = any_wrench || columns.has(name);
  if (any_wrench) log.wrench_ = columns.use(wrench, Kind::kData);
  bool any_force = false;
  for (const std::string& a : axes) any_force = any_force || columns.has(task.force + a);
  if (any_force || !any_wrench) log.force_ = columns.use(on_axes(task.force, axes), Kind::kData);

  log.orientation_ = use_orientation(columns, joints);
  log.proximity_ = use_proximity(columns);
  const std::vector<std::string> force_sample = ls::names(ls::kForceSample, {});
  if (columns.has(force_sample[0])) log.force_sample_ = columns.use(force_sample, Kind::kCounter);
  // the recorded commands, to compare with
  const std::string tau = ls::prefix(ls::kTau), q_cmd = ls::prefix(ls::kQCmd);
  if (joint_family(columns, tau, joints, false)) log.tau_ = columns.use(numbered(tau, joints), Kind::kFinite);
  if (joint_family(columns, q_cmd, joints, false)) log.q_cmd_ = columns.use(numbered(q_cmd, joints), Kind::kFinite);
  // the log's task-frame tool position beside its world one: what tells the log's task frame
  bool task_position = task.log_has_world;
  const std::string ee = ls::prefix(ls::kEe);
  for (const std::string& a : axes) task_position = task_position && columns.has(ee + a);
  const int task_x = task_position ? columns.use(on_axes(ee, axes), Kind::kFinite) : -1;

  // the rows
  log.width_ = columns.used.size();
  const std::size_t rows = lines.size() - 1;
  if (rows == 0) throw LogError(fmt::format("{}:2: error: no rows after the header", path));
  log.values_.resize(rows * log.width_);
  const std::size_t t = static_cast<std::size_t>(log.t_);
  const double period = graph.control_period();
  for (std::size_t r = 0; r < rows; ++r) {
    const int line = static_cast<int>(r) + 2;
    double* row = log.values_.data() + r * log.width_;
    parse_row(path, line, lines[r + 1], columns, row);
    if (r > 0) check_time(path, line, r, row[t], log.values_[(r - 1) * log.width_ + t], log.values_[t], period);
  }
  log.rows_ = rows;
  if (task_x >= 0) log.check_frame(graph, task_x);
  return log;
}

void ReplayLog::check_frame(const Graph& graph, int task_x) {
  const TaskFrame& frame = graph.task_frame();
  const std::vector<std::string>& axes = graph.axis_names();
  AxisVector world(axes_);
  for (std::size_t r = 0; r < rows_; ++r) {
    for (int a = 0; a < axes_; ++a) world[a] = at(r, x_ + a);
    const AxisVector expected = frame.to_task(world);  // the graph's ee.*, m
    for (int a = 0; a < axes_; ++a) {
      const double logged = at(r, task_x + a);
      if (std::abs(logged - expected[a]) <= kFrameTolerance) continue;
      const std::string& axis = axes[static_cast<std::size_t>(a)];
      if (frame.rotated) {
        throw LogError(fmt::format(
            "{}:{}: error: the log was recorded in another task frame than the graph's: its ee.{} = {:.6g} m, "
            "but the graph's task_frame ({}) puts its ee_world.* at ee.{} = {:.6g} m; replay it through a graph with "
            "the task frame it was recorded in",
            path_, line(r), axis, logged, frame.description, axis, expected[a]));
      }
      warnings_.push_back(fmt::format(
          "{}:{}: warning: the log was recorded in a rotated task frame (its ee.{} = {:.6g} m, ee_world.{} = {:.6g} m) "
          "and the graph has none: replay reads the world frame's ee_world.*, ee_velocity_world.*, "
          "f_sensed_world.*",
          path_, line(r), axis, logged, axis, world[a]));
      return;
    }
  }
}

void ReplayLog::fill(std::size_t row, RobotState& robot, SensorSignals& sensors) const {
  const double* v = values_.data() + row * width_;
  for (int j = 0; j < joints_; ++j) {
    robot.q[j] = v[q_ + j];
    robot.dq[j] = v[dq_ + j];
  }
  for (int a = 0; a < axes_; ++a) {
    robot.x[a] = v[x_ + a];
    robot.dx[a] = v[dx_ + a];
    for (int j = 0; j < joints_; ++j) robot.J(a, j) = v[J_ + a * joints_ + j];
  }
  robot.has_orientation = orientation_ >= 0;
  if (robot.has_orientation) {
    const double* o = v + orientation_;
    robot.orientation = Eigen::Quaterniond(o[0], o[1], o[2], o[3]);
    robot.angular_velocity = Eigen::Vector3d(o[4], o[5], o[6]);
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < joints_; ++j) robot.J_angular(k, j) = o[7 + k * joints_ + j];
    }
  }
  robot.has_task_inertia = false;  // a log carries none (docs/replay.md)
  for (int a = 0; a < axes_; ++a) sensors.force[a] = force_ >= 0 ? v[force_ + a] : 0.0;
  for (int k = 0; k < 6; ++k) sensors.wrench[k] = wrench_ >= 0 ? v[wrench_ + k] : 0.0;
  for (std::size_t p = 0; p < proximity_.size(); ++p)
    sensors.proximity[p] = proximity_[p] >= 0 ? v[proximity_[p]] : std::numeric_limits<double>::infinity();
  sensors.force_sample = force_sample_ >= 0 ? static_cast<std::uint64_t>(v[force_sample_]) : 0;
}

}  // namespace mvdc::sim
