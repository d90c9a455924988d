#include "sim/analysis/linearize.h"

#include <cmath>
#include <functional>
#include <numbers>

#include <Eigen/LU>
#include <fmt/format.h>

#include "framework/diagnostics.h"
#include "framework/msd_integrator.h"
#include "layers/impedance.h"
#include "layers/target.h"
#include "layers/virtual_dynamics.h"
#include "sim/planar_arm.h"
#include "sim/world.h"
#include "virtual_forces/delayed_external_force.h"
#include "virtual_forces/force_error_integral.h"

namespace mvdc::analysis {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

[[noreturn]] void fail(const SourceMark& mark, const std::string& path, const std::string& message) {
  throw ConfigError({Diagnostic{mark, path, message}});
}

SourceMark file_mark(const std::string& file) { return SourceMark{std::make_shared<const std::string>(file), 0, 0}; }

std::string vec_text(const AxisVector& v, const std::vector<std::string>& names, const char* unit) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += fmt::format("{}{} = {:.6g}", i ? ", " : "", names[static_cast<std::size_t>(i)], v[i]);
  return s + ") " + unit;
}

// --- the controller's parameters, in the analysis' own terms ---------------------------------

struct DelayedForce {
  int delay_samples = 0;
  double alpha = 1.0;  // discrete low-pass step gain
  double tau = 0.0;    // continuous equivalent, s
  AxisVector gain;
};
struct IntegralForce {
  AxisVector gain, desired;
  std::vector<int> active_axes;  // axes on which it is on at the operating point
  double enable_above = 0.0, disable_below = 0.0;
  bool has_clamp = false;
  AxisVector clamp;
};
struct VNode {
  int graph_index = -1;
  int ref = -1;  // index into Model::nodes or -1 for the target
  AxisMatrix M, D, K;
  Integrator integrator = Integrator::kSemiImplicitEuler;
  std::vector<DelayedForce> delayed;
  std::vector<IntegralForce> integrals;
};
struct Model {
  int n = 0;
  double dt = 0.0;
  int substeps = 1;
  AxisVector X0;
  int target_graph_index = -1;
  std::vector<VNode> nodes;  // evaluation order
  int leaf = -1;             // impedance reference, index into nodes (-1: the target)
  AxisMatrix Kdi, Ddi;
  MatrixXd Linv;             // J M^-1 J^T
  AxisMatrix Kenv, Denv;     // contact normal stiffness / damping on the task axes
  double sensor_tau = 0.0, sensor_alpha = 1.0;
  bool sample_at_instant = false;  // sensors.force.sample: control_instant (else previous_step)
};

AxisMatrix resolve_virtual_damping(const ParamValues& p, const AxisMatrix& M, const AxisMatrix& K) {
  if (p.given("damping")) return p.matrix("damping");
  const int n = static_cast<int>(M.rows());
  AxisVector zeta = p.given("damping_ratio") ? p.vector("damping_ratio") : AxisVector::Ones(n);
  AxisMatrix d = AxisMatrix::Zero(n, n);
  for (int i = 0; i < n; ++i) d(i, i) = 2.0 * zeta[i] * std::sqrt(K(i, i) * M(i, i));
  return d;
}

SourceMark force_mark(const GraphForce& f, const GraphNode& node) {
  for (const ParamValue& v : f.params.all()) {
    if (v.given && v.mark.line > 0) return v.mark;
  }
  return node.mark;
}

