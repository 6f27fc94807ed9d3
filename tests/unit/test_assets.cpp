#include <gtest/gtest.h>

#include <stb/stb_image_write.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "assets/asset_export.h"
#include "assets/asset_library.h"
#include "assets/cube_map_faces.h"
#include "assets/mip_chain.h"
#include "assets/normal_map.h"
#include "assets/procedural.h"
#include "image/image_io.h"
#include "util/error.h"
#include "test_paths.h"

namespace sheen {
namespace {

namespace fs = std::filesystem;

fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = fs::path(SHEEN_TEST_TMP) / "assets" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Image8 grey_image(int w, int h, std::initializer_list<int> values) {
  Image8 image(w, h, 1);
  std::transform(values.begin(), values.end(), image.pixels.begin(),
                 [](int v) { return static_cast<std::uint8_t>(v); });
  return image;
}

std::array<int, 3> texel3(const Image8& image, int x, int y) {
  return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)};
}

// A real (RLE) TGA, as the course's files are.
void write_test_tga(const fs::path& file, const Image8& image) {
  fs::create_directories(file.parent_path());
  ASSERT_NE(stbi_write_tga(file.c_str(), image.width, image.height, image.channels, image.pixels.data()), 0);
}

Image8 flat_rgb(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image8 image(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      image.at(x, y, 0) = r;
      image.at(x, y, 1) = g;
      image.at(x, y, 2) = b;
    }
  return image;
}

std::string error_message(const std::function<void()>& f, ExitCode expected) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), expected);
    return e.what();
  }
  ADD_FAILURE() << "no sheen::Error thrown";
  return {};
}

// ---- normal maps ---------------------------------------------------------

// Heights 0 1 / 0 0 (bytes 0 255 / 0 0), scale 2, byte = trunc(128 + 127 n):
//  (0,0): c=0 cx=1 cy=0 -> (-2, 0, 1)/sqrt5 = (-.8944, 0, .4472) -> 14 128 184
//  (1,0): c=1 cx=0 (wraps to column 0) cy=0 -> (2, 2, 1)/3 -> 212 212 170
//  (0,1): c=0 cx=0 cy=0 (wraps to row 0) -> (0, 0, 1) -> 128 128 255
//  (1,1): c=0 cx=0 cy=1 (row 0) -> (0, -2, 1)/sqrt5 -> 128 14 184
TEST(AssetsNormalMap, TwoByTwoAtScaleTwoWrapsAround) {
  const Image8 n = height_to_normal_map(grey_image(2, 2, {0, 255, 0, 0}), 2.0f);
  ASSERT_EQ(n.channels, 3);
  EXPECT_EQ(texel3(n, 0, 0), (std::array<int, 3>{14, 128, 184}));
  EXPECT_EQ(texel3(n, 1, 0), (std::array<int, 3>{212, 212, 170}));
  EXPECT_EQ(texel3(n, 0, 1), (std::array<int, 3>{128, 128, 255}));
  EXPECT_EQ(texel3(n, 1, 1), (std::array<int, 3>{128, 14, 184}));
}

