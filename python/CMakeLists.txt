# The Python package mvdc (docs/python.md): python/mvdc/*.py (pure Python) and the extension
# mvdc._core (python/src/, pybind11), assembled at <build>/python/mvdc so that
# PYTHONPATH=<build>/python python3 -c "import mvdc" works, and installed by `cmake --install`.
#
# The interpreter is Debian's /usr/bin/python3 unless -DPython3_EXECUTABLE=... says otherwise: an
# earlier `python3` on PATH (pyenv, a venv) may lack numpy or be another Python version.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the mvdc module is built for")
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "mvdc: Python module off (needs Python 3 development files and pybind11: pybind11-dev python3-dev)")
  return()
endif()
message(STATUS "mvdc: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

set(_mvdc_py_dir ${PROJECT_BINARY_DIR}/python/mvdc)
# Without the simulator (MVDC_SIMULATOR=OFF) the module has its errors, graph, controller and
# hardware-tool parts only: no run, sweep, analyze, test, replay or design.
pybind11_add_module(mvdc_python MODULE
  src/module.cc
  src/errors.cc
  src/graph_bindings.cc
  src/controller_bindings.cc
  src/hardware_bindings.cc)
if(MVDC_SIMULATOR)
  target_sources(mvdc_python PRIVATE src/runner_bindings.cc src/expect_bindings.cc src/design_bindings.cc)
  target_link_libraries(mvdc_python PRIVATE mvdc_design mvdc_expect mvdc_analysis mvdc_runner mvdc_builtins)
else()
  target_link_libraries(mvdc_python PRIVATE mvdc_runner_base mvdc_builtins)
endif()
target_compile_definitions(mvdc_python PRIVATE MVDC_WITH_SIMULATOR=$<BOOL:${MVDC_SIMULATOR}>)
target_include_directories(mvdc_python PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(mvdc_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${_mvdc_py_dir})
mvdc_set_warnings(mvdc_python)

# the pure-Python half and the type stubs, next to the extension (copied again when they change)
set(_mvdc_py_files __init__.py errors.py overrides.py runs.py design.py _core.pyi py.typed)
foreach(f IN LISTS _mvdc_py_files)
  configure_file(mvdc/${f} ${_mvdc_py_dir}/${f} COPYONLY)
endforeach()

# Installed where that interpreter looks under the prefix: lib/python3.X/dist-packages for
# Debian's python3 (found as is under /usr and /usr/local; elsewhere put it on PYTHONPATH).
set(MVDC_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the mvdc package, relative to the prefix")
foreach(f IN LISTS _mvdc_py_files)
  install(FILES mvdc/${f} DESTINATION ${MVDC_PYTHON_INSTALL_DIR}/mvdc)
endforeach()
install(TARGETS mvdc_python LIBRARY DESTINATION ${MVDC_PYTHON_INSTALL_DIR}/mvdc)
# The extension finds libmvdc and libmvdc_builtins relative to itself: in the build tree at
# <build>/framework, installed at the prefix's lib directory. One RUNPATH for both, so that nothing
# is rewritten at install (a rewritten one is padded with an empty entry, the current directory,
# docs/dependencies.md "RUNPATH"); each entry stays inside the build tree or the prefix.
file(RELATIVE_PATH _mvdc_py_to_lib "/${MVDC_PYTHON_INSTALL_DIR}/mvdc" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(mvdc_python PROPERTIES BUILD_WITH_INSTALL_RPATH ON
                                             INSTALL_RPATH "$ORIGIN/../../framework;$ORIGIN/${_mvdc_py_to_lib}")
