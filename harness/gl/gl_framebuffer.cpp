#include "gl/gl_framebuffer.h"

#include <fmt/format.h>

#include "util/error.h"

namespace sheen {

GlFramebuffer::~GlFramebuffer() { release(); }

void GlFramebuffer::delete_target(Target& target) {
  if (!target.fbo) return;
  glDeleteFramebuffers(1, &target.fbo);
  glDeleteRenderbuffers(1, &target.color);
  glDeleteRenderbuffers(1, &target.depth);
  target = {};
}

void GlFramebuffer::release() {
  delete_target(single_);
  delete_target(multi_);
  width_ = height_ = samples_ = 0;
}

// samples 0 is plain storage; N > 0 asks for at least N samples
// (GL 4.5 compatibility spec, 9.2.4 glRenderbufferStorageMultisample).
GlFramebuffer::Target GlFramebuffer::make_target(const Scene& scene, GLenum color_format, int samples) {
  Target t;
  glGenFramebuffers(1, &t.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  glGenRenderbuffers(1, &t.color);
  glBindRenderbuffer(GL_RENDERBUFFER, t.color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, color_format, scene.width, scene.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color);
  glGenRenderbuffers(1, &t.depth);
  glBindRenderbuffer(GL_RENDERBUFFER, t.depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, scene.width, scene.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    delete_target(t);
    throw Error(ExitCode::gl_error, fmt::format("{}: framebuffer {}x{} ({} samples) is incomplete (0x{:x})",
                                                scene.name, scene.width, scene.height, samples, status));
  }
  return t;
}

void GlFramebuffer::prepare(const Scene& scene) {
  const bool is_float = scene.format == OutputFormat::exr;
  const int samples = scene.msaa_samples;
  if (single_.fbo && width_ == scene.width && height_ == scene.height && is_float_ == is_float &&
      samples_ == samples) {
    glBindFramebuffer(GL_FRAMEBUFFER, samples > 1 ? multi_.fbo : single_.fbo);
    return;
  }
  if (samples > 1) {
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (samples > max_samples)
      throw Error(ExitCode::gl_error, fmt::format("{}: image.msaa_samples {} exceeds the driver's GL_MAX_SAMPLES {}",
                                                  scene.name, samples, max_samples));
  }
  release();
  const GLenum format = is_float ? GL_RGBA32F : GL_RGBA8;
  single_ = make_target(scene, format, 0);
  if (samples > 1) multi_ = make_target(scene, format, samples);
  width_ = scene.width;
  height_ = scene.height;
  samples_ = samples;
  is_float_ = is_float;
}

// A blit from a multisample to a single-sample buffer resolves each pixel's
// samples (GL 4.5 compatibility spec, 18.3.1; NEAREST, equal rectangles).
void GlFramebuffer::resolve() {
  if (samples_ > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, multi_.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, single_.fbo);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, single_.fbo);
}

}  // namespace sheen
