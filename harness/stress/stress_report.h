#pragma once
// What `sheen stress` prints and writes (docs/stress.md, "Output"): a table
// like `sheen check`'s, results.json, and the artefacts of a failing scene.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "stress/stress_scene.h"

namespace sheen {

std::string stress_table_header();
std::string stress_table_row(const SceneStress& s);
// The lines that say why a scene failed (each failing check's detail).
std::string stress_failure_lines(const SceneStress& s);

nlohmann::json stress_json(const SceneStress& s);

// In dir: gpu.exr, raster.exr, exact.exr (those rendered), envelope.exr,
// mask_<check>.png and diff_<check>.png for each failing comparison,
// result.json. What an earlier run left there is removed first.
void write_stress_artefacts(const std::filesystem::path& dir, const SceneStress& s);
void clear_stress_artefacts(const std::filesystem::path& dir);

}  // namespace sheen
