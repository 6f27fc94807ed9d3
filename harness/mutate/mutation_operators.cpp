#include "mutate/mutation_operators.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <string>

#include "mutate/expression_extent.h"

namespace sheen {

namespace {

struct Sites {
  std::string_view source;
  const CodeTokens& t;
  MutationOperator op;
  std::vector<Mutation>& out;

  // Replaces code tokens [first, last) (bytes from the first's begin to
  // the last's end) by `text`.
  void replace(std::size_t first, std::size_t last, std::string text) {
    Mutation m;
    m.op = op;
    m.begin = t[first].begin;
    m.end = t[last - 1].end;
    m.replacement = std::move(text);
    m.line = 1 + static_cast<int>(std::count(source.begin(), source.begin() + static_cast<long>(m.begin), '\n'));
    out.push_back(std::move(m));
  }
  std::string text(std::size_t first, std::size_t last) const {
    return std::string(source.substr(t[first].begin, t[last - 1].end - t[first].begin));
  }
};

// GLSL 1.10 section 4.1.4: a floating constant has a '.' or an exponent;
// integers (sizes, indices) are left alone.
bool is_float_literal(std::string_view s) {
  if (s.size() > 1 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) return false;
  return s.find_first_of(".eE") != std::string_view::npos;
}

// The shortest text that reads back as `value` in float precision and is a
// floating constant (a '.' or an exponent).
std::string float_literal(double value) {
  std::string s = fmt::format("{:.9g}", value);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

void scale_constants(Sites& s) {
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (s.t[i].kind != TokenKind::number || !is_float_literal(s.t.spelling(i))) continue;
    const double value = std::strtod(std::string(s.t.spelling(i)).c_str(), nullptr);
    if (value == 0.0) continue;  // scales to itself
    for (double step : kConstantSteps)
      for (double sign : {1.0, -1.0}) s.replace(i, i + 1, float_literal(value * (1.0 + sign * step)));
  }
}

void swap_operators(Sites& s) {
  static const std::pair<std::string_view, std::string_view> kSwaps[] = {
      {"+", "-"}, {"-", "+"}, {"*", "/"}, {"/", "*"}, {"+=", "-="}, {"-=", "+="}, {"*=", "/="}, {"/=", "*="}};
  for (std::size_t i = 0; i < s.t.size(); ++i)
    for (const auto& [from, to] : kSwaps)
      if (s.t.is(i, from) && (from.size() == 2 || is_binary(s.t, i))) s.replace(i, i + 1, std::string(to));
}

// A chain t0 op1 t1 ... opN tN gives N + 1 mutants: each opK tK left out,
// and t0 left out ("- t1" keeps its sign when op1 is '-').
void drop_terms(Sites& s) {
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (!is_additive(s.t, i)) continue;
    const std::size_t begin = term_begin(s.t, i), end = term_end(s.t, i);
    if (begin == CodeTokens::npos || end == CodeTokens::npos || begin == i || end == i + 1) continue;
    const bool chain_starts = begin == 0 || !is_additive(s.t, begin - 1);
    if (chain_starts) {
      if (s.t.is(i, "+")) s.replace(begin, i + 1, "");
      else s.replace(begin, i, "");
    }
    s.replace(i, end, "");
  }
}

// A call's arguments: [first, last) token ranges split at the commas
// between the brackets open and open's partner.
std::vector<std::pair<std::size_t, std::size_t>> call_arguments(const CodeTokens& t, std::size_t open) {
  std::vector<std::pair<std::size_t, std::size_t>> args;
  const std::size_t close = t.partner(open);
  std::size_t first = open + 1;
  for (std::size_t j = open + 1; j <= close; ++j) {
    if (t.is(j, "(") || t.is(j, "[")) {
      j = t.partner(j);
      continue;
    }
    if (j == close || t.is(j, ",")) {
      if (j > first) args.push_back({first, j});
      first = j + 1;
    }
  }
  return args;
}

// Token i names a function called there (not declared: `vec3 f(` is a
// declaration, `return f(` a call).
bool is_call(const CodeTokens& t, std::size_t i) {
  if (!t.is_identifier(i) || !t.is(i + 1, "(") || t.partner(i + 1) == CodeTokens::npos) return false;
  return i == 0 || !t.is_identifier(i - 1) || t.is(i - 1, "return");
}

// How many arguments a call removal needs, 0 if the name is none of them.
std::size_t removable_arity(std::string_view name) {
  constexpr std::string_view kSuffix = "Normalize";  // safeNormalize & co.: the course's normalize
  if (name == "normalize" || (name.size() > kSuffix.size() && name.ends_with(kSuffix))) return 1;
  if (name == "max") return 2;
  if (name == "clamp") return 3;
  return 0;
}

void remove_calls(Sites& s) {
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (!is_call(s.t, i)) continue;
    const std::size_t arity = removable_arity(s.t.spelling(i));
    const auto args = call_arguments(s.t, i + 1);
    if (arity == 0 || args.size() != arity) continue;
    s.replace(i, s.t.partner(i + 1) + 1, "(" + s.text(args[0].first, args[0].second) + ")");
  }
}

