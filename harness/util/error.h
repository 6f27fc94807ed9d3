#pragma once
// Errors that reach the user. Every message is one line that names the file
// (or option) and what is wrong; the exit code is documented in README.md.
#include <stdexcept>
#include <string>

namespace sheen {

enum class ExitCode : int {
  ok = 0,
  // 1 is reserved for "ran, but a check failed" (sheen check, sheen grade).
  usage = 2,        // bad command line
  input = 3,        // unreadable or invalid scene, image, shader file or asset
  no_context = 4,   // no EGL display / device / OpenGL context
  shader = 5,       // shader compile or link error
  gl_error = 6,     // glGetError after a draw, or an incomplete framebuffer
  output = 7,       // an output file could not be written
  out_of_memory = 8,  // std::bad_alloc: the inputs are within their limits, the memory is not
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

}  // namespace sheen
