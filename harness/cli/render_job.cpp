#include "cli/render_job.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <climits>

#include "cpu/cpu_renderer.h"
#include "cpu/plain/plain_renderer.h"
#include "exact/exact_renderer.h"
#include "golden/check_report.h"
#include "image/image_io.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_text.h"

namespace sheen::cli {
namespace fs = std::filesystem;

void add_shader_options(CLI::App& cmd, RenderJobOptions& options) {
  cmd.add_option("--glsl", options.glsl_dir, "Directory the scenes' shader names are resolved in")
      ->capture_default_str();
  cmd.add_option("--vert", options.vertex_file, "Vertex shader file for every scene (instead of the scene's)");
  cmd.add_option("--frag", options.fragment_file, "Fragment shader file for every scene (instead of the scene's)");
}

void add_scene_options(CLI::App& cmd, RenderJobOptions& options) {
  // One value per --set, so `--set k=v SCENE` leaves SCENE a scene.
  cmd.add_option("--set", options.overrides, "Override a scene key: key.path=value (JSON value or string); repeatable")
      ->allow_extra_args(false);
  cmd.add_option("--assets", options.assets_dir, "Folder of the course's images (tga/...) for course asset names");
}

void add_gpu_options(CLI::App& cmd, RenderJobOptions& options) {
  cmd.add_option("--gpu", options.gpu, "EGL platform: surfaceless, device or device:N")->capture_default_str();
  cmd.add_flag("--no-cache", options.no_cache,
               "Rebuild programs and textures for every scene and build every texture (for measurements)");
}

std::vector<Scene> load_scenes(const RenderJobOptions& options) {
  std::vector<SceneOverride> overrides;
  for (const auto& text : options.overrides) overrides.push_back(parse_override(text));
  std::vector<Scene> scenes;
  if (options.scene_files.empty()) {
    Scene scene = default_scene(overrides);
    if (scene.name.empty()) scene.name = "default";
    scenes.push_back(std::move(scene));
  }
  for (const auto& file : options.scene_files) scenes.push_back(load_scene(file, overrides));
  return scenes;
}

ShaderPair shaders_for(const Scene& scene, const RenderJobOptions& options) {
  const fs::path dir = options.glsl_dir;
  return {read_shader_file(options.vertex_file.empty() ? dir / scene.vertex_shader : fs::path(options.vertex_file)),
          read_shader_file(options.fragment_file.empty() ? dir / scene.fragment_shader
                                                         : fs::path(options.fragment_file))};
}

AssetOptions asset_options(const RenderJobOptions& options) {
  AssetOptions a;
  if (!options.assets_dir.empty()) {
    if (!fs::is_directory(options.assets_dir))
      throw Error(ExitCode::usage, fmt::format("--assets {}: not a directory", options.assets_dir));
    a.assets_dir = options.assets_dir;
  }
  return a;
}

namespace {

const char* extension(OutputFormat format) { return format == OutputFormat::exr ? ".exr" : ".png"; }

bool is_image_file_name(const fs::path& p) { return p.extension() == ".png" || p.extension() == ".exr"; }

// -o FILE for one scene (its extension picks the format), else -o DIR.
fs::path output_path(const RenderJobOptions& options, Scene& scene, std::size_t scene_count) {
  const fs::path out = options.output;
  std::error_code ec;  // a name too long to look up is no folder; writing it says why
  if (is_image_file_name(out) && !fs::is_directory(out, ec)) {
    if (scene_count != 1)
      throw Error(ExitCode::usage, fmt::format("-o {}: a file name takes one scene, got {}", out.string(), scene_count));
    scene.format = out.extension() == ".exr" ? OutputFormat::exr : OutputFormat::png;
    return out;
  }
  return out / (scene.name + extension(scene.format));
}

void ensure_parent(const fs::path& file) {
  std::error_code ec;
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), ec);
  if (ec) throw Error(ExitCode::output, fmt::format("{}: cannot create directory: {}", file.parent_path().string(), ec.message()));
}

// NAME.png needs NAME.png.json beside it and, while they are written, a
// temporary ".NAME.png.json.tmp-PID-N" within NAME_MAX (255 bytes on every
// Linux file system): refused up front, so that neither is written.
void require_output_name_fits(const fs::path& file) {
  constexpr std::size_t kLongestOutputName = NAME_MAX - 30;
  const std::size_t length = file.filename().string().size();
  if (length > kLongestOutputName)
    throw Error(ExitCode::output, fmt::format("{}: cannot write: the file name is {} bytes; the limit is {}",
                                              file.string(), length, kLongestOutputName));
}

// An image and its sidecar are written both or neither (a symlink, FIFO or
// device written through): the sidecar's
// temporary file is written first and renamed last, after the image
// (util/atomic_file.h), as golden_store.h does. Replacing an image is said,
// never silent.
void write_result(const fs::path& file, const ImageF& image, const nlohmann::json& metadata, std::ostream& out) {
  require_output_name_fits(file);
  std::error_code ec;
  const bool existed = fs::exists(file, ec);
  const char* how = is_replaced_atomically(file) ? "replaced" : "written through";
  ensure_parent(file);
  fs::path sidecar = file;
  sidecar += ".json";
  write_file_atomic(sidecar, [&](const fs::path& tmp) {
    write_text_file(tmp, json_text(metadata, 2) + "\n");
    write_image(file, file.extension() == ".png" ? keep_channels(image, 3) : image);
  });
  if (existed) out << "  (" << how << " " << file.string() << ")\n";
}

