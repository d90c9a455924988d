// The environment at the operating point, as the analysis sees it (docs/analysis.md): which
// object face the tool presses, and what the proximity sensors read there.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/types.h"
#include "scenario/scenario.h"

namespace mvdc::analysis {

/// 0, 1, 2 for the world axes "x", "y", "z"; -1 for any other task axis.
int world_component(const std::string& axis);

/// A task-axis vector as a world point (axes not named x, y, z are dropped).
Eigen::Vector3d to_world(const AxisVector& x, const std::vector<std::string>& axes);

/// The face of an object that the tool presses into.
struct Face {
  int object = -1;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< world, outward
  double offset = 0.0;                                ///< n.p <= offset is inside, m
  int axis = -1;                                      ///< box: the face's world axis
};

/// The face of the first present object that contains p (world, m), with the least depth (as the
/// simulator's point-in-box penalty does); only faces whose normal lies in the task axes.
std::optional<Face> face_containing(const std::vector<sim::ObjectSpec>& objects, const Eigen::Vector3d& p,
                                    const std::vector<bool>& world_in_task);

/// The face normal on the task axes.
AxisVector normal_on_axes(const Face& face, const std::vector<std::string>& axes);

/// What each proximity sensor reads with the tool pressed into `face` (m): 0 for a sensor that
/// looks into the face (as the simulated sensor does in contact), +inf (no reading) otherwise;
/// kMaxProximityChannels values.
std::vector<double> proximity_in_contact(const std::vector<sim::ProximitySpec>& sensors, const Face& face);

}  // namespace mvdc::analysis
