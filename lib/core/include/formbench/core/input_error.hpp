#pragma once
// InputError: bad user input (a file, a flag, a value). The CLI maps it to exit code 2.
// The message always names the file, and the line/column and field where known.
#include <stdexcept>
#include <string>

namespace formbench {

struct SourceLocation {
  std::string file;   ///< path as the user gave it ("" for command-line values)
  int line = 0;       ///< 1-based; 0 = unknown
  int column = 0;     ///< 1-based; 0 = unknown
};

class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string field, const std::string& what);
  const SourceLocation& where() const { return where_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  SourceLocation where_;
  std::string field_;
  std::string reason_;
};

/// "file:line:col: field 'x': reason" on one line (newlines in the reason are flattened).
std::string format_input_error(const SourceLocation& where, const std::string& field,
                               const std::string& reason);

}  // namespace formbench
