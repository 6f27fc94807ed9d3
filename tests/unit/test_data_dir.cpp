// The data folder's lookup (util/data_dir.h, docs/install.md): the order
// SHEEN_DATA_DIR, build marker, install prefix, and what a miss says.
#include <gtest/gtest.h>

#include <fstream>

#include "test_paths.h"
#include "util/data_dir.h"

namespace sheen {
namespace {
namespace fs = std::filesystem;

void make_data_folder(const fs::path& dir) {
  for (const char* name : {"glsl", "scenes", "golden", "rubric"}) fs::create_directories(dir / name);
}

void write_marker(const fs::path& bin, const std::string& text) {
  fs::create_directories(bin);
  std::ofstream(bin / kDataDirMarker) << text << "\n";
}

TEST(DataDir, InstallPrefixIsShareSheenBesideBin) {
  const fs::path root = test::fresh_test_dir("data_dir/prefix");
  make_data_folder(root / "share/sheen");
  const DataDirLookup found = find_data_dir(root / "bin/sheen", nullptr);
  EXPECT_EQ(found.dir, root / "share/sheen");
  EXPECT_TRUE(found.not_found.empty());
}

TEST(DataDir, BuildMarkerIsRelativeToItsFolderAndComesBeforeThePrefix) {
  const fs::path root = test::fresh_test_dir("data_dir/marker");
  make_data_folder(root / "src");
  make_data_folder(root / "share/sheen");
  write_marker(root / "bin", "../src");
  EXPECT_EQ(find_data_dir(root / "bin/sheen", nullptr).dir, root / "src");
  write_marker(root / "bin", "..");  // no data there: the prefix is next
  EXPECT_EQ(find_data_dir(root / "bin/sheen", nullptr).dir, root / "share/sheen");
}

TEST(DataDir, EnvironmentComesFirstAndIsNotPassedOver) {
  const fs::path root = test::fresh_test_dir("data_dir/env");
  make_data_folder(root / "share/sheen");
  make_data_folder(root / "mine");
  EXPECT_EQ(find_data_dir(root / "bin/sheen", (root / "mine").c_str()).dir, root / "mine");
  fs::remove_all(root / "mine/rubric");
  const DataDirLookup refused = find_data_dir(root / "bin/sheen", (root / "mine").c_str());
  EXPECT_TRUE(refused.dir.empty());
  EXPECT_EQ(refused.not_found, "SHEEN_DATA_DIR=" + (root / "mine").string() + ": not a sheen data folder (no rubric/)");
}

TEST(DataDir, AMissNamesEveryPlaceLookedAt) {
  const fs::path root = test::fresh_test_dir("data_dir/none");
  fs::create_directories(root / "share/sheen/glsl");
  write_marker(root / "bin", "../src");
  const DataDirLookup missed = find_data_dir(root / "bin/sheen", "");
  EXPECT_TRUE(missed.dir.empty());
  EXPECT_NE(missed.not_found.find("SHEEN_DATA_DIR unset"), std::string::npos) << missed.not_found;
  EXPECT_NE(missed.not_found.find((root / "src").string() + " (no such folder)"), std::string::npos) << missed.not_found;
  EXPECT_NE(missed.not_found.find((root / "share/sheen").string() + " (no scenes/)"), std::string::npos)
      << missed.not_found;
}

TEST(DataDir, ThisBuildFindsItsSourceTreeThroughTheMarker) {
  EXPECT_EQ(fs::canonical(data_dir().dir), fs::canonical(SHEEN_SOURCE_DIR));
  EXPECT_EQ(data_path("glsl"), data_dir().dir / "glsl");
}

}  // namespace
}  // namespace sheen
