#include "analysis/loop_matrices.h"

#include <fmt/format.h>
#include <Eigen/LU>
#include <Eigen/QR>

namespace mvdc::analysis {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Layout {
  int size = 0;
  int x = 0, v = 0, sensor = -1;        // the robot's coordinates: the tool on the task axes, or the joints
  int robot = 0;                        // robot coordinates per block (task axes, or joints)
  int conditioned = -1;                 // the `sensor:` section's low-pass, after the sensor's
  int command = -1;                     // a joint position command's c = J δq_c (servo_model.h)
  int pade = -1;                        // continuous: the servo's dead time as a Padé (p1, then p2)
  std::vector<int> delayed;             // sampled: the servo's dead time, the commands (c, G v) of
                                        // 1..d periods before
  std::vector<int> e, de;               // per node
  std::vector<std::vector<int>> force;  // per node, per force: its first state
};

Layout make_layout(const LoopModel& m, bool discrete, std::vector<int>* axis_of, std::vector<std::string>* names,
                   const std::vector<std::string>& axes, const Graph& graph) {
  Layout l;
  auto add = [&](int count, const std::string& what) {
    const int at = l.size;
    for (int a = 0; a < count; ++a) {
      if (axis_of) axis_of->push_back(a);
      if (names) names->push_back(fmt::format("{}.{}", what, axes[static_cast<std::size_t>(a)]));
    }
    l.size += count;
    return at;
  };
  if (m.arm) {  // the joints: on no one task axis
    l.robot = m.arm->joints();
    for (const char* what : {"q", "dq"}) {
      for (const std::string& joint : m.arm->joint_names) {
        if (axis_of) axis_of->push_back(-1);
        if (names) names->push_back(fmt::format("{}.{}", what, joint));
      }
    }
    l.x = 0;
    l.v = l.robot;
    l.size = 2 * l.robot;
  } else {
    l.robot = m.n;
    l.x = add(m.n, "tool.position");
    l.v = add(m.n, "tool.velocity");
  }
  if (discrete || m.sensor_tau > 0.0) l.sensor = add(m.n, "sensor.output");
  if (m.conditioning_tau > 0.0) l.conditioned = add(m.n, "sensor.conditioned");
  if (m.servo) {
    l.command = add(m.n, m.servo->node + ".x_c");
    if (!discrete && m.servo->delay_samples > 0) {
      l.pade = add(m.n, "servo.pade1");
      add(m.n, "servo.pade2");
    }
    if (discrete) {
      for (int k = 0; k < m.servo->delay_samples; ++k) {
        l.delayed.push_back(add(m.n, fmt::format("servo.delayed{}.x_c", k + 1)));
        add(m.n, fmt::format("servo.delayed{}.rate", k + 1));
      }
    }
  }
  for (const LinearNode& node : m.nodes) {
    const GraphNode& g = graph.nodes()[static_cast<std::size_t>(node.graph_index)];
    l.e.push_back(add(m.n, g.name + ".e"));
    l.de.push_back(add(m.n, g.name + ".de"));
    std::vector<int> at;
    for (const ForceSlot& f : node.forces) {
      at.push_back(l.size);
      for (int k = 0; k < f.model.states(); ++k) {
        const int axis = f.model.state_axis[static_cast<std::size_t>(k)];
        if (axis_of) axis_of->push_back(axis);
        if (names) {
          names->push_back(fmt::format("{}.{}.{}{}", g.name, f.force->label,
                                       f.model.state_names[static_cast<std::size_t>(k)],
                                       axis >= 0 ? "." + axes[static_cast<std::size_t>(axis)] : std::to_string(k)));
        }
      }
      l.size += f.model.states();
    }
    l.force.push_back(at);
  }
  return l;
}

// Each node's relative and absolute motion (deviations; the target is fixed).
void chain_motion(const LoopModel& m, const Layout& l, const VectorXd& X, std::vector<AxisVector>& pos,
                  std::vector<AxisVector>& vel) {
  const int n = m.n;
  pos.resize(m.nodes.size());
  vel.resize(m.nodes.size());
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const int ref = m.nodes[k].ref;
    const AxisVector e = X.segment(l.e[k], n), de = X.segment(l.de[k], n);
    pos[k] = (ref < 0 ? AxisVector(AxisVector::Zero(n)) : pos[static_cast<std::size_t>(ref)]) + e;
    vel[k] = (ref < 0 ? AxisVector(AxisVector::Zero(n)) : vel[static_cast<std::size_t>(ref)]) + de;
  }
}

