#pragma once
// CertificateStage: the barrier certificate as the last stage of any method's step, configured
// by CertificateSettings, with one policy for every kind: an infeasible (or iteration-limited)
// QP fails the run when fail_on_infeasible is set, else on_infeasible decides the output.
#include <optional>
#include <string>
#include <vector>

#include "formbench/methods/certificate_settings.hpp"
#include "formbench/methods/method_parameters.hpp"
#include "formbench/scene/scene.hpp"
#include "formbench/sim/barrier_certificate.hpp"

namespace formbench {

/// The certificate's counters for a run record (`method_summary.certificate`).
struct CertificateSummary {
  long calls = 0, infeasible = 0, iteration_limit = 0;
  nlohmann::json to_json() const {
    return {{"calls", calls}, {"infeasible", infeasible}, {"iteration_limit", iteration_limit}};
  }
};

class CertificateStage {
 public:
  CertificateStage(const CertificateSettings& settings, const FaultInjection& faults, const Scene& scene);
  /// Replace `si` (2 x N) by its certified version for robots at `lookahead`. Does nothing when
  /// the certificate is disabled. Throws std::runtime_error when the QP is not solved and the
  /// settings say to fail.
  void apply(int step, const Eigen::Matrix2Xd& lookahead, Eigen::Matrix2Xd& si);
  std::optional<CertificateSummary> summary() const;

 private:
  const CertificateSettings& settings_;
  const FaultInjection& faults_;
  std::optional<BarrierCertificate> certificate_;
  std::vector<Vec2> obstacles_;
  Eigen::Matrix2Xd certified_, broken_;
};

}  // namespace formbench
