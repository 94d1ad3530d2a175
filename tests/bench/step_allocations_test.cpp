// No heap allocation in the per-step hot path of any method. This executable links the counting
// allocator (allocation_counter.hpp), which counts malloc-level calls, so Eigen temporaries are
// seen as well as operator new. Per method and environment: allocations of a 1600-step trial
// minus those of a 100-step trial with the same seed = allocations in steps 100..1599
// (step_allocations.hpp). A long window matters: some allocations are rare growth events (a
// vector outgrowing its largest size so far), not one per step.
#include <catch2/catch.hpp>
#include <filesystem>
#include <memory>
#include <vector>

#include "formbench/core/allocation_counter.hpp"
#include "formbench/bench/step_allocations.hpp"
#include "formbench/scene/scene_io.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {

constexpr int kWarmupSteps = 100;
constexpr int kMeasuredSteps = 1500;
constexpr std::uint64_t kSeed = 17;
const std::vector<std::string> kEnvironments = {"env1", "env2", "env3", "env4"};

const std::vector<MethodCase>& cases() {
  static const std::vector<MethodCase> kCases = benchmark_method_cases(FORMBENCH_SOURCE_DIR);
  return kCases;
}

const MethodCase& method(const std::string& label) {
  for (const MethodCase& c : cases())
    if (c.label == label) return c;
  throw std::invalid_argument("no benchmark case " + label);
}

std::int64_t measured_calls(const std::string& label, const std::string& env, int warmup = kWarmupSteps,
                            int measured = kMeasuredSteps) {
  const Scene scene = load_scene(fs::path(FORMBENCH_SOURCE_DIR) / "environments" / (env + ".yaml"));
  const StepAllocations a = count_step_allocations(scene, method(label), TrialSettings{}, warmup, measured, kSeed);
  WARN(label << " in " << env << ": " << a.measured_calls() << " allocating calls in steps " << warmup << ".."
             << warmup + measured - 1);
  return a.measured_calls();
}

/// Every environment allocation-free in the window.
void require_no_step_allocation(const std::string& label) {
  for (const std::string& env : kEnvironments) {
    INFO(label << " in " << env);
    CHECK(measured_calls(label, env) == 0);
  }
}

}  // namespace

TEST_CASE("the counter sees operator new and Eigen's heap matrices", "[bench][allocation]") {
  REQUIRE(allocation_counter_linked());
  AllocationTally before = allocation_tally();
  auto owned = std::make_unique<std::vector<int>>(1000);
  AllocationTally after = allocation_tally();
  CHECK(after.calls - before.calls == 2);  // the vector object and its 1000 ints
  CHECK(after.bytes - before.bytes >= 1000 * sizeof(int));
  before = allocation_tally();
  Eigen::MatrixXd m = Eigen::MatrixXd::Random(30, 30);
  after = allocation_tally();
  CHECK(after.calls - before.calls == 1);
  CHECK(after.bytes - before.bytes >= 900 * sizeof(double));
  before = allocation_tally();
  m.resize(30, 30);  // same size: no allocation
  Eigen::Matrix2Xd fixed_rows(2, 4);
  fixed_rows.setZero();
  after = allocation_tally();
  CHECK(after.calls - before.calls == 1);  // only fixed_rows' storage
  CHECK(m.size() + fixed_rows.size() + static_cast<Eigen::Index>(owned->size()) == 900 + 8 + 1000);
}

TEST_CASE("the step window sees allocations of a real trial", "[bench][allocation]") {
  // Positive control: FP-AW with the Ipopt weights solver runs Ipopt (which allocates) on each
  // fit, and its fits cluster in the first 200 steps. If this fails the measurement is blind
  // and the zero checks below prove nothing.
  CHECK(measured_calls("FP-AW (ipopt)", "env1", 50, 150) > 1000);
}

TEST_CASE("FP does not allocate per step", "[bench][allocation]") { require_no_step_allocation("FP"); }

TEST_CASE("FP-AW with the exact weights solver does not allocate per step", "[bench][allocation]") {
  // Its first weight fit can come at any step (the gate decides): the fitter's workspace is
  // sized at construction, so that fit allocates nothing either.
  require_no_step_allocation("FP-AW (exact)");
}

TEST_CASE("FS does not allocate per step", "[bench][allocation]") { require_no_step_allocation("FS"); }

TEST_CASE("AF does not allocate per step", "[bench][allocation]") { require_no_step_allocation("AF"); }
