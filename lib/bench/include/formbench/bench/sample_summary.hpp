#pragma once
// SampleSummary: how a repeated measurement is reported. For R samples sorted x_0 <= ... <= x_{R-1},
// the quantile at level q is the linear interpolation at rank q (R - 1) (type 7 of Hyndman and
// Fan, numpy's default): median q = 1/2, quartiles q = 1/4 and 3/4, min and max the extremes.
// With the default R = 5 (or 3) the quartiles are interpolated between few points; min-max is
// the honest spread, and both are reported.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace formbench {

struct SampleSummary {
  std::vector<double> samples;  ///< in measurement order
  double median = 0.0;
  double q1 = 0.0;
  double q3 = 0.0;
  double min = 0.0;
  double max = 0.0;
  int count() const { return static_cast<int>(samples.size()); }
  /// The JSON fields (written by FieldWriter, formbench/core/fields.hpp).
  template <class Archive>
  void serialize(Archive& a) {
    a.field("median", median);
    a.field("q1", q1);
    a.field("q3", q3);
    a.field("min", min);
    a.field("max", max);
    a.field("samples", samples);
  }
};

/// Throws std::invalid_argument when `samples` is empty or holds a non-finite value.
SampleSummary summarize(std::vector<double> samples);

/// The quantile at level q in [0, 1] of non-empty `sorted` (ascending) samples, as above.
double interpolated_quantile(const std::vector<double>& sorted, double q);

/// {"median", "q1", "q3", "min", "max", "samples"}.
nlohmann::json to_json(const SampleSummary& summary);

/// `value` with `decimals` digits after the point ("%.*f"), as the bench prints figures.
std::string format_fixed(double value, int decimals);

}  // namespace formbench
