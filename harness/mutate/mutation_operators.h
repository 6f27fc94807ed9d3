#pragma once
// The mutants of a shader: every site of every operator, generated from the
// operators' definitions (docs/sensitivity.md, "Operators"), never picked by
// hand. Works on the code tokens of grade/glsl_tokens.h: comments and
// preprocessor lines are never mutated.
#include <string_view>
#include <vector>

#include "mutate/mutation.h"

namespace sheen {

// The relative steps of constant_scale: each constant is scaled by
// 1 + e and 1 - e for each of them.
inline constexpr double kConstantSteps[] = {0.02, 0.05, 0.10};

// The mutations of one operator, in source order.
std::vector<Mutation> mutations_of(std::string_view source, MutationOperator op);
// All of the given operators', operator by operator (kAllMutationOperators'
// order), each in source order. No two mutations give the same text.
std::vector<Mutation> generate_mutations(std::string_view source, const std::vector<MutationOperator>& operators);

}  // namespace sheen
