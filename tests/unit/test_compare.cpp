#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/compare.h"
#include "image/image_io.h"
#include "scene/scene_file.h"
#include "test_paths.h"

namespace sheen {
namespace {

using Paint = std::function<void(int x, int y, float* rgb)>;

ImageF make_image(int w, int h, const Paint& paint, int channels = 3) {
  ImageF image(w, h, channels, 1.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) paint(x, y, &image.at(x, y));
  }
  return image;
}

ImageF flat(int w, int h, float value, int channels = 3) {
  return make_image(w, h, [&](int, int, float* p) { p[0] = p[1] = p[2] = value; }, channels);
}

void set_rgb(float* p, float r, float g, float b) {
  p[0] = r;
  p[1] = g;
  p[2] = b;
}

// A hard-edged disc (pixel centres inside) on a dark blue background.
ImageF disc(int w, int h, double cx, double cy, double radius) {
  return make_image(w, h, [&](int x, int y, float* p) {
    const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
    if (dx * dx + dy * dy <= radius * radius) set_rgb(p, 0.9f, 0.5f, 0.2f);
    else set_rgb(p, 0.1f, 0.1f, 0.2f);
  });
}

// The torus seen from above: a ring, constant or shaded by its angle.
ImageF ring(int w, int h, bool shaded) {
  return make_image(w, h, [&](int x, int y, float* p) {
    const double dx = x + 0.5 - w / 2.0, dy = y + 0.5 - h / 2.0;
    const double r = std::sqrt(dx * dx + dy * dy);
    if (r < 8.0 || r > 20.0) return set_rgb(p, 0.1f, 0.1f, 0.2f);
    const float light = shaded ? static_cast<float>(0.5 + 0.5 * std::cos(std::atan2(dy, dx))) : 1.0f;
    set_rgb(p, light, 0.0f, 0.0f);
  });
}

// Smooth gradient plus deterministic noise (a 32-bit LCG seeded by `seed`).
ImageF noisy_gradient(int w, int h, std::uint32_t seed, float amplitude) {
  std::uint32_t state = seed;
  auto noise = [&] {
    state = state * 1664525u + 1013904223u;
    return amplitude * (static_cast<float>(state >> 8) / 16777216.0f - 0.5f);
  };
  return make_image(w, h, [&](int x, int y, float* p) {
    const float g = static_cast<float>(x) / static_cast<float>(w);
    set_rgb(p, g + noise(), 0.5f + noise(), static_cast<float>(y) / static_cast<float>(h) + noise());
  });
}

Tolerances radius(int d) {
  Tolerances tol;
  tol.position_deviation_px = d;
  return tol;
}

std::filesystem::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::path(SHEEN_TEST_TMP) / "compare" / info->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Compare, IdenticalImagesPassWithZeroErrorAndInfinitePsnr) {
  const ImageF a = noisy_gradient(32, 24, 7, 0.1f);
  const CompareResult r = compare_images(a, a, Tolerances{});
  EXPECT_EQ(r.verdict, Verdict::pass);
  EXPECT_EQ(r.max_error, 0.0);
  EXPECT_EQ(r.mean_error, 0.0);
  EXPECT_TRUE(std::isinf(r.psnr) && r.psnr > 0);
  EXPECT_EQ(r.pixels_over_threshold, 0);
  EXPECT_EQ(r.pixels_failing, 0);
  EXPECT_EQ(r.pixel_count, 32 * 24);
  EXPECT_EQ(r.summary().rfind("PASS max 0.0000", 0), 0u) << r.summary();
}

TEST(Compare, VisiblyDifferentImagesFailEachOther) {
  const ImageF a = noisy_gradient(40, 30, 1, 0.0f);
  const ImageF b = make_image(40, 30, [](int x, int, float* p) { set_rgb(p, 1.0f - static_cast<float>(x) / 40.0f, 0.2f, 0.8f); });
  EXPECT_EQ(compare_images(a, b, Tolerances{}).verdict, Verdict::fail);
  EXPECT_EQ(compare_images(b, a, Tolerances{}).verdict, Verdict::fail);
}

TEST(Compare, ConstantRingFailsAgainstShadedRing) {
  const CompareResult r = compare_images(ring(48, 48, true), ring(48, 48, false), Tolerances{});
  EXPECT_EQ(r.verdict, Verdict::fail);
  EXPECT_GT(r.pixels_failing, 100);
  EXPECT_GT(r.max_residual, 0.5);
}

