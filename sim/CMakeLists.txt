# mvdc_sim: Bullet (double precision) world, robots, environment and sensors.
# Depends on Bullet, Eigen and the header-only framework types; never on mvdc_core.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET bullet-float64)  # carries -DBT_USE_DOUBLE_PRECISION
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
endif()

# Bullet's headers are not warning-clean: make their include dirs SYSTEM for every consumer.
get_target_property(_mvdc_bullet_inc PkgConfig::BULLET64 INTERFACE_INCLUDE_DIRECTORIES)
if(_mvdc_bullet_inc)
  set_target_properties(PkgConfig::BULLET64 PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_mvdc_bullet_inc}")
endif()

add_library(mvdc_sim STATIC
  world.cc
  position_servo.cc
  planar_arm.cc
  environment.cc
  contact_law.cc
  force_sensor.cc
  wrist_sensor.cc
  point_inside.cc
  tool_shape.cc
  proximity_sensor.cc
  simulation.cc
  joint_friction.cc
  urdf_arm.cc
  urdf_chain.cc
  urdf_chain_dynamics.cc)
set_target_properties(mvdc_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(mvdc_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_features(mvdc_sim PUBLIC cxx_std_20)
target_link_libraries(mvdc_sim PUBLIC PkgConfig::BULLET64 Eigen3::Eigen)
# URDF arms (sim/urdf_arm.cc): Debian's liburdfdom-dev, through its pkg-config file (urdfdom + console_bridge).
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
target_link_libraries(mvdc_sim PRIVATE PkgConfig::URDFDOM)
mvdc_set_warnings(mvdc_sim)
