#pragma once
// Reading a driver's compile log, whose text may echo a student's source:
// hand-written linear scans, no regular expressions (docs/reliability.md).
#include <optional>
#include <string_view>
#include <vector>

namespace sheen {

// One "F:L(C): error: MESSAGE" of Mesa's log (glsl/glsl_parser_extras.cpp,
// _mesa_glsl_error).
struct MesaError {
  int line = 0;    // 1-based
  int column = 0;  // 1-based, in the preprocessed text
  std::string_view message;  // to the end of its line
};
std::vector<MesaError> mesa_errors(std::string_view log);

// The first line number a log names: Mesa "0:12(3)", else NVIDIA "0(12) :".
// A number too large for an int is not a line number.
std::optional<int> first_log_line(std::string_view log);

}  // namespace sheen
