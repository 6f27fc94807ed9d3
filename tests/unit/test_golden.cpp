// The golden store and `sheen golden` (docs/golden.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "assets/asset_library.h"
#include "golden/golden_hash.h"
#include "golden/golden_paths.h"
#include "golden/golden_store.h"
#include "golden_test_util.h"
#include "image/image_io.h"
#include "scene/scene_file.h"
#include "util/error.h"
#include "test_paths.h"

namespace sheen {
namespace {
using namespace golden_test;

constexpr std::uintmax_t kGoldenBudgetBytes = 8u << 20;  // docs/golden.md, "Size budget"

GoldenRoots roots_in(const Workspace& w) { return {w.scenes(), w.golden()}; }

Scene scene_with(const std::string& fragment, bool backdrop) {
  Scene scene;
  scene.fragment_shader = fragment;
  scene.backdrop = backdrop;
  return scene;
}

TEST(GoldenPaths, MirrorsTheScenesFolder) {
  Workspace w;
  const GoldenPaths png = golden_paths(w.scenes() / "tasks/02_diffuse.json", OutputFormat::png, roots_in(w));
  EXPECT_EQ(png.relative, "tasks/02_diffuse");
  EXPECT_EQ(png.image, w.golden() / "tasks/02_diffuse.png");
  EXPECT_EQ(png.sidecar, w.golden() / "tasks/02_diffuse.json");
  const GoldenPaths exr = golden_paths(w.scenes() / "f/hdr.json", OutputFormat::exr, roots_in(w));
  EXPECT_EQ(exr.image, w.golden() / "f/hdr.exr");
}

TEST(GoldenPaths, SceneOutsideTheRootIsAnInputError) {
  Workspace w;
  try {
    golden_paths(w.root() / "elsewhere.json", OutputFormat::png, roots_in(w));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_NE(std::string(e.what()).find("--scenes-root"), std::string::npos);
  }
}

TEST(GoldenPaths, FoldersExpandToSortedJsonFiles) {
  Workspace w;
  w.add_scene("b.json", "{}");
  w.add_scene("a/c.json", "{}");
  w.add_scene("a/notes.txt", "");
  const auto files = collect_scene_files({}, w.scenes());
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0], w.scenes() / "a/c.json");
  EXPECT_EQ(files[1], w.scenes() / "b.json");
  EXPECT_THROW(collect_scene_files({(w.root() / "missing.json").string()}, w.scenes()), Error);
}

TEST(GoldenHash, TextureUseFollowsTheShaderNumber) {
  const TextureUse red = texture_use(scene_with("00_red.frag", false));
  EXPECT_FALSE(red.decal || red.normal_map || red.cube_map);
  EXPECT_TRUE(texture_use(scene_with("00_red.frag", true)).cube_map);
  const TextureUse lit = texture_use(scene_with("06_bump_lit.frag", false));
  EXPECT_TRUE(lit.decal && lit.normal_map && !lit.cube_map);
  const TextureUse mirror = texture_use(scene_with("07_reflection.frag", false));
  EXPECT_TRUE(!mirror.decal && !mirror.normal_map && mirror.cube_map);
  const TextureUse unknown = texture_use(scene_with("student.frag", false));
  EXPECT_TRUE(unknown.decal && unknown.normal_map && unknown.cube_map);
}

TEST(GoldenHash, AssetsHashChangesOnlyWithTexturesTheShaderUses) {
  AssetLibrary assets;
  Scene decal = scene_with("01_decal.frag", false);
  Scene diffuse = scene_with("02_diffuse.frag", false);
  const std::string decal_before = assets_hash(decal, assets);
  const std::string diffuse_before = assets_hash(diffuse, assets);
  decal.decal = diffuse.decal = "Brick";
  EXPECT_NE(assets_hash(decal, assets), decal_before);
  EXPECT_EQ(assets_hash(diffuse, assets), diffuse_before);
  EXPECT_EQ(decal_before.size(), 16u);
}

TEST(GoldenStore, StoredFormIsRgbQuantisedForPngOnly) {
  ImageF render(2, 1, 4, 0.5f);
  const ImageF png = stored_form(render, OutputFormat::png);
  const ImageF exr = stored_form(render, OutputFormat::exr);
  EXPECT_EQ(png.channels, 3);
  EXPECT_EQ(png.pixels[0], 128.0f / 255.0f);
  EXPECT_EQ(exr.channels, 3);
  EXPECT_EQ(exr.pixels[0], 0.5f);
}

