#include "grade/compiler_log.h"

#include <charconv>

namespace sheen {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_word(char c) { return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

// Reads a run of digits at i into value; false (i unchanged) if there is
// none or it does not fit an int.
bool read_number(std::string_view t, std::size_t& i, int& value) {
  std::size_t j = i;
  while (j < t.size() && is_digit(t[j])) ++j;
  if (j == i) return false;
  const auto [end, error] = std::from_chars(t.data() + i, t.data() + j, value);
  if (error != std::errc() || end != t.data() + j) return false;
  i = j;
  return true;
}

bool read_char(std::string_view t, std::size_t& i, char c) {
  if (i >= t.size() || t[i] != c) return false;
  ++i;
  return true;
}

// A number that starts a word: what a regular expression's \b\d+ finds.
bool starts_number(std::string_view t, std::size_t i) { return is_digit(t[i]) && (i == 0 || !is_word(t[i - 1])); }

struct Location {
  int line = 0;
  int column = 0;
  std::size_t end = 0;  // just past it
};

// "F:L(C)" at i.
std::optional<Location> mesa_location(std::string_view t, std::size_t i) {
  Location l;
  int file = 0;
  if (read_number(t, i, file) && read_char(t, i, ':') && read_number(t, i, l.line) && read_char(t, i, '(') &&
      read_number(t, i, l.column) && read_char(t, i, ')')) {
    l.end = i;
    return l;
  }
  return std::nullopt;
}

// "F(L) :" (blanks before the colon) at i.
std::optional<int> nvidia_line(std::string_view t, std::size_t i) {
  int file = 0, line = 0;
  if (!(read_number(t, i, file) && read_char(t, i, '(') && read_number(t, i, line) && read_char(t, i, ')')))
    return std::nullopt;
  while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' || t[i] == '\r' || t[i] == '\v' || t[i] == '\f'))
    ++i;
  if (!read_char(t, i, ':')) return std::nullopt;
  return line;
}

}  // namespace

std::vector<MesaError> mesa_errors(std::string_view log) {
  constexpr std::string_view kError = ": error: ";
  std::vector<MesaError> errors;
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (!starts_number(log, i)) continue;
    const auto l = mesa_location(log, i);
    if (!l || log.substr(l->end, kError.size()) != kError) continue;
    const std::size_t begin = l->end + kError.size();
    const std::size_t newline = log.find('\n', begin);
    const std::size_t end = newline == std::string_view::npos ? log.size() : newline;
    errors.push_back({l->line, l->column, log.substr(begin, end - begin)});
    i = end;
  }
  return errors;
}

std::optional<int> first_log_line(std::string_view log) {
  for (std::size_t i = 0; i < log.size(); ++i)
    if (starts_number(log, i))
      if (const auto l = mesa_location(log, i)) return l->line;
  for (std::size_t i = 0; i < log.size(); ++i)
    if (starts_number(log, i))
      if (const auto line = nvidia_line(log, i)) return line;
  return std::nullopt;
}

}  // namespace sheen
