#include "formbench/costs/cost_context.hpp"

namespace formbench {

CostContext make_cost_context(const Scene& scene, const Vec2& payload) {
  CostContext context;
  context.payload = payload;
  context.threats = &scene.threats;
  context.obstacles = &scene.obstacles;
  return context;
}

}  // namespace formbench