// dX/dt for state X and loop input u (deviations); y: the contact-force deviation.
VectorXd derivative(const LoopModel& m, const Layout& l, const VectorXd& X, const AxisVector& u, AxisVector* y) {
  const int n = m.n;
  VectorXd dX = VectorXd::Zero(l.size);
  const VectorXd q = X.segment(l.x, l.robot), dq = X.segment(l.v, l.robot);  // tool or joints
  const AxisVector x = m.arm ? AxisVector(m.arm->J * q) : AxisVector(q);
  const AxisVector v = m.arm ? AxisVector(m.arm->J * dq) : AxisVector(dq);
  AxisVector s = u;
  if (l.sensor >= 0) {
    s = X.segment(l.sensor, n);
    dX.segment(l.sensor, n) = (u - s) / m.sensor_tau;
  }
  if (l.conditioned >= 0) {
    const AxisVector c = X.segment(l.conditioned, n);
    dX.segment(l.conditioned, n) = (s - c) / m.conditioning_tau;
    s = c;
  }
  if (m.sensor_gain.size()) s = m.sensor_gain * s;  // the conditioning's sign and deadband slope
  std::vector<AxisVector> pos, vel;
  chain_motion(m, l, X, pos, vel);
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const LinearNode& node = m.nodes[k];
    VectorXd F = VectorXd::Zero(n);
    for (std::size_t j = 0; j < node.forces.size(); ++j) {
      const ForceLinearModel& fm = node.forces[j].model;
      F += fm.Ds * s + fm.Dv * vel[k];
      if (fm.states()) {
        const int at = l.force[k][j];
        const VectorXd z = X.segment(at, fm.states());
        dX.segment(at, fm.states()) = fm.A * z + fm.Bs * s + fm.Bv * vel[k];
        F += fm.C * z;
      }
    }
    const AxisVector e = X.segment(l.e[k], n), de = X.segment(l.de[k], n);
    dX.segment(l.e[k], n) = de;
    dX.segment(l.de[k], n) = node.M.inverse() * (AxisVector(F) - node.D * de - node.K * e);
  }
  const AxisVector rp = m.leaf >= 0 ? pos[static_cast<std::size_t>(m.leaf)] : AxisVector(AxisVector::Zero(n));
  const AxisVector rv = m.leaf >= 0 ? vel[static_cast<std::size_t>(m.leaf)] : AxisVector(AxisVector::Zero(n));
  const AxisVector Fenv = -m.Kenv * x - m.Denv * v;
  dX.segment(l.x, l.robot) = dq;
  if (m.servo) {
    // the command's c' and the servo after its dead time (a Padé approximant here)
    const ServoCommand& servo = *m.servo;
    const AxisVector c = X.segment(l.command, n);
    const AxisVector rate = servo.command_rate(*m.arm, c, rp, rv);
    dX.segment(l.command, n) = rate;
    AxisVector c_due = c, rate_due = rate;
    if (l.pade >= 0) {
      const PadeDelay pade(servo.dead_time);
      const AxisVector p1 = X.segment(l.pade, n), p2 = X.segment(l.pade + n, n);
      const AxisVector dp2 = (c - p1 - pade.a * p2) / pade.b;
      dX.segment(l.pade, n) = p2;
      dX.segment(l.pade + n, n) = dp2;
      c_due = c - 2.0 * pade.a * p2;
      rate_due = rate - 2.0 * pade.a * dp2;
    }
    dX.segment(l.v, l.robot) =
        m.arm->acceleration(dq, servo.torque(*m.arm, c_due, rate_due, q, dq) + m.arm->J.transpose() * VectorXd(Fenv));
  } else if (m.arm) {
    const AxisVector Fcmd = -m.Ddi * (v - rv) - m.Kdi * (x - rp);
    dX.segment(l.v, l.robot) =
        m.arm->acceleration(dq, m.arm->command_torque(q, dq, Fcmd) + m.arm->J.transpose() * VectorXd(Fenv));
  } else {
    const AxisVector Fcmd = -m.Ddi * (v - rv) - m.Kdi * (x - rp);
    dX.segment(l.v, n) = m.Linv * (Fcmd + Fenv - m.Drobot * v);
  }
  if (y) *y = Fenv;
  // a wrist sensor reads the tool's inertial force too: -m_tool a (translation, task axes)
  if (y && m.sensor_tool_mass > 0.0) {
    const VectorXd accel = dX.segment(l.v, l.robot);
    *y -= m.sensor_tool_mass * (m.arm ? AxisVector(m.arm->J * accel) : AxisVector(accel));
  }
  return dX;
}

