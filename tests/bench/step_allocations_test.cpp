// No heap allocation in the per-step hot path of any method. This executable links the counting
// allocator (allocation_counter.hpp), which counts malloc-level calls, so Eigen temporaries are
// seen as well as operator new. Per method: allocations of a 400-step trial minus those of a
// 200-step trial with the same seed = allocations in steps 200..399 (step_allocations.hpp).
#include <catch2/catch.hpp>
#include <filesystem>
#include <memory>
#include <vector>

#include "formbench/bench/allocation_counter.hpp"
#include "formbench/bench/step_allocations.hpp"
#include "formbench/scene/scene_io.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {

constexpr int kWarmupSteps = 200;
constexpr int kMeasuredSteps = 200;
constexpr std::uint64_t kSeed = 17;

const std::vector<MethodCase>& cases() {
  static const std::vector<MethodCase> kCases = benchmark_method_cases(FORMBENCH_SOURCE_DIR);
  return kCases;
}

const MethodCase& method(const std::string& label) {
  for (const MethodCase& c : cases())
    if (c.label == label) return c;
  throw std::invalid_argument("no benchmark case " + label);
}

StepAllocations measure(const std::string& label, const std::string& env = "environments/env1.yaml") {
  const Scene scene = load_scene(fs::path(FORMBENCH_SOURCE_DIR) / env);
  const StepAllocations a = count_step_allocations(scene, method(label), TrialSettings{}, kWarmupSteps,
                                                   kMeasuredSteps, kSeed);
  WARN(label << " in " << env << ": " << a.measured_calls() << " allocating calls in steps " << kWarmupSteps
             << ".." << kWarmupSteps + kMeasuredSteps - 1);
  return a;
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

TEST_CASE("the step count is measured on identical trials", "[bench][allocation]") {
  // A positive control on a real trial: Ipopt allocates on every fit it runs, so FP-AW with the
  // Ipopt weights solver must show allocations in the measured steps. If this fails, the
  // measurement is blind and the zero checks below would prove nothing.
  const StepAllocations ipopt = measure("FP-AW (ipopt)");
  CHECK(ipopt.measured_calls() > 0);
  CHECK(ipopt.longer_trial_calls > ipopt.warmup_trial_calls);
}

TEST_CASE("FP-AW with the exact weights solver does not allocate per step", "[bench][allocation]") {
  CHECK(measure("FP-AW (exact)").measured_calls() == 0);
}

TEST_CASE("FP does not allocate per step", "[bench][allocation]") {
  CHECK(measure("FP").measured_calls() == 0);
}

TEST_CASE("FS does not allocate per step", "[bench][allocation]") {
  CHECK(measure("FS").measured_calls() == 0);
  CHECK(measure("FS", "environments/env3.yaml").measured_calls() == 0);
}

TEST_CASE("AF does not allocate per step", "[bench][allocation]") {
  CHECK(measure("AF").measured_calls() == 0);
  CHECK(measure("AF", "environments/env3.yaml").measured_calls() == 0);
}
