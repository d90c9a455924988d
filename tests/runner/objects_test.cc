// The scenario's environment objects (environment.objects): every shape's keys reach the
// simulator, a box's `orientation` follows the task frame's convention in both forms, friction
// defaults, and the closed loop builds the shapes the file describes (the first step's force on a
// rotated box is K x depth along the rotated face normal); each shape's own outline, face edges
// and name in the stability analysis's refusal.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "runner/closed_loop.h"
#include "scenario/scenario.h"
#include "scenario/shapes/shape_type.h"

namespace mvdc::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Writes `text` as a scenario file under the test's temporary directory and loads it; the load's
// warnings go to `warnings` when given.
std::vector<ScenarioCase> load_text(const std::string& name, const std::string& text,
                                    std::vector<Diagnostic>* warnings = nullptr) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mvdc_objects_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  std::ofstream(file) << text;
  ScenarioOptions options;
  options.warnings = warnings;
  return load_scenario(file.string(), options);
}

// The messages of the warnings, one a line.
std::string messages(const std::vector<Diagnostic>& warnings) {
  std::string out;
  for (const Diagnostic& w : warnings) out += w.message + "\n";
  return out;
}

std::string scenario(const std::string& tool, const std::string& objects) {
  return fmt::format(
      "duration: 0.01\n"
      "robot:\n"
      "  type: planar_2link\n"
      "  initial_tool_position: {}\n"
      "environment:\n"
      "  objects:\n"
      "{}"
      "controller: {}/graphs/mvdfc.yaml\n",
      tool, objects, MVDC_SOURCE_DIR);
}

