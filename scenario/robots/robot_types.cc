#include "scenario/robots/robot_type.h"

#include <stdexcept>

namespace mvdc::sim {

// one line per robot type: its table, in its own file
const RobotType& planar_2link_robot();
const RobotType& urdf_robot();

const std::vector<const RobotType*>& robot_types() {
  static const std::vector<const RobotType*> all{&planar_2link_robot(), &urdf_robot()};
  return all;
}

const RobotType* find_robot_type(const std::string& name) {
  for (const RobotType* t : robot_types())
    if (name == t->name) return t;
  return nullptr;
}

const RobotType& robot_type(const RobotSpec& robot) {
  if (const RobotType* t = find_robot_type(robot.type)) return *t;
  throw std::logic_error("robot_type: unknown robot type '" + robot.type + "'");
}

}  // namespace mvdc::sim
