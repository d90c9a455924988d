// The robot types: the list is their registration (each type's keys in <type>.h, its RobotType
// table in <type>.cc).
#pragma once

#include <tuple>
#include <vector>

#include "scenario/robots/planar_2link.h"
#include "scenario/robots/urdf.h"

namespace mvdc::sim {

/// Every robot type, in the order the messages list them (one line per type).
using RobotTypeList = std::tuple<Planar2LinkRobot, UrdfRobot>;

/// Every robot type's keys, in RobotTypeList's order.
inline const std::vector<const RobotKeys*>& robot_keys() {
  static const std::vector<const RobotKeys*> all =
      std::apply([](auto... t) { return std::vector<const RobotKeys*>{&decltype(t)::keys()...}; }, RobotTypeList{});
  return all;
}

}  // namespace mvdc::sim
