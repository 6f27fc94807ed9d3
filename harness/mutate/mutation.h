#pragma once
// One mutation of a shader's source: an operator applied at one site, as a
// replacement of one byte range (docs/sensitivity.md, "Operators").
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sheen {

// The operators of issue 17's benchmark, in the order they are generated.
enum class MutationOperator {
  constant_scale,   // a floating constant times (1 +- e), e in {2%, 5%, 10%}
  operator_swap,    // a binary + <-> -, * <-> / (and +=, -=, *=, /=)
  term_drop,        // one term of an additive chain left out
  call_removal,     // normalize(x) -> x (also *Normalize), max(a,b) -> a, clamp(x,a,b) -> x
  swizzle_permute,  // .xyz -> another order of the same components
  comparison_flip,  // < <-> >=, > <-> <=, == <-> !=
  sign_flip,        // a unary minus removed, or a whole expression negated
};

inline constexpr MutationOperator kAllMutationOperators[] = {
    MutationOperator::constant_scale,  MutationOperator::operator_swap,   MutationOperator::term_drop,
    MutationOperator::call_removal,    MutationOperator::swizzle_permute, MutationOperator::comparison_flip,
    MutationOperator::sign_flip};

const char* operator_name(MutationOperator op);  // "constant_scale", ...
// The operator of that name; nullopt for an unknown one.
std::optional<MutationOperator> parse_operator(std::string_view name);

struct Mutation {
  MutationOperator op = MutationOperator::constant_scale;
  std::size_t begin = 0;  // bytes [begin, end) of the source are replaced
  std::size_t end = 0;
  std::string replacement;
  int line = 0;  // 1-based line of `begin`
};

// The source with the mutation applied.
std::string apply_mutation(std::string_view source, const Mutation& mutation);
// "LMd.rgb * diffuse -> (nothing)": the replaced text (blanks collapsed,
// long ones shortened) and its replacement, one line.
std::string describe_mutation(std::string_view source, const Mutation& mutation);

}  // namespace sheen
