#include "formbench/costs/gaussian_sums.hpp"

#include <algorithm>
#include <cassert>

#include "formbench/costs/lane_exp.hpp"

namespace formbench {
namespace {
// e with the lanes outside [from, to) set to 0: terms of the padding, or of pairs counted
// elsewhere, then add exactly nothing (0 times a finite r is 0), whatever zeta is.
[[gnu::always_inline]] inline Double4 lanes_between(Double4 e, Eigen::Index from, Eigen::Index to) {
  const Int4 lane{0, 1, 2, 3};
  return (Double4)((Int4)e & ((lane >= static_cast<std::int64_t>(from)) & (lane < static_cast<std::int64_t>(to))));
}
}  // namespace

void GaussianSums::load(const Eigen::Ref<const Eigen::Matrix2Xd>& x, bool with_gradient) {
  const auto m = static_cast<std::size_t>(x.cols());
  // Blocks of four from agent 0: up to three lanes of padding after the last agent.
  const std::size_t padded = m + kLanes;
  if (xs_.size() < padded) {
    xs_.resize(padded);
    ys_.resize(padded);
    gx_.resize(padded);
    gy_.resize(padded);
    ax_.resize(kLanes * m);
    ay_.resize(kLanes * m);
  }
  for (std::size_t i = 0; i < m; ++i) {
    xs_[i] = x(0, static_cast<Eigen::Index>(i));
    ys_[i] = x(1, static_cast<Eigen::Index>(i));
  }
  for (std::size_t i = m; i < padded; ++i) xs_[i] = ys_[i] = 0.0;
  if (with_gradient) {
    std::fill(ax_.begin(), ax_.begin() + static_cast<std::ptrdiff_t>(kLanes * m), 0.0);
    std::fill(ay_.begin(), ay_.begin() + static_cast<std::ptrdiff_t>(kLanes * m), 0.0);
  }
}

void GaussianSums::write_gradient(Eigen::Ref<Eigen::Matrix2Xd>& grad) const {
  assert(grad.rows() == 2 && static_cast<std::size_t>(grad.cols()) + kLanes <= gx_.size());
  for (Eigen::Index i = 0; i < grad.cols(); ++i) {
    grad(0, i) = gx_[static_cast<std::size_t>(i)];
    grad(1, i) = gy_[static_cast<std::size_t>(i)];
  }
}

namespace {

// The kernels are compiled twice (the wrappers below): for AVX2, where a Double4 is one
// register, and for the baseline x86-64 target, where it is two. No FMA in either, so both give
// the same bits (tests/costs/gaussian_sums_test.cpp compares them).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define FORMBENCH_AVX2_LANES 1
#else
#define FORMBENCH_AVX2_LANES 0
#endif

// factor * sum_{i < k} exp(-zeta |x_i - x_k|^2), in blocks of four agents k (one lane each)
// against every agent i before them and then the pairs inside the block. The gradient goes to
// the block's lanes in registers and to i's lane accumulators (4 doubles per agent in ax, ay,
// summed at the end), so no store is re-read while it is in flight.
[[gnu::always_inline]] inline double pair_sum(const double* xs, const double* ys, double* gx,
                                               double* gy, double* ax, double* ay, Eigen::Index m,
                                               double zeta, double factor, bool with_gradient) {
  const Double4 minus_zeta = splat4(-zeta);
  // d/dx_i of factor exp(-zeta |x_i - x_k|^2) is slope e r with r = x_i - x_k; x_k gets -slope e r.
  const Double4 slope = splat4(-2.0 * zeta * factor);
  Double4 total = splat4(0.0);
  // Always inlined, as every helper taking a Double4: compiled on its own it would get the
  // baseline target, whose Double4 ABI differs from the AVX2 clone's.
  auto pair_term = [&](Eigen::Index i, Double4 xk, Double4 yk, Double4* gxk, Double4* gyk,
                       Eigen::Index valid_from, Eigen::Index valid_to) __attribute__((always_inline)) {
    const Double4 rx = splat4(xs[i]) - xk;
    const Double4 ry = splat4(ys[i]) - yk;
    Double4 e = exp4(minus_zeta * (rx * rx + ry * ry));
    if (valid_from > 0 || valid_to < kLanes) e = lanes_between(e, valid_from, valid_to);
    total += e;
    if (with_gradient) {
      const Double4 c = slope * e;
      const Double4 dx = c * rx, dy = c * ry;
      store4(ax + kLanes * i, load4(ax + kLanes * i) + dx);
      store4(ay + kLanes * i, load4(ay + kLanes * i) + dy);
      *gxk -= dx;
      *gyk -= dy;
    }
  };
  for (Eigen::Index block = 0; block < m; block += kLanes) {
    const Double4 xk = load4(xs + block), yk = load4(ys + block);
    const Eigen::Index valid = std::min<Eigen::Index>(kLanes, m - block);  // lanes that are agents
    Double4 gxk = splat4(0.0), gyk = splat4(0.0);
    for (Eigen::Index i = 0; i < block; ++i) pair_term(i, xk, yk, &gxk, &gyk, 0, valid);
    // Inside the block: agent block + a with the lanes after it.
    for (Eigen::Index a = 0; a + 1 < valid; ++a) pair_term(block + a, xk, yk, &gxk, &gyk, a + 1, valid);
    if (with_gradient) {
      store4(gx + block, gxk);
      store4(gy + block, gyk);
    }
  }
  if (with_gradient) {
    for (Eigen::Index i = 0; i < m; ++i) {
      gx[i] += sum4(load4(ax + kLanes * i));
      gy[i] += sum4(load4(ay + kLanes * i));
    }
  }
  return factor * sum4(total);
}

// sum_i sum_j exp(-zeta |x_i - q_j|^2), four agents at a time against every entity, their
// gradient in registers.
[[gnu::always_inline]] inline double entity_sum(const double* xs, const double* ys, double* gx,
                                                 double* gy, Eigen::Index m, const Vec2* entities,
                                                 std::size_t count, double zeta, bool with_gradient) {
  const Double4 minus_zeta = splat4(-zeta);
  const Double4 slope = splat4(-2.0 * zeta);
  Double4 sum = splat4(0.0);
  for (Eigen::Index block = 0; block < m; block += kLanes) {
    const Double4 xi = load4(xs + block), yi = load4(ys + block);
    const Eigen::Index valid = std::min<Eigen::Index>(kLanes, m - block);
    Double4 gxi = splat4(0.0), gyi = splat4(0.0);
    for (std::size_t j = 0; j < count; ++j) {
      const Double4 rx = xi - splat4(entities[j].x());
      const Double4 ry = yi - splat4(entities[j].y());
      Double4 e = exp4(minus_zeta * (rx * rx + ry * ry));
      if (valid < kLanes) e = lanes_between(e, 0, valid);
      sum += e;
      if (with_gradient) {
        const Double4 c = slope * e;
        gxi += c * rx;
        gyi += c * ry;
      }
    }
    if (with_gradient) {
      store4(gx + block, gxi);
      store4(gy + block, gyi);
    }
  }
  return sum4(sum);
}

#define FORMBENCH_PAIR_ARGS                                                                        \
  const double *xs, const double *ys, double *gx, double *gy, double *ax, double *ay,             \
      Eigen::Index m, double zeta, double factor, bool with_gradient
#define FORMBENCH_ENTITY_ARGS                                                                      \
  const double *xs, const double *ys, double *gx, double *gy, Eigen::Index m,                     \
      const Vec2 *entities, std::size_t count, double zeta, bool with_gradient

double pair_sum_baseline(FORMBENCH_PAIR_ARGS) {
  return pair_sum(xs, ys, gx, gy, ax, ay, m, zeta, factor, with_gradient);
}
double entity_sum_baseline(FORMBENCH_ENTITY_ARGS) {
  return entity_sum(xs, ys, gx, gy, m, entities, count, zeta, with_gradient);
}
#if FORMBENCH_AVX2_LANES
__attribute__((target("avx2"))) double pair_sum_avx2(FORMBENCH_PAIR_ARGS) {
  return pair_sum(xs, ys, gx, gy, ax, ay, m, zeta, factor, with_gradient);
}
__attribute__((target("avx2"))) double entity_sum_avx2(FORMBENCH_ENTITY_ARGS) {
  return entity_sum(xs, ys, gx, gy, m, entities, count, zeta, with_gradient);
}
#endif
#undef FORMBENCH_PAIR_ARGS
#undef FORMBENCH_ENTITY_ARGS

}  // namespace

bool GaussianSums::avx2_available() {
#if FORMBENCH_AVX2_LANES
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

GaussianSums::GaussianSums(LaneInstructions instructions)
    : avx2_(instructions == LaneInstructions::best_available && avx2_available()) {}

double GaussianSums::agent_pairs(const Eigen::Ref<const Eigen::Matrix2Xd>& x, double zeta,
                                 double factor, Eigen::Ref<Eigen::Matrix2Xd>* grad) {
  load(x, grad != nullptr);
  auto* sum = pair_sum_baseline;
#if FORMBENCH_AVX2_LANES
  if (avx2_) sum = pair_sum_avx2;
#endif
  const double total = sum(xs_.data(), ys_.data(), gx_.data(), gy_.data(), ax_.data(), ay_.data(),
                           x.cols(), zeta, factor, grad != nullptr);
  if (grad != nullptr) write_gradient(*grad);
  return total;
}

double GaussianSums::agent_entities(const Eigen::Ref<const Eigen::Matrix2Xd>& x,
                                    std::span<const Vec2> entities, double zeta,
                                    Eigen::Ref<Eigen::Matrix2Xd>* grad) {
  load(x, grad != nullptr);
  auto* sum = entity_sum_baseline;
#if FORMBENCH_AVX2_LANES
  if (avx2_) sum = entity_sum_avx2;
#endif
  const double total = sum(xs_.data(), ys_.data(), gx_.data(), gy_.data(), x.cols(),
                           entities.data(), entities.size(), zeta, grad != nullptr);
  if (grad != nullptr) write_gradient(*grad);
  return total;
}

}  // namespace formbench
