// The analysis of scenario cases: the paper scenario's operating point and margins, a single
// admittance layer against its closed form, bad input, and the CLI.
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>

#include <gtest/gtest.h>

#include "analysis/analyze.h"
#include "analysis/commands.h"
#include "analysis/stability_map.h"
#include "framework/diagnostics.h"
#include "scenario/scenario.h"
#include "studies/sweep.h"
#include "tests/runner/load_case.h"
#include "tests/runner/test_paths.h"

namespace mvdc::analysis {
namespace {

using test::source_path;

std::string write_file(const test::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir / name;
  std::ofstream(path) << text;
  return path;
}

const char* kSingleAdmittance = R"(duration: 3.0
robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]
  link_masses: [1.0, 1.0]
  tip_radius: 0.005
  gravity_compensation: true
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    spring:
      type: box
      center: [0.5, 0.0, -0.55]
      size: [0.4, 0.2, 0.1]
      stiffness: 5000
      damping: 0
sensors:
  force:
    dead_time: 0.01
controller:
  axes: [x, z]
  control_period: 0.001
  nodes:
    target:
      type: target
      position: [0.5, -0.51]
    admittance:
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 0.5
      virtual_forces:
        - type: delayed_external_force
    impedance:
      type: impedance
      reference: admittance
      stiffness: 1000000
      damping_ratio: 1
      mass: 0.333
)";

TEST(Analyze, PaperScenarioOperatingPointAndInertia) {
  const AnalysisReport r = analyze_case(test::load_case(source_path("graphs/paper/paper_scenario.yaml")));
  const auto& op = r.lin.op;
  EXPECT_NEAR(op.contact_force[1], 10.0, 1e-9);  // the integral holds F_d
  EXPECT_NEAR(op.contact_force[0], 0.0, 1e-12);
  EXPECT_NEAR(op.penetration, 10.0 / 50000.0, 1e-12);
  EXPECT_NEAR(op.tool_position[0], 0.5, 1e-12);
  EXPECT_NEAR(op.tool_position[1], -0.5 - 10.0 / 50000.0, 1e-12);
  EXPECT_EQ(op.object, "workpiece");
  ASSERT_EQ(r.axes.size(), 2u);
  EXPECT_NEAR(r.axes[1].task_inertia, 0.333, 0.002);  // measured by tests/sim at the pressing pose
  EXPECT_FALSE(r.axes[0].force_loop);
  EXPECT_TRUE(r.axes[1].force_loop);
  EXPECT_EQ(r.continuous.kind, DelayMargin::Kind::kFinite);
  EXPECT_EQ(r.sampled.kind, DelayMargin::Kind::kFinite);
  EXPECT_TRUE(r.configured_stable);  // zeta = 3 holds 10 N at T = 10 ms (the paper)
  EXPECT_GT(r.sampled.margin, 0.010);
  for (const AxisReport& ax : r.axes) {
    for (const auto& p : ax.poles) EXPECT_LT(p.real(), 0.0);
  }
}

TEST(Analyze, MarginGrowsWithDamping) {
  double previous = 0.0;
  for (int zeta = 1; zeta <= 4; ++zeta) {
    const AnalysisReport r = analyze_case(
        test::load_case(source_path("graphs/paper/damping_sweep.yaml"), {}, "zeta_" + std::to_string(zeta)));
    EXPECT_GT(r.sampled.margin, previous) << zeta;
    previous = r.sampled.margin;
  }
}

// A dead time of seconds (milliseconds meant): the direct check's shift-register model would have
// 2015 states (minutes, gigabytes), so the verdict comes from the margin, which does not depend on it.
TEST(Analyze, ADeadTimeOfSecondsTakesItsVerdictFromTheMargin) {
  const std::string file = source_path("graphs/paper/paper_scenario.yaml");
  const AnalysisReport paper = analyze_case(test::load_case(file));
  const AnalysisReport slip = analyze_case(test::load_case(file, {"sensors.force.dead_time=1"}));
  EXPECT_TRUE(std::isnan(slip.configured_spectral_radius));
  EXPECT_FALSE(slip.configured_stable);
  EXPECT_EQ(slip.sampled.margin, paper.sampled.margin);
  const std::string note =
      "the configured dead time is 1000 control periods: the direct check at it (2015 states, more than 600) is "
      "skipped and the verdict follows from the margin";
  EXPECT_NE(std::find(slip.lin.notes.begin(), slip.lin.notes.end(), note), slip.lin.notes.end());
  EXPECT_NE(report_text({slip}).find("is OUTSIDE the margin: the loop oscillates (from the margin)"),
            std::string::npos);
  EXPECT_NE(report_json({slip}).find("\"configured_spectral_radius\": null"), std::string::npos);
  // 250 periods (515 states) are still checked directly, and agree
  const AnalysisReport direct = analyze_case(test::load_case(file, {"sensors.force.dead_time=0.25"}));
  EXPECT_GT(direct.configured_spectral_radius, 1.0);
  EXPECT_FALSE(direct.configured_stable);
  EXPECT_TRUE(paper.configured_spectral_radius < 1.0 && paper.configured_stable);
}