// Heights 0 .2 .4 / 1 0 0 (bytes 0 51 102 / 255 0 0), scale 2:
//  (0,0): (-.4, -2, 1)/sqrt5.16 = (-.1761, -.8805, .4402) -> 105 16 183
//  (1,0): (-.4, .4, 1)/sqrt1.32 = (-.3482, .3482, .8704) -> 83 172 238
//  (2,0): cx wraps to 0: (.8, .8, 1)/sqrt2.28 = (.5298, .5298, .6623) -> 195 195 212
//  (0,1): cy wraps to row 0: (2, 2, 1)/3 -> 212 212 170
//  (1,1): (0, -.4, 1)/sqrt1.16 = (0, -.3714, .9285) -> 128 80 245
//  (2,1): cx = h(0,1) = 1: (-2, -.8, 1)/sqrt5.64 = (-.8422, -.3369, .4211) -> 21 85 181
TEST(AssetsNormalMap, ThreeByTwoAtScaleTwo) {
  const Image8 n = height_to_normal_map(grey_image(3, 2, {0, 51, 102, 255, 0, 0}), 2.0f);
  EXPECT_EQ(texel3(n, 0, 0), (std::array<int, 3>{105, 16, 183}));
  EXPECT_EQ(texel3(n, 1, 0), (std::array<int, 3>{83, 172, 238}));
  EXPECT_EQ(texel3(n, 2, 0), (std::array<int, 3>{195, 195, 212}));
  EXPECT_EQ(texel3(n, 0, 1), (std::array<int, 3>{212, 212, 170}));
  EXPECT_EQ(texel3(n, 1, 1), (std::array<int, 3>{128, 80, 245}));
  EXPECT_EQ(texel3(n, 2, 1), (std::array<int, 3>{21, 85, 181}));
}

TEST(AssetsNormalMap, ScaleZeroIsFlat) {
  const Image8 n = height_to_normal_map(grey_image(3, 2, {0, 51, 102, 255, 0, 0}), 0.0f);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) EXPECT_EQ(texel3(n, x, y), (std::array<int, 3>{128, 128, 255}));
}

// n(-s) = (-nx, -ny, nz); trunc(128 + a) + trunc(128 - a) = 255 unless a is
// an integer (here only a = 0, both 128).
TEST(AssetsNormalMap, NegativeScaleMirrorsXAndY) {
  const Image8 h = grey_image(3, 2, {0, 51, 102, 255, 0, 0});
  const Image8 pos = height_to_normal_map(h, 2.0f), neg = height_to_normal_map(h, -2.0f);
  EXPECT_EQ(texel3(neg, 0, 0), (std::array<int, 3>{150, 239, 183}));
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      for (int k = 0; k < 2; ++k) {
        const int p = pos.at(x, y, k), q = neg.at(x, y, k);
        EXPECT_TRUE(p + q == 255 || (p == 128 && q == 128)) << x << "," << y << " " << k;
      }
      EXPECT_EQ(pos.at(x, y, 2), neg.at(x, y, 2));
    }
}

// A flat 4x3 map at 100 with two raised texels: (0,1) is the right-hand
// neighbour of the last column's (3,1); (2,0) is the lower neighbour of the
// last row's (2,2). Only those two see a slope (byte < 128 in x, resp. y).
TEST(AssetsNormalMap, LastColumnAndRowUseWrappedNeighbours) {
  Image8 h(4, 3, 1, 100);
  h.at(0, 1) = 200;
  h.at(2, 0) = 200;
  const Image8 n = height_to_normal_map(h, 2.0f);
  EXPECT_LT(n.at(3, 1, 0), 128);  // c - cx = (100 - 200)/255
  EXPECT_EQ(n.at(3, 1, 1), 128);
  EXPECT_EQ(n.at(2, 2, 0), 128);
  EXPECT_LT(n.at(2, 2, 1), 128);  // c - cy = (100 - 200)/255
  EXPECT_EQ(texel3(n, 1, 2), (std::array<int, 3>{128, 128, 255}));  // flat elsewhere
}

// ---- mip chains ----------------------------------------------------------

std::vector<std::pair<int, int>> level_sizes(int w, int h) {
  std::vector<std::pair<int, int>> sizes;
  for (const Image8& level : build_mip_chain(Image8(w, h, 1)).levels) sizes.emplace_back(level.width, level.height);
  return sizes;
}

TEST(AssetsMipChain, SizesHalveWithFloorDownToOneByOne) {
  using S = std::vector<std::pair<int, int>>;
  EXPECT_EQ(level_sizes(257, 129),
            (S{{257, 129}, {128, 64}, {64, 32}, {32, 16}, {16, 8}, {8, 4}, {4, 2}, {2, 1}, {1, 1}}));
  EXPECT_EQ(level_sizes(200, 200),
            (S{{200, 200}, {100, 100}, {50, 50}, {25, 25}, {12, 12}, {6, 6}, {3, 3}, {1, 1}}));
  EXPECT_EQ(level_sizes(1, 5), (S{{1, 5}, {1, 2}, {1, 1}}));
  EXPECT_EQ(level_sizes(1, 1), (S{{1, 1}}));
}