TEST(Objects, EveryShapeAndItsKeysReachTheSpec) {
  const std::vector<ScenarioCase> cases =
      load_text("shapes.yaml", scenario("[0.5, -0.45]",
                                        "    by_rpy:\n"
                                        "      type: box\n"
                                        "      center: [0.5, 0.0, -0.55]\n"
                                        "      size: [0.4, 0.2, 0.1]\n"
                                        "      orientation: {rpy: [0, 20, 0]}\n"
                                        "      stiffness: 50000\n"
                                        "      friction: 0.3\n"
                                        "    by_axis:\n"
                                        "      type: box\n"
                                        "      center: [0.5, 0.0, -0.55]\n"
                                        "      size: [0.4, 0.2, 0.1]\n"
                                        "      orientation: {rotation_axis: [0, 2, 0], rotation_angle: 20}\n"
                                        "      stiffness: 50000\n"
                                        "      present: false\n"
                                        "    ball:\n"
                                        "      type: sphere\n"
                                        "      center: [0.9, 0.0, -0.9]\n"
                                        "      radius: 0.1\n"
                                        "      stiffness: 40000\n"
                                        "      friction: 0.2\n"
                                        "      static_friction: 0.25\n"
                                        "    crest:\n"
                                        "      type: cylinder\n"
                                        "      center: [0.5, 0.0, -0.9]\n"
                                        "      radius: 0.3\n"
                                        "      length: 0.4\n"
                                        "      axis: [0, 3, 4]\n"
                                        "      stiffness: 30000\n"
                                        "      damping: 5\n"));
  ASSERT_EQ(cases.size(), 1u);
  const std::vector<ObjectSpec>& o = cases.front().objects;
  ASSERT_EQ(o.size(), 4u);
  const Eigen::Matrix3d ry = Eigen::AngleAxisd(20.0 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
  ASSERT_TRUE(std::holds_alternative<BoxGeometry>(o[0].geometry));
  ASSERT_TRUE(std::holds_alternative<BoxGeometry>(o[1].geometry));
  EXPECT_LT((std::get<BoxGeometry>(o[0].geometry).rotation - ry).norm(), 1e-15);
  EXPECT_LT((std::get<BoxGeometry>(o[1].geometry).rotation - ry).norm(), 1e-15);
  EXPECT_EQ(o[0].contact.friction, 0.3);
  EXPECT_EQ(o[0].contact.static_coefficient(), 0.3);  // static_friction defaults to friction
  EXPECT_EQ(o[1].contact.friction, 0.0);
  EXPECT_TRUE(o[1].contact.frictionless());
  EXPECT_FALSE(o[1].present);
  ASSERT_TRUE(std::holds_alternative<SphereGeometry>(o[2].geometry));
  EXPECT_EQ(std::get<SphereGeometry>(o[2].geometry).radius, 0.1);
  EXPECT_EQ(o[2].contact.stiffness, 40000.0);
  EXPECT_EQ(o[2].contact.static_coefficient(), 0.25);
  ASSERT_TRUE(std::holds_alternative<CylinderGeometry>(o[3].geometry));
  const CylinderGeometry& crest = std::get<CylinderGeometry>(o[3].geometry);
  EXPECT_EQ(crest.radius, 0.3);
  EXPECT_EQ(crest.length, 0.4);
  EXPECT_LT((crest.axis - Eigen::Vector3d(0, 0.6, 0.8)).norm(), 1e-15);
  EXPECT_EQ(o[3].contact.damping, 5.0);
}

TEST(Objects, ClosedLoopBuildsTheRotatedBoxOfTheFile) {
  // A box rotated 20 deg about y; the tool starts 0.1 mm under its top face at (0.5, -0.5): the
  // first physics step's force is K * 1e-4 along the rotated normal R z = (sin 20, 0, cos 20).
  const double depth = 1e-4, tilt = 20.0 * kDeg, half_z = 0.05;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d center = Eigen::Vector3d(0.5, 0.0, -0.5) - R * Eigen::Vector3d(0.0, 0.0, half_z - depth);
  const std::vector<ScenarioCase> cases =
      load_text("rotated.yaml", scenario("[0.5, -0.5]", fmt::format("    slope:\n"
                                                                    "      type: box\n"
                                                                    "      center: [{:.17g}, 0.0, {:.17g}]\n"
                                                                    "      size: [0.4, 0.2, 0.1]\n"
                                                                    "      orientation: {{rpy: [0, 20, 0]}}\n"
                                                                    "      stiffness: 50000\n",
                                                                    center.x(), center.z())));
  ASSERT_EQ(cases.size(), 1u);
  ClosedLoop loop(cases.front());
  loop.step();
  const AxisVector& f = loop.true_force();  // task axes x, z
  EXPECT_NEAR(f[0], 5.0 * std::sin(tilt), 1e-9);
  EXPECT_NEAR(f[1], 5.0 * std::cos(tilt), 1e-9);
}

// The load's checks on the new shapes: a tool that starts inside a cylinder, a desired force no
// sphere can give, a proximity ray that misses a cylinder.
TEST(Objects, ChecksKnowEveryShape) {
  const std::string crest =
      "    crest: {type: cylinder, center: [0.5, 0.0, -0.8], radius: 0.3, length: 0.4, axis: [0, 1, 0], "
      "stiffness: 50000}\n";
  std::vector<Diagnostic> w;
  load_text("inside.yaml", scenario("[0.5, -0.501]", crest), &w);
  EXPECT_EQ(messages(w),
            "the tool starts 0.001 m inside object 'crest' (tool point (0.5, 0, -0.501) m): a contact force of 50 N "
            "at t = 0\n");
  w.clear();
  load_text("on_crest.yaml", scenario("[0.5, -0.499]", crest), &w);
  EXPECT_EQ(messages(w), "");
  // a sphere above the tool cannot push it up (+z, the graph's 10 N); one below and aside can
  w.clear();
  load_text(
      "above.yaml",
      scenario("[0.5, -0.45]", "    ball: {type: sphere, center: [0.5, 0.0, -0.2], radius: 0.1, stiffness: 50000}\n"),
      &w);
  EXPECT_EQ(messages(w),
            "10 N on z cannot be reached: no object can push the tool toward +z from its start (0.5, 0, -0.45) m (the "
            "force on the tool is along the outward normal of the surface it touches)\n");
  w.clear();
  load_text(
      "aside.yaml",
      scenario("[0.5, -0.45]", "    ball: {type: sphere, center: [0.8, 0.0, -0.6], radius: 0.1, stiffness: 50000}\n"),
      &w);
  EXPECT_EQ(messages(w), "");
  // a ray along +x from above the crest misses it; straight down it meets it
  for (const char* direction : {"[1, 0, 0]", "[0, 0, -1]"}) {
    w.clear();
    load_text("ray.yaml",
              scenario("[0.5, -0.45]", crest) +
                  fmt::format("sensors:\n  proximity:\n    - {{direction: {}, range: 0.2}}\n", direction),
              &w);
    const bool meets = std::string(direction) == "[0, 0, -1]";
    EXPECT_EQ(messages(w).find("meets no object") == std::string::npos, meets) << direction << ": " << messages(w);
  }
}

ObjectSpec object_of(ShapeGeometry geometry) {
  ObjectSpec o;
  o.name = "o";
  o.geometry = std::move(geometry);
  return o;
}

void expect_outline(const Outline& got, const Outline& want, const char* what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(got[i].first, want[i].first, 1e-15) << what << " point " << i;
    EXPECT_NEAR(got[i].second, want[i].second, 1e-15) << what << " point " << i;
  }
}

