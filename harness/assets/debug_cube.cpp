// The debug cube map: each face a flat colour with its name ("+X" ...) and an
// arrow pointing up, drawn as a viewer at the centre sees it. The label is
// laid out in that viewer's screen coordinates, so it reads correctly from
// inside whatever orientation GL's face table (8.13, table 8.19) gives the
// stored image; up is +y on the side faces; looking up (+y) or down (-y) the
// top of the view is the direction a viewer facing -z tilts toward.
#include <array>
#include <cmath>

#include "assets/bitmap_font.h"
#include "assets/cube_map_faces.h"
#include "assets/procedural_builders.h"

namespace sheen::builtin {
namespace {

struct FaceLook {
  glm::dvec3 forward, up;
  const char* label;
  glm::dvec3 colour;
};

const std::array<FaceLook, 6> kFaces = {{
    {{1, 0, 0}, {0, 1, 0}, "+X", {0.85, 0.25, 0.25}},
    {{-1, 0, 0}, {0, 1, 0}, "-X", {0.25, 0.80, 0.80}},
    {{0, 1, 0}, {0, 0, 1}, "+Y", {0.30, 0.75, 0.30}},
    {{0, -1, 0}, {0, 0, -1}, "-Y", {0.75, 0.30, 0.75}},
    {{0, 0, 1}, {0, 1, 0}, "+Z", {0.30, 0.40, 0.90}},
    {{0, 0, -1}, {0, 1, 0}, "-Z", {0.90, 0.80, 0.25}},
}};

constexpr double kCell = 0.1;  // one font cell in screen units ([-1,1] per face)
constexpr int kLabelCells = 2 * kGlyphWidth + 1;

// Ink of the two-character label centred on the screen.
bool label_ink(const char* label, double sx, double sy) {
  const int col = static_cast<int>(std::floor((sx + kLabelCells * kCell / 2) / kCell));
  const int row = static_cast<int>(std::floor((kGlyphHeight * kCell / 2 - sy) / kCell));
  if (col < 0 || col >= kLabelCells) return false;
  return glyph_ink(label[col / (kGlyphWidth + 1)], col % (kGlyphWidth + 1), row);
}

// An arrow above the label, pointing to the top of the view.
bool arrow_ink(double sx, double sy) { return sy > 0.5 && sy < 0.8 && std::abs(sx) < (0.8 - sy) * 0.6; }

glm::dvec3 debug_colour(const glm::dvec3& d) {
  const FaceLook& f = kFaces[select_cube_face(d).face];
  const double depth = glm::dot(d, f.forward);
  const double sx = glm::dot(d, glm::cross(f.forward, f.up)) / depth, sy = glm::dot(d, f.up) / depth;
  if (label_ink(f.label, sx, sy) || arrow_ink(sx, sy)) return glm::dvec3(0.0);
  const bool border = std::abs(sx) > 0.96 || std::abs(sy) > 0.96;
  return border ? f.colour * 0.6 : f.colour;
}

}  // namespace

CubeFaces debug_cube() { return render_cube_faces(128, debug_colour); }

}  // namespace sheen::builtin
