#pragma once
// FS and AF (paper Table "Components"): formation systems without planning. FS keeps a fixed box
// around the leader with the Lyapunov formation controller; AF runs affine formation control
// (Zhao 2018) with the box as nominal configuration. Both then pass every robot's SI velocity
// through the barrier certificate (pairs, walls, obstacles) on the look-ahead points.
#include <optional>

#include "formbench/control/affine_formation_controller.hpp"
#include "formbench/control/box_shape.hpp"
#include "formbench/control/lyapunov_formation_controller.hpp"
#include "formbench/methods/formation_method.hpp"
#include "formbench/methods/method_parameters.hpp"
#include "formbench/scene/scene.hpp"
#include "formbench/sim/barrier_certificate.hpp"
#include "formbench/sim/robotarium_constants.hpp"

namespace formbench {

class ShapeMethod : public FormationMethod {
 public:
  enum class Kind { kFixedShape, kAffine };
  ShapeMethod(Kind kind, const MethodParameters& params, const Scene& scene,
              const RobotariumConstants& constants);
  void step(const MethodStepInput& input, Eigen::Matrix2Xd& si) override;
  const MethodTraceValues& trace_values() const override { return trace_; }
  nlohmann::json summary() const override;

 private:
  Kind kind_;
  const MethodParameters& params_;
  const Scene& scene_;
  double dt_s_;
  BoxShape box_;
  std::optional<LyapunovFormationController> lyapunov_;
  std::optional<AffineFormationController> affine_;
  std::optional<BarrierCertificate> certificate_;
  Eigen::Matrix2Xd look_agents_, slots_, u_, certified_;
  std::vector<Vec2> obstacles_;
  double previous_heading_ = 0.0;
  double formation_error_sum_ = 0.0;
  long steps_ = 0;
  MethodTraceValues trace_;
};

}  // namespace formbench
