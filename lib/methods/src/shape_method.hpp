#pragma once
// FS and AF (paper Table "Components"): formation systems without planning. FS keeps a fixed box
// around the leader with the Lyapunov formation controller; AF runs affine formation control
// (Zhao 2018) with the box as nominal configuration. Both then pass every robot's SI velocity
// through the barrier certificate (pairs, walls, obstacles) on the look-ahead points.
#include <optional>

#include "certificate_stage.hpp"
#include "formbench/control/affine_formation_controller.hpp"
#include "formbench/control/box_shape.hpp"
#include "formbench/control/lyapunov_formation_controller.hpp"
#include "formbench/methods/formation_method.hpp"
#include "formbench/methods/shape_parameters.hpp"
#include "formbench/scene/scene.hpp"
#include "formbench/sim/robotarium_constants.hpp"

namespace formbench {

class ShapeMethod : public FormationMethod {
 public:
  ShapeMethod(const ShapeParameters& params, const Scene& scene, const RobotariumConstants& constants);
  void step(const MethodStepInput& input, Eigen::Matrix2Xd& si) override;
  const Eigen::Matrix2Xd& desired() const override { return slots_; }
  std::unique_ptr<MethodSummary> summary() const override;

 private:
  const ShapeParameters& params_;
  const Scene& scene_;
  double dt_s_;
  BoxShape box_;
  std::optional<LyapunovFormationController> lyapunov_;
  std::optional<AffineFormationController> affine_;
  CertificateStage certificate_;
  Eigen::Matrix2Xd look_agents_, slots_, u_;
  double previous_heading_ = 0.0;
  double formation_error_sum_ = 0.0;
  double farthest_sum_ = 0.0;
  long steps_ = 0;
};

}  // namespace formbench
