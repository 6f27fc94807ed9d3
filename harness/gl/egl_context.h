#pragma once
// A headless desktop OpenGL compatibility context through EGL: the surfaceless
// platform (EGL_MESA_platform_surfaceless) by default, or an EGL device
// (EGL_EXT_platform_device: NVIDIA headless, Mesa's software device). No
// surface: the renderer draws into its own framebuffer object.
#include "gl/gl_renderer.h"

namespace sheen {

class EglContext {
 public:
  // Throws Error(ExitCode::no_context) with what failed (no display, no
  // device N, no OpenGL API, no compatibility context, missing entry points).
  explicit EglContext(const GpuSelection& gpu);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void make_current();
  const DriverInfo& driver() const { return driver_; }

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  DriverInfo driver_;
};

}  // namespace sheen
