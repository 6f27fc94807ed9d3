#include "grade/leniency.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <regex>

namespace sheen {
namespace {

bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// Forward past spaces / an identifier from i; back from `end` (exclusive).
std::size_t skip_spaces(const std::string& t, std::size_t i) {
  while (i < t.size() && is_space(t[i])) ++i;
  return i;
}
std::size_t skip_ident(const std::string& t, std::size_t i) {
  while (i < t.size() && is_ident_char(t[i])) ++i;
  return i;
}
std::size_t skip_spaces_back(const std::string& t, std::size_t end) {
  while (end > 0 && is_space(t[end - 1])) --end;
  return end;
}
std::size_t skip_ident_back(const std::string& t, std::size_t end) {
  while (end > 0 && is_ident_char(t[end - 1])) --end;
  return end;
}

bool same_sources(const ShaderPair& a, const ShaderPair& b) {
  return a.vertex.text == b.vertex.text && a.fragment.text == b.fragment.text;
}

// Comments replaced by spaces, newlines kept, so positions and line numbers
// are those of the original.
std::string blank_comments(const std::string& s) {
  std::string out = s;
  for (std::size_t i = 0; i + 1 < out.size(); ++i) {
    if (out[i] == '/' && out[i + 1] == '/') {
      while (i < out.size() && out[i] != '\n') out[i++] = ' ';
    } else if (out[i] == '/' && out[i + 1] == '*') {
      std::size_t j = i;
      // The end is looked for in s: out's '*' is blanked already.
      for (; j < out.size() && !(j > i + 1 && s[j - 1] == '*' && s[j] == '/'); ++j)
        if (out[j] != '\n') out[j] = ' ';
      if (j < out.size()) out[j] = ' ';
      i = j;
    }
  }
  return out;
}

struct WrittenVarying {
  std::string type;
  std::size_t declaration_end = 0;  // just after the declaration's ';'
};

bool is_written(const std::string& text, const std::string& name, std::size_t from) {
  // name, an optional swizzle or index, then = (not ==) or a compound
  // assignment; or ++/-- on either side.
  const std::regex assign("(^|[^\\w.])" + name +
                          "\\s*(\\[[^\\]]*\\]\\s*)?(\\.\\s*\\w+\\s*)?(=(?!=)|[-+*/]=|\\+\\+|--)");
  const std::regex pre("(\\+\\+|--)\\s*" + name + "\\b");
  const std::string rest = text.substr(from);
  return std::regex_search(rest, assign) || std::regex_search(rest, pre);
}

// Written, non-array varyings by name.
std::map<std::string, WrittenVarying> written_varyings(const std::string& text) {
  static const std::regex decl("\\bvarying\\s+(?:(?:lowp|mediump|highp)\\s+)?(\\w+)\\s+([^;]*);");
  std::map<std::string, WrittenVarying> found;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), decl); it != std::sregex_iterator(); ++it) {
    const std::size_t end = static_cast<std::size_t>(it->position(0) + it->length(0));
    const std::string names = (*it)[2].str();
    static const std::regex name_re("[^,]+");
    for (auto n = std::sregex_iterator(names.begin(), names.end(), name_re); n != std::sregex_iterator(); ++n) {
      static const std::regex plain("^\\s*(\\w+)\\s*$");
      std::smatch m;
      const std::string part = n->str();
      if (!std::regex_match(part, m, plain)) continue;  // an array or something unusual: leave it
      if (is_written(text, m[1].str(), end)) found[m[1].str()] = {(*it)[1].str(), end};
    }
  }
  return found;
}

std::string copy_name(const std::string& name) { return "sheen_" + name; }

ShaderPair versioned(ShaderPair pair, const std::string& version) {
  pair.vertex.text = with_version(pair.vertex.text, version);
  pair.fragment.text = with_version(pair.fragment.text, version);
  return pair;
}

void add_unique(std::vector<ShaderVariant>& variants, const std::string& leniency, const ShaderPair& pair) {
  for (const auto& v : variants)
    if (same_sources(v.shaders, pair)) return;
  variants.push_back({leniency, pair});
}


// ---- implicit conversions ----

