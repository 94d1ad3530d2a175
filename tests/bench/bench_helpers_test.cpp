// The helpers behind `formbench bench`: sample summaries, machine info parsing, peak memory,
// the certificate sequence and the output-folder comparison.
#include <sys/mman.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "formbench/bench/benchmark_suite.hpp"
#include "formbench/bench/certificate_timing.hpp"
#include "formbench/bench/experiment_timing.hpp"
#include "formbench/bench/machine_info.hpp"
#include "formbench/bench/peak_memory.hpp"
#include "formbench/bench/sample_summary.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/core/random.hpp"
#include "formbench/scene/scene_io.hpp"

using namespace formbench;
namespace fs = std::filesystem;

TEST_CASE("summarize gives the type-7 median, quartiles and extremes", "[bench]") {
  const SampleSummary odd = summarize({5.0, 1.0, 4.0, 2.0, 3.0});
  CHECK(odd.median == 3.0);
  CHECK(odd.q1 == 2.0);
  CHECK(odd.q3 == 4.0);
  CHECK(odd.min == 1.0);
  CHECK(odd.max == 5.0);
  CHECK(odd.samples == std::vector<double>{5.0, 1.0, 4.0, 2.0, 3.0});  // measurement order kept
  const SampleSummary even = summarize({10.0, 0.0, 30.0, 20.0});
  CHECK(even.median == Approx(15.0));  // rank 1.5 between 10 and 20
  CHECK(even.q1 == Approx(7.5));       // rank 0.75 between 0 and 10
  CHECK(even.q3 == Approx(22.5));      // rank 2.25 between 20 and 30
  CHECK(summarize({7.0}).median == 7.0);
  CHECK_THROWS_AS(summarize({}), std::invalid_argument);
  CHECK_THROWS_AS(summarize({1.0, NAN}), std::invalid_argument);
}

TEST_CASE("the interpolated median matches sorting and averaging on random samples", "[bench]") {
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> x(1 + rng.below(12));
    for (double& v : x) v = rng.uniform(-5.0, 5.0);
    std::vector<double> sorted = x;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    const double expected = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    const SampleSummary s = summarize(x);
    CHECK(s.median == Approx(expected).margin(1e-12));
    CHECK(s.q1 <= s.median);
    CHECK(s.median <= s.q3);
  }
}

TEST_CASE("the CPU model is the first model name line of /proc/cpuinfo", "[bench]") {
  CHECK(cpu_model_from_cpuinfo("processor\t: 0\nvendor_id\t: X\nmodel name\t: Some CPU @ 2.0GHz\n"
                               "model name\t: Other\n") == "Some CPU @ 2.0GHz");
  CHECK(cpu_model_from_cpuinfo("processor : 0\n") == "unknown");
  const MachineInfo m = machine_info();
  CHECK(m.logical_cores >= 1);
  CHECK(!m.build_type.empty());
  CHECK(!m.compiler.empty());
}

TEST_CASE("the peak resident size grows with touched memory and can be reset", "[bench]") {
  REQUIRE(reset_peak_rss());
  const std::uint64_t before = peak_rss_bytes();
  CHECK(before >= current_rss_bytes() / 2);
  constexpr std::size_t kBytes = 64u << 20;
  {
    // Mapped and unmapped directly: through malloc, ASan's quarantine would keep it resident.
    void* block = ::mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    REQUIRE(block != MAP_FAILED);
    std::memset(block, 1, kBytes);  // touched, so resident
    CHECK(peak_rss_bytes() >= before + kBytes / 2);
    ::munmap(block, kBytes);
  }
  REQUIRE(reset_peak_rss());
  CHECK(peak_rss_bytes() < before + kBytes / 2);
}

TEST_CASE("process CPU time grows with work done", "[bench]") {
  const double before = process_cpu_seconds();
  volatile double sink = 0.0;
  for (int i = 0; i < 20000000; ++i) sink = sink + 1e-9 * i;
  const double after = process_cpu_seconds();
  CHECK(after > before);
  CHECK(after - before < 10.0);
}