nlohmann::json scene_json(const Scene& scene, const std::string& vertex_shader, const std::string& fragment_shader) {
  return {{"name", scene.name},
          {"file", scene.file.string()},
          {"vertex_shader", vertex_shader},
          {"fragment_shader", fragment_shader},
          {"width", scene.width},
          {"height", scene.height},
          {"format", scene.format == OutputFormat::exr ? "exr" : "png"}};
}

int render_gpu(const RenderJobOptions& options, std::vector<Scene>& scenes, std::ostream& out) {
  AssetLibrary assets(asset_options(options));
  GlRendererOptions gl_options;
  gl_options.reuse = !options.no_cache;
  gl_options.skip_unused = !options.no_cache;
  GlRenderer renderer(parse_gpu_selection(options.gpu), assets, gl_options);
  const DriverInfo& d = renderer.driver();
  out << fmt::format("driver: {} | {} | {} (EGL {}, context {:.1f} ms)\n", d.vendor, d.renderer, d.version,
                     d.egl_platform, renderer.context_ms());
  for (Scene& scene : scenes) {
    const fs::path file = output_path(options, scene, scenes.size());
    const ShaderPair shaders = shaders_for(scene, options);
    GlRenderOutput result = renderer.render(scene, shaders);
    const RenderStats& s = result.stats;
    nlohmann::json meta = {{"sheen_version", SHEEN_VERSION},
                           {"renderer", "gpu"},
                           {"driver", driver_json(d)},
                           {"scene", scene_json(scene, shaders.vertex.path.string(), shaders.fragment.path.string())},
                           {"timings_ms", {{"context", renderer.context_ms()}, {"compile", s.compile_ms},
                                           {"build_textures", s.build_ms}, {"upload", s.upload_ms}, {"draw", s.draw_ms}, {"readback", s.readback_ms}}},
                           {"program_cached", s.program_cached},
                           {"textures_uploaded", s.textures_uploaded}};
    write_result(file, result.image, meta, out);
    out << fmt::format("{} -> {}  (compile {:.1f} ms, textures {:.1f} + upload {:.1f} ms, draw {:.1f} ms, readback {:.1f} ms)\n",
                       scene.name, file.string(), s.compile_ms, s.build_ms, s.upload_ms, s.draw_ms, s.readback_ms);
  }
  return 0;
}

// A CPU renderer (raster reference or exact): `render` gives the image, `meta`
// the renderer's own sidecar keys.
template <class Render>
int render_on_cpu(const RenderJobOptions& options, std::vector<Scene>& scenes, const nlohmann::json& meta_keys,
                  const std::string& label, Render&& render, std::ostream& out) {
  if (!options.vertex_file.empty() || !options.fragment_file.empty())
    throw Error(ExitCode::usage, "--vert/--frag: the CPU renderers render only the shaders they have twins of");
  AssetLibrary assets(asset_options(options));
  for (Scene& scene : scenes) {
    const fs::path file = output_path(options, scene, scenes.size());
    auto start = std::chrono::steady_clock::now();
    ImageF image = render(scene, assets);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    nlohmann::json meta = {{"sheen_version", SHEEN_VERSION}};
    meta.update(meta_keys);
    meta["scene"] = scene_json(scene, scene.vertex_shader, scene.fragment_shader);
    meta["timings_ms"] = {{"render", ms}};
    write_result(file, image, meta, out);
    out << fmt::format("{} -> {}  ({} {:.1f} ms)\n", scene.name, file.string(), label, ms);
  }
  return 0;
}

int render_reference(const RenderJobOptions& options, std::vector<Scene>& scenes, std::ostream& out) {
  const nlohmann::json keys = {{"renderer", "cpu"}, {"reference_version", kCpuReferenceVersion}};
  auto render = [](const Scene& scene, AssetLibrary& assets) { return render_cpu(scene, assets); };
  return render_on_cpu(options, scenes, keys, "cpu reference", render, out);
}

// The plain reference (docs/reference.md, "The plain path"): the raster
// reference's picture, bit for bit, one scalar quad at a time.
int render_plain_reference(const RenderJobOptions& options, std::vector<Scene>& scenes, std::ostream& out) {
  const nlohmann::json keys = {{"renderer", "plain"}, {"reference_version", kCpuReferenceVersion}};
  auto render = [](const Scene& scene, AssetLibrary& assets) { return render_plain(scene, assets); };
  return render_on_cpu(options, scenes, keys, "plain reference", render, out);
}

// The exact reference (docs/reference.md, "The exact renderer"): float RGBA,
// quantised only when written as PNG.
int render_exact_job(const RenderJobOptions& options, std::vector<Scene>& scenes, std::ostream& out) {
  ExactRenderOptions exact;
  exact.samples_per_axis = options.samples;
  const nlohmann::json keys = {{"renderer", "exact"},
                               {"samples_per_axis", exact.samples_per_axis},
                               {"samples_per_pixel", exact.samples_per_axis * exact.samples_per_axis},
                               {"derivative_step_px", exact.derivative_step}};
  auto render = [&](const Scene& scene, AssetLibrary& assets) { return render_exact(scene, assets, exact); };
  return render_on_cpu(options, scenes, keys, fmt::format("exact {0}x{0}", exact.samples_per_axis), render, out);
}

}  // namespace

int run_render_job(const RenderJobOptions& options, std::ostream& out) {
  std::vector<Scene> scenes = load_scenes(options);
  if (options.renderer == "cpu") return render_reference(options, scenes, out);
  if (options.renderer == "plain") return render_plain_reference(options, scenes, out);
  if (options.renderer == "exact") return render_exact_job(options, scenes, out);
  return render_gpu(options, scenes, out);
}

}  // namespace sheen::cli