TEST(Compare, OnePixelShiftPassesWithDeviationOneOnly) {
  const ImageF ref = disc(80, 60, 40.0, 30.0, 20.0);
  const ImageF res = disc(80, 60, 41.0, 30.0, 20.0);
  const CompareResult rescued = compare_images(ref, res, radius(1));
  EXPECT_EQ(rescued.verdict, Verdict::pass) << rescued.summary();
  EXPECT_GT(rescued.pixels_over_threshold, 40);
  EXPECT_EQ(rescued.pixels_failing, 0);
  EXPECT_EQ(rescued.max_residual, 0.0);
  const CompareResult strict = compare_images(ref, res, radius(0));
  EXPECT_EQ(strict.verdict, Verdict::fail) << strict.summary();
  EXPECT_EQ(strict.pixels_failing, strict.pixels_over_threshold);
}

TEST(Compare, TwoPixelShiftFailsWithDeviationOne) {
  const CompareResult r = compare_images(disc(80, 60, 40.0, 30.0, 20.0), disc(80, 60, 42.0, 30.0, 20.0), radius(1));
  EXPECT_EQ(r.verdict, Verdict::fail) << r.summary();
  EXPECT_GT(r.pixels_failing, 60);
  EXPECT_TRUE(compare_images(disc(80, 60, 40.0, 30.0, 20.0), disc(80, 60, 42.0, 30.0, 20.0), radius(2)).verdict ==
              Verdict::pass);
}

TEST(Compare, NonSquareImageReportsPositionRowZeroTop) {
  const ImageF ref = flat(37, 11, 0.25f);
  ImageF res = ref;
  res.at(36, 10, 2) = 0.75f;
  const CompareResult r = compare_images(ref, res, Tolerances{});
  EXPECT_EQ(r.max_x, 36);
  EXPECT_EQ(r.max_y, 10);
  EXPECT_EQ(r.max_channel, 2);
  EXPECT_FLOAT_EQ(static_cast<float>(r.max_reference), 0.25f);
  EXPECT_FLOAT_EQ(static_cast<float>(r.max_result), 0.75f);
  EXPECT_EQ(r.pixels_failing, 1);
  EXPECT_EQ(r.pixel_count, 37 * 11);
}

TEST(Compare, SizeMismatchThrowsWithDiffExitCode) {
  try {
    compare_images(flat(8, 8, 0.5f), flat(8, 9, 0.5f), Tolerances{});
    FAIL() << "no exception";
  } catch (const SizeMismatch& e) {
    EXPECT_EQ(static_cast<int>(e.code()), 3);
    EXPECT_NE(std::string(e.what()).find("8x9"), std::string::npos) << e.what();
  }
}

TEST(Compare, TooFewChannelsThrowsSizeMismatch) {
  EXPECT_THROW(compare_images(flat(4, 4, 0.5f, 2), flat(4, 4, 0.5f, 2), Tolerances{}), SizeMismatch);
  EXPECT_THROW(compare_images(flat(4, 4, 0.5f, 3), flat(4, 4, 0.5f, 2), Tolerances{}), SizeMismatch);
  EXPECT_EQ(compare_images(flat(4, 4, 0.5f, 2), flat(4, 4, 0.5f, 2), Tolerances{}, 1).verdict, Verdict::pass);
}

// Found by tests/fuzz/fuzz_diff_command: a scene's allowed_failing_percent of
// 1e300 overflowed the conversion of percent% of the pixels to an integer.
TEST(Compare, PercentagesOver100AreUsageErrors) {
  for (double percent : {100.5, 1e300}) {
    Tolerances allowed, warn;
    allowed.allowed_failing_percent = percent;
    warn.warn_failing_percent = percent;
    for (const Tolerances& tol : {allowed, warn}) {
      try {
        compare_images(flat(4, 4, 0.5f), flat(4, 4, 0.5f), tol);
        FAIL() << "no exception for " << percent;
      } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::usage);
        EXPECT_NE(std::string(e.what()).find("must be in 0..100"), std::string::npos) << e.what();
      }
    }
  }
  Tolerances full;
  full.allowed_failing_percent = 100.0;
  EXPECT_EQ(compare_images(flat(4, 4, 0.5f), flat(4, 4, 0.0f), full).pixels_allowed, 16);
}

