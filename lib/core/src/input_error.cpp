#include "formbench/core/input_error.hpp"

#include <algorithm>

namespace formbench {

std::string format_input_error(const SourceLocation& where, const std::string& field,
                               const std::string& reason) {
  std::string out = where.file.empty() ? std::string("<command line>") : where.file;
  if (where.line > 0) {
    out += ":" + std::to_string(where.line);
    if (where.column > 0) out += ":" + std::to_string(where.column);
  }
  out += ": ";
  if (!field.empty()) out += "field '" + field + "': ";
  out += reason;
  std::replace(out.begin(), out.end(), '\n', ' ');
  return out;
}

InputError::InputError(SourceLocation where, std::string field, const std::string& what)
    : std::runtime_error(format_input_error(where, field, what)),
      where_(std::move(where)),
      field_(std::move(field)),
      reason_(what) {}

}  // namespace formbench
