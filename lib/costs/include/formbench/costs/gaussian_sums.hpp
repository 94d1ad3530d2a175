#pragma once
// GaussianSums: sums of exp(-zeta |a - b|^2) over every agent pair or every (agent, entity) pair,
// with their gradients in the agents' positions, four pairs at a time (lane_exp.hpp). The
// obstacle, agent_avoidance and payload_avoidance bases use them with the neighbour kind "all"
// from kGaussianLanesMinAgents agents on (basis_functions.cpp), where these sums are most of an
// FP-AW step (docs/performance.md, "Large teams").
//
// They compute the same function as the pair-by-pair loops with std::exp; only the rounding
// differs (exp4's, lane_exp.hpp, and the order in which the terms are added):
// tests/costs/gaussian_sums_test.cpp bounds the difference on random teams of 5 to 50 agents.
#include <span>
#include <vector>

#include <Eigen/Core>

#include "formbench/scene/scene.hpp"

namespace formbench {

/// From this many agents on, the Gaussian bases sum with GaussianSums. Below it (the paper's
/// team of 4) they keep the pair-by-pair loops, so the paper's results stay bit for bit. A
/// build configured with -DFORMBENCH_GAUSSIAN_LANES_MIN_AGENTS=51 uses the loops up to 50
/// agents: the comparison of docs/performance.md ("Large teams").
#ifndef FORMBENCH_GAUSSIAN_LANES_MIN_AGENTS
#define FORMBENCH_GAUSSIAN_LANES_MIN_AGENTS 5
#endif
inline constexpr int kGaussianLanesMinAgents = FORMBENCH_GAUSSIAN_LANES_MIN_AGENTS;

/// Which compiled kernels GaussianSums runs. Both give the same bits; best_available takes AVX2
/// where the CPU has it.
enum class LaneInstructions { best_available, baseline };

class GaussianSums {
 public:
  explicit GaussianSums(LaneInstructions instructions = LaneInstructions::best_available);
  /// Whether this build and CPU run the AVX2 kernels.
  static bool avx2_available();
  bool uses_avx2() const { return avx2_; }

  /// factor * sum_{i < k} exp(-zeta |x_i - x_k|^2) over the columns of x (2 x M). When grad is
  /// not null, its gradient (2 x M, sized by the caller) is written into *grad.
  double agent_pairs(const Eigen::Ref<const Eigen::Matrix2Xd>& x, double zeta, double factor,
                     Eigen::Ref<Eigen::Matrix2Xd>* grad);
  /// sum_i sum_j exp(-zeta |x_i - q_j|^2) over the agents x_i and the entities q_j; gradient as
  /// above.
  double agent_entities(const Eigen::Ref<const Eigen::Matrix2Xd>& x, std::span<const Vec2> entities,
                        double zeta, Eigen::Ref<Eigen::Matrix2Xd>* grad);

 private:
  // The agents' coordinates and gradient in separate arrays (one lane per agent), padded by four
  // entries whose terms are masked to 0, and four lane accumulators per agent (ax_, ay_) for the
  // pair sums. Allocates only when the team is larger than every earlier one.
  void load(const Eigen::Ref<const Eigen::Matrix2Xd>& x, bool with_gradient);
  void write_gradient(Eigen::Ref<Eigen::Matrix2Xd>& grad) const;

  bool avx2_;
  std::vector<double> xs_, ys_, gx_, gy_, ax_, ay_;
};

}  // namespace formbench