// The reference the command follows at the end of a period: the leaf node's position and velocity.
struct Reference {
  AxisVector position, velocity;
};

// The virtual nodes over one period: each node's forces from the sensor reading `s` and the
// motion at the period's start, their states and the node's integrator into N.
Reference step_nodes(const LoopModel& m, const Layout& l, const VectorXd& X, const AxisVector& s, VectorXd& N) {
  const int n = m.n;
  std::vector<AxisVector> pos0, vel0;  // at the start of the period: what the forces read
  chain_motion(m, l, X, pos0, vel0);
  std::vector<AxisVector> pos(m.nodes.size()), vel(m.nodes.size());
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const LinearNode& node = m.nodes[k];
    VectorXd F = VectorXd::Zero(n);
    for (std::size_t j = 0; j < node.forces.size(); ++j) {
      const ForceLinearModel& fm = node.forces[j].model;
      F += fm.Ds * s + fm.Dv * vel0[k];
      if (fm.states()) {
        const int at = l.force[k][j];
        const VectorXd z = fm.Ad * X.segment(at, fm.states()) + fm.Bsd * s + fm.Bvd * vel0[k];
        N.segment(at, fm.states()) = z;
        F += fm.C * z;
      }
    }
    AxisVector e = X.segment(l.e[k], n), de = X.segment(l.de[k], n);
    MsdIntegrator(node.integrator, node.M, node.D, node.K, m.dt).step(e, de, AxisVector(F));
    N.segment(l.e[k], n) = e;
    N.segment(l.de[k], n) = de;
    const bool root = node.ref < 0;
    pos[k] = (root ? AxisVector(AxisVector::Zero(n)) : pos[static_cast<std::size_t>(node.ref)]) + e;
    vel[k] = (root ? AxisVector(AxisVector::Zero(n)) : vel[static_cast<std::size_t>(node.ref)]) + de;
  }
  const AxisVector rp = m.leaf >= 0 ? pos[static_cast<std::size_t>(m.leaf)] : AxisVector(AxisVector::Zero(n));
  const AxisVector rv = m.leaf >= 0 ? vel[static_cast<std::size_t>(m.leaf)] : AxisVector(AxisVector::Zero(n));
  return {rp, rv};
}

