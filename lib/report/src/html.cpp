#include "formbench/report/html.hpp"

#include <cmath>

#include "formbench/core/input_error.hpp"
#include "formbench/core/printf_text.hpp"
#include "formbench/experiment/tables.hpp"

namespace formbench {

std::string escape_html(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fixed_text(std::optional<double> v, int digits) {
  if (!v || !std::isfinite(*v)) return "n/a";
  // "-0.00" reads as a sign that is not there.
  std::string s = printf_text("%.*f", digits, *v);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string sort_key(std::optional<double> v) {
  return v && std::isfinite(*v) ? format_number(*v) : std::string();
}

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[n >> 18 & 63];
    out += kAlphabet[n >> 12 & 63];
    out += kAlphabet[n >> 6 & 63];
    out += kAlphabet[n & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16 | (two ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0);
    out += kAlphabet[n >> 18 & 63];
    out += kAlphabet[n >> 12 & 63];
    out += two ? kAlphabet[n >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

std::string png_data_uri(const std::string& bytes, const std::filesystem::path& file) {
  // The 8-byte signature, then the first chunk: a 4-byte length and the type IHDR.
  static constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
  if (bytes.size() < 16 || std::string_view(bytes).substr(0, 8) != kSignature)
    throw InputError({file.string()}, "", "not a PNG image (no PNG signature): replace or remove the file");
  if (std::string_view(bytes).substr(12, 4) != "IHDR")
    throw InputError({file.string()}, "", "damaged PNG image (its first chunk is not IHDR): replace or remove the file");
  // A file cut short (a copy or a plot interrupted) lacks the closing IEND chunk.
  if (bytes.size() < 8 + 25 + 12 || std::string_view(bytes).substr(bytes.size() - 8, 4) != "IEND")
    throw InputError({file.string()}, "", "damaged PNG image (it does not end with an IEND chunk: cut short?)");
  return "data:image/png;base64," + base64(bytes);
}

}  // namespace formbench
