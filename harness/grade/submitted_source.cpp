#include "grade/submitted_source.h"

#include <algorithm>
#include <string_view>

#include "grade/glsl_tokens.h"

namespace sheen {

std::string course_compiler_input(const std::string& text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  std::string out = text.starts_with(kBom) ? text.substr(kBom.size()) : text;
  if (out.find('\0') == std::string::npos) return out;
  for (const Token& t : tokenize_glsl(out))
    if (t.kind == TokenKind::comment) std::replace(out.begin() + static_cast<std::ptrdiff_t>(t.begin),
                                                   out.begin() + static_cast<std::ptrdiff_t>(t.end), '\0', ' ');
  return out;
}

std::optional<int> first_nul_line(const std::string& text) {
  if (text.find('\0') == std::string::npos) return std::nullopt;
  // Outside comments a NUL is in an `other` token (no other kind takes it).
  for (const Token& t : tokenize_glsl(text)) {
    if (t.kind != TokenKind::other) continue;
    const auto first = text.begin() + static_cast<std::ptrdiff_t>(t.begin);
    const auto nul = std::find(first, text.begin() + static_cast<std::ptrdiff_t>(t.end), '\0');
    if (nul != text.begin() + static_cast<std::ptrdiff_t>(t.end)) return 1 + static_cast<int>(std::count(text.begin(), nul, '\n'));
  }
  return std::nullopt;
}

bool writes_fragment_output(const std::string& fragment) {
  return mentions_identifier(fragment, "gl_FragColor") || mentions_identifier(fragment, "gl_FragData");
}

}  // namespace sheen
