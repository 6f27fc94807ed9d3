// Classic bugs (docs/grading.md, "Classic bugs"): each submission in
// tests/submissions/ is the reference with the one bug a student would write,
// graded by the built binary; every task's status, blame and the total are
// pinned. Each grading is shared with the other suites' tests of the same
// submission (grade_test_util.h).
#include <gtest/gtest.h>

#include "grade_test_util.h"

namespace sheen {
namespace {
using namespace grade_test;

const char* const F = "fail";
const char* const H = "partial";
const char* const V = "torus.vert";
const Graded& bug(const std::string& name) { return graded(name); }

// Normalised in torus.vert only: interpolated unit vectors are shorter than
// one, which only the coarse 12 x 6 grading scenes show (one per lit task).
// Reflection (7, 8) is linear in the eye vector: unchanged.
TEST(GradeBugs, PerVertexNormalisationOnlyFailsTheCoarseScenes) {
  const Graded& g = bug("per_vertex_normalisation_only");
  expect_grades(g, {P, P, H, H, H, H, H, P, P, H}, 88.0,  // minor in 2-6, 9: 2 off each
                {nullptr, nullptr, "both", "03_bump_diffuse.frag", "04_specular.frag", "05_diffspec.frag",
                 "06_bump_lit.frag", nullptr, nullptr, "09_combo.frag"});
  expect_blame_counts(g, 2, 0, 3);
  expect_blame_counts(g, 3, 0, 4);
  for (int t : {4, 5, 6}) expect_blame_counts(g, t, 0, 4);
  expect_blame_counts(g, 9, 1, 4);
}

// No N.L guard: specular where the light is behind, seen at the low
// shininess of the light-behind scenes.
TEST(GradeBugs, SpecularBehindTheSurfaceFailsTheLightBehindScenes) {
  const Graded& g = bug("specular_behind_surface");
  expect_grades(g, {P, P, P, P, H, H, H, P, P, H}, 92.0,  // minor in 4, 5, 6, 9
                {nullptr, nullptr, nullptr, nullptr, "04_specular.frag", "05_diffspec.frag", "06_bump_lit.frag",
                 nullptr, nullptr, "09_combo.frag"});
  for (int t : {4, 5, 6, 9}) expect_blame_counts(g, t, 3, 4);
}

// c2 = -N: diffuse and specular light the inside (2-6, 9). A mirror
// reflects alike about N and -N, so task 7 passes; with bumps the tangent
// part of the perturbed normal does not flip with it (8: the flat and
// near-flat scenes pass).
TEST(GradeBugs, InwardNormalsFailEveryLitTask) {
  const Graded& g = bug("inward_normals");
  // torus.vert's fault: major (5 off) in 2-6 and 9, minor (2 off) in 8.
  expect_grades(g, {P, P, F, F, F, F, F, P, H, F}, 68.0, {nullptr, nullptr, V, V, V, V, V, nullptr, V, V});
  for (int t : {2, 3, 4, 5, 6, 9}) expect_blame_counts(g, t, 4, 0);
  expect_blame_counts(g, 8, 4, 2);
}

// normalMapTexCoord = parametric: the decal and the normal map tiled 1 x 1.
// Scenes whose texture is uniform (solid green, bump scale 0) still pass.
TEST(GradeBugs, DecalTiledOnceFailsTheTexturedTasks) {
  const Graded& g = bug("decal_1x1");
  // torus.vert's fault: major (5 off) in 1 and 6, minor (2 off) in 3, 8, 9.
  expect_grades(g, {P, H, P, H, P, P, F, P, H, H}, 84.0, {nullptr, V, nullptr, V, nullptr, nullptr, V, nullptr, V, V});
  expect_blame_counts(g, 1, 4, 1);
  for (int t : {3, 8, 9}) expect_blame_counts(g, t, 4, 2);
  expect_blame_counts(g, 6, 4, 0);
}

// The reflection left in object space: only the spun scenes (one per
// reflection task) show it.
TEST(GradeBugs, MissingObjectToWorldFailsTheSpunReflections) {
  const Graded& g = bug("no_object_to_world");
  // The spun scene's reflection is wrong, the others pass: major (6 off).
  expect_grades(g, {P, P, P, P, P, P, P, H, H, H}, 82.0,
                {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, "07_reflection.frag",
                 "08_bump_reflection.frag", "09_combo.frag"});
  for (int t : {7, 8, 9}) expect_blame_counts(g, t, 3, 4);
}

// The interpolated light vector (length about 3) used as it is: diffuse far
// too bright. Task 4 only tests its sign: unchanged. Task 9's grazing-light
// scene halves the diffuse term and only WARNs (a pass).
TEST(GradeBugs, UnnormalisedLightFailsTheDiffuseTasks) {
  const Graded& g = bug("unnormalised_light");
  // Major (6 off) in 2, 3, 5, 6, 9: the shading follows the expected one, too bright.
  expect_grades(g, {P, P, F, F, P, F, F, P, P, H}, 70.0,
                {nullptr, nullptr, "02_diffuse.frag", "03_bump_diffuse.frag", nullptr, "05_diffspec.frag",
                 "06_bump_lit.frag", nullptr, nullptr, "09_combo.frag"});
  for (int t : {2, 3, 5, 6}) expect_blame_counts(g, t, 0, 4);
  expect_blame_counts(g, 9, 1, 4);
}

// reflect(eyeDirection, N): the mirrored reflection vector, the environment
// behind the eye.
TEST(GradeBugs, ReflectionWithTheWrongSignFailsTheReflectionTasks) {
  const Graded& g = bug("reflection_wrong_sign");
  // Wrong in every scene of 7, 8, 9 by severity (the reflection
  // anti-correlates), but each scene is the named fault reflection_mirrored
  // (docs/grading.md, "Named faults"): its rubric deduction, 8 off each.
  expect_grades(g, {P, P, P, P, P, P, P, F, F, F}, 76.0,
                {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, "07_reflection.frag",
                 "08_bump_reflection.frag", "09_combo.frag"});
  for (int t : {7, 8, 9}) expect_blame_counts(g, t, 0, 4);
}

}  // namespace
}  // namespace sheen
