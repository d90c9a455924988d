#include "scenario/robots/robot_type.h"

#include <stdexcept>
#include <tuple>

#include "scenario/robots/robot_list.h"

namespace mvdc::sim {

const std::vector<const RobotType*>& robot_types() {
  // each type's table, in its own file
  static const std::vector<const RobotType*> all =
      std::apply([](auto... t) { return std::vector<const RobotType*>{&decltype(t)::type()...}; }, RobotTypeList{});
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
