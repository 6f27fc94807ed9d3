#include "grade/leniency.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <string_view>

#include "grade/compiler_log.h"
#include "grade/glsl_tokens.h"

// Every scan here is over GLSL tokens (grade/glsl_tokens.h) and linear in the
// source's length: no regular expression, no rescanning per name or per error.
namespace sheen {
namespace {

constexpr std::size_t npos = CodeTokens::npos;

std::string_view spelling(std::string_view text, const Token& t) { return text.substr(t.begin, t.end - t.begin); }

// ---- written varyings ----

struct WrittenVarying {
  std::string type;
  std::size_t declaration_end = 0;  // just after the declaration's ';'
};
using Varyings = std::map<std::string, WrittenVarying, std::less<>>;

bool is_precision(std::string_view s) { return s == "lowp" || s == "mediump" || s == "highp"; }

// `varying [precision] TYPE a, b;`: each declarator that is a plain name
// (an array or something unusual is left alone), by name.
Varyings declared_varyings(const CodeTokens& code) {
  Varyings declared;
  for (std::size_t i = 0; i < code.size(); ++i) {
    if (!code.is(i, "varying")) continue;
    std::size_t type = i + 1;
    if (type < code.size() && is_precision(code.spelling(type))) ++type;
    if (!code.is_identifier(type)) continue;
    std::size_t end = type + 1;
    while (end < code.size() && !code.is(end, ";")) ++end;
    if (end == code.size()) break;  // no ';' left: no later declaration ends either
    for (std::size_t part = type + 1; part < end;) {
      std::size_t comma = part;
      while (comma < end && !code.is(comma, ",")) ++comma;
      if (comma == part + 1 && code.is_identifier(part))
        declared[std::string(code.spelling(part))] = {std::string(code.spelling(type)), code[end].end};
      part = comma + 1;
    }
    i = end;
  }
  return declared;
}

bool is_assignment(std::string_view s) {
  return s == "=" || s == "+=" || s == "-=" || s == "*=" || s == "/=" || s == "++" || s == "--";
}

// The name at token i is assigned: ++/-- before it; or an optional index
// and swizzle, then = (not ==), a compound assignment, ++ or --.
bool is_written_at(const CodeTokens& code, std::size_t i) {
  if (i > 0 && (code.is(i - 1, "++") || code.is(i - 1, "--"))) return true;
  std::size_t j = i + 1;
  if (code.is(j, "[")) {
    if (code.partner(j) == npos) return false;
    j = code.partner(j) + 1;
  }
  if (code.is(j, ".")) {
    if (!code.is_identifier(j + 1)) return false;
    j += 2;
  }
  return j < code.size() && is_assignment(code.spelling(j));
}

// Written, non-array varyings by name: assigned after their declaration.
Varyings written_varyings(const CodeTokens& code) {
  const Varyings declared = declared_varyings(code);
  Varyings written;
  if (declared.empty()) return written;
  for (std::size_t i = 0; i < code.size(); ++i) {
    if (!code.is_identifier(i) || (i > 0 && code.is(i - 1, "."))) continue;  // a member, not the varying
    const auto it = declared.find(code.spelling(i));
    if (it != declared.end() && code[i].begin >= it->second.declaration_end && is_written_at(code, i))
      written.insert(*it);
  }
  return written;
}

// Just after the '{' of `void main()` or `void main(void)`; npos if none.
std::size_t main_body(const CodeTokens& code) {
  for (std::size_t i = 0; i + 2 < code.size(); ++i) {
    if (!code.is(i, "void") || !code.is(i + 1, "main") || !code.is(i + 2, "(")) continue;
    std::size_t close = i + 3;
    if (code.is(close, "void")) ++close;
    if (code.is(close, ")") && code.is(close + 1, "{")) return code[close + 1].end;
  }
  return npos;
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
int float_components(std::string_view type) {
  if (type == "float") return 1;
  if (type.size() == 4 && type.starts_with("vec") && type[3] >= '2' && type[3] <= '4') return type[3] - '0';
  return 0;
}

// The pairs NVIDIA converts: vector -> float, float -> vector, narrowing.
bool nvidia_converts(std::string_view from, std::string_view to) {
  const int f = float_components(from);
  const int t = float_components(to);
  return f > 0 && t > 0 && f != t && (t == 1 || f == 1 || f > t);
}

// A word ([A-Za-z0-9_]+) at the start of s, removed from it.
std::string_view take_word(std::string_view& s) {
  std::size_t n = 0;
  while (n < s.size() && (std::isalnum(static_cast<unsigned char>(s[n])) || s[n] == '_')) ++n;
  const std::string_view word = s.substr(0, n);
  s.remove_prefix(n);
  return word;
}

bool take_prefix(std::string_view& s, std::string_view prefix) {
  if (!s.starts_with(prefix)) return false;
  s.remove_prefix(prefix.size());
  return true;
}

std::optional<AssignError> assign_error(const MesaError& e) {
  std::string_view m = e.message;
  AssignError error{e.line, e.column, take_prefix(m, "initializer"), ""};
  if (!error.initializer && !take_prefix(m, "value")) return std::nullopt;
  if (!take_prefix(m, " of type ")) return std::nullopt;
  const std::string_view from = take_word(m);
  if (from.empty() || !take_prefix(m, " cannot be assigned to variable of type ")) return std::nullopt;
  const std::string_view to = take_word(m);
  if (!nvidia_converts(from, to)) return std::nullopt;
  error.to = std::string(to);
  return error;
}

std::vector<AssignError> assign_errors(const std::string& log) {
  std::vector<AssignError> errors;
  for (const MesaError& e : mesa_errors(log))
    if (auto a = assign_error(e)) errors.push_back(std::move(*a));
  return errors;
}

struct Line {
  std::size_t begin = 0;
  std::size_t end = 0;  // the '\n' or the text's end
};

struct Wrap {
  std::size_t begin = 0;  // first character of the right-hand side
  std::size_t end = 0;    // one past its last character
  std::string type;
};

// Where each expression ends, for every code token it could start at: the
// first ';' or '}', or a ',' ')' or ']' outside the brackets opened after
// it (a bracket is skipped to its partner unless a ';' or '}' comes first).
// Computed once, right to left, so that no right-hand side is scanned twice.
std::vector<std::size_t> expression_ends(const CodeTokens& code) {
  const std::size_t n = code.size();
  std::vector<std::size_t> end(n + 1, n);
  std::vector<std::size_t> stop(n + 1, n);  // the first ';' or '}' at or after i
  for (std::size_t i = n; i-- > 0;) {
    const std::string_view s = code.spelling(i);
    stop[i] = (s == ";" || s == "}") ? i : stop[i + 1];
    if (s == ";" || s == "}" || s == "," || s == ")" || s == "]") {
      end[i] = i;
    } else if (s == "(" || s == "[") {
      const std::size_t p = code.partner(i);
      end[i] = p != npos && p < stop[i] ? end[p + 1] : stop[i];
    } else {
      end[i] = end[i + 1];
    }
  }
  return end;
}

// The source (comments blanked) as the conversion rewrite sees it.
class ConversionSite {
 public:
  explicit ConversionSite(const std::string& source)
      : text_(blank_comments(source)), code_(text_), ends_(expression_ends(code_)) {
    line_begins_.push_back(0);
    for (std::size_t i = 0; i < text_.size(); ++i)
      if (text_[i] == '\n') line_begins_.push_back(i + 1);
  }

  // Every initializer of each declaration of `type` whose type starts on
  // the line: `type a = x, b[2], c = y;`.
  void declaration_wraps(int line_number, const std::string& type, std::vector<Wrap>& wraps) const {
    const Line line = nth_line(line_number);
    for (std::size_t i = code_.first_at(line.begin); i < code_.size() && code_[i].begin < line.end; ++i) {
      if (code_.spelling(i) != type || (i > 0 && code_.is(i - 1, "."))) continue;
      if (!code_.is_identifier(i + 1) || code_[i + 1].begin >= line.end) continue;
      for (std::size_t k = i + 1; k < code_.size(); ++k) {
        if (code_.is_identifier(k)) ++k;
        if (code_.is(k, "[")) k = ends_[k + 1] + 1;
        if (code_.is(k, "=")) {
          wraps.push_back(rhs_after(k, type));
          k = ends_[k + 1];
        }
        if (!code_.is(k, ",")) break;
      }
    }
  }

  // The assignment statements of the line: where each '=' is and the
  // preprocessed column of its left-hand side, in order (columns increase).
  struct Assignment {
    int column = 0;
    std::size_t equals = 0;
  };
  std::vector<Assignment> assignments(int line_number) const {
    const Line line = nth_line(line_number);
    const std::vector<int> columns = preprocessed_columns(line);
    std::vector<Assignment> found;
    for (std::size_t i = code_.first_at(line.begin); i < code_.size() && code_[i].begin < line.end; ++i) {
      if (!code_.is(i, "=")) continue;
      const std::size_t start = lvalue_start(i);
      if (start == i || code_[start].begin < line.begin || !is_statement_start(start)) continue;
      found.push_back({columns[code_[start].begin - line.begin], i});
    }
    return found;
  }

  // The right-hand side after the '=' at code token `equals`.
  Wrap rhs_after(std::size_t equals, const std::string& type) const {
    const std::size_t first = equals + 1;
    if (first >= code_.size()) return {text_.size(), text_.size(), type};
    const std::size_t stop = ends_[first];
    return {code_[first].begin, stop > first ? code_[stop - 1].end : code_[first].begin, type};
  }

 private:
  Line nth_line(int line) const {
    const std::size_t index = line <= 1 ? 0 : static_cast<std::size_t>(line - 1);
    if (index >= line_begins_.size()) return {text_.size(), text_.size()};
    const std::size_t end = index + 1 < line_begins_.size() ? line_begins_[index + 1] - 1 : text_.size();
    return {line_begins_[index], end};
  }

  // The column Mesa reports for each position of the line: 1-based, a run
  // of whitespace (comments are blanked already) counting as one column, as
  // glcpp's output has it.
  std::vector<int> preprocessed_columns(const Line& line) const {
    const auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    std::vector<int> columns;
    int column = 1;
    for (std::size_t i = line.begin; i < line.end; ++i) {
      columns.push_back(column);
      if (!(blank(text_[i]) && i + 1 < line.end && blank(text_[i + 1]))) ++column;
    }
    return columns;
  }

  // The first token of the lvalue that ends before code token `end` (`a`,
  // `a.xy`, `a[i].x`); `end` itself if there is none.
  std::size_t lvalue_start(std::size_t end) const {
    std::size_t i = end;
    while (true) {
      if (i > 0 && code_.is(i - 1, "]")) {
        const std::size_t open = code_.partner(i - 1);
        if (open == npos) return 0;
        i = open;
        continue;
      }
      if (i > 0 && code_.is_identifier(i - 1)) --i;
      if (i == 0 || !code_.is(i - 1, ".")) return i;
      --i;
    }
  }

  // An assignment statement, not a declarator (`vec2 a = x, b = y;`): no
  // type name, other word (but `else`) or comma before its lvalue.
  bool is_statement_start(std::size_t start) const {
    if (start == 0) return true;
    const std::size_t before = start - 1;
    if (code_.is(before, ",")) return false;
    const bool word = code_[before].kind == TokenKind::identifier || code_[before].kind == TokenKind::number;
    return !word || code_.is(before, "else");
  }

  std::string text_;
  CodeTokens code_;
  std::vector<std::size_t> ends_;
  std::vector<std::size_t> line_begins_;
};

// The assignment nearest the error's column (the first of two as near).
std::optional<std::size_t> nearest_assignment(const std::vector<ConversionSite::Assignment>& on_line, int column) {
  if (on_line.empty()) return std::nullopt;
  const auto after = std::lower_bound(on_line.begin(), on_line.end(), column,
                                      [](const ConversionSite::Assignment& a, int c) { return a.column < c; });
  if (after == on_line.begin()) return after->equals;
  const auto before = std::prev(after);
  if (after == on_line.end() || column - before->column <= after->column - column) return before->equals;
  return after->equals;
}

// The wraps inserted in one pass; at one position, in the reverse order of
// `wraps` (an inner wrap's ')' before the outer one's).
std::string apply_wraps(const std::string& source, std::vector<Wrap> wraps) {
  std::stable_sort(wraps.begin(), wraps.end(), [](const Wrap& a, const Wrap& b) { return a.begin < b.begin; });
  wraps.erase(std::unique(wraps.begin(), wraps.end(), [](const Wrap& a, const Wrap& b) { return a.begin == b.begin; }),
              wraps.end());
  struct Insert {
    std::size_t position;
    std::size_t order;
    std::string text;
  };
  std::vector<Insert> inserts;
  for (const Wrap& w : wraps) {
    inserts.push_back({w.begin, inserts.size(), w.type + "("});
    inserts.push_back({w.end, inserts.size(), ")"});
  }
  std::sort(inserts.begin(), inserts.end(), [](const Insert& a, const Insert& b) {
    return a.position != b.position ? a.position < b.position : a.order > b.order;
  });
  std::string out;
  std::size_t copied = 0;
  for (const Insert& insert : inserts) {
    out.append(source, copied, insert.position - copied);
    out += insert.text;
    copied = insert.position;
  }
  out.append(source, copied);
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

bool same_sources(const ShaderPair& a, const ShaderPair& b) {
  return a.vertex.text == b.vertex.text && a.fragment.text == b.fragment.text;
}

bool has_version_directive(const std::string& source) {
  const std::vector<Token> tokens = tokenize_glsl(source);
  bool line_start = true;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const Token& t = tokens[i];
    if (t.kind == TokenKind::space || t.kind == TokenKind::comment) {
      if (source[t.begin] == '\n') line_start = true;
      continue;
    }
    if (line_start && t.in_directive) {  // the '#' that opens a directive
      std::size_t name = i + 1;
      while (name < tokens.size() && tokens[name].in_directive &&
             (tokens[name].kind == TokenKind::space || tokens[name].kind == TokenKind::comment))
        ++name;
      if (name < tokens.size() && tokens[name].in_directive && spelling(source, tokens[name]) == "version") return true;
    }
    line_start = false;
  }
  return false;
}

std::string with_version(const std::string& source, const std::string& version) {
  if (has_version_directive(source)) return source;
  return "#version " + version + "\n" + source;
}

std::string copy_written_varyings(const std::string& fragment_source) {
  const std::string text = blank_comments(fragment_source);
  const CodeTokens code(text);
  const Varyings written = written_varyings(code);
  const std::size_t body = main_body(code);
  if (written.empty() || body == npos) return fragment_source;
  std::string copies;
  std::map<std::size_t, std::string> declarations;  // by where they go: after the varying's declaration
  for (const auto& [name, v] : written) {
    copies += " " + copy_name(name) + " = " + name + ";";
    declarations[v.declaration_end] += " " + v.type + " " + copy_name(name) + ";";
  }
  std::string out;
  std::string_view previous;  // the last token that is not blank
  for (const Token& t : code.all()) {
    const std::string_view word = spelling(text, t);
    const auto it = t.kind == TokenKind::identifier ? written.find(word) : written.end();
    const bool copy = it != written.end() && t.begin >= it->second.declaration_end && previous != ".";
    out += copy ? copy_name(std::string(word)) : std::string(word);
    if (t.kind != TokenKind::space) previous = word;
    if (const auto d = declarations.find(t.end); d != declarations.end()) out += d->second;
    if (t.end == body) out += copies;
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
  const std::vector<AssignError> errors = assign_errors(log);
  if (errors.empty()) return source;
  const ConversionSite site(source);
  std::vector<Wrap> wraps;
  // Each line's declarations of a type, and each line's assignments, are
  // looked at once however many errors name them.
  std::set<std::pair<int, std::string>> declarations_seen;
  std::map<int, std::vector<ConversionSite::Assignment>> assignments;
  for (const AssignError& e : errors) {
    if (e.initializer) {
      if (declarations_seen.insert({e.line, e.to}).second) site.declaration_wraps(e.line, e.to, wraps);
      continue;
    }
    auto it = assignments.find(e.line);
    if (it == assignments.end()) it = assignments.emplace(e.line, site.assignments(e.line)).first;
    if (const auto equals = nearest_assignment(it->second, e.column)) wraps.push_back(site.rhs_after(*equals, e.to));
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
