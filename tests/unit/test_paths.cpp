#include "test_paths.h"

namespace sheen::test {
const char* const kSourceTree = SHEEN_SOURCE_TREE_PATH;
const char* const kTestTmp = SHEEN_TEST_TMP_PATH;
const char* const kBinary = SHEEN_BINARY_PATH;

std::filesystem::path fresh_test_dir(const std::string& relative) {
  const std::filesystem::path dir = std::filesystem::path(kTestTmp) / relative;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}
}  // namespace sheen::test
