# mvdc_core (libmvdc.so): the framework, which knows no node or force type by name; the built-in
# types are mvdc_builtins (layers/CMakeLists.txt), above it. Shared, so that plugins and the host
# share one copy of every framework symbol. tests/scripts/core_layering_test.sh keeps framework/
# from including layers/, virtual_forces/ or sim/.
# The sources compile once, into mvdc_core_objects: libmvdc.so is made of these objects, and the
# mvdc tool links the same objects into its executable (tools/cli/CMakeLists.txt, docs/performance.md).
add_library(mvdc_core_objects OBJECT
  atomic_file.cc
  compiled_expression.cc
  config_node.cc
  contact_force_cap.cc
  controller.cc
  csv_format.cc
  diagnostics.cc
  execution_plan.cc
  expression.cc
  expression_evaluate.cc
  expression_parse.cc
  graph.cc
  graph_builder.cc
  graph_builder_parse.cc
  graph_keys.cc
  graph_printer.cc
  graph_state.cc
  latency_histogram.cc
  log_schema.cc
  loop_row.cc
  msd_integrator.cc
  node.cc
  overrides.cc
  param_decl.cc
  phase_machine.cc
  phases.cc
  plugin_loader.cc
  plugin_policy.cc
  recorder.cc
  recorder_drain.cc
  rt_loop.cc
  reference_doc.cc
  registry.cc
  safety_limits.cc
  singularity_guard.cc
  task_frame.cc
  tool_identification.cc
  wrench_conditioner.cc
  wrong_sign_detector.cc
)
add_library(mvdc_core SHARED $<TARGET_OBJECTS:mvdc_core_objects>)
add_library(mvdc::core ALIAS mvdc_core)
set_target_properties(mvdc_core PROPERTIES OUTPUT_NAME mvdc VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                           EXPORT_NAME core)
find_package(Threads REQUIRED)  # RecorderDrain's thread
foreach(target mvdc_core_objects mvdc_core)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mvdc>)
  target_link_libraries(${target} PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
endforeach()
mvdc_set_warnings(mvdc_core_objects)
# the installed plugin directory, searched for plugins named in a graph (framework/plugin_policy.h)
set_source_files_properties(plugin_policy.cc PROPERTIES COMPILE_DEFINITIONS
                            MVDC_INSTALLED_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/mvdc/plugins")
