// The simulator: cost per simulated millisecond of the paper scenario (graphs/paper/paper_scenario.yaml)
// through the real runner, against a bare Bullet loop of the same arm and contact with no framework;
// and `mvdc sweep` throughput on 1 and 2 threads. Prints the summary table at the end
// (docs/performance.md).
//
// Ladder, each rung adding one layer of the framework:
//   bare_bullet      btMultiBody arm + penalty contact in a solveConstraints hook + gravity
//                    compensation + an impedance-like PD torque, all inline; no logging
//   simulation_pd    mvdc::sim::Simulation (World, PlanarArm, Environment, ForceSensor) with the
//                    same inline PD instead of the graph
//   run_case/no_csv  mvdc::sim::run_case: the MVDFC graph, sensors, metrics; nothing written
//   run_case/csv     the same writing trace.csv, summary.json and effective.yaml (no plot)
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "runner/runner.h"
#include "scenario/scenario.h"
#include "sim/bullet_config.h"
#include "sim/simulation.h"
#include "studies/sweep.h"
#include "tests/bench/report.h"
#include "tests/support/counting_allocator.h"

namespace {

namespace fs = std::filesystem;
using namespace mvdc;
using namespace mvdc::bench;

std::string paper_scenario() { return std::string(MVDC_SOURCE_DIR) + "/graphs/paper/paper_scenario.yaml"; }

const sim::ScenarioCase& paper_case() {
  static const std::vector<sim::ScenarioCase> cases = sim::load_scenario(paper_scenario(), {});
  return cases.front();
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mvdc_bench_" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

// the paper's numbers (paper_scenario.yaml, graphs/mvdfc.yaml)
constexpr double kL1 = 0.5, kL2 = 0.5, kM1 = 1.0, kM2 = 1.0, kTipRadius = 0.005;
constexpr double kContactStiffness = 5.0e4;
constexpr double kPdStiffness = 5000.0;
const double kPdDamping = 2.0 * std::sqrt(5000.0);
const Eigen::Vector2d kPdTarget(0.5, -0.505);
const Eigen::Vector2d kStart(0.5, -0.45);

Eigen::Vector2d ik_elbow_down(const Eigen::Vector2d& x) {
  const double u = x[0], w = -x[1];
  const double c2 = (u * u + w * w - kL1 * kL1 - kL2 * kL2) / (2.0 * kL1 * kL2);
  const double q2 = -std::acos(std::clamp(c2, -1.0, 1.0));
  return {std::atan2(w, u) - std::atan2(kL2 * std::sin(q2), kL1 + kL2 * std::cos(q2)), q2};
}

Eigen::Matrix2d jacobian(double q1, double q2) {
  const double s1 = std::sin(q1), c1 = std::cos(q1), s12 = std::sin(q1 + q2), c12 = std::cos(q1 + q2);
  Eigen::Matrix2d j;
  j << -kL1 * s1 - kL2 * s12, -kL2 * s12, -kL1 * c1 - kL2 * c12, -kL2 * c12;
  return j;
}

Eigen::Vector2d pd_torque(const Eigen::Vector2d& x, const Eigen::Vector2d& dx, const Eigen::Matrix2d& j) {
  const Eigen::Vector2d f = -kPdDamping * dx - kPdStiffness * (x - kPdTarget);
  return j.transpose() * f;
}

// ------------------------------------------------------------------------------------------------
// The bare Bullet loop: the settings of docs/simulator.md, no mvdc code at all.
class BareLoop {
 public:
  BareLoop() : dispatcher_(&config_), world_(*this, &dispatcher_, &broadphase_, &solver_, &config_) {
    world_.setGravity(btVector3(0, 0, -9.81));
    arm_ = std::make_unique<btMultiBody>(2, 1.0, btVector3(0.1, 0.1, 0.1), true, false);
    btTransform base;
    base.setIdentity();
    arm_->setBaseWorldTransform(base);
    const btVector3 axis(0, 1, 0);
    arm_->setupRevolute(0, kM1, btVector3(1e-9, kM1 * kL1 * kL1 / 12, kM1 * kL1 * kL1 / 12), -1,
                        btQuaternion::getIdentity(), axis, btVector3(0, 0, 0), btVector3(kL1 / 2, 0, 0), true);
    arm_->setupRevolute(1, kM2, btVector3(1e-9, kM2 * kL2 * kL2 / 12, kM2 * kL2 * kL2 / 12), 0,
                        btQuaternion::getIdentity(), axis, btVector3(kL1 / 2, 0, 0), btVector3(kL2 / 2, 0, 0), true);
    arm_->finalizeMultiDof();
    arm_->setLinearDamping(0.0);
    arm_->setAngularDamping(0.0);
    arm_->setMaxCoordinateVelocity(1e9);
    arm_->setCanSleep(false);
    arm_->setUseGyroTerm(true);
    arm_->setHasSelfCollision(false);
    world_.addMultiBody(arm_.get());
    btTransform child;
    child.setIdentity();
    child.setOrigin(btVector3(kL2 / 2, 0, 0));
    tip_shape_.addChildShape(child, &sphere_);
    tip_ = std::make_unique<btMultiBodyLinkCollider>(arm_.get(), 1);
    tip_->setCollisionShape(&tip_shape_);
    tip_->setActivationState(DISABLE_DEACTIVATION);
    arm_->getLink(1).m_collider = tip_.get();
    world_.addCollisionObject(tip_.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    // the workpiece: top face at z = -0.5
    box_.setMargin(0.0);
    btTransform pose;
    pose.setIdentity();
    pose.setOrigin(btVector3(0.5, 0.0, -0.55));
    workpiece_.setCollisionShape(&box_);
    workpiece_.setWorldTransform(pose);
    workpiece_.setCollisionFlags(workpiece_.getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT |
                                 btCollisionObject::CF_NO_CONTACT_RESPONSE);
    world_.addCollisionObject(&workpiece_, btBroadphaseProxy::StaticFilter,
                              btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    // at rest at the start pose
    const Eigen::Vector2d q0 = ik_elbow_down(kStart);
    for (int i = 0; i < 2; ++i) {
      arm_->setJointPos(i, q0[i]);
      arm_->setJointVel(i, 0.0);
    }
    btAlignedObjectArray<btQuaternion> scratch_q;
    btAlignedObjectArray<btVector3> scratch_v;
    arm_->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
    world_.updateSingleAabb(tip_.get());
  }

  ~BareLoop() {
    world_.removeCollisionObject(&workpiece_);
    world_.removeCollisionObject(tip_.get());
    arm_->getLink(1).m_collider = nullptr;
    world_.removeMultiBody(arm_.get());
  }

  /// `steps` control periods of 1 ms; returns the last contact force along z, N.
  double run(long steps) {
    for (long k = 0; k < steps; ++k) {
      const double q1 = arm_->getJointPos(0), q2 = arm_->getJointPos(1);
      const Eigen::Vector2d dq(arm_->getJointVel(0), arm_->getJointVel(1));
      const btVector3 p = arm_->localPosToWorld(1, btVector3(kL2 / 2, 0, 0));
      const Eigen::Matrix2d j = jacobian(q1, q2);
      const Eigen::Vector2d tau = pd_torque(Eigen::Vector2d(p.x(), p.z()), j * dq, j) + gravity_torque(q1, q2);
      arm_->addJointTorque(0, tau[0]);
      arm_->addJointTorque(1, tau[1]);
      world_.stepSimulation(1e-3, 0);
    }
    return force_z_;
  }

 private:
  class HookWorld : public btMultiBodyDynamicsWorld {
   public:
    HookWorld(BareLoop& owner, btDispatcher* d, btBroadphaseInterface* b, btMultiBodyConstraintSolver* s,
              btCollisionConfiguration* c)
        : btMultiBodyDynamicsWorld(d, b, s, c), owner_(owner) {}
    void solveConstraints(btContactSolverInfo& info) override {
      owner_.contact();
      btMultiBodyDynamicsWorld::solveConstraints(info);
    }

   private:
    BareLoop& owner_;
  };

  static Eigen::Vector2d gravity_torque(double q1, double q2) {
    const double g = -9.81, a1 = kL1 / 2, a2 = kL2 / 2;
    const double c1 = std::cos(q1), c12 = std::cos(q1 + q2);
    // -sum m_i J_ci^T g, g along z only: the z rows of the COM Jacobians
    return {-(kM1 * (-a1 * c1) * g + kM2 * (-kL1 * c1 - a2 * c12) * g), -(kM2 * (-a2 * c12) * g)};
  }

  // the penalty contact: deepest manifold point of the tip/workpiece pair, spring along its normal
  void contact() {
    force_z_ = 0.0;
    btDispatcher* dispatcher = world_.getDispatcher();
    for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
      btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
      double sign = 1.0;
      if (m->getBody0() == tip_.get()) {
        if (m->getBody1() != &workpiece_) continue;
      } else if (m->getBody1() == tip_.get() && m->getBody0() == &workpiece_) {
        sign = -1.0;
      } else {
        continue;
      }
      double depth = -1e300;
      btVector3 normal(0, 0, 0);
      for (int k = 0; k < m->getNumContacts(); ++k) {
        const btManifoldPoint& pt = m->getContactPoint(k);
        if (-pt.getDistance() > depth) {
          depth = -pt.getDistance();
          normal = sign * pt.m_normalWorldOnB;
        }
      }
      m->clearManifold();
      const double pen = depth - kTipRadius;
      if (!(pen > 0.0)) continue;
      const double f = kContactStiffness * pen;  // contact damping 0, as in the paper scenario
      const btVector3 force = f * normal;
      const btVector3 p = arm_->localPosToWorld(1, btVector3(kL2 / 2, 0, 0));
      const btVector3 com = arm_->localPosToWorld(1, btVector3(0, 0, 0));
      arm_->addLinkForce(1, force);
      arm_->addLinkTorque(1, (p - com).cross(force));
      force_z_ = force.z();
    }
  }

  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btMultiBodyConstraintSolver solver_;
  HookWorld world_;
  std::unique_ptr<btMultiBody> arm_;
  btSphereShape sphere_{kTipRadius};
  btCompoundShape tip_shape_;
  std::unique_ptr<btMultiBodyLinkCollider> tip_;
  btBoxShape box_{btVector3(0.2, 0.1, 0.05)};
  btCollisionObject workpiece_;
  double force_z_ = 0.0;
};

long paper_steps() { return std::lround(paper_case().duration / paper_case().control_period); }

void set_counters(benchmark::State& state, std::uint64_t allocations_before) {
  const double steps = static_cast<double>(paper_steps());
  const double iterations = static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
  state.counters["sim_ms"] = steps;  // simulated milliseconds per iteration (1 ms control period)
  state.counters["allocs_per_step"] =
      static_cast<double>(mvdc::test::operator_new_calls() - allocations_before) / iterations / steps;
}

void bare_bullet(benchmark::State& state) {
  const std::uint64_t before = mvdc::test::operator_new_calls();
  double force = 0.0;
  for (auto _ : state) {
    BareLoop loop;
    force = loop.run(paper_steps());
    benchmark::DoNotOptimize(force);
  }
  set_counters(state, before);
  state.counters["final_force_z"] = force;
}

void simulation_pd(benchmark::State& state) {
  const sim::ScenarioCase& c = paper_case();
  const std::uint64_t before = mvdc::test::operator_new_calls();
  for (auto _ : state) {
    sim::SimulationConfig config;
    config.control_dt = c.control_period;
    config.substeps = c.physics_substeps;
    config.gravity = c.gravity;
    config.force_sensor = c.force_sensor;
    sim::Simulation s(config, c.robot.arm);
    for (const sim::ObjectSpec& o : c.objects) {
      const sim::BoxGeometry& box = std::get<sim::BoxGeometry>(o.geometry);
      s.environment().add_box(box.center, box.half_extents, o.contact);
    }
    AxisVector x0(2);
    x0 << kStart[0], kStart[1];
    s.set_joint_state(s.robot().inverse_kinematics(x0), JointVector::Zero(2));
    RobotState robot;
    JointVector tau(2);
    for (long k = 0; k < paper_steps(); ++k) {
      s.fill_state(robot);
      const Eigen::Matrix2d j = robot.J;
      const Eigen::Vector2d t =
          pd_torque(Eigen::Vector2d(robot.x[0], robot.x[1]), Eigen::Vector2d(robot.dx[0], robot.dx[1]), j);
      tau << t[0], t[1];
      s.advance(tau);
    }
    benchmark::DoNotOptimize(s.true_force().data());
  }
  set_counters(state, before);
}

void run_case(benchmark::State& state, bool csv) {
  sim::RunOptions options;
  options.write_plot = false;  // gnuplot is a separate process (about 0.1 s); not part of logging
  if (csv) options.case_dir = scratch("run_case").string();
  const std::uint64_t before = mvdc::test::operator_new_calls();
  for (auto _ : state) {
    const sim::RunResult r = sim::run_case(paper_case(), options);
    benchmark::DoNotOptimize(r.steps);
  }
  set_counters(state, before);
}

constexpr const char* kSweepParam = "controller.nodes.admittance.damping_ratio=2,2.5,3,3.5,4,4.5,5,5.5";

double process_cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// the serial part of run_sweep: every run's scenario loaded and validated before any runs
void sweep_prepare(benchmark::State& state) {
  const sim::SweepParam param = sim::parse_sweep_param(kSweepParam);
  for (auto _ : state) {
    for (const std::string& value : param.values) {
      sim::ScenarioOptions so;
      so.cases = {"default"};
      so.params = {mvdc::parse_override(param.path, value, param.shown())};
      auto loaded = sim::load_scenario(paper_scenario(), so);
      benchmark::DoNotOptimize(loaded.data());
    }
  }
  state.counters["runs"] = static_cast<double>(param.values.size());
}

void sweep(benchmark::State& state, int jobs) {
  sim::SweepOptions options;
  options.params = {sim::parse_sweep_param(kSweepParam)};
  options.jobs = jobs;
  options.out_dir = scratch("sweep_" + std::to_string(jobs)).string();
  options.progress = false;
  std::size_t runs = 0;
  const double cpu_before = process_cpu_seconds();
  for (auto _ : state) {
    runs = sim::run_sweep(paper_scenario(), options).size();
    benchmark::DoNotOptimize(runs);
  }
  state.counters["runs"] = static_cast<double>(runs);
  // CPU seconds of all threads per iteration (the benchmark's CPU column is the main thread only)
  state.counters["process_cpu_s"] = (process_cpu_seconds() - cpu_before) /
                                    static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
}

std::string fmt_percent(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%+.0f %%", fraction * 100.0);
  return buffer;
}

void print_table(const TableReporter& r) {
  std::printf("\n## simulator: paper scenario, 3 s simulated at 1 ms (median of the repetitions)\n\n");
  std::printf(
      "| loop | CPU µs per simulated ms | vs bare Bullet | real-time factor | wall µs per simulated ms | allocs/step |\n");
  std::printf("|---|---:|---:|---:|---:|---:|\n");
  const auto* bare = r.find("sim/bare_bullet");
  // CPU time of the benchmark thread: on a loaded machine the wall time also counts preemption
  auto per_ms = [](const TableReporter::Result* x) { return x->cpu_ns / x->counters.at("sim_ms") / 1e3; };
  auto wall_per_ms = [](const TableReporter::Result* x) { return x->real_ns / x->counters.at("sim_ms") / 1e3; };
  struct Row {
    const char* key;
    const char* label;
  };
  for (const Row& row : {Row{"sim/bare_bullet", "bare Bullet loop (inline PD, no framework, no logging)"},
                         Row{"sim/simulation_pd", "mvdc::sim::Simulation + inline PD (no graph)"},
                         Row{"sim/run_case_no_csv", "run_case, MVDFC graph, no output"},
                         Row{"sim/run_case_csv", "run_case, MVDFC graph, trace.csv + summary.json"}}) {
    const auto* x = r.find(row.key);
    if (!x) continue;
    const double us = per_ms(x);
    const std::string versus =
        bare ? (x == bare ? std::string("-") : fmt_percent(us / per_ms(bare) - 1.0)) : std::string("-");
    std::printf("| %s | %.2f | %s | %.0f | %.2f | %.3g |\n", row.label, us, versus.c_str(), 1e3 / us, wall_per_ms(x),
                x->counters.at("allocs_per_step"));
  }
  if (const auto* csv = r.find("sim/run_case_csv"); csv && bare) {
    const double overhead = per_ms(csv) / per_ms(bare) - 1.0;
    std::printf("\nsimulator overhead with CSV logging: %.0f %% over bare Bullet (target <= 30 %%: %s)\n",
                overhead * 100.0, verdict(overhead <= 0.30));
  }
  const auto* one = r.find("sweep/jobs:1");
  const auto* two = r.find("sweep/jobs:2");
  if (one && two) {
    const double runs1 = one->counters.at("runs") / (one->real_ns * 1e-9);
    const double runs2 = two->counters.at("runs") / (two->real_ns * 1e-9);
    std::printf(
        "\n## run_sweep in one process (paper scenario, 8 runs, summary.csv; wall time, no process start)\n\n"
        "| threads | runs/s |\n|---:|---:|\n| 1 | %.1f |\n| 2 | %.1f |\n",
        runs1, runs2);
    std::printf("\nsweep speed-up 1 -> 2 threads: %.2fx measured (target >= 1.8x: %s)\n", runs2 / runs1,
                verdict(runs2 / runs1 >= 1.8));
    // where the CPU time goes; loading and validating the runs is on the worker threads too
    if (const auto* prep = r.find("sweep/prepare")) {
      std::printf("CPU per sweep: %.1f ms, of which loading and validating the 8 runs %.1f ms (on the workers)\n",
                  one->counters.at("process_cpu_s") * 1e3, prep->cpu_ns * 1e-6);
    }
  }
  for (const std::string& e : r.errors()) std::printf("\nERROR: %s\n", e.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  (void)paper_case();  // load outside the timings; a bad scenario fails here
  benchmark::RegisterBenchmark("sim/bare_bullet", bare_bullet)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("sim/simulation_pd", simulation_pd)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("sim/run_case_no_csv", run_case, false)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("sim/run_case_csv", run_case, true)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("sweep/prepare", sweep_prepare)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("sweep/jobs:1", sweep, 1)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("sweep/jobs:2", sweep, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
  TableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_table(reporter);
  benchmark::Shutdown();
  std::error_code ignored;
  fs::remove_all(fs::temp_directory_path() / ("mvdc_bench_" + std::to_string(::getpid())), ignored);
  return reporter.errors().empty() ? 0 : 1;
}
