#pragma once
// The render target: an FBO of the scene's size (RGBA8, or RGBA32F for EXR
// scenes) with a 24-bit depth buffer, and for msaa_samples > 1 a multisample
// FBO drawn into and resolved into the single-sample one before readback.
#include <epoxy/gl.h>

#include "scene/scene.h"

namespace sheen {

class GlFramebuffer {
 public:
  GlFramebuffer() = default;
  ~GlFramebuffer();
  GlFramebuffer(const GlFramebuffer&) = delete;
  GlFramebuffer& operator=(const GlFramebuffer&) = delete;

  // (Re)creates the buffers when size, format or samples change and binds
  // the FBO to draw into. Error(gl_error) naming the scene if the driver's
  // GL_MAX_SAMPLES is below scene.msaa_samples or a framebuffer is incomplete.
  void prepare(const Scene& scene);
  // Multisample: blits (resolves) into the single-sample FBO. Either way the
  // single-sample FBO is left bound for glReadPixels.
  void resolve();
  bool is_float() const { return is_float_; }

 private:
  struct Target {
    GLuint fbo = 0, color = 0, depth = 0;
  };
  static Target make_target(const Scene& scene, GLenum color_format, int samples);
  static void delete_target(Target& target);
  void release();

  Target single_, multi_;
  int width_ = 0, height_ = 0, samples_ = 0;
  bool is_float_ = false;
};

}  // namespace sheen
