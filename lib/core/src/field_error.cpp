#include "formbench/core/field_error.hpp"

#include <utility>

namespace formbench {
namespace {
std::string message(const std::vector<std::string>& keys, const std::string& reason, bool one_key) {
  return one_key && !keys.front().empty() ? keys.front() + " " + reason : reason;
}
}  // namespace

FieldError::FieldError(std::vector<std::string> keys, std::string reason, bool one_key)
    : std::invalid_argument(message(keys, reason, one_key)),
      keys_(std::move(keys)),
      reason_(std::move(reason)),
      one_key_(one_key) {}

FieldError::FieldError(std::string key, std::string reason)
    : FieldError(std::vector<std::string>{std::move(key)}, std::move(reason), true) {}

FieldError::FieldError(std::vector<std::string> keys, std::string sentence)
    : FieldError(std::move(keys), std::move(sentence), false) {}

FieldError FieldError::within(const std::string& prefix) const {
  std::vector<std::string> keys;
  for (const std::string& k : keys_) keys.push_back(k.empty() ? prefix : k.front() == '[' ? prefix + k : prefix + "." + k);
  return FieldError(std::move(keys), reason_, one_key_);
}

void check_range(std::string_view key, double value, const ValueRange& range) {
  if (!range.contains(value)) throw FieldError(std::string(key), range.violation(value));
}

}  // namespace formbench
