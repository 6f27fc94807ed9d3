#pragma once
// A linked GLSL program and what the renderer needs to know about it: its
// active uniforms (which decide the textures a scene builds) and their
// locations. A uniform a shader does not use is skipped, as the course did.
#include <epoxy/gl.h>

#include <map>
#include <string>
#include <vector>

#include "gl/gl_renderer.h"

namespace sheen {

struct ActiveUniform {
  GLint location = -1;
  GLenum type = 0;
};

class GlProgram {
 public:
  // Compiles and links; attribute_name is bound to generic attribute 0 before
  // linking. Throws ShaderError naming the file and the first log line.
  GlProgram(const ShaderPair& shaders, const char* attribute_name);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  GLuint id() const { return id_; }
  bool uses(const std::string& name) const { return uniforms_.count(name) != 0; }
  GLint location(const std::string& name) const;  // -1 when not active
  const std::map<std::string, ActiveUniform>& uniforms() const { return uniforms_; }
  const std::string& info_log() const { return log_; }  // warnings of a successful build

 private:
  GLuint id_ = 0;
  std::map<std::string, ActiveUniform> uniforms_;
  std::string log_;
};

bool is_sampler_type(GLenum type);

}  // namespace sheen
