#include "gl/egl_context.h"

#include <dlfcn.h>
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <fmt/format.h>

#include <array>
#include <string>
#include <vector>

namespace sheen {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw Error(ExitCode::no_context, fmt::format("no OpenGL context: {} (EGL error 0x{:x})", what, eglGetError()));
}

template <class F>
F egl_proc(const char* name) {
  auto f = reinterpret_cast<F>(eglGetProcAddress(name));
  if (!f) fail(fmt::format("{} is not available", name));
  return f;
}

bool has_extension(const char* list, const std::string& name) {
  if (!list) return false;
  std::string all = std::string(" ") + list + " ";
  return all.find(" " + name + " ") != std::string::npos;
}

EGLDisplay open_display(const GpuSelection& gpu, std::string& platform_name) {
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (gpu.platform == GpuSelection::Platform::surfaceless) {
    if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless"))
      fail("EGL_MESA_platform_surfaceless is not supported (try --gpu device)");
    platform_name = "surfaceless";
    return get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  }
  if (!has_extension(client_ext, "EGL_EXT_platform_device")) fail("EGL_EXT_platform_device is not supported");
  auto query_devices = egl_proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  EGLint count = 0;
  if (!query_devices(0, nullptr, &count) || count == 0) fail("no EGL devices");
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  query_devices(count, devices.data(), &count);
  if (gpu.device_index < 0 || gpu.device_index >= count)
    fail(fmt::format("--gpu device:{}: there are {} EGL devices (0..{})", gpu.device_index, count, count - 1));
  platform_name = fmt::format("device:{}", gpu.device_index);
  return get_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(gpu.device_index)], nullptr);
}

// The newest compatibility context the driver gives: GLSL 1.10 shaders with
// gl_ModelViewProjectionMatrix compile unchanged in any of these.
EGLContext create_compat_context(EGLDisplay display) {
  const bool no_config = has_extension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!no_config) {
    const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(display, attribs, &config, 1, &n) || n == 0) fail("no EGL config for desktop OpenGL");
  }
  constexpr std::array<std::array<EGLint, 2>, 6> versions{{{4, 6}, {4, 5}, {4, 3}, {3, 3}, {3, 0}, {2, 1}}};
  for (const auto& v : versions) {
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, v[0], EGL_CONTEXT_MINOR_VERSION, v[1],
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                              EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
    if (context != EGL_NO_CONTEXT) return context;
  }
  fail("the driver offers no desktop OpenGL compatibility context");
}

const char* gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}

// libepoxy (gl/ includes its headers, sheen links nothing else of GL) opens
// libEGL at the first EGL call, so a command that draws nothing never loads
// GL (docs/benchmarks.md, "Start-up"); but it aborts the process if the
// library is missing. Opening it here first turns that into this error.
void require_egl_library() {
  static void* const egl = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_GLOBAL);  // once; kept open for epoxy
  static const std::string why = egl != nullptr ? "" : dlerror();
  if (egl == nullptr)
    throw Error(ExitCode::no_context, fmt::format("no OpenGL context: cannot load libEGL.so.1 ({})", why));
}

// libepoxy resolves each GL function at its first call and aborts if the
// driver has none, so what gl/ calls is checked here once: GL 3.0, or the
// two extensions that carry its framebuffer objects, multisample
// renderbuffers, blits and vertex arrays (everything older is GL 2.0).
void require_gl_entry_points() {
  const int version = epoxy_gl_version();
  if (version >= 30) return;
  if (epoxy_has_gl_extension("GL_ARB_framebuffer_object") && epoxy_has_gl_extension("GL_ARB_vertex_array_object"))
    return;
  fail(fmt::format("OpenGL {}.{} without ARB_framebuffer_object and ARB_vertex_array_object (3.0 needed)",
                   version / 10, version % 10));
}

}  // namespace

EglContext::EglContext(const GpuSelection& gpu) {
  require_egl_library();
  EGLDisplay display = open_display(gpu, driver_.egl_platform);
  if (display == EGL_NO_DISPLAY) fail("cannot open the EGL " + driver_.egl_platform + " display");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) fail("eglInitialize failed on " + driver_.egl_platform);
  display_ = display;
  driver_.egl_vendor = eglQueryString(display, EGL_VENDOR) ? eglQueryString(display, EGL_VENDOR) : "";
  if (!eglBindAPI(EGL_OPENGL_API)) fail("the EGL display has no desktop OpenGL API");
  EGLContext context = create_compat_context(display);
  context_ = context;
  make_current();
  require_gl_entry_points();
  driver_.vendor = gl_string(GL_VENDOR);
  driver_.renderer = gl_string(GL_RENDERER);
  driver_.version = gl_string(GL_VERSION);
  driver_.glsl_version = gl_string(GL_SHADING_LANGUAGE_VERSION);
}

EglContext::~EglContext() {
  auto display = static_cast<EGLDisplay>(display_);
  if (!display) return;
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_) eglDestroyContext(display, static_cast<EGLContext>(context_));
  eglTerminate(display);
}

void EglContext::make_current() {
  if (!eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                      static_cast<EGLContext>(context_)))
    fail("eglMakeCurrent failed");
}

}  // namespace sheen
