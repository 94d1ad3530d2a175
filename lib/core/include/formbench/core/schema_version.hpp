#pragma once
// SchemaVersion: the `schema` field of every JSON file formbench stores, "formbench.<kind>/<major>"
// or "formbench.<kind>/<major>.<minor>" (minor 0 is written without ".0", as every file before
// minor versions was). A minor version only adds what an older reader may ignore, so a reader
// takes any minor of its major; a newer major is refused, naming the file (docs/results.md).
#include <optional>
#include <string>
#include <string_view>

namespace formbench {

struct SchemaVersion {
  std::string_view name;  ///< "formbench.run"
  int major = 1;
  int minor = 0;
  /// "formbench.run/1", "formbench.manifest/1.1".
  std::string text() const;
};

/// `text` parsed ("formbench.run/1" -> {formbench.run, 1, 0}); nullopt when it is not of that form.
struct ParsedSchema {
  std::string name;
  int major = 0, minor = 0;
};
std::optional<ParsedSchema> parse_schema(std::string_view text);

/// Why a file whose schema field holds `text` cannot be read as `readable` (another kind, a newer
/// major, not a schema at all), or "" when it can (any minor of readable's major, or an older
/// major that `oldest_major` still reads).
std::string schema_problem(std::string_view text, const SchemaVersion& readable, int oldest_major);

}  // namespace formbench
