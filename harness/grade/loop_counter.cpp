#include "grade/loop_counter.h"

#include <array>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "grade/glsl_tokens.h"

namespace sheen {
namespace {

// Exact in an RGBA32F target and far from any lit colour.
constexpr std::array<float, 4> kSentinel{-8192.0f, 4096.0f, -2048.0f, 1024.0f};
constexpr const char* kSentinelGlsl = "vec4(-8192.0, 4096.0, -2048.0, 1024.0)";
constexpr const char* kTick = "sheen_loop_tick()";
// The tick is false only past twice the cap, which llvmpipe never lets a
// loop reach: without an exit the compiler could prove `for (;;)` endless
// and drop all that follows it, the sentinel's write included.
const std::string kCounter = fmt::format(
    "int sheen_loop_iterations; bool sheen_loop_tick() {{ sheen_loop_iterations += 1; return sheen_loop_iterations < {}; }} ",
    2 * kLoopIterationCap);
constexpr const char* kVertexFlag = "varying float sheen_vertex_loop_capped; ";

// Text inserted into a source, by position; one pass applies them all.
class Insertions {
 public:
  void add(std::size_t position, std::string_view text) { at_[position] += text; }
  bool empty() const { return at_.empty(); }
  std::string applied_to(std::string_view source) const {
    std::string out;
    std::size_t copied = 0;
    for (const auto& [position, text] : at_) {
      out.append(source, copied, position - copied);
      out += text;
      copied = position;
    }
    out.append(source, copied);
    return out;
  }

 private:
  std::map<std::size_t, std::string> at_;
};

// `(cond) && tick`, or just the tick for an empty condition (`for (;;)`),
// between code tokens `first` and `last` (inclusive; last < first: empty).
void count_condition(const CodeTokens& code, std::size_t after, std::size_t first, std::size_t last,
                     Insertions& edits) {
  if (last < first || last == CodeTokens::npos) {
    edits.add(code[after].end, std::string(" ") + kTick);
    return;
  }
  edits.add(code[first].begin, "(");
  edits.add(code[last].end, std::string(") && ") + kTick);
}

// The two ';' at the top of a for header between the brackets open/close.
std::optional<std::array<std::size_t, 2>> header_semicolons(const CodeTokens& code, std::size_t open, std::size_t close) {
  std::array<std::size_t, 2> found{};
  std::size_t count = 0;
  for (std::size_t k = open + 1; k < close; ++k) {
    const std::size_t p = code.partner(k);
    if (p != CodeTokens::npos && p > k && p < close) {
      k = p;  // a bracket inside the header: skipped whole
    } else if (code.is(k, ";")) {
      if (count == 2) return std::nullopt;
      found[count++] = k;
    }
  }
  if (count != 2) return std::nullopt;
  return found;
}

// Every loop condition counted and main renamed; false if the source has
// no loop or no main.
bool count_loops(const CodeTokens& code, Insertions& edits) {
  bool loops = false;
  bool has_main = false;
  for (std::size_t i = 0; i + 1 < code.size(); ++i) {
    if (code.is(i, "main") && code.is(i + 1, "(")) {
      edits.add(code[i].begin, "sheen_");
      has_main = true;
    }
    if (!code.is(i + 1, "(")) continue;
    const std::size_t open = i + 1;
    const std::size_t close = code.partner(open);
    if (close == CodeTokens::npos) continue;
    if (code.is(i, "for")) {
      if (const auto semi = header_semicolons(code, open, close)) {
        count_condition(code, (*semi)[0], (*semi)[0] + 1, (*semi)[1] - 1, edits);
        loops = true;
      }
    } else if (code.is(i, "while") && close > open + 1) {
      count_condition(code, open, open + 1, close - 1, edits);
      loops = true;
    }
  }
  return loops && has_main;
}

// Just after the leading #version and #extension lines, where the counter's
// declarations go (a #version must come first).
std::size_t after_leading_directives(std::string_view text, const std::vector<Token>& tokens) {
  std::size_t position = 0;
  bool in_leading = false;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const Token& t = tokens[i];
    const std::string_view s = text.substr(t.begin, t.end - t.begin);
    if (t.kind == TokenKind::space || t.kind == TokenKind::comment) {
      if (s == "\n" && in_leading) {
        position = t.end;
        in_leading = false;
      }
      continue;
    }
    if (in_leading) continue;
    if (!t.in_directive || s != "#") break;
    std::size_t name = i + 1;
    while (name < tokens.size() && tokens[name].in_directive && tokens[name].kind != TokenKind::identifier) ++name;
    const std::string_view word =
        name < tokens.size() ? text.substr(tokens[name].begin, tokens[name].end - tokens[name].begin) : "";
    if (word != "version" && word != "extension") break;
    in_leading = true;
  }
  return in_leading ? text.size() : position;
}

// The source counted: declarations first, the wrapping main() last.
std::string counted(const std::string& text, const CodeTokens& code, Insertions edits, std::string declarations,
                    const std::string& main) {
  const std::size_t at = after_leading_directives(text, code.all());
  if (at == text.size() && !text.empty() && text.back() != '\n') declarations = "\n" + declarations;
  edits.add(at, declarations);
  return edits.applied_to(text) + "\n" + main + "\n";
}

std::string fragment_output(const std::string& fragment) {
  const bool data = mentions_identifier(fragment, "gl_FragData") && !mentions_identifier(fragment, "gl_FragColor");
  return data ? "gl_FragData[0]" : "gl_FragColor";
}

}  // namespace

ShaderPair with_loop_counters(const ShaderPair& shaders) {
  const CodeTokens vertex_code(shaders.vertex.text);
  const CodeTokens fragment_code(shaders.fragment.text);
  Insertions vertex_edits, fragment_edits;
  const bool vertex_loops = count_loops(vertex_code, vertex_edits);
  const bool fragment_loops = count_loops(fragment_code, fragment_edits);
  if (!vertex_loops && !fragment_loops) return shaders;
  // A fragment shader without loops is still wrapped (count_loops renamed
  // its main) when the vertex shader's count must reach the picture.
  ShaderPair out = shaders;
  const std::string cap = std::to_string(kLoopIterationCap);
  if (vertex_loops)
    out.vertex.text = counted(shaders.vertex.text, vertex_code, vertex_edits, kCounter + kVertexFlag,
                              fmt::format("void main() {{ sheen_loop_iterations = 0; sheen_main(); "
                                          "sheen_vertex_loop_capped = sheen_loop_iterations >= {} ? 1.0 : 0.0; }}",
                                          cap));
  const std::string capped = fmt::format("sheen_loop_iterations >= {}{}", cap,
                                         vertex_loops ? " || sheen_vertex_loop_capped > 0.0" : "");
  out.fragment.text = counted(shaders.fragment.text, fragment_code, fragment_edits,
                              kCounter + (vertex_loops ? kVertexFlag : ""),
                              fmt::format("void main() {{ sheen_loop_iterations = 0; sheen_main(); if ({}) {} = {}; }}",
                                          capped, fragment_output(shaders.fragment.text), kSentinelGlsl));
  return out;
}

long long count_loop_capped_pixels(const ImageF& image) {
  if (image.channels < 4) return 0;
  long long count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      bool sentinel = true;
      for (int c = 0; c < 4; ++c) sentinel = sentinel && image.at(x, y, c) == kSentinel[static_cast<std::size_t>(c)];
      count += sentinel ? 1 : 0;
    }
  return count;
}

}  // namespace sheen
