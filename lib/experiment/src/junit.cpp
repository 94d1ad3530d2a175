#include "formbench/experiment/junit.hpp"

#include <algorithm>

namespace formbench {
namespace {

constexpr std::string_view kReplacementCharacter = "\xEF\xBF\xBD";  // U+FFFD in UTF-8

/// Length of the well-formed UTF-8 sequence starting at s[i] (setting `code_point`), or 0 when
/// none starts there: a stray continuation byte, a truncated sequence, an overlong form, a
/// surrogate or a value past U+10FFFF.
std::size_t utf8_sequence(std::string_view s, std::size_t i, char32_t& code_point) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  char32_t smallest = 0;
  if (lead < 0x80) {
    code_point = lead;
    return 1;
  } else if ((lead & 0xE0) == 0xC0) {
    length = 2, code_point = lead & 0x1F, smallest = 0x80;
  } else if ((lead & 0xF0) == 0xE0) {
    length = 3, code_point = lead & 0x0F, smallest = 0x800;
  } else if ((lead & 0xF8) == 0xF0) {
    length = 4, code_point = lead & 0x07, smallest = 0x10000;
  } else {
    return 0;
  }
  if (i + length > s.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code_point = (code_point << 6) | (byte(i + k) & 0x3F);
  }
  if (code_point < smallest || code_point > 0x10FFFF || (code_point >= 0xD800 && code_point <= 0xDFFF)) return 0;
  return length;
}

/// XML 1.0's Char production (section 2.2).
bool is_xml_char(char32_t c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
         (c >= 0x10000 && c <= 0x10FFFF);
}

std::string escape(std::string_view text, bool attribute) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    char32_t c = 0;
    const std::size_t length = utf8_sequence(text, i, c);
    if (length == 0 || !is_xml_char(c)) {
      out += kReplacementCharacter;
      i += std::max<std::size_t>(length, 1);
      continue;
    }
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;  // not required, but keeps "]]>" out of character data
      case '\r': out += "&#13;"; break;
      case '"': out += attribute ? "&quot;" : "\""; break;
      case '\'': out += attribute ? "&apos;" : "'"; break;
      case '\t': out += attribute ? "&#9;" : "\t"; break;
      case '\n': out += attribute ? "&#10;" : "\n"; break;
      default: out.append(text.substr(i, length));
    }
    i += length;
  }
  return out;
}

std::string attribute(const char* name, std::string_view value) {
  return std::string(" ") + name + "=\"" + xml_escape_attribute(value) + "\"";
}

}  // namespace

std::string xml_escape_text(std::string_view text) { return escape(text, false); }
std::string xml_escape_attribute(std::string_view text) { return escape(text, true); }

int JUnitSuite::failures() const {
  return static_cast<int>(std::count_if(cases.begin(), cases.end(), [](const JUnitCase& c) { return c.failure; }));
}

std::string junit_to_xml(const JUnitSuite& suite) {
  const std::string counts = attribute("tests", std::to_string(suite.cases.size())) +
                             attribute("failures", std::to_string(suite.failures())) +
                             attribute("errors", "0") + attribute("skipped", "0");
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += "<testsuites" + attribute("name", suite.name) + counts + ">\n";
  xml += "  <testsuite" + attribute("name", suite.name) + counts + ">\n";
  for (const JUnitCase& c : suite.cases) {
    xml += "    <testcase" + attribute("classname", c.classname) + attribute("name", c.name);
    if (!c.failure) {
      xml += "/>\n";
      continue;
    }
    xml += ">\n      <failure" + attribute("message", c.failure->message) + attribute("type", c.failure->type) +
           ">" + xml_escape_text(c.failure->details) + "</failure>\n    </testcase>\n";
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

}  // namespace formbench