// 3 -> 1 (k = 1): weights 1/3 1/3 1/3: (0 + 30 + 100)/3 = 43.33 -> 43.
// 5 -> 2 (k = 2): x=0 weights 2/5 2/5 1/5 on 0..2, x=1 1/5 2/5 2/5 on 2..4:
//   10 20 50 0 255 -> 4+8+10 = 22, 10+0+102 = 112; then (22+112)/2 = 67.
TEST(AssetsMipChain, OddWidthsUseTheExactBoxFootprint) {
  const MipChain three = build_mip_chain(grey_image(3, 1, {0, 30, 100}));
  ASSERT_EQ(three.levels.size(), 2u);
  EXPECT_EQ(three.levels[1].at(0, 0), 43);
  const MipChain five = build_mip_chain(grey_image(5, 1, {10, 20, 50, 0, 255}));
  ASSERT_EQ(five.levels.size(), 3u);
  EXPECT_EQ(five.levels[1].at(0, 0), 22);
  EXPECT_EQ(five.levels[1].at(1, 0), 112);
  EXPECT_EQ(five.levels[2].at(0, 0), 67);
}

// 2x2, two channels: (10+20+30+41)/4 = 25.25 -> 25; (0+0+1+1)/4 = .5 -> 1.
TEST(AssetsMipChain, TwoByTwoAveragesEveryChannelRoundingToNearest) {
  Image8 image(2, 2, 2);
  const int c0[] = {10, 20, 30, 41}, c1[] = {0, 0, 1, 1};
  for (int i = 0; i < 4; ++i) {
    image.at(i % 2, i / 2, 0) = static_cast<std::uint8_t>(c0[i]);
    image.at(i % 2, i / 2, 1) = static_cast<std::uint8_t>(c1[i]);
  }
  const MipChain chain = build_mip_chain(image);
  ASSERT_EQ(chain.levels.size(), 2u);
  const Image8& last = chain.levels.back();
  EXPECT_EQ(last.width, 1);
  EXPECT_EQ(last.height, 1);
  EXPECT_EQ(last.channels, 2);
  EXPECT_EQ(last.at(0, 0, 0), 25);
  EXPECT_EQ(last.at(0, 0, 1), 1);
}

// A box filter keeps a constant image constant, for odd sizes too.
TEST(AssetsMipChain, ConstantStaysConstantThroughOddLevels) {
  const MipChain chain = build_mip_chain(Image8(129, 129, 4, 77));
  for (const Image8& level : chain.levels)
    EXPECT_TRUE(std::all_of(level.pixels.begin(), level.pixels.end(), [](auto v) { return v == 77; }));
}

// ---- procedural assets ---------------------------------------------------

TEST(AssetsProcedural, EveryBuiltinIsDeterministicWithTheDocumentedShape) {
  for (const BuiltinAsset& a : builtin_assets()) {
    SCOPED_TRACE(std::string(a.name));
    if (a.kind == AssetKind::cube_map) {
      const CubeFaces f1 = make_builtin_cube_map(a.name), f2 = make_builtin_cube_map(a.name);
      for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(content_hash(f1[i]), content_hash(f2[i]));
        EXPECT_EQ(f1[i].channels, 4);
        EXPECT_EQ(f1[i].width, f1[i].height);
        EXPECT_EQ(f1[i].width, f1[0].width);
      }
      continue;
    }
    const bool decal = a.kind == AssetKind::decal;
    const Image8 i1 = decal ? make_builtin_decal(a.name) : make_builtin_height_map(a.name);
    const Image8 i2 = decal ? make_builtin_decal(a.name) : make_builtin_height_map(a.name);
    EXPECT_EQ(content_hash(i1), content_hash(i2));
    EXPECT_EQ(i1.channels, decal ? 4 : 1);
  }
  EXPECT_EQ(make_builtin_decal("brick").width, 200);
  EXPECT_EQ(make_builtin_decal("emblem").width, 256);
  EXPECT_EQ(make_builtin_height_map("stripes").width, 257);
  EXPECT_EQ(make_builtin_height_map("mosaic").height, 129);
}

