# Tests of the Bullet simulator (mvdc_sim). Added by tests/CMakeLists.txt when MVDC_SIMULATOR.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

foreach(name IN ITEMS planar_arm_test free_motion_test contact_test force_sensor_test proximity_sensor_test
                    force_sampling_test friction_test shapes_test position_servo_test)
  add_executable(sim_${name} ${name}.cc)
  target_link_libraries(sim_${name} PRIVATE mvdc_sim GTest::gtest_main)
  mvdc_set_warnings(sim_${name})
  gtest_discover_tests(sim_${name} DISCOVERY_TIMEOUT 60)
endforeach()

# URDF arms (sim/urdf_arm.h) and the `type: urdf` robot section.
mvdc_add_test(sim_urdf_arm_test SOURCES urdf_arm_test.cc LIBS mvdc_sim)
mvdc_add_test(sim_urdf_scenario_test SOURCES urdf_scenario_test.cc LIBS mvdc_runner)
# A tool with extent (sim/tool_shape.h): the disc's penalty points, force and moment.
mvdc_add_test(sim_disc_tool_test SOURCES disc_tool_test.cc LIBS mvdc_sim)
mvdc_add_test(sim_sphere_tool_test SOURCES sphere_tool_test.cc LIBS mvdc_sim)

# The simulated wrist force/torque sensor (sim/wrist_sensor.h), its tool as the arm's payload, and
# its step without allocation (an executable of its own: it links the counting allocator).
mvdc_add_test(sim_wrist_sensor_test SOURCES wrist_sensor_test.cc LIBS mvdc_sim)
mvdc_add_test(sim_wrist_sensor_realtime_test SOURCES wrist_sensor_realtime_test.cc
              LIBS mvdc_sim mvdc_test_counting_allocator)

# UrdfChain's kinematics and dynamics against Orocos KDL (Debian's liborocos-kdl-dev), an
# independent oracle. Only this test links KDL; its KDL chain is built from the same URDF through
# urdfdom (kdl_chain_from_urdf.cc). ctest names start with urdf_chain_matches_kdl/.
find_package(orocos_kdl REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM_TEST REQUIRED IMPORTED_TARGET urdfdom)
add_executable(sim_urdf_chain_kdl_test urdf_chain_kdl_test.cc kdl_chain_from_urdf.cc)
target_include_directories(sim_urdf_chain_kdl_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(sim_urdf_chain_kdl_test PRIVATE mvdc_sim ${orocos_kdl_LIBRARIES} PkgConfig::URDFDOM_TEST
                                                      GTest::gtest GTest::gtest_main)
target_compile_definitions(sim_urdf_chain_kdl_test PRIVATE MVDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mvdc_set_warnings(sim_urdf_chain_kdl_test)
gtest_discover_tests(sim_urdf_chain_kdl_test TEST_PREFIX "urdf_chain_matches_kdl/" WORKING_DIRECTORY
                     ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
