#include "test_paths.h"

namespace sheen::test {
const char* const kTestTmp = SHEEN_TEST_TMP_PATH;
const char* const kBinary = SHEEN_BINARY_PATH;
}  // namespace sheen::test
