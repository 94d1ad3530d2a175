#include "formbench/experiment/junit_reports.hpp"

#include <cmath>

#include "formbench/core/join.hpp"

namespace formbench {
namespace {

std::string number(double v) { return std::isfinite(v) ? format_number(v) : "n/a"; }
std::string number(const std::optional<double>& v) { return v ? number(*v) : "n/a"; }

}  // namespace

JUnitSuite comparison_to_junit(const TablesComparison& comparison) {
  JUnitSuite suite{"formbench compare", {}};
  const std::string tolerance = number(comparison.tolerance);
  for (const CellComparison& row : comparison.cells) {
    JUnitCase c{"formbench.compare", row.true_cost + "," + row.environment + "," + row.method, std::nullopt};
    if (!row.moves.empty()) {
      const double allowed = comparison.tolerance * std::max(1.0, std::fabs(row.baseline_relative.value_or(0)));
      JUnitFailure f;
      f.type = row.in_current && row.in_baseline ? "moved" : "missing";
      f.message = c.name + ": " + join(row.moves, "; ") + " (relative cost: current " +
                  number(row.current_relative) + ", baseline " + number(row.baseline_relative) + "; tolerance " +
                  tolerance + ")";
      auto side = [](bool present, const std::optional<double>& relative, int failed) {
        return present ? "relative " + number(relative) + ", failed trials " + std::to_string(failed)
                       : std::string("no such row");
      };
      f.details = f.message + "\ncurrent: " + side(row.in_current, row.current_relative, row.current_failed) +
                  "\nbaseline: " + side(row.in_baseline, row.baseline_relative, row.baseline_failed) +
                  "\nallowed: |current - baseline| <= " + tolerance + " * max(1, |baseline|) = " +
                  number(allowed) + ", and the same failed trials\n";
      c.failure = std::move(f);
    }
    suite.cases.push_back(std::move(c));
  }
  return suite;
}

JUnitSuite claims_to_junit(const ClaimsReport& report) {
  JUnitSuite suite{"formbench claims", {}};
  const std::string level = number(100 * report.bootstrap.level) + "%";
  for (const ClaimResult& r : report.results) {
    const Claim& claim = r.claim;
    JUnitCase c{"formbench.claims", claim.id + ": " + claim.text, std::nullopt};
    if (!r.holds) {
      JUnitFailure f;
      f.type = claim.required ? "required claim" : "claim not required";
      auto interval = [&](const char* name, const ClaimInterval& i) {
        return i.available ? std::string(", ") + level + " " + name + " interval [" + number(i.interval.low) +
                                 ", " + number(i.interval.high) + "]"
                           : std::string();
      };
      f.message = "claim " + claim.id + " fails: value " + number(r.value) + interval("trial-level", r.trials) +
                  interval("environment-level", r.environments) + ", holds if " + claim.rule.describe(-1) +
                  (claim.required ? " (required)" : " (not required)");
      f.details = f.message + "\n";
      c.failure = std::move(f);
    }
    suite.cases.push_back(std::move(c));
  }
  return suite;
}

}  // namespace formbench
