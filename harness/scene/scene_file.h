#pragma once
// Reading scene files: JSON with comments (nlohmann-json, ignore_comments).
// Unknown keys, wrong types and out-of-range values throw Error(ExitCode::input)
// with a one-line message naming the file and the key path, e.g.
//   scenes/tasks/04_specular.json: light.color: unknown colour 'Purple'
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace sheen {

// "key.path=value": value is parsed as JSON; if that fails it is a string.
struct SceneOverride {
  std::string key_path;
  std::string value;
};
SceneOverride parse_override(const std::string& text);  // throws Error(usage)

// Parses a document; `file` is used for messages and relative paths only.
Scene scene_from_json(const nlohmann::json& document, const std::filesystem::path& file);

// Reads, applies overrides (in order) to the document, then parses.
Scene load_scene(const std::filesystem::path& file, const std::vector<SceneOverride>& overrides = {});

// The default scene (every key at its default), with overrides applied.
Scene default_scene(const std::vector<SceneOverride>& overrides = {});

}  // namespace sheen
