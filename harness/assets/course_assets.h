#pragma once
// Private to assets/: the course's texture names, their files in the course
// data folder (what --assets DIR points at) and their built-in stand-ins
// (original-harness.md, "Textures"; docs/textures.md has the same table).
#include <array>
#include <span>
#include <string_view>

#include "assets/procedural.h"

namespace sheen {

// The course's face suffixes, in GL face order (+x, -x, +y, -y, +z, -z):
// NAME_xpos.tga ... NAME_zneg.tga.
constexpr std::array<const char*, 6> kCubeFaceNames = {"xpos", "xneg", "ypos", "yneg", "zpos", "zneg"};

struct CourseAsset {
  AssetKind kind;
  std::string_view name;      // as the course's menus spell it
  std::string_view file;      // under DIR/tga/ (or DIR/); for cube maps the
                              // prefix of PREFIX_xpos.tga ... PREFIX_zneg.tga
  std::string_view stand_in;  // built-in name, or empty where there is none
};

std::span<const CourseAsset> course_assets();

// The course asset of that kind whose name matches `ref` ignoring case and
// ' ' / '-' / '_' differences, or nullptr.
const CourseAsset* find_course_asset(AssetKind kind, std::string_view ref);

}  // namespace sheen
