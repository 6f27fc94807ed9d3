#pragma once
// The course's material and light colour tables (original-harness.md,
// "Materials"), by name.
#include <optional>
#include <span>
#include <string_view>

#include "scene/scene.h"

namespace sheen {

std::optional<Material> find_material(std::string_view name);  // exact name, case-insensitive
std::span<const Material> all_materials();

std::optional<glm::dvec3> find_light_color(std::string_view name);  // case-insensitive

}  // namespace sheen
