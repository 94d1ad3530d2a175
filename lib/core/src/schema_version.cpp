#include "formbench/core/schema_version.hpp"

#include <charconv>

namespace formbench {

std::string SchemaVersion::text() const {
  std::string out = std::string(name) + "/" + std::to_string(major);
  if (minor != 0) out += "." + std::to_string(minor);
  return out;
}

namespace {
/// A non-negative decimal without sign or leading zeros (but "0"); nullopt otherwise.
std::optional<int> number(std::string_view s) {
  if (s.empty() || s.size() > 6 || (s.size() > 1 && s[0] == '0')) return std::nullopt;
  int v = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (error != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}
}  // namespace

std::optional<ParsedSchema> parse_schema(std::string_view text) {
  const auto slash = text.rfind('/');
  if (slash == std::string_view::npos || slash == 0) return std::nullopt;
  ParsedSchema p;
  p.name = std::string(text.substr(0, slash));
  std::string_view version = text.substr(slash + 1);
  const auto dot = version.find('.');
  const std::optional<int> major = number(version.substr(0, dot));
  if (!major) return std::nullopt;
  p.major = *major;
  if (dot != std::string_view::npos) {
    const std::optional<int> minor = number(version.substr(dot + 1));
    if (!minor) return std::nullopt;
    p.minor = *minor;
  }
  return p;
}

std::string schema_problem(std::string_view text, const SchemaVersion& readable, int oldest_major) {
  const std::optional<ParsedSchema> p = parse_schema(text);
  const std::string wanted = readable.text();
  if (!p) return "'" + std::string(text) + "' is not a schema (expected " + wanted + ")";
  if (p->name != readable.name)
    return "'" + std::string(text) + "' is not the schema of this file (expected " + wanted + ")";
  if (p->major > readable.major)
    return std::string(text) + " is newer than this formbench reads (" + std::string(readable.name) + "/" +
           std::to_string(readable.major) +
           " and its minor versions): the file was written by a newer formbench; read it with that version";
  if (p->major < oldest_major)
    return std::string(text) + " is older than this formbench reads (" + std::string(readable.name) + "/" +
           std::to_string(oldest_major) + " and later)";
  return "";
}

}  // namespace formbench