// One of Mesa's "initializer|value of type R cannot be assigned to variable
// of type L" errors (ast_to_hir.cpp, do_assignment).
struct AssignError {
  int line = 0;    // 1-based
  int column = 0;  // 1-based, in the preprocessed text (whitespace runs count 1)
  bool initializer = false;
  std::string to;  // L
};

// float -> 1, vecN -> N, anything else 0.
int float_components(const std::string& type) {
  if (type == "float") return 1;
  if (type.size() == 4 && type.starts_with("vec") && type[3] >= '2' && type[3] <= '4') return type[3] - '0';
  return 0;
}

// The pairs NVIDIA converts: vector -> float, float -> vector, narrowing.
bool nvidia_converts(const std::string& from, const std::string& to) {
  const int f = float_components(from);
  const int t = float_components(to);
  return f > 0 && t > 0 && f != t && (t == 1 || f == 1 || f > t);
}

std::vector<AssignError> assign_errors(const std::string& log) {
  static const std::regex re(
      "\\d+:(\\d+)\\((\\d+)\\): error: (initializer|value) of type (\\w+) cannot be assigned to variable of type (\\w+)");
  std::vector<AssignError> errors;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), re); it != std::sregex_iterator(); ++it)
    if (nvidia_converts((*it)[4].str(), (*it)[5].str()))
      errors.push_back({std::atoi((*it)[1].str().c_str()), std::atoi((*it)[2].str().c_str()), (*it)[3] == "initializer",
                        (*it)[5].str()});
  return errors;
}

struct Line {
  std::size_t begin = 0;
  std::size_t end = 0;  // the '\n' or the text's end
};

std::optional<Line> nth_line(const std::string& text, int line) {
  std::size_t begin = 0;
  for (int l = 1; l < line; ++l) {
    begin = text.find('\n', begin);
    if (begin == std::string::npos) return std::nullopt;
    ++begin;
  }
  const std::size_t end = text.find('\n', begin);
  return Line{begin, end == std::string::npos ? text.size() : end};
}


// Where the expression starting at `from` ends: the ';' or the ',', ')',
// ']' or '}' that is not nested inside it.
std::size_t expression_end(const std::string& t, std::size_t from) {
  int depth = 0;
  for (std::size_t i = from; i < t.size(); ++i) {
    const char c = t[i];
    if (c == '(' || c == '[') ++depth;
    else if ((c == ')' || c == ']') && depth > 0) --depth;
    else if (c == ';' || c == '}' || (depth == 0 && (c == ',' || c == ')' || c == ']'))) return i;
  }
  return t.size();
}

struct Wrap {
  std::size_t begin = 0;  // first character of the right-hand side
  std::size_t end = 0;    // one past its last non-space character
  std::string type;
};

// The right-hand side that starts after the '=' at `eq`.
Wrap rhs_after(const std::string& t, std::size_t eq, const std::string& type) {
  const std::size_t begin = skip_spaces(t, eq + 1);
  const std::size_t end = std::max(begin, skip_spaces_back(t, expression_end(t, begin)));
  return {begin, end, type};
}

bool is_plain_assign(const std::string& t, std::size_t i) {
  if (t[i] != '=' || (i + 1 < t.size() && t[i + 1] == '=')) return false;
  return i == 0 || std::string("=!<>+-*/%&|^").find(t[i - 1]) == std::string::npos;
}

// Every initializer of each declaration of `type` whose type starts on the
// line: `type a = x, b[2], c = y;`.
void declaration_wraps(const std::string& t, const Line& line, const std::string& type, std::vector<Wrap>& wraps) {
  const std::regex decl("(^|[^\\w.])" + type + "\\s+[A-Za-z_]");
  const auto first = t.begin() + static_cast<std::ptrdiff_t>(line.begin);
  const auto last = t.begin() + static_cast<std::ptrdiff_t>(line.end);
  for (auto it = std::sregex_iterator(first, last, decl); it != std::sregex_iterator(); ++it) {
    std::size_t i = line.begin + static_cast<std::size_t>(it->position(0) + it->length(0)) - 1;
    while (i < t.size()) {
      i = skip_spaces(t, skip_ident(t, i));
      if (i < t.size() && t[i] == '[') i = skip_spaces(t, expression_end(t, i + 1) + 1);
      if (i < t.size() && is_plain_assign(t, i)) {
        wraps.push_back(rhs_after(t, i, type));
        i = expression_end(t, wraps.back().begin);
      }
      if (i >= t.size() || t[i] != ',') break;
      i = skip_spaces(t, i + 1);
    }
  }
}

