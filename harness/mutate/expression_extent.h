#pragma once
// Where operands, terms and expressions begin and end in GLSL's code tokens
// (GLSL 1.10 specification, section 5.1: precedence). Enough of the grammar
// for the mutation operators: brackets are skipped through their partners,
// and an expression stops at a token of lower precedence than what is asked.
#include <cstddef>

#include "grade/glsl_tokens.h"

namespace sheen {

// Token i ends an operand: a name (not a keyword such as `return`), a
// number, ')' or ']'.
bool ends_operand(const CodeTokens& t, std::size_t i);
// Token i is a binary operator: one that an operand precedes.
bool is_binary(const CodeTokens& t, std::size_t i);
// Token i is a binary + or -.
bool is_additive(const CodeTokens& t, std::size_t i);

// The term of an additive chain that ends just before token `op` (a binary
// + or -): the index of its first token; CodeTokens::npos where brackets do
// not nest.
std::size_t term_begin(const CodeTokens& t, std::size_t op);
// The term that starts just after `op`: one past its last token.
std::size_t term_end(const CodeTokens& t, std::size_t op);
// An assignment-level expression that starts at `first`: one past its last
// token (the next ',', ';' or unmatched closing bracket).
std::size_t expression_end(const CodeTokens& t, std::size_t first);

}  // namespace sheen
