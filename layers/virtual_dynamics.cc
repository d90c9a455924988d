#include "layers/virtual_dynamics.h"

#include "layers/damping.h"
#include "layers/gain_inputs.h"

namespace mvdc {

namespace {
constexpr GainInput kInputs[] = {GainInput::kMass, GainInput::kStiffness, GainInput::kDamping,
                                 GainInput::kDampingRatio};
}  // namespace

VirtualDynamics::VirtualDynamics(MsdIntegrator integrator, Start start, AxisMatrix mass, AxisMatrix damping,
                                 AxisMatrix stiffness, std::optional<AxisVector> damping_ratio)
    : integrator_(std::move(integrator)), start_(start), axes_(static_cast<int>(mass.rows())), mass_(std::move(mass)),
      damping_(std::move(damping)), stiffness_(std::move(stiffness)), damping_ratio_(std::move(damping_ratio)),
      gain_inputs_(is_diagonal(mass_) && is_diagonal(damping_) && is_diagonal(stiffness_)) {}

std::size_t VirtualDynamics::state_size() const {
  return 2 * static_cast<std::size_t>(axes_) + GainBlock::size(axes_) + integrator_.packed_size();
}

std::span<double> VirtualDynamics::gain_block(std::span<double> state) const {
  return state.subspan(2 * static_cast<std::size_t>(axes_), GainBlock::size(axes_));
}

std::span<double> VirtualDynamics::coefficients(std::span<double> state) const {
  return state.subspan(2 * static_cast<std::size_t>(axes_) + GainBlock::size(axes_), integrator_.packed_size());
}

void VirtualDynamics::reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const {
  Eigen::Map<Eigen::VectorXd> e(state.data(), axes_), de(state.data() + axes_, axes_);
  const NodeMotion& ref = *context.reference;
  if (start_ == Start::kTool) {
    // at the tool, at rest (docs/conventions.md: every virtual object starts at the tool)
    self.x = context.tool_position;
    self.dx.setZero();
    e = self.x - ref.x;
    de = -ref.dx;
  } else {
    self.x = ref.x;
    self.dx = ref.dx;
    e.setZero();
    de.setZero();
  }
  self.ddx = ref.ddx;
  GainBlock(gain_block(state), axes_).reset(mass_, stiffness_, damping_, damping_ratio_);
  integrator_.pack(coefficients(state));
}

// in place on the state pool, with the coefficients in use (the state's), size-specialised
template <int N>
[[gnu::always_inline]] inline void VirtualDynamics::advance_n(const NodeMotion& reference, const double* force,
                                                              NodeMotion& self, double* state) const {
  const MsdCoefficients c = integrator_.packed(std::span<const double>(
      state + 2 * static_cast<std::size_t>(axes_) + GainBlock::size(axes_), integrator_.packed_size()));
  double* e = state;
  double* de = e + axes_;
  double dde[kMaxAxes];
  msd_step<N>(c, e, de, force);
  msd_acceleration<N>(c, e, de, force, dde);
  kernels::add<N>(reference.x.data(), e, axes_, self.x.data());
  kernels::add<N>(reference.dx.data(), de, axes_, self.dx.data());
  kernels::add<N>(reference.ddx.data(), dde, axes_, self.ddx.data());
}

void VirtualDynamics::advance(const NodeMotion* reference, const AxisVector& force, double, NodeMotion& self,
                              std::span<double> state) const {
  kernels::with_axis_count(
      axes_, [&](auto axes) { advance_n<decltype(axes)::value>(*reference, force.data(), self, state.data()); });
}

template <int N>
unsigned VirtualDynamics::advance_kernel_n(const Node& node, const AdvanceKernelArgs& args) {
  const auto& self = static_cast<const VirtualDynamics&>(node);
  self.advance_n<N>(*args.reference, args.force, *args.self, args.state);
  if (!args.limits) return kNodeLimitNone;
  const LimitContext context{args.reference, *args.limits->tool_position, args.limits->max_speed,
                             args.limits->max_offset};
  return self.limit(context, *args.self, std::span<double>(args.state, self.state_size()));
}

AdvanceKernel VirtualDynamics::advance_kernel(int axes) const {
  return kernels::with_axis_count(axes, [](auto n) -> AdvanceKernel { return &advance_kernel_n<decltype(n)::value>; });
}

unsigned VirtualDynamics::limit(const LimitContext& context, NodeMotion& self, std::span<double> state) const {
  unsigned acted = kNodeLimitNone;
  const double speed = self.dx.norm();
  if (context.max_speed > 0.0 && speed > context.max_speed) {
    self.dx *= context.max_speed / speed;
    acted |= kNodeLimitSpeed;
  }
  AxisVector offset = self.x - context.tool_position;
  const double distance = offset.norm();
  if (context.max_offset > 0.0 && distance > context.max_offset) {
    self.x = context.tool_position + offset * (context.max_offset / distance);
    acted |= kNodeLimitOffset;
  }
  if (acted != kNodeLimitNone) {
    // keep the relative state consistent with the clamped motion
    Eigen::Map<Eigen::VectorXd> e(state.data(), axes_), de(state.data() + axes_, axes_);
    e = self.x - context.reference->x;
    de = self.dx - context.reference->dx;
  }
  return acted;
}

std::optional<NodeLinearModel> VirtualDynamics::linear_model() const {
  NodeLinearModel m;
  m.kind = NodeLinearModel::Kind::kMassSpringDamper;
  m.mass = mass_;
  m.damping = damping_;
  m.stiffness = stiffness_;
  m.integrator = integrator_.method();
  return m;
}

std::vector<InputDecl> VirtualDynamics::inputs() const {
  if (!gain_inputs_) return {};
  return gain_input_decls(kInputs, axes_);
}

void VirtualDynamics::read_input(int index, std::span<const double> state, std::span<double> out) const {
  const auto block = state.subspan(2 * static_cast<std::size_t>(axes_), GainBlock::size(axes_));
  read_gain(block, axes_, kInputs[index], out);
}

void VirtualDynamics::write_input(int index, std::span<const double> values, NodeMotion&,
                                  std::span<double> state) const {
  GainBlock gains(gain_block(state), axes_);
  if (!gains.write(kInputs[index], values)) return;
  AxisVector m(axes_), d(axes_), k(axes_);
  for (int i = 0; i < axes_; ++i) {
    m[i] = gains.mass(i);
    d[i] = gains.damping(i);
    k[i] = gains.stiffness(i);
  }
  MsdIntegrator integrator = integrator_;
  integrator.set_diagonal(m, d, k);
  integrator.pack(coefficients(state));
}

double VirtualDynamics::rejected_writes(std::span<const double> state) const {
  return rejected_gain_writes(state.subspan(2 * static_cast<std::size_t>(axes_), GainBlock::size(axes_)), axes_);
}

NodeType virtual_dynamics_type() {
  NodeType t;
  t.name = "virtual_dynamics";
  t.summary = "a virtual mass-spring-damper relative to its reference, driven by its virtual forces (paper eqs 1, 3)";
  t.role = NodeRole::kVirtual;
  t.params = {
      with_default(positive(axis_matrix_param("mass", "kg", "virtual mass M")), 1.0),
      required(non_negative(axis_matrix_param("stiffness", "N/m", "virtual stiffness K toward the reference"))),
  };
  add_damping_params(t.params);
  t.params.push_back(with_default(choice_param("integrator", {"semi_implicit_euler", "exact"},
                                               "semi-implicit Euler, or the exact zero-order-hold discretization"),
                                  std::string("semi_implicit_euler")));
  t.params.push_back(with_default(
      choice_param("initial", {"tool", "reference"}, "start at the tool position at rest, or on the reference"),
      std::string("tool")));
  t.make = [](const BuildContext& ctx) -> std::unique_ptr<Node> {
    const AxisMatrix& mass = ctx.params.matrix("mass");
    const AxisMatrix& stiffness = ctx.params.matrix("stiffness");
    auto damping = resolve_damping(ctx, mass, stiffness);
    if (!damping) return nullptr;
    const Integrator method =
        ctx.params.choice("integrator") == "exact" ? Integrator::kExact : Integrator::kSemiImplicitEuler;
    const auto start = ctx.params.choice("initial") == "reference" ? VirtualDynamics::Start::kReference
                                                                   : VirtualDynamics::Start::kTool;
    return std::make_unique<VirtualDynamics>(MsdIntegrator(method, mass, *damping, stiffness, ctx.control_period),
                                             start, mass, *damping, stiffness,
                                             damping_ratio_of(ctx.params, ctx.axes()));
  };
  return t;
}

}  // namespace mvdc
