#include "runner/view_page.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <variant>

#include <fmt/format.h>

#include "runner/closed_loop.h"
#include "runner/metric_recorder.h"
#include "scenario/robots/robot_type.h"
#include "scenario/shapes/shape_type.h"
#include "sim/planar_arm.h"
#include "sim/urdf_chain.h"

#ifndef MVDC_VIEWER_DIR
#define MVDC_VIEWER_DIR ""
#endif

namespace mvdc::sim {

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A JSON string literal; "</" is written "<\/" and "<!" "\u003c!" so that no text (a URDF's
// comment) ends the page's <script> early or changes how the browser reads it.
std::string json_string(const std::string& s) {
  std::string out;
  out.reserve(s.size() + s.size() / 16 + 2);
  out += '"';
  char previous = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    switch (ch) {
      case '<': out += i + 1 < s.size() && s[i + 1] == '!' ? "\\u003c" : "<"; break;
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '/': out += previous == '<' ? "\\/" : "/"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20) out += fmt::format("\\u{:04x}", static_cast<int>(ch));
        else out += ch;
    }
    previous = ch;
  }
  out += '"';
  return out;
}

// A number as JSON: the shortest text that reads back as the same double; null when not finite.
std::string json_number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }

std::string json_vector(const Eigen::Vector3d& v) {
  return fmt::format("[{},{},{}]", json_number(v.x()), json_number(v.y()), json_number(v.z()));
}

// The columns of a trace.csv: its header's names and the values of each row.
struct TraceTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  }
};

