// The graph step against a hand-written fixed-size Eigen implementation of the same equations, in
// the same binary, on the same inputs (outputs compared bit for bit before any timing), and the
// cost of the pieces of one step. Prints the summary table at the end (docs/performance.md).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "tests/bench/compare.h"
#include "tests/bench/report.h"

namespace {

using namespace mvdc;
using namespace mvdc::bench;

constexpr int kSamples = 1024;  // a cycle of distinct inputs (power of two)
// the "hot" variants visit 16 of them only, every 64th (the whole oscillation, coarsely): the inputs
// stay in the L1 cache, as a robot driver's one RobotState does, so what is left is the step's own
// work (a Sample is ~2 KB, mostly the fixed-capacity RobotState; the twin's compact inputs touch
// fewer cache lines of the 1024)
constexpr std::size_t kHotSamples = 16;
constexpr double kDt = 0.001;

template <int N, int J>
const std::vector<Sample<N, J>>& samples() {
  static const auto s = make_samples<N, J>(kSamples);
  return s;
}

// equality first: a benchmark whose two implementations disagree reports an error, not a time
template <int N, int J, class Hand>
bool verify(benchmark::State& state, const std::shared_ptr<const Graph>& graph, const HandParams<N>& params) {
  Hand hand(params);
  const CompareResult r = compare_with_hand<N, J>(graph, hand, samples<N, J>(), 4 * kSamples, false);
  if (!r.mismatch.empty()) {
    state.SkipWithError(("graph and hand-written differ: " + r.mismatch).c_str());
    return false;
  }
  return true;
}

template <int N, int J, class Hand>
void graph_step(benchmark::State& state, std::shared_ptr<const Graph> graph, HandParams<N> params, std::size_t cycle) {
  if (!verify<N, J, Hand>(state, graph, params)) return;
  const auto& in = samples<N, J>();
  Controller controller(graph, J);
  controller.reset(in.front().robot);
  std::size_t k = 0;
  const std::uint64_t before = mvdc::test::operator_new_calls();
  for (auto _ : state) {
    const Sample<N, J>& s = in[k];
    k = (k + kSamples / cycle) & (kSamples - 1);
    const ControlOutput& out = controller.step(s.robot, s.sensors, kDt);
    benchmark::DoNotOptimize(&out);
    benchmark::ClobberMemory();
  }
  state.counters["allocs_per_step"] = static_cast<double>(mvdc::test::operator_new_calls() - before) /
                                      static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
}

template <int N, int J, class Hand>
void hand_step(benchmark::State& state, HandParams<N> params, std::size_t cycle) {
  const auto& in = samples<N, J>();
  Hand hand(params);
  hand.reset(in.front().hand);
  std::size_t k = 0;
  for (auto _ : state) {
    const Sample<N, J>& s = in[k];
    k = (k + kSamples / cycle) & (kSamples - 1);
    const auto& out = hand.step(s.hand, kDt);
    benchmark::DoNotOptimize(&out);
    benchmark::ClobberMemory();
  }
}

// --- the pieces of one 2-D step, called through the same public interfaces the controller uses ---

struct Pieces2d {
  std::shared_ptr<const Graph> graph = graph_2d();
  Controller controller{graph, 2};
  Pieces2d() { controller.reset(samples<2, 2>().front().robot); }
  const GraphNode& node(const char* name) const { return graph->nodes()[static_cast<std::size_t>(graph->find(name))]; }
};

void piece_virtual_dynamics(benchmark::State& state) {
  Pieces2d p;
  const GraphNode& node = p.node("admittance");
  NodeMotion reference = p.controller.motion(p.graph->find("force_control")),
             self = p.controller.motion(p.graph->find("admittance"));
  std::vector<double> pool(node.state_size, 0.0);
  AxisVector force(2);
  force << 0.3, 9.7;
  for (auto _ : state) {
    node.impl->advance(&reference, force, kDt, self, std::span<double>(pool));
    benchmark::DoNotOptimize(&self);
    benchmark::ClobberMemory();
  }
}

void piece_force_error_integral(benchmark::State& state) {
  Pieces2d p;
  const GraphNode& node = p.node("force_control");
  const GraphForce& force = node.forces.front();
  const auto& in = samples<2, 2>();
  std::vector<double> pool(force.state_size, 0.0);
  AxisVector value(2), sensed(2);
  NodeMotion self = p.controller.motion(p.graph->find("force_control"));
  std::size_t k = 0;
  for (auto _ : state) {
    const Sample<2, 2>& s = in[k];
    k = (k + 1) & (kSamples - 1);
    sensed = s.sensors.force;
    ForceContext context{s.robot, s.sensors, sensed, self, nullptr, kDt};
    force.impl->compute(context, std::span<double>(pool), value);
    benchmark::DoNotOptimize(&value);
    benchmark::ClobberMemory();
  }
}

void piece_delayed_external_force(benchmark::State& state) {
  Pieces2d p;
  const GraphForce& force = p.node("admittance").forces.front();
  const auto& in = samples<2, 2>();
  std::vector<double> pool(force.state_size, 0.0);
  AxisVector value(2), sensed(2);
  NodeMotion self = p.controller.motion(p.graph->find("admittance"));
  std::size_t k = 0;
  for (auto _ : state) {
    const Sample<2, 2>& s = in[k];
    k = (k + 1) & (kSamples - 1);
    sensed = s.sensors.force;
    ForceContext context{s.robot, s.sensors, sensed, self, nullptr, kDt};
    force.impl->compute(context, std::span<double>(pool), value);
    benchmark::DoNotOptimize(&value);
    benchmark::ClobberMemory();
  }
}

void piece_impedance(benchmark::State& state) {
  Pieces2d p;
  const GraphNode& node = p.node("impedance");
  const NodeMotion& reference = p.controller.motion(p.graph->find("admittance"));
  const auto& in = samples<2, 2>();
  std::vector<double> pool(node.state_size, 0.0);
  AxisVector task_force(2);
  JointVector torque(2);
  std::size_t k = 0;
  for (auto _ : state) {
    const Sample<2, 2>& s = in[k];
    k = (k + 1) & (kSamples - 1);
    CommandContext context{s.robot, reference, s.robot.x, s.robot.dx, s.robot.J, kDt};
    torque.setZero();
    node.impl->command(context, std::span<double>(pool), task_force, torque);
    benchmark::DoNotOptimize(&torque);
    benchmark::ClobberMemory();
  }
}

void register_all() {
  const std::size_t all = kSamples;
  benchmark::RegisterBenchmark("graph2d/framework", graph_step<2, 2, Hand2d>, graph_2d(), hand_params_2d(), all);
  benchmark::RegisterBenchmark("graph2d/hand_written", hand_step<2, 2, Hand2d>, hand_params_2d(), all);
  benchmark::RegisterBenchmark("graph3d/framework", graph_step<3, 7, Hand3d>, graph_3d(), hand_params_3d(), all);
  benchmark::RegisterBenchmark("graph3d/hand_written", hand_step<3, 7, Hand3d>, hand_params_3d(), all);
  benchmark::RegisterBenchmark("graph3d_full/framework", graph_step<3, 7, Hand3dFull>, graph_3d_full(),
                               hand_params_3d_full(), all);
  benchmark::RegisterBenchmark("graph3d_full/hand_written", hand_step<3, 7, Hand3dFull>, hand_params_3d_full(), all);
  benchmark::RegisterBenchmark("graph2d_hot/framework", graph_step<2, 2, Hand2d>, graph_2d(), hand_params_2d(),
                               kHotSamples);
  benchmark::RegisterBenchmark("graph2d_hot/hand_written", hand_step<2, 2, Hand2d>, hand_params_2d(), kHotSamples);
  benchmark::RegisterBenchmark("graph3d_hot/framework", graph_step<3, 7, Hand3d>, graph_3d(), hand_params_3d(),
                               kHotSamples);
  benchmark::RegisterBenchmark("graph3d_hot/hand_written", hand_step<3, 7, Hand3d>, hand_params_3d(), kHotSamples);
  benchmark::RegisterBenchmark("piece2d/virtual_dynamics_advance", piece_virtual_dynamics);
  benchmark::RegisterBenchmark("piece2d/force_error_integral", piece_force_error_integral);
  benchmark::RegisterBenchmark("piece2d/delayed_external_force", piece_delayed_external_force);
  benchmark::RegisterBenchmark("piece2d/impedance_command", piece_impedance);
}

void print_table(const TableReporter& r) {
  std::printf("\n## graph step (CPU ns per 1 kHz control step; median of the repetitions)\n\n");
  std::printf(
      "| graph | framework ns/step | hand-written ns/step | ratio | allocs/step | targets (ratio <= 1.25, 2-D < 500 ns, 0 allocs) |\n");
  std::printf("|---|---:|---:|---:|---:|---|\n");
  struct Row {
    const char* key;
    const char* label;
    bool is_2d;
  };
  for (const Row& row : {Row{"graph2d", "2-D, 3 layers (graphs/mvdfc.yaml), 2 joints", true},
                         Row{"graph3d", "3-D, 4 layers + proximity, 7 joints", false},
                         Row{"graph3d_full", "3-D, 4 layers, full matrices, dead time + filter (extra)", false},
                         Row{"graph2d_hot", "2-D, inputs in L1 (16 samples, every 64th)", true},
                         Row{"graph3d_hot", "3-D + proximity, inputs in L1 (16 samples, every 64th)", false}}) {
    const auto* f = r.find(std::string(row.key) + "/framework");
    const auto* h = r.find(std::string(row.key) + "/hand_written");
    if (!f || !h) {
      std::printf("| %s | (not run) | | | | |\n", row.label);
      continue;
    }
    const double ratio = f->cpu_ns / h->cpu_ns;
    const double allocs = f->counters.count("allocs_per_step") ? f->counters.at("allocs_per_step") : -1.0;
    std::string targets = std::string("ratio ") + verdict(ratio <= 1.25);
    if (row.is_2d) targets += std::string(", < 500 ns ") + verdict(f->cpu_ns < 500.0);
    targets += std::string(", allocs ") + verdict(allocs == 0.0);
    std::printf("| %s | %.0f | %.0f | %.2f | %g | %s |\n", row.label, f->cpu_ns, h->cpu_ns, ratio, allocs,
                targets.c_str());
  }
  std::printf("\n## pieces of one 2-D step (CPU ns, called directly through the node/force interfaces)\n\n");
  std::printf("| piece | ns | times per step |\n|---|---:|---:|\n");
  for (const auto& [key, label, times] :
       {std::tuple{"piece2d/force_error_integral", "force_error_integral::compute", 1},
        std::tuple{"piece2d/delayed_external_force", "delayed_external_force::compute", 1},
        std::tuple{"piece2d/virtual_dynamics_advance", "virtual_dynamics::advance", 2},
        std::tuple{"piece2d/impedance_command", "impedance::command", 1}}) {
    if (const auto* p = r.find(key)) std::printf("| %s | %.1f | %d |\n", label, p->cpu_ns, times);
  }
  for (const std::string& e : r.errors()) std::printf("\nERROR: %s\n", e.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_all();
  TableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_table(reporter);
  benchmark::Shutdown();
  return reporter.errors().empty() ? 0 : 1;
}
