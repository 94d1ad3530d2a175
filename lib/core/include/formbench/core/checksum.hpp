#pragma once
// Checksummed JSON files: every run record, cache entry and manifest formbench writes carries
//   "checksum": "sha256:<64 hex digits>"
// the SHA-256 (sha256.hpp) of the object's canonical text without that field: nlohmann::json's
// compact dump, whose keys are sorted and whose numbers are written shortest-round-trip, so a
// record parsed back dumps to the same text. read_checked_json is the one reader of such files: a
// file whose checksum fails is never used (docs/results.md, "Checksums").
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace formbench {

inline constexpr const char* kChecksumField = "checksum";

/// `object` with its checksum field set (replaced when present). `object` must be a JSON object.
nlohmann::json with_checksum(nlohmann::json object);

/// A checksummed JSON file as read from disk.
struct CheckedJson {
  enum class State {
    kMissing,     ///< no such file
    kUnparsable,  ///< not JSON, or not a JSON object (cut short, a byte changed where it breaks the syntax)
    kMismatch,    ///< its checksum is not that of its content, or is malformed: changed after it was written
    kUnchecked,   ///< a whole object without a checksum: written by a formbench before checksums
    kValid,       ///< its checksum matches its content
  };
  State state = State::kMissing;
  nlohmann::json value;  ///< the parsed object (kMismatch, kUnchecked, kValid)
  std::string text;      ///< the file's bytes (every state but kMissing)
  std::string problem;   ///< what is wrong, for a message (kUnparsable, kMismatch)
  /// Whether the content may be used: kValid, or kUnchecked (read with a note: docs/results.md).
  bool usable() const { return state == State::kValid || state == State::kUnchecked; }
  /// Whether the file exists but is damaged (kUnparsable or kMismatch).
  bool damaged() const { return state == State::kUnparsable || state == State::kMismatch; }
};

/// Read and check `file`. Throws ReadError (formbench/core/read_error.hpp) when it exists but
/// cannot be read.
CheckedJson read_checked_json(const std::filesystem::path& file);

/// Check text already read (what read_checked_json does after reading).
CheckedJson check_json_text(std::string text);

}  // namespace formbench
