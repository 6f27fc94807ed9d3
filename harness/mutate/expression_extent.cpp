#include "mutate/expression_extent.h"

#include <array>
#include <string_view>

namespace sheen {

namespace {

constexpr std::array<std::string_view, 12> kKeywords{"return", "if",    "else",  "for",       "while", "do",
                                                     "const",  "uniform", "varying", "attribute", "in",    "out"};

// Tokens below the additive level (section 5.1: relational, equality,
// logical, selection, assignment, sequence) and brackets that open a
// sub-expression: a term never runs across one.
constexpr std::array<std::string_view, 25> kTermStops{
    "(", "[", "{", "}", ";", ",", "=", "+=", "-=", "*=", "/=", "?", ":",
    "<", ">", "<=", ">=", "==", "!=", "&&", "||", "^^", "return", "<<", ">>"};

template <std::size_t N>
bool among(std::string_view s, const std::array<std::string_view, N>& set) {
  for (std::string_view x : set)
    if (s == x) return true;
  return false;
}

bool stops_term(const CodeTokens& t, std::size_t i) { return among(t.spelling(i), kTermStops); }

}  // namespace

bool ends_operand(const CodeTokens& t, std::size_t i) {
  if (i >= t.size()) return false;
  if (t[i].kind == TokenKind::number) return true;
  if (t[i].kind == TokenKind::identifier) return !among(t.spelling(i), kKeywords);
  return t.is(i, ")") || t.is(i, "]");
}

bool is_binary(const CodeTokens& t, std::size_t i) { return i > 0 && ends_operand(t, i - 1); }

bool is_additive(const CodeTokens& t, std::size_t i) {
  return (t.is(i, "+") || t.is(i, "-")) && is_binary(t, i);
}

std::size_t term_begin(const CodeTokens& t, std::size_t op) {
  std::size_t j = op;
  while (j > 0) {
    const std::size_t k = j - 1;
    if (t.is(k, ")") || t.is(k, "]")) {
      j = t.partner(k);
      if (j == CodeTokens::npos) return CodeTokens::npos;
      continue;
    }
    if (stops_term(t, k) || is_additive(t, k)) return j;
    j = k;
  }
  return 0;
}

std::size_t term_end(const CodeTokens& t, std::size_t op) {
  std::size_t j = op + 1;
  while (j < t.size()) {
    if (t.is(j, "(") || t.is(j, "[")) {
      if (t.partner(j) == CodeTokens::npos) return CodeTokens::npos;
      j = t.partner(j) + 1;
      continue;
    }
    if (t.is(j, ")") || t.is(j, "]") || stops_term(t, j) || is_additive(t, j)) return j;
    ++j;
  }
  return j;
}

std::size_t expression_end(const CodeTokens& t, std::size_t first) {
  std::size_t j = first;
  while (j < t.size()) {
    if (t.is(j, "(") || t.is(j, "[")) {
      if (t.partner(j) == CodeTokens::npos) return CodeTokens::npos;
      j = t.partner(j) + 1;
      continue;
    }
    if (t.is(j, ",") || t.is(j, ";") || t.is(j, ")") || t.is(j, "]") || t.is(j, "}")) return j;
    ++j;
  }
  return j;
}

}  // namespace sheen
