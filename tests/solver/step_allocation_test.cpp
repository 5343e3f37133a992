// tests/solver/step_allocation_test.cpp — step_dynamic keeps no heap allocation on its hot path: after a warm-up
// step, further steps of a beam model, a jointed mechanism with drives and springs, and a PID-controlled pendulum
// allocate nothing. Its own test program: it counts every allocation of the process (malloc is replaced here, so
// Eigen's, KLU's and operator new's are all seen; under AddressSanitizer, whose allocator owns malloc, through the
// sanitizer's allocation hooks).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <string>

#include "model/analysis_options.hpp"
#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "solver/dynamic_solver.hpp"
#include "tests/test_utils/compile_yaml.hpp"
#include "tests/test_utils/paths.hpp"

namespace {

std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

inline void count_one() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void on_malloc(const volatile void*, size_t) { count_one(); }
void on_free(const volatile void*) {}
[[maybe_unused]] const int hooks_installed = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);
}  // namespace
#else
// glibc's allocator under its exported names; operator new and every library of the process come through here.
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);

void* malloc(size_t n) {
  count_one();
  return __libc_malloc(n);
}
void* calloc(size_t k, size_t n) {
  count_one();
  return __libc_calloc(k, n);
}
void* realloc(void* p, size_t n) {
  count_one();
  return __libc_realloc(p, n);
}
void* memalign(size_t a, size_t n) {
  count_one();
  return __libc_memalign(a, n);
}
void* aligned_alloc(size_t a, size_t n) {
  count_one();
  return __libc_memalign(a, n);
}
int posix_memalign(void** p, size_t a, size_t n) {
  count_one();
  *p = __libc_memalign(a, n);
  return *p ? 0 : 12;  // ENOMEM
}
void free(void* p) { __libc_free(p); }
}
#endif

namespace {

using namespace rf;

struct Counted {
  long allocations = 0;
  int steps = 0;
};

// Steps from t = 0 as solve_dynamic does (landing on every output time), `warm_up` steps uncounted, then counts
// the allocations of the next `steps` calls of step_dynamic.
Counted count_step_allocations(const solver::Model& m, const solver::DynamicOptions& o, int warm_up, int steps) {
  solver::Workspace ws = solver::make_workspace(m);
  solver::State s = solver::initial_dynamic_state(m, ws);
  const double out_dt = o.output_interval;
  double next_output = out_dt > 0.0 ? out_dt : INFINITY;
  Counted c;
  for (int k = 0; k < warm_up + steps; ++k) {
    const bool counted = k >= warm_up;
    if (counted) counting = true;
    const solver::StepReport r = solver::step_dynamic(m, s, ws, o, next_output);
    counting = false;
    EXPECT_TRUE(r.accepted) << r.failure;
    if (!r.accepted) break;
    if (r.on_output && out_dt > 0.0)
      next_output = std::min(o.duration, (std::floor(s.time / out_dt + 0.5) + 1.0) * out_dt);
    if (counted) ++c.steps;
  }
  c.allocations = allocations.exchange(0);
  return c;
}

test::Compiled read_sample(const std::string& relative) {
  test::Compiled c;
  DiagnosticSink sink;
  c.spec = model::read_spec(test::source_path(relative).string(), sink);
  if (!sink.has_errors()) c.model = model::compile_model(c.spec, sink);
  c.ok = !sink.has_errors();
  c.diagnostics = sink.format_all();
  return c;
}

// The counter sees the allocations of this program's code (operator new, Eigen) and of the solver's and KLU's.
TEST(StepAllocation, TheCounterSeesAllocations) {
  counting = true;
  std::string* s = new std::string(100, 'x');
  Eigen::VectorXd v = Eigen::VectorXd::Zero(1000);
  counting = false;
  const long here = allocations.exchange(0);
  delete s;
  EXPECT_GE(here, 2) << v.size();

  const solver::Model m = test::compile(
      "beams: [{name: rod, start: [0, 0, 0], end: [1, 0, 0], elements: 4, section: "
      "{EA: 1.0, GA2: 1.0, GA3: 1.0, GJ: 1.0, EI2: 1.0, EI3: 1.0}}]\n"
      "supports: [{point: rod.start, type: clamp}]\n");
  counting = true;
  solver::Workspace ws = solver::make_workspace(m);
  ws.lu.factorize(ws.K);  // KLU's numeric factorisation (mallocs of its own)
  counting = false;
  EXPECT_GE(allocations.exchange(0), 10);
}

// A soft cantilever falling under gravity (the dynamics benchmark's), 20 elements: iterations that refresh the
// matrix and iterations that reuse it, across steps too.
TEST(StepAllocation, BeamModelStepsAllocateNothing) {
  const test::Compiled c = test::compile_yaml(R"(beams:
  - name: rod
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 20
    section: {EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 1.0, EI3: 1.0, mass_per_length: 0.1,
              rotary_inertia: [1.0e-4, 1.0e-4, 1.0e-4]}
supports: [{point: rod.start, type: clamp}]
loads: [{type: gravity, value: [0, 0, -9.81]}]
)");
  ASSERT_TRUE(c.ok) << c.diagnostics;
  solver::DynamicOptions o;
  o.duration = 1.0;
  o.step = 0.01;
  o.tolerance = 1e-6;
  o.rho_inf = 0.7;
  o.output_interval = 0.05;
  const Counted n = count_step_allocations(c.model, o, 1, 40);
  EXPECT_EQ(n.steps, 40);
  EXPECT_EQ(n.allocations, 0) << "heap allocations in " << n.steps << " steps of step_dynamic";
}

// The sample's dynamic analysis: after `warmup` steps, `steps` steps of step_dynamic without a heap allocation.
void expect_sample_steps_allocate_nothing(const char* sample, int warmup, int steps) {
  const test::Compiled c = read_sample(sample);
  ASSERT_TRUE(c.ok) << c.diagnostics;
  const Counted n = count_step_allocations(c.model, model::dynamic_options(c.spec.analysis.dynamics), warmup, steps);
  EXPECT_EQ(n.steps, steps);
  EXPECT_EQ(n.allocations, 0) << "heap allocations in " << n.steps << " steps of step_dynamic of " << sample;
}

// The GRM with rigid joints (samples/grm/): six rigid bodies on revolute and prismatic joints, driven rows with
// time profiles, a soft tip of three beams, timed forces.
TEST(StepAllocation, JointedMechanismStepsAllocateNothing) {
  expect_sample_steps_allocate_nothing("samples/grm/grm_rigid_joints.yaml", 1, 60);
}

// The GRM with sprung, damped joints: the joint springs' forces and tangent.
TEST(StepAllocation, FlexibleJointStepsAllocateNothing) {
  expect_sample_steps_allocate_nothing("samples/grm/grm_flexible_damped_joints.yaml", 1, 60);
}

// A pendulum held by a sampled PID controller with a delayed, quantised sensor (samples/controllers/): steps that
// end on sampling instants and steps between them. The sensor's history grows until it holds the delay's worth of
// steps, which the warm-up covers.
TEST(StepAllocation, PidControlledStepsAllocateNothing) {
  expect_sample_steps_allocate_nothing("samples/controllers/pendulum_pid.yaml", 5, 200);
}

}  // namespace
