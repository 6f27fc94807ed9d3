#include "gl/gl_renderer.h"

#include <epoxy/gl.h>

#include <fmt/format.h>

#include <chrono>
#include <map>

#include "gl/egl_context.h"
#include "gl/gl_framebuffer.h"
#include "gl/gl_program.h"
#include "gl/gl_textures.h"
#include "gl/gl_timer.h"
#include "gl/internal_shaders.h"
#include "assets/mip_chain.h"
#include "mesh/meshes.h"
#include "scene/scene_frame.h"
#include "util/bounded_file.h"
#include "util/input_limits.h"

namespace sheen {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Texture units as the course assigned them (original-harness.md). Samplers
// of other names get units from kFirstSpareUnit on, so two samplers of
// different kinds never share a unit (that makes draws fail).
constexpr GLint kNormalMapUnit = 0, kDecalUnit = 1, kHeightFieldUnit = 2, kEnvmapUnit = 3, kFirstSpareUnit = 4;
// Uploads bind the new texture on this unit (and unbind it after), so that
// building one texture never replaces another's binding on a shader's unit.
constexpr GLint kUploadUnit = 15;

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error";
  }
}

// glGetError after every draw: an error is reported with the scene's name.
void check_gl(const Scene& scene, const char* what) {
  GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  while (glGetError() != GL_NO_ERROR) {
  }
  throw Error(ExitCode::gl_error, fmt::format("{}: {} raised {} (0x{:x})", scene.name, what, gl_error_name(error), error));
}

struct MeshBuffers {
  GLuint vertices = 0;
  GLuint indices = 0;
  std::vector<std::pair<GLsizei, std::size_t>> ranges;  // (count, byte offset) per draw
  GLenum mode = GL_TRIANGLES;
  GLint components = 3;
};

template <class Vec>
MeshBuffers upload_mesh(const std::vector<Vec>& vertices, const std::vector<std::uint32_t>& indices) {
  MeshBuffers b;
  glGenBuffers(1, &b.vertices);
  glBindBuffer(GL_ARRAY_BUFFER, b.vertices);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vec)), vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &b.indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STATIC_DRAW);
  b.components = static_cast<GLint>(Vec::length());
  return b;
}

MeshBuffers upload_grid(int steps_u, int steps_v) {
  TorusGrid grid = make_torus_grid(steps_u, steps_v);
  std::vector<std::uint32_t> all;
  std::vector<std::pair<GLsizei, std::size_t>> ranges;
  for (const auto& strip : grid.strips) {
    ranges.emplace_back(static_cast<GLsizei>(strip.size()), all.size() * sizeof(std::uint32_t));
    all.insert(all.end(), strip.begin(), strip.end());
  }
  MeshBuffers b = upload_mesh(grid.parametric, all);
  b.mode = GL_TRIANGLE_STRIP;
  b.ranges = std::move(ranges);
  return b;
}

MeshBuffers upload_triangles(const TriangleMesh& mesh) {
  MeshBuffers b = upload_mesh(mesh.positions, mesh.indices);
  b.ranges = {{static_cast<GLsizei>(mesh.indices.size()), 0}};
  return b;
}

void delete_mesh(MeshBuffers& b) {
  glDeleteBuffers(1, &b.vertices);
  glDeleteBuffers(1, &b.indices);
}

void draw_mesh(const Scene& scene, const MeshBuffers& b, const char* what) {
  glBindBuffer(GL_ARRAY_BUFFER, b.vertices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.indices);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, b.components, GL_FLOAT, GL_FALSE, 0, nullptr);
  for (const auto& [count, offset] : b.ranges) {
    glDrawElements(b.mode, count, GL_UNSIGNED_INT, reinterpret_cast<const void*>(offset));
    check_gl(scene, what);
  }
  glDisableVertexAttribArray(0);
}

void set_uniform(const GlProgram& p, const char* name, const glm::dvec2& v) {
  if (GLint l = p.location(name); l >= 0) glUniform2f(l, static_cast<float>(v.x), static_cast<float>(v.y));
}
void set_uniform(const GlProgram& p, const char* name, const glm::dvec3& v) {
  if (GLint l = p.location(name); l >= 0) glUniform3fv(l, 1, &glm::vec3(v)[0]);
}
void set_uniform(const GlProgram& p, const char* name, const glm::dvec4& v) {
  if (GLint l = p.location(name); l >= 0) glUniform4fv(l, 1, &glm::vec4(v)[0]);
}
void set_uniform(const GlProgram& p, const char* name, double v) {
  if (GLint l = p.location(name); l >= 0) glUniform1f(l, static_cast<float>(v));
}
void set_uniform(const GlProgram& p, const char* name, const glm::dmat3& m) {
  if (GLint l = p.location(name); l >= 0) glUniformMatrix3fv(l, 1, GL_FALSE, &glm::mat3(m)[0][0]);
}
void set_uniform(const GlProgram& p, const char* name, const glm::dmat4& m) {
  if (GLint l = p.location(name); l >= 0) glUniformMatrix4fv(l, 1, GL_FALSE, &glm::mat4(m)[0][0]);
}
void set_sampler(const GlProgram& p, const char* name, GLint unit) {
  if (GLint l = p.location(name); l >= 0) glUniform1i(l, unit);
}