// Where the lvalue that ends just before position `end` starts
// (`a`, `a.xy`, `a[i].x`), skipping back over spaces.
std::size_t lvalue_start(const std::string& t, std::size_t end) {
  std::size_t i = end;
  while (true) {
    i = skip_spaces_back(t, i);
    if (i > 0 && t[i - 1] == ']') {
      int depth = 0;
      while (i > 0) {
        const char c = t[--i];
        if (c == ']') ++depth;
        else if (c == '[' && --depth == 0) break;
      }
      continue;
    }
    i = skip_ident_back(t, i);
    const std::size_t j = skip_spaces_back(t, i);
    if (j == 0 || t[j - 1] != '.') return i;
    i = j - 1;
  }
}

// The column Mesa reports for each position of the line: 1-based, a run of
// whitespace (comments are blanked already) counting as one column, as
// glcpp's output has it.
std::vector<int> preprocessed_columns(const std::string& t, const Line& line) {
  std::vector<int> columns;
  int column = 1;
  for (std::size_t i = line.begin; i < line.end; ++i) {
    columns.push_back(column);
    if (!(is_space(t[i]) && i + 1 < line.end && is_space(t[i + 1]))) ++column;
  }
  return columns;
}

// The assignment statement on the line nearest the error's column: an
// '=' whose left side is an lvalue that no type name or comma precedes.
std::optional<Wrap> assignment_wrap(const std::string& t, const Line& line, const AssignError& e) {
  const std::vector<int> columns = preprocessed_columns(t, line);
  std::optional<Wrap> best;
  int best_distance = 0;
  for (std::size_t i = line.begin; i < line.end; ++i) {
    if (!is_plain_assign(t, i)) continue;
    const std::size_t start = lvalue_start(t, i);
    const std::size_t before = skip_spaces_back(t, start);
    const std::size_t word = skip_ident_back(t, before);
    const std::string previous = t.substr(word, before - word);
    const bool after_comma = before > 0 && t[before - 1] == ',';  // `vec2 a = x, b = y;`
    if (start == i || start < line.begin || after_comma || (!previous.empty() && previous != "else")) continue;
    const int distance = std::abs(columns[start - line.begin] - e.column);
    if (!best || distance < best_distance) {
      best = rhs_after(t, i, e.to);
      best_distance = distance;
    }
  }
  return best;
}

std::string apply_wraps(const std::string& source, std::vector<Wrap> wraps) {
  std::vector<std::pair<std::size_t, std::string>> inserts;
  std::sort(wraps.begin(), wraps.end(), [](const Wrap& a, const Wrap& b) { return a.begin < b.begin; });
  wraps.erase(std::unique(wraps.begin(), wraps.end(), [](const Wrap& a, const Wrap& b) { return a.begin == b.begin; }),
              wraps.end());
  for (const Wrap& w : wraps) {
    inserts.emplace_back(w.begin, w.type + "(");
    inserts.emplace_back(w.end, ")");
  }
  std::stable_sort(inserts.begin(), inserts.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out = source;
  for (const auto& [pos, text] : inserts) out.insert(pos, text);
  return out;
}

std::string with_conversions_name(const std::string& leniency) {
  const std::string copy = "varying copy";
  if (leniency == "none") return "implicit conversions";
  if (leniency == copy) return copy + " + implicit conversions";
  if (leniency.starts_with(copy + " + ")) return copy + " + implicit conversions" + leniency.substr(copy.size());
  return "implicit conversions + " + leniency;
}

// The pair with the conversions named by `error` made explicit in the file
// it names.
ShaderPair conversions_explicit(ShaderPair pair, const ShaderError& error) {
  ShaderSource& source = error.file() == pair.vertex.path ? pair.vertex : pair.fragment;
  source.text = make_conversions_explicit(source.text, error.log());
  return pair;
}


}  // namespace

