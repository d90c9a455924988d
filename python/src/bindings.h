// The pieces of the Python extension mvdc._core, one per file (python/src/).
#pragma once

#include <string>
#include <vector>

#include <pybind11/pybind11.h>

namespace mvdc::python {

void bind_errors(pybind11::module_& m);          // ConfigError translation (errors.cc)
void bind_graph(pybind11::module_& m);           // Graph, load_graph, validate, load_plugin (graph_bindings.cc)
void bind_controller(pybind11::module_& m);      // Controller (controller_bindings.cc)
void bind_runner(pybind11::module_& m);          // run, sweep, analyze, replay (runner_bindings.cc)
void bind_expect(pybind11::module_& m);          // test: scenario expectations (expect_bindings.cc)
void bind_hardware_tools(pybind11::module_& m);  // identify_tool, check_signs (hardware_bindings.cc)
void bind_design(pybind11::module_& m);          // design: mvdc design (design_bindings.cc)

}  // namespace mvdc::python
