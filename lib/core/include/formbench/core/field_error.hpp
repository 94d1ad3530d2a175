#pragma once
// FieldError: what a config struct's validate() throws. It names the YAML keys the error is about,
// as a config writes them and relative to the struct ("learning_rate", "adam.learning_rate",
// "basis[2].zeta_per_m2"), never a C++ member. A reader turns it into an InputError at the line,
// or the --set override, of one of those keys (YamlReader::fail(const FieldError&)), so no
// message is ever parsed to find its field.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "formbench/core/value_range.hpp"

namespace formbench {

class FieldError : public std::invalid_argument {
 public:
  /// About one key: what() is "<key> <reason>" ("learning_rate must be > 0, got -1").
  FieldError(std::string key, std::string reason);
  /// A check across fields: `sentence` names every key in `keys` ("cutoff_width_m 0.3 must be
  /// below radius_m 0.2"); the reader locates it at the first key a --set override gave, else at
  /// the first the file gives.
  FieldError(std::vector<std::string> keys, std::string sentence);

  const std::vector<std::string>& keys() const { return keys_; }
  /// What follows "field '<path>': " in the InputError.
  const std::string& reason() const { return reason_; }
  /// The same error seen from a struct that holds this one at `prefix` ("adam", "basis[2]").
  FieldError within(const std::string& prefix) const;

 private:
  FieldError(std::vector<std::string> keys, std::string reason, bool one_key);
  std::vector<std::string> keys_;
  std::string reason_;
  bool one_key_;
};

/// Throws FieldError(key, range.violation(value)) when `value` lies outside `range`: the one
/// range check of validate() for the structs without a field list as for those with one.
/// Allocates nothing unless it throws (a hot path may validate its config).
void check_range(std::string_view key, double value, const ValueRange& range);

}  // namespace formbench