// Each shape's entry is found by its geometry; its outline in the x-z plane (world axes 0 and 2),
// whether a point lies within the face the analysis models, and how the analysis names it when it
// refuses it.
TEST(Objects, EachShapeHasItsOutlineFaceEdgesAndAnalysisName) {
  std::vector<std::string> names;
  for (const ShapeType* t : shape_types()) names.push_back(t->name);
  EXPECT_EQ(names, (std::vector<std::string>{"box", "plane", "sphere", "cylinder"}));

  // the paper's workpiece: the hull of its corners, counter-clockwise from the lowest x
  const ObjectSpec box = object_of(BoxGeometry{Eigen::Vector3d(0.5, 0.0, -0.55), Eigen::Vector3d(0.2, 0.1, 0.05)});
  const ShapeType& box_type = shape_type(box);
  EXPECT_STREQ(box_type.name, "box");
  expect_outline(box_type.outline(box, 0, 2), {{0.3, -0.6}, {0.7, -0.6}, {0.7, -0.5}, {0.3, -0.5}}, "box");
  EXPECT_TRUE(box_type.within_face(box, 2, Eigen::Vector3d(0.69, 0.09, -0.5)));
  EXPECT_FALSE(box_type.within_face(box, 2, Eigen::Vector3d(0.71, 0.0, -0.5)));   // beyond the x edge
  EXPECT_FALSE(box_type.within_face(box, 2, Eigen::Vector3d(0.5, -0.11, -0.5)));  // beyond the y edge
  EXPECT_TRUE(box_type.within_face(box, 0, Eigen::Vector3d(0.9, 0.0, -0.55)));    // the x face: x is free
  EXPECT_EQ(box_type.unmodelled(box), nullptr);
  // a cube turned 45 deg about y: a diamond of half-diagonal 0.1 sqrt(2)
  const double d = 0.1 * std::sqrt(2.0);
  const Eigen::Matrix3d ry45 = Eigen::AngleAxisd(45.0 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const ObjectSpec turned = object_of(BoxGeometry{Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.1), ry45});
  const Outline diamond = shape_type(turned).outline(turned, 0, 2);
  ASSERT_EQ(diamond.size(), 4u);
  const Outline want{{-d, 0.0}, {0.0, -d}, {d, 0.0}, {0.0, d}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(diamond[i].first, want[i].first, 1e-15) << i;
    EXPECT_NEAR(diamond[i].second, want[i].second, 1e-15) << i;
  }
  EXPECT_STREQ(shape_type(turned).unmodelled(turned), "a rotated box");

  // a plane: a strip 10 m along its section and 5 m deep on its inside; none across the section
  const ObjectSpec floor = object_of(PlaneGeometry{Eigen::Vector3d::UnitZ(), -0.5});
  const ShapeType& plane_type = shape_type(floor);
  EXPECT_STREQ(plane_type.name, "plane");
  expect_outline(plane_type.outline(floor, 0, 2), {{5.0, -0.5}, {-5.0, -0.5}, {-5.0, -5.5}, {5.0, -5.5}}, "plane");
  const ObjectSpec wall = object_of(PlaneGeometry{Eigen::Vector3d::UnitY(), 0.2});
  EXPECT_TRUE(plane_type.outline(wall, 0, 2).empty());
  EXPECT_TRUE(plane_type.within_face(floor, -1, Eigen::Vector3d(100.0, 0.0, -0.6)));
  EXPECT_EQ(plane_type.unmodelled(floor), nullptr);

  // a sphere: 48 points of its great circle, from +x counter-clockwise
  const ObjectSpec ball = object_of(SphereGeometry{Eigen::Vector3d(0.8, 0.0, -0.6), 0.1});
  const ShapeType& sphere_type = shape_type(ball);
  EXPECT_STREQ(sphere_type.name, "sphere");
  const Outline circle = sphere_type.outline(ball, 0, 2);
  ASSERT_EQ(circle.size(), 48u);
  EXPECT_NEAR(circle[0].first, 0.9, 1e-15);
  EXPECT_NEAR(circle[0].second, -0.6, 1e-15);
  EXPECT_NEAR(circle[12].first, 0.8, 1e-15);
  EXPECT_NEAR(circle[12].second, -0.5, 1e-15);
  for (const auto& [x, z] : circle) EXPECT_NEAR(std::hypot(x - 0.8, z + 0.6), 0.1, 1e-15);
  // the analysis's face: the tangent plane at the nearest surface, through p + depth n
  EXPECT_EQ(sphere_type.unmodelled(ball), nullptr);
  EXPECT_FALSE(sphere_type.aligned_face(ball, Eigen::Vector3d(0.9, 0.0, -0.45), {true, false, true}));  // outside
  const Eigen::Vector3d p(0.83, 0.0, -0.56);  // 0.05 m from the centre: 0.05 m deep, normal (0.6, 0, 0.8)
  const auto face = sphere_type.aligned_face(ball, p, {true, false, true});
  ASSERT_TRUE(face);
  EXPECT_NEAR(face->normal.x(), 0.6, 1e-15);
  EXPECT_NEAR(face->normal.z(), 0.8, 1e-15);
  EXPECT_NEAR(face->offset, face->normal.dot(Eigen::Vector3d(0.8, 0.0, -0.6)) + 0.1, 1e-15);  // n.c + r
  EXPECT_TRUE(sphere_type.within_face(ball, -1, p));
  EXPECT_FALSE(sphere_type.within_face(ball, -1, Eigen::Vector3d(0.9, 0.0, -0.45)));

  // a cylinder: not drawn; its face the tangent plane along its side (normal radial, across the axis)
  const ObjectSpec crest =
      object_of(CylinderGeometry{Eigen::Vector3d(0.5, 0.0, -0.8), 0.3, 0.4, Eigen::Vector3d::UnitY()});
  EXPECT_STREQ(shape_type(crest).name, "cylinder");
  EXPECT_TRUE(shape_type(crest).outline(crest, 0, 2).empty());
  EXPECT_EQ(shape_type(crest).unmodelled(crest), nullptr);
  const Eigen::Vector3d q(0.5 + 0.6 * 0.25, 0.05, -0.8 + 0.8 * 0.25);  // 0.25 m from the axis: 0.05 m deep
  const auto side = shape_type(crest).aligned_face(crest, q, {true, false, true});
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->normal.x(), 0.6, 1e-15);
  EXPECT_NEAR(side->normal.y(), 0.0, 1e-15);
  EXPECT_NEAR(side->normal.z(), 0.8, 1e-15);
  EXPECT_NEAR(side->offset, side->normal.dot(Eigen::Vector3d(0.5, 0.0, -0.8)) + 0.3, 1e-15);  // n.axis + R
}

}  // namespace
}  // namespace mvdc::sim