TEST(AssetsProcedural, EmblemIsTwoColouredAndNotSymmetric) {
  const Image8 e = make_builtin_decal("emblem");
  std::set<std::array<int, 4>> colours;
  bool lr_symmetric = true, tb_symmetric = true;
  for (int y = 0; y < e.height; ++y)
    for (int x = 0; x < e.width; ++x) {
      colours.insert({e.at(x, y, 0), e.at(x, y, 1), e.at(x, y, 2), e.at(x, y, 3)});
      for (int k = 0; k < 4; ++k) {
        lr_symmetric &= e.at(x, y, k) == e.at(e.width - 1 - x, y, k);
        tb_symmetric &= e.at(x, y, k) == e.at(x, e.height - 1 - y, k);
      }
    }
  EXPECT_EQ(colours, (std::set<std::array<int, 4>>{{191, 87, 0, 255}, {255, 255, 255, 255}}));
  EXPECT_FALSE(lr_symmetric);
  EXPECT_FALSE(tb_symmetric);
}

TEST(AssetsProcedural, InwardBumpsAreOutwardBumpsUpsideDown) {
  const Image8 out = make_builtin_height_map("Outward bumps"), in = make_builtin_height_map("inward-bumps");
  ASSERT_EQ(out.pixels.size(), in.pixels.size());
  for (std::size_t i = 0; i < out.pixels.size(); ++i) ASSERT_EQ(out.pixels[i] + in.pixels[i], 255) << i;
  EXPECT_GE(*std::max_element(out.pixels.begin(), out.pixels.end()), 250);  // dome tops
  EXPECT_EQ(*std::min_element(out.pixels.begin(), out.pixels.end()), 0);    // flat between
}

// Texel (0, j) of +x and texel (size-1, j) of +z both lie on the edge
// x = z = 1 (cube_face_direction): neighbours in direction, close in colour.
TEST(AssetsProcedural, SkyCubesAreContinuousAcrossThePlusXPlusZEdge) {
  for (const char* name : {"cloudy_hills", "foggy_desert"}) {
    const CubeFaces f = make_builtin_cube_map(name);
    const int n = f[0].width;
    double across = 0.0, wrong_edge = 0.0;
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < 3; ++k) {
        across += std::abs(f[0].at(0, j, k) - f[4].at(n - 1, j, k));
        wrong_edge += std::abs(f[0].at(0, j, k) - f[4].at(n - 1, n - 1 - j, k));
      }
    EXPECT_LT(across / (3.0 * n), 3.0) << name;
    EXPECT_GT(wrong_edge / (3.0 * n), 10.0) << name;  // sky vs ground: the check can fail
  }
}

