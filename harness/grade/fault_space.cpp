#include "grade/fault_space.h"

namespace sheen {
namespace {

using cpu::TwinFault;

constexpr unsigned tasks(std::initializer_list<int> list) {
  unsigned bits = 0;
  for (int t : list) bits |= 1u << t;
  return bits;
}

// The tasks each term is read in (original-harness.md, the tasks): the
// specular in 4, 5, 6, 9; the light vector in 2, 3, 5, 6, 9; the normal map
// in 3, 6, 8, 9; the reflection in 7, 8, 9; ambient in 2, 3, 5, 6, 9;
// torus.vert's vectors in 2-9, its texture coordinate where a map is read.
const std::vector<FaultModel> kFaults = {
    {TwinFault::no_specular_guard,
     "specular not cut off where N.L <= 0 (the guard missing, or tested as == 0): the highlight shows past the "
     "terminator", false, tasks({4, 5, 6, 9})},
    {TwinFault::no_ambient, "ambient term missing", false, tasks({2, 3, 5, 6, 9})},
    {TwinFault::light_unnormalised, "light vector not normalised in the fragment shader", false,
     tasks({2, 3, 5, 6, 9})},
    {TwinFault::normal_map_not_unpacked, "normal map texel used as the normal without unpacking it (2 c - 1)",
     false, tasks({3, 6, 8, 9})},
    {TwinFault::decal_added_unlit, "decal added on top of the lighting instead of multiplying it", false,
     tasks({6})},
    {TwinFault::reflection_mirrored, "reflection vector mirrored: reflect(eyeDirection, N) for reflect(-eyeDirection, N)",
     false, tasks({7, 8, 9})},
    {TwinFault::reflection_along_normal, "environment looked up along the normal: the reflection is not view-dependent",
     false, tasks({7, 8, 9})},
    {TwinFault::no_object_to_world, "reflection not rotated from object to world space (objectToWorld missing)",
     false, tasks({7, 8, 9})},
    {TwinFault::surface_point_m_position,
     "the light and eye vectors taken from M * position instead of the surface point", true,
     tasks({2, 3, 4, 5, 6, 7, 8, 9})},
    {TwinFault::inward_normals, "the normal points into the tube (c2 = -N)", true,
     tasks({2, 3, 4, 5, 6, 7, 8, 9})},
    {TwinFault::decal_1x1, "the texture coordinate not tiled 6 x 2 (the decal 1 x 1)", true,
     tasks({1, 3, 6, 8, 9})},
    {TwinFault::hard_coded_radii, "the torus radii hard-coded instead of read from torusInfo", true,
     tasks({0, 1, 2, 3, 4, 5, 6, 7, 8, 9})},
};

}  // namespace

const std::vector<FaultModel>& fault_models() { return kFaults; }

std::vector<const FaultModel*> task_faults(int task) {
  std::vector<const FaultModel*> faults;
  for (const FaultModel& f : kFaults)
    if (task >= 0 && task < 32 && (f.tasks & (1u << task))) faults.push_back(&f);
  return faults;
}

const FaultModel* fault_model(const std::string& key) {
  for (const FaultModel& f : kFaults)
    if (key == cpu::twin_fault_key(f.fault)) return &f;
  return nullptr;
}

Scene faulted_scene(const Scene& scene, TwinFault fault) {
  Scene s = scene;
  if (fault == TwinFault::no_ambient) s.material.ambient = glm::dvec3(0.0);
  if (fault == TwinFault::hard_coded_radii) {
    // The course harness's own torus (scene.h's defaults, original-harness.md).
    const Scene course{};
    s.major_radius = course.major_radius;
    s.minor_radius = course.minor_radius;
  }
  return s;
}

}  // namespace sheen
