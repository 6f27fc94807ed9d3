// Accepted variants (docs/grading.md, "Accepted variants"): the twins'
// variant parameters, the variant space and its names, the variant golden
// cache, the search, and whole submissions under tests/submissions/variant_*
// graded by the built binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "assets/asset_library.h"
#include "cpu/cpu_renderer.h"
#include "cpu/twins/variant_space.h"
#include "golden/golden_store.h"
#include "golden_test_util.h"
#include "grade/variant_cache.h"
#include "grade/variant_search.h"
#include "grade_test_util.h"
#include "scene/scene_file.h"
#include "test_paths.h"

namespace sheen {
namespace {
namespace fs = std::filesystem;
using cpu::TwinVariant;
using cpu::VariantAxis;
using namespace grade_test;

const TwinVariant kReference{};

fs::path grading_scene(const std::string& name) {
  return fs::path(SHEEN_SOURCE_DIR) / "scenes/grading" / (name + ".json");
}

// A grading scene shrunk to 64 x 48, so a render takes milliseconds.
VariantScene small_scene(const std::string& name, int task) {
  VariantScene s{grading_scene(name), load_scene(grading_scene(name)), task};
  s.scene.width = 64;
  s.scene.height = 48;
  return s;
}

ImageF render_with(const Scene& scene, const TwinVariant& v, AssetLibrary& assets) {
  CpuRenderOptions options;
  options.variant = v;
  return stored_form(render_cpu(scene, assets, options), scene.format);
}

TwinVariant with(VariantAxis axis, int value) {
  TwinVariant v = kReference;
  cpu::set_axis_value(v, axis, value);
  return v;
}

// ---- the twins ----

TEST(GradeVariantTwins, DefaultAndReferenceRenderTheCommittedGolden) {
  const fs::path file = grading_scene("06_bump_lit_brick_pearl");
  const Scene scene = load_scene(file);
  const StoredGolden golden = read_golden(golden_paths(file, scene.format, GoldenRoots{}));
  ASSERT_TRUE(golden.image);
  AssetLibrary assets;
  EXPECT_TRUE(same_pixels(*golden.image, stored_form(render_cpu(scene, assets), scene.format)));
  EXPECT_TRUE(same_pixels(*golden.image, render_with(scene, kReference, assets)));
  EXPECT_EQ(CpuRenderOptions().variant, kReference);
}

TEST(GradeVariantTwins, EveryValueOfATaskAxisChangesTheTaskPicture) {
  AssetLibrary assets;
  const VariantScene s = small_scene("06_bump_lit_brick_pearl", 6);
  const ImageF reference = render_with(s.scene, kReference, assets);
  for (const VariantAxis axis : cpu::variant_axes(6))
    for (int value = 1; value < cpu::axis_value_count(axis); ++value)
      EXPECT_FALSE(same_pixels(reference, render_with(s.scene, with(axis, value), assets)))
          << cpu::axis_value_name(axis, value);
}

TEST(GradeVariantTwins, AxesOutsideATaskLeaveItsPictureAlone) {
  AssetLibrary assets;
  const VariantScene s = small_scene("02_diffuse_jade_rotated", 2);
  const ImageF reference = render_with(s.scene, kReference, assets);
  EXPECT_TRUE(same_pixels(reference, render_with(s.scene, with(VariantAxis::orientation, 5), assets)));
  EXPECT_TRUE(same_pixels(reference, render_with(s.scene, with(VariantAxis::modulation, 3), assets)));
}

// ---- the variant space ----

TEST(GradeVariantSpace, TaskAxesCountsAndNames) {
  EXPECT_EQ(cpu::task_variants(6).size(), 384u);  // 8 orientations x 4 frames x 3 half-angles x 4 modulations
  EXPECT_EQ(cpu::task_variants(9).size(), 96u);
  EXPECT_EQ(cpu::task_variants(1).size(), 8u);
  EXPECT_EQ(cpu::task_variants(4).size(), 3u);
  EXPECT_EQ(cpu::task_variants(0).size(), 1u);
  EXPECT_EQ(cpu::task_variants(7).size(), 1u);
  EXPECT_EQ(cpu::task_variants(6).front(), kReference);
  std::set<std::string> names;
  for (const TwinVariant& v : cpu::task_variants(6)) names.insert(cpu::variant_name(v, 6));
  EXPECT_EQ(names.size(), 384u);  // every combination has its own name
  EXPECT_EQ(cpu::variant_name(kReference, 6), "reference");
  TwinVariant v = with(VariantAxis::orientation, 1);
  cpu::set_axis_value(v, VariantAxis::half_angle, 2);
  EXPECT_EQ(cpu::variant_name(v, 6), "st=(6u,2v), half-angle (L+V)/2 unnormalised");
  EXPECT_EQ(cpu::variant_name(v, 1), "st=(6u,2v)");   // task 1 has no highlight
  EXPECT_EQ(cpu::variant_name(v, 2), "reference");    // task 2 reads neither
  EXPECT_EQ(cpu::axis_value_name(VariantAxis::orientation, 6), "st=(-2v,-6u)");
  EXPECT_EQ(cpu::axis_value_name(VariantAxis::tangent, 3), "normal map x and y flipped");
  EXPECT_EQ(cpu::axis_value_name(VariantAxis::modulation, 2), "decal x (ambient+diffuse+specular)");
  for (const VariantAxis axis : cpu::kVariantAxes)
    for (int value = 0; value < cpu::axis_value_count(axis); ++value)
      EXPECT_EQ(cpu::axis_value(with(axis, value), axis), value);
  EXPECT_THROW(cpu::set_axis_value(v, VariantAxis::tangent, 4), std::out_of_range);
  // The frame follows st: mirroring s mirrors c0 too (c0 = T), unless flipped against it.
  const TwinVariant mirrored = with(VariantAxis::orientation, 1);
  EXPECT_EQ(mirrored.tangent_x_sign, -1);
  EXPECT_EQ(mirrored.tangent_y_sign, 1);
  TwinVariant against = mirrored;
  cpu::set_axis_value(against, VariantAxis::tangent, 1);
  EXPECT_EQ(against.tangent_x_sign, 1);  // c0 = -T with s = 6u
  EXPECT_EQ(cpu::variant_name(against, 3), "st=(6u,2v), normal map x flipped");
}

// ---- the cache and the search ----

TEST(GradeVariantCache, DiskEntriesAreReusedAndStaleOnesRendered) {
  const fs::path dir = tmp_dir("variant_cache");
  AssetLibrary assets;
  const VariantScene s = small_scene("01_decal_emblem_below", 1);
  const TwinVariant v = with(VariantAxis::orientation, 1);
  VariantCache first(dir, assets);
  const ImageF image = first.image(s, v);
  first.envelope(s, v);
  EXPECT_EQ(first.disk_hits(), 0);
  EXPECT_GT(first.renders(), 0);
  VariantCache second(dir, assets);
  EXPECT_TRUE(same_pixels(second.image(s, v), image));
  second.envelope(s, v);
  EXPECT_EQ(second.renders(), 0);
  EXPECT_EQ(second.disk_hits(), 1);
  // Another scene size (the key holds width and height): rendered again.
  VariantScene bigger = s;
  bigger.scene.width = 80;
  VariantCache third(dir, assets);
  EXPECT_EQ(third.image(bigger, v).width, 80);
  EXPECT_EQ(third.renders(), 1);
}

TEST(GradeVariantSearch, FindsTheVariantThatMadeAPicture) {
  AssetLibrary assets;
  const VariantScene s = small_scene("06_bump_lit_brick_pearl", 6);
  TwinVariant student = with(VariantAxis::orientation, 3);  // st=(6u,-2v)
  cpu::set_axis_value(student, VariantAxis::tangent, 1);
  cpu::set_axis_value(student, VariantAxis::modulation, 2);
  VariantCache cache({}, assets);
  VariantSearch search(6, cache);
  const auto m = search.match(s, render_with(s.scene, student, assets));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->name, "st=(6u,-2v), normal map x flipped, decal x (ambient+diffuse+specular)");
  EXPECT_EQ(search.descents(), 1);
  // The next scene tries the match first: no second descent.
  const VariantScene other = small_scene("06_bump_lit_emblem_light_behind", 6);
  ASSERT_TRUE(search.match(other, render_with(other.scene, student, assets)));
  EXPECT_EQ(search.descents(), 1);
}

TEST(GradeVariantSearch, APictureNoVariantMadeMatchesNone) {
  AssetLibrary assets;
  VariantScene s = small_scene("01_decal_emblem_below", 1);
  VariantCache cache({}, assets);
  VariantSearch search(1, cache);
  ImageF grey = render_with(s.scene, kReference, assets);
  for (float& p : grey.pixels) p = 0.5f;
  EXPECT_FALSE(search.match(s, grey));
  EXPECT_FALSE(search.match(s, grey));
  EXPECT_EQ(search.descents(), 1);  // a bug costs one descent, not one per scene
  VariantSearch none(7, cache);      // task 7 has no axes
  EXPECT_FALSE(none.match(s, grey));
  EXPECT_EQ(none.descents(), 0);
}

// ---- whole submissions ----

constexpr const char* R = "reference";

// Every task passes (100) and names exactly these variants.
void expect_variants(const std::string& submission, const std::array<const char*, kTaskCount>& variants) {
  const Graded& g = graded(submission);
  expect_grades(g, {P, P, P, P, P, P, P, P, P, P}, 100.0);
  for (int t = 0; t < kTaskCount; ++t)
    EXPECT_EQ(task_of(g, t)["variant"], variants[static_cast<std::size_t>(t)]) << "task " << t << "\n" << g.output;
}

TEST(GradeVariantSubmission, ReferenceNamesTheReferenceEverywhere) {
  const Graded& g = graded("reference");
  for (int t = 0; t < kTaskCount; ++t) {
    EXPECT_EQ(task_of(g, t)["variant"], R);
    for (const auto& s : task_of(g, t)["scenes"]) EXPECT_EQ(s["variant"], R);
  }
}

// s = 6u with c0 = T: the frame follows st. Tasks 3 and 9 read only
// mirror-symmetric height maps, where this variant and the reference give
// the same picture within tolerances ("reference").
TEST(GradeVariantSubmission, DecalOrientationWithTheFrameThatFollowsIt) {
  const char* st = "st=(6u,2v)";
  expect_variants("variant_st_6u_2v", {R, st, R, R, R, R, st, R, st, R});
}

TEST(GradeVariantSubmission, DecalOrientationPositiveUNegativeV) {
  const char* st = "st=(6u,-2v)";
  expect_variants("variant_st_6u_m2v", {R, st, R, st, R, R, st, R, st, st});
}

TEST(GradeVariantSubmission, DecalOrientationBothNegative) {
  const char* st = "st=(-6u,-2v)";
  expect_variants("variant_st_m6u_m2v", {R, st, R, st, R, R, st, R, st, R});
}

TEST(GradeVariantSubmission, DecalUAndVSwapped) {
  const char* st = "st=(2v,6u)";
  expect_variants("variant_st_swapped", {R, st, R, st, R, R, st, R, st, st});
}

// c0 = T with the reference st: visible in the reflections (8, 9); the
// diffuse bumps of 3 and 6 stay within the reference's tolerances.
TEST(GradeVariantSubmission, FlippedTangentSign) {
  const char* f = "normal map x flipped";
  expect_variants("variant_tangent_flip", {R, R, R, R, R, R, R, R, f, f});
}

// Choice B is within the reference's tolerances on every grading scene: it
// passes the committed goldens, and no search runs.
TEST(GradeVariantSubmission, HalfAnglePerFragment) {
  expect_variants("variant_half_fragment", {R, R, R, R, R, R, R, R, R, R});
}

TEST(GradeVariantSubmission, HalfAngleAsTheUnnormalisedAverage) {
  const char* h = "half-angle (L+V)/2 unnormalised";
  expect_variants("variant_half_average", {R, R, R, R, h, h, h, R, R, R});
}

// H = normalize(lightDirection + eyeDirection) per fragment, the
// interpolated vectors as they come: accepted (docs/grading.md, "Accepted
// variants"). On the grading scenes its pictures are those of the
// unnormalised sum per vertex, whose name it gets; nothing is charged.
TEST(GradeVariantSubmission, HalfAnglePerFragmentFromUnnormalisedVectors) {
  const Graded& g = graded("variant_half_fragment_unnormalised");
  ASSERT_TRUE(g.doc.is_object()) << g.output;
  EXPECT_EQ(g.doc["score"].get<double>(), 100.0) << g.output;
  const std::string h = "half-angle (L+V)/2 unnormalised";
  for (int t = 0; t < kTaskCount; ++t) {
    const std::string variant = task_of(g, t)["variant"].get<std::string>();
    const bool highlight = t == 4 || t == 5 || t == 6 || t == 9;
    EXPECT_TRUE(variant == R || (highlight && variant == h)) << "task " << t << ": " << variant;
  }
}

TEST(GradeVariantSubmission, Task6SpecularModulatedByTheDecal) {
  expect_variants("variant_specular_decal", {R, R, R, R, R, R, "decal x (ambient+diffuse+specular)", R, R, R});
}

TEST(GradeVariantSubmission, Task6AmbientNotModulatedByTheDecal) {
  expect_variants("variant_ambient_unmodulated", {R, R, R, R, R, R, "decal x diffuse only", R, R, R});
}

// Bugs stay bugs: the decal tiled 1 x 1 (torus.vert: every textured task;
// scenes with a solid decal or flat bumps cannot show it and pass) and a
// mirrored reflection vector (07) match no variant.
TEST(GradeVariantSubmission, BugsAreNotAcceptedAsVariants) {
  const Graded& g = graded("variant_bugs");
  const char* F = "fail";
  const char* part = "partial";
  const char* vert = "torus.vert";
  // torus.vert's fault costs 1 and 6 five points, 3, 8 and 9 two; 07 is
  // wrong in every scene by severity, but the named fault
  // reflection_mirrored (docs/grading.md, "Named faults"): 8 off.
  expect_grades(g, {P, part, P, part, P, P, F, F, part, part}, 76.0,
                {nullptr, vert, nullptr, vert, nullptr, nullptr, vert, "07_reflection.frag", vert, vert});
  for (int t = 0; t < kTaskCount; ++t)
    for (const auto& s : task_of(g, t)["scenes"])
      EXPECT_EQ(s["variant"], s["verdict"] == "FAIL" ? "none" : R) << "task " << t << ": " << s;
  EXPECT_EQ(task_of(g, 6)["variant"], "none");
  EXPECT_EQ(task_of(g, 7)["variant"], "none");
}

}  // namespace
}  // namespace sheen