TraceTable parse_trace(const std::string& text) {
  TraceTable t;
  std::istringstream in(text);
  std::string line;
  if (std::getline(in, line)) {
    std::string name;
    std::istringstream header(line);
    while (std::getline(header, name, ',')) t.names.push_back(name);
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    row.reserve(t.names.size());
    const char* p = line.c_str();
    while (*p) {
      char* end = nullptr;
      row.push_back(std::strtod(p, &end));
      p = *end == ',' ? end + 1 : end + std::strlen(end);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

// World index (0 x, 1 y, 2 z) of a task axis by its name, -1 for a non-translation axis.
int world_index(const std::string& axis) {
  if (axis == "x") return 0;
  if (axis == "y") return 1;
  if (axis == "z") return 2;
  return -1;
}

// A geometry field of the object's shape (`get` of its geometry), `fallback` for a shape without
// it: every object's entry carries every shape's fields, and the viewer reads its shape's.
template <class T, class Get>
T shape_field(const ObjectSpec& o, const T& fallback, Get get) {
  return std::visit(
      [&](const auto& g) -> T {
        if constexpr (requires { get(g); }) return get(g);
        else return fallback;
      },
      o.geometry);
}

std::string object_json(const ObjectSpec& o) {
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero(), unit_z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d center = shape_field(o, zero, [](const auto& g) -> decltype((g.center)) { return g.center; });
  const Eigen::Vector3d half_extents =
      shape_field(o, zero, [](const auto& g) -> decltype((g.half_extents)) { return g.half_extents; });
  const Eigen::Matrix3d r = shape_field(o, Eigen::Matrix3d(Eigen::Matrix3d::Identity()),
                                        [](const auto& g) -> decltype((g.rotation)) { return g.rotation; });
  const Eigen::Vector3d normal = shape_field(o, unit_z, [](const auto& g) -> decltype((g.normal)) { return g.normal; });
  const double offset = shape_field(o, 0.0, [](const auto& g) -> decltype((g.offset)) { return g.offset; });
  const double radius = shape_field(o, 0.0, [](const auto& g) -> decltype((g.radius)) { return g.radius; });
  const double length = shape_field(o, 0.0, [](const auto& g) -> decltype((g.length)) { return g.length; });
  const Eigen::Vector3d axis = shape_field(o, unit_z, [](const auto& g) -> decltype((g.axis)) { return g.axis; });
  return fmt::format(
      R"({{"name":{},"type":"{}","center":{},"half_extents":{},"rotation":[[{},{},{}],[{},{},{}],[{},{},{}]],)"
      R"("normal":{},"offset":{},"radius":{},"length":{},"axis":{},"present":{}}})",
      json_string(o.name), shape_type(o).name, json_vector(center), json_vector(half_extents), r(0, 0), r(0, 1),
      r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2), json_vector(normal), json_number(offset),
      json_number(radius), json_number(length), json_vector(axis), o.present ? "true" : "false");
}

std::string event_json(const EventSpec& e) {
  std::string action, label;
  switch (e.action) {
    case EventSpec::Action::kRemove:
      action = "remove";
      label = "remove " + e.object;
      break;
    case EventSpec::Action::kInsert:
      action = "insert";
      label = "insert " + e.object;
      break;
    case EventSpec::Action::kFault:
      action = "fault";
      label = fmt::format("{} sensor fault for {} s", e.sensor == EventSpec::Sensor::kForce ? "force" : "proximity",
                          e.duration);
      break;
    case EventSpec::Action::kSet:
      action = "set";
      label = "set";
      for (const InputSetting& s : e.inputs) label += " " + s.name;
      if (e.ramp > 0.0) label += fmt::format(" (ramp {} s)", e.ramp);
      break;
  }
  return fmt::format(R"({{"time":{},"action":"{}","object":{},"label":{}}})", json_number(e.time), action,
                     json_string(e.object), json_string(label));
}

// The planar arm's points (world, m) at every row: base, elbow, tool. The elbow comes from the
// traced joint angles, or by inverse kinematics of the traced tool position (the elbow on the side
// the run started on). A URDF arm is drawn by the page from its URDF (urdf_json).
struct ArmPoints {
  int per_row = 0;
  std::vector<double> xyz;
  std::string note;
};

ArmPoints planar_arm_points(const ScenarioCase& c, const TraceTable& t, const std::vector<int>& tool_columns,
                            const Eigen::Vector3d& tool_offset) {
  ArmPoints a;
  const auto tool = [&](const std::vector<double>& row) {
    Eigen::Vector3d p = tool_offset;
    for (int w = 0; w < 3; ++w)
      if (tool_columns[static_cast<std::size_t>(w)] >= 0) p[w] = row[static_cast<std::size_t>(tool_columns[w])];
    return p;
  };
  const auto push = [&](const Eigen::Vector3d& p) {
    for (int k = 0; k < 3; ++k) a.xyz.push_back(p[k]);
  };
  const int q1 = t.column("q.1");
  const PlanarArmParams& arm = c.robot.arm;
  const bool elbow_up = c.robot.initial_joint_positions && c.robot.initial_joint_positions->size() == 2 &&
                        (*c.robot.initial_joint_positions)[1] > 0.0;
  a.per_row = 3;
  for (const auto& row : t.rows) {
    const Eigen::Vector3d p = tool(row);
    double angle = 0.0;
    if (q1 >= 0) {
      angle = row[static_cast<std::size_t>(q1)];
    } else {
      try {
        angle =
            PlanarArm::inverse_kinematics(arm, Eigen::Vector2d(p.x(), p.z()), elbow_up ? Elbow::kUp : Elbow::kDown)[0];
      } catch (const std::invalid_argument&) {
        angle = std::atan2(-(p.z() - arm.base_position.z()), p.x() - arm.base_position.x());  // out of reach
      }
    }
    // the plane coordinates (u, w) = (x - bx, -(z - bz)): the elbow at l1 (cos q1, sin q1)
    const Eigen::Vector3d elbow =
        arm.base_position + Eigen::Vector3d(arm.l1 * std::cos(angle), 0.0, -arm.l1 * std::sin(angle));
    push(arm.base_position);
    push(elbow);
    push(p);
  }
  return a;
}

// The rows the page's self-check samples: the first, the middle and the last.
std::vector<std::size_t> sampled_rows(std::size_t rows) { return {0, rows / 2, rows - 1}; }

// A URDF arm for the page: the URDF's text (the page draws its links' visual or collision
// primitives), the chain's base and tool links, its joints in the order of q.1.., the base's world
// position, and, at the self-check's rows, the world position (m) of every link frame of the chain
// by this side's forward kinematics of the traced q, which the drawing must match. null without
// the traced q.* (outputs.robot_state: true), with the reason in `note`.
std::string urdf_json(const ScenarioCase& c, const TraceTable& t, std::string& note) {
  const auto& chain = c.robot.urdf.chain;
  const int q1 = t.column("q.1");
  if (!chain || q1 < 0) {
    note = "the arm is not drawn: its joints are not in the trace (outputs.robot_state: true traces q.*)";
    return "null";
  }
  const std::string text = read_text(c.robot.urdf_path);
  if (text.empty()) {
    note = fmt::format("the arm is not drawn: its URDF {} cannot be read", c.robot.urdf_path);
    return "null";
  }
  const int dof = chain->dof();
  const Eigen::Vector3d& base = c.robot.urdf.base_position;
  std::string joints;
  for (const UrdfJoint& j : chain->joints()) joints += (joints.empty() ? "" : ",") + json_string(j.name);
  std::string fk;
  std::vector<Eigen::Isometry3d> frames;
  for (const std::size_t r : sampled_rows(t.rows.size())) {
    JointVector q(dof);
    for (int j = 0; j < dof; ++j) q[j] = t.rows[r][static_cast<std::size_t>(q1 + j)];
    chain->joint_frames(q, frames);
    std::string links = fmt::format("{}:{}", json_string(chain->base_link()), json_vector(base));
    for (int j = 0; j < dof; ++j) {
      links += fmt::format(",{}:{}", json_string(chain->joints()[static_cast<std::size_t>(j)].child_link),
                           json_vector(base + frames[static_cast<std::size_t>(j)].translation()));
    }
    if (chain->tool_link() != chain->joints().back().child_link)
      links += fmt::format(",{}:{}", json_string(chain->tool_link()),
                           json_vector(base + chain->tool_link_pose(q).translation()));
    fk += fmt::format("{}{{\"row\":{},\"links\":{{{}}}}}", fk.empty() ? "" : ",", r, links);
  }
  return fmt::format(R"({{"text":{},"base_link":{},"joints":[{}],"base_position":{},"fk":[{}]}})", json_string(text),
                     json_string(chain->base_link()), joints, json_vector(base), fk);
}

std::string case_json(const ScenarioCase& c, const std::string& csv, const std::string& trace_file) {
  const Graph& graph = *c.graph;
  const TraceTable table = parse_trace(csv);
  if (table.names.empty() || table.names.front() != "t" || table.rows.empty())
    throw ViewError(fmt::format("{}: error: not a trace (its header starts with t, one row per sample)", trace_file));
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    if (table.rows[r].size() != table.names.size()) {
      throw ViewError(fmt::format("{}:{}: error: {} values, the header has {} columns", trace_file, r + 2,
                                  table.rows[r].size(), table.names.size()));
    }
  }
  const TaskFrame& frame = graph.task_frame();
  const std::string tool_prefix = frame.rotated ? "ee_world" : "ee";
  const auto& axes = graph.axis_names();
  std::vector<int> tool_columns(3, -1);
  std::string world_axis, axis_names, task_to_world;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const int w = world_index(axes[i]);
    if (w >= 0) {
      tool_columns[static_cast<std::size_t>(w)] = table.column(tool_prefix + "." + axes[i]);
      if (tool_columns[static_cast<std::size_t>(w)] < 0)
        throw ViewError(fmt::format("{}: error: the trace has no column {}.{} (case {}'s tool)", trace_file,
                                    tool_prefix, axes[i], c.name));
    }
    world_axis += fmt::format("{}{}", i ? "," : "", w);
    axis_names += (i ? "," : "") + json_string(axes[i]);
    task_to_world += i ? ",[" : "[";
    for (std::size_t j = 0; j < axes.size(); ++j) {
      const double s = frame.rotated ? frame.on_axes(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j))
                                     : (i == j ? 1.0 : 0.0);
      task_to_world += fmt::format("{}{}", j ? "," : "", json_number(s));
    }
    task_to_world += "]";
  }
  // off the task axes the tool stays in the plane of its base
  const bool planar = robot_type(c.robot).planar;
  const Eigen::Vector3d tool_offset =
      planar ? Eigen::Vector3d(0.0, c.robot.arm.base_position.y(), 0.0) : Eigen::Vector3d(c.robot.urdf.base_position);
  ArmPoints arm;
  const std::string urdf = planar ? "null" : urdf_json(c, table, arm.note);
  if (planar) arm = planar_arm_points(c, table, tool_columns, tool_offset);
  std::string arm_data;
  arm_data.reserve(arm.xyz.size() * 10);
  for (std::size_t i = 0; i < arm.xyz.size(); ++i) {
    if (i) arm_data += ',';
    arm_data += std::isfinite(arm.xyz[i]) ? fmt::format("{:.7g}", arm.xyz[i]) : "null";  // 0.1 um: drawing only
  }
  // the tool's ball as drawn, m: the planar arm's tip, a sphere tool's own, else 5 mm
  const double tool_radius = planar                                   ? c.robot.arm.tip_radius
                             : c.robot.tool.kind == ToolKind::kSphere ? c.robot.tool.radius
                                                                      : 0.005;
  // a disc tool's radius, m (the key only for a disc: the pages of other tools stay as they were)
  const std::string disc = c.robot.tool.kind == ToolKind::kDisc
                               ? fmt::format(R"("tool_disc":{},)", json_number(c.robot.tool.radius))
                               : std::string();
  std::string nodes, objects, events;
  for (const GraphNode& n : graph.nodes()) {
    if (n.role == NodeRole::kCommand) continue;
    nodes += (nodes.empty() ? "" : ",") + json_string(n.name);
  }
  for (const ObjectSpec& o : c.objects) objects += (objects.empty() ? "" : ",") + object_json(o);
  for (const EventSpec& e : c.events) events += (events.empty() ? "" : ",") + event_json(e);
  return fmt::format(
      R"({{"name":{},"axes":[{}],"world_axis":[{}],"task_to_world":[{}],"rotated":{},"tool_prefix":"{}",)"
      R"("tool_offset":{},"tool_radius":{},{}"nodes":[{}],"objects":[{}],"events":[{}],)"
      R"("arm":{{"points_per_row":{},"note":{},"data":[{}]}},"urdf":{},"csv":{}}})",
      json_string(c.name), axis_names, world_axis, task_to_world, frame.rotated ? "true" : "false", tool_prefix,
      json_vector(tool_offset), json_number(tool_radius), disc, nodes, objects, events, arm.per_row,
      json_string(arm.note), arm_data, urdf, json_string(csv));
}

