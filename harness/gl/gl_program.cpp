#include "gl/gl_program.h"

#include <fmt/format.h>

namespace sheen {
namespace {

// The info log of a shader or program, without trailing NULs and newlines.
template <class GetIv, class GetLog>
std::string info_log(GLuint object, GetIv get_iv, GetLog get_log) {
  GLint length = 0;
  get_iv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) get_log(object, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string shader_log(GLuint shader) { return info_log(shader, glGetShaderiv, glGetShaderInfoLog); }
std::string program_log(GLuint program) { return info_log(program, glGetProgramiv, glGetProgramInfoLog); }

std::string first_line(const std::string& text) {
  auto end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

GLuint compile(GLenum stage, const ShaderSource& source, std::string& log) {
  GLuint shader = glCreateShader(stage);
  const char* text = source.text.c_str();
  const auto length = static_cast<GLint>(source.text.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  std::string this_log = shader_log(shader);
  if (!ok) {
    glDeleteShader(shader);
    throw ShaderError(fmt::format("{}: compile error: {}", source.path.string(), first_line(this_log)), this_log,
                      source.path);
  }
  if (!this_log.empty()) log += source.path.string() + ": " + this_log + "\n";
  return shader;
}

}  // namespace

bool is_sampler_type(GLenum type) {
  switch (type) {
    case GL_SAMPLER_1D: case GL_SAMPLER_2D: case GL_SAMPLER_3D: case GL_SAMPLER_CUBE:
    case GL_SAMPLER_1D_SHADOW: case GL_SAMPLER_2D_SHADOW: case GL_SAMPLER_2D_RECT:
    case GL_SAMPLER_1D_ARRAY: case GL_SAMPLER_2D_ARRAY: case GL_SAMPLER_CUBE_MAP_ARRAY:
    case GL_SAMPLER_BUFFER: case GL_INT_SAMPLER_2D: case GL_UNSIGNED_INT_SAMPLER_2D:
      return true;
    default:
      return false;
  }
}

GlProgram::GlProgram(const ShaderPair& shaders, const char* attribute_name) {
  GLuint vertex = compile(GL_VERTEX_SHADER, shaders.vertex, log_);
  GLuint fragment = 0;
  try {
    fragment = compile(GL_FRAGMENT_SHADER, shaders.fragment, log_);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vertex);
  glAttachShader(id_, fragment);
  glBindAttribLocation(id_, 0, attribute_name);
  glLinkProgram(id_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  std::string link_log = program_log(id_);
  if (!ok) {
    glDeleteProgram(id_);
    id_ = 0;
    throw ShaderError(fmt::format("{} + {}: link error: {}", shaders.vertex.path.string(),
                                  shaders.fragment.path.string(), first_line(link_log)),
                      link_log, shaders.fragment.path);
  }
  if (!link_log.empty()) log_ += "link: " + link_log + "\n";

  GLint count = 0;
  glGetProgramiv(id_, GL_ACTIVE_UNIFORMS, &count);
  for (GLint i = 0; i < count; ++i) {
    char name[256];
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(id_, static_cast<GLuint>(i), sizeof name, &length, &size, &type, name);
    std::string uniform(name, static_cast<std::size_t>(length));
    if (uniform.size() > 3 && uniform.ends_with("[0]")) uniform.resize(uniform.size() - 3);
    uniforms_[uniform] = {glGetUniformLocation(id_, uniform.c_str()), type};
  }
}

GlProgram::~GlProgram() {
  if (id_) glDeleteProgram(id_);
}

GLint GlProgram::location(const std::string& name) const {
  auto it = uniforms_.find(name);
  return it == uniforms_.end() ? -1 : it->second.location;
}

}  // namespace sheen
