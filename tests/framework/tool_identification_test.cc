// framework/tool_identification.h: the least-squares tool estimate against closed forms.
#include "framework/tool_identification.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace mvdc {
namespace {

const Eigen::Vector3d kGravity{0.0, 0.0, -9.81};

// The noise-free reading of a tool (m, c) with bias b at sensor orientation R_ws.
StaticWrenchSample reading(const Eigen::Matrix3d& r_ws, double m, const Eigen::Vector3d& c, const Wrench& b) {
  const Eigen::Vector3d weight = m * r_ws.transpose() * kGravity;
  StaticWrenchSample s;
  s.sensor_rotation = r_ws;
  s.reading << weight + b.head<3>(), c.cross(weight) + b.tail<3>();
  return s;
}

Eigen::Matrix3d about(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

// Gravity along the sensor's -x, -y and -z: R_ws^T g / |g| = -e_x, -e_y, -e_z.
std::vector<Eigen::Matrix3d> three_axes() {
  return {about(Eigen::Vector3d::UnitY(), -90.0), about(Eigen::Vector3d::UnitX(), 90.0), Eigen::Matrix3d::Identity()};
}

const Eigen::Vector3d kCom{0.01, -0.02, 0.04};
Wrench bias() { return (Wrench() << 2.0, -1.0, 3.0, 0.05, -0.03, 0.02).finished(); }

TEST(ToolIdentification, RecoversMassCentreOfMassAndBiasExactlyFromThreeOrientations) {
  std::vector<StaticWrenchSample> samples;
  for (const auto& r : three_axes()) samples.push_back(reading(r, 0.5, kCom, bias()));
  for (const auto& s : samples)  // the poses are the intended ones
    EXPECT_NEAR((s.sensor_rotation.transpose() * kGravity / 9.81).sum(), -1.0, 1e-12);
  const ToolEstimate e = identify_tool(samples, kGravity);
  EXPECT_NEAR(e.mass, 0.5, 1e-12);
  EXPECT_NEAR((e.center_of_mass - kCom).norm(), 0.0, 1e-12);
  EXPECT_NEAR((e.bias - bias()).norm(), 0.0, 1e-12);
  EXPECT_LT(e.force_residual, 1e-12);
  EXPECT_LT(e.moment_residual, 1e-12);
}

TEST(ToolIdentification, ConditionNumbersOfThreeOrthogonalGravityDirectionsHaveClosedForms) {
  // Force system [u_i, I] (u_i = -e_i): A^T A has eigenvalues 3 +- sqrt(3) and 3 (twice).
  // Moment system [-[u_i]x, I]: (5 +- sqrt(13)) / 2, 2 and 3.
  std::vector<StaticWrenchSample> samples;
  for (const auto& r : three_axes()) samples.push_back(reading(r, 0.5, kCom, bias()));
  const ToolEstimate e = identify_tool(samples, kGravity);
  EXPECT_NEAR(e.force_condition, std::sqrt((3.0 + std::sqrt(3.0)) / (3.0 - std::sqrt(3.0))), 1e-9);
  EXPECT_NEAR(e.moment_condition, std::sqrt((5.0 + std::sqrt(13.0)) / (5.0 - std::sqrt(13.0))), 1e-9);
}

TEST(ToolIdentification, ResidualIsTheNoiseLeftAfterTheFit) {
  // 200 random orientations, Gaussian noise sigma on each component: the rms residual of a fit
  // with p unknowns over 3n equations is sigma sqrt((3n - p) / 3n) in expectation.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double sigma_f = 0.05, sigma_t = 0.002;
  std::vector<StaticWrenchSample> samples;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Matrix3d r = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    StaticWrenchSample s = reading(r, 0.5, kCom, bias());
    for (int k = 0; k < 3; ++k) s.reading[k] += sigma_f * noise(rng);
    for (int k = 3; k < 6; ++k) s.reading[k] += sigma_t * noise(rng);
    samples.push_back(s);
  }
  const ToolEstimate e = identify_tool(samples, kGravity);
  EXPECT_NEAR(e.force_residual, sigma_f * std::sqrt((600.0 - 4.0) / 600.0), 0.1 * sigma_f);
  EXPECT_NEAR(e.moment_residual, sigma_t * std::sqrt((600.0 - 6.0) / 600.0), 0.1 * sigma_t);
  EXPECT_NEAR(e.mass, 0.5, 0.005);
  EXPECT_LT((e.center_of_mass - kCom).norm(), 0.002);
}

TEST(ToolIdentification, RefusesFewerThanThreePoses) {
  std::vector<StaticWrenchSample> samples;
  for (const auto& r : three_axes()) samples.push_back(reading(r, 0.5, kCom, bias()));
  samples.pop_back();
  try {
    identify_tool(samples, kGravity);
    FAIL() << "two poses accepted";
  } catch (const IllPosedPoses& e) {
    EXPECT_STREQ(e.what(), "2 static poses found; identify-tool needs at least 3 orientations of the tool, held still");
  }
}

TEST(ToolIdentification, RefusesTurnsAboutTheVerticalAlone) {
  // The tool pointing down, turned about the vertical: gravity stays along the sensor's z, the
  // centre of mass's z and the moment bias cannot be told apart (the moment system is singular).
  std::vector<StaticWrenchSample> samples;
  for (double yaw : {0.0, 60.0, 120.0, 180.0})
    samples.push_back(reading(about(Eigen::Vector3d::UnitZ(), yaw), 0.5, kCom, bias()));
  try {
    identify_tool(samples, kGravity);
    FAIL() << "turns about the vertical accepted";
  } catch (const IllPosedPoses& e) {
    EXPECT_NE(
        std::string(e.what()).find("the 4 poses do not turn gravity enough in the sensor frame (condition number "),
        std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("> 100)"), std::string::npos) << e.what();
  }
}

TEST(ToolIdentification, RefusesTiltsTooSmallToSeparateMassFromBias) {
  // Tilts of 0.5 deg: well defined in exact arithmetic, but the condition number is ~ 1 / angle.
  std::vector<StaticWrenchSample> samples;
  samples.push_back(reading(Eigen::Matrix3d::Identity(), 0.5, kCom, bias()));
  samples.push_back(reading(about(Eigen::Vector3d::UnitX(), 0.5), 0.5, kCom, bias()));
  samples.push_back(reading(about(Eigen::Vector3d::UnitY(), 0.5), 0.5, kCom, bias()));
  EXPECT_THROW(identify_tool(samples, kGravity), IllPosedPoses);
  // ... and 30 deg tilts are accepted.
  samples[1] = reading(about(Eigen::Vector3d::UnitX(), 30.0), 0.5, kCom, bias());
  samples[2] = reading(about(Eigen::Vector3d::UnitY(), 30.0), 0.5, kCom, bias());
  const ToolEstimate e = identify_tool(samples, kGravity);
  EXPECT_LT(std::max(e.force_condition, e.moment_condition), kMaxToolCondition);
  EXPECT_NEAR(e.mass, 0.5, 1e-9);
}

TEST(ToolIdentification, RefusesANegativeMassNamingTheSign) {
  // A reading of the wrong sign looks like a tool that falls upwards.
  std::vector<StaticWrenchSample> samples;
  for (const auto& r : three_axes()) {
    StaticWrenchSample s = reading(r, 0.5, kCom, bias());
    s.reading = -s.reading;
    samples.push_back(s);
  }
  try {
    identify_tool(samples, kGravity);
    FAIL() << "a negative mass accepted";
  } catch (const IllPosedPoses& e) {
    EXPECT_STREQ(e.what(),
                 "the estimated mass -0.5 kg is not positive: the readings do not follow gravity (is the sign of the "
                 "reading, or the sensor frame, right?)");
  }
}

}  // namespace
}  // namespace mvdc