// Reads the graph into a Model, refusing what cannot be linearized.
Model read_graph(const Graph& graph, double dt) {
  Model m;
  m.n = graph.axes();
  m.dt = dt;
  std::vector<int> model_index(graph.nodes().size(), -2);
  int command_nodes = 0;
  for (std::size_t i = 0; i < graph.nodes().size(); ++i) {
    const GraphNode& g = graph.nodes()[i];
    const std::string path = "nodes." + g.name;
    if (g.axes() != m.n) {
      fail(g.mark, path + ".axes",
           fmt::format("node '{}' acts on a subset of the graph's axes; the stability analysis linearizes nodes on all axes only", g.name));
    }
    const bool target = g.type == "target" && dynamic_cast<const Target*>(g.impl.get());
    const bool vd = g.type == "virtual_dynamics" && dynamic_cast<const VirtualDynamics*>(g.impl.get());
    const bool imp = g.type == "impedance" && dynamic_cast<const Impedance*>(g.impl.get());
    if (!target && !vd && !imp) {
      fail(g.mark, path + ".type",
           fmt::format("node '{}' has type '{}', which the stability analysis cannot linearize (it knows the built-in "
                       "target, virtual_dynamics and impedance; a plugin's dynamics are opaque to it)",
                       g.name, g.type));
    }
    if (target) {
      if (m.target_graph_index >= 0) {
        // a second target is fine as long as the impedance chain does not use it; resolved below
      }
      model_index[i] = -1;
      continue;
    }
    if (imp) {
      if (++command_nodes > 1) fail(g.mark, path, "the stability analysis supports one impedance node");
      const auto& gains = dynamic_cast<const Impedance*>(g.impl.get())->gains();
      m.Kdi = gains.stiffness;
      m.Ddi = gains.damping;
      const int ref = g.reference;
      m.leaf = model_index[static_cast<std::size_t>(ref)];
      continue;
    }
    VNode v;
    v.graph_index = static_cast<int>(i);
    v.ref = model_index[static_cast<std::size_t>(g.reference)];
    v.M = g.params.matrix("mass");
    v.K = g.params.matrix("stiffness");
    v.D = resolve_virtual_damping(g.params, v.M, v.K);
    v.integrator = g.params.choice("integrator") == "exact" ? Integrator::kExact : Integrator::kSemiImplicitEuler;
    for (const GraphForce& f : g.forces) {
      const std::string fpath = path + ".virtual_forces." + f.label;
      if (f.type == "delayed_external_force" && dynamic_cast<const DelayedExternalForce*>(f.impl.get())) {
        DelayedForce d;
        d.delay_samples = static_cast<int>(std::lround(f.params.number("dead_time") / dt));
        const double fc = f.params.number("cutoff_frequency");
        d.alpha = fc > 0.0 ? 1.0 - std::exp(-2.0 * std::numbers::pi * fc * dt) : 1.0;
        d.tau = fc > 0.0 ? 1.0 / (2.0 * std::numbers::pi * fc) : 0.0;
        d.gain = f.params.vector("gain");
        v.delayed.push_back(d);
      } else if (f.type == "force_error_integral" && dynamic_cast<const ForceErrorIntegral*>(f.impl.get())) {
        IntegralForce in;
        in.gain = f.params.vector("gain");
        in.desired = f.params.vector("desired_force");
        in.enable_above = f.params.number("enable_above");
        in.disable_below = f.params.number("disable_below");
        in.has_clamp = f.params.has("clamp");
        if (in.has_clamp) in.clamp = f.params.vector("clamp");
        v.integrals.push_back(in);
      } else if (f.type == "proximity") {
        fail(force_mark(f, g), fpath,
             fmt::format("virtual force '{}' (proximity) of node '{}' cannot be linearized: it is a one-sided damper "
                         "(it brakes approach only, F = -c(d) max(v, 0)), not differentiable at rest in contact; "
                         "remove it for the analysis",
                         f.label, g.name));
      } else {
        fail(force_mark(f, g), fpath,
             fmt::format("virtual force '{}' of node '{}' has type '{}', which the stability analysis cannot linearize "
                         "(it knows delayed_external_force and force_error_integral; a plugin's force is opaque to it)",
                         f.label, g.name, f.type));
      }
    }
    model_index[i] = static_cast<int>(m.nodes.size());
    m.nodes.push_back(std::move(v));
  }
  if (command_nodes == 0) fail(file_mark(graph.source()), "nodes", "the graph has no impedance node: no loop to analyse");
  // the target at the root of the impedance's chain
  int g = m.leaf >= 0 ? m.nodes[static_cast<std::size_t>(m.leaf)].graph_index : -1;
  if (g < 0) {
    for (std::size_t i = 0; i < graph.nodes().size(); ++i)
      if (graph.nodes()[i].role == NodeRole::kCommand) g = graph.nodes()[i].reference;
  }
  while (graph.nodes()[static_cast<std::size_t>(g)].reference >= 0) g = graph.nodes()[static_cast<std::size_t>(g)].reference;
  m.target_graph_index = g;
  m.X0 = graph.nodes()[static_cast<std::size_t>(g)].params.vector("position");
  return m;
}

// --- the environment ---------------------------------------------------------------------------