// The servo's joint torque of the period: the command c += dt G v; the servo acts on the command
// of d periods before (this one with d = 0) at the joints' state of the period's start.
VectorXd servo_torque(const LoopModel& m, const Layout& l, const VectorXd& X, const Reference& r, const VectorXd& q,
                      const VectorXd& dq, VectorXd& N) {
  const int n = m.n;
  const ArmModel& arm = *m.arm;
  const ServoCommand& servo = *m.servo;
  const AxisVector c = X.segment(l.command, n);
  const AxisVector rate = servo.command_rate(arm, c, r.position, r.velocity);
  const AxisVector c_new = c + m.dt * rate;
  N.segment(l.command, n) = c_new;
  const int d = static_cast<int>(l.delayed.size());
  AxisVector c_due = c_new, rate_due = rate;
  if (d > 0) {
    c_due = X.segment(l.delayed[static_cast<std::size_t>(d - 1)], n);
    rate_due = X.segment(l.delayed[static_cast<std::size_t>(d - 1)] + n, n);
    for (int k = d - 1; k > 0; --k)
      N.segment(l.delayed[static_cast<std::size_t>(k)], 2 * n) =
          X.segment(l.delayed[static_cast<std::size_t>(k - 1)], 2 * n);
    N.segment(l.delayed[0], n) = c_new;
    N.segment(l.delayed[0] + n, n) = rate;
  }
  return servo.torque(arm, c_due, rate_due, q, dq);
}

// The arm over one period: the controller's torque held over the period (ZOH), the friction and
// the contact of each physics step from its start, semi-implicit Euler as Bullet's multibody step.
// The tool's velocity at the period's start and end (task axes) into v_start, v.
void step_arm(const LoopModel& m, const Layout& l, const VectorXd& X, const Reference& r, VectorXd& N, AxisVector* y,
              AxisVector& v_start, AxisVector& v) {
  const double h = m.dt / m.substeps;
  const ArmModel& arm = *m.arm;
  VectorXd q = X.segment(l.x, l.robot), dq = X.segment(l.v, l.robot);
  v_start = arm.J * dq;
  VectorXd tau;
  if (m.servo) {
    tau = servo_torque(m, l, X, r, q, dq, N);
  } else {
    const AxisVector Fcmd = -m.Ddi * (v_start - r.velocity) - m.Kdi * (arm.J * q - r.position);
    tau = arm.command_torque(q, dq, Fcmd);
  }
  for (int i = 0; i < m.substeps; ++i) {
    const AxisVector Fenv = -m.Kenv * (arm.J * q) - m.Denv * (arm.J * dq);
    if (y && !m.sample_at_instant && i == m.substeps - 1) *y = Fenv;
    dq += h * arm.acceleration(dq, tau + arm.J.transpose() * VectorXd(Fenv));
    q += h * dq;
  }
  if (y && m.sample_at_instant) *y = -m.Kenv * (arm.J * q) - m.Denv * (arm.J * dq);
  N.segment(l.x, l.robot) = q;
  N.segment(l.v, l.robot) = dq;
  v = arm.J * dq;
}

// The task-space point mass over one period, as step_arm.
void step_point_mass(const LoopModel& m, const Layout& l, const VectorXd& X, const Reference& r, VectorXd& N,
                     AxisVector* y, AxisVector& v_start, AxisVector& v) {
  const int n = m.n;
  const double h = m.dt / m.substeps;
  AxisVector x = X.segment(l.x, n);
  v_start = X.segment(l.v, n);
  v = v_start;
  const AxisVector Fcmd = -m.Ddi * (v - r.velocity) - m.Kdi * (x - r.position);  // held over the period (ZOH)
  for (int i = 0; i < m.substeps; ++i) {
    // the contact force of a physics step comes from the penetration at its start
    const AxisVector Fenv = -m.Kenv * x - m.Denv * v;
    if (y && !m.sample_at_instant && i == m.substeps - 1) *y = Fenv;
    v += h * (m.Linv * (Fcmd + Fenv - m.Drobot * v));  // semi-implicit Euler, as Bullet's multibody step
    x += h * v;
  }
  // control_instant: the sensor samples the contact force at the end of the period
  if (y && m.sample_at_instant) *y = -m.Kenv * x - m.Denv * v;
  N.segment(l.x, n) = x;
  N.segment(l.v, n) = v;
}

