#include "certificate_stage.hpp"

#include <stdexcept>

namespace formbench {

CertificateStage::CertificateStage(const CertificateSettings& settings, const FaultInjection& faults,
                                   const Scene& scene)
    : settings_(settings), faults_(faults) {
  if (!settings.enabled) return;
  certificate_.emplace(settings.certificate, scene.arena);
  if (settings.obstacle_rows) obstacles_ = scene.obstacles;
  certified_.resize(2, scene.num_robots());
}

void CertificateStage::apply(int step, const Eigen::Matrix2Xd& lookahead, Eigen::Matrix2Xd& si) {
  if (!certificate_) return;
  if (step == faults_.infeasible_certificate_at_step) {
    // Two robots on the same spot: the pair row is 0 <= gamma h^3 < 0, which nothing satisfies.
    broken_ = lookahead;
    broken_.col(1) = broken_.col(0);
    certificate_->apply(broken_, si, obstacles_, certified_);
  } else {
    certificate_->apply(lookahead, si, obstacles_, certified_);
  }
  if (certificate_->last_status() != CertificateStatus::kOptimal && settings_.fail_on_infeasible)
    throw std::runtime_error(std::string("barrier certificate QP ") + to_string(certificate_->last_status()) +
                             " at step " + std::to_string(step));
  si = certified_;
}

std::optional<CertificateSummary> CertificateStage::summary() const {
  if (!certificate_) return std::nullopt;
  return CertificateSummary{certificate_->calls(), certificate_->infeasible_count(),
                            certificate_->iteration_limit_count()};
}

}  // namespace formbench