// Replaces the one placeholder in the page template.
void fill(std::string& page, const std::string& placeholder, const std::string& text) {
  const std::size_t at = page.find(placeholder);
  if (at == std::string::npos)
    throw std::runtime_error(fmt::format("the viewer's page.html has no {} (a stale viewer bundle)", placeholder));
  page.replace(at, placeholder.size(), text);
}

}  // namespace

std::string viewer_bundle_dir() {
  if (const char* dir = std::getenv("MVDC_VIEWER_DIR"); dir && *dir) return dir;
  return MVDC_VIEWER_DIR;
}

ViewerBundle read_viewer_bundle(const std::string& dir) {
  ViewerBundle b;
  const fs::path base(dir);
  for (const auto& [name, text] : {std::pair{"page.html", &b.html}, {"viewer.js", &b.js}, {"viewer.css", &b.css}}) {
    *text = dir.empty() ? std::string() : read_text(base / name);
    if (text->empty()) {
      throw std::runtime_error(fmt::format(
          "the viewer bundle has no {} in '{}': mvdc was built without node, npm or esbuild (scripts/setup.sh "
          "installs them; then build again), or set MVDC_VIEWER_DIR to a built bundle",
          name, dir));
    }
  }
  if (b.js.find("</script") != std::string::npos)
    throw std::runtime_error(
        fmt::format("{}: the script contains '</script' and cannot be inlined", (base / "viewer.js").string()));
  return b;
}