TEST(Compare, NanInResultFailsAndIsLocated) {
  const ImageF ref = flat(20, 10, 0.5f);
  ImageF res = ref;
  res.at(15, 7, 0) = std::numeric_limits<float>::quiet_NaN();
  res.at(5, 3, 1) = std::numeric_limits<float>::quiet_NaN();
  const CompareResult r = compare_images(ref, res, Tolerances{});
  EXPECT_EQ(r.verdict, Verdict::fail);
  EXPECT_EQ(r.nonfinite_count, 2);
  EXPECT_EQ(r.nonfinite_x, 5);
  EXPECT_EQ(r.nonfinite_y, 3);
  EXPECT_EQ(r.nonfinite_channel, 1);
  EXPECT_EQ(r.max_error, 0.0);  // metrics are over the finite pixels
  EXPECT_NE(r.summary().find("nonfinite 2, first at (5,3) ch 1"), std::string::npos) << r.summary();
}

TEST(Compare, InfinityInResultFailsEvenWithGenerousTolerances) {
  const ImageF ref = flat(20, 10, 0.5f);
  ImageF res = ref;
  res.at(19, 0, 2) = std::numeric_limits<float>::infinity();
  Tolerances tol;
  tol.allowed_failing_percent = 100.0;
  tol.warn_failing_percent = 100.0;
  tol.hard_cap = 1e30;
  const CompareResult r = compare_images(ref, res, tol);
  EXPECT_EQ(r.verdict, Verdict::fail);
  EXPECT_EQ(r.nonfinite_count, 1);
  EXPECT_EQ(r.nonfinite_x, 19);
  EXPECT_EQ(r.nonfinite_y, 0);
  EXPECT_EQ(r.nonfinite_channel, 2);
}

TEST(Compare, NanInReferenceThrowsInputErrorNamingThePixel) {
  ImageF ref = flat(6, 5, 0.5f);
  ref.at(4, 2, 1) = std::numeric_limits<float>::quiet_NaN();
  try {
    compare_images(ref, flat(6, 5, 0.5f), Tolerances{});
    FAIL() << "no exception";
  } catch (const SizeMismatch&) {
    FAIL() << "not a size mismatch";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_NE(std::string(e.what()).find("(4,2) channel 1"), std::string::npos) << e.what();
  }
}

// 100 x 100, defaults: 10 pixels may fail at 4/255, 100 at 12/255.
CompareResult speckled(int count, float delta) {
  const ImageF ref = flat(100, 100, 0.5f);
  ImageF res = ref;
  for (int i = 0; i < count; ++i) res.at((i * 7) % 100, (i * 13 + i / 100) % 100, 0) += delta;  // distinct
  return compare_images(ref, res, Tolerances{});
}

TEST(Compare, WarnTierBetweenThresholdAndWarnThreshold) {
  EXPECT_EQ(speckled(10, 8.0f / 255.0f).verdict, Verdict::pass);
  const CompareResult warn = speckled(50, 8.0f / 255.0f);
  EXPECT_EQ(warn.verdict, Verdict::warn) << warn.summary();
  EXPECT_EQ(warn.pixels_failing, 50);
  EXPECT_EQ(warn.pixels_failing_warn, 0);
  EXPECT_EQ(speckled(100, 20.0f / 255.0f).verdict, Verdict::warn);  // 1% may fail 12/255
  EXPECT_EQ(speckled(101, 20.0f / 255.0f).verdict, Verdict::fail);
  EXPECT_EQ(speckled(500, 8.0f / 255.0f).summary().rfind("WARN", 0), 0u);
}

TEST(Compare, HardCapFailsOnePixelWithinTheAllowance) {
  const CompareResult huge = speckled(1, 0.6f);  // residual 0.6 > hard cap 0.5
  EXPECT_EQ(huge.pixels_failing, 1);
  EXPECT_LE(huge.pixels_failing, huge.pixels_allowed);
  EXPECT_NEAR(huge.max_residual, 0.6, 1e-6);
  EXPECT_EQ(huge.verdict, Verdict::fail);
  EXPECT_EQ(speckled(1, 0.45f).verdict, Verdict::pass);  // under the cap
}

TEST(Compare, EightBitStepsAtTheThresholdPass) {
  // Every k/255 vs (k+4)/255 pair passes 4/255 despite float rounding; 5 fails.
  auto steps = [](int delta) {
    return make_image(252, 1, [delta](int x, int, float* p) {
      const float v = static_cast<float>(x + delta) / 255.0f;
      set_rgb(p, v, v, v);
    });
  };
  Tolerances tol = radius(0);
  EXPECT_EQ(compare_images(steps(0), steps(4), tol).pixels_over_threshold, 0);
  EXPECT_EQ(compare_images(steps(0), steps(5), tol).pixels_over_threshold, 252);
}