// One admittance layer pressing a spring through the dead time, the robot following it rigidly
// (K_di = 1e6 N/m): M s^2 + D s + K + k e^{-sT} = 0 with k = K_di K_e / (K_di + K_e).
TEST(Analyze, SingleAdmittanceLayerMatchesClosedFormCriticalDelay) {
  test::TempDir dir;
  const AnalysisReport r = analyze_case(test::load_case(write_file(dir, "single.yaml", kSingleAdmittance)));
  const double M = 1.0, K = 500.0, D = 2.0 * 0.5 * std::sqrt(K * M), Ke = 5000.0, Kdi = 1e6;
  const double k = Kdi * Ke / (Kdi + Ke);
  const double b = D * D - 2.0 * M * K, c = K * K - k * k;
  const double w = std::sqrt((-b + std::sqrt(b * b - 4.0 * M * M * c)) / (2.0 * M * M));
  const std::complex<double> e = -std::complex<double>(K - M * w * w, D * w) / k;
  double phase = std::fmod(-std::arg(e), 2.0 * std::numbers::pi);
  if (phase < 0.0) phase += 2.0 * std::numbers::pi;
  const double expected = phase / w;
  ASSERT_EQ(r.continuous.kind, DelayMargin::Kind::kFinite);
  EXPECT_NEAR(r.continuous.margin, expected, 0.01 * expected);
  std::printf(
      "[ closed form ] single admittance on a 5 kN/m spring: T* %.4f ms, continuous analysis %.4f ms, sampled %.4f ms\n",
      expected * 1e3, r.continuous.margin * 1e3, r.sampled.margin * 1e3);
}

// The free-space result: without contact no force feeds back, so every axis is delay-independent,
// and the poles are the layers' own, M s^2 + D s + K with M = 1 kg, K = 500 N/m, zeta = 3 (two
// layers, two axes: each root four times), next to the impedance's on the arm.
void expect_free_space(const AnalysisReport& r, double x, double z) {
  EXPECT_TRUE(r.lin.op.object.empty());
  EXPECT_NEAR(r.lin.op.tool_position[0], x, 1e-12);
  EXPECT_NEAR(r.lin.op.tool_position[1], z, 1e-12);
  EXPECT_EQ(r.lin.op.contact_force.norm(), 0.0);
  EXPECT_EQ(r.sampled.kind, DelayMargin::Kind::kDelayIndependent);
  EXPECT_EQ(r.continuous.kind, DelayMargin::Kind::kDelayIndependent);
  EXPECT_TRUE(r.configured_stable);
  const double w = std::sqrt(500.0), zeta = 3.0;
  for (const double root : {-w * (zeta - std::sqrt(zeta * zeta - 1.0)), -w * (zeta + std::sqrt(zeta * zeta - 1.0))}) {
    int found = 0;
    for (const AxisReport& ax : r.axes) {
      EXPECT_FALSE(ax.force_loop) << ax.axis;
      for (const auto& p : ax.poles) found += std::abs(p - std::complex<double>(root, 0.0)) < 1e-6 * std::abs(root);
    }
    EXPECT_EQ(found, 4) << root;  // -3.836 and -130.33 1/s
  }
  bool noted = false;
  for (const auto& note : r.lin.notes) noted = noted || note.starts_with("no contact at the operating point:");
  EXPECT_TRUE(noted);
}

TEST(Analyze, NoContactAtTheOperatingPointIsTheFreeSpaceLoop) {
  const AnalysisReport r = analyze_case(test::load_case(source_path("graphs/paper/paper_scenario.yaml"),
                                                        {"controller.nodes.target.position=[0.5, -0.45]"}));
  expect_free_space(r, 0.5, -0.45);
}

// A trajectory source is analysed at rest at its last waypoint (docs/tasks.md); it used to stop
// the analysis with "parameter 'position' was not declared" (a trajectory has no position key).
TEST(Analyze, ATrajectoryIsAnalysedAtItsLastWaypoint) {
  const AnalysisReport r = analyze_case(test::load_case(source_path("graphs/tasks/wiping.yaml"), {}, "mvdfc"));
  EXPECT_NEAR(r.lin.op.tool_position[0], 0.6, 1e-12);  // the last waypoint's x
  EXPECT_NEAR(r.lin.op.contact_force[1], 10.0, 1e-9);
  EXPECT_EQ(r.lin.op.object, "workpiece");
  // a last waypoint off every object: the free-space loop there
  expect_free_space(analyze_case(test::load_case(source_path("graphs/tasks/track_in_air.yaml"))), 0.7, -0.4);
}

