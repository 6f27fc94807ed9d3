#include "scene/scene_name.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "util/error.h"

namespace sheen {
namespace {

// Why `name` is not a safe file name, or "" if it is.
std::string unsafe_because(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name == "." || name == "..") return "names a folder, not a file";
  if (name.find('/') != std::string::npos) return "contains '/' (a name is one file name, not a path)";
  const bool control = std::any_of(name.begin(), name.end(), [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return byte < 0x20 || byte == 0x7f;
  });
  if (control) return "contains a control character";
  if (name.size() > kMaxSceneNameBytes) return fmt::format("is longer than {} bytes", kMaxSceneNameBytes);
  return "";
}

// The name as a JSON string, its first 40 bytes only: control characters
// escaped, and a name of any length gives one short line.
std::string quoted(const std::string& name) {
  const std::size_t shown = 40;
  const nlohmann::json text = name.substr(0, shown);
  return text.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + (name.size() > shown ? "..." : "");
}

}  // namespace

void require_safe_scene_name(const std::string& name, const std::string& label) {
  const std::string why = unsafe_because(name);
  if (!why.empty()) throw Error(ExitCode::input, fmt::format("{}: name {}: {}", label, quoted(name), why));
}

}  // namespace sheen