TEST(Compare, MetricsOfAHandComputedTwoByTwo) {
  ImageF ref(2, 2, 4, 0.0f);
  ImageF res(2, 2, 4, 0.0f);
  res.at(1, 0, 0) = 0.25f;
  res.at(0, 1, 1) = 0.5f;
  res.at(1, 1, 3) = 1.0f;  // alpha is not compared
  const CompareResult r = compare_images(ref, res, Tolerances{});
  EXPECT_DOUBLE_EQ(r.mean_error, 0.75 / 12.0);
  EXPECT_DOUBLE_EQ(r.rmse, std::sqrt(0.3125 / 12.0));
  EXPECT_NEAR(r.psnr, 10.0 * std::log10(12.0 / 0.3125), 1e-9);  // 15.843 dB
  EXPECT_EQ(r.max_error, 0.5);
  EXPECT_EQ(r.max_x, 0);
  EXPECT_EQ(r.max_y, 1);
  EXPECT_EQ(r.max_channel, 1);
  EXPECT_EQ(r.pixels_over_threshold, 2);
}

void expect_same(const CompareResult& a, const CompareResult& b) {
  EXPECT_EQ(a.summary(), b.summary());
  EXPECT_EQ(a.mean_error, b.mean_error);  // bit-identical, not near
  EXPECT_EQ(a.rmse, b.rmse);
  EXPECT_EQ(a.psnr, b.psnr);
  EXPECT_EQ(a.max_residual, b.max_residual);
  EXPECT_EQ(a.pixels_failing, b.pixels_failing);
  EXPECT_EQ(a.pixels_failing_warn, b.pixels_failing_warn);
}

TEST(Compare, ThreadCountDoesNotChangeAnyBit) {
  const ImageF ref = noisy_gradient(61, 47, 3, 0.05f);
  const ImageF res = noisy_gradient(61, 47, 4, 0.05f);
  const CompareResult one = compare_images(ref, res, Tolerances{}, 3, 1);
  EXPECT_GT(one.pixels_failing, 0);
  expect_same(one, compare_images(ref, res, Tolerances{}, 3, 2));
  expect_same(one, compare_images(ref, res, Tolerances{}, 3, 7));
  expect_same(one, compare_images(ref, res, Tolerances{}, 3, 0));
  EXPECT_EQ(error_mask_image(ref, res, Tolerances{}, 3, 1).pixels,
            error_mask_image(ref, res, Tolerances{}, 3, 7).pixels);
}

TEST(Compare, ErrorMaskColours) {
  // A vertical edge moved by one pixel (rescued) and one stray bright pixel.
  auto edge = [](int at) {
    return make_image(12, 6, [at](int x, int, float* p) { const float v = x >= at ? 1.0f : 0.0f; set_rgb(p, v, v, v); });
  };
  const ImageF ref = edge(6);
  ImageF res = edge(7);
  set_rgb(&res.at(1, 1), 1.0f, 0.0f, 0.0f);
  const ImageF mask = error_mask_image(ref, res, radius(1));
  ASSERT_EQ(mask.channels, 3);
  auto rgb = [&](int x, int y) { return std::vector<float>(&mask.at(x, y), &mask.at(x, y) + 3); };
  EXPECT_EQ(rgb(1, 1), (std::vector<float>{1.0f, 0.0f, 0.0f}));  // fails tier 2
  EXPECT_EQ(rgb(6, 3), (std::vector<float>{1.0f, 1.0f, 0.0f}));  // rescued
  EXPECT_EQ(rgb(9, 3), (std::vector<float>{0.3f, 0.3f, 0.3f}));  // white dimmed
  EXPECT_EQ(rgb(2, 4), (std::vector<float>{0.0f, 0.0f, 0.0f}));  // black dimmed
}

TEST(Compare, DifferenceImageScalesAndClamps) {
  const ImageF ref = flat(3, 2, 0.5f, 4);
  ImageF res = ref;
  res.at(0, 0, 0) = 0.45f;
  res.at(2, 1, 2) = 0.0f;
  const ImageF d = difference_image(ref, res);
  ASSERT_EQ(d.channels, 3);
  EXPECT_NEAR(d.at(0, 0, 0), 0.5f, 1e-6f);
  EXPECT_EQ(d.at(2, 1, 2), 1.0f);
  EXPECT_EQ(d.at(1, 1, 1), 0.0f);
}

