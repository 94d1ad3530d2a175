// A test-only method kind, to show what adding one costs: this file and its registration line.
// follow: every agent copies a fraction of the leader's velocity, so the formation translates
// with the leader (YAML section `follow: {speed_fraction: ...}`).
#include <memory>
#include <stdexcept>

#include "formbench/core/fields.hpp"
#include "formbench/methods/method_registry.hpp"

namespace {
using namespace formbench;

struct FollowParameters : MethodParameters {
  double speed_fraction = 1.0;
  void validate() const {
    if (!(speed_fraction >= 0.0 && speed_fraction <= 1.0))
      throw std::invalid_argument("speed_fraction must lie in [0, 1], got " + std::to_string(speed_fraction));
  }
  template <class Archive>
  void serialize(Archive& a) {
    a.field("speed_fraction", speed_fraction);
  }
};

/// The kind's one section, `follow`.
struct FollowSection : FollowParameters {
  template <class Archive>
  void serialize(Archive& a) {
    a.field("follow", static_cast<FollowParameters&>(*this));
  }
};

struct FollowSummary final : MethodSummary {
  long steps = 0;
  nlohmann::json to_json() const override { return {{"steps", steps}}; }
  std::string brief() const override { return "followed for " + std::to_string(steps) + " steps"; }
};

class FollowMethod final : public FormationMethod {
 public:
  FollowMethod(const FollowParameters& p, int agents) : p_(p) { desired_.resize(2, agents); }
  void step(const MethodStepInput& in, Eigen::Matrix2Xd& si) override {
    desired_ = in.poses->block(0, 1, 2, desired_.cols());
    for (Eigen::Index j = 1; j < si.cols(); ++j) si.col(j) = p_.speed_fraction * in.leader_velocity;
    ++steps_;
  }
  const Eigen::Matrix2Xd& desired() const override { return desired_; }
  std::vector<std::string> trace_columns() const override { return {"speed_fraction"}; }
  void trace_values(std::span<double> out) const override { out[0] = p_.speed_fraction; }
  std::unique_ptr<MethodSummary> summary() const override {
    auto s = std::make_unique<FollowSummary>();
    s->steps = steps_;
    return s;
  }

 private:
  const FollowParameters& p_;
  Eigen::Matrix2Xd desired_;
  long steps_ = 0;
};

const bool follow_registered = register_method_kind(
    {"follow", "test-only: agents copy the leader's velocity", false,
     [](YamlReader& r) -> std::shared_ptr<MethodParameters> { return read_method_parameters<FollowSection>(r); },
     [](const MethodParameters& p, const MethodContext& c) -> std::unique_ptr<FormationMethod> {
       return std::make_unique<FollowMethod>(dynamic_cast<const FollowParameters&>(p), c.scene.num_agents());
     },
     &write_method_parameters<FollowSection>});

}  // namespace