// The course's four samplers on their units; any other sampler on a spare unit.
void assign_sampler_units(const GlProgram& p) {
  set_sampler(p, "normalMap", kNormalMapUnit);
  set_sampler(p, "decal", kDecalUnit);
  set_sampler(p, "heightField", kHeightFieldUnit);
  set_sampler(p, "envmap", kEnvmapUnit);
  GLint spare = kFirstSpareUnit;
  for (const auto& [name, uniform] : p.uniforms()) {
    if (!is_sampler_type(uniform.type)) continue;
    if (name == "normalMap" || name == "decal" || name == "heightField" || name == "envmap") continue;
    glUniform1i(uniform.location, spare++);
  }
}

}  // namespace

GpuSelection parse_gpu_selection(const std::string& text) {
  GpuSelection gpu;
  if (text == "surfaceless") return gpu;
  gpu.platform = GpuSelection::Platform::device;
  if (text == "device") return gpu;
  if (text.rfind("device:", 0) == 0) {
    const std::string index = text.substr(7);
    if (!index.empty() && index.find_first_not_of("0123456789") == std::string::npos && index.size() < 6) {
      gpu.device_index = std::stoi(index);
      return gpu;
    }
  }
  throw Error(ExitCode::usage, fmt::format("--gpu '{}': expected surfaceless, device or device:N", text));
}

// Regular files of at most kMaxShaderBytes, the grader's check: a FIFO or
// /dev/zero is refused before any read (util/bounded_file.h).
ShaderSource read_shader_file(const std::filesystem::path& file) {
  return {file, read_bounded_file(file, kMaxShaderBytes, "shader file")};
}

ShaderPair load_shader_pair(const Scene& scene, const std::filesystem::path& glsl_dir) {
  return {read_shader_file(glsl_dir / scene.vertex_shader), read_shader_file(glsl_dir / scene.fragment_shader)};
}

struct GlRenderer::Impl {
  AssetLibrary& assets;
  GlRendererOptions options;
  double context_ms = 0;
  std::unique_ptr<EglContext> context;
  std::map<std::string, std::unique_ptr<GlProgram>> programs;  // key: vertex + '\0' + fragment text
  std::unique_ptr<GlProgram> backdrop_program;
  std::unique_ptr<GlProgram> marker_program;
  std::map<std::string, GLuint> textures;  // key: kind | content hash of level 0 (each face)
  std::map<const void*, std::string> content_keys;  // asset object -> its texture key
  std::map<std::pair<int, int>, MeshBuffers> grids;
  MeshBuffers sphere, cube;
  std::unique_ptr<GlFramebuffer> framebuffer;
  std::unique_ptr<GlTimer> timer;

  Impl(const GpuSelection& gpu, AssetLibrary& a, GlRendererOptions o) : assets(a), options(o) {
    auto start = Clock::now();
    context = std::make_unique<EglContext>(gpu);
    context_ms = ms_since(start);
    backdrop_program = std::make_unique<GlProgram>(
        ShaderPair{{"<backdrop.vert>", internal_shaders::kBackdropVert}, {"<backdrop.frag>", internal_shaders::kBackdropFrag}},
        "position");
    marker_program = std::make_unique<GlProgram>(
        ShaderPair{{"<marker.vert>", internal_shaders::kMarkerVert}, {"<marker.frag>", internal_shaders::kMarkerFrag}},
        "position");
    sphere = upload_triangles(make_sphere(20, 20));
    cube = upload_triangles(make_backdrop_cube(10.0f));
    framebuffer = std::make_unique<GlFramebuffer>();
    timer = std::make_unique<GlTimer>();
  }

  ~Impl() {
    context->make_current();
    release_scene_resources();
    for (auto& [key, grid] : grids) delete_mesh(grid);
    delete_mesh(sphere);
    delete_mesh(cube);
    framebuffer.reset();
    timer.reset();
    backdrop_program.reset();
    marker_program.reset();
  }

  void release_scene_resources() {
    for (auto& [key, texture] : textures) glDeleteTextures(1, &texture);
    textures.clear();
    programs.clear();
  }

