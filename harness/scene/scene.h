#pragma once
// A scene fixes everything that decides a picture. One Scene drives both the
// GL path and the CPU reference (dEQP's reference-renderer idea). Every field's
// default is the original course harness's value (original-harness.md);
// docs/scenes.md documents the JSON keys that fill it.
#include <filesystem>
#include <optional>
#include <string>

#include <glm/glm.hpp>

namespace sheen {

enum class OutputFormat { png, exr };

struct Material {
  std::string name = "Matte white";  // table name, or "custom"
  glm::dvec3 ambient{0.1};
  glm::dvec3 diffuse{0.9};
  glm::dvec3 specular{0.0};
  double shininess = 0.0;
};

struct Camera {
  glm::dvec3 eye{0.0, 0.0, 5.0};  // world space, resolved from position or cylinder
  glm::dvec3 at{0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  // The course computes cot(radians(40)) for its "40 degree" perspective, which
  // is an 80 degree vertical field of view; the default reproduces that.
  double fov_y_degrees = 80.0;
  double near_plane = 0.1;
  double far_plane = 100.0;
};

struct Light {
  glm::dvec3 position{3.0310889132455352, 0.0, 1.75};  // world, radius 3.5 at 60 degrees
  std::string color_name = "Yellow white";                // or "custom"
  glm::dvec3 color{1.0, 1.0, 0.8};
  bool marker = true;  // draw the light as a small unlit sphere
};

// Per-pixel tolerances for the comparator (docs/tolerances.md). Values are in
// [0,1] colour units; the percentages in [0, 100].
struct Tolerances {
  // Tier 2 costs (2d+1)^2 distances per failing pixel: d is bounded, as
  // `sheen diff --deviation` is, so that no scene file makes a compare endless.
  static constexpr int kMaxPositionDeviationPx = 64;

  double threshold = 4.0 / 255.0;      // tier 1: per-channel absolute difference
  int position_deviation_px = 1;       // tier 2: search radius d
  double allowed_failing_percent = 0.1;  // of all pixels, after tier 2
  double hard_cap = 0.5;               // no pixel may differ more than this
  double warn_threshold = 12.0 / 255.0;  // the looser tier that gives WARN
  double warn_failing_percent = 1.0;
  // Edge rule: tier 2 may rescue p only where the reference or the result
  // varies by at least this within p's window; 0: everywhere (no edge rule,
  // and no pixel is smooth, so no bias tier either).
  double edge_threshold = 4.0 / 255.0;
  // Bias tier: the mean signed error of a tile's smooth pixels, per channel.
  double bias_threshold = 1.5 / 255.0;
  int bias_tile_px = 16;  // tiles of bias_tile_px x bias_tile_px pixels
  static constexpr int kMaxBiasTilePx = 256;
};

struct Scene {
  std::filesystem::path file;  // where it was read from ("" for built-in)
  std::string name;            // defaults to the file's stem

  std::string vertex_shader = "torus.vert";     // resolved against --glsl DIR
  std::string fragment_shader = "00_red.frag";

  int width = 640;
  int height = 480;
  OutputFormat format = OutputFormat::png;

  double major_radius = 1.5;  // torusInfo.x, R
  double minor_radius = 0.5;  // torusInfo.y, r
  int steps_u = 80;           // grid steps in u (around the ring)
  int steps_v = 40;           // grid steps in v (around the tube); one strip per v step
  // Multisample FBO samples on the GPU (1: none, as the course). The CPU
  // raster reference ignores it; `sheen bench` sweeps it.
  int msaa_samples = 1;

  Camera camera;
  glm::dmat3 object_to_world{1.0};  // upper 3x3 of the model matrix (a rotation)
  glm::dvec3 object_translation{0.0};  // model = translate(this) * object_to_world
  Light light;
  Material material;

  // Texture references: a built-in asset name, a course asset name, or a file
  // path (resolved against the scene file's folder, then --assets DIR).
  std::string decal = "Texas Longhorn";
  std::string height_map = "Outward bumps";
  std::string environment = "Cloudy hills";
  double bump_scale = 2.0;

  bool backdrop = true;  // the environment cube around the scene
  glm::dvec3 background_color{0.1, 0.1, 0.2};  // clear colour (hidden by the backdrop)
  bool wireframe = false;

  Tolerances tolerances;
};

}  // namespace sheen