bool has_version_directive(const std::string& source) {
  static const std::regex version("(^|\\n)[ \\t]*#[ \\t]*version\\b");
  return std::regex_search(blank_comments(source), version);
}

std::string with_version(const std::string& source, const std::string& version) {
  if (has_version_directive(source)) return source;
  return "#version " + version + "\n" + source;
}

std::string copy_written_varyings(const std::string& fragment_source) {
  const std::string text = blank_comments(fragment_source);
  const auto written = written_varyings(text);
  static const std::regex main_re("\\bvoid\\s+main\\s*\\(\\s*(void\\s*)?\\)\\s*\\{");
  std::smatch main_match;
  if (written.empty() || !std::regex_search(text, main_match, main_re)) return fragment_source;
  const std::size_t body = static_cast<std::size_t>(main_match.position(0) + main_match.length(0));
  std::string copies;
  for (const auto& [name, v] : written) copies += " " + copy_name(name) + " = " + name + ";";

  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    for (const auto& [name, v] : written)
      if (v.declaration_end == i) out += " " + v.type + " " + copy_name(name) + ";";
    if (i == body) out += copies;
    if (!is_ident_char(text[i]) || (i > 0 && is_ident_char(text[i - 1]))) {
      out += text[i++];
      continue;
    }
    const std::size_t j = skip_ident(text, i);
    const std::string word = text.substr(i, j - i);
    const auto it = written.find(word);
    const bool member = i > 0 && text[i - 1] == '.';
    out += (it != written.end() && i >= it->second.declaration_end && !member) ? copy_name(word) : word;
    i = j;
  }
  return out;
}

std::vector<ShaderVariant> shader_variants(const ShaderPair& original, bool strict) {
  std::vector<ShaderVariant> variants{{"none", original}};
  if (strict) return variants;
  ShaderPair copied = original;
  copied.fragment.text = copy_written_varyings(original.fragment.text);
  add_unique(variants, "version 120", versioned(original, "120"));
  add_unique(variants, "version 150 compatibility", versioned(original, "150 compatibility"));
  add_unique(variants, "varying copy", copied);
  add_unique(variants, "varying copy + version 120", versioned(copied, "120"));
  add_unique(variants, "varying copy + version 150 compatibility", versioned(copied, "150 compatibility"));
  return variants;
}

std::string make_conversions_explicit(const std::string& source, const std::string& log) {
  const std::string text = blank_comments(source);
  std::vector<Wrap> wraps;
  for (const AssignError& e : assign_errors(log)) {
    const std::optional<Line> line = nth_line(text, e.line);
    if (!line) continue;
    if (e.initializer) declaration_wraps(text, *line, e.to, wraps);
    else if (auto w = assignment_wrap(text, *line, e)) wraps.push_back(*w);
  }
  return apply_wraps(source, std::move(wraps));
}

LeniencyOutcome first_accepted_variant(const ShaderPair& original, bool strict, const ShaderAttempt& attempt) {
  LeniencyOutcome outcome;
  std::vector<std::pair<ShaderVariant, ShaderError>> failed;
  for (const ShaderVariant& variant : shader_variants(original, strict)) {
    try {
      attempt(variant.shaders);
      outcome.accepted = variant;
      return outcome;
    } catch (const ShaderError& e) {
      if (!outcome.original_error) outcome.original_error = e;
      failed.emplace_back(variant, e);
    }
  }
  if (strict) return outcome;
  for (auto& [variant, error] : failed) {
    ShaderPair current = variant.shaders;
    for (int round = 0; round < kConversionRounds; ++round) {
      const ShaderPair next = conversions_explicit(current, error);
      if (same_sources(next, current)) break;
      try {
        attempt(next);
        outcome.accepted = ShaderVariant{with_conversions_name(variant.leniency), next};
        return outcome;
      } catch (const ShaderError& e) {
        error = e;
        current = next;
      }
    }
  }
  return outcome;
}

}  // namespace sheen
