// mvdc.identify_tool and mvdc.check_signs: `mvdc identify-tool` and `mvdc check-signs` on a log
// (tools/identify_tool.h, tools/check_signs.h), their results as dicts.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "python/src/bindings.h"
#include "python/src/graph_handle.h"
#include "tools/check_signs.h"
#include "tools/identify_tool.h"

namespace py = pybind11;

namespace mvdc::python {

namespace {

const char* verdict_name(sim::AxisSignCheck::Verdict v) {
  switch (v) {
    case sim::AxisSignCheck::Verdict::kRight: return "right";
    case sim::AxisSignCheck::Verdict::kWrongSign: return "wrong_sign";
    case sim::AxisSignCheck::Verdict::kOtherAxis: return "frame";
    case sim::AxisSignCheck::Verdict::kNoForce: return "no_force";
    case sim::AxisSignCheck::Verdict::kUnclear: return "unclear";
    case sim::AxisSignCheck::Verdict::kNotPushed: return "not_pushed";
  }
  return "";
}

py::array_t<double> array(const double* data, py::ssize_t n) {
  py::array_t<double> out(n);
  for (py::ssize_t i = 0; i < n; ++i) out.mutable_data()[i] = data[i];
  return out;
}

py::dict identify_tool(const std::string& log, const GraphHandle* graph) {
  const sim::ToolIdentificationResult r = sim::identify_tool_from_log(log, graph ? graph->graph.get() : nullptr);
  const ToolEstimate& e = r.estimate;
  py::list poses;
  for (const auto& p : r.poses) {
    py::dict d;
    d["first_line"] = p.first_line;
    d["last_line"] = p.last_line;
    d["averaged"] = p.averaged;
    poses.append(d);
  }
  py::dict out;
  out["mass"] = e.mass;
  out["center_of_mass"] = array(e.center_of_mass.data(), 3);
  out["bias"] = array(e.bias.data(), 6);
  out["force_residual"] = e.force_residual;
  out["moment_residual"] = e.moment_residual;
  out["force_condition"] = e.force_condition;
  out["moment_condition"] = e.moment_condition;
  out["poses"] = poses;
  out["report"] = sim::tool_identification_report(log, r);
  return out;
}

py::dict check_signs(const std::string& log_path, const GraphHandle& graph) {
  const sim::ReplayLog log = sim::ReplayLog::read(log_path, *graph.graph);
  const sim::SignCheck c = sim::check_signs(log, graph.graph);
  py::list axes;
  for (const auto& a : c.axes) {
    py::dict d;
    d["axis"] = a.axis;
    d["verdict"] = verdict_name(a.verdict);
    d["push"] = a.push;
    d["largest_force"] = a.largest_force;
    d["correlation"] = a.correlation;
    d["follows"] =
        a.follows >= 0 ? py::object(py::str(c.axes[static_cast<std::size_t>(a.follows)].axis)) : py::object(py::none());
    d["follows_correlation"] = a.follows_correlation;
    axes.append(d);
  }
  py::dict out;
  out["right"] = c.right();
  out["rows"] = c.rows;
  out["axes"] = axes;
  out["report"] = sim::sign_check_report(log_path, c);
  return out;
}

}  // namespace

void bind_hardware_tools(py::module_& m) {
  m.def("_identify_tool", &identify_tool, py::arg("log"), py::arg("graph").none(true));
  m.def("_check_signs", &check_signs, py::arg("log"), py::arg("graph"));
}

}  // namespace mvdc::python
