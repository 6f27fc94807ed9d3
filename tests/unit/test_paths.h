#pragma once
// The paths the tests use: this build's source tree, a scratch folder and the
// sheen binary. Defined in test_paths.cpp only (the one file whose compile line
// names them), so the other test objects do not depend on the checkout's path.
// (sheen itself has no path compiled in: it finds its data, util/data_dir.h.)
#include <filesystem>
#include <string>

namespace sheen::test {
extern const char* const kSourceTree;  // the checkout: tests/, and the data sheen finds
extern const char* const kTestTmp;  // scratch folder under the build tree
extern const char* const kBinary;   // the sheen executable

// kTestTmp/relative, emptied (made if missing).
std::filesystem::path fresh_test_dir(const std::string& relative);
}  // namespace sheen::test

#define SHEEN_SOURCE_DIR ::sheen::test::kSourceTree
#define SHEEN_TEST_TMP ::sheen::test::kTestTmp
#define SHEEN_BINARY ::sheen::test::kBinary