// One control period of the sampled loop, as the controller and the simulation run it.
VectorXd step(const LoopModel& m, const Layout& l, const VectorXd& X, const AxisVector& w, AxisVector* y) {
  const int n = m.n;
  VectorXd N = X;
  // what the forces read this period: the sensor's output (after the conditioning's low-pass), its gain
  AxisVector s = X.segment(l.conditioned >= 0 ? l.conditioned : l.sensor, n);
  if (m.sensor_gain.size()) s = m.sensor_gain * s;
  const Reference r = step_nodes(m, l, X, s, N);
  AxisVector v_start, v;  // the tool's velocity at the start and the end of the period, task axes
  if (m.arm) step_arm(m, l, X, r, N, y, v_start, v);
  else step_point_mass(m, l, X, r, N, y, v_start, v);
  // a wrist sensor reads the tool's inertial force too: -m_tool a, a the mean acceleration of the period
  if (y && m.sensor_tool_mass > 0.0) *y -= m.sensor_tool_mass * (v - v_start) / m.dt;
  // the sensor: after the physics, y[k - n] through the low-pass
  const AxisVector reading = X.segment(l.sensor, n);
  N.segment(l.sensor, n) = reading + m.sensor_alpha * (w - reading);
  // the conditioning's low-pass takes the next reading at the start of the next period, before the forces
  if (l.conditioned >= 0) {
    const AxisVector c = X.segment(l.conditioned, n);
    N.segment(l.conditioned, n) = c + m.conditioning_alpha * (N.segment(l.sensor, n) - c);
  }
  return N;
}

}  // namespace

LinearLoop loop_matrices(const LoopModel& m, const Graph& graph, const std::vector<std::string>& axes) {
  LinearLoop loop;
  const int n = m.n;
  const AxisVector zero_u = AxisVector::Zero(n);
  AxisVector y;
  {
    const Layout l = make_layout(m, false, &loop.state_axis, &loop.state_names, axes, graph);
    const int N = l.size;
    loop.A.resize(N, N);
    loop.B.resize(N, n);
    loop.C.resize(n, N);
    for (int j = 0; j < N; ++j) {
      loop.A.col(j) = derivative(m, l, VectorXd::Unit(N, j), zero_u, &y);
      loop.C.col(j) = y;
    }
    for (int j = 0; j < n; ++j)
      loop.B.col(j) = derivative(m, l, VectorXd::Zero(N), AxisVector(AxisVector::Unit(n, j)), nullptr);
    if (m.arm) {
      // the tool's coordinates dx = J dq, dx' = J dq' and their right inverse J^+ (= J^T (J J^T)^-1
      // away from a singular pose)
      const MatrixXd& J = m.arm->J;
      const MatrixXd Jplus = J.completeOrthogonalDecomposition().pseudoInverse();
      loop.task_rows = MatrixXd::Zero(2 * n, N);
      loop.task_cols = MatrixXd::Zero(N, 2 * n);
      for (int b = 0; b < 2; ++b) {
        const int at = b == 0 ? l.x : l.v;
        loop.task_rows.block(b * n, at, n, l.robot) = J;
        loop.task_cols.block(at, b * n, l.robot, n) = Jplus;
        for (int a = 0; a < n; ++a) loop.task_row_axis.push_back(a);
      }
    }
  }
  {
    const Layout l = make_layout(m, true, nullptr, nullptr, axes, graph);
    const int N = l.size;
    loop.Phi.resize(N, N);
    loop.Gamma.resize(N, n);
    loop.Cd.resize(n, N);
    for (int j = 0; j < N; ++j) {
      loop.Phi.col(j) = step(m, l, VectorXd::Unit(N, j), zero_u, &y);
      loop.Cd.col(j) = y;
    }
    for (int j = 0; j < n; ++j)
      loop.Gamma.col(j) = step(m, l, VectorXd::Zero(N), AxisVector(AxisVector::Unit(n, j)), nullptr);
  }
  return loop;
}

}  // namespace mvdc::analysis
