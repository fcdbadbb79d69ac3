#pragma once
/// \file
/// `InputError`: a defect in user-supplied input, located precisely (source, line, column, field)
/// and carrying the offending text, so that a user can fix the file without guessing.

#include <sstream>
#include <string>
#include <utility>

#include "iso/core/status.hpp"

namespace iso::core {

/// Where and what is wrong in an input. Empty/zero members are omitted from the message.
/// Example message: `gcp.txt:12:3: field 'sigma_z': must be positive (value '-0.01')`.
struct InputError {
  std::string source;   ///< file name, "stdin", "<command line>", or a project key path
  int line = 0;         ///< 1-based line, 0 = not applicable
  int column = 0;       ///< 1-based column or field index, 0 = not applicable
  std::string field;    ///< name of the field/column/option, empty = not applicable
  std::string value;    ///< the offending text as read
  std::string message;  ///< what is wrong, and what would be valid
  StatusCode code = StatusCode::kParseError;

  /// Formatted as `source:line:column: field 'f': message (value 'v')`.
  std::string what() const {
    std::ostringstream os;
    bool any = false;
    if (!source.empty()) { os << source; any = true; }
    if (line > 0) { os << (any ? ":" : "line ") << line; any = true; }
    if (column > 0) { os << (any ? ":" : "column ") << column; any = true; }
    if (any) os << ": ";
    if (!field.empty()) os << "field '" << field << "': ";
    os << message;
    if (!value.empty() || !field.empty()) os << " (value '" << value << "')";
    return os.str();
  }

  /// As a Status with `code` (parse_error by default, invalid_argument/out_of_domain when set).
  Status to_status() const { return Status(code, what()); }
};

/// Builder helpers.
inline InputError input_error(std::string source, int line, int column, std::string field,
                              std::string value, std::string message,
                              StatusCode code = StatusCode::kParseError) {
  return InputError{std::move(source), line, column, std::move(field), std::move(value),
                    std::move(message), code};
}

}  // namespace iso::core
