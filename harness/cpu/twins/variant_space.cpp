#include "cpu/twins/variant_space.h"

#include <stdexcept>

namespace sheen::cpu {
namespace {

constexpr std::array<const char*, 3> kHalfAngleNames = {"half-angle per vertex", "half-angle per fragment",
                                                        "half-angle (L+V)/2 unnormalised"};
constexpr std::array<const char*, 4> kModulationNames = {"decal x (ambient+diffuse)", "decal x diffuse only",
                                                         "decal x (ambient+diffuse+specular)",
                                                         "decal x (diffuse+specular)"};

// tangent, relative to the orientation: the frame that follows st has
// c0 = (sign of s's factor) T and c1 = (sign of t's factor) B (the
// reference: -T, B); bit 0 flips c0 against that, bit 1 flips c1. So a
// student who mirrors s and the frame together is one orientation value.
// Swapped st follows no axis of the frame: there the reference frame is 0.
int follow_x(const TwinVariant& v) { return v.swap_uv ? 1 : -v.s_sign; }
int follow_y(const TwinVariant& v) { return v.swap_uv ? 1 : v.t_sign; }

int tangent_value(const TwinVariant& v) {
  return (v.tangent_x_sign != follow_x(v) ? 1 : 0) | (v.tangent_y_sign != follow_y(v) ? 2 : 0);
}

void set_tangent(TwinVariant& v, int value) {
  v.tangent_x_sign = follow_x(v) * ((value & 1) ? -1 : 1);
  v.tangent_y_sign = follow_y(v) * ((value & 2) ? -1 : 1);
}

constexpr std::array<const char*, 4> kTangentNames = {"frame follows st", "normal map x flipped",
                                                      "normal map y flipped", "normal map x and y flipped"};

// orientation: bit 0 s factor positive, bit 1 t factor negative, bit 2 swapped.
int orientation_value(const TwinVariant& v) {
  return (v.s_sign > 0 ? 1 : 0) | (v.t_sign < 0 ? 2 : 0) | (v.swap_uv ? 4 : 0);
}

// The frame keeps its relation to st (tangent_value).
void set_orientation(TwinVariant& v, int value) {
  const int tangent = tangent_value(v);
  v.s_sign = (value & 1) ? 1 : -1;
  v.t_sign = (value & 2) ? -1 : 1;
  v.swap_uv = (value & 4) != 0;
  set_tangent(v, tangent);
}

std::string orientation_name(int value) {
  const std::string s = (value & 1) ? "6u" : "-6u";
  const std::string t = (value & 2) ? "-2v" : "2v";
  return (value & 4) ? "st=(" + t + "," + s + ")" : "st=(" + s + "," + t + ")";
}

// modulation: bit 0 ambient not modulated, bit 1 specular modulated.
int modulation_value(const TwinVariant& v) {
  return (v.decal_modulates_ambient ? 0 : 1) | (v.decal_modulates_specular ? 2 : 0);
}

void check_value(VariantAxis axis, int value) {
  if (value < 0 || value >= axis_value_count(axis)) throw std::out_of_range("variant axis value out of range");
}

}  // namespace

std::vector<VariantAxis> variant_axes(int task) {
  std::vector<VariantAxis> axes;
  const bool reads_decal = task == 1 || task == 6;
  const bool reads_normal_map = task == 3 || task == 6 || task == 8 || task == 9;
  if (reads_decal || reads_normal_map) axes.push_back(VariantAxis::orientation);
  if (reads_normal_map) axes.push_back(VariantAxis::tangent);
  if (task == 4 || task == 5 || task == 6 || task == 9) axes.push_back(VariantAxis::half_angle);
  if (task == 6) axes.push_back(VariantAxis::modulation);
  return axes;
}

int axis_value_count(VariantAxis axis) {
  switch (axis) {
    case VariantAxis::orientation: return 8;
    case VariantAxis::tangent: return static_cast<int>(kTangentNames.size());
    case VariantAxis::half_angle: return static_cast<int>(kHalfAngleNames.size());
    case VariantAxis::modulation: return static_cast<int>(kModulationNames.size());
  }
  return 0;
}

int axis_value(const TwinVariant& v, VariantAxis axis) {
  switch (axis) {
    case VariantAxis::orientation: return orientation_value(v);
    case VariantAxis::tangent: return tangent_value(v);
    case VariantAxis::half_angle: return static_cast<int>(v.half_angle);
    case VariantAxis::modulation: return modulation_value(v);
  }
  return 0;
}

void set_axis_value(TwinVariant& v, VariantAxis axis, int value) {
  check_value(axis, value);
  switch (axis) {
    case VariantAxis::orientation: set_orientation(v, value); break;
    case VariantAxis::tangent: set_tangent(v, value); break;
    case VariantAxis::half_angle: v.half_angle = static_cast<HalfAngleMode>(value); break;
    case VariantAxis::modulation:
      v.decal_modulates_ambient = (value & 1) == 0;
      v.decal_modulates_specular = (value & 2) != 0;
      break;
  }
}

std::string axis_value_name(VariantAxis axis, int value) {
  check_value(axis, value);
  switch (axis) {
    case VariantAxis::orientation: return orientation_name(value);
    case VariantAxis::tangent: return kTangentNames[static_cast<std::size_t>(value)];
    case VariantAxis::half_angle: return kHalfAngleNames[static_cast<std::size_t>(value)];
    case VariantAxis::modulation: return kModulationNames[static_cast<std::size_t>(value)];
  }
  return "";
}

std::string variant_name(const TwinVariant& v, int task) {
  std::string name;
  for (const VariantAxis axis : variant_axes(task)) {
    const int value = axis_value(v, axis);
    if (value == 0) continue;
    name += (name.empty() ? "" : ", ") + axis_value_name(axis, value);
  }
  // A fault is no accepted variant, but its golden is cached like one.
  if (v.fault != TwinFault::none) name += (name.empty() ? "fault " : ", fault ") + std::string(twin_fault_key(v.fault));
  return name.empty() ? "reference" : name;
}

std::vector<TwinVariant> task_variants(int task) {
  std::vector<TwinVariant> variants{TwinVariant{}};
  for (const VariantAxis axis : variant_axes(task)) {
    std::vector<TwinVariant> next;
    for (const TwinVariant& v : variants)
      for (int value = 0; value < axis_value_count(axis); ++value) {
        next.push_back(v);
        set_axis_value(next.back(), axis, value);
      }
    variants = std::move(next);
  }
  return variants;
}

}  // namespace sheen::cpu
