#include "layers/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "framework/graph_keys.h"
#include "framework/task_frame.h"
#include "layers/path_profile.h"
#include "layers/rotation_path.h"

namespace mvdc {

namespace {

// State layout (doubles): the period count n since the reset, the plan (0: the waypoints, 1: a
// goal), the goal's first period and duration (s), the start position, the goal quintic's
// coefficients c0..c5 (axes each; x(t) = sum c_k t^k, t from the goal's first period) and the
// goal position (what read_input returns); then, for a path that turns the tool, the orientation
// part (Trajectory::orientation_offset).
constexpr std::size_t kPeriods = 0, kPlan = 1, kGoalStart = 2, kGoalDuration = 3, kStart = 4;
std::size_t coefficient_offset(int axes) { return kStart + static_cast<std::size_t>(axes); }
std::size_t goal_offset(int axes) { return kStart + 7 * static_cast<std::size_t>(axes); }
// The goal's turn, at the start of the orientation part: where it starts q0 (w x y z), where it
// ends (w x y z), its rpy as given (deg, task frame; what read_input returns) and the coefficients
// c0..c5 of theta(t) (3 each, in q0's frame).
constexpr std::size_t kGoalFrom = 0, kGoalTarget = 4, kGoalRpy = 8, kGoalTurnCoefficients = 11, kGoalTurnSize = 29;

// A unit quaternion stored as w, x, y, z.
Eigen::Quaterniond quaternion_at(const double* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }
void store_quaternion(const Eigen::Quaterniond& q, double* out) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

}  // namespace

Trajectory::Trajectory(std::vector<Waypoint> waypoints, AxisVector start, Interpolation interpolation, bool loop,
                       int axes, double period, std::vector<std::optional<Eigen::Quaterniond>> orientations,
                       const Eigen::Matrix3d& task_frame)
    : waypoints_(std::move(waypoints)), start_(std::move(start)), interpolation_(interpolation), loop_(loop),
      axes_(axes), period_(period), orientations_(std::move(orientations)), task_frame_(task_frame) {
  if (!orientations_.empty() && orientations_.size() != waypoints_.size())
    throw std::invalid_argument("a trajectory's orientations must be one per waypoint (or none)");
}

std::size_t Trajectory::orientation_offset() const { return goal_offset(axes_) + static_cast<std::size_t>(axes_); }
std::size_t Trajectory::resolved_offset() const { return orientation_offset() + kGoalTurnSize; }

std::size_t Trajectory::state_size() const {
  if (!turns_tool()) return orientation_offset();
  return segment_rotation_offset() + 3 * (waypoints_.size() + 1);
}

// The segment of the path at `t` s after the reset: the waypoint it runs to (k), where it starts
// (time t0, position `from`), its duration and tau in [0, 1); or the end (`done`, without loop).
// `wrapped`: the loop's pass runs the first segment from the last waypoint.
struct Trajectory::Segment {
  bool done = false, wrapped = false;
  std::size_t k = 0;
  double t0 = 0.0, d = 0.0, tau = 0.0;
  const double* from = nullptr;
};

Trajectory::Segment Trajectory::segment_at(double t, const double* start) const {
  Segment g;
  const double end = waypoints_.back().time;
  const double* from = start;
  if (t >= end) {
    if (!loop_) {
      g.done = true;
      return g;
    }
    // the loop: the waypoints again, the first segment now from the last waypoint
    t = std::fmod(t - end, end);
    from = waypoints_.back().position.data();
    g.wrapped = true;
  }
  const auto next = std::upper_bound(waypoints_.begin(), waypoints_.end(), t,
                                     [](double time, const Waypoint& w) { return time < w.time; });
  g.k = static_cast<std::size_t>(next - waypoints_.begin());
  g.t0 = g.k == 0 ? 0.0 : waypoints_[g.k - 1].time;
  g.from = g.k == 0 ? from : waypoints_[g.k - 1].position.data();
  g.d = waypoints_[g.k].time - g.t0;
  g.tau = (t - g.t0) / g.d;
  g.wrapped = g.wrapped && g.k == 0;
  return g;
}

void Trajectory::path_at(const Segment& g, NodeMotion& m) const {
  if (g.done) {
    m.x = waypoints_.back().position;
    m.dx.setZero();
    m.ddx.setZero();
    return;
  }
  const double* p0 = g.from;
  const AxisVector& p1 = waypoints_[g.k].position;
  const double d = g.d, tau = g.tau;
  for (int a = 0; a < axes_; ++a) {
    const double h = p1[a] - p0[a];
    if (interpolation_ == Interpolation::kLinear) {
      m.x[a] = p0[a] + h * tau;
      m.dx[a] = h / d;
      m.ddx[a] = 0.0;
    } else {
      const PathProfile p = min_jerk(tau);
      m.x[a] = p0[a] + h * p.s;
      m.dx[a] = h * p.ds / d;
      m.ddx[a] = h * p.dds / (d * d);
    }
  }
}

void Trajectory::orientation_at(const Segment& g, std::span<const double> state, NodeMotion& m) const {
  const std::size_t n = waypoints_.size();
  const double* resolved = state.data() + resolved_offset();  // q_0 (the start), q_1 .. q_n
  if (g.done) {
    m.orientation = quaternion_at(resolved + 4 * n);
    m.angular_velocity.setZero();
    m.angular_acceleration.setZero();
    return;
  }
  // from q_{k} (the waypoint before, or the start) along phi_{k+1}; the loop's pass from q_n along phi_loop
  const double* from = g.wrapped ? resolved + 4 * n : resolved + 4 * g.k;
  const double* phi_data = state.data() + segment_rotation_offset() + 3 * (g.wrapped ? n : g.k);
  const Eigen::Vector3d phi(phi_data[0], phi_data[1], phi_data[2]);
  double s = g.tau, ds = 1.0 / g.d, dds = 0.0;
  if (interpolation_ == Interpolation::kMinJerk) {
    const PathProfile p = min_jerk(g.tau);
    s = p.s;
    ds = p.ds / g.d;
    dds = p.dds / (g.d * g.d);
  }
  const Eigen::Quaterniond q0 = quaternion_at(from);
  m.orientation = q0 * rotation_exp(s * phi);
  m.angular_velocity = q0 * (phi * ds);
  m.angular_acceleration = q0 * (phi * dds);
}

void Trajectory::goal_at(double t, std::span<const double> state, NodeMotion& m) const {
  const double d = state[kGoalDuration];
  const double* goal = state.data() + goal_offset(axes_);
  if (t >= d) {
    for (int a = 0; a < axes_; ++a) m.x[a] = goal[a];
    m.dx.setZero();
    m.ddx.setZero();
    return;
  }
  const double* c = state.data() + coefficient_offset(axes_);
  for (int a = 0; a < axes_; ++a) {
    const PathProfile p = quintic_at(c + a, static_cast<std::size_t>(axes_), t);
    m.x[a] = p.s;
    m.dx[a] = p.ds;
    m.ddx[a] = p.dds;
  }
}

void Trajectory::goal_orientation_at(double t, std::span<const double> state, NodeMotion& m) const {
  const double* turn = state.data() + orientation_offset();
  if (t >= state[kGoalDuration]) {
    m.orientation = quaternion_at(turn + kGoalTarget);
    m.angular_velocity.setZero();
    m.angular_acceleration.setZero();
    return;
  }
  // theta(t): a quintic per component from 0 (q0) to phi (the goal), in q0's frame
  Eigen::Vector3d theta, dtheta, ddtheta;
  for (int i = 0; i < 3; ++i) {
    const PathProfile p = quintic_at(turn + kGoalTurnCoefficients + i, 3, t);
    theta[i] = p.s;
    dtheta[i] = p.ds;
    ddtheta[i] = p.dds;
  }
  const Eigen::Quaterniond q0 = quaternion_at(turn + kGoalFrom);
  const RotationRates rates = rotation_rates(theta, dtheta, ddtheta);
  m.orientation = q0 * rotation_exp(theta);
  m.angular_velocity = q0 * rates.omega;
  m.angular_acceleration = q0 * rates.alpha;
}

void Trajectory::evaluate(std::span<const double> state, NodeMotion& m) const {
  const double n = state[kPeriods];
  const bool path = state[kPlan] == 0.0;
  const Segment g = path ? segment_at(n * period_, state.data() + kStart) : Segment{};
  if (path) path_at(g, m);
  else goal_at((n - state[kGoalStart]) * period_, state, m);
  if (!turns_tool()) return;
  m.has_orientation = true;
  if (path) {
    orientation_at(g, state, m);
  } else {
    goal_orientation_at((n - state[kGoalStart]) * period_, state, m);
  }
}

bool Trajectory::reached_end(std::span<const double> state) const {
  const double n = state[kPeriods];
  // the same comparisons as evaluate(): done from the first period that holds the end
  if (state[kPlan] != 0.0) return (n - state[kGoalStart]) * period_ >= state[kGoalDuration];
  return !loop_ && n * period_ >= waypoints_.back().time;
}

void Trajectory::reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const {
  std::fill(state.begin(), state.end(), 0.0);
  const AxisVector& start = start_.size() > 0 ? start_ : context.tool_position;
  std::copy(start.data(), start.data() + axes_, state.begin() + static_cast<std::ptrdiff_t>(kStart));
  const AxisVector& last = waypoints_.back().position;
  std::copy(last.data(), last.data() + axes_, state.begin() + static_cast<std::ptrdiff_t>(goal_offset(axes_)));
  if (turns_tool()) {
    if (!context.robot.has_orientation) {
      throw std::invalid_argument(
          "the trajectory's waypoints give orientations, but the robot state has no orientation");
    }
    // q_0 = the tool's, each waypoint's own or the one before; phi_k = log(q_{k-1}^-1 q_k)
    double* resolved = state.data() + resolved_offset();
    double* phi = state.data() + segment_rotation_offset();
    Eigen::Quaterniond previous = context.robot.orientation.normalized();
    store_quaternion(previous, resolved);
    for (std::size_t k = 0; k < waypoints_.size(); ++k) {
      const Eigen::Quaterniond q = orientations_[k] ? *orientations_[k] : previous;
      store_quaternion(q, resolved + 4 * (k + 1));
      Eigen::Map<Eigen::Vector3d>(phi + 3 * k) = rotation_log(previous.conjugate() * q);
      previous = q;
    }
    const Eigen::Quaterniond first = quaternion_at(resolved + 4);
    Eigen::Map<Eigen::Vector3d>(phi + 3 * waypoints_.size()) = rotation_log(previous.conjugate() * first);
    // the goal input reads back the last waypoint's orientation, in the task frame
    double* turn = state.data() + orientation_offset();
    store_quaternion(previous, turn + kGoalTarget);
    Eigen::Map<Eigen::Vector3d>(turn + kGoalRpy) = matrix_rpy(task_frame_.transpose() * previous.toRotationMatrix());
  }
  evaluate(state, self);
}

void Trajectory::advance(const NodeMotion*, const AxisVector&, double, NodeMotion& self,
                         std::span<double> state) const {
  state[kPeriods] += 1.0;  // an integer count: exact far beyond any run's length
  evaluate(state, self);
}

std::vector<InputDecl> Trajectory::inputs() const {
  if (turns_tool()) {
    return {{"goal", axes_ + 4, "m, deg, s",
             "[position..., roll, pitch, yaw, duration]: a min-jerk segment from the current motion to rest at "
             "position and at the orientation rpy (deg, task frame) over duration (> 0, else ignored); replaces the "
             "path",
             false}};
  }
  return {{"goal", axes_ + 1, "m, s",
           "[position..., duration]: a min-jerk segment from the current motion to rest at position over duration "
           "(> 0, else ignored); replaces the path",
           false}};
}

void Trajectory::read_input(int, std::span<const double> state, std::span<double> out) const {
  const double* goal = state.data() + goal_offset(axes_);
  std::copy(goal, goal + axes_, out.begin());
  std::size_t next = static_cast<std::size_t>(axes_);
  if (turns_tool()) {
    const double* rpy = state.data() + orientation_offset() + kGoalRpy;
    for (int i = 0; i < 3; ++i) out[next++] = rpy[i];
  }
  out[next] = state[kGoalDuration];
}

void Trajectory::write_input(int, std::span<const double> values, NodeMotion& self, std::span<double> state) const {
  const std::size_t axes = static_cast<std::size_t>(axes_);
  const double d = values[turns_tool() ? axes + 3 : axes];
  if (!(d > 0.0)) return;  // no segment of zero length: the goal is ignored (docs/tasks.md)
  // the quintic from (x0, v0, a0) at t = 0 to (g, 0, 0) at t = d
  double* c = state.data() + coefficient_offset(axes_);
  double* goal = state.data() + goal_offset(axes_);
  for (std::size_t a = 0; a < axes; ++a) {
    const auto i = static_cast<Eigen::Index>(a);
    quintic(self.x[i], self.dx[i], self.ddx[i], values[a] - self.x[i], d, c + a, axes);
    goal[a] = values[a];
  }
  state[kPlan] = 1.0;
  state[kGoalStart] = state[kPeriods];
  state[kGoalDuration] = d;
  if (!turns_tool()) return;
  // the turn: theta from 0 at q0 (the current orientation, with its omega and alpha in q0's frame)
  // to phi = log(q0^-1 q_goal) (the short way) at rest
  double* turn = state.data() + orientation_offset();
  const Eigen::Quaterniond q0 = self.orientation.normalized();
  const Eigen::Quaterniond target(task_frame_ * rpy_matrix(values[axes], values[axes + 1], values[axes + 2]));
  const Eigen::Vector3d phi = rotation_log(q0.conjugate() * target);
  const Eigen::Vector3d w0 = q0.conjugate() * self.angular_velocity, a0 = q0.conjugate() * self.angular_acceleration;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto j = static_cast<Eigen::Index>(i);
    quintic(0.0, w0[j], a0[j], phi[j], d, turn + kGoalTurnCoefficients + i, 3);
    turn[kGoalRpy + i] = values[axes + i];
  }
  store_quaternion(q0, turn + kGoalFrom);
  store_quaternion(q0 * rotation_exp(phi), turn + kGoalTarget);
}