TEST(GoldenStore, FailedWriteLeavesTheOldGoldenAndNoTemporaries) {
  Workspace w;
  const GoldenPaths paths = golden_paths(w.scenes() / "t/a.json", OutputFormat::png, roots_in(w));
  write_golden(paths, ImageF(4, 3, 3, 0.25f), "{\"old\": 1}\n");
  const std::string image_before = read_file(paths.image);
  // Five channels: the PNG encoder refuses after the sidecar's temporary exists.
  EXPECT_THROW(write_golden(paths, ImageF(4, 3, 5, 0.75f), "{\"new\": 1}\n"), Error);
  EXPECT_EQ(read_file(paths.image), image_before);
  EXPECT_EQ(read_file(paths.sidecar), "{\"old\": 1}\n");
  EXPECT_EQ(hidden_files(w.golden()), 0);
}

TEST(GoldenStore, GoldenFolderUnderAFileIsAnOutputError) {
  Workspace w;
  write_file(w.golden(), "a file, not a folder");
  const GoldenPaths paths = golden_paths(w.scenes() / "t/a.json", OutputFormat::png, roots_in(w));
  try {
    write_golden(paths, ImageF(4, 3, 3, 0.25f), "{}\n");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::output);
  }
  EXPECT_EQ(read_file(w.golden()), "a file, not a folder");
}

TEST(GoldenCli, NewThenUnchangedLeavesTheFilesAlone) {
  Workspace w;
  w.add_scene("t/tiny.json", tiny_scene());
  const RunResult first = w.sheen("golden", "");
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_NE(first.output.find("t/tiny"), std::string::npos);
  EXPECT_NE(first.output.find("new"), std::string::npos);
  const fs::path image = w.golden() / "t/tiny.png", sidecar = w.golden() / "t/tiny.json";
  const std::string bytes = read_file(image), meta = read_file(sidecar);
  const auto image_time = fs::last_write_time(image), sidecar_time = fs::last_write_time(sidecar);
  const nlohmann::json j = nlohmann::json::parse(meta);
  EXPECT_EQ(j["scene"], "t/tiny.json");
  EXPECT_EQ(j["width"], 64);
  EXPECT_EQ(j["stats"]["mean"].size(), 3u);

  const RunResult second = w.sheen("golden", "");
  ASSERT_EQ(second.code, 0) << second.output;
  EXPECT_NE(second.output.find("unchanged"), std::string::npos);
  EXPECT_EQ(read_file(image), bytes);
  EXPECT_EQ(read_file(sidecar), meta);
  EXPECT_EQ(fs::last_write_time(image), image_time);
  EXPECT_EQ(fs::last_write_time(sidecar), sidecar_time);
}

