#pragma once
// What `sheen render` does, separate from its option parsing so that other
// commands (check, golden, bench) share the scene loading and the renderers.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "assets/asset_library.h"
#include "gl/gl_renderer.h"
#include "scene/scene_file.h"
#include "util/data_dir.h"

namespace sheen::cli {

struct RenderJobOptions {
  std::vector<std::string> scene_files;
  std::string output = "out";
  std::string glsl_dir = data_path("glsl").string();
  std::string vertex_file;    // --vert: overrides the scene's vertex shader
  std::string fragment_file;  // --frag: overrides the scene's fragment shader
  std::vector<std::string> overrides;  // --set key.path=value
  std::string gpu = "surfaceless";
  std::string assets_dir;
  std::string renderer = "gpu";  // gpu, cpu (the raster reference) or exact
  int samples = 4;                // --samples N: N x N per pixel for --renderer exact
  bool no_cache = false;  // --no-cache: no reuse of programs/textures, no resource skipping
};

void add_shader_options(CLI::App& cmd, RenderJobOptions& options);
void add_scene_options(CLI::App& cmd, RenderJobOptions& options);
void add_gpu_options(CLI::App& cmd, RenderJobOptions& options);

// Scenes named on the command line (or the default scene), overrides applied.
std::vector<Scene> load_scenes(const RenderJobOptions& options);
// The vertex and fragment shader a scene is rendered with.
ShaderPair shaders_for(const Scene& scene, const RenderJobOptions& options);
AssetOptions asset_options(const RenderJobOptions& options);

int run_render_job(const RenderJobOptions& options, std::ostream& out);

}  // namespace sheen::cli