int world_component(const std::string& axis) {
  if (axis == "x") return 0;
  if (axis == "y") return 1;
  if (axis == "z") return 2;
  return -1;
}

struct Face {
  int object = -1;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // world, outward
  double offset = 0.0;                                 // n.p <= offset inside
  int axis = -1;                                       // box: the face's axis
};

Eigen::Vector3d to_world(const AxisVector& x, const std::vector<std::string>& axes) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const int w = world_component(axes[a]);
    if (w >= 0) p[w] = x[static_cast<Eigen::Index>(a)];
  }
  return p;
}

// The face of the first present object that contains p, with the least depth (as the sim's
// point-in-box penalty does); only faces whose normal lies in the task axes.
std::optional<Face> face_containing(const std::vector<sim::ObjectSpec>& objects, const Eigen::Vector3d& p,
                                    const std::vector<bool>& world_in_task) {
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const sim::ObjectSpec& o = objects[k];
    if (!o.present) continue;
    if (o.kind == sim::ObjectSpec::Kind::kPlane) {
      if (o.normal.dot(p) < o.offset) return Face{static_cast<int>(k), o.normal, o.offset, -1};
      continue;
    }
    const Eigen::Vector3d d = (p - o.center).cwiseAbs();
    if (!((d.array() < o.half_extents.array()).all())) continue;
    Face best;
    double best_depth = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      if (!world_in_task[static_cast<std::size_t>(a)]) continue;
      for (double s : {1.0, -1.0}) {
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        n[a] = s;
        const double offset = s * o.center[a] + o.half_extents[a];
        const double depth = offset - n.dot(p);
        if (depth < best_depth) { best_depth = depth; best = Face{static_cast<int>(k), n, offset, a}; }
      }
    }
    if (best.object >= 0) return best;
  }
  return std::nullopt;
}

// --- static equilibrium --------------------------------------------------------------------

struct Equilibrium {
  AxisVector x;
  std::vector<AxisVector> e;  // per model node
  AxisVector force;           // environment on the tool
  std::vector<std::vector<double>> integral;  // per node, per integral force: value on active axes (by axis)
};

// Solves the affine static equations for the unknowns z = [x, e_1..e_V, I (active axes)].
// contact: with the face's spring; the integrals use their active_axes.
std::optional<Equilibrium> solve_static(const Model& m, const std::optional<Face>& face, double Ke,
                                        const std::vector<std::string>& axes) {
  const int n = m.n;
  AxisVector nt = AxisVector::Zero(n);
  double c = 0.0;
  if (face) {
    for (int a = 0; a < n; ++a) {
      const int w = world_component(axes[static_cast<std::size_t>(a)]);
      if (w >= 0) nt[a] = face->normal[w];
    }
    c = face->offset;
  }
  int unknowns = n + n * static_cast<int>(m.nodes.size());
  std::vector<std::vector<std::vector<int>>> integral_index(m.nodes.size());
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    for (const IntegralForce& in : m.nodes[v].integrals) {
      std::vector<int> idx(static_cast<std::size_t>(n), -1);
      for (int a : in.active_axes) idx[static_cast<std::size_t>(a)] = unknowns++;
      integral_index[v].push_back(idx);
    }
  }
  auto residual = [&](const VectorXd& z) {
    std::vector<double> r;
    const AxisVector x = z.head(n);
    const AxisVector F = face ? AxisVector(Ke * nt * (c - nt.dot(x))) : AxisVector(AxisVector::Zero(n));
    std::vector<AxisVector> pos(m.nodes.size());
    for (std::size_t v = 0; v < m.nodes.size(); ++v) {
      const VNode& node = m.nodes[v];
      const AxisVector e = z.segment(n + n * static_cast<int>(v), n);
      AxisVector f = AxisVector::Zero(n);
      for (const DelayedForce& d : node.delayed) f += d.gain.cwiseProduct(F);
      for (std::size_t k = 0; k < node.integrals.size(); ++k) {
        for (int a = 0; a < n; ++a) {
          const int i = integral_index[v][k][static_cast<std::size_t>(a)];
          if (i >= 0) f[a] += z[i];
        }
      }
      const AxisVector res = node.K * e - f;
      for (int a = 0; a < n; ++a) r.push_back(res[a]);
      pos[v] = (node.ref >= 0 ? pos[static_cast<std::size_t>(node.ref)] : m.X0) + e;
    }
    const AxisVector ref = m.leaf >= 0 ? pos[static_cast<std::size_t>(m.leaf)] : m.X0;
    const AxisVector res = -m.Kdi * (x - ref) + F;
    for (int a = 0; a < n; ++a) r.push_back(res[a]);
    for (std::size_t v = 0; v < m.nodes.size(); ++v) {
      for (std::size_t k = 0; k < m.nodes[v].integrals.size(); ++k) {
        for (int a : m.nodes[v].integrals[k].active_axes) r.push_back(F[a] - m.nodes[v].integrals[k].desired[a]);
      }
    }
    return VectorXd(Eigen::Map<VectorXd>(r.data(), static_cast<Eigen::Index>(r.size())));
  };
  const VectorXd r0 = residual(VectorXd::Zero(unknowns));
  if (r0.size() != unknowns) return std::nullopt;
  MatrixXd J(unknowns, unknowns);
  for (int j = 0; j < unknowns; ++j) J.col(j) = residual(VectorXd::Unit(unknowns, j)) - r0;
  Eigen::FullPivLU<MatrixXd> lu(J);
  if (lu.rank() < unknowns) return std::nullopt;
  const VectorXd z = lu.solve(-r0);
  Equilibrium eq;
  eq.x = z.head(n);
  eq.force = face ? AxisVector(Ke * nt * (c - nt.dot(eq.x))) : AxisVector(AxisVector::Zero(n));
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    eq.e.push_back(z.segment(n + n * static_cast<int>(v), n));
    for (std::size_t k = 0; k < m.nodes[v].integrals.size(); ++k) {
      std::vector<double> vals(static_cast<std::size_t>(n), 0.0);
      for (int a = 0; a < n; ++a) {
        const int i = integral_index[v][k][static_cast<std::size_t>(a)];
        if (i >= 0) vals[static_cast<std::size_t>(a)] = z[i];
      }
      eq.integral.push_back(vals);
    }
  }
  return eq;
}

