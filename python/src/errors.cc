// mvdc::ConfigError -> mvdc.ConfigError (a ValueError defined in python/mvdc/errors.py), carrying
// every diagnostic with its file, 1-based line and column; a bad replay log (sim::LogError) -> ValueError.
#include <exception>

#include "framework/diagnostics.h"
#include "python/src/bindings.h"
#include "tools/replay_log.h"

namespace py = pybind11;

namespace mvdc::python {

void bind_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mvdc::ConfigError& e) {
      py::object cls = py::module_::import("mvdc.errors").attr("ConfigError");
      py::list diagnostics;
      for (const Diagnostic& d : e.diagnostics()) {
        py::object file = d.mark.file ? py::object(py::str(*d.mark.file)) : py::object(py::none());
        diagnostics.append(py::make_tuple(file, d.mark.line, d.mark.column, d.path, d.message, d.to_string()));
      }
      py::object error = cls(py::str(e.what()), diagnostics);
      PyErr_SetObject(cls.ptr(), error.ptr());
    } catch (const sim::LogError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());  // a bad replay log: "LOG:LINE: error: ..."
    }
  });
}

}  // namespace mvdc::python
