#pragma once
// Text of a self-contained HTML page: escaping, numbers as the page prints them, and images as
// data: URIs (the page loads nothing: docs/results.md, "report.html").
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace formbench {

/// `text` with & < > " ' replaced by entities: safe in element content and quoted attributes.
std::string escape_html(std::string_view text);

/// `v` with `digits` decimals ("2.66"); "n/a" when absent or not finite.
std::string fixed_text(std::optional<double> v, int digits = 2);

/// The number as a sort key for a data-sort attribute: format_number's 9 digits, "" when absent
/// or not finite (the page's sorter puts those last).
std::string sort_key(std::optional<double> v);

/// RFC 4648 base64 of `bytes`.
std::string base64(std::string_view bytes);

/// `data:image/png;base64,...` of a PNG file's bytes; throws InputError naming `file` when the
/// bytes are not a PNG (no signature, no IHDR chunk first, or no IEND chunk last).
std::string png_data_uri(const std::string& bytes, const std::filesystem::path& file);

}  // namespace formbench
