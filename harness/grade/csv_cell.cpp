#include "grade/csv_cell.h"

namespace sheen {
namespace {

// OWASP, "CSV Injection": the characters a formula may start with.
bool starts_a_formula(const std::string& text) {
  return !text.empty() && std::string("=+-@\t\r").find(text.front()) != std::string::npos;
}

}  // namespace

std::string csv_cell(const std::string& text) {
  const bool formula = starts_a_formula(text);
  if (!formula && text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = formula ? "\"'" : "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace sheen