// --- The edge rule and the bias tier (docs/tolerances.md, "Edges", "Bias tier") ---

// A smoothly shaded disc (red falls 0.2 across the image, under 1/255 a
// pixel) on a flat background; `shift` is added to every disc pixel.
ImageF shaded_disc(int w, int h, double cx, double cy, double radius, float shift = 0.0f) {
  return make_image(w, h, [&](int x, int y, float* p) {
    const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
    if (dx * dx + dy * dy > radius * radius) return set_rgb(p, 0.1f, 0.1f, 0.2f);
    const float shade = 0.7f - 0.2f * static_cast<float>(x) / static_cast<float>(w);
    set_rgb(p, shade + shift, 0.4f + shift, 0.3f + shift);
  });
}

TEST(CompareBias, UniformShiftOverSmoothObjectFailsThroughTheBiasTier) {
  const ImageF ref = shaded_disc(128, 96, 64.0, 48.0, 40.0);
  const ImageF res = shaded_disc(128, 96, 64.0, 48.0, 40.0, 3.0f / 255.0f);
  const CompareResult r = compare_images(ref, res, Tolerances{});
  EXPECT_EQ(r.pixels_over_threshold, 0) << r.summary();  // every pixel passes tier 1
  EXPECT_EQ(r.verdict, Verdict::fail) << r.summary();
  EXPECT_GT(r.bias_tiles_over, 4);
  EXPECT_NEAR(r.max_tile_bias, 3.0 / 255.0, 1e-6);  // a tile inside the disc
  ASSERT_EQ(r.bias_tile_mean.size(), 3u);
  EXPECT_NEAR(r.bias_tile_mean[1], 3.0 / 255.0, 1e-6);
  EXPECT_NE(r.summary().find("bias +0.01176"), std::string::npos) << r.summary();
  Tolerances loose;
  loose.bias_threshold = 3.5 / 255.0;
  EXPECT_EQ(compare_images(ref, res, loose).verdict, Verdict::pass);
  // Negative shifts too, and the image-wide mean of the smooth pixels.
  const CompareResult darker = compare_images(res, ref, Tolerances{});
  EXPECT_EQ(darker.verdict, Verdict::fail);
  EXPECT_NEAR(darker.max_tile_bias, -3.0 / 255.0, 1e-6);
  EXPECT_LT(darker.bias_mean[0], -1.0 / 255.0);
}

TEST(CompareBias, ShadedObjectMovedByOnePixelStillPasses) {
  const ImageF ref = shaded_disc(128, 96, 64.0, 48.0, 40.0);
  for (const auto& [dx, dy] : {std::pair{1.0, 0.0}, std::pair{0.0, -1.0}, std::pair{1.0, 1.0}}) {
    const ImageF res = shaded_disc(128, 96, 64.0 + dx, 48.0 + dy, 40.0);
    const CompareResult r = compare_images(ref, res, Tolerances{});
    EXPECT_EQ(r.verdict, Verdict::pass) << r.summary();
    EXPECT_GT(r.pixels_rescued, 40);  // the silhouette, rescued as an edge
    EXPECT_EQ(r.pixels_failing, 0);
    EXPECT_EQ(r.bias_tiles_over, 0);
    EXPECT_GT(r.bias_tiles_judged, 10);
  }
}

// Red rises 3/255 a pixel (smooth: under edge_threshold); the result's red
// is 6/255 higher. A neighbour one pixel over matches within 4/255, so the
// position search alone would absorb the shift everywhere.
TEST(CompareBias, SmoothRegionShiftIsNotRescuedByTier2) {
  auto ramp = [](float shift) {
    return make_image(64, 48, [shift](int x, int, float* p) { set_rgb(p, static_cast<float>(x) * 3.0f / 255.0f + shift, 0.5f, 0.5f); });
  };
  const ImageF ref = ramp(0.0f), res = ramp(6.0f / 255.0f);
  const CompareResult r = compare_images(ref, res, Tolerances{});
  EXPECT_EQ(r.verdict, Verdict::fail) << r.summary();
  EXPECT_EQ(r.pixels_rescued, 0);
  EXPECT_EQ(r.pixels_failing, 64 * 48);
  const ImageF mask = error_mask_image(ref, res, Tolerances{});
  EXPECT_EQ(mask.at(30, 20, 1), 0.0f);  // red, not yellow
  Tolerances everywhere;  // edge_threshold 0: every pixel an edge, no bias tier
  everywhere.edge_threshold = 0.0;
  const CompareResult old_model = compare_images(ref, res, everywhere);
  EXPECT_EQ(old_model.pixels_rescued, 64 * 48 - 2 * 48) << old_model.summary();
  EXPECT_EQ(old_model.pixels_failing, 2 * 48);  // the first and last columns have no neighbour that matches
  EXPECT_EQ(old_model.bias_tiles_judged, 0);
  // At 5/255 a pixel the ramp is an edge: rescued as before.
  auto steep = [](float shift) {
    return make_image(64, 48, [shift](int x, int, float* p) { set_rgb(p, static_cast<float>(x) * 5.0f / 255.0f + shift, 0.5f, 0.5f); });
  };
  EXPECT_GT(compare_images(steep(0.0f), steep(6.0f / 255.0f), Tolerances{}).pixels_rescued, 0);
}

