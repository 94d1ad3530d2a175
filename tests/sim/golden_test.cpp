// Golden vectors computed with the Robotarium v1 Python simulator itself (tests/golden/robotarium,
// or $FORMBENCH_GOLDEN_DIR). Every *.json there is read and dispatched on the keys of its cases;
// an unknown file, a missing folder or an empty one fails.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <set>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "formbench/sim/barrier_certificate.hpp"
#include "formbench/sim/lookahead.hpp"
#include "formbench/sim/si_position_controller.hpp"
#include "formbench/sim/unicycle.hpp"

namespace formbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
constexpr double kTolerance = 1e-6;

fs::path golden_dir() {
  if (const char* env = std::getenv("FORMBENCH_GOLDEN_DIR"); env != nullptr && *env != '\0')
    return fs::path(env);
  return fs::path(FORMBENCH_SOURCE_DIR) / "tests" / "golden" / "robotarium";
}

// "one [x, y, ...] row per robot" -> one column per robot.
Eigen::MatrixXd columns(const json& rows, int expected_width) {
  const int n = static_cast<int>(rows.size());
  Eigen::MatrixXd m(expected_width, n);
  for (int i = 0; i < n; ++i) {
    REQUIRE(static_cast<int>(rows[i].size()) == expected_width);
    for (int k = 0; k < expected_width; ++k) m(k, i) = rows[i][k].get<double>();
  }
  return m;
}

/// Each (member, key) of `config` against the file's `params`: the file holds v1's parameters and
/// formbench's defaults must be exactly these. The file's value is then used, so that a mismatch
/// is reported once and the cases still compare against v1.
template <class Config>
void check_defaults_are_v1(Config& config, const json& params,
                           std::initializer_list<std::pair<double Config::*, const char*>> fields) {
  for (const auto& [member, key] : fields) {
    INFO(key);
    const json& value = params.at(key);
    const double v1 = value.get<double>();
    CHECK(config.*member == v1);
    config.*member = v1;
  }
}

double wrapped_difference(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi)); }

double check_barrier_certificate(const json& doc) {
  const json& p = doc.at("params");
  BarrierCertificateConfig cfg;
  check_defaults_are_v1(cfg, p,
                        {{&BarrierCertificateConfig::barrier_gain, "barrier_gain"},
                         {&BarrierCertificateConfig::safety_radius_m, "safety_radius"},
                         {&BarrierCertificateConfig::magnitude_limit_m_s, "magnitude_limit"},
                         {&BarrierCertificateConfig::boundary_gain_factor, "boundary_gain_factor"}});
  const json& b = p.at("boundary");
  Arena arena{b[0].get<double>(), b[1].get<double>(), b[2].get<double>(), b[3].get<double>()};
  CHECK(arena.x_min == Arena{}.x_min);
  CHECK(arena.y_max == Arena{}.y_max);
  BarrierCertificate certificate(cfg, arena);
  double max_diff = 0.0;
  Eigen::Matrix2Xd certified;
  for (const json& c : doc.at("cases")) {
    const Eigen::Matrix2Xd positions = columns(c.at("positions"), 2);
    const Eigen::Matrix2Xd nominal = columns(c.at("nominal"), 2);
    const Eigen::Matrix2Xd expected = columns(c.at("certified"), 2);
    const CertificateStatus status = certificate.apply(positions, nominal, {}, certified);
    REQUIRE(status == CertificateStatus::kOptimal);
    max_diff = std::max(max_diff, (certified - expected).cwiseAbs().maxCoeff());
  }
  return max_diff;
}

double check_si_to_uni_mapping(const json& doc) {
  const double d = doc.at("params").at("projection_distance").get<double>();
  const double limit = doc.at("params").at("angular_velocity_limit").get<double>();
  CHECK(d == RobotariumConstants{}.projection_distance_m);
  CHECK(limit == RobotariumConstants{}.angular_velocity_limit_rad_s);
  double max_diff = 0.0;
  Eigen::Matrix2Xd vw, points;
  for (const json& c : doc.at("cases")) {
    const Eigen::Matrix3Xd poses = columns(c.at("poses"), 3);
    const Eigen::Matrix2Xd si = columns(c.at("si_velocities"), 2);
    si_to_unicycle(poses, si, d, limit, vw);
    max_diff = std::max(max_diff, (vw - columns(c.at("unicycle_velocities"), 2)).cwiseAbs().maxCoeff());
    lookahead_points(poses, d, points);
    max_diff = std::max(max_diff, (points - columns(c.at("lookahead_points"), 2)).cwiseAbs().maxCoeff());
  }
  return max_diff;
}

