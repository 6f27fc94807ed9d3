// The leniency rewriter, the loop counter and the log reader on hostile
// text (docs/reliability.md, promise 6): inputs that overflowed the stack of
// the std::regex they replaced, or would take quadratic time. Each runs on a
// megabyte; the assertions are on the results (a quadratic scan would not
// finish within ctest's limit).
#include <gtest/gtest.h>

#include <string>

#include "grade/compiler_log.h"
#include "grade/glsl_tokens.h"
#include "grade/leniency.h"
#include "grade/loop_counter.h"
#include "grade/submitted_source.h"

namespace sheen {
namespace {

constexpr std::size_t kMegabyte = 1 << 20;

TEST(LeniencyHostile, WrittenVaryingFollowedBy30000Spaces) {
  const std::string src = "varying vec3 a;\nvoid main() { a" + std::string(30000, ' ') + "= vec3(1.0); }\n";
  const std::string out = copy_written_varyings(src);
  EXPECT_NE(out.find("{ sheen_a = a; sheen_a"), std::string::npos);
  EXPECT_NE(out.find("varying vec3 a; vec3 sheen_a;"), std::string::npos);
  const std::string log = "0:2(15): error: value of type float cannot be assigned to variable of type vec3\n";
  EXPECT_NE(make_conversions_explicit(src, log).find("= vec3(vec3(1.0))"), std::string::npos);
}

TEST(LeniencyHostile, MegabyteComment) {
  const std::string body = "varying vec3 a;\nvoid main() { a = vec3(1.0); gl_FragColor = vec4(a, 1.0); }\n";
  const std::string src = "/*" + std::string(kMegabyte, 'x') + "*/\n" + body + "//" + std::string(kMegabyte, '=');
  const std::string out = copy_written_varyings(src);
  EXPECT_EQ(out.size(), src.size() + std::string(" vec3 sheen_a; sheen_a = a;").size() + 12);  // "sheen_" twice
  EXPECT_EQ(out.find('x'), std::string::npos);  // comments blanked
  EXPECT_FALSE(has_version_directive("/*" + std::string(kMegabyte, '\n') + "*/ x\n"));
  EXPECT_TRUE(has_version_directive("/*" + std::string(kMegabyte, ' ') + "*/ #version 120\n"));
  const std::string log = "0:3(15): error: value of type vec4 cannot be assigned to variable of type vec3\n";
  EXPECT_EQ(make_conversions_explicit(src, log).size(), src.size() + 6);  // "vec3(" and ")"
}

TEST(LeniencyHostile, DeepNestingAndUnbalancedBrackets) {
  const std::size_t depth = 100000;
  const std::string nested = "void main() { vec3 c = " + std::string(depth, '(') + "x" + std::string(depth, ')') + "; }\n";
  const std::string log = "0:1(15): error: initializer of type vec4 cannot be assigned to variable of type vec3\n";
  const std::string out = make_conversions_explicit(nested, log);
  EXPECT_EQ(out.size(), nested.size() + 6);
  EXPECT_NE(out.find("= vec3(((("), std::string::npos);
  // Unbalanced: opened only, closed only, crossed.
  for (const std::string& brackets : {std::string(depth, '['), std::string(depth, ']'), std::string(depth, '{'),
                                      std::string(depth, '}'), std::string("([") + std::string(depth, ')')}) {
    const std::string src = "varying vec3 a;\nvoid main() { a = " + brackets + "; a" + brackets + " = b; }\n";
    EXPECT_NE(copy_written_varyings(src).find("sheen_a ="), std::string::npos);
    const std::string line1 = "0:2(15): error: value of type vec4 cannot be assigned to variable of type vec3\n";
    EXPECT_GE(make_conversions_explicit(src, line1).size(), src.size());
    EXPECT_EQ(with_loop_counters({{"v", src}, {"f", src}}).fragment.text, src);  // no loop
  }
}

// One line with 100 000 failing assignments and as many errors naming it: each
// error finds its assignment by column without rescanning the line.
TEST(LeniencyHostile, ManyErrorsOnOneLine) {
  const int count = 100000;
  std::string line = "void main() {";
  std::string log;
  for (int i = 0; i < count; ++i) {
    log += "0:1(" + std::to_string(line.size() + 2) + "): error: value of type vec4 cannot be assigned to variable of type vec3\n";
    line += " c = d;";
  }
  const std::string out = make_conversions_explicit(line + " }\n", log);
  std::size_t wrapped = 0;
  for (std::size_t at = out.find("vec3(d)"); at != std::string::npos; at = out.find("vec3(d)", at + 1)) ++wrapped;
  EXPECT_EQ(wrapped, static_cast<std::size_t>(count));
}

TEST(LeniencyHostile, ManyVaryingsAndLoops) {
  std::string src = "varying vec3";
  std::string body;
  for (int i = 0; i < 50000; ++i) {
    src += (i ? ", v" : " v") + std::to_string(i);
    body += " v" + std::to_string(i) + " += 1.0; while (x) {}";
  }
  src += ";\nvoid main() {" + body + " }\n";
  const std::string out = copy_written_varyings(src);
  EXPECT_NE(out.find("vec3 sheen_v49999;"), std::string::npos);
  EXPECT_NE(out.find(" sheen_v49999 += 1.0;"), std::string::npos);
  const ShaderPair counted = with_loop_counters({{"v", "void main() {}"}, {"f", src}});
  std::size_t ticks = 0;
  for (std::size_t at = counted.fragment.text.find("(x) && sheen_loop_tick()"); at != std::string::npos;
       at = counted.fragment.text.find("(x) && sheen_loop_tick()", at + 1))
    ++ticks;
  EXPECT_EQ(ticks, 50000u);
}

TEST(LeniencyHostile, LogNumbersTooLargeAndLongDigitRuns) {
  EXPECT_EQ(first_log_line("0:99999999999999999999(3): error: x\n"), std::nullopt);
  EXPECT_EQ(first_log_line("0:12(3): error: x"), 12);
  EXPECT_EQ(first_log_line("0(7) : error C0000: x"), 7);
  const std::string digits(kMegabyte, '7');
  EXPECT_EQ(first_log_line(digits + ":" + digits + "(" + digits), std::nullopt);
  EXPECT_EQ(first_log_line(digits + " 0:5(1): error"), 5);
  EXPECT_TRUE(mesa_errors(std::string(kMegabyte, ':') + "(").empty());
}

TEST(LeniencyHostile, ByteOrderMarkAndNulBytes) {
  EXPECT_EQ(course_compiler_input("\xEF\xBB\xBFvoid main() {}"), "void main() {}");
  EXPECT_EQ(course_compiler_input("void main() {} \xEF\xBB\xBF"), "void main() {} \xEF\xBB\xBF");  // only at the start
  const char comment_nuls[] = "// a\0b\nvoid main() {} /* \0 */\n";
  const std::string in_comment(comment_nuls, sizeof comment_nuls - 1);
  EXPECT_EQ(course_compiler_input(in_comment), std::string("// a b\nvoid main() {} /*   */\n"));
  EXPECT_EQ(first_nul_line(course_compiler_input(in_comment)), std::nullopt);
  const char code_nul[] = "void main()\n{\n  x\0;\n}\n";
  const std::string in_code(code_nul, sizeof code_nul - 1);
  EXPECT_EQ(first_nul_line(in_code), 3);
  EXPECT_EQ(first_nul_line(std::string(kMegabyte, '\n') + std::string(1, '\0')), static_cast<int>(kMegabyte) + 1);
}

TEST(LeniencyHostile, FragmentOutputIsFoundInCodeOrMacrosOnly) {
  EXPECT_TRUE(writes_fragment_output("void main() { gl_FragColor = vec4(1.0); }"));
  EXPECT_TRUE(writes_fragment_output("void main() { gl_FragData[0] = vec4(1.0); }"));
  EXPECT_TRUE(writes_fragment_output("#define OUT gl_FragColor\nvoid main() { OUT = vec4(1.0); }"));
  EXPECT_FALSE(writes_fragment_output("// gl_FragColor = vec4(1.0);\nvoid main() { vec4 gl_FragColorX; }"));
}

}  // namespace
}  // namespace sheen
