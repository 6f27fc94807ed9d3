// libFuzzer harness: the leniency rewriter (grade/leniency.h), every function
// it declares, on a student's text. The input is NUL-separated:
//   fragment source \0 vertex source \0 compile log
// The log drives make_conversions_explicit and the retry of
// first_accepted_variant, whose attempt here refuses every variant with that
// log, naming the fragment and the vertex shader in turn, so every rewrite
// and every conversion round runs. A finding: a crash (a stack overflow
// included), a sanitizer report, a slow input (-timeout), any exception but
// sheen::Error, or a versioned source that has_version_directive misses.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "grade/leniency.h"
#include "finding.h"
#include "split_input.h"
#include "util/error.h"

namespace {

// An attempt that never compiles: each refusal names the other shader.
sheen::ShaderAttempt refusing_attempt(const std::string& log) {
  return [log, count = 0](const sheen::ShaderPair& pair) mutable {
    const auto& file = (count++ % 2 == 0) ? pair.fragment.path : pair.vertex.path;
    throw sheen::ShaderError(file.string() + ": compile error", log, file);
  };
}

void rewrite(const std::string& fragment, const std::string& vertex, const std::string& log) {
  const sheen::ShaderPair pair{{"task.vert", vertex}, {"task.frag", fragment}};
  if (!sheen::has_version_directive(sheen::with_version(fragment, "120"))) {
    sheen::fuzz::finding("with_version(source, \"120\") has no #version directive");
  }
  (void)sheen::copy_written_varyings(fragment);
  (void)sheen::make_conversions_explicit(fragment, log);
  (void)sheen::make_conversions_explicit(vertex, log);
  (void)sheen::shader_variants(pair, /*strict=*/true);
  (void)sheen::shader_variants(pair, /*strict=*/false);
  const sheen::LeniencyOutcome outcome = sheen::first_accepted_variant(pair, false, refusing_attempt(log));
  if (outcome.accepted || !outcome.original_error) {
    sheen::fuzz::finding("a variant was accepted although every attempt failed");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = sheen::fuzz::split_input(data, size, '\0');
  try {
    rewrite(parts.front(), sheen::fuzz::field(parts, 1), sheen::fuzz::field(parts, 2));
  } catch (const sheen::Error&) {
    // sheen's own error type: the grader reports it as the task's error.
  } catch (const std::exception& e) {
    sheen::fuzz::finding(std::string("the leniency rewriter threw ") + e.what() + " (the task would crash)");
  }
  return 0;
}
