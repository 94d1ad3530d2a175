#pragma once
// ValueRange: the values a numeric config field accepts, declared once with the field in its
// field list (formbench/core/fields.hpp):
//
//   a.field("learning_rate", learning_rate, kPositive);
//   a.field("beta1", beta1, ValueRange::at_least(0).below(1));            // [0, 1)
//   a.field("tau_p", tau_p, ValueRange::between(-1, 1).because("a cosine"));
//
// The reader checks it where the value is read, so the error has the key's line or --set; the
// struct's validate() checks it again for a struct built in code (check_fields). A value inside
// a range is also finite.
#include <limits>
#include <string>

namespace formbench {

struct ValueRange {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_open = true;   ///< low itself is outside
  bool high_open = true;  ///< high itself is outside
  const char* why = nullptr;  ///< a few words the message adds after the range ("a cosine")

  /// [x, inf)
  static constexpr ValueRange at_least(double x) {
    ValueRange r;
    r.low = x;
    r.low_open = false;
    return r;
  }
  /// (x, inf)
  static constexpr ValueRange above(double x) {
    ValueRange r;
    r.low = x;
    return r;
  }
  /// [lo, hi]
  static constexpr ValueRange between(double lo, double hi) { return at_least(lo).at_most(hi); }
  /// This range cut at hi, hi included.
  constexpr ValueRange at_most(double x) const {
    ValueRange r = *this;
    r.high = x;
    r.high_open = false;
    return r;
  }
  /// This range cut below hi.
  constexpr ValueRange below(double x) const {
    ValueRange r = *this;
    r.high = x;
    r.high_open = true;
    return r;
  }
  constexpr ValueRange because(const char* reason) const {
    ValueRange r = *this;
    r.why = reason;
    return r;
  }

  bool has_low() const;   ///< a finite lower bound
  bool has_high() const;  ///< a finite upper bound
  bool contains(double value) const;
  /// "> 0", ">= 1", "<= 3", "in [0, 1)"; "" for the whole line.
  std::string describe() const;
  /// What an error says of `value` outside the range: "must be > 0, got -1",
  /// "must lie in [-1, 1] (a cosine), got 2".
  std::string violation(double value) const;
};

inline constexpr ValueRange kPositive = ValueRange::above(0);
inline constexpr ValueRange kNonNegative = ValueRange::at_least(0);

/// The shortest text that reads back as exactly `value` ("0.1", "-1", "5e-324", "inf").
std::string format_value(double value);

}  // namespace formbench
