#include "formbench/core/checksum.hpp"

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/sha256.hpp"

namespace formbench {
namespace {

constexpr const char* kPrefix = "sha256:";

/// The checksum of `object` without its checksum field.
std::string checksum_of(nlohmann::json object) {
  object.erase(kChecksumField);
  return kPrefix + sha256_hex(object.dump());
}

}  // namespace

nlohmann::json with_checksum(nlohmann::json object) {
  object[kChecksumField] = checksum_of(object);
  return object;
}

CheckedJson check_json_text(std::string text) {
  CheckedJson r;
  r.text = std::move(text);
  r.value = nlohmann::json::parse(r.text, nullptr, /*allow_exceptions=*/false);
  if (r.value.is_discarded() || !r.value.is_object()) {
    r.state = CheckedJson::State::kUnparsable;
    r.problem = r.value.is_discarded() ? "is not valid JSON (cut short, or a byte changed)" : "is not a JSON object";
    r.value = nullptr;
    return r;
  }
  const auto field = r.value.find(kChecksumField);
  if (field == r.value.end()) {
    r.state = CheckedJson::State::kUnchecked;
    return r;
  }
  if (!field->is_string()) {
    r.state = CheckedJson::State::kMismatch;
    r.problem = "its checksum field is not a string";
    return r;
  }
  const std::string expected = checksum_of(r.value);
  if (field->get<std::string>() != expected) {
    r.state = CheckedJson::State::kMismatch;
    r.problem = "does not match its checksum: its content changed after formbench wrote it";
    return r;
  }
  r.state = CheckedJson::State::kValid;
  return r;
}

CheckedJson read_checked_json(const std::filesystem::path& file) {
  std::optional<std::string> text = read_file_if_exists(file);
  if (!text) return CheckedJson{};
  return check_json_text(std::move(*text));
}

}  // namespace formbench
