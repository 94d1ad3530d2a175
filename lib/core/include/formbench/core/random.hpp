#pragma once
// Rng: the one random source of a run. mt19937_64 is fully specified by the standard, and the
// distributions below are written here (not std::*_distribution, whose output is
// implementation-defined), so a seed gives the same draws on every platform and compiler.
#include <cstdint>
#include <random>
#include <string_view>
#include <initializer_list>

namespace formbench {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// Uniform on [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Standard normal (Box-Muller, one value per call: simple and stateless beyond the engine).
  double normal();
  /// Uniform integer in [0, n).
  std::uint64_t below(std::uint64_t n);
  std::uint64_t next_u64() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

/// A 64-bit seed from a master seed and labels (FNV-1a over the labels, then splitmix64), so a
/// run's seed depends on what it is, never on when or where it is scheduled.
std::uint64_t derive_seed(std::uint64_t master, std::initializer_list<std::string_view> labels);

}  // namespace formbench
