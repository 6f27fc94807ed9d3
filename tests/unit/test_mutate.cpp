// sheen mutate: the operators on token streams, and one small run of the
// benchmark on task 2 (docs/sensitivity.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "mutate/kill_rate.h"
#include "mutate/mutant_run.h"
#include "mutate/mutation_operators.h"

namespace sheen {
namespace {

// One line of each construct the operators look for, plus a comment and a
// preprocessor line that must never be mutated.
constexpr const char* kSnippet =
    "#define K 3.0\n"
    "// 2.0 + x\n"
    "void main() { float d = max(L.z, 0.0); gl_FragColor = vec4(a.rgb + b * d - c, 1.0); }\n";

std::vector<std::string> mutated_texts(const std::string& source, MutationOperator op) {
  std::vector<std::string> texts;
  for (const Mutation& m : mutations_of(source, op)) texts.push_back(apply_mutation(source, m));
  return texts;
}

std::string code_of(const std::string& text) { return text.substr(text.find("void")); }

TEST(MutationOperators, CountsOnAKnownSnippet) {
  EXPECT_EQ(mutations_of(kSnippet, MutationOperator::constant_scale).size(), 6u);  // 1.0 only: 0.0 scales to itself
  EXPECT_EQ(mutations_of(kSnippet, MutationOperator::operator_swap).size(), 3u);   // + * -
  EXPECT_EQ(mutations_of(kSnippet, MutationOperator::term_drop).size(), 3u);       // three terms
  EXPECT_EQ(mutations_of(kSnippet, MutationOperator::call_removal).size(), 1u);    // max, not vec4
  EXPECT_EQ(mutations_of(kSnippet, MutationOperator::swizzle_permute).size(), 5u);  // .rgb, not .z
  EXPECT_EQ(mutations_of(kSnippet, MutationOperator::comparison_flip).size(), 0u);
  // The initialiser, max's two arguments, the assigned vec4 and its two arguments.
  EXPECT_EQ(mutations_of(kSnippet, MutationOperator::sign_flip).size(), 6u);
  for (MutationOperator op : kAllMutationOperators)
    for (const Mutation& m : mutations_of(kSnippet, op)) EXPECT_EQ(m.line, 3) << operator_name(op);
}

TEST(MutationOperators, TermDropLeavesOutOneTermOfTheChain) {
  const auto texts = mutated_texts(kSnippet, MutationOperator::term_drop);
  ASSERT_EQ(texts.size(), 3u);
  EXPECT_NE(code_of(texts[0]).find("vec4( b * d - c, 1.0)"), std::string::npos) << texts[0];
  EXPECT_NE(code_of(texts[1]).find("vec4(a.rgb  - c, 1.0)"), std::string::npos) << texts[1];
  EXPECT_NE(code_of(texts[2]).find("vec4(a.rgb + b * d , 1.0)"), std::string::npos) << texts[2];
}

TEST(MutationOperators, SwapsAndFlips) {
  const std::string source = "float f() { return x < y ? -u / v : w; }";
  const auto swaps = mutated_texts(source, MutationOperator::operator_swap);
  ASSERT_EQ(swaps.size(), 1u);  // the unary minus is no binary operator
  EXPECT_EQ(swaps[0], "float f() { return x < y ? -u * v : w; }");
  const auto flips = mutated_texts(source, MutationOperator::comparison_flip);
  ASSERT_EQ(flips.size(), 1u);
  EXPECT_EQ(flips[0], "float f() { return x >= y ? -u / v : w; }");
  const auto signs = mutated_texts(source, MutationOperator::sign_flip);
  ASSERT_EQ(signs.size(), 2u);  // the minus removed, the returned value negated
  EXPECT_EQ(signs[0], "float f() { return -(x < y ? -u / v : w); }");
  EXPECT_EQ(signs[1], "float f() { return x < y ? u / v : w; }");
}

TEST(MutationOperators, ConstantsScaleToFloatLiterals) {
  const auto texts = mutated_texts("float x = 2.0 * y[3];", MutationOperator::constant_scale);
  const std::vector<std::string> expected{"float x = 2.04 * y[3];", "float x = 1.96 * y[3];",
                                          "float x = 2.1 * y[3];",  "float x = 1.9 * y[3];",
                                          "float x = 2.2 * y[3];",  "float x = 1.8 * y[3];"};
  EXPECT_EQ(texts, expected);  // the integer index is left alone
}

TEST(MutationOperators, CallRemovalKeepsTheFirstArgumentAndSkipsDeclarations) {
  const std::string source = "vec3 safeNormalize(vec3 v) { return v; } vec3 f() { return clamp(safeNormalize(n), 0.0, 1.0); }";
  const auto texts = mutated_texts(source, MutationOperator::call_removal);
  ASSERT_EQ(texts.size(), 2u);
  for (const std::string& text : texts) EXPECT_EQ(text.rfind("vec3 safeNormalize(vec3 v) { return v; }", 0), 0u) << text;
  EXPECT_NE(texts[0].find("return (safeNormalize(n));"), std::string::npos) << texts[0];
  EXPECT_NE(texts[1].find("return clamp((n), 0.0, 1.0);"), std::string::npos) << texts[1];
}

TEST(MutationOperators, GeneratedMutantsAreDistinctTexts) {
  const auto all = generate_mutations(kSnippet, {std::begin(kAllMutationOperators), std::end(kAllMutationOperators)});
  std::vector<std::string> texts;
  for (const Mutation& m : all) texts.push_back(apply_mutation(kSnippet, m));
  std::sort(texts.begin(), texts.end());
  EXPECT_EQ(std::adjacent_find(texts.begin(), texts.end()), texts.end());
  EXPECT_EQ(std::count(texts.begin(), texts.end(), std::string(kSnippet)), 0);
  EXPECT_EQ(all.size(), 24u);  // 6 + 3 + 3 + 1 + 5 + 0 + 6: none coincide here
}

// Task 2 with two operators: the diffuse term's drop is killed in every
// scene, the alpha constant's scaling changes no pixel (equivalent), and
// the unmodified shader passes its nine scenes.
TEST(MutateRun, Task2DiffuseDropIsKilledAndAlphaScaleIsEquivalent) {
  MutateOptions o;
  o.tasks = {"02"};
  o.operators = {MutationOperator::term_drop, MutationOperator::constant_scale};
  std::ostringstream progress;
  const MutateRun run = run_mutants(o, progress);
  ASSERT_EQ(run.references.size(), 9u);
  for (const SceneOutcome& r : run.references) EXPECT_EQ(r.verdict, Verdict::pass) << r.scene;
  const auto find = [&](const std::string& description) {
    return std::find_if(run.mutants.begin(), run.mutants.end(),
                        [&](const MutantOutcome& m) { return m.description == description; });
  };
  const auto diffuse = find("+ LMd.rgb * diffuse -> (nothing)");
  ASSERT_NE(diffuse, run.mutants.end());
  EXPECT_TRUE(diffuse->visible());
  EXPECT_FALSE(diffuse->equivalent());
  EXPECT_EQ(diffuse->scenes_with(Verdict::fail), 9);
  const auto alpha = find("1.0 -> 1.1");
  ASSERT_NE(alpha, run.mutants.end());
  EXPECT_TRUE(alpha->equivalent());
  EXPECT_FALSE(alpha->killed());
  const KillRate all = overall_kill_rate(run.mutants);
  EXPECT_EQ(all.mutants, 14);  // 12 constant scalings (1.0e-30 and 1.0), 2 term drops
  EXPECT_EQ(all.equivalent, 12);
  EXPECT_EQ(all.killed, 2);
}

}  // namespace
}  // namespace sheen