// What the drivers differ by on smooth pixels (docs/tolerances.md, "Measured:
// the edge and bias bounds"): rounding noise of +-1/255 and a tile bias of at
// most 0.33/255 on llvmpipe. Noise of that kind with over twice that bias
// passes.
TEST(CompareBias, NoiseOfTheMeasuredSizePasses) {
  constexpr float kMeasuredBias = 0.75f / 255.0f;
  const ImageF ref = shaded_disc(128, 96, 64.0, 48.0, 40.0);
  ImageF res = ref;
  std::uint32_t state = 12345u;
  for (float& v : res.pixels) {
    state = state * 1664525u + 1013904223u;
    v += static_cast<float>(static_cast<int>(state >> 30) % 3 - 1) / 255.0f + kMeasuredBias;
  }
  const CompareResult r = compare_images(ref, res, Tolerances{});
  EXPECT_EQ(r.verdict, Verdict::pass) << r.summary();
  EXPECT_EQ(r.bias_tiles_over, 0);
  EXPECT_GT(r.bias_tiles_judged, 10);
  EXPECT_LT(std::abs(r.max_tile_bias), Tolerances{}.bias_threshold);
  EXPECT_GT(std::abs(r.max_tile_bias), 0.5f / 255.0f);
}

TEST(CompareBias, ThreadCountDoesNotChangeTheBias) {
  const ImageF ref = shaded_disc(97, 61, 50.0, 30.0, 25.0);
  const ImageF res = shaded_disc(97, 61, 50.5, 30.0, 25.0, 1.0f / 255.0f);
  const CompareResult one = compare_images(ref, res, Tolerances{}, 3, 1);
  for (int threads : {2, 5, 0}) {
    const CompareResult many = compare_images(ref, res, Tolerances{}, 3, threads);
    EXPECT_EQ(one.max_tile_bias, many.max_tile_bias);
    EXPECT_EQ(one.bias_mean, many.bias_mean);
    EXPECT_EQ(one.summary(), many.summary());
  }
}

TEST(CompareBias, SceneFilesSetTheEdgeAndBiasTolerances) {
  const Scene scene = scene_from_json(
      nlohmann::json::parse(R"({"tolerance": {"edge_threshold": 0, "bias_threshold": 0.02, "bias_tile": 8}})"), {});
  EXPECT_EQ(scene.tolerances.edge_threshold, 0.0);
  EXPECT_EQ(scene.tolerances.bias_threshold, 0.02);
  EXPECT_EQ(scene.tolerances.bias_tile_px, 8);
  EXPECT_THROW(scene_from_json(nlohmann::json::parse(R"({"tolerance": {"bias_tile": 0}})"), {}), Error);
  EXPECT_THROW(scene_from_json(nlohmann::json::parse(R"({"tolerance": {"bias_threshold": -1}})"), {}), Error);
}

TEST(CompareBias, BadBiasTolerancesAreUsageErrors) {
  const ImageF a = flat(8, 8, 0.5f);
  Tolerances tile;
  tile.bias_tile_px = 0;
  EXPECT_THROW(compare_images(a, a, tile), Error);
  Tolerances edge;
  edge.edge_threshold = -1.0;
  EXPECT_THROW(compare_images(a, a, edge), Error);
}

// --- The CLI end to end (needs the whole `sheen` binary to link) ---

