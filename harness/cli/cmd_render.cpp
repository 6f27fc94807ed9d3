// sheen render SCENE... : render scenes to PNG or EXR, on the GPU (default),
// with the CPU raster reference or with the exact (ray-traced) reference.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/render_job.h"
#include "exact/exact_renderer.h"

namespace sheen::cli {

void add_render_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RenderJobOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render scenes to PNG (8-bit) or EXR (float) images");
  cmd->add_option("scenes", options->scene_files, "Scene files (JSON); none renders the default scene");
  cmd->add_option("-o,--output", options->output,
                  "Output file (one scene; .png or .exr picks the format) or directory")
      ->capture_default_str();
  add_shader_options(*cmd, *options);
  add_scene_options(*cmd, *options);
  add_gpu_options(*cmd, *options);
  cmd->add_option("--renderer", options->renderer,
                  "gpu (EGL + OpenGL), cpu (the raster reference), plain (the same, one scalar quad at a time) "
                  "or exact (ray-traced torus)")
      ->check(CLI::IsMember({"gpu", "cpu", "plain", "exact"}))
      ->capture_default_str();
  cmd->add_option("--samples", options->samples, "--renderer exact: N x N samples per pixel")
      ->check(CLI::Range(1, kMaxExactSamplesPerAxis))
      ->capture_default_str();
  cmd->callback([options, &exit_code] { exit_code = run_render_job(*options, std::cout); });
}

}  // namespace sheen::cli
