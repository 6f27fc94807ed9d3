#pragma once
// Scratch files for tests: a fresh folder under the build's scratch tree and
// a text file written into it.
#include <filesystem>
#include <fstream>
#include <string>

#include "test_paths.h"

namespace sheen::test {

// SHEEN_TEST_TMP/group/name, emptied.
inline std::filesystem::path fresh_test_dir(const std::string& group, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(SHEEN_TEST_TMP) / group / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

}  // namespace sheen::test
