#pragma once
// Time per call of BarrierCertificate::apply with N robots, on a recorded closed-loop sequence
// so that inputs change slowly, as in a simulation, and warm starts matter as they do there:
//   start: N look-ahead points drawn uniformly in the arena shrunk by 0.2 m, rejected until
//          every pair is >= 0.2 m apart and every point >= 0.2 m from every obstacle (seeded);
//   call t: nominal u_i = k (g_i - x_i) with |u_i| clipped to 0.2 m/s (k = 1 /s), toward a goal
//          g_i drawn uniformly in the same region and redrawn once within 0.05 m of it;
//          certified U = apply(x, u); x <- x + dt U (dt = 0.033 s, the Robotarium step).
// The same recorded (x, u) sequence is then replayed through a fresh certificate with
// warm_start on (previous call's active rows tried first) and off (cold: every call from scratch).
#include <cstdint>
#include <vector>

#include "formbench/scene/scene.hpp"
#include "formbench/sim/barrier_certificate.hpp"

namespace formbench {

struct CertificateSequence {
  BarrierCertificateConfig config;
  Arena arena;
  std::vector<Vec2> obstacles;
  std::vector<Eigen::Matrix2Xd> positions;  ///< per call, 2 x N
  std::vector<Eigen::Matrix2Xd> nominal;    ///< per call, 2 x N
  int robots() const { return positions.empty() ? 0 : static_cast<int>(positions.front().cols()); }
  int calls() const { return static_cast<int>(positions.size()); }
};

/// Record `calls` >= 1 calls with `robots` >= 2 robots as above. Throws std::invalid_argument
/// for bad counts and std::runtime_error when no non-colliding start is found in the arena.
CertificateSequence record_certificate_sequence(int robots, int calls, std::uint64_t seed,
                                                const Arena& arena, const std::vector<Vec2>& obstacles,
                                                BarrierCertificateConfig config = {});

struct CertificateReplay {
  double seconds_per_call = 0.0;
  double mean_iterations = 0.0;   ///< solver iterations (adds + drops) per call
  double mean_active_rows = 0.0;  ///< active rows at the optimum per optimal call
  int rows = 0;                   ///< rows per call (pairs + 4 N walls + N x obstacles)
  long not_optimal = 0;           ///< calls that ended infeasible or at the iteration limit
};

/// Replay the sequence through a fresh certificate (warm_start as given) and time the calls.
CertificateReplay replay_certificate(const CertificateSequence& sequence, bool warm_start);

}  // namespace formbench
