#pragma once
// The results of `sheen check`: one SceneCheck per scene, the table it
// prints and the files it writes (docs/golden.md, "sheen check").
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "compare/compare.h"
#include "gl/gl_renderer.h"
#include "scene/scene.h"

namespace sheen {

struct SceneCheck {
  std::string scene_file;
  std::string relative;  // "tasks/02_diffuse"; names the artefact folder
  Verdict verdict = Verdict::fail;
  std::string status;  // why it failed without a comparison (no golden, compile error, ...); "" otherwise
  bool missing_golden = false;
  std::optional<CompareResult> metrics;
  Tolerances tolerances;
  bool envelope = false;  // the golden's tolerance envelope was used
  double ms = 0.0;  // the GPU render, wall clock
};

nlohmann::json driver_json(const DriverInfo& driver);
std::string driver_line(const DriverInfo& driver);  // "driver: vendor | renderer | version"
nlohmann::json scene_check_json(const SceneCheck& check);

std::string check_table_header();
std::string check_table_row(const SceneCheck& check);
// The metrics summary, or the status when there was no comparison.
std::string check_detail(const SceneCheck& check);

// Pretty JSON + newline through write_file_atomic; Error(output) on failure.
void write_json_file(const std::filesystem::path& file, const nlohmann::json& doc);

// The artefacts of a non-PASS scene in `dir`: gpu.EXT and golden.EXT (EXT
// the scene's format; golden may be null), mask.png (under the envelope, if
// any), diff.png (|golden - gpu| * 10), envelope.png (the envelope used, if
// any). Creates dir.
void write_check_images(const std::filesystem::path& dir, OutputFormat format, const ImageF& gpu,
                        const ImageF* golden, const Tolerances& tol, const ImageF* envelope = nullptr);

// Removes what an earlier run left for this scene, so that a now-passing
// scene leaves no stale artefacts (only the file names above are touched).
void clear_check_artefacts(const std::filesystem::path& dir);

}  // namespace sheen