TEST(GoldenCli, ChangeNeedsUpdate) {
  Workspace w;
  const fs::path scene = w.add_scene("tiny.json", tiny_scene());
  ASSERT_EQ(w.sheen("golden", "").code, 0);
  const fs::path image = w.golden() / "tiny.png";
  const std::string before = read_file(image);
  write_file(scene, tiny_scene("02_diffuse.frag", "Red"));

  const RunResult refused = w.sheen("golden", scene.string());
  EXPECT_EQ(refused.code, 1) << refused.output;
  EXPECT_NE(refused.output.find("pixels changed"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("scene_hash"), std::string::npos) << refused.output;
  EXPECT_EQ(read_file(image), before);

  const RunResult updated = w.sheen("golden", "--update " + scene.string());
  EXPECT_EQ(updated.code, 0) << updated.output;
  EXPECT_NE(updated.output.find("updated"), std::string::npos);
  EXPECT_NE(updated.output.find("pixels changed"), std::string::npos);
  EXPECT_NE(read_file(image), before);
  EXPECT_EQ(hidden_files(w.golden()), 0);
  EXPECT_EQ(w.sheen("golden", "--verify").code, 0);
}

TEST(GoldenCli, VerifyCatchesOneChangedPixel) {
  Workspace w;
  w.add_scene("tiny.json", tiny_scene());
  ASSERT_EQ(w.sheen("golden", "").code, 0);
  const RunResult ok = w.sheen("golden", "--verify");
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("ok"), std::string::npos);

  const fs::path image = w.golden() / "tiny.png";
  Image8 pixels = read_image8(image);
  pixels.at(10, 20, 1) = static_cast<std::uint8_t>(pixels.at(10, 20, 1) ^ 1u);
  write_png(image, pixels);
  const std::string edited = read_file(image);
  const RunResult bad = w.sheen("golden", "--verify");
  EXPECT_EQ(bad.code, 1) << bad.output;
  EXPECT_NE(bad.output.find("1 pixels differ"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("image_hash"), std::string::npos) << bad.output;
  EXPECT_EQ(read_file(image), edited);  // --verify writes nothing
}

TEST(GoldenCli, VerifyCatchesAChangedSidecarHash) {
  Workspace w;
  w.add_scene("tiny.json", tiny_scene("01_decal.frag"));
  ASSERT_EQ(w.sheen("golden", "").code, 0);
  const fs::path sidecar = w.golden() / "tiny.json";
  nlohmann::json j = nlohmann::json::parse(read_file(sidecar));
  j["assets_hash"] = "0000000000000000";
  write_file(sidecar, j.dump(2) + "\n");
  const RunResult bad = w.sheen("golden", "--verify");
  EXPECT_EQ(bad.code, 1) << bad.output;
  EXPECT_NE(bad.output.find("assets_hash"), std::string::npos) << bad.output;
  EXPECT_EQ(bad.output.find("pixels differ"), std::string::npos) << bad.output;
}

TEST(GoldenCli, UnwritableGoldenFolderExits7) {
  Workspace w;
  w.add_scene("tiny.json", tiny_scene());
  write_file(w.golden(), "a file");
  const RunResult r = w.sheen("golden", "");
  EXPECT_EQ(r.code, 7) << r.output;
  EXPECT_NE(r.output.find("cannot create directory"), std::string::npos) << r.output;
}

TEST(GoldenCli, EnvelopeIsWrittenVerifiedAndEveryPixelChecked) {
  Workspace w;
  w.add_scene("tiny.json", tiny_scene("01_decal.frag"));
  ASSERT_EQ(w.sheen("golden", "").code, 0);
  const fs::path file = w.golden() / "tiny.envelope.png";
  ASSERT_TRUE(fs::exists(file));
  Image8 envelope = read_image8(file);
  EXPECT_EQ(envelope.channels, 1);
  EXPECT_EQ(envelope.width, 64);
  EXPECT_EQ(envelope.height, 48);
  const nlohmann::json sidecar = nlohmann::json::parse(read_file(w.golden() / "tiny.json"));
  EXPECT_EQ(sidecar["envelope_hash"].get<std::string>().size(), 16u);
  EXPECT_EQ(sidecar["twin_version"], "2");
  EXPECT_EQ(w.sheen("golden", "--verify").code, 0);

  envelope.at(5, 6) = static_cast<std::uint8_t>(envelope.at(5, 6) ^ 4u);
  write_png(file, envelope);
  const RunResult bad = w.sheen("golden", "--verify");
  EXPECT_EQ(bad.code, 1) << bad.output;
  EXPECT_NE(bad.output.find("tiny.envelope.png: 1 pixels differ"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("envelope_hash"), std::string::npos) << bad.output;
  const RunResult changed = w.sheen("golden", "");  // not "unchanged": the envelope differs
  EXPECT_EQ(changed.code, 1) << changed.output;
  EXPECT_NE(changed.output.find("envelope: 1 pixels changed"), std::string::npos) << changed.output;
  const RunResult updated = w.sheen("golden", "--update");
  EXPECT_EQ(updated.code, 0) << updated.output;
  EXPECT_EQ(w.sheen("golden", "--verify").code, 0);
  fs::remove(file);
  const RunResult missing = w.sheen("golden", "--verify");
  EXPECT_EQ(missing.code, 1) << missing.output;
  EXPECT_NE(missing.output.find("no tolerance envelope"), std::string::npos) << missing.output;
}

TEST(GoldenStore, StoredEnvelopeRoundsUpToWholeSteps) {
  ImageF e(4, 1, 1, 0.0f);
  e.at(1, 0) = 3.0f / 255.0f;   // exactly 3 steps: stays 3
  e.at(2, 0) = 3.2f / 255.0f;   // rounds up to 4
  e.at(3, 0) = 2.0f;            // clamped to 255
  const ImageF s = stored_envelope(e);
  ASSERT_EQ(s.channels, 1);
  EXPECT_EQ(s.at(0, 0), 0.0f);
  EXPECT_EQ(s.at(1, 0), 3.0f / 255.0f);
  EXPECT_EQ(s.at(2, 0), 4.0f / 255.0f);
  EXPECT_EQ(s.at(3, 0), 1.0f);
}

TEST(GoldenBudget, ProjectGoldensStayUnderBudget) {
  const fs::path dir = fs::path(SHEEN_SOURCE_DIR) / "golden";
  std::uintmax_t bytes = 0;
  int images = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    bytes += e.file_size();
    images += e.path().extension() == ".png" || e.path().extension() == ".exr" ? 1 : 0;
  }
  EXPECT_GT(images, 0);
  EXPECT_LE(bytes, kGoldenBudgetBytes) << bytes << " bytes in " << dir;
}

}  // namespace
}  // namespace sheen
