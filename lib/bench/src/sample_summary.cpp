#include "formbench/bench/sample_summary.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "formbench/core/fields.hpp"
#include "formbench/core/printf_text.hpp"

namespace formbench {

double interpolated_quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) throw std::invalid_argument("interpolated_quantile: no samples");
  if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("interpolated_quantile: q must be in [0, 1]");
  const double rank = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = rank - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

SampleSummary summarize(std::vector<double> samples) {
  if (samples.empty()) throw std::invalid_argument("summarize: no samples");
  for (double x : samples)
    if (!std::isfinite(x)) throw std::invalid_argument("summarize: a sample is not finite");
  SampleSummary s;
  s.samples = samples;
  std::sort(samples.begin(), samples.end());
  s.min = samples.front();
  s.max = samples.back();
  s.median = interpolated_quantile(samples, 0.5);
  s.q1 = interpolated_quantile(samples, 0.25);
  s.q3 = interpolated_quantile(samples, 0.75);
  return s;
}

nlohmann::json to_json(const SampleSummary& s) { return FieldWriter::to_json_fields(s); }

std::string format_fixed(double value, int decimals) {
  return printf_text("%.*f", decimals, value);
}

}  // namespace formbench
