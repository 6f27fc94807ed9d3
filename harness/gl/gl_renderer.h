#pragma once
// The GPU path: a desktop OpenGL compatibility context through EGL (no
// display), an FBO of the scene's size, the course's draw (original-harness.md,
// "Geometry and draw"), read back after the draw.
//
// One GlRenderer renders many scenes: it keeps the context, the linked
// programs (keyed by source text) and the uploaded textures (keyed by their
// asset reference and bump scale), and builds only what the linked program's
// active uniforms need (docs/architecture.md, "Only what a scene needs").
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "assets/asset_library.h"
#include "image/image_buf.h"
#include "scene/scene.h"
#include "util/error.h"

namespace sheen {

// --gpu surfaceless (default) | device | device:N (EGL_EXT_platform_device).
struct GpuSelection {
  enum class Platform { surfaceless, device };
  Platform platform = Platform::surfaceless;
  int device_index = 0;
};
GpuSelection parse_gpu_selection(const std::string& text);  // throws Error(usage)

struct DriverInfo {
  std::string egl_platform;  // "surfaceless" or "device:N"
  std::string egl_vendor;    // EGL_VENDOR
  std::string vendor;        // GL_VENDOR
  std::string renderer;      // GL_RENDERER
  std::string version;       // GL_VERSION
  std::string glsl_version;  // GL_SHADING_LANGUAGE_VERSION
};

struct ShaderSource {
  std::filesystem::path path;  // for messages
  std::string text;
};
struct ShaderPair {
  ShaderSource vertex;
  ShaderSource fragment;
};
// Reads scene.vertex_shader / scene.fragment_shader from glsl_dir.
// Missing or unreadable: Error(ExitCode::input) naming the file.
ShaderPair load_shader_pair(const Scene& scene, const std::filesystem::path& glsl_dir);
ShaderSource read_shader_file(const std::filesystem::path& file);

// A shader that does not compile or link: Error(ExitCode::shader); what()
// is one line ("glsl/02_diffuse.frag: compile error: 0:12(3): ..."), log()
// the driver's full log.
class ShaderError : public Error {
 public:
  ShaderError(const std::string& message, std::string log, std::filesystem::path file)
      : Error(ExitCode::shader, message), log_(std::move(log)), file_(std::move(file)) {}
  const std::string& log() const { return log_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::string log_;
  std::filesystem::path file_;
};

struct RenderStats {
  double compile_ms = 0;   // compile + link (0 when the program was cached)
  double build_ms = 0;     // building texture contents (procedural, files, normal maps, mips)
  double upload_ms = 0;    // glTexImage2D of the textures this frame
  double draw_ms = 0;      // draw calls + MSAA resolve + glFinish
  // GL_TIME_ELAPSED of the same (gl/gl_timer.h); empty without timer queries.
  std::optional<double> gpu_ms;
  double readback_ms = 0;  // glReadPixels
  int textures_uploaded = 0;
  bool program_cached = false;
};

struct GlRenderOutput {
  ImageF image;  // RGBA, row 0 = top; RGBA8 targets give exact k/255 values
  RenderStats stats;
};

struct GlRendererOptions {
  bool reuse = true;        // keep programs and textures between scenes
  bool skip_unused = true;  // build only the textures the program uses
};

class GlRenderer {
 public:
  // Creates the EGL display and context; Error(ExitCode::no_context) if none.
  GlRenderer(const GpuSelection& gpu, AssetLibrary& assets, GlRendererOptions options = {});
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // Float target (RGBA32F) for OutputFormat::exr scenes, RGBA8 otherwise;
  // scene.msaa_samples > 1 draws into a multisample FBO resolved before
  // readback (Error(gl_error) naming the scene above GL_MAX_SAMPLES).
  GlRenderOutput render(const Scene& scene, const ShaderPair& shaders);
  // Compiles and links the pair for later renders (kept like theirs), or
  // throws ShaderError: a shader's errors without drawing anything.
  void compile(const ShaderPair& shaders);
  // Deletes the pair's linked program, if kept: a caller that renders many
  // one-off programs (sheen mutate's mutants) keeps the cache small.
  void forget(const ShaderPair& shaders);

  const DriverInfo& driver() const;
  double context_ms() const;  // time spent creating the context
  int max_samples() const;    // GL_MAX_SAMPLES: the most image.msaa_samples allowed

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sheen