std::vector<std::pair<std::string, std::string>> Trajectory::derived_values() const {
  std::string points;
  for (const Waypoint& w : waypoints_) {
    if (!points.empty()) points += ", ";
    points += fmt::format("{} at {:g} s", format_vector(w.position), w.time);
  }
  std::vector<std::pair<std::string, std::string>> out = {
      {"start", start_.size() > 0 ? format_vector(start_) : std::string("the tool at reset")}, {"waypoints", points}};
  if (turns_tool()) {
    std::string turns;
    for (const auto& q : orientations_) {
      if (!turns.empty()) turns += ", ";
      turns += q ? fmt::format("[{:.6g}, {:.6g}, {:.6g}, {:.6g}]", q->w(), q->x(), q->y(), q->z()) : "kept";
    }
    out.emplace_back("orientations (world, w x y z)", turns);
  }
  return out;
}

std::optional<NodeLinearModel> Trajectory::linear_model() const {
  NodeLinearModel m;
  m.kind = NodeLinearModel::Kind::kFixedPoint;
  m.position = waypoints_.back().position;
  m.notes.push_back("the trajectory is analysed at rest at its last waypoint (the path's motion is not modelled)");
  return m;
}

namespace {

// The keys of one waypoint (a mapping under `waypoints:`).
const std::vector<ParamDecl>& waypoint_keys() {
  static const std::vector<ParamDecl> keys = {
      required(axis_vector_param("position", "m", "the waypoint")),
      positive(number_param("time", "s", "when the path reaches it, after the reset")),
      positive(number_param("duration", "s", "how long the segment to it takes")),
      custom_param("orientation", "mapping", "",
                   "the tool orientation it reaches, in the task frame: `{rpy: [...]}` or `{rotation_axis: [...], "
                   "rotation_angle: deg}` (nodes.<trajectory>.waypoints[k].orientation); absent: the one before"),
  };
  return keys;
}

// A path's waypoints and their orientations (world frame; empty when no waypoint gives one).
struct WaypointList {
  std::vector<Trajectory::Waypoint> points;
  std::vector<std::optional<Eigen::Quaterniond>> orientations;
};

// The task frame's rotation in the world (the identity without one).
Eigen::Matrix3d task_frame_rotation(const BuildContext& ctx) {
  return ctx.task_frame && ctx.task_frame->rotated ? ctx.task_frame->rotation : Eigen::Matrix3d::Identity();
}

// The waypoints of `ctx` as (position, arrival time) and orientation, reporting every error; nullopt
// when any.
std::optional<WaypointList> read_waypoints(const BuildContext& ctx) {
  const std::size_t errors = ctx.diagnostics.size();
  const auto list = ctx.config.find("waypoints");
  if (!list) {
    ctx.diagnostics.error(ctx.config.mark(), ctx.config.child_path("waypoints"), "missing required key");
    return std::nullopt;
  }
  if (!list->is_sequence()) {
    ctx.diagnostics.error(list->mark(), list->path(),
                          fmt::format("expected a list of waypoints ({{position, time}} or {{position, duration}}), "
                                      "found {}",
                                      list->describe()));
    return std::nullopt;
  }
  if (list->size() == 0) {
    ctx.diagnostics.error(list->mark(), list->path(), "expected at least one waypoint, found an empty list");
    return std::nullopt;
  }
  WaypointList out;
  bool any_orientation = false;
  // a waypoint's orientation in the world: R_frame R
  const Eigen::Matrix3d frame = task_frame_rotation(ctx);
  enum class Scheme { kUnknown, kTime, kDuration };
  Scheme scheme = Scheme::kUnknown;
  std::size_t scheme_from = 0;
  double previous = 0.0;  // arrival time of the previous waypoint (the start: 0)
  for (std::size_t i = 0; i < list->size(); ++i) {
    const ConfigNode item = list->at(i);
    MappingReader reader(item, ctx.diagnostics);
    if (!reader.ok()) continue;
    const std::size_t before = ctx.diagnostics.size();
    const ParamValues v = read_params(waypoint_keys(), reader, ctx.axes(), ctx.diagnostics);
    std::optional<Eigen::Quaterniond> orientation;
    if (const auto node = reader.take("orientation")) {
      if (const std::optional<Rotation> r = read_rotation(*node, waypoint_orientation_keys(), ctx.diagnostics)) {
        orientation = Eigen::Quaterniond(Eigen::Matrix3d(frame * r->matrix)).normalized();
        any_orientation = true;
      }
    }
    reader.finish();
    if (ctx.diagnostics.size() != before) continue;
    const bool has_time = v.given("time"), has_duration = v.given("duration");
    if (has_time && has_duration) {
      ctx.diagnostics.error(item.mark(), item.path(), "gives both `time` and `duration`: give one");
      continue;
    }
    if (!has_time && !has_duration) {
      ctx.diagnostics.error(item.mark(), item.path(),
                            "missing `time` (when the path reaches the waypoint, s) or `duration` (of the segment to "
                            "it, s)");
      continue;
    }
    const Scheme mine = has_time ? Scheme::kTime : Scheme::kDuration;
    if (scheme == Scheme::kUnknown) {
      scheme = mine;
      scheme_from = i;
    } else if (mine != scheme) {
      ctx.diagnostics.error(item.mark(), item.path(),
                            fmt::format("gives `{}` but waypoint {} gives `{}`: use one scheme for every waypoint",
                                        has_time ? "time" : "duration", scheme_from, has_time ? "duration" : "time"));
      continue;
    }
    double time = 0.0;
    if (has_time) {
      time = v.number("time");
      if (!(time > previous)) {
        ctx.diagnostics.error(v.mark("time"), v.path("time"),
                              fmt::format("times must increase: found {:g} after {:g}", time, previous));
        continue;
      }
    } else {
      time = previous + v.number("duration");
    }
    previous = time;
    out.points.push_back({v.vector("position"), time});
    out.orientations.push_back(orientation);
  }
  if (ctx.diagnostics.size() != errors) return std::nullopt;
  if (!any_orientation) out.orientations.clear();
  return out;
}

}  // namespace