// The debug cube's label reads left to right and the arrow points up, as a
// viewer inside sees it: on +x (looking +x, up +y, right +z) screen point
// (sx, sy) is direction (1, sy, sx). Row 1 column 2 of '+' is ink, of 'X' not.
TEST(AssetsProcedural, DebugCubeLabelIsUprightFromInside) {
  const CubeFaces f = make_builtin_cube_map("debug_cube");
  auto ink = [&](const glm::dvec3& d) {
    const CubeFaceCoord c = select_cube_face(d);
    const int n = f[c.face].width;
    const int i = std::min(n - 1, static_cast<int>(c.s * n)), j = std::min(n - 1, static_cast<int>(c.t * n));
    return f[c.face].at(i, j, 0) == 0 && f[c.face].at(i, j, 1) == 0 && f[c.face].at(i, j, 2) == 0;
  };
  EXPECT_TRUE(ink({1.0, 0.2, -0.3}));   // '+' on the left
  EXPECT_FALSE(ink({1.0, 0.2, 0.3}));   // 'X' on the right
  EXPECT_TRUE(ink({1.0, 0.6, 0.0}));    // arrow above the label
  EXPECT_FALSE(ink({1.0, -0.6, 0.0}));  // nothing below
  EXPECT_TRUE(ink({0.0, 0.6, -1.0}));   // -z face: arrow at +y too
  EXPECT_FALSE(ink({0.0, -0.6, -1.0}));
  std::set<std::array<int, 3>> colours;  // six distinct face colours
  for (const Image8& face : f) colours.insert({face.at(10, 64, 0), face.at(10, 64, 1), face.at(10, 64, 2)});
  EXPECT_EQ(colours.size(), 6u);
}

TEST(AssetsProcedural, NamesNormaliseAndUnknownNamesThrow) {
  EXPECT_EQ(normalize_asset_name("Texas Longhorn-2"), "texas_longhorn_2");
  ASSERT_NE(find_builtin_asset(AssetKind::cube_map, "Cloudy Hills"), nullptr);
  EXPECT_EQ(find_builtin_asset(AssetKind::decal, "mosaic"), nullptr);  // a height map only
  const std::string m = error_message([] { make_builtin_decal("plaid"); }, ExitCode::input);
  EXPECT_NE(m.find("'plaid'"), std::string::npos) << m;
}

// ---- asset library -------------------------------------------------------

TEST(AssetsLibrary, CourseNameAndBuiltinNameShareOneCachedImage) {
  AssetLibrary lib;
  const Image8& a = lib.decal("Texas Longhorn");
  EXPECT_EQ(lib.builds(), 1);
  const Image8& b = lib.decal("emblem");
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(lib.builds(), 1);
  EXPECT_EQ(content_hash(a), content_hash(make_builtin_decal("emblem")));
  EXPECT_EQ(lib.height_map("Stripes").width, 257);
}

TEST(AssetsLibrary, MipChainsAndNormalMapsAreCached) {
  AssetLibrary lib;
  const MipChain& n1 = lib.normal_map_mips("Outward bumps", 2.0);
  const int after_first = lib.builds();
  EXPECT_EQ(after_first, 3);  // height map, normal map, chain
  EXPECT_EQ(&lib.normal_map_mips("outward_bumps", 2.0), &n1);
  lib.height_map("Outward bumps");
  lib.decal_mips("Solid white");
  const int after_decal = lib.builds();
  lib.decal_mips("solid white");
  lib.cube_mips("debug_cube");
  const int after_cube = lib.builds();
  lib.cube_mips("Debug cube");
  lib.cube_map("debug-cube");
  EXPECT_EQ(after_decal, after_first + 2);
  EXPECT_EQ(lib.builds(), after_cube);
  EXPECT_EQ(n1.levels[0].channels, 3);
  EXPECT_NE(&lib.normal_map_mips("Outward bumps", 2.1), &n1);
}

TEST(AssetsLibrary, UnknownReferenceErrorNamesItAndWhatWasTried) {
  AssetLibrary lib;
  const std::string m = error_message([&] { lib.decal("no_such_texture.png", "/nowhere"); }, ExitCode::input);
  EXPECT_NE(m.find("no_such_texture.png"), std::string::npos) << m;
  EXPECT_NE(m.find("/nowhere/no_such_texture.png"), std::string::npos) << m;
}

TEST(AssetsLibrary, CourseImageWithoutStandInAsksForAssets) {
  AssetLibrary lib;
  const std::string m = error_message([&] { lib.cube_map("Tron world"); }, ExitCode::input);
  EXPECT_EQ(m, "asset 'Tron world' is a course image with no built-in stand-in; pass --assets DIR");
}