TEST_CASE("the certificate sequence starts apart and keeps the certified robots apart", "[bench]") {
  const Scene scene = load_scene(fs::path(FORMBENCH_SOURCE_DIR) / "environments/env1.yaml");
  for (int robots : {5, 20, 50}) {
    const CertificateSequence s = record_certificate_sequence(robots, 300, 3, scene.arena, scene.obstacles);
    REQUIRE(s.calls() == 300);
    REQUIRE(s.robots() == robots);
    double closest = 1e9, fastest = 0.0;
    for (int t = 0; t < s.calls(); ++t) {
      for (int i = 0; i < robots; ++i) {
        fastest = std::max(fastest, s.nominal[t].col(i).norm());
        for (int j = i + 1; j < robots; ++j)
          closest = std::min(closest, (s.positions[t].col(i) - s.positions[t].col(j)).norm());
      }
    }
    INFO("robots " << robots);
    // The CBF keeps pairs at the safety radius up to the Euler step's overshoot.
    CHECK(closest > 0.9 * s.config.safety_radius_m);
    CHECK(fastest <= 0.2 + 1e-12);
    // Slowly moving, as in a simulation: a few millimetres per call (the certificate may push a
    // robot faster than its nominal 0.2 m/s, so the bound is looser than one nominal step).
    double largest_move = 0.0;
    for (int t = 1; t < s.calls(); ++t)
      largest_move = std::max(largest_move, (s.positions[t] - s.positions[t - 1]).colwise().norm().maxCoeff());
    CHECK(largest_move > 0.0);
    CHECK(largest_move < 0.02);
    const CertificateReplay warm = replay_certificate(s, true), cold = replay_certificate(s, false);
    CHECK(warm.not_optimal == 0);
    CHECK(cold.not_optimal == 0);
    CHECK(warm.rows == robots * (robots - 1) / 2 + 4 * robots + robots * static_cast<int>(scene.obstacles.size()));
    CHECK(warm.mean_active_rows == Approx(cold.mean_active_rows));  // same optimum either way
  }
  CHECK_THROWS_AS(record_certificate_sequence(1, 10, 1, scene.arena, {}), std::invalid_argument);
  CHECK_THROWS_AS(record_certificate_sequence(500, 10, 1, scene.arena, {}), std::runtime_error);
}

TEST_CASE("output folders compare byte by byte on tables and run records", "[bench]") {
  const TemporaryFolder tmp("formbench-bench-test");
  const fs::path a = tmp.path() / "a", b = tmp.path() / "b";
  for (const fs::path& d : {a, b}) {
    fs::create_directories(d / "runs");
    for (const char* t : {"tables.csv", "tables.json", "tables.md"}) write_file_atomically(d / t, "same\n");
    write_file_atomically(d / "runs" / "r1.json", "{\"x\": 1}\n");
    write_file_atomically(d / "manifest.json", d.filename().string());  // differs by design, ignored
  }
  CHECK(first_output_difference(a, b).empty());
  write_file_atomically(b / "runs" / "r1.json", "{\"x\": 2}\n");
  CHECK(first_output_difference(a, b) == "runs/r1.json");
  write_file_atomically(b / "runs" / "r1.json", "{\"x\": 1}\n");
  write_file_atomically(b / "tables.md", "other\n");
  CHECK(first_output_difference(a, b) == "tables.md");
  write_file_atomically(b / "tables.md", "same\n");
  write_file_atomically(b / "runs" / "r2.json", "{}\n");
  CHECK(!first_output_difference(a, b).empty());
  fs::path kept;
  {
    const TemporaryFolder other("formbench-bench-test");
    kept = other.path();
    CHECK(fs::is_directory(kept));
  }
  CHECK(!fs::exists(kept));
}

TEST_CASE("bench options pick the sizes and reject unknown sections", "[bench]") {
  BenchOptions o;
  CHECK(make_bench_plan(o).repeats == 5);
  CHECK(make_bench_plan(o).experiment_config == "configs/paper.yaml");
  CHECK(make_bench_plan(o).sections == known_bench_sections());
  o.quick = true;
  CHECK(make_bench_plan(o).repeats == 3);
  CHECK(make_bench_plan(o).experiment_config == "configs/smoke.yaml");
  o.repeats = 7;
  CHECK(make_bench_plan(o).repeats == 7);
  o.sections = {"planner", "certifcate"};
  CHECK_THROWS_WITH(make_bench_plan(o), Catch::Contains("certifcate"));
  o.sections = {};
  o.repeats = -1;
  CHECK_THROWS_AS(make_bench_plan(o), std::invalid_argument);
  CHECK(find_repository_root(fs::path(FORMBENCH_SOURCE_DIR) / "configs" / "methods") == fs::path(FORMBENCH_SOURCE_DIR));
}