NodeType trajectory_type() {
  NodeType t;
  t.name = "trajectory";
  t.summary = "a reference that moves through waypoints in time (linear or min-jerk segments), then holds or loops";
  t.role = NodeRole::kSource;
  t.params = {
      required(custom_param("waypoints", "list of mappings", "",
                            "each `{position: [...], time: s}` (reached at that time after the reset) or "
                            "`{position: [...], duration: s}` (the segment to it takes that long); one scheme for "
                            "the whole list; times increase, durations are positive. A waypoint may add "
                            "`orientation:` (the tool orientation it reaches: "
                            "nodes.<trajectory>.waypoints[k].orientation)")),
      axis_vector_param("start", "m", "where the path starts at the reset (absent: the tool position at reset)"),
      with_default(choice_param("interpolation", {"linear", "min_jerk"},
                                "constant-velocity segments, or quintic rest-to-rest segments (continuous velocity "
                                "and acceleration)"),
                   std::string("min_jerk")),
      with_default(bool_param("loop", "after the last waypoint, run the waypoints again from it (else hold there)"),
                   false),
  };
  t.make = [](const BuildContext& ctx) -> std::unique_ptr<Node> {
    auto waypoints = read_waypoints(ctx);
    if (!waypoints) return nullptr;
    const auto interpolation = ctx.params.choice("interpolation") == "linear" ? Trajectory::Interpolation::kLinear
                                                                              : Trajectory::Interpolation::kMinJerk;
    AxisVector start;
    if (ctx.params.has("start")) start = ctx.params.vector("start");
    return std::make_unique<Trajectory>(std::move(waypoints->points), start, interpolation, ctx.params.boolean("loop"),
                                        ctx.axes(), ctx.control_period, std::move(waypoints->orientations),
                                        task_frame_rotation(ctx));
  };
  return t;
}

}  // namespace mvdc
