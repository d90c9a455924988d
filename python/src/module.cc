// mvdc._core: the compiled half of the Python package mvdc (python/mvdc/ is the other half).
#include "python/src/bindings.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "Compiled core of the mvdc package; use the names re-exported by `mvdc`.";
  mvdc::python::bind_errors(m);
  mvdc::python::bind_graph(m);
  mvdc::python::bind_controller(m);
  mvdc::python::bind_hardware_tools(m);
  // the simulation, sweeps, analysis and design: absent from a build without the simulator
  // (MVDC_SIMULATOR=OFF), whose mvdc package then refuses run() and the rest in one line
  m.attr("_simulator") = static_cast<bool>(MVDC_WITH_SIMULATOR);
#if MVDC_WITH_SIMULATOR
  mvdc::python::bind_runner(m);
  mvdc::python::bind_expect(m);
  mvdc::python::bind_design(m);
#endif
}
