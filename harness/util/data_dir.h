#pragma once
// sheen's data folder: the course's glsl/, scenes/, golden/ and rubric/, found
// relative to the running binary (never a path compiled in), so a build tree,
// a copied tree and an install prefix each find their own (docs/install.md,
// "Where sheen finds its data"). The first of these that holds all four
// folders is used:
//   1. $SHEEN_DATA_DIR (when set, it must be one: no fall-back past it);
//   2. the build tree: the folder named in the marker file `sheen-data-dir`
//      next to the binary (written by the build, relative to the marker);
//   3. an install prefix: <prefix>/share/sheen for <prefix>/bin/sheen.
#include <filesystem>
#include <string>
#include <string_view>

namespace sheen {

// The marker file's name, next to a binary in the build tree.
inline constexpr std::string_view kDataDirMarker = "sheen-data-dir";

struct DataDirLookup {
  std::filesystem::path dir;  // the data folder; empty if none was found
  std::string not_found;      // then: one line, what was looked at and why each was refused
};

// The lookup above for the binary `exe` and the value of $SHEEN_DATA_DIR
// (nullptr: unset). Reads the file system, never throws.
DataDirLookup find_data_dir(const std::filesystem::path& exe, const char* env_dir);

// This process's lookup (/proc/self/exe, the environment), made once.
const DataDirLookup& data_dir();

// data_dir().dir / relative, the default of every data option (--glsl,
// --scenes-root, --golden, --rubric, ...). Never throws, so that options can
// be built before any command runs: with no data folder the path lies under a
// placeholder folder, and require_data_found refuses it when it is used.
std::filesystem::path data_path(std::string_view relative);

// Error(input) with data_dir().not_found if `p` is under the placeholder:
// a default was used and there is no data folder. Called where input is read
// (util/bounded_file.h, scene folders, golden paths).
void require_data_found(const std::filesystem::path& p);

}  // namespace sheen