// The paper scenario with its fixed target replaced by a linear path from the tool at reset
// (0.5, -0.45) through a waypoint in mid-air to the fixed target (0.5, -0.505): held at its last
// waypoint it is the fixed-target case bit for bit; at the mid-air waypoint, or on the first
// segment, it is the free-space loop there; pressing part-way down the second segment it is the
// fixed target placed there.
struct PathScenario {
  std::string scenario, graph;
};
PathScenario write_path_scenario(const test::TempDir& dir) {
  std::string graph = test::read_text(source_path("graphs/mvdfc.yaml"));
  const std::string fixed = "    type: target\n    position: [0.5, -0.505]";
  EXPECT_NE(graph.find(fixed), std::string::npos);
  graph.replace(graph.find(fixed), fixed.size(),
                "    type: trajectory\n    interpolation: linear\n    waypoints:\n"
                "      - {position: [0.5, -0.40], time: 1.0}\n      - {position: [0.5, -0.505], time: 2.0}");
  PathScenario out;
  out.graph = write_file(dir, "path_graph.yaml", graph);
  std::string scenario = test::read_text(source_path("graphs/paper/paper_scenario.yaml"));
  const std::string controller = "controller: ../mvdfc.yaml";
  EXPECT_NE(scenario.find(controller), std::string::npos);
  scenario.replace(scenario.find(controller), controller.size(), "controller: " + out.graph);
  out.scenario = write_file(dir, "path.yaml", scenario);
  return out;
}

TEST(Analyze, AtChoosesWhereTheTrajectoryIsHeld) {
  test::TempDir dir;
  const auto [file, graph_file] = write_path_scenario(dir);
  const AnalysisReport paper = analyze_case(test::load_case(source_path("graphs/paper/paper_scenario.yaml")));
  ASSERT_EQ(paper.sampled.kind, DelayMargin::Kind::kFinite);
  const sim::ScenarioCase c = test::load_case(file);
  for (const char* at : {"last", "waypoint:1", "time:2", "time:7.5"}) {
    const AnalysisReport r = analyze_case(c, parse_analysis_point(at));
    EXPECT_EQ(r.sampled.margin, paper.sampled.margin) << at;  // 23.21 ms
    EXPECT_EQ(r.continuous.margin, paper.continuous.margin) << at;
    EXPECT_EQ(r.lin.op.tool_position, paper.lin.op.tool_position) << at;
    EXPECT_EQ(r.configured_spectral_radius, paper.configured_spectral_radius) << at;
  }
  expect_free_space(analyze_case(c, parse_analysis_point("waypoint:0")), 0.5, -0.40);
  expect_free_space(analyze_case(c, parse_analysis_point("time:0.5")), 0.5, -0.425);  // from the tool at reset
  // t = 1.99 s: z = -0.40 - 0.99 * 0.105 = -0.50395 m, 3.95 mm into the face
  const AnalysisReport mid = analyze_case(c, parse_analysis_point("time:1.99"));
  const AnalysisReport placed = analyze_case(test::load_case(source_path("graphs/paper/paper_scenario.yaml"),
                                                             {"controller.nodes.target.position=[0.5, -0.50395]"}));
  ASSERT_EQ(mid.lin.op.object, "workpiece");
  EXPECT_NEAR(mid.sampled.margin, placed.sampled.margin, 1e-9 * placed.sampled.margin);
  EXPECT_NEAR(mid.continuous.margin, placed.continuous.margin, 1e-9 * placed.continuous.margin);
  EXPECT_NEAR(mid.lin.op.contact_force[1], 10.0, 1e-9);
  bool noted = false;
  for (const auto& note : mid.lin.notes)
    noted = noted ||
            note.find("where it is at t = 1.99 s, (x = 0.5, z = -0.50395) m (--at time:1.99;") != std::string::npos;
  EXPECT_TRUE(noted);
  // a waypoint the path does not have, or of a fixed target: located at the node
  for (const auto& [f, at, expected] :
       {std::tuple{file, "waypoint:2",
                   graph_file + ":13:5: error: nodes.target.waypoints: --at waypoint:2: the "
                                "trajectory 'target' has 2 waypoints (waypoint:0 .. waypoint:1)"},
        std::tuple{source_path("graphs/paper/paper_scenario.yaml"), "waypoint:0",
                   source_path("graphs/mvdfc.yaml") +
                       ":13:5: error: nodes.target.type: --at waypoint:0: the source 'target' is a target, not a "
                       "trajectory: it has no waypoints (--at last or time:S analyse it where it is)"},
        // a scenario's own controller: the key path as that file spells it
        std::tuple{source_path("graphs/tasks/inclined.yaml"), "waypoint:0",
                   source_path("graphs/tasks/inclined.yaml") +
                       ":47:7: error: controller.nodes.target.type: --at waypoint:0: the source 'target' is a target, "
                       "not a trajectory: it has no waypoints (--at last or time:S analyse it where it is)"}}) {
    try {
      analyze_case(test::load_case(f), parse_analysis_point(at));
      ADD_FAILURE() << "expected a ConfigError for " << at;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
  for (const char* bad : {"first", "waypoint:-1", "waypoint:1.5", "time:", "time:x", "time:-0.1"}) {
    try {
      parse_analysis_point(bad);
      ADD_FAILURE() << "expected a ConfigError for " << bad;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string("--at ") + bad + ":1:1: error: expected ", 0), 0u) << e.what();
    }
  }
}