  static std::string program_key(const ShaderPair& shaders) { return shaders.vertex.text + '\0' + shaders.fragment.text; }

  const GlProgram& program_for(const ShaderPair& shaders, RenderStats& stats) {
    std::string key = program_key(shaders);
    auto it = programs.find(key);
    if (it != programs.end()) {
      stats.program_cached = true;
      return *it->second;
    }
    auto start = Clock::now();
    auto program = std::make_unique<GlProgram>(shaders, "parametric");
    stats.compile_ms = ms_since(start);
    return *programs.emplace(std::move(key), std::move(program)).first->second;
  }

  template <class Build>
  GLuint texture(const std::string& key, RenderStats& stats, Build build) {
    auto it = textures.find(key);
    if (it != textures.end()) return it->second;
    auto start = Clock::now();
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + kUploadUnit));
    GLuint id = build();
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    stats.upload_ms += ms_since(start);
    ++stats.textures_uploaded;
    return textures.emplace(key, id).first->second;
  }

  void bind(GLenum target, GLint unit, GLuint id) {
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    glBindTexture(target, id);
  }

  // Uploaded textures are keyed by content (the hash of level 0 of each
  // face), so scenes that name one image differently share one texture.
  // The AssetLibrary keeps each image for its lifetime, which spans this
  // renderer's, so each object is hashed once, not once per frame.
  template <class Hash>
  const std::string& content_key(const void* object, Hash hash) {
    auto it = content_keys.find(object);
    if (it == content_keys.end()) it = content_keys.emplace(object, hash()).first;
    return it->second;
  }

  GLuint texture_2d(const char* kind, const MipChain& mips, RenderStats& stats) {
    const std::string& key =
        content_key(&mips, [&] { return fmt::format("{}|{:016x}", kind, content_hash(mips.levels.at(0))); });
    return texture(key, stats, [&] { return upload_texture_2d(mips); });
  }

  GLuint cube_texture(const CubeMips& faces, RenderStats& stats) {
    const std::string& key = content_key(&faces, [&] {
      std::string k = "cube";
      for (const MipChain& face : faces) k += fmt::format("|{:016x}", content_hash(face.levels.at(0)));
      return k;
    });
    return texture(key, stats, [&] { return upload_cube_map(faces); });
  }

  // Only what the program uses: the linked program's active samplers decide
  // which textures are built, converted and uploaded.
  void bind_textures(const Scene& scene, const GlProgram& p, RenderStats& stats) {
    const auto base = scene.file.parent_path();
    const bool all = !options.skip_unused;
    if (all || p.uses("normalMap"))
      bind(GL_TEXTURE_2D, kNormalMapUnit,
           texture_2d("normal", assets.normal_map_mips(scene.height_map, scene.bump_scale, base), stats));
    if (all || p.uses("decal"))
      bind(GL_TEXTURE_2D, kDecalUnit, texture_2d("decal", assets.decal_mips(scene.decal, base), stats));
    if (all || p.uses("heightField")) {
      const Image8& height = assets.height_map(scene.height_map, base);
      const std::string& key =
          content_key(&height, [&] { return fmt::format("height|{:016x}", content_hash(height)); });
      bind(GL_TEXTURE_2D, kHeightFieldUnit,
           texture(key, stats, [&] { return upload_texture_2d(build_mip_chain(height)); }));
    }
    if (all || p.uses("envmap") || scene.backdrop)
      bind(GL_TEXTURE_CUBE_MAP, kEnvmapUnit, cube_texture(assets.cube_mips(scene.environment, base), stats));
    glActiveTexture(GL_TEXTURE0);
  }

  const MeshBuffers& grid(int steps_u, int steps_v) {
    auto key = std::make_pair(steps_u, steps_v);
    auto it = grids.find(key);
    if (it == grids.end()) it = grids.emplace(key, upload_grid(steps_u, steps_v)).first;
    return it->second;
  }

  void set_fixed_state(const Scene& scene) {
    glViewport(0, 0, scene.width, scene.height);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    // Multisample rasterisation only into a multisample FBO (GL 4.5
    // compatibility spec, 14.3.1); the course drew without.
    if (scene.msaa_samples > 1)
      glEnable(GL_MULTISAMPLE);
    else
      glDisable(GL_MULTISAMPLE);
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // the course's GL 2.1 had none
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClearColor(static_cast<float>(scene.background_color.r), static_cast<float>(scene.background_color.g),
                 static_cast<float>(scene.background_color.b), 0.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  void draw_torus(const Scene& scene, const SceneFrame& f, const GlProgram& p) {
    glUseProgram(p.id());
    // gl_ModelViewProjectionMatrix comes from the compatibility matrix stacks.
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(&f.projection[0][0]);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(&f.model_view[0][0]);
    set_uniform(p, "lightPosition", f.light_position);
    set_uniform(p, "eyePosition", f.eye_position);
    set_uniform(p, "torusInfo", f.torus_info);
    set_uniform(p, "LMa", f.LMa);
    set_uniform(p, "LMd", f.LMd);
    set_uniform(p, "LMs", f.LMs);
    set_uniform(p, "shininess", f.shininess);
    set_uniform(p, "objectToWorld", f.object_to_world);
    assign_sampler_units(p);
    if (scene.wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    draw_mesh(scene, grid(scene.steps_u, scene.steps_v), "drawing the torus");
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }

  void draw_marker(const Scene& scene, const SceneFrame& f) {
    const GlProgram& p = *marker_program;
    glUseProgram(p.id());
    set_uniform(p, "modelViewProjection", f.view_projection * light_marker_model(f));
    set_uniform(p, "color", f.light_color);
    draw_mesh(scene, sphere, "drawing the light marker");
  }

  void draw_backdrop(const Scene& scene, const SceneFrame& f) {
    const GlProgram& p = *backdrop_program;
    glUseProgram(p.id());
    set_uniform(p, "viewProjection", f.view_projection);
    set_sampler(p, "envmap", kEnvmapUnit);
    draw_mesh(scene, cube, "drawing the backdrop");
  }

  ImageF read_back(const Scene& scene) {
    ImageF image(scene.width, scene.height, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    if (framebuffer->is_float()) {
      glReadPixels(0, 0, scene.width, scene.height, GL_RGBA, GL_FLOAT, image.pixels.data());
    } else {
      Image8 bytes(scene.width, scene.height, 4);
      glReadPixels(0, 0, scene.width, scene.height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.pixels.data());
      for (std::size_t i = 0; i < bytes.pixels.size(); ++i) image.pixels[i] = bytes.pixels[i] / 255.0f;
    }
    check_gl(scene, "glReadPixels");
    // GL's row 0 is the bottom of the window; ours is the top.
    const std::size_t row = static_cast<std::size_t>(scene.width) * 4;
    for (int y = 0; y < scene.height / 2; ++y)
      std::swap_ranges(image.pixels.begin() + static_cast<std::ptrdiff_t>(y * row),
                       image.pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                       image.pixels.begin() + static_cast<std::ptrdiff_t>((scene.height - 1 - y) * row));
    return image;
  }

  GlRenderOutput render(const Scene& scene, const ShaderPair& shaders) {
    context->make_current();
    while (glGetError() != GL_NO_ERROR) {
    }
    GlRenderOutput out;
    const SceneFrame frame = make_scene_frame(scene);
    const GlProgram& program = program_for(shaders, out.stats);
    auto textures_start = Clock::now();
    bind_textures(scene, program, out.stats);
    out.stats.build_ms = ms_since(textures_start) - out.stats.upload_ms;
    framebuffer->prepare(scene);

    auto start = Clock::now();
    timer->begin();
    set_fixed_state(scene);
    draw_torus(scene, frame, program);
    if (scene.light.marker) draw_marker(scene, frame);
    if (scene.backdrop) draw_backdrop(scene, frame);
    glUseProgram(0);
    framebuffer->resolve();
    check_gl(scene, "resolving the multisample framebuffer");
    timer->end();
    glFinish();
    out.stats.draw_ms = ms_since(start);
    out.stats.gpu_ms = timer->elapsed_ms();

    start = Clock::now();
    out.image = read_back(scene);
    out.stats.readback_ms = ms_since(start);
    if (!options.reuse) release_scene_resources();
    return out;
  }
};

GlRenderer::GlRenderer(const GpuSelection& gpu, AssetLibrary& assets, GlRendererOptions options)
    : impl_(std::make_unique<Impl>(gpu, assets, options)) {}

GlRenderer::~GlRenderer() = default;

GlRenderOutput GlRenderer::render(const Scene& scene, const ShaderPair& shaders) {
  return impl_->render(scene, shaders);
}

void GlRenderer::compile(const ShaderPair& shaders) {
  impl_->context->make_current();
  RenderStats stats;
  impl_->program_for(shaders, stats);
}

void GlRenderer::forget(const ShaderPair& shaders) {
  impl_->context->make_current();
  impl_->programs.erase(Impl::program_key(shaders));
}

const DriverInfo& GlRenderer::driver() const { return impl_->context->driver(); }
double GlRenderer::context_ms() const { return impl_->context_ms; }

int GlRenderer::max_samples() const {
  impl_->context->make_current();
  GLint samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &samples);
  return samples;
}

}  // namespace sheen