TEST(AssetsLibrary, CourseFileUnderAssetsWinsOverTheStandIn) {
  const fs::path dir = test_dir();
  write_test_tga(dir / "tga" / "solid_white.tga", flat_rgb(4, 2, 200, 10, 20));
  write_test_tga(dir / "tga" / "bumps_out.tga", flat_rgb(3, 3, 90, 5, 5));
  AssetOptions options;
  options.assets_dir = dir;
  AssetLibrary lib(options);
  const Image8& d = lib.decal("Solid white");
  ASSERT_EQ(d.width, 4);
  EXPECT_EQ(d.channels, 4);
  EXPECT_EQ(d.at(3, 1, 0), 200);
  EXPECT_EQ(d.at(3, 1, 3), 255);
  const Image8& h = lib.height_map("Outward bumps");  // RGB: the red channel
  EXPECT_EQ(h.channels, 1);
  EXPECT_EQ(h.at(2, 2), 90);
  // Without --assets the same name is the built-in stand-in.
  EXPECT_EQ(AssetLibrary().decal("Solid white").width, 64);
  // A course file that is not there: the error says where it looked.
  const std::string m = error_message([&] { lib.decal("Brick"); }, ExitCode::input);
  EXPECT_NE(m.find((dir / "tga" / "brick_decal.tga").string()), std::string::npos) << m;
}

TEST(AssetsLibrary, CubeMapFromAPrefixOfSixFilesOrAFolder) {
  const fs::path dir = test_dir();
  const char* faces[] = {"xpos", "xneg", "ypos", "yneg", "zpos", "zneg"};
  for (int i = 0; i < 6; ++i) {
    const Image8 face = flat_rgb(4, 4, static_cast<std::uint8_t>(40 * i), 7, 9);
    write_test_tga(dir / (std::string("sky_") + faces[i] + ".tga"), face);
    write_test_tga(dir / "skydir" / (std::string(faces[i]) + ".tga"), face);
  }
  AssetLibrary lib;
  const CubeFaces& c = lib.cube_map("sky", dir);  // relative to the scene's folder
  const CubeFaces& folder = lib.cube_map((dir / "skydir").string());
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(c[i].channels, 4);
    EXPECT_EQ(c[i].at(1, 2, 0), 40 * i);
    EXPECT_EQ(folder[i].at(3, 3, 0), 40 * i);
  }
  write_test_tga(dir / "bad_zneg.tga", flat_rgb(4, 2, 0, 0, 0));
  for (int i = 0; i < 5; ++i) write_test_tga(dir / (std::string("bad_") + faces[i] + ".tga"), flat_rgb(4, 4, 0, 0, 0));
  const std::string m = error_message([&] { lib.cube_map("bad", dir); }, ExitCode::input);
  EXPECT_NE(m.find("bad_zneg.tga"), std::string::npos) << m;
}

// ---- export ---------------------------------------------------------------

TEST(AssetsExport, WritesEveryBuiltinAsPng) {
  const fs::path dir = test_dir() / "out";
  export_builtin_assets(dir);
  EXPECT_EQ(content_hash(read_image8(dir / "emblem_decal.png")), content_hash(make_builtin_decal("emblem")));
  const Image8 brick = read_image8(dir / "brick_height.png");
  EXPECT_EQ(brick.channels, 1);
  EXPECT_EQ(content_hash(brick), content_hash(make_builtin_height_map("brick")));
  EXPECT_TRUE(fs::is_regular_file(dir / "brick_decal.png"));
  EXPECT_TRUE(fs::is_regular_file(dir / "foggy_desert_zneg.png"));
  // The exported cube is loadable again as a prefix.
  AssetLibrary lib;
  EXPECT_EQ(content_hash(lib.cube_map((dir / "debug_cube").string())[3]),
            content_hash(make_builtin_cube_map("debug_cube")[3]));
}

}  // namespace
}  // namespace sheen
