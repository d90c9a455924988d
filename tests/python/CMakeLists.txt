# The Python tests (pytest, one CTest test per file: python.<file>), the notebook and the
# Controller.step benchmark, run with the interpreter the module was built for and
# PYTHONPATH=<build>/python. Added by tests/CMakeLists.txt when the module is built.
set(_mvdc_py_env
  PYTHONPATH=${PROJECT_BINARY_DIR}/python
  PYTHONDONTWRITEBYTECODE=1
  MVDC_CLI=$<TARGET_FILE:mvdc>
  MVDC_EXAMPLE_PLUGIN=$<TARGET_FILE:deadband_external_force>
  MVDC_TEST_PLUGIN_DIR=${PROJECT_BINARY_DIR}/tests/plugins/test_plugins)
# Without the simulator (MVDC_SIMULATOR=OFF) the module has its graph, controller and hardware-tool
# parts only: those files run, and a scenario is refused as by the CLI (test_graph).
set(_mvdc_py_tests test_graph test_controller test_hardware_tools)
if(MVDC_SIMULATOR)
  list(APPEND _mvdc_py_tests test_run test_sweep test_study test_analyze test_plugin test_design)
endif()
foreach(name IN LISTS _mvdc_py_tests)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${_mvdc_py_env}" TIMEOUT 300 LABELS python)
endforeach()

if(NOT MVDC_SIMULATOR)
  return()
endif()

# examples/notebooks/damping_sweep.ipynb executed with nbclient; figure and executed notebook in
# <build>/tests/python/notebook/
add_test(NAME python.notebook_damping_sweep
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.py
                 ${PROJECT_SOURCE_DIR}/examples/notebooks/damping_sweep.ipynb ${CMAKE_CURRENT_BINARY_DIR}/notebook
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.notebook_damping_sweep PROPERTIES ENVIRONMENT "${_mvdc_py_env}" TIMEOUT 300 LABELS python)

# Controller.step from a Python loop (docs/performance.md); fails above a generous bound only
add_test(NAME python.bench_controller_step
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_controller_step.py --calls 20000 --max-us 50
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.bench_controller_step PROPERTIES ENVIRONMENT "${_mvdc_py_env}" TIMEOUT 300 LABELS python)

