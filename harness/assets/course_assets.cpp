#include "assets/course_assets.h"

#include <string>

namespace sheen {
namespace {

constexpr AssetKind kDecal = AssetKind::decal;
constexpr AssetKind kHeight = AssetKind::height_map;
constexpr AssetKind kCube = AssetKind::cube_map;

constexpr CourseAsset kCourseAssets[] = {
    {kDecal, "Texas Longhorn", "texas_longhorn_decal.tga", "emblem"},
    {kDecal, "Solid white", "solid_white.tga", "solid_white"},
    {kDecal, "Brick", "brick_decal.tga", "brick"},
    {kDecal, "GeForce", "geforce.tga", ""},
    {kDecal, "Solid green", "solid_green.tga", "solid_green"},
    {kDecal, "Green stripes", "green_stripes.tga", "green_stripes"},
    {kHeight, "Outward bumps", "bumps_out.tga", "outward_bumps"},
    {kHeight, "Inward bumps", "bumps_in.tga", "inward_bumps"},
    {kHeight, "Brick", "brick.tga", "brick"},
    {kHeight, "GeForce cell", "geforce_cell.tga", ""},
    {kHeight, "GeForce etch", "geforce_etch.tga", ""},
    {kHeight, "Mosaic", "mosaic.tga", "mosaic"},
    {kHeight, "Stripes", "stripes.tga", "stripes"},
    {kHeight, "Texas Longhorn", "texas_longhorn.tga", ""},
    {kHeight, "Texas Longhorn 2", "texas_longhorn2.tga", ""},
    {kCube, "Cloudy hills", "cloudyhills", "cloudy_hills"},
    {kCube, "Foggy desert", "foggydesert", "foggy_desert"},
    {kCube, "In clouds", "inclouds", ""},
    {kCube, "Nighttime", "night", ""},
    {kCube, "Tron world", "tron", ""},
    {kCube, "Lava world", "lava", ""},
};

}  // namespace

std::span<const CourseAsset> course_assets() { return kCourseAssets; }

const CourseAsset* find_course_asset(AssetKind kind, std::string_view ref) {
  const std::string key = normalize_asset_name(ref);
  for (const CourseAsset& a : kCourseAssets) {
    if (a.kind == kind && normalize_asset_name(a.name) == key) return &a;
  }
  return nullptr;
}

}  // namespace sheen
