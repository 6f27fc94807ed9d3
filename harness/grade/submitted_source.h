#pragma once
// A student's shader file as the course's compiler (NVIDIA's) took it, and
// what the grader tells before compiling it (docs/grading.md, "Statuses").
#include <optional>
#include <string>

namespace sheen {

// A leading UTF-8 byte order mark dropped and NUL bytes inside comments made
// spaces, as NVIDIA's compiler read them; Mesa reads the source as a C
// string, so a NUL would end it.
std::string course_compiler_input(const std::string& text);

// The 1-based line of the first NUL byte outside comments, if any.
std::optional<int> first_nul_line(const std::string& text);

// Whether a fragment shader names gl_FragColor or gl_FragData anywhere (in
// code or in a macro): one that does not leaves its colour undefined.
bool writes_fragment_output(const std::string& fragment);

}  // namespace sheen
