#include "formbench/bench/certificate_timing.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

#include "formbench/core/random.hpp"

namespace formbench {
namespace {

constexpr double kStartMarginM = 0.2;    // inside the walls' safety margin and their rows' reach
constexpr double kStartSpacingM = 0.2;   // above the 0.17 m safety radius: a feasible start
constexpr double kGoalReachedM = 0.05;
constexpr double kGainPerS = 1.0;
constexpr double kSpeedLimitMS = 0.2;
constexpr double kDtS = 0.033;
constexpr int kMaxDraws = 1000000;

Vec2 draw_point(const Arena& a, Rng& rng) {
  return {rng.uniform(a.x_min + kStartMarginM, a.x_max - kStartMarginM),
          rng.uniform(a.y_min + kStartMarginM, a.y_max - kStartMarginM)};
}

}  // namespace

CertificateSequence record_certificate_sequence(int robots, int calls, std::uint64_t seed,
                                                const Arena& arena, const std::vector<Vec2>& obstacles,
                                                BarrierCertificateConfig config) {
  if (robots < 2 || calls < 1)
    throw std::invalid_argument("record_certificate_sequence: needs >= 2 robots and >= 1 call, got " +
                                std::to_string(robots) + " and " + std::to_string(calls));
  Rng rng(seed);
  Eigen::Matrix2Xd x(2, robots), goals(2, robots), u(2, robots), certified(2, robots);
  int placed = 0;
  for (int draws = 0; placed < robots; ++draws) {
    if (draws == kMaxDraws)
      throw std::runtime_error("record_certificate_sequence: cannot place " + std::to_string(robots) +
                               " robots " + std::to_string(kStartSpacingM) + " m apart in the arena");
    const Vec2 p = draw_point(arena, rng);
    bool clear = true;
    for (int j = 0; j < placed && clear; ++j) clear = (x.col(j) - p).norm() >= kStartSpacingM;
    for (const Vec2& o : obstacles) clear = clear && (o - p).norm() >= kStartSpacingM;
    if (clear) x.col(placed++) = p;
  }
  for (int i = 0; i < robots; ++i) goals.col(i) = draw_point(arena, rng);

  CertificateSequence s;
  s.config = config;
  s.arena = arena;
  s.obstacles = obstacles;
  s.positions.reserve(static_cast<std::size_t>(calls));
  s.nominal.reserve(static_cast<std::size_t>(calls));
  config.warm_start = true;
  BarrierCertificate certificate(config, arena);
  for (int t = 0; t < calls; ++t) {
    for (int i = 0; i < robots; ++i) {
      if ((goals.col(i) - x.col(i)).norm() < kGoalReachedM) goals.col(i) = draw_point(arena, rng);
      Vec2 v = kGainPerS * (goals.col(i) - x.col(i));
      if (v.norm() > kSpeedLimitMS) v *= kSpeedLimitMS / v.norm();
      u.col(i) = v;
    }
    s.positions.push_back(x);
    s.nominal.push_back(u);
    certificate.apply(x, u, obstacles, certified);
    x += kDtS * certified;
  }
  return s;
}

CertificateReplay replay_certificate(const CertificateSequence& s, bool warm_start) {
  BarrierCertificateConfig config = s.config;
  config.warm_start = warm_start;
  BarrierCertificate certificate(config, s.arena);
  Eigen::Matrix2Xd certified(2, s.robots());
  CertificateReplay r;
  long iterations = 0, active = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int t = 0; t < s.calls(); ++t) {
    const CertificateStatus status = certificate.apply(s.positions[t], s.nominal[t], s.obstacles, certified);
    iterations += certificate.last_iterations();
    if (status == CertificateStatus::kOptimal) active += static_cast<long>(certificate.last_active_rows().size());
    else ++r.not_optimal;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.seconds_per_call = wall_s / s.calls();
  r.mean_iterations = static_cast<double>(iterations) / s.calls();
  const long optimal = s.calls() - r.not_optimal;
  r.mean_active_rows = optimal > 0 ? static_cast<double>(active) / optimal : 0.0;
  r.rows = static_cast<int>(certificate.last_rows().size());
  return r;
}

}  // namespace formbench
