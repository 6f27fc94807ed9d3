#pragma once
// The accepted variants as a search space (docs/grading.md, "Accepted
// variants"): four axes, each a short list of values, value 0 the reference.
// A variant is a TwinVariant; its name lists its non-reference values on the
// axes that change a task's picture.
#include <array>
#include <string>
#include <vector>

#include "cpu/twins/twin.h"

namespace sheen::cpu {

enum class VariantAxis { orientation, tangent, half_angle, modulation };

// The grader's search order.
inline constexpr std::array<VariantAxis, 4> kVariantAxes = {VariantAxis::orientation, VariantAxis::tangent,
                                                           VariantAxis::half_angle, VariantAxis::modulation};

// The axes that change task N's picture: orientation where the decal or the
// normal map is read (1, 3, 6, 8, 9), tangent signs where the normal map is
// (3, 6, 8, 9), half-angle where a highlight is (4, 5, 6, 9), modulation in 6.
std::vector<VariantAxis> variant_axes(int task);

int axis_value_count(VariantAxis axis);  // 8, 4, 3, 4
int axis_value(const TwinVariant& variant, VariantAxis axis);
void set_axis_value(TwinVariant& variant, VariantAxis axis, int value);
// "st=(6u,-2v)", "normal map x flipped", "half-angle per fragment",
// "decal x (diffuse+specular)". The tangent axis is relative to the
// orientation: value 0 is the frame that follows st (c0 = sign(s factor) T,
// c1 = sign(t factor) B; for swapped st the reference frame), and an
// orientation change keeps that relation.
std::string axis_value_name(VariantAxis axis, int value);

// "reference", or the non-reference values on task N's axes joined by ", "
// (values on other axes do not change the picture and are not named).
std::string variant_name(const TwinVariant& variant, int task);

// Every combination of task N's axes, the reference first.
std::vector<TwinVariant> task_variants(int task);

}  // namespace sheen::cpu