// --- the linear loop ------------------------------------------------------------------------

struct Layout {
  int n = 0, size = 0;
  int x = 0, v = 0, sensor = -1;
  std::vector<int> e, de;                         // per node
  std::vector<std::vector<int>> delayed;          // per node, per delayed force: filter (or -1)
  std::vector<std::vector<std::vector<int>>> integral;  // per node, per integral, per axis: state or -1
};

Layout make_layout(const Model& m, bool discrete, std::vector<int>* axis_of, std::vector<std::string>* names,
                   const std::vector<std::string>& axes, const Graph& graph) {
  Layout l;
  l.n = m.n;
  auto add = [&](int count, const std::string& what) {
    const int at = l.size;
    for (int a = 0; a < count; ++a) {
      if (axis_of) axis_of->push_back(a);
      if (names) names->push_back(fmt::format("{}.{}", what, axes[static_cast<std::size_t>(a)]));
    }
    l.size += count;
    return at;
  };
  l.x = add(m.n, "tool.position");
  l.v = add(m.n, "tool.velocity");
  if (discrete || m.sensor_tau > 0.0) l.sensor = add(m.n, "sensor.output");
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const VNode& node = m.nodes[k];
    const std::string name = graph.nodes()[static_cast<std::size_t>(node.graph_index)].name;
    l.e.push_back(add(m.n, name + ".e"));
    l.de.push_back(add(m.n, name + ".de"));
    std::vector<int> d;
    for (const DelayedForce& f : node.delayed) d.push_back(discrete || f.tau > 0.0 ? add(m.n, name + ".filter") : -1);
    l.delayed.push_back(d);
    std::vector<std::vector<int>> ints;
    for (const IntegralForce& in : node.integrals) {
      std::vector<int> idx(static_cast<std::size_t>(m.n), -1);
      for (int a : in.active_axes) {
        idx[static_cast<std::size_t>(a)] = l.size++;
        if (axis_of) axis_of->push_back(a);
        if (names) names->push_back(fmt::format("{}.integral.{}", name, axes[static_cast<std::size_t>(a)]));
      }
      ints.push_back(idx);
    }
    l.integral.push_back(ints);
  }
  return l;
}