std::string view_page(const std::vector<ScenarioCase>& cases, const std::string& run_dir, const std::string& title,
                      const ViewerBundle& bundle) {
  std::string cases_json;
  std::string plots;
  int drawn = 0;
  for (const ScenarioCase& c : cases) {
    const fs::path trace = fs::path(run_dir) / c.name / "trace.csv";
    if (!fs::is_regular_file(trace)) continue;
    cases_json += (drawn++ ? "," : "") + case_json(c, read_text(trace), trace.string());
    if (plots.empty()) {
      // the force on the metrics axis and the tool on the first other axis
      const auto& axes = c.graph->axis_names();
      const int m = metrics_axis(c);
      plots = json_string("f_ext." + axes[static_cast<std::size_t>(m)]);
      for (std::size_t a = 0; a < axes.size(); ++a) {
        if (static_cast<int>(a) == m || world_index(axes[a]) < 0) continue;
        plots += "," + json_string("ee." + axes[a]);
        break;
      }
    }
  }
  if (drawn == 0) {
    throw ViewError(
        fmt::format("{}: error: no case of the run has a trace (mvdc run writes DIR/<case>/trace.csv; "
                    "outputs.trace: false writes none)",
                    run_dir));
  }
  const std::string data =
      fmt::format(R"({{"title":{},"plots":[{}],"cases":[{}]}})", json_string(title), plots, cases_json);
  std::string page = bundle.html;
  // the data first: the script and style are the bundle's own text, searched no more
  fill(page, "/*MVDC_DATA*/", data);
  fill(page, "/*MVDC_CSS*/", bundle.css);
  const std::size_t at = page.rfind("/*MVDC_JS*/");
  if (at == std::string::npos)
    throw std::runtime_error("the viewer's page.html has no /*MVDC_JS*/ (a stale viewer bundle)");
  page.replace(at, 11, bundle.js);
  return page;
}

}  // namespace mvdc::sim