struct CliRun {
  int exit_code;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

CliRun run_sheen(const std::filesystem::path& dir, const std::string& args) {
  const std::string command = std::string(SHEEN_BINARY) + " " + args + " >" + (dir / "out.txt").string() +
                              " 2>" + (dir / "err.txt").string();
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out.txt"), slurp(dir / "err.txt")};
}

std::string png(const std::filesystem::path& dir, const std::string& name, const ImageF& image) {
  const auto file = dir / name;
  write_png(file, to_image8(image));
  return file.string();
}

TEST(CompareCli, PassAndFailExitCodes) {
  const auto dir = test_dir();
  const std::string a = png(dir, "a.png", disc(64, 48, 32.0, 24.0, 15.0));
  const std::string shifted = png(dir, "shifted.png", disc(64, 48, 33.0, 24.0, 15.0));
  const std::string far = png(dir, "far.png", disc(64, 48, 40.0, 24.0, 15.0));
  CliRun same = run_sheen(dir, "diff " + a + " " + shifted);
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  EXPECT_EQ(same.out.rfind("PASS max", 0), 0u) << same.out;
  CliRun strict = run_sheen(dir, "diff --deviation 0 " + a + " " + shifted);
  EXPECT_EQ(strict.exit_code, 2) << strict.out << strict.err;
  const auto mask = dir / "mask.png";
  CliRun fail = run_sheen(dir, "diff --mask " + mask.string() + " " + a + " " + far);
  EXPECT_EQ(fail.exit_code, 2) << fail.out << fail.err;
  EXPECT_EQ(fail.out.rfind("FAIL", 0), 0u) << fail.out;
  EXPECT_EQ(read_image8(mask).width, 64);
}

TEST(CompareCli, WarnExitCodeAndJson) {
  const auto dir = test_dir();
  const std::string a = png(dir, "a.png", flat(20, 20, 0.5f));
  ImageF b = flat(20, 20, 0.5f);
  b.at(3, 4, 0) += 8.0f / 255.0f;  // 1 pixel of 400 = 0.25%: over 0.1%, under 1%
  const std::string bp = png(dir, "b.png", b);
  CliRun warn = run_sheen(dir, "diff --json " + a + " " + bp);
  EXPECT_EQ(warn.exit_code, 1) << warn.out << warn.err;
  const auto j = nlohmann::json::parse(warn.out);
  EXPECT_EQ(j["verdict"], "WARN");
  EXPECT_EQ(j["pixels_failing"], 1);
  EXPECT_EQ(j["max_pixel"]["x"], 3);
  EXPECT_EQ(j["max_pixel"]["y"], 4);
  EXPECT_EQ(j["bias"]["mean"].size(), 3u);  // the bias tier's metrics
  EXPECT_EQ(j["bias"]["tiles_over"], 0);
  EXPECT_TRUE(j["bias"].contains("max_tile_bias"));
  EXPECT_EQ(j["tolerance"]["bias_tile_px"], 16);
  CliRun loose = run_sheen(dir, "diff --threshold8 8 " + a + " " + bp);
  EXPECT_EQ(loose.exit_code, 0) << loose.out << loose.err;
  std::ofstream(dir / "loose.json") << R"({"tolerance": {"threshold": 0.05}})";
  CliRun scene = run_sheen(dir, "diff --scene " + (dir / "loose.json").string() + " " + a + " " + bp);
  EXPECT_EQ(scene.exit_code, 0) << scene.out << scene.err;
  CliRun overridden = run_sheen(dir, "diff --threshold 0 --scene " + (dir / "loose.json").string() + " " + a + " " + bp);
  EXPECT_EQ(overridden.exit_code, 1) << overridden.out << overridden.err;
}

TEST(CompareCli, SizeMismatchAndFileErrorExitCodes) {
  const auto dir = test_dir();
  const std::string a = png(dir, "a.png", flat(16, 16, 0.5f));
  const std::string b = png(dir, "b.png", flat(16, 15, 0.5f));
  CliRun size = run_sheen(dir, "diff " + a + " " + b);
  EXPECT_EQ(size.exit_code, 3) << size.out << size.err;
  EXPECT_NE(size.err.find("16x15"), std::string::npos) << size.err;
  const std::string missing = (dir / "missing.png").string();
  CliRun file = run_sheen(dir, "diff " + a + " " + missing);
  EXPECT_EQ(file.exit_code, 4) << file.out << file.err;
  EXPECT_EQ(file.err.rfind("sheen diff: " + missing + ":", 0), 0u) << file.err;
  EXPECT_EQ(file.err.find('\n'), file.err.size() - 1) << "one line: " << file.err;
}

// A flat image with one pixel off by 10/255; thresholds 4/255, no WARN tier.
struct OffPixel {
  ImageF ref = flat(20, 20, 0.5f);
  ImageF res = flat(20, 20, 0.5f);
  Tolerances tol;
  OffPixel() {
    res.at(7, 9, 1) += 10.0f / 255.0f;
    tol.warn_threshold = tol.threshold;
    tol.warn_failing_percent = 0.0;
  }
};

TEST(CompareEnvelope, EnvelopeAtThePixelRescuesIt) {
  const OffPixel p;
  const CompareResult without = compare_images(p.ref, p.res, p.tol);
  EXPECT_EQ(without.verdict, Verdict::fail);
  EXPECT_EQ(without.pixels_failing, 1);
  ImageF envelope(20, 20, 1, 0.0f);
  envelope.at(7, 9) = 8.0f / 255.0f;  // 4/255 + 8/255 >= 10/255
  const CompareResult with = compare_images(p.ref, p.res, p.tol, 3, 0, &envelope);
  EXPECT_EQ(with.verdict, Verdict::pass);
  EXPECT_EQ(with.pixels_over_threshold, 0);
  EXPECT_EQ(with.pixels_failing, 0);
  EXPECT_FLOAT_EQ(static_cast<float>(with.max_error), 10.0f / 255.0f);  // metrics unchanged
  const ImageF mask = error_mask_image(p.ref, p.res, p.tol, 3, 1, &envelope);
  EXPECT_NE(mask.at(7, 9, 1), 0.0f);  // not red
  EXPECT_EQ(error_mask_image(p.ref, p.res, p.tol).at(7, 9, 1), 0.0f);  // red without
  envelope.at(7, 9) = 5.0f / 255.0f;  // 9/255: not enough
  EXPECT_EQ(compare_images(p.ref, p.res, p.tol, 3, 0, &envelope).verdict, Verdict::fail);
  envelope.at(7, 9) = 0.0f;
  envelope.at(8, 9) = 8.0f / 255.0f;  // a neighbour's envelope does not count
  EXPECT_EQ(compare_images(p.ref, p.res, p.tol, 3, 0, &envelope).verdict, Verdict::fail);
}

TEST(CompareEnvelope, EmptyEnvelopeIsNoEnvelopeAndMismatchesThrow) {
  const OffPixel p;
  const ImageF none;
  EXPECT_EQ(compare_images(p.ref, p.res, p.tol, 3, 0, &none).pixels_failing, 1);
  const ImageF small(20, 19, 1, 1.0f), rgb(20, 20, 3, 1.0f);
  EXPECT_THROW(compare_images(p.ref, p.res, p.tol, 3, 0, &small), SizeMismatch);
  EXPECT_THROW(compare_images(p.ref, p.res, p.tol, 3, 0, &rgb), SizeMismatch);
  EXPECT_THROW(error_mask_image(p.ref, p.res, p.tol, 3, 0, &small), SizeMismatch);
  ImageF negative(20, 20, 1, 0.0f);
  negative.at(1, 2) = -0.5f;
  EXPECT_THROW(compare_images(p.ref, p.res, p.tol, 3, 0, &negative), Error);
}

TEST(CompareEnvelope, DiffEnvelopeOption) {
  const auto dir = test_dir();
  const OffPixel p;
  const std::string a = png(dir, "a.png", p.ref), b = png(dir, "b.png", p.res);
  Image8 envelope(20, 20, 1, 0);
  envelope.at(7, 9) = 8;  // 8/255
  write_png(dir / "e.png", envelope);
  const std::string strict = " --warn-threshold " + std::to_string(p.tol.threshold) + " --warn-percent 0 ";
  CliRun without = run_sheen(dir, "diff" + strict + a + " " + b);
  EXPECT_EQ(without.exit_code, 2) << without.out << without.err;
  CliRun with = run_sheen(dir, "diff" + strict + "--envelope " + (dir / "e.png").string() + " " + a + " " + b);
  EXPECT_EQ(with.exit_code, 0) << with.out << with.err;
  write_png(dir / "rgb.png", Image8(20, 20, 3, 8));
  CliRun mismatch = run_sheen(dir, "diff --envelope " + (dir / "rgb.png").string() + " " + a + " " + b);
  EXPECT_EQ(mismatch.exit_code, 3) << mismatch.out << mismatch.err;
}

}  // namespace
}  // namespace sheen