// dX/dt for state X and loop input u (deviations); y: the contact-force deviation.
VectorXd derivative(const Model& m, const Layout& l, const VectorXd& X, const AxisVector& u, AxisVector* y) {
  const int n = m.n;
  VectorXd dX = VectorXd::Zero(l.size);
  const AxisVector x = X.segment(l.x, n), v = X.segment(l.v, n);
  AxisVector s = u;
  if (l.sensor >= 0) {
    s = X.segment(l.sensor, n);
    dX.segment(l.sensor, n) = (u - s) / m.sensor_tau;
  }
  std::vector<AxisVector> pos(m.nodes.size()), vel(m.nodes.size());
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const VNode& node = m.nodes[k];
    AxisVector F = AxisVector::Zero(n);
    for (std::size_t j = 0; j < node.delayed.size(); ++j) {
      const DelayedForce& d = node.delayed[j];
      const int at = l.delayed[k][j];
      if (at >= 0) {
        const AxisVector yf = X.segment(at, n);
        dX.segment(at, n) = (s - yf) / d.tau;
        F += d.gain.cwiseProduct(yf);
      } else {
        F += d.gain.cwiseProduct(s);
      }
    }
    for (std::size_t j = 0; j < node.integrals.size(); ++j) {
      for (int a : node.integrals[j].active_axes) {
        const int at = l.integral[k][j][static_cast<std::size_t>(a)];
        dX[at] = node.integrals[j].gain[a] * s[a];
        F[a] += X[at];
      }
    }
    const AxisVector e = X.segment(l.e[k], n), de = X.segment(l.de[k], n);
    dX.segment(l.e[k], n) = de;
    dX.segment(l.de[k], n) = node.M.inverse() * (F - node.D * de - node.K * e);
    const bool root = node.ref < 0;
    pos[k] = (root ? AxisVector(AxisVector::Zero(n)) : pos[static_cast<std::size_t>(node.ref)]) + e;
    vel[k] = (root ? AxisVector(AxisVector::Zero(n)) : vel[static_cast<std::size_t>(node.ref)]) + de;
  }
  const AxisVector rp = m.leaf >= 0 ? pos[static_cast<std::size_t>(m.leaf)] : AxisVector(AxisVector::Zero(n));
  const AxisVector rv = m.leaf >= 0 ? vel[static_cast<std::size_t>(m.leaf)] : AxisVector(AxisVector::Zero(n));
  const AxisVector Fcmd = -m.Ddi * (v - rv) - m.Kdi * (x - rp);
  const AxisVector Fenv = -m.Kenv * x - m.Denv * v;
  dX.segment(l.x, n) = v;
  dX.segment(l.v, n) = m.Linv * (Fcmd + Fenv);
  if (y) *y = Fenv;
  return dX;
}

// One control period of the sampled loop, as the controller and the simulation run it.
VectorXd step(const Model& m, const Layout& l, const VectorXd& X, const AxisVector& w, AxisVector* y) {
  const int n = m.n;
  VectorXd N = X;
  const AxisVector s = X.segment(l.sensor, n);
  std::vector<AxisVector> pos(m.nodes.size()), vel(m.nodes.size());
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const VNode& node = m.nodes[k];
    AxisVector F = AxisVector::Zero(n);
    for (std::size_t j = 0; j < node.delayed.size(); ++j) {
      const int at = l.delayed[k][j];
      const AxisVector yf = X.segment(at, n) + node.delayed[j].alpha * (s - X.segment(at, n));
      N.segment(at, n) = yf;
      F += node.delayed[j].gain.cwiseProduct(yf);
    }
    for (std::size_t j = 0; j < node.integrals.size(); ++j) {
      for (int a : node.integrals[j].active_axes) {
        const int at = l.integral[k][j][static_cast<std::size_t>(a)];
        N[at] = X[at] + node.integrals[j].gain[a] * s[a] * m.dt;
        F[a] += N[at];
      }
    }
    AxisVector e = X.segment(l.e[k], n), de = X.segment(l.de[k], n);
    MsdIntegrator(node.integrator, node.M, node.D, node.K, m.dt).step(e, de, F);
    N.segment(l.e[k], n) = e;
    N.segment(l.de[k], n) = de;
    const bool root = node.ref < 0;
    pos[k] = (root ? AxisVector(AxisVector::Zero(n)) : pos[static_cast<std::size_t>(node.ref)]) + e;
    vel[k] = (root ? AxisVector(AxisVector::Zero(n)) : vel[static_cast<std::size_t>(node.ref)]) + de;
  }
  const AxisVector rp = m.leaf >= 0 ? pos[static_cast<std::size_t>(m.leaf)] : AxisVector(AxisVector::Zero(n));
  const AxisVector rv = m.leaf >= 0 ? vel[static_cast<std::size_t>(m.leaf)] : AxisVector(AxisVector::Zero(n));
  AxisVector x = X.segment(l.x, n), v = X.segment(l.v, n);
  const AxisVector Fcmd = -m.Ddi * (v - rv) - m.Kdi * (x - rp);  // held over the period (ZOH)
  const double h = m.dt / m.substeps;
  for (int i = 0; i < m.substeps; ++i) {
    // the contact force of a physics step comes from the penetration at its start
    const AxisVector Fenv = -m.Kenv * x - m.Denv * v;
    if (y && !m.sample_at_instant && i == m.substeps - 1) *y = Fenv;
    v += h * (m.Linv * (Fcmd + Fenv));  // semi-implicit Euler, as Bullet's multibody step
    x += h * v;
  }
  // control_instant: the sensor samples the contact force at the end of the period
  if (y && m.sample_at_instant) *y = -m.Kenv * x - m.Denv * v;
  N.segment(l.x, n) = x;
  N.segment(l.v, n) = v;
  // the sensor: after the physics, y[k - n] through the low-pass
  N.segment(l.sensor, n) = s + m.sensor_alpha * (w - s);
  return N;
}

}  // namespace

