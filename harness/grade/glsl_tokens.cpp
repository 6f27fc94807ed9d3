#include "grade/glsl_tokens.h"

#include <algorithm>
#include <array>

namespace sheen {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_word(char c) { return is_letter(c) || is_digit(c); }

// GLSL 1.10 section 3.6's operators (and the reserved ones), longest first.
constexpr std::array<std::string_view, 21> kLongPunctuators{
    "<<=", ">>=", "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&",
    "||",  "^^",  "*=", "/=", "+=", "-=", "%=", "&=", "^=", "|="};
constexpr std::string_view kLongStarts = "<>+-=!&|^*/%";
constexpr std::string_view kShortPunctuators = "()[]{}.,;:?+-*/%<>=!~&|^#";

// Where the token starting at i ends, and its kind.
struct Scanned {
  TokenKind kind;
  std::size_t end;
};

std::size_t comment_end(std::string_view t, std::size_t i) {
  if (t[i + 1] == '/') {
    const std::size_t newline = t.find('\n', i);
    return newline == std::string_view::npos ? t.size() : newline;
  }
  const std::size_t close = t.find("*/", i + 2);
  return close == std::string_view::npos ? t.size() : close + 2;
}

// A C pp-number: also takes "1e-5", "2.f" and malformed ones like "1x" whole.
std::size_t number_end(std::string_view t, std::size_t i) {
  ++i;
  while (i < t.size()) {
    const char c = t[i];
    const bool sign = (c == '+' || c == '-') && (t[i - 1] == 'e' || t[i - 1] == 'E');
    if (!is_word(c) && c != '.' && !sign) break;
    ++i;
  }
  return i;
}

bool is_known_byte(char c) {
  return is_blank(c) || c == '\n' || is_word(c) || kShortPunctuators.find(c) != std::string_view::npos;
}

Scanned scan(std::string_view t, std::size_t i) {
  const char c = t[i];
  if (c == '\n') return {TokenKind::space, i + 1};
  if (is_blank(c)) {
    std::size_t j = i;
    while (j < t.size() && is_blank(t[j])) ++j;
    return {TokenKind::space, j};
  }
  if (c == '/' && i + 1 < t.size() && (t[i + 1] == '/' || t[i + 1] == '*')) return {TokenKind::comment, comment_end(t, i)};
  if (is_letter(c)) {
    std::size_t j = i;
    while (j < t.size() && is_word(t[j])) ++j;
    return {TokenKind::identifier, j};
  }
  if (is_digit(c) || (c == '.' && i + 1 < t.size() && is_digit(t[i + 1]))) return {TokenKind::number, number_end(t, i)};
  if (kLongStarts.find(c) != std::string_view::npos)
    for (std::string_view p : kLongPunctuators)
      if (t.substr(i, p.size()) == p) return {TokenKind::punctuator, i + p.size()};
  if (kShortPunctuators.find(c) != std::string_view::npos) return {TokenKind::punctuator, i + 1};
  std::size_t j = i;
  while (j < t.size() && !is_known_byte(t[j])) ++j;
  return {TokenKind::other, j};
}

bool is_opening(std::string_view s) { return s == "(" || s == "[" || s == "{"; }
char closing_of(std::string_view open) { return open == "(" ? ')' : open == "[" ? ']' : '}'; }
bool is_closing(std::string_view s) { return s == ")" || s == "]" || s == "}"; }

}  // namespace

std::vector<Token> tokenize_glsl(std::string_view text) {
  std::vector<Token> tokens;
  bool line_start = true;  // only blanks and comments so far on this line
  bool directive = false;
  for (std::size_t i = 0; i < text.size();) {
    const Scanned s = scan(text, i);
    Token token{s.kind, i, s.end, directive};
    if (s.kind == TokenKind::space && text[i] == '\n') {
      token.in_directive = false;
      directive = false;
      line_start = true;
    } else if (s.kind != TokenKind::space && s.kind != TokenKind::comment) {
      if (line_start && text[i] == '#') directive = token.in_directive = true;
      line_start = false;
    }
    tokens.push_back(token);
    i = s.end;
  }
  return tokens;
}

CodeTokens::CodeTokens(std::string_view text) : text_(text), all_(tokenize_glsl(text)) {
  for (const Token& t : all_)
    if (t.kind != TokenKind::space && t.kind != TokenKind::comment && !t.in_directive) tokens_.push_back(t);
  // One stack: a closing bracket pairs with the innermost open one if it
  // is of its kind; otherwise the brackets do not nest and the stack is
  // dropped (nothing around a mismatch is paired).
  partners_.assign(tokens_.size(), npos);
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < tokens_.size(); ++i) {
    const std::string_view s = spelling(i);
    if (is_opening(s)) {
      open.push_back(i);
    } else if (is_closing(s)) {
      if (!open.empty() && closing_of(spelling(open.back())) == s[0]) {
        partners_[i] = open.back();
        partners_[open.back()] = i;
        open.pop_back();
      } else {
        open.clear();
      }
    }
  }
}

std::string_view CodeTokens::spelling(std::size_t i) const {
  return text_.substr(tokens_[i].begin, tokens_[i].end - tokens_[i].begin);
}

std::size_t CodeTokens::first_at(std::size_t offset) const {
  return static_cast<std::size_t>(
      std::lower_bound(tokens_.begin(), tokens_.end(), offset, [](const Token& t, std::size_t o) { return t.begin < o; }) -
      tokens_.begin());
}

bool mentions_identifier(std::string_view text, std::string_view name) {
  for (const Token& t : tokenize_glsl(text))
    if (t.kind == TokenKind::identifier && text.substr(t.begin, t.end - t.begin) == name) return true;
  return false;
}

std::string blank_comments(std::string_view text) {
  std::string out(text);
  for (const Token& t : tokenize_glsl(text))
    if (t.kind == TokenKind::comment)
      for (std::size_t i = t.begin; i < t.end; ++i)
        if (out[i] != '\n') out[i] = ' ';
  return out;
}

}  // namespace sheen