double check_unicycle_step(const json& doc) {
  const json& p = doc.at("params");
  RobotariumConstants constants;
  check_defaults_are_v1(constants, p,
                        {{&RobotariumConstants::dt_s, "dt"},
                         {&RobotariumConstants::wheel_radius_m, "wheel_radius"},
                         {&RobotariumConstants::base_length_m, "base_length"},
                         {&RobotariumConstants::max_wheel_speed_rad_s, "max_wheel_speed"}});
  double max_diff = 0.0;
  for (const json& c : doc.at("cases")) {
    Eigen::Matrix3Xd poses = columns(c.at("poses"), 3);
    const Eigen::Matrix3Xd expected = columns(c.at("next_poses"), 3);
    step_unicycles(poses, columns(c.at("commands"), 2), constants);
    for (Eigen::Index i = 0; i < poses.cols(); ++i) {
      max_diff = std::max(max_diff, (poses.col(i).head<2>() - expected.col(i).head<2>()).cwiseAbs().maxCoeff());
      max_diff = std::max(max_diff, wrapped_difference(poses(2, i), expected(2, i)));
      CHECK(std::abs(poses(2, i)) <= std::numbers::pi);
    }
  }
  return max_diff;
}

double check_si_position_controller(const json& doc) {
  const double gain = doc.at("params").at("gain").get<double>();
  const double limit = doc.at("params").at("magnitude_limit").get<double>();
  double max_diff = 0.0;
  Eigen::Matrix2Xd u;
  for (const json& c : doc.at("cases")) {
    si_position_controller(columns(c.at("positions"), 2), columns(c.at("goals"), 2), gain, limit, u);
    max_diff = std::max(max_diff, (u - columns(c.at("velocities"), 2)).cwiseAbs().maxCoeff());
  }
  return max_diff;
}

}  // namespace

TEST_CASE("Robotarium v1 golden vectors match to 1e-6", "[sim][golden]") {
  const fs::path dir = golden_dir();
  INFO("golden folder " << dir.string());
  REQUIRE(fs::is_directory(dir));
  std::set<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".json") files.insert(e.path());
  REQUIRE_FALSE(files.empty());
  std::set<std::string> kinds;
  for (const fs::path& file : files) {
    INFO("file " << file.filename().string());
    std::ifstream in(file);
    REQUIRE(in.good());
    const json doc = json::parse(in);
    REQUIRE(doc.contains("cases"));
    REQUIRE_FALSE(doc.at("cases").empty());
    const json& first = doc.at("cases").at(0);
    std::string kind;
    double max_diff = 0.0;
    if (first.contains("certified")) {
      kind = "barrier_certificate_with_boundary";
      max_diff = check_barrier_certificate(doc);
    } else if (first.contains("lookahead_points")) {
      kind = "si_to_uni_mapping";
      max_diff = check_si_to_uni_mapping(doc);
    } else if (first.contains("next_poses")) {
      kind = "unicycle_step";
      max_diff = check_unicycle_step(doc);
    } else if (first.contains("goals")) {
      kind = "si_position_controller";
      max_diff = check_si_position_controller(doc);
    } else {
      FAIL("golden file with unknown content (no handler for its case keys)");
    }
    std::printf("golden %-40s %-34s %4zu cases  max |diff| = %.3e\n", file.filename().string().c_str(),
                kind.c_str(), doc.at("cases").size(), max_diff);
    CHECK(max_diff <= kTolerance);
    kinds.insert(kind);
  }
  // The four kinds the spec provides must all be present.
  CHECK(kinds.size() == 4);
}

}  // namespace formbench