Eigen::Matrix2d planar_mass_matrix(const sim::PlanarArmParams& arm, double q2) {
  const double l1 = arm.l1, a1 = arm.l1 / 2.0, a2 = arm.l2 / 2.0;
  const double I1 = arm.m1 * arm.l1 * arm.l1 / 12.0, I2 = arm.m2 * arm.l2 * arm.l2 / 12.0;
  Eigen::Matrix2d M;
  M(0, 0) = I1 + arm.m1 * a1 * a1 + I2 + arm.m2 * (l1 * l1 + a2 * a2 + 2.0 * l1 * a2 * std::cos(q2));
  M(0, 1) = M(1, 0) = I2 + arm.m2 * (a2 * a2 + l1 * a2 * std::cos(q2));
  M(1, 1) = I2 + arm.m2 * a2 * a2;
  return M;
}

LinearizedCase linearize(const sim::ScenarioCase& c) {
  const Graph& graph = *c.graph;
  LinearizedCase out;
  out.source = c.source;
  out.case_name = c.name;
  out.axis_names = graph.axis_names();
  out.control_period = c.control_period;
  const auto& axes = out.axis_names;
  const int n = graph.axes();

  Model m = read_graph(graph, c.control_period);
  m.substeps = c.physics_substeps;
  if (c.robot.type != "planar_2link") {
    fail(file_mark(c.source), "robot.type", fmt::format("the stability analysis knows the planar_2link robot only, found '{}'", c.robot.type));
  }
  // the loop's dead time: the sensor's, plus a virtual force's own; one delay only
  const int sensor_samples = static_cast<int>(std::lround(c.force_sensor.dead_time / c.control_period));
  int node_samples = -1;
  bool has_integral = false;
  for (const VNode& v : m.nodes) {
    has_integral = has_integral || !v.integrals.empty();
    for (const DelayedForce& d : v.delayed) {
      if (node_samples >= 0 && d.delay_samples != node_samples) {
        const GraphNode& g = graph.nodes()[static_cast<std::size_t>(v.graph_index)];
        fail(g.mark, "nodes." + g.name + ".virtual_forces",
             "delayed_external_force dead times differ between virtual forces: the loop has several delays; the analysis handles one");
      }
      node_samples = d.delay_samples;
    }
  }
  if (node_samples > 0 && has_integral) {
    fail(file_mark(graph.source()), "nodes",
         "a delayed_external_force adds its own dead time while a force_error_integral reads the sensor directly: "
         "the loop has two delays; the analysis handles one (put the dead time on the sensor instead)");
  }
  out.dead_time = c.control_period * (sensor_samples + std::max(0, node_samples));
  if (c.force_sensor.cutoff_hz > 0.0) m.sensor_tau = 1.0 / (2.0 * std::numbers::pi * c.force_sensor.cutoff_hz);
  if (c.force_sensor.time_constant > 0.0) m.sensor_tau = c.force_sensor.time_constant;
  m.sensor_alpha = m.sensor_tau > 0.0 ? -std::expm1(-c.control_period / m.sensor_tau) : 1.0;
  m.sample_at_instant = c.force_sensor.sample == sim::ForceSampling::kControlInstant;
  out.sensor_time_constant = m.sensor_tau;
  if (c.force_sensor.noise_std > 0.0) out.notes.push_back("sensor noise is ignored (it does not move the poles)");
  if (!c.events.empty()) out.notes.push_back("events are ignored: the objects present at t = 0 are the environment");

  std::vector<bool> world_in_task(3, false);
  for (const auto& a : axes) if (world_component(a) >= 0) world_in_task[static_cast<std::size_t>(world_component(a))] = true;

  // 1. where the controller rests without contact; 2. the object and face it presses there
  const GraphNode& target = graph.nodes()[static_cast<std::size_t>(m.target_graph_index)];
  auto free_eq = solve_static(m, std::nullopt, 0.0, axes);
  if (!free_eq) {
    fail(target.mark, "nodes", "the controller has no unique static equilibrium (a virtual layer or the impedance has zero stiffness on some axis)");
  }
  const auto face = face_containing(c.objects, to_world(free_eq->x, axes), world_in_task);
  if (!face) {
    fail(target.params.mark("position"), target.params.path("position"),
         fmt::format("no contact at the operating point: without contact the controller comes to rest at {}, outside every "
                     "object present at t = 0, so the force loop is open there and has no delay margin to compute "
                     "(a force-controlled case needs its target inside the surface it presses)",
                     vec_text(free_eq->x, axes, "m")));
  }
  const sim::ObjectSpec& object = c.objects[static_cast<std::size_t>(face->object)];
  const double Ke = object.contact.stiffness;
  // 3. in contact without the integrals, to see which integral axes switch on
  auto contact_eq = solve_static(m, face, Ke, axes);
  if (!contact_eq) fail(target.mark, "nodes", "the controller has no unique static equilibrium in contact");
  for (VNode& v : m.nodes) {
    for (IntegralForce& in : v.integrals) {
      for (int a = 0; a < n; ++a) {
        const double sign = in.desired[a] < 0.0 ? -1.0 : 1.0;
        if (in.gain[a] > 0.0 && sign * contact_eq->force[a] > in.enable_above) in.active_axes.push_back(a);
        else if (in.gain[a] > 0.0) out.notes.push_back(fmt::format("the force integral on {} stays off: the contact force without it, {:.3g} N, never exceeds enable_above", axes[static_cast<std::size_t>(a)], contact_eq->force[a]));
      }
    }
  }
  auto eq = solve_static(m, face, Ke, axes);
  if (!eq) fail(target.mark, "nodes", "the controller has no unique static equilibrium in contact with its force integrals on (two integrals on one axis?)");
  // 4. the operating point must really be in contact, on the face, with the integrals on
  AxisVector nt = AxisVector::Zero(n);
  for (int a = 0; a < n; ++a) {
    const int w = world_component(axes[static_cast<std::size_t>(a)]);
    if (w >= 0) nt[a] = face->normal[w];
  }
  const Eigen::Vector3d p = to_world(eq->x, axes);
  const double depth = face->offset - face->normal.dot(p);
  if (!(depth > 0.0)) {
    fail(target.params.mark("position"), target.params.path("position"),
         fmt::format("no contact at the operating point: the equilibrium with the force integral on is at {} with "
                     "contact force {}, off the surface of '{}' (a desired force that pulls?)",
                     vec_text(eq->x, axes, "m"), vec_text(eq->force, axes, "N"), object.name));
  }
  if (object.kind == sim::ObjectSpec::Kind::kBox) {
    for (int a = 0; a < 3; ++a) {
      if (a == face->axis) continue;
      if (std::abs(p[a] - object.center[a]) > object.half_extents[a]) {
        fail(target.params.mark("position"), target.params.path("position"),
             fmt::format("no contact at the operating point: the equilibrium {} lies beyond the edge of '{}'",
                         vec_text(eq->x, axes, "m"), object.name));
      }
    }
  }
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    for (std::size_t j = 0; j < m.nodes[k].integrals.size(); ++j) {
      const IntegralForce& in = m.nodes[k].integrals[j];
      for (int a : in.active_axes) {
        const double sign = in.desired[a] < 0.0 ? -1.0 : 1.0;
        if (sign * eq->force[a] < in.disable_below) {
          const GraphNode& g = graph.nodes()[static_cast<std::size_t>(m.nodes[k].graph_index)];
          fail(g.mark, "nodes." + g.name, fmt::format("the desired force on {} lies below disable_below: the force integral would switch itself off", axes[static_cast<std::size_t>(a)]));
        }
        if (in.has_clamp && std::abs(eq->integral[j][static_cast<std::size_t>(a)]) >= in.clamp[a]) {
          out.notes.push_back(fmt::format("the force integral on {} sits at its clamp at the operating point; the analysis treats it as unclamped", axes[static_cast<std::size_t>(a)]));
        }
      }
    }
  }

  // 5. the robot at the operating point
  sim::World world(c.gravity);
  sim::PlanarArm arm(world, c.robot.arm);
  sim::Elbow elbow = sim::Elbow::kDown;
  if (c.robot.initial_joint_positions && (*c.robot.initial_joint_positions)[1] > 0.0) elbow = sim::Elbow::kUp;
  Eigen::Vector2d q;
  try {
    q = arm.inverse_kinematics(Eigen::Vector2d(eq->x[0], eq->x[1]), elbow);
  } catch (const std::exception& e) {
    fail(target.params.mark("position"), target.params.path("position"), fmt::format("operating point out of reach: {}", e.what()));
  }
  const Eigen::Matrix2d J = arm.jacobian(q);
  const Eigen::Matrix2d Minv = planar_mass_matrix(c.robot.arm, q[1]).inverse();
  m.Linv = J * Minv * J.transpose();
  m.Kenv = Ke * nt * nt.transpose();
  m.Denv = object.contact.damping * nt * nt.transpose();

  out.op.tool_position = eq->x;
  out.op.joint_positions = JointVector(q);
  out.op.contact_force = eq->force;
  out.op.object = object.name;
  out.op.normal = nt;
  out.op.penetration = depth;
  out.op.inverse_task_inertia = m.Linv;

  // which axes carry the delayed force back: normal component and a sensing path
  out.force_loop_axis.assign(static_cast<std::size_t>(n), false);
  for (int a = 0; a < n; ++a) {
    bool sensed = false;
    for (const VNode& v : m.nodes) {
      for (const DelayedForce& d : v.delayed) sensed = sensed || d.gain[a] != 0.0;
      for (const IntegralForce& in : v.integrals)
        for (int b : in.active_axes) sensed = sensed || b == a;
    }
    out.force_loop_axis[static_cast<std::size_t>(a)] = sensed && nt[a] != 0.0;
  }

  // 6. the loop matrices, column by column (the step functions are linear in the deviations)
  {
    Layout l = make_layout(m, false, &out.loop.state_axis, &out.loop.state_names, axes, graph);
    const int N = l.size;
    out.loop.A.resize(N, N);
    out.loop.B.resize(N, n);
    out.loop.C.resize(n, N);
    AxisVector y;
    const AxisVector zero_u = AxisVector::Zero(n);
    for (int j = 0; j < N; ++j) {
      out.loop.A.col(j) = derivative(m, l, VectorXd::Unit(N, j), zero_u, &y);
      out.loop.C.col(j) = y;
    }
    for (int j = 0; j < n; ++j) out.loop.B.col(j) = derivative(m, l, VectorXd::Zero(N), AxisVector(AxisVector::Unit(n, j)), nullptr);
  }
  {
    Layout l = make_layout(m, true, nullptr, nullptr, axes, graph);
    const int N = l.size;
    out.loop.Phi.resize(N, N);
    out.loop.Gamma.resize(N, n);
    out.loop.Cd.resize(n, N);
    AxisVector y;
    const AxisVector zero_u = AxisVector::Zero(n);
    for (int j = 0; j < N; ++j) {
      out.loop.Phi.col(j) = step(m, l, VectorXd::Unit(N, j), zero_u, &y);
      out.loop.Cd.col(j) = y;
    }
    for (int j = 0; j < n; ++j) out.loop.Gamma.col(j) = step(m, l, VectorXd::Zero(N), AxisVector(AxisVector::Unit(n, j)), nullptr);
  }
  return out;
}

}  // namespace mvdc::analysis
