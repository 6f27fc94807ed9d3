#include "mutate/mutation.h"

#include <fmt/format.h>

namespace sheen {

namespace {

constexpr std::size_t kDescribedChars = 48;

// Blanks and newlines as single spaces, at most kDescribedChars characters.
std::string one_line(std::string_view text) {
  std::string line;
  for (char c : text) {
    const bool blank = c == ' ' || c == '\t' || c == '\n' || c == '\r';
    if (blank && (line.empty() || line.back() == ' ')) continue;
    line += blank ? ' ' : c;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  if (line.size() > kDescribedChars) line = line.substr(0, kDescribedChars - 3) + "...";
  return line;
}

}  // namespace

const char* operator_name(MutationOperator op) {
  switch (op) {
    case MutationOperator::constant_scale: return "constant_scale";
    case MutationOperator::operator_swap: return "operator_swap";
    case MutationOperator::term_drop: return "term_drop";
    case MutationOperator::call_removal: return "call_removal";
    case MutationOperator::swizzle_permute: return "swizzle_permute";
    case MutationOperator::comparison_flip: return "comparison_flip";
    case MutationOperator::sign_flip: return "sign_flip";
  }
  return "?";
}

std::optional<MutationOperator> parse_operator(std::string_view name) {
  for (MutationOperator op : kAllMutationOperators)
    if (name == operator_name(op)) return op;
  return std::nullopt;
}

std::string apply_mutation(std::string_view source, const Mutation& m) {
  std::string text(source.substr(0, m.begin));
  text += m.replacement;
  text += source.substr(m.end);
  return text;
}

std::string describe_mutation(std::string_view source, const Mutation& m) {
  const std::string replacement = one_line(m.replacement);
  return fmt::format("{} -> {}", one_line(source.substr(m.begin, m.end - m.begin)),
                     replacement.empty() ? "(nothing)" : replacement);
}

}  // namespace sheen
