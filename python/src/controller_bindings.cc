// mvdc.Controller: the real-time Controller driven from Python with numpy arrays. The robot state
// and sensor signals live in the binding, sized once; a step copies the arrays in and returns a new
// torque array (the only object it creates).
#include <limits>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "framework/controller.h"
#include "python/src/bindings.h"
#include "python/src/graph_handle.h"
#include "python/src/numpy_convert.h"

namespace py = pybind11;

namespace mvdc::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The optional tool orientation of reset() and step() (an arm that reports it; a graph that holds
// the orientation or has sensor: needs it).
struct Orientation {
  std::optional<Array> orientation;       // (4,) w, x, y, z
  std::optional<Array> angular_velocity;  // (3,) rad/s, world frame
  std::optional<Array> J_angular;         // (3, joints)
};

std::string shape_text(const Array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += fmt::format("{}{}", i ? ", " : "", a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

template <typename Vector>
void copy_vector(const char* call, const char* name, const Array& a, Vector& v, const char* what) {
  if (a.ndim() != 1 || a.shape(0) != v.size()) {
    throw py::value_error(
        fmt::format("{}: {} has shape {}, expected ({},) ({})", call, name, shape_text(a), v.size(), what));
  }
  const double* p = a.data();
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = p[i];
}

class PyController {
 public:
  PyController(const GraphHandle& graph, int joints)
      : graph_(graph.graph), controller_(graph.graph, joints), sensors_(graph.graph->axes()) {
    robot_.resize(graph_->axes(), joints);
  }

  void reset(const Array& q, const Array& dq, const Array& x, const Array& dx, const Array& J,
             const Orientation& orientation) {
    load_robot("Controller.reset", q, dq, x, dx, J, orientation);
    controller_.reset(robot_);
  }

  Array step(const Array& q, const Array& dq, const Array& x, const Array& dx, const Array& J,
             const std::optional<Array>& force, std::optional<double> dt, const std::optional<Array>& proximity,
             std::uint64_t force_sample, const std::optional<Array>& wrench, const Orientation& orientation) {
    constexpr const char* call = "Controller.step";
    if (!force && !wrench)
      throw py::value_error(fmt::format("{}: needs force (or wrench, for a graph with sensor:)", call));
    load_robot(call, q, dq, x, dx, J, orientation);
    if (force) {
      copy_vector(call, "force", *force, sensors_.force, "one per task axis, N");
    } else {
      sensors_.force.setZero();  // a graph with sensor: reads the wrench
    }
    if (wrench) {
      copy_vector(call, "wrench", *wrench, sensors_.wrench, "fx, fy, fz in N, tx, ty, tz in N*m, sensor frame");
    } else {
      sensors_.wrench.setZero();
    }
    sensors_.proximity.fill(std::numeric_limits<double>::infinity());
    if (proximity) {
      const Array& p = *proximity;
      if (p.ndim() != 1 || p.shape(0) > kMaxProximityChannels) {
        throw py::value_error(fmt::format("{}: proximity has shape {}, expected (n,) with n <= {}", call, shape_text(p),
                                          kMaxProximityChannels));
      }
      for (py::ssize_t i = 0; i < p.shape(0); ++i) sensors_.proximity[static_cast<std::size_t>(i)] = p.data()[i];
    }
    sensors_.force_sample = force_sample;
    const ControlOutput& out = controller_.step(robot_, sensors_, dt ? *dt : graph_->control_period());
    Array torque(out.torque.size());
    double* t = torque.mutable_data();
    for (Eigen::Index j = 0; j < out.torque.size(); ++j) t[j] = out.torque[j];
    return torque;
  }

  void tare() { controller_.tare(); }
  const Controller& controller() const { return controller_; }
  const GraphHandle graph() const { return GraphHandle{graph_}; }
  int joints() const { return static_cast<int>(robot_.q.size()); }

  int node_index(const py::object& node) const {
    if (py::isinstance<py::int_>(node)) {
      const int i = node.cast<int>();
      if (i < 0 || i >= static_cast<int>(graph_->nodes().size())) {
        throw py::index_error(fmt::format("node index {} is outside 0..{}", i, graph_->nodes().size() - 1));
      }
      return i;
    }
    const std::string name = node.cast<std::string>();
    const int i = graph_->find(name);
    if (i < 0) throw py::key_error(fmt::format("no node '{}' in the graph", name));
    return i;
  }

 private:
  void load_robot(const char* call, const Array& q, const Array& dq, const Array& x, const Array& dx, const Array& J,
                  const Orientation& orientation) {
    load_orientation(call, orientation);
    copy_vector(call, "q", q, robot_.q, "one per joint, rad");
    copy_vector(call, "dq", dq, robot_.dq, "one per joint, rad/s");
    copy_vector(call, "x", x, robot_.x, "one per task axis, m");
    copy_vector(call, "dx", dx, robot_.dx, "one per task axis, m/s");
    if (J.ndim() != 2 || J.shape(0) != robot_.J.rows() || J.shape(1) != robot_.J.cols()) {
      throw py::value_error(fmt::format("{}: J has shape {}, expected ({}, {}) (task axes x joints)", call,
                                        shape_text(J), robot_.J.rows(), robot_.J.cols()));
    }
    const double* p = J.data();
    for (Eigen::Index i = 0; i < robot_.J.rows(); ++i)
      for (Eigen::Index j = 0; j < robot_.J.cols(); ++j) robot_.J(i, j) = p[i * robot_.J.cols() + j];
  }

  // the tool orientation of an arm that reports it: all three arrays or none (checked before
  // anything is copied, so that a wrong shape changes nothing)
  void load_orientation(const char* call, const Orientation& o) {
    const int given = (o.orientation ? 1 : 0) + (o.angular_velocity ? 1 : 0) + (o.J_angular ? 1 : 0);
    if (given == 0) {
      robot_.has_orientation = false;
      return;
    }
    if (given != 3) {
      throw py::value_error(
          fmt::format("{}: orientation, angular_velocity and J_angular come together (the tool frame's "
                      "quaternion w, x, y, z, its angular velocity and the angular Jacobian)",
                      call));
    }
    const Array& J = *o.J_angular;
    if (J.ndim() != 2 || J.shape(0) != 3 || J.shape(1) != robot_.J_angular.cols()) {
      throw py::value_error(fmt::format("{}: J_angular has shape {}, expected (3, {}) (x, y, z rows x joints)", call,
                                        shape_text(J), robot_.J_angular.cols()));
    }
    Eigen::Vector4d wxyz;
    copy_vector(call, "orientation", *o.orientation, wxyz, "a unit quaternion w, x, y, z, tool frame in world");
    copy_vector(call, "angular_velocity", *o.angular_velocity, robot_.angular_velocity, "rad/s, world frame");
    robot_.orientation = Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
    const double* p = J.data();
    for (Eigen::Index i = 0; i < 3; ++i)
      for (Eigen::Index j = 0; j < J.shape(1); ++j) robot_.J_angular(i, j) = p[i * J.shape(1) + j];
    robot_.has_orientation = true;
  }

 public:
  // Controller::set_input by name (a Python loop is not real-time: the name is resolved every call).
  bool set_input(const std::string& name, const Array& values, double ramp_time) {
    const InputId id = controller_.input_id(name);  // std::invalid_argument -> ValueError
    if (values.ndim() != 1) {
      throw py::value_error(
          fmt::format("Controller.set_input: values has shape {}, expected a 1-d array", shape_text(values)));
    }
    return controller_.set_input(id, std::span<const double>(values.data(), static_cast<std::size_t>(values.shape(0))),
                                 ramp_time);
  }

 private:
  std::shared_ptr<const Graph> graph_;
  Controller controller_;
  RobotState robot_;
  SensorSignals sensors_;
};

py::dict bit_names(bool faults) {
  py::dict d;
  if (faults) {
    d["bad_period"] = static_cast<unsigned>(kFaultBadPeriod);
    d["bad_robot_state"] = static_cast<unsigned>(kFaultBadRobotState);
    d["bad_force_signal"] = static_cast<unsigned>(kFaultBadForceSignal);
    d["non_finite_state"] = static_cast<unsigned>(kFaultNonFiniteState);
    d["non_finite_command"] = static_cast<unsigned>(kFaultNonFiniteCommand);
    d["stale_force"] = static_cast<unsigned>(kFaultStaleForce);
    d["bad_proximity"] = static_cast<unsigned>(kFaultBadProximity);
    d["plugin_error"] = static_cast<unsigned>(kFaultPluginError);
    d["phase_timeout"] = static_cast<unsigned>(kFaultPhaseTimeout);
    d["command_not_delivered"] = static_cast<unsigned>(kFaultCommandNotDelivered);
    d["wrong_force_sign"] = static_cast<unsigned>(kFaultWrongForceSign);
    d["contact_force_cap"] = static_cast<unsigned>(kFaultContactForceCap);
    d["singular_pose"] = static_cast<unsigned>(kFaultSingularPose);
  } else {
    d["torque"] = static_cast<unsigned>(kLimitTorque);
    d["torque_rate"] = static_cast<unsigned>(kLimitTorqueRate);
    d["virtual_speed"] = static_cast<unsigned>(kLimitVirtualSpeed);
    d["virtual_offset"] = static_cast<unsigned>(kLimitVirtualOffset);
    d["joint_position"] = static_cast<unsigned>(kLimitJointPosition);
    d["joint_speed"] = static_cast<unsigned>(kLimitJointSpeed);
    d["input_rejected"] = static_cast<unsigned>(kLimitInputRejected);
  }
  return d;
}

// Construction, reset, step and tare.
void def_reset_and_step(py::class_<PyController>& cls) {
  cls.def(py::init<const GraphHandle&, int>(), py::arg("graph"), py::arg("joints"),
          "Allocates the state of `graph` for a robot with `joints` joints (1..12).")
      .def(
          "reset",
          [](PyController& c, const Array& q, const Array& dq, const Array& x, const Array& dx, const Array& J,
             const std::optional<Array>& orientation, const std::optional<Array>& angular_velocity,
             const std::optional<Array>& J_angular) {
            c.reset(q, dq, x, dx, J, Orientation{orientation, angular_velocity, J_angular});
          },
          py::arg("q"), py::arg("dq"), py::arg("x"), py::arg("dx"), py::arg("J"), py::kw_only(),
          py::arg("orientation") = py::none(), py::arg("angular_velocity") = py::none(),
          py::arg("J_angular") = py::none(),
          R"doc(Starts a task: every virtual object at the tool position x at rest, every virtual force's state cleared.

orientation (4,) w, x, y, z (the tool frame in the world), angular_velocity (3,) rad/s and
J_angular (3, joints), all three or none: an arm that reports its tool orientation, needed by a
graph that holds it or has sensor:.)doc")
      .def(
          "step",
          [](PyController& c, const Array& q, const Array& dq, const Array& x, const Array& dx, const Array& J,
             const std::optional<Array>& force, std::optional<double> dt, const std::optional<Array>& proximity,
             std::uint64_t force_sample, const std::optional<Array>& wrench, const std::optional<Array>& orientation,
             const std::optional<Array>& angular_velocity, const std::optional<Array>& J_angular) {
            return c.step(q, dq, x, dx, J, force, dt, proximity, force_sample, wrench,
                          Orientation{orientation, angular_velocity, J_angular});
          },
          py::arg("q"), py::arg("dq"), py::arg("x"), py::arg("dx"), py::arg("J"), py::arg("force") = py::none(),
          py::arg("dt") = py::none(), py::arg("proximity") = py::none(), py::arg("force_sample") = 0, py::kw_only(),
          py::arg("wrench") = py::none(), py::arg("orientation") = py::none(), py::arg("angular_velocity") = py::none(),
          py::arg("J_angular") = py::none(),
          R"doc(One control step; returns the joint torque (joints,), N*m, to add on top of gravity compensation.

dt: s, a positive multiple of graph.control_period (default: one period); proximity: distances in m
per proximity channel (inf = nothing in range); force_sample: a counter that increments with every
new force sample (0 = not counted; used by safety.max_force_age). For a graph with sensor: the
raw wrist reading goes in wrench (6,) (fx, fy, fz N, tx, ty, tz N*m, sensor frame) with the
orientation, angular_velocity and J_angular of reset(); force may then be left out.)doc")
      .def("tare", &PyController::tare,
           "Starts a new tare of a graph with sensor: (Controller::tare in C++): the next sensor.tare.samples steps "
           "average the compensated reading into the bias while the virtual objects hold. In the air, at rest.");
}

// What the last step read and commanded besides the torque: taring, force, bias, position command.
void def_sensing(py::class_<PyController>& cls) {
  cls.def_property_readonly(
         "taring", [](const PyController& c) { return c.controller().taring(); }, "Whether a tare is running.")
      .def_property_readonly(
          "force", [](const PyController& c) { return vector_to_numpy(c.controller().force()); },
          "The force the last step read, N, world frame, graph axes: the conditioned wrist reading with sensor: (0 "
          "while taring), the given force without.")
      .def_property_readonly(
          "bias", [](const PyController& c) { return vector_to_numpy(c.controller().bias()); },
          "The wrist sensor's bias in use, sensor frame, (6,) N and N*m (zero without sensor:).")
      .def_property_readonly(
          "joint_position",
          [](const PyController& c) -> py::object {
            const ControlOutput& out = c.controller().state().output;
            return out.position_command() ? py::object(vector_to_numpy(out.joint_position)) : py::none();
          },
          "The joint position command of the last step, rad, for a graph whose command node commands joint "
          "positions (joint_position_command); None for a torque graph.")
      .def_property_readonly(
          "joint_velocity",
          [](const PyController& c) -> py::object {
            const ControlOutput& out = c.controller().state().output;
            return out.position_command() ? py::object(vector_to_numpy(out.joint_velocity)) : py::none();
          },
          "The joint velocity command of the last step, rad/s, with joint_position; None for a torque graph.");
}

// The run-time inputs.
void def_set_input(py::class_<PyController>& cls) {
  cls.def("set_input", &PyController::set_input, py::arg("name"), py::arg("values"), py::arg("ramp_time") = 0.0,
          R"doc(Hands a new value to the run-time input `name` (graph.inputs), as Controller::set_input in C++:
applied from the next step's first period, at once or linearly over round(ramp_time / period)
periods (docs/realtime-api.md). Returns False and changes nothing for a value of the wrong size,
a non-finite value, one beyond the input's bound (a negative stiffness, a mass <= 0), a negative
ramp_time, or a ramp on an input applied at once only (the next step's limits then has bit 64,
kLimitInputRejected); raises ValueError for a name the graph does not have.)doc");
}

// The graph, the joints and the last step's command and bits.
void def_last_step(py::class_<PyController>& cls) {
  cls.def_property_readonly("graph", &PyController::graph)
      .def_property_readonly("joints", &PyController::joints)
      .def_property_readonly(
          "torque", [](const PyController& c) { return vector_to_numpy(c.controller().state().output.torque); },
          "Joint torque of the last step, N*m.")
      .def_property_readonly(
          "task_force", [](const PyController& c) { return vector_to_numpy(c.controller().state().output.task_force); },
          "Commanded force at the tool of the last step, N, world frame, graph axes.")
      .def_property_readonly(
          "faults", [](const PyController& c) { return c.controller().state().output.faults; },
          "Fault bits of the last step (mvdc.FAULTS); 0 = none.")
      .def_property_readonly(
          "limits", [](const PyController& c) { return c.controller().state().output.limits; },
          "Safety-limit bits that acted in the last step (mvdc.LIMITS).")
      .def_property_readonly(
          "steps", [](const PyController& c) { return c.controller().state().steps; },
          "Control periods advanced since reset.");
}

// The phases, the manipulability, the observables and a node's motion.
void def_phases_and_motion(py::class_<PyController>& cls) {
  cls.def_property_readonly(
         "phase",
         [](const PyController& c) -> py::object {
           const int index = c.controller().phase();
           if (index < 0) return py::none();
           return py::str(c.controller().graph().phases().phases[static_cast<std::size_t>(index)].name);
         },
         "Name of the current phase of the graph's phases: (None without phases).")
      .def_property_readonly(
          "manipulability", [](const PyController& c) { return c.controller().manipulability(); },
          "sqrt(det(J J^T)) of the last step's task Jacobian, m^n for n translational axes (safety.min_manipulability).")
      .def_property_readonly(
          "phase_index", [](const PyController& c) { return c.controller().phase(); },
          "Index of the current phase in the graph's phases: (-1 without phases).")
      .def_property_readonly(
          "phase_transitions", [](const PyController& c) { return c.controller().phase_transitions(); },
          "Phases entered since reset (the first, entered by reset, not counted).")
      .def_property_readonly(
          "observables",
          [](const PyController& c) {
            py::dict d;
            const auto& names = c.controller().graph().observable_names();
            const auto& values = c.controller().state().observables;
            for (std::size_t k = 0; k < names.size(); ++k) d[py::str(names[k])] = values[k];
            return d;
          },
          "Every virtual force's observable after the last step, by graph.observable_names.")
      .def(
          "motion",
          [](const PyController& c, const py::object& node) {
            const NodeMotion& motion = c.controller().motion(c.node_index(node));
            py::dict d;
            d["x"] = vector_to_numpy(motion.x);
            d["dx"] = vector_to_numpy(motion.dx);
            d["ddx"] = vector_to_numpy(motion.ddx);
            if (motion.has_orientation) {  // a trajectory that turns the tool, and the nodes that follow it
              const Eigen::Quaterniond& q = motion.orientation;
              d["orientation"] = vector_to_numpy(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
              d["angular_velocity"] = vector_to_numpy(motion.angular_velocity);
              d["angular_acceleration"] = vector_to_numpy(motion.angular_acceleration);
            }
            return d;
          },
          py::arg("node"),
          "Motion of a node (name or index in graph order) after the last step: dict of x (m), dx (m/s), ddx (m/s^2) "
          "on the node's axes (task frame); and, when the node carries a tool orientation (a trajectory whose "
          "waypoints give orientations, and the nodes that follow it), orientation (w, x, y, z: tool frame in "
          "world), angular_velocity (rad/s) and angular_acceleration (rad/s^2), world frame.")
      .def("__repr__", [](const PyController& c) {
        return fmt::format("<mvdc.Controller '{}': {} joints, {} steps>", c.controller().graph().source(), c.joints(),
                           c.controller().state().steps);
      });
}

}  // namespace

void bind_controller(py::module_& m) {
  m.attr("FAULTS") = bit_names(true);
  m.attr("LIMITS") = bit_names(false);

  py::class_<PyController> cls(m, "Controller", R"doc(
Controller(graph, joints): one running instance of a graph for a robot with `joints` joints.

The same real-time Controller the simulator and a 1 kHz torque loop use: all state is allocated
here, step() allocates nothing in C++ and returns the joint torque as a new numpy array.

Arrays (float64, or anything numpy converts): q, dq (joints,) in rad and rad/s; x, dx (axes,) the
tool position (m) and velocity (m/s) on the graph's task axes, world frame; J (axes, joints) the
task Jacobian (dx = J dq); force (axes,) the force the environment exerts ON the tool, N (pressing
down on a floor reads f_z > 0).

    ctl = mvdc.Controller(mvdc.load_graph("graphs/mvdfc.yaml"), joints=2)
    ctl.reset(q, dq, x, dx, J)
    tau = ctl.step(q, dq, x, dx, J, force)      # every control period
    ctl.faults, ctl.task_force, ctl.motion("admittance")["x"]

A wrong array shape raises ValueError and changes nothing. Non-finite values do not raise: the
step reports them in `faults` (mvdc.FAULTS names the bits) and commands zero torque or holds the
virtual objects, as in C++ (docs/reliability.md).)doc");
  def_reset_and_step(cls);
  def_sensing(cls);
  def_set_input(cls);
  def_last_step(cls);
  def_phases_and_motion(cls);
}

}  // namespace mvdc::python