// The contact model is a plane spring on a world-aligned face: a curved or rotated object is
// refused by name, and friction's regime is named in the notes.
TEST(Analyze, ObjectsTheModelDoesNotCoverAreRefusedAndFrictionIsNoted) {
  std::ifstream in(source_path("graphs/paper/paper_scenario.yaml"));
  const std::string paper((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string box = "      size: [0.4, 0.2, 0.1]      # m, full extents";
  ASSERT_NE(paper.find(box), std::string::npos);
  test::TempDir dir;
  const std::pair<std::string, std::string> refused[] = {
      {box + "\n      orientation: {rpy: [0, 5, 0]}", "a rotated box"},
      {box + "\n      friction: 0.3", ""},
  };
  for (const auto& [lines, shape] : refused) {
    std::string text = paper;
    text.replace(text.find(box), box.size(), lines);
    const std::string controller = "controller: ../mvdfc.yaml";
    text.replace(text.find(controller), controller.size(), "controller: " + source_path("graphs/mvdfc.yaml"));
    const std::string file = write_file(dir, "objects.yaml", text);
    if (shape.empty()) {
      const AnalysisReport r = analyze_case(test::load_case(file));
      bool noted = false;  // a vertical press on a flat face needs no friction: it sticks
      for (const auto& note : r.lin.notes)
        noted = noted || (note.starts_with("friction of 'workpiece' (mu_s = 0.3, mu_k = 0.3): the equilibrium needs "
                                           "0.000 N along the surface") &&
                          note.find("the contact sticks") != std::string::npos);
      EXPECT_TRUE(noted);
      EXPECT_EQ(r.lin.op.regime, ContactRegime::kSticking);
      continue;
    }
    try {
      analyze_case(test::load_case(file));
      ADD_FAILURE() << "expected a ConfigError for " << shape;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()),
                file +
                    ":19:7: error: environment.objects.workpiece: the stability analysis models planes and boxes "
                    "aligned with the world axes; 'workpiece' is " +
                    shape);
    }
  }
}

std::string single_admittance_with(const test::TempDir& dir, const std::string& name, const std::string& force_lines,
                                   const std::string& plugin) {
  std::string text = kSingleAdmittance;
  const std::string line = "        - type: delayed_external_force";
  text.replace(text.find(line), line.size(), force_lines);
  if (!plugin.empty()) {
    text.replace(text.find("  control_period: 0.001"), std::string("  control_period: 0.001").size(),
                 std::string("  control_period: 0.001\n  plugins: [\"") + plugin + "\"]");
  }
  return write_file(dir, name, text);
}