bool is_swizzle(std::string_view name) {
  if (name.size() < 2 || name.size() > 4) return false;
  for (std::string_view set : {"xyzw", "rgba", "stpq"})
    if (name.find_first_not_of(set) == std::string_view::npos) return true;
  return false;
}

void permute_swizzles(Sites& s) {
  for (std::size_t i = 1; i + 1 < s.t.size(); ++i) {
    if (!s.t.is(i, ".") || !ends_operand(s.t, i - 1) || !s.t.is_identifier(i + 1)) continue;
    const std::string original(s.t.spelling(i + 1));
    if (!is_swizzle(original)) continue;
    std::string order = original;
    std::sort(order.begin(), order.end());
    do {
      if (order != original) s.replace(i + 1, i + 2, order);
    } while (std::next_permutation(order.begin(), order.end()));
  }
}

void flip_comparisons(Sites& s) {
  static const std::pair<std::string_view, std::string_view> kNegations[] = {
      {"<", ">="}, {">=", "<"}, {">", "<="}, {"<=", ">"}, {"==", "!="}, {"!=", "=="}};
  for (std::size_t i = 0; i < s.t.size(); ++i)
    for (const auto& [from, to] : kNegations)
      if (s.t.is(i, from)) s.replace(i, i + 1, std::string(to));
}

// Where a whole expression starts: after an assignment or `return`, or as
// a call's argument.
std::vector<std::pair<std::size_t, std::size_t>> negatable_expressions(const CodeTokens& t) {
  std::vector<std::pair<std::size_t, std::size_t>> found;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const bool assigns = t.is(i, "=") || t.is(i, "+=") || t.is(i, "-=") || t.is(i, "*=") || t.is(i, "/=");
    if (assigns || t.is(i, "return")) {
      const std::size_t end = expression_end(t, i + 1);
      if (end != CodeTokens::npos && end > i + 1) found.push_back({i + 1, end});
    } else if (is_call(t, i)) {
      for (const auto& arg : call_arguments(t, i + 1)) found.push_back(arg);
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

void flip_signs(Sites& s) {
  std::vector<std::pair<std::size_t, std::size_t>> sites;  // (first token, last + 1; 0 = remove the minus)
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (s.t.is(i, "-") && !is_binary(s.t, i)) sites.push_back({i, 0});
  for (const auto& e : negatable_expressions(s.t)) sites.push_back(e);
  std::sort(sites.begin(), sites.end());
  for (const auto& [first, last] : sites) {
    if (last == 0) s.replace(first, first + 1, "");
    else s.replace(first, last, "-(" + s.text(first, last) + ")");
  }
}

}  // namespace

std::vector<Mutation> mutations_of(std::string_view source, MutationOperator op) {
  const CodeTokens tokens(source);
  std::vector<Mutation> out;
  Sites sites{source, tokens, op, out};
  switch (op) {
    case MutationOperator::constant_scale: scale_constants(sites); break;
    case MutationOperator::operator_swap: swap_operators(sites); break;
    case MutationOperator::term_drop: drop_terms(sites); break;
    case MutationOperator::call_removal: remove_calls(sites); break;
    case MutationOperator::swizzle_permute: permute_swizzles(sites); break;
    case MutationOperator::comparison_flip: flip_comparisons(sites); break;
    case MutationOperator::sign_flip: flip_signs(sites); break;
  }
  return out;
}

std::vector<Mutation> generate_mutations(std::string_view source, const std::vector<MutationOperator>& operators) {
  std::vector<Mutation> all;
  std::set<std::string> texts{std::string(source)};
  for (MutationOperator op : kAllMutationOperators) {
    if (std::find(operators.begin(), operators.end(), op) == operators.end()) continue;
    for (Mutation& m : mutations_of(source, op))
      if (texts.insert(apply_mutation(source, m)).second) all.push_back(std::move(m));
  }
  return all;
}

}  // namespace sheen
