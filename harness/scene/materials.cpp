#include "scene/materials.h"

#include <array>
#include <cctype>
#include <string>

namespace sheen {
namespace {

// The course's per-channel values are often one number three times.
glm::dvec3 grey(double v) { return glm::dvec3(v); }

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto ca = static_cast<unsigned char>(a[i]);
    const auto cb = static_cast<unsigned char>(b[i]);
    if (std::tolower(ca) != std::tolower(cb)) return false;
  }
  return true;
}

// original-harness.md, "Materials": ambient, diffuse, specular, shininess, in
// the course's table order. Shininess is the course's fraction times 128.
const std::array<Material, 25>& material_table() {
  static const std::array<Material, 25> table = {{
      {"Matte white", grey(0.1), grey(0.9), grey(0.0), 0.0},
      {"Emerald", {0.0215, 0.1745, 0.0215}, {0.07568, 0.61424, 0.07568}, {0.633, 0.727811, 0.633}, 0.6 * 128},
      {"Jade", {0.135, 0.2225, 0.1575}, {0.54, 0.89, 0.63}, grey(0.316228), 0.1 * 128},
      {"Obsidian", {0.05375, 0.05, 0.06625}, {0.18275, 0.17, 0.22525}, {0.332741, 0.328634, 0.346435},
       0.3 * 128},
      {"Pearl", {0.25, 0.20725, 0.20725}, {1.0, 0.829, 0.829}, grey(0.296648), 0.088 * 128},
      {"Ruby", {0.1745, 0.01175, 0.01175}, {0.61424, 0.04136, 0.04136}, {0.727811, 0.626959, 0.626959},
       0.6 * 128},
      {"Turquoise", {0.1, 0.18725, 0.1745}, {0.396, 0.74151, 0.69102}, {0.297254, 0.30829, 0.306678},
       0.1 * 128},
      {"Brass", {0.329412, 0.223529, 0.027451}, {0.780392, 0.568627, 0.113725},
       {0.992157, 0.941176, 0.807843}, 0.21794872 * 128},
      {"Bronze", {0.2125, 0.1275, 0.054}, {0.714, 0.4284, 0.18144}, {0.393548, 0.271906, 0.166721},
       0.2 * 128},
      {"Chrome", grey(0.25), grey(0.4), grey(0.774597), 0.6 * 128},
      {"Copper", {0.19125, 0.0735, 0.0225}, {0.7038, 0.27048, 0.0828}, {0.256777, 0.137622, 0.086014},
       0.1 * 128},
      {"Gold", {0.24725, 0.1995, 0.0745}, {0.75164, 0.60648, 0.22648}, {0.628281, 0.555802, 0.366065},
       0.4 * 128},
      {"Silver", grey(0.19225), grey(0.50754), grey(0.508273), 0.4 * 128},
      {"Black plastic", grey(0.0), grey(0.01), grey(0.5), 0.25 * 128},
      {"Cyan plastic", {0.0, 0.1, 0.06}, {0.0, 0.50980392, 0.50980392}, grey(0.50196078), 0.25 * 128},
      {"Green plastic", grey(0.0), {0.1, 0.35, 0.1}, {0.45, 0.55, 0.45}, 0.25 * 128},
      {"Red plastic", grey(0.0), {0.5, 0.0, 0.0}, {0.7, 0.6, 0.6}, 0.25 * 128},
      {"White plastic", grey(0.0), grey(0.55), grey(0.7), 0.25 * 128},
      {"Yellow plastic", grey(0.0), {0.5, 0.5, 0.0}, {0.6, 0.6, 0.5}, 0.25 * 128},
      {"Black rubber", grey(0.02), grey(0.01), grey(0.4), 0.078125 * 128},
      {"Cyan rubber", {0.0, 0.05, 0.05}, {0.4, 0.5, 0.5}, {0.04, 0.7, 0.7}, 0.078125 * 128},
      {"Green rubber", {0.0, 0.05, 0.0}, {0.4, 0.5, 0.4}, {0.04, 0.7, 0.04}, 0.078125 * 128},
      {"Red rubber", {0.05, 0.0, 0.0}, {0.5, 0.4, 0.4}, {0.7, 0.04, 0.04}, 0.078125 * 128},
      {"White rubber", grey(0.05), grey(0.5), grey(0.7), 0.078125 * 128},
      {"Yellow rubber", {0.05, 0.05, 0.0}, {0.5, 0.5, 0.4}, {0.7, 0.7, 0.04}, 0.078125 * 128},
  }};
  return table;
}

struct LightColor {
  std::string_view name;
  glm::dvec3 color;
};

// original-harness.md, "Light colours".
constexpr std::array<LightColor, 7> kLightColors = {{
    {"White", {1.0, 1.0, 1.0}},
    {"Yellow white", {1.0, 1.0, 0.8}},
    {"Bright white", {1.8, 1.8, 1.8}},
    {"Red", {1.0, 0.0, 0.0}},
    {"Green", {0.0, 1.0, 0.0}},
    {"Blue", {0.0, 0.0, 1.0}},
    {"Yellow", {1.0, 1.0, 0.0}},
}};

}  // namespace

std::optional<Material> find_material(std::string_view name) {
  for (const Material& m : material_table())
    if (equals_ignoring_case(m.name, name)) return m;
  return std::nullopt;
}

std::span<const Material> all_materials() { return material_table(); }

std::optional<glm::dvec3> find_light_color(std::string_view name) {
  for (const LightColor& c : kLightColors)
    if (equals_ignoring_case(c.name, name)) return c.color;
  return std::nullopt;
}

}  // namespace sheen