// A round object is its tangent plane where the tool presses: on the crest of a cylinder (axis y
// through (0.5, 0, -0.8), R = 0.3 m: the crest at z = -0.5 m) the paper scenario is the flat
// workpiece's model exactly; 0.1 m off the crest the plane is tilted by asin(0.1 / 0.3), and the
// prediction agrees with `stability-map --simulate` there (measured: margin 20.87 ms, the first
// simulated-unstable dead time 21 ms).
TEST(Analyze, ARoundObjectIsItsTangentPlaneWhereTheToolPresses) {
  std::ifstream in(source_path("graphs/paper/paper_scenario.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t objects = text.find("    workpiece:"), sensors = text.find("sensors:");
  ASSERT_NE(objects, std::string::npos);
  text.replace(objects, sensors - objects,
               "    drum: {type: cylinder, center: [0.5, 0.0, -0.8], radius: 0.3, length: 0.2, axis: [0, 1, 0], "
               "stiffness: 50000, damping: 0}\n\n");
  text.erase(text.find("expect:"));
  test::TempDir dir;
  std::ifstream graph_in(source_path("graphs/mvdfc.yaml"));
  std::string graph((std::istreambuf_iterator<char>(graph_in)), std::istreambuf_iterator<char>());
  write_file(dir, "crest_graph.yaml", graph);
  const std::string target = "position: [0.5, -0.505]";
  graph.replace(graph.find(target), target.size(), "position: [0.4, -0.52216]");  // 5 mm below the surface
  write_file(dir, "off_graph.yaml", graph);
  const std::string controller = "controller: ../mvdfc.yaml";
  text.replace(text.find(controller), controller.size(), "controller: crest_graph.yaml");
  const std::string crest = write_file(dir, "crest.yaml", text);
  text.replace(text.find("controller: crest_graph.yaml"), std::string("controller: crest_graph.yaml").size(),
               "controller: off_graph.yaml");
  const std::string start = "initial_tool_position: [0.5, -0.45]";
  text.replace(text.find(start), start.size(), "initial_tool_position: [0.4, -0.47]");
  const std::string off = write_file(dir, "off.yaml", text);

  const AnalysisReport flat = analyze_case(test::load_case(source_path("graphs/paper/paper_scenario.yaml")));
  const AnalysisReport top = analyze_case(test::load_case(crest));
  EXPECT_EQ(top.lin.op.object, "drum");
  EXPECT_NEAR(top.lin.op.normal[0], 0.0, 1e-15);
  EXPECT_NEAR(top.lin.op.normal[1], 1.0, 1e-15);
  EXPECT_NEAR(top.lin.op.penetration, flat.lin.op.penetration, 1e-12);
  EXPECT_NEAR(top.sampled.margin, flat.sampled.margin, 1e-9);
  EXPECT_NEAR(top.continuous.margin, flat.continuous.margin, 1e-9);
  bool noted = false;
  for (const auto& note : top.lin.notes) noted = noted || note.starts_with("'drum' is round: its contact is the plane");
  EXPECT_TRUE(noted);

  const AnalysisReport side = analyze_case(test::load_case(off));
  // the plane tangent where the tool rests: the radial normal through the operating point
  // (x - 0.5, z + 0.8) / |.|, which the simulation reaches to 0.01 mm (measured: x 0.391457 m,
  // F_x -3.8842 N after 3 s; the rest point's plane gave 0.39208 m and -3.599 N)
  const AxisVector& x = side.lin.op.tool_position;
  const double rho = std::hypot(x[0] - 0.5, x[1] + 0.8);
  EXPECT_NEAR(side.lin.op.normal[0], (x[0] - 0.5) / rho, 1e-12);
  EXPECT_NEAR(side.lin.op.normal[1], (x[1] + 0.8) / rho, 1e-12);
  EXPECT_NEAR(x[0], 0.391457, 1e-5);
  EXPECT_NEAR(side.lin.op.contact_force[0], -3.8842, 1e-3);
  EXPECT_NEAR(side.sampled.margin, 0.02087, 5e-5);  // measured
  StabilityMapOptions o;
  o.param = sim::parse_sweep_param("sensors.force.noise_std=0");
  o.delay_argument = "0.018:0.024:0.001";
  o.delays = parse_delay_range(o.delay_argument);
  o.simulate = true;
  o.jobs = 2;
  o.progress = false;
  std::string note;
  double first_unstable = INFINITY;
  for (const MapCell& c : stability_map(off, o, note)) {
    EXPECT_EQ(c.predicted_stable, c.dead_time < side.sampled.margin) << c.dead_time;
    if (c.verdict.unstable() && !std::isfinite(first_unstable)) first_unstable = c.dead_time;
  }
  EXPECT_NEAR(first_unstable, 0.021, 1e-9);  // simulated: the first dead time beyond the margin's 20.87 ms
}

TEST(Analyze, TypeWithoutLinearModelCannotBeLinearised) {
  test::TempDir dir;
  const std::string file =
      single_admittance_with(dir, "plugin.yaml", "        - type: opaque_force", OPAQUE_PLUGIN_PATH);
  try {
    analyze_case(test::load_case(file));
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(
        what.find(
            "cannot linearise opaque_force (node admittance): virtual force 'opaque_force' declares no linear model"),
        std::string::npos)
        << what;
    EXPECT_NE(what.find("plugin.yaml:"), std::string::npos) << what;
    EXPECT_NE(what.find("error: controller.nodes.admittance.virtual_forces[0]: cannot linearise"), std::string::npos)
        << what;
  }
}

// The example plugin declares its linear model: with a zero deadband and no filter it is the
// delayed external force, so the margins are the built-in's to the last digit; with a deadband
// wider than the contact force it passes nothing back, and the loop is delay-independent. At the
// file's K_di = 1e6 N/m the sampled loop is unstable without delay for both (the built-in's own
// explicit-damping limit, docs/analysis.md), so the sampled margins are compared at 1e5 N/m.
TEST(Analyze, ExamplePluginIsLinearisedAtTheOperatingPoint) {
  test::TempDir dir;
  const std::string zero_width = "        - type: deadband_external_force\n          width: 0";
  const AnalysisReport builtin_stiff =
      analyze_case(test::load_case(write_file(dir, "builtin_stiff.yaml", kSingleAdmittance)));
  const AnalysisReport plugin_stiff = analyze_case(
      test::load_case(single_admittance_with(dir, "deadband_stiff.yaml", zero_width, EXAMPLE_PLUGIN_PATH)));
  EXPECT_EQ(builtin_stiff.sampled.kind, DelayMargin::Kind::kUnstableWithoutDelay);
  EXPECT_EQ(plugin_stiff.sampled.kind, DelayMargin::Kind::kUnstableWithoutDelay);
  ASSERT_EQ(plugin_stiff.continuous.kind, DelayMargin::Kind::kFinite);
  EXPECT_NEAR(plugin_stiff.continuous.margin, builtin_stiff.continuous.margin, 1e-12);

  const std::vector<std::string> softer = {"controller.nodes.impedance.stiffness=100000"};
  const AnalysisReport builtin =
      analyze_case(test::load_case(write_file(dir, "builtin.yaml", kSingleAdmittance), softer));
  const AnalysisReport plugin = analyze_case(
      test::load_case(single_admittance_with(dir, "deadband.yaml", zero_width, EXAMPLE_PLUGIN_PATH), softer));
  ASSERT_EQ(builtin.sampled.kind, DelayMargin::Kind::kFinite);
  ASSERT_EQ(plugin.sampled.kind, DelayMargin::Kind::kFinite);
  EXPECT_NEAR(plugin.sampled.margin, builtin.sampled.margin, 1e-12);
  EXPECT_NEAR(plugin.continuous.margin, builtin.continuous.margin, 1e-12);
  EXPECT_NEAR(plugin.lin.op.contact_force[1], builtin.lin.op.contact_force[1], 1e-9);
  // without force feedback the impedance (1e5 N/m) holds the target 10 mm into the 5 kN/m spring: about 48 N, inside 1000 N
  const AnalysisReport wide = analyze_case(test::load_case(
      single_admittance_with(dir, "wide.yaml", "        - type: deadband_external_force\n          width: 1000",
                             EXAMPLE_PLUGIN_PATH),
      softer));
  EXPECT_EQ(wide.sampled.kind, DelayMargin::Kind::kDelayIndependent);
  EXPECT_NEAR(wide.lin.op.contact_force[1], 5000.0 * (0.5 - 0.49) * 100000.0 / (100000.0 + 5000.0), 1e-6);
}

// The proximity brake is linearised at the operating point (reading 0 in contact: c = c_max, as
// the damper c/2); it sits on the top layer, which no force in the loop drives, so the margin is
// the 3-layer MVDFC's and only the top layer's own pole moves.
TEST(Analyze, ProximityGraphIsLinearisedAtTheOperatingPoint) {
  const AnalysisReport braked =
      analyze_case(test::load_case(source_path("graphs/tasks/approach_proximity.yaml"), {}, "braked"));
  const AnalysisReport paper = analyze_case(test::load_case(source_path("graphs/paper/paper_scenario.yaml")));
  ASSERT_EQ(braked.sampled.kind, DelayMargin::Kind::kFinite);
  EXPECT_NEAR(braked.sampled.margin, paper.sampled.margin, 1e-9);
  EXPECT_NEAR(braked.lin.op.contact_force[1], 10.0, 1e-9);
  bool noted = false;
  for (const auto& n : braked.lin.notes)
    noted = noted || n.find("c = 400 N*s/m, linearised as the damper c/2") != std::string::npos;
  EXPECT_TRUE(noted);
  // the approach layer's z mode: M = 1, K = 500, D = 2 * 1.5 * sqrt(500) + 200
  const double d = 2.0 * 1.5 * std::sqrt(500.0) + 200.0;
  const double slow = (-d + std::sqrt(d * d - 4.0 * 500.0)) / 2.0;
  bool found = false;
  for (const auto& p : braked.axes[1].poles)
    found = found || std::abs(p - std::complex<double>(slow, 0.0)) < 1e-6 * std::abs(slow);
  EXPECT_TRUE(found) << slow;
}

// The URDF arm in joint space at the operating pose (its mass matrix, the impedance's posture and
// orientation terms), 3-D graph. The margins are the prediction; the simulated boundary of
// `stability-map --simulate` (docs/analysis.md) is 4..5 ms for zeta = 2 and unstable at 0 ms for
// zeta = 1.
TEST(Analyze, PandaDampingScenarioOnTheUrdfArm) {
  const auto file = source_path("graphs/paper/panda_damping.yaml");
  const AnalysisReport z1 = analyze_case(test::load_case(file, {}, "zeta_1"));
  EXPECT_EQ(z1.sampled.kind, DelayMargin::Kind::kUnstableWithoutDelay);
  const AnalysisReport z2 = analyze_case(test::load_case(file, {}, "zeta_2"));
  ASSERT_EQ(z2.sampled.kind, DelayMargin::Kind::kFinite);
  EXPECT_GT(z2.sampled.margin, 0.004);  // 4.91 ms with the friction at rest (docs/analysis.md), 2.52 ms without
  EXPECT_LT(z2.sampled.margin, 0.005);
  EXPECT_EQ(z2.lin.op.joint_positions.size(), 7);
  // the joints are the arm's states, named by joint; the poles still go to the task axes (the
  // contact mode, about 59 rad/s lightly damped, on z)
  EXPECT_EQ(z2.lin.loop.state_names[0], "q.panda_joint1");
  EXPECT_EQ(z2.lin.loop.state_names[7], "dq.panda_joint1");
  bool contact_mode_on_z = false;
  for (const auto& p : z2.axes[2].poles) contact_mode_on_z = contact_mode_on_z || std::abs(p.imag()) > 50.0;
  EXPECT_TRUE(contact_mode_on_z);
  EXPECT_FALSE(z2.axes[0].poles.empty());
  EXPECT_FALSE(z2.axes[1].poles.empty());
  EXPECT_NEAR(z2.lin.op.tool_position[2], 0.419, 1e-9);  // 10 N on 10 kN/m: 1 mm into the top face at 0.42 m
  // the chain's own inverse inertia: symmetric, positive definite, the z axis heaviest at this pose
  const Eigen::MatrixXd& L = z2.lin.op.inverse_task_inertia;
  EXPECT_LT((L - L.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(z2.axes[2].task_inertia, z2.axes[0].task_inertia);
  const AnalysisReport z3 = analyze_case(test::load_case(file, {}, "zeta_3"));
  const AnalysisReport z4 = analyze_case(test::load_case(file, {}, "zeta_4"));
  EXPECT_GT(z3.sampled.margin, z2.sampled.margin);
  EXPECT_GT(z4.sampled.margin, z3.sampled.margin);
  std::printf("[ panda ] predicted margins: zeta 2 %.2f ms, zeta 3 %.2f ms, zeta 4 %.2f ms\n", z2.sampled.margin * 1e3,
              z3.sampled.margin * 1e3, z4.sampled.margin * 1e3);
}

int run_cli(const std::string& args, std::string& out, std::string& err, const test::TempDir& dir) {
  const std::string cmd = std::string(MVDC_CLI) + " " + args + " >" + (dir / "out.txt") + " 2>" + (dir / "err.txt");
  const int status = std::system(cmd.c_str());
  out = test::read_text(dir / "out.txt");
  err = test::read_text(dir / "err.txt");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The margin column of the stability map's table, "23.21".
std::string fmt_margin(const AnalysisReport& r) {
  char text[32];
  std::snprintf(text, sizeof text, " %.2f ", r.sampled.margin * 1e3);
  return text;
}

TEST(AnalyzeCli, JsonHasTheMarginPerAxisAndBadInputExitsTwo) {
  test::TempDir dir;
  std::string out, err;
  ASSERT_EQ(run_cli("analyze " + source_path("graphs/paper/damping_sweep.yaml") + " --case zeta_1 --format json", out,
                    err, dir),
            0)
      << err;
  EXPECT_NE(out.find("\"delay_margin_s\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"axis\": \"z\", \"force_loop\": true"), std::string::npos) << out;
  EXPECT_NE(out.find("\"axis\": \"x\", \"force_loop\": false, \"delay_independent\": true, \"delay_margin_s\": null"),
            std::string::npos)
      << out;
  ASSERT_EQ(run_cli("analyze " + source_path("graphs/paper/paper_scenario.yaml"), out, err, dir), 0) << err;
  EXPECT_NE(out.find("delay margin:"), std::string::npos) << out;
  ASSERT_EQ(run_cli("analyze " + source_path("graphs/paper/paper_scenario.yaml") +
                        " --set 'controller.nodes.target.position=[0.5, -0.45]'",
                    out, err, dir),
            0)
      << err;
  EXPECT_NE(out.find(") rad, in free space (no contact)\n"), std::string::npos) << out;
  EXPECT_NE(out.find("note: no contact at the operating point:"), std::string::npos) << out;
  EXPECT_EQ(run_cli("analyze " + source_path("graphs/paper/paper_scenario.yaml") + " --at waypoint:0", out, err, dir),
            2);
  EXPECT_EQ(err.rfind(source_path("graphs/mvdfc.yaml") + ":13:5: error: nodes.target.type: --at waypoint:0:", 0), 0u)
      << err;
  EXPECT_EQ(run_cli("analyze " + source_path("graphs/paper/paper_scenario.yaml") + " --at soon", out, err, dir), 2);
  EXPECT_EQ(err, "--at soon:1:1: error: expected last, waypoint:K (K from 0) or time:S (s after the reset)\n");
}

TEST(StabilityMapCli, PredictionOnlyWritesCsv) {
  test::TempDir dir;
  std::string out, err;
  ASSERT_EQ(
      run_cli("stability-map " + source_path("graphs/paper/damping_sweep.yaml") +
                  " --case zeta_1 --param controller.nodes.admittance.damping_ratio=1,3 --delay 0:0.03:0.01 --out " +
                  (dir / "map"),
              out, err, dir),
      0)
      << err;
  const std::string csv = test::read_text(dir / "map/stability_map.csv");
  EXPECT_EQ(csv.rfind("controller.nodes.admittance.damping_ratio,dead_time_s,predicted_margin_s", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 4) << csv;
  EXPECT_EQ(run_cli("stability-map " + source_path("graphs/paper/damping_sweep.yaml") +
                        " --param x=1 --delay 0:-1:1 --out " + (dir / "m2"),
                    out, err, dir),
            2);
}

// An interrupt that finds the map written (here: before a prediction-only map, which never
// stops) reports the map, not "no map written"; one that stops the simulated cells writes nothing.
TEST(StabilityMapCli, AnInterruptReportsOnlyAMapThatWasNotWritten) {
  test::TempDir dir;
  const std::atomic<bool> cancel{true};
  StabilityMapCommand predicted;
  predicted.param = "controller.nodes.admittance.damping_ratio=1,3";
  predicted.delay = "0:0.03:0.01";
  predicted.out_dir = dir / "predicted";
  const std::string scenario = source_path("graphs/paper/damping_sweep.yaml");
  EXPECT_EQ(stability_map_command(scenario, {}, {"zeta_1"}, predicted, &cancel), 0);
  const std::string csv = test::read_text(dir / "predicted/stability_map.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 4) << csv;
  StabilityMapCommand simulated = predicted;
  simulated.simulate = true;
  simulated.out_dir = dir / "simulated";
  EXPECT_EQ(stability_map_command(scenario, {}, {"zeta_1"}, simulated, &cancel), 130);
  EXPECT_FALSE(std::filesystem::exists(dir / "simulated/stability_map.csv"));
}

// --at reaches the map: the path scenario of AtChoosesWhereTheTrajectoryIsHeld has the paper's
// margin at its last waypoint and none (free space) at its mid-air waypoint.
TEST(StabilityMapCli, AtHoldsTheTrajectoryWhereAnalyzeDoes) {
  test::TempDir dir;
  const PathScenario path = write_path_scenario(dir);
  std::string out, err;
  const std::string map = "stability-map " + path.scenario +
                          " --param controller.nodes.admittance.damping_ratio=3 --delay 0:0.03:0.01 --out ";
  ASSERT_EQ(run_cli(map + (dir / "last"), out, err, dir), 0) << err;
  EXPECT_NE(out.find(fmt_margin(analyze_case(test::load_case(source_path("graphs/paper/paper_scenario.yaml"))))),
            std::string::npos)
      << out;
  ASSERT_EQ(run_cli(map + (dir / "mid_air") + " --at waypoint:0", out, err, dir), 0) << err;
  EXPECT_NE(out.find("            inf            inf"), std::string::npos) << out;
  EXPECT_EQ(run_cli(map + (dir / "bad") + " --at waypoint:9", out, err, dir), 2);
  EXPECT_NE(err.find("error: nodes.target.waypoints: --at waypoint:9:"), std::string::npos) << err;
}

TEST(StabilityMapCli, SimulatedTableNamesTheCriterionAndCountsCellsItCannotJudge) {
  test::TempDir dir;
  std::string out, err;
  // 0.9 s runs: contact at 0.178 s leaves a 0.722 s window, shorter than the 0.75 s judged
  ASSERT_EQ(
      run_cli("stability-map " + source_path("graphs/paper/damping_sweep.yaml") +
                  " --param case=zeta_1 --delay 0:0.01:0.005 --simulate --set duration=0.9 --out " + (dir / "map"),
              out, err, dir),
      0)
      << err;
  EXPECT_NE(out.find("\nzeta_1                             7.56           8.16 none in range (3 cannot judge)\n"),
            std::string::npos)
      << out;
  EXPECT_NE(
      out.find(
          "\nsimulated verdict: envelope_growth (growth of the sensed-force oscillation envelope over the noise floor, "
          "in contact before the next event; docs/analysis.md)\n"),
      std::string::npos)
      << out;
  const std::string csv = test::read_text(dir / "map/stability_map.csv");
  EXPECT_NE(csv.find("\nzeta_1,0.005,0.00755669497,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",1,envelope_growth,cannot_judge,0.178,0.9,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace mvdc::analysis
