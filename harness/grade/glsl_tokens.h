#pragma once
// GLSL's lexical grammar (GLSL 1.10 specification, chapter 3): comments,
// preprocessor lines, identifiers, numbers and operators, found in one pass
// over a student's source. The grader's rewrites (grade/leniency.h,
// grade/loop_counter.h) work on these tokens instead of regular expressions,
// so that every scan of untrusted text is linear and nothing recurses.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace sheen {

enum class TokenKind {
  space,       // a run of blanks on one line, or one '\n'
  comment,     // "//" to the end of the line, or "/*" to "*/" (or the end of the text)
  identifier,  // [A-Za-z_][A-Za-z0-9_]* (keywords included)
  number,      // a digit, or '.' and a digit, then letters, digits, '_', '.' and exponent signs (a C pp-number)
  punctuator,  // an operator or separator, the longest that matches ("<<=", "++", "(" ...)
  other,       // a run of bytes that are none of these (non-ASCII, NUL, '@', ...)
};

struct Token {
  TokenKind kind = TokenKind::other;
  std::size_t begin = 0;  // byte offsets into the text
  std::size_t end = 0;
  // Part of a preprocessor line: from a '#' that only blanks and comments
  // precede on its line to the next newline outside a comment (section 3.3;
  // comments are removed before directives, as in C).
  bool in_directive = false;
};

std::vector<Token> tokenize_glsl(std::string_view text);

// The tokens the compiler parses: no blanks, comments or preprocessor lines,
// with each bracket's partner.
class CodeTokens {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  explicit CodeTokens(std::string_view text);

  std::size_t size() const { return tokens_.size(); }
  const Token& operator[](std::size_t i) const { return tokens_[i]; }
  std::string_view spelling(std::size_t i) const;
  // Token i exists and is spelled s.
  bool is(std::size_t i, std::string_view s) const { return i < tokens_.size() && spelling(i) == s; }
  bool is_identifier(std::size_t i) const { return i < tokens_.size() && tokens_[i].kind == TokenKind::identifier; }
  // The matching ')' ']' '}' of an opening bracket, or the opening bracket of
  // a closing one; npos when brackets do not nest properly there.
  std::size_t partner(std::size_t i) const { return partners_[i]; }
  // The first code token that begins at or after byte `offset`.
  std::size_t first_at(std::size_t offset) const;
  // Every token of the text, blanks, comments and preprocessor lines included.
  const std::vector<Token>& all() const { return all_; }

 private:
  std::string_view text_;
  std::vector<Token> all_;
  std::vector<Token> tokens_;
  std::vector<std::size_t> partners_;
};

// Whether any identifier of the text, in code or in a preprocessor line, is `name`.
bool mentions_identifier(std::string_view text, std::string_view name);

// The text with every comment's bytes but its newlines made spaces: positions
// and line numbers stay those of the original.
std::string blank_comments(std::string_view text);

}  // namespace sheen
